#pragma once
// Private to dlm/text: every word of a command mapped onto the vocabulary.
//
// Contract: mapWords() maps each word, first match wins: a known word to its canonical form
// ("go" -> "move"); a "-ward(s)" direction ("leftward" -> "left"); WordNet (lemmas, verb and
// adverb synonyms/hypernyms, two-word verbs such as "stay put"); spelling correction; a word that
// sounds as a vocabulary word (src/homophones.h: "write" -> "right"); the meaning reader (src/meaning_reader.h);
// WordNet noun classes. A word right after a determiner ("the exit", "my charging station") heads or modifies a noun: a
// motion verb found through WordNet's senses (synonym, hypernym, meaning) is not taken there, only the word's noun
// class; nor is it for a word before "is|are" two after a determiner ("the sterilisation cart is ...": the subject's
// noun). An -ing word that WordNet reads as a verb of motion, after a verb and a number of its own clause
// ("move 8 ft bearing 65 deg right"), is a participle, not the clause's verb: it has no mapping.
// A two-word verb that WordNet reads as a hold ("go off" -> "stop") is not taken when its sentence
// goes on to say a way, a side or a number ("go off to the left 2 m"): its words map one by one.
// Digits, "," and kBoundary pass unchanged. A word with no
// mapping is listed in out.unknown_words and dropped (kept when options.keep_unknown_words); every mapping that changed
// a word is listed in out.changes. Mappings are cached (bounded); the cache is guarded by a shared mutex, so mapWords()
// may be called from many threads at once.

#include <optional>
#include <shared_mutex>
#include <string>
#include <unordered_map>

#include "dlm/text/src/vocabulary.h"
#include "dlm/text/src/words.h"
#include "dlm/text/standardizer.h"

namespace s2t::dlm::text::detail {

class WordMapper {
 public:
  explicit WordMapper(const StandardizerOptions& options);

  Words mapWords(const Words& words, StandardizedCommand& out) const;
  const Vocabulary& vocabulary() const { return vocabulary_; }

 private:
  Mapping map(const std::string& w) const;
  Mapping computeMapping(const std::string& w) const;
  /// map(w), for a word in a noun phrase: no motion verb by a WordNet sense.
  Mapping mapInNounPhrase(const std::string& w) const;
  std::optional<Mapping> mapPair(const std::string& a, const std::string& b) const;
  template <typename F>
  Mapping cached(const std::string& key, F&& compute) const;

  bool use_wordnet_;
  bool spelling_correction_;
  bool read_meanings_;
  bool keep_unknown_words_;
  Vocabulary vocabulary_;
  mutable std::shared_mutex cache_mutex_;
  mutable std::unordered_map<std::string, Mapping> cache_;
};

}  // namespace s2t::dlm::text::detail
