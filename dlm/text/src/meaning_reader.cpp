#include "dlm/text/src/meaning_reader.h"

#include <algorithm>
#include <map>
#include <unordered_set>
#include <vector>

#include "dlm/text/wordnet.h"

namespace s2t::dlm::text::detail {
namespace {

// A target meaning: the vocabulary word and the WordNet senses that define it. A word, a part
// of speech and a sense number name a synset; the synset is the meaning.
struct Target {
  std::string word;
  std::vector<WordSense> anchors;
};

struct AnchorName {
  const char* target;
  const char* word;
  PartOfSpeech pos;
  std::size_t sense;  // 0 = most frequent
};

// The standardizer's target meanings, each by the sense its canonical word has in a command.
// "right" is sense 4 as an adverb (1 to 3 are "precisely", "immediately", "exactly"); "slight"
// sense 1 is {little, slight}, the adjective of a small degree.
const std::vector<Target>& targets() {
  static const std::vector<Target> t = [] {
    const AnchorName names[] = {
        {"move", "travel", PartOfSpeech::kVerb, 0},
        {"turn", "turn", PartOfSpeech::kVerb, 0},
        {"stop", "stop", PartOfSpeech::kVerb, 0},
        {"forward", "forward", PartOfSpeech::kAdverb, 0},
        {"back", "backward", PartOfSpeech::kAdverb, 0},
        {"left", "left", PartOfSpeech::kAdverb, 0},
        {"right", "right", PartOfSpeech::kAdverb, 3},
        {"clockwise", "clockwise", PartOfSpeech::kAdverb, 0},
        {"clockwise", "clockwise", PartOfSpeech::kAdjective, 0},
        {"counterclockwise", "counterclockwise", PartOfSpeech::kAdverb, 0},
        {"counterclockwise", "counterclockwise", PartOfSpeech::kAdjective, 0},
        {"slightly", "slightly", PartOfSpeech::kAdverb, 0},
        {"slightly", "slight", PartOfSpeech::kAdjective, 0},
    };
    std::vector<Target> out;
    const WordNet& wn = WordNet::instance();
    for (const auto& n : names) {
      const auto senses = wn.senses(n.word, n.pos, n.sense + 1);
      if (senses.size() <= n.sense) continue;  // WordNet unavailable: no targets, no readings
      auto it = std::find_if(out.begin(), out.end(), [&](const Target& x) { return x.word == n.target; });
      if (it == out.end()) it = out.insert(out.end(), Target{n.target, {}});
      it->anchors.push_back(senses[n.sense]);
    }
    return out;
  }();
  return t;
}

bool contains(const std::vector<SynsetId>& ids, const SynsetId& id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

// WordNet's similar-to and see-also are symmetric in meaning but stored on one side only.
bool related(const WordSense& a, const WordSense& b) {
  return contains(a.related, b.id) || contains(b.related, a.id);
}

// 2 when the anchor is a direct hypernym, 1 at depth 2, else 0.
int hypernymEvidence(const WordSense& sense, const WordSense& anchor) {
  for (std::size_t d = 0; d < 2 && d < sense.hypernym_ids.size(); ++d) {
    if (contains(sense.hypernym_ids[d], anchor.id)) return d == 0 ? kHypernymScore : 1;
  }
  return 0;
}

// Words a definition opens with that say nothing of its meaning ("to a small degree", "in a
// marginal manner", "toward the front").
bool isFrameWord(const std::string& w) {
  static const std::unordered_set<std::string> frame = {
      "to",     "a",      "an",     "in",   "on",      "at",        "the", "or",    "of",
      "and",    "by",     "with",   "into", "toward",  "towards",   "as",  "very",  "more",
      "manner", "degree", "extent", "way",  "fashion", "direction", "one", "one's", "something"};
  return frame.count(w) > 0;
}

// The head word of a definition: its first word for a verb ("walk leisurely"), the first
// word past the frame for an adverb or adjective ("to a small degree" -> "small").
std::string glossHead(const std::string& gloss, PartOfSpeech pos) {
  for (const auto& w : splitWords(gloss)) {
    std::string word;
    for (char c : w) {
      if ((c >= 'a' && c <= 'z') || c == '\'' || c == '-') word.push_back(c);
    }
    if (word.empty()) continue;
    if (pos == PartOfSpeech::kVerb) return word;
    if (!isFrameWord(word)) return word;
  }
  return {};
}

// The definition's head, in its first sense, means the anchor: it is the anchor, a hyponym of
// it, or similar to it ("small" sense 1 is similar to "slight" sense 1).
int glossEvidence(const WordSense& sense, PartOfSpeech pos, const WordSense& anchor) {
  const std::string head = glossHead(sense.gloss, pos);
  if (head.empty()) return 0;
  const WordNet& wn = WordNet::instance();
  const std::vector<PartOfSpeech> head_pos =
      pos == PartOfSpeech::kVerb ? std::vector<PartOfSpeech>{PartOfSpeech::kVerb}
                                 : std::vector<PartOfSpeech>{PartOfSpeech::kAdjective, PartOfSpeech::kAdverb};
  for (PartOfSpeech p : head_pos) {
    const auto first = wn.senses(head, p, 1);
    if (first.empty() || first[0].id == sense.id) continue;  // a definition naming itself
    const WordSense& h = first[0];
    if (h.id == anchor.id || hypernymEvidence(h, anchor) > 0 || related(h, anchor)) return kGlossScore;
  }
  return 0;
}

int evidence(const WordSense& sense, PartOfSpeech pos, const Target& target) {
  int best = 0;
  for (const auto& anchor : target.anchors) {
    int score = 0;
    if (sense.id == anchor.id) score += kSynonymScore;
    score += hypernymEvidence(sense, anchor);
    if (related(sense, anchor)) score += kRelatedScore;
    score += glossEvidence(sense, pos, anchor);
    best = std::max(best, score);
  }
  return best;
}

}  // namespace

std::optional<MeaningReading> weighMeaning(const std::string& w) {
  const WordNet& wn = WordNet::instance();
  if (!wn.available() || w.size() > WordNet::kMaxWordLength) return std::nullopt;
  // Ordered by target, so that equal scores resolve the same way every time.
  std::map<std::string, int> scores;
  for (PartOfSpeech pos : {PartOfSpeech::kVerb, PartOfSpeech::kAdverb, PartOfSpeech::kAdjective}) {
    for (const auto& sense : wn.senses(w, pos, kMaxSenses)) {
      for (const auto& target : targets()) {
        const int s = evidence(sense, pos, target);
        if (s > 0) scores[target.word] = std::max(scores[target.word], s);
      }
    }
  }
  if (scores.empty()) return std::nullopt;
  MeaningReading best;
  for (const auto& [word, score] : scores) {
    if (score > best.score) {
      best.runner_up = best.score;
      best.target = word;
      best.score = score;
    } else {
      best.runner_up = std::max(best.runner_up, score);
    }
  }
  return best;
}

std::optional<Mapping> readMeaning(const std::string& w, const Vocabulary& vocabulary) {
  const auto reading = weighMeaning(w);
  if (!reading || reading->score < kThreshold || reading->runner_up >= reading->score) return std::nullopt;
  return vocabulary.knownWord(reading->target, WordChange::Method::kMeaning, true);
}

}  // namespace s2t::dlm::text::detail
