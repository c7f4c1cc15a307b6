// WordNet: a small, thread-safe view of the Princeton WordNet 3.0 database.
//
// Contract
// - Inputs are single words or multi-word expressions in ASCII; case is folded and spaces are
//   written as WordNet's underscores internally. Words longer than kMaxWordLength characters or
//   containing characters outside [a-z0-9 '._-] are treated as unknown (WordNet's C library
//   copies words into fixed-size buffers, so they are never handed to it).
// - Outputs are lower-case words with spaces between the parts of a multi-word expression
//   ("go forward"), in WordNet's sense order (most frequent sense first), without duplicates.
// - The database is opened once, by the first call to instance() (wninit()); the search path is
//   WordNet's own (WNSEARCHDIR, else Debian's /usr/share/wordnet). When it cannot be opened,
//   available() is false and every query answers "unknown" (empty results): never a crash.
// - Thread-safety: every member is const and may be called from any thread. The WordNet C
//   library keeps global state, so all calls into it are serialised by one mutex; results are
//   cached (bounded) so that repeated look-ups cost a hash-map probe.
// - Ownership: results are returned by value; nothing of the C library escapes this interface.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace s2t::dlm::text {

/// The four WordNet parts of speech (values match wn.h's NOUN..ADV).
enum class PartOfSpeech { kNoun = 1, kVerb = 2, kAdjective = 3, kAdverb = 4 };

/// Identity of a synset: words are shared by many senses, so "is this the same meaning" is
/// only answered by the synset itself (its part of speech and place in WordNet's data file).
struct SynsetId {
  int pos = 0;       ///< a PartOfSpeech value; 0 for none
  long offset = -1;  ///< byte offset in the part of speech's data file
  bool operator==(const SynsetId& o) const { return pos == o.pos && offset == o.offset; }
  bool operator!=(const SynsetId& o) const { return !(*this == o); }
};

/// One sense (synset) of a word: the words it shares the sense with, its hypernyms, its
/// definition and the senses WordNet says are near it.
struct WordSense {
  std::vector<std::string> synonyms;  ///< words of the synset, the query word included
  /// hypernyms[d] holds the words of the hypernym synsets at depth d + 1 (nearest first).
  std::vector<std::vector<std::string>> hypernyms;
  SynsetId id;
  std::vector<std::vector<SynsetId>> hypernym_ids;  ///< same levels as `hypernyms`
  std::string gloss;                                ///< the definition, lower case, without its example sentences
  /// Similar-to and also-see synsets, and the adjective the word is derived from (pertainym,
  /// for this word of the synset only): one step, in WordNet's order.
  std::vector<SynsetId> related;
  /// Times this sense of the word was seen in WordNet's tagged corpus (Semcor): how common
  /// the sense is, compared with the word's other senses; 0 for untagged senses.
  int tagged = 0;
  /// WordNet's lexicographer file of the sense (lexnames: 38 is verb.motion, 2 adj.all, ...).
  int lexicographer_file = -1;
};

/// How an unknown word was found related to a known one (see WordNet::relate()).
struct WordRelation {
  enum class Kind { kSynonym, kHypernym };
  std::string known;  ///< the known word or expression that matched
  Kind kind = Kind::kSynonym;
  PartOfSpeech pos = PartOfSpeech::kVerb;
  std::size_t sense = 0;  ///< index of the sense that matched (0 = most frequent)
  std::size_t depth = 0;  ///< 0 for a synonym, hypernym depth (1, 2, ...) otherwise
};

/// Limits of WordNet::relate().
struct RelateOptions {
  std::size_t max_senses = 4;      ///< only the most frequent senses: rare ones mislead
  std::size_t hypernym_depth = 2;  ///< 0 = synonyms only
  /// Parts of speech searched, in this order; nouns are searched for synonyms only because
  /// noun hypernym chains (object, whole, entity) relate everything to everything.
  std::vector<PartOfSpeech> order = {PartOfSpeech::kVerb, PartOfSpeech::kAdverb, PartOfSpeech::kAdjective,
                                     PartOfSpeech::kNoun};
};

/// Process-wide access to the WordNet database (see the contract above).
class WordNet {
 public:
  /// Longest word handed to the C library.
  static constexpr std::size_t kMaxWordLength = 64;
  /// Deepest hypernym level kept in WordSense (deep enough to reach "physical object" from
  /// most concrete nouns).
  static constexpr std::size_t kMaxHypernymDepth = 12;

  /// The single instance; opens the database on first use.
  static const WordNet& instance();

  /// True when the database was opened.
  bool available() const;
  /// A one-line description of the database state (for logs and error messages).
  std::string describe() const;

  /// True when `word` (as written, not inflected) is an entry of `pos`.
  bool contains(const std::string& word, PartOfSpeech pos) const;
  /// True when `word` or one of its base forms is an entry of any part of speech.
  bool knows(const std::string& word) const;
  /// Base forms of an inflected word (morphstr): "moving" -> {"move"}, "feet" -> {"foot"}.
  /// Contains `word` itself when it is already an entry; empty when WordNet does not know it.
  std::vector<std::string> baseForms(const std::string& word, PartOfSpeech pos) const;
  /// The first base form, or `word` unchanged when there is none.
  std::string lemma(const std::string& word, PartOfSpeech pos) const;
  /// Senses of `word` (its base form is used when it is inflected), most frequent first;
  /// `max_senses` = 0 means all.
  std::vector<WordSense> senses(const std::string& word, PartOfSpeech pos, std::size_t max_senses = 0) const;
  /// Synonyms over the first `max_senses` senses (0 = all), sense order, `word` excluded.
  std::vector<std::string> synonyms(const std::string& word, PartOfSpeech pos, std::size_t max_senses = 0) const;
  /// Hypernyms up to `depth` levels over the first `max_senses` senses, nearest first.
  std::vector<std::string> hypernyms(const std::string& word, PartOfSpeech pos, std::size_t depth = 1,
                                     std::size_t max_senses = 0) const;
  /// Number of tagged (observed in the Semcor corpus) senses: a frequency proxy, 0 for rare
  /// words such as "tern".
  int taggedCount(const std::string& word, PartOfSpeech pos) const;
  /// The first known word related to `word`: per part of speech in `options.order`, first a
  /// synonym in any of the first senses, then hypernyms level by level. `is_known` decides
  /// what counts as known (it may accept multi-word expressions such as "move back").
  std::optional<WordRelation> relate(const std::string& word, const std::function<bool(const std::string&)>& is_known,
                                     const RelateOptions& options = {}) const;

  ~WordNet();
  WordNet(const WordNet&) = delete;
  WordNet& operator=(const WordNet&) = delete;

 private:
  WordNet();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace s2t::dlm::text
