#include "dlm/text/src/word_mapper.h"

#include <algorithm>
#include <mutex>

#include "dlm/text/spoken_numbers.h"
#include "dlm/text/src/homophones.h"
#include "dlm/text/src/lexicon.h"
#include "dlm/text/src/meaning_reader.h"
#include "dlm/text/src/spelling.h"
#include "dlm/text/src/wordnet_mapping.h"
#include "dlm/text/wordnet.h"

namespace s2t::dlm::text::detail {
namespace {

// "leftward", "rightwards": a direction with the suffix -ward(s).
std::optional<Mapping> mapDirectionSuffix(const std::string& w, const Vocabulary& vocabulary) {
  for (const std::string suffix : {"wards", "ward"}) {
    if (w.size() <= suffix.size() || w.compare(w.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const std::string stem = vocabulary.canonicalOf(w.substr(0, w.size() - suffix.size()));
    if (isDirection(stem)) return vocabulary.knownWord(stem, WordChange::Method::kLemma, true);
  }
  return std::nullopt;
}

// Words after which the next one belongs to a noun phrase.
bool isDeterminer(const std::string& w) {
  return isOneOf(w, {"the", "a", "an", "my", "your", "his", "her", "our", "their", "this", "that"});
}

// The word at `i` opens a noun phrase: it follows a determiner, and not the "that" of the
// sequence marker "after that" ("after that swivel right" was read "then object right").
bool inNounPhrase(const Words& words, std::size_t i) {
  // "the sterilisation cart is dead ahead": a word right before "is|are" after a determiner and
  // one more word heads the subject, a noun ("cart" was read as a going).
  if (i >= 2 && i + 1 < words.size() && isOneOf(words[i + 1], {"is", "are"}) && isDeterminer(words[i - 2])) return true;
  if (i == 0 || !isDeterminer(words[i - 1])) return false;
  return !(words[i - 1] == "that" && i >= 2 && words[i - 2] == "after");
}

// "travel 8 feet bearing 65 degrees right": an -ing word after the clause's verb and its number
// is no second verb (English joins two verbs of one clause with "and") but a participle that
// says how the motion goes, and WordNet's verb senses ("bear" -> "move") misread it. The clause
// runs back to a comma, "and" or a sequence marker ("followed by rotating right" is a verb).
bool modifiesTheClause(const std::string& w, const Words& mapped) {
  if (w.size() < 5 || w.compare(w.size() - 3, 3, "ing") != 0) return false;
  bool verb = false, number = false;
  for (std::size_t j = mapped.size(); j-- > 0;) {
    const bool marker = std::any_of(sequenceMarkers().begin(), sequenceMarkers().end(),
                                    [&](const Words& m) { return matchesAt(mapped, j, m); });
    if (marker || mapped[j] == "," || mapped[j] == "and") break;
    verb = verb || isMotionVerb(mapped[j]);
    number = number || readDigits(mapped[j]).has_value();
  }
  return verb && number;
}

// WordNet read the word as a verb of motion by one of its senses (not by its spelling or a rule):
// the reading that position in the sentence can overrule.
bool motionVerbBySense(const Mapping& m) {
  using Method = WordChange::Method;
  const bool by_sense = m.method == Method::kSynonym || m.method == Method::kHypernym || m.method == Method::kMeaning;
  return by_sense && !m.to.empty() && isMotionVerb(m.to.front());
}

// "go off at an angle, forward and to your right", "go off to the left 2 m": WordNet's pair
// for a going away ("go off" -> "stop": to cease operating) is no hold when the sentence goes on
// to say where (a way, a side or a number before its end or "then").
bool saysWhereAfter(const Words& words, std::size_t i) {
  for (; i < words.size() && words[i] != kBoundary && words[i] != "then"; ++i) {
    if (isSaidDirection(words[i]) || readDigits(words[i]) || readNumber(words, i)) return true;
  }
  return false;
}

bool holds(const Mapping& m) {
  return m.to.size() == 1 && isOneOf(m.to.front(), {"stop", "stay", "wait", "hold"});
}

// A 2,000-character "word" is reported by its start only.
std::string reported(const std::string& w) {
  return w.size() > WordNet::kMaxWordLength ? w.substr(0, WordNet::kMaxWordLength) + "..." : w;
}

}  // namespace

WordMapper::WordMapper(const StandardizerOptions& options)
    : use_wordnet_(options.use_wordnet),
      spelling_correction_(options.spelling_correction),
      read_meanings_(options.read_meanings),
      keep_unknown_words_(options.keep_unknown_words),
      vocabulary_(options.extra_vocabulary) {}

Mapping WordMapper::computeMapping(const std::string& w) const {
  if (vocabulary_.isKnown(w)) return vocabulary_.knownWord(w, WordChange::Method::kCanonical, false);
  if (w.size() > WordNet::kMaxWordLength) return {};
  if (auto m = mapDirectionSuffix(w, vocabulary_)) return *m;
  if (use_wordnet_) {
    if (auto m = mapByWordNet(w, vocabulary_)) return *m;
  }
  // Spelling before noun classes: a rare WordNet word ("tern") is more likely a typo.
  if (spelling_correction_) {
    if (auto m = correctSpelling(w, vocabulary_, use_wordnet_)) return *m;
  }
  // Sound after spelling and WordNet's motion senses, before meaning: "write" and "feat" are
  // words of their own with no motion sense, what a recogniser writes for "right" and "feet".
  if (auto m = soundAlike(w, vocabulary_)) return *m;
  // Meaning after spelling: "forwrd" is a typo of a known word, not a word to read.
  if (use_wordnet_) {
    if (read_meanings_) {
      if (auto m = readMeaning(w, vocabulary_)) return *m;
    }
    if (auto m = mapByNounClass(w)) return *m;
  }
  return {};
}

// A pair that WordNet lists as one verb ("stay put"); only when the second word is unknown:
// "spin around" must keep its "around".
std::optional<Mapping> WordMapper::mapPair(const std::string& a, const std::string& b) const {
  if (!use_wordnet_ || vocabulary_.isKnown(b)) return std::nullopt;
  const std::string key = a + " " + b;  // single words never contain a space: no clash
  Mapping m = cached(key, [&] { return mapPairByWordNet(key, vocabulary_).value_or(Mapping{}); });
  if (m.to.empty()) return std::nullopt;
  return m;
}

template <typename F>
Mapping WordMapper::cached(const std::string& key, F&& compute) const {
  {
    std::shared_lock<std::shared_mutex> lock(cache_mutex_);
    if (auto it = cache_.find(key); it != cache_.end()) return it->second;
  }
  Mapping m = compute();
  std::unique_lock<std::shared_mutex> lock(cache_mutex_);
  if (cache_.size() > 100000) cache_.clear();  // bounded against adversarial input
  cache_.emplace(key, m);
  return m;
}

Mapping WordMapper::map(const std::string& w) const {
  return cached(w, [&] { return computeMapping(w); });
}

Mapping WordMapper::mapInNounPhrase(const std::string& w) const {
  const Mapping m = map(w);
  if (!motionVerbBySense(m)) return m;
  // " " cannot occur inside a word: the key never clashes with a word's own.
  return cached(" noun " + w, [&] { return use_wordnet_ ? mapByNounClass(w).value_or(Mapping{}) : Mapping{}; });
}

Words WordMapper::mapWords(const Words& words, StandardizedCommand& out) const {
  Words mapped;
  mapped.reserve(words.size());
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& w = words[i];
    if (w == kBoundary || w == "," || readDigits(w)) {
      mapped.push_back(w);
      continue;
    }
    std::optional<Mapping> pair;
    if (i + 1 < words.size()) pair = mapPair(w, words[i + 1]);
    if (pair && holds(*pair) && saysWhereAfter(words, i + 2)) pair.reset();
    if (pair) {
      out.changes.push_back({w + " " + words[i + 1], join(pair->to), pair->method});
      mapped.insert(mapped.end(), pair->to.begin(), pair->to.end());
      ++i;
      continue;
    }
    Mapping m = inNounPhrase(words, i) ? mapInNounPhrase(w) : map(w);
    if (motionVerbBySense(m) && modifiesTheClause(w, mapped)) m = Mapping{};
    if (m.to.empty()) {
      out.unknown_words.push_back(reported(w));
      if (keep_unknown_words_) mapped.push_back(w);
      continue;
    }
    if (m.changed) out.changes.push_back({w, join(m.to), m.method});
    mapped.insert(mapped.end(), m.to.begin(), m.to.end());
  }
  return mapped;
}

}  // namespace s2t::dlm::text::detail
