#include "dlm/text/src/wordnet_mapping.h"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "dlm/text/wordnet.h"

namespace s2t::dlm::text::detail {
namespace {

// WordNet verb expressions that mean a canonical motion word ("freeze" = "stop dead").
const std::unordered_map<std::string, std::string>& verbIdioms() {
  static const std::unordered_map<std::string, std::string> m = {
      {"stop dead", "stop"}, {"stand still", "stay"}, {"stay put", "stay"}, {"hold still", "stay"}};
  return m;
}

// A verb WordNet may map onto: the few unambiguous motion verbs, or a "verb direction"
// expression such as "move back" or "go forward".
bool isVerbTarget(const std::string& w) {
  static const std::unordered_set<std::string> verbs = {"move", "go",    "travel", "turn",
                                                        "stop", "drive", "walk",   "stay"};
  static const std::unordered_set<std::string> dirs = {"forward",   "forwards", "back", "backward",
                                                       "backwards", "ahead",    "left", "right"};
  const auto sp = w.find(' ');
  if (sp == std::string::npos) return verbs.count(w) > 0;
  if (verbIdioms().count(w) > 0) return true;
  const std::string v = w.substr(0, sp), d = w.substr(sp + 1);
  return (v == "move" || v == "go" || v == "travel" || v == "drive") && dirs.count(d) > 0;
}

// Motion adverbs, and "slightly": our paraphraser offers its WordNet synonym "somewhat",
// which used to be dropped, leaving "turn left" (90 degrees) for a slight turn.
bool isAdverbTarget(const std::string& w) {
  static const std::unordered_set<std::string> adverbs = {"forward",   "forwards", "ahead",     "backward",
                                                          "backwards", "around",   "clockwise", "counterclockwise",
                                                          "straight",  "sideways", "slightly"};
  return adverbs.count(w) > 0;
}

// Canonical form of a WordNet target: "travel" is only a target, never a vocabulary word
// (it is one of the leaders' held-out words).
std::string targetCanonical(const std::string& w, const Vocabulary& vocabulary) {
  return w == "travel" ? std::string("move") : vocabulary.canonicalOf(w);
}

// A synonym of any sense: single words first, because "proceed" is "move" (its "go forward"
// sense would add a direction that "proceed 2 m leftward" does not have); then expressions.
std::optional<WordRelation> verbSynonym(const std::string& w, const std::vector<WordSense>& senses) {
  for (const bool multiword : {false, true}) {
    for (std::size_t s = 0; s < senses.size(); ++s) {
      for (const auto& syn : senses[s].synonyms) {
        const bool is_multiword = syn.find(' ') != std::string::npos;
        if (is_multiword == multiword && syn != w && isVerbTarget(syn)) {
          return WordRelation{syn, WordRelation::Kind::kSynonym, PartOfSpeech::kVerb, s, 0};
        }
      }
    }
  }
  return std::nullopt;
}

// WordNet::relate() for verbs, except that "turn" is accepted as a hypernym only in its
// rotation sense: "freeze" ("change state, turn") and "correct" must not become turns.
std::optional<WordRelation> relateVerb(const std::string& w) {
  constexpr std::size_t kMaxSenses = 4, kDepth = 2;
  const auto senses = WordNet::instance().senses(w, PartOfSpeech::kVerb, kMaxSenses);
  if (auto syn = verbSynonym(w, senses)) return syn;
  for (std::size_t d = 0; d < kDepth; ++d) {
    for (std::size_t s = 0; s < senses.size(); ++s) {
      if (d >= senses[s].hypernyms.size()) continue;
      const auto& level = senses[s].hypernyms[d];
      for (const auto& h : level) {
        // "turn" counts only as the rotation synset, where it stands alone; with company it
        // is "change state, turn" or "change by reversal, turn, reverse".
        if (h == "turn" && level.size() > 1) continue;
        if (isVerbTarget(h)) return WordRelation{h, WordRelation::Kind::kHypernym, PartOfSpeech::kVerb, s, d + 1};
      }
    }
  }
  return std::nullopt;
}

Mapping relationMapping(const WordRelation& rel, const Vocabulary& vocabulary) {
  Words to;
  if (auto idiom = verbIdioms().find(rel.known); idiom != verbIdioms().end()) {
    to.push_back(idiom->second);
  } else {
    for (const auto& part : splitWords(rel.known)) {
      for (const auto& c : splitWords(targetCanonical(part, vocabulary))) to.push_back(c);
    }
  }
  const auto method =
      rel.kind == WordRelation::Kind::kSynonym ? WordChange::Method::kSynonym : WordChange::Method::kHypernym;
  return Mapping{to, true, method};
}

// Times WordNet's tagged corpus saw `w` as `pos`, over all its senses.
int timesSeenAs(const std::string& w, PartOfSpeech pos) {
  int n = 0;
  for (const auto& sense : WordNet::instance().senses(w, pos)) n += sense.tagged;
  return n;
}

// "drive rear-right 4 m": a word people use more often as a noun or adjective than as a verb
// ("rear": 26 tagged uses as a noun, 10 as a verb) whose noun or adjective synonym, in one of
// its first senses, is a word of spatial direction reads as that direction ("rear" -> "back"),
// not through a verb sense ("rear" -> "rise" -> "move"). Synonyms only: a noun's hypernyms
// relate everything to everything.
std::optional<Mapping> directionByNounOrAdjective(const std::string& w, const Vocabulary& vocabulary) {
  const WordNet& wn = WordNet::instance();
  const int as_verb = timesSeenAs(w, PartOfSpeech::kVerb);
  if (timesSeenAs(w, PartOfSpeech::kNoun) + timesSeenAs(w, PartOfSpeech::kAdjective) <= as_verb) return std::nullopt;
  static const std::unordered_set<std::string> spatial = {"forward", "back", "left", "right", "front", "ahead"};
  RelateOptions o;
  o.order = {PartOfSpeech::kAdjective, PartOfSpeech::kNoun};
  o.hypernym_depth = 0;
  const auto rel = wn.relate(
      w, [&](const std::string& s) { return spatial.count(vocabulary.canonicalOf(s)) > 0; }, o);
  if (!rel) return std::nullopt;
  // The sense shared must be one of the direction's own first four too: "ripe" shares right's
  // thirteenth of fourteen ("the time is ripe"), "rear" back's second and third.
  const auto own = wn.senses(w, rel->pos, o.max_senses);
  const auto theirs = wn.senses(rel->known, rel->pos, 4);
  const auto shared = [&](const WordSense& t) { return t.id == own[rel->sense].id; };
  if (rel->sense >= own.size() || std::none_of(theirs.begin(), theirs.end(), shared)) return std::nullopt;
  return vocabulary.knownWord(rel->known, WordChange::Method::kSynonym, true);
}

}  // namespace

std::optional<Mapping> mapByWordNet(const std::string& w, const Vocabulary& vocabulary) {
  const WordNet& wn = WordNet::instance();
  if (!wn.available()) return std::nullopt;
  for (PartOfSpeech pos : {PartOfSpeech::kVerb, PartOfSpeech::kNoun, PartOfSpeech::kAdjective, PartOfSpeech::kAdverb}) {
    for (const auto& base : wn.baseForms(w, pos)) {
      if (base != w && vocabulary.listed(base)) return vocabulary.knownWord(base, WordChange::Method::kLemma, true);
    }
  }
  if (auto m = directionByNounOrAdjective(w, vocabulary)) return m;
  auto rel = relateVerb(w);
  if (!rel) {
    RelateOptions adverbs;
    adverbs.order = {PartOfSpeech::kAdverb};
    adverbs.hypernym_depth = 0;
    rel = wn.relate(w, isAdverbTarget, adverbs);
  }
  if (!rel) return std::nullopt;
  return relationMapping(*rel, vocabulary);
}

std::optional<Mapping> mapPairByWordNet(const std::string& pair, const Vocabulary& vocabulary) {
  if (!WordNet::instance().contains(pair, PartOfSpeech::kVerb)) return std::nullopt;
  auto rel = relateVerb(pair);
  if (!rel) return std::nullopt;
  return relationMapping(*rel, vocabulary);
}

// Concrete nouns the vocabulary does not list become a class word through their WordNet
// hypernyms, so "the crate is 3 m to your left" keeps its shape: "the object is ...". Only the
// common senses count: the first, and one seen at least a third as often in WordNet's tagged
// corpus ("table": a tabular array 52 times, furniture 25), never a rare one ("hand": a hired
// hand 5 times against 215 for the limb; "way": an artifact in its sixth sense). An object is
// an artifact or a natural object (a rock), not any "physical object": places ("direction": a
// path, a line, a location) and living things (a dog, a tree) are physical objects too. A
// banana, a fruit, is a natural object: "the banana is 2 m left" is a goal, not a motion. A word
// no sense of which was ever tagged takes the first sense that is a class.
// A word people use more as an adjective or an adverb than as a noun is not a thing named
// ("closer": never tagged as a noun, "a person who closes", its adjective "close" many times;
// "move a little closer" read "move a little person").
std::optional<Mapping> mapByNounClass(const std::string& w) {
  static const std::vector<std::pair<std::string, std::string>> classes = {
      {"small indefinite quantity", "bit"}, {"person", "person"}, {"artifact", "object"}, {"natural object", "object"}};
  constexpr int kCommonFraction = 3;
  const auto uses = [&](PartOfSpeech pos) {
    int n = 0;
    for (const auto& sense : WordNet::instance().senses(w, pos)) n += sense.tagged;
    return n;
  };
  const int as_noun = uses(PartOfSpeech::kNoun);
  if (std::max(uses(PartOfSpeech::kAdjective), uses(PartOfSpeech::kAdverb)) > as_noun) return std::nullopt;
  const auto senses = WordNet::instance().senses(w, PartOfSpeech::kNoun);
  for (std::size_t s = 0; s < senses.size(); ++s) {
    const auto& sense = senses[s];
    // A word the tagged corpus never saw has no common sense to prefer: each sense counts
    // ("pallet": a palette first, then the platform goods are stacked on).
    const bool untagged = senses[0].tagged == 0;
    if (s > 0 && !untagged && (sense.tagged == 0 || kCommonFraction * sense.tagged < senses[0].tagged)) continue;
    for (const auto& level : sense.hypernyms) {
      for (const auto& [hypernym, word] : classes) {
        if (std::find(level.begin(), level.end(), hypernym) != level.end()) {
          return Mapping{{word}, true, WordChange::Method::kHypernym};
        }
      }
    }
  }
  return std::nullopt;
}

}  // namespace s2t::dlm::text::detail
