// Standardizer: free text of a motion command -> canonical text plus numeric slots.
//
// Contract
// - Input: any bytes (UTF-8 expected). Output: a StandardizedCommand, always; ordinary bad text
//   (empty, whitespace, nonsense, huge, non-ASCII, invalid UTF-8) is answered with a status and
//   a message, never an exception.
// - It only normalises words; it never computes a goal or a trajectory (the model's job).
//   What it does, in order: folds case and punctuation (a sentence end or ';' is a boundary);
//   maps a few non-ASCII characters ("°" -> deg, curly quotes, dashes) and drops the rest;
//   drops terminal escape sequences ("\x1b[31m" is formatting, not "31 m") and control bytes;
//   expands contractions; maps every word to the vocabulary, first match wins: canonical
//   synonyms (go -> move), "-ward" directions (leftward -> left), WordNet lemmas (turning ->
//   turn), for a word said mostly as a noun or adjective its synonym that is a direction
//   (rear -> back), WordNet verb/adverb synonyms and hypernyms (rotate -> turn, retreat -> "move back",
//   onward -> forward; two-word WordNet verbs such as "stay put"), spelling correction against
//   the vocabulary (forwrd -> forward; never for a common English word), a word pronounced as
//   a direction, unit or motion verb is (write -> right, feat -> feet; the CMU dictionary),
//   the meaning reader
//   (a word no table names, read by its WordNet senses, definitions and their relations:
//   contraclockwise -> counterclockwise; only on clear evidence, because a wrong motion is
//   worse than a dropped word), and finally WordNet noun classes by the noun's common senses
//   only (crate -> object, friend -> person, smidge -> bit; not "direction" or "hand", whose
//   rare senses are an object and a person); words with no mapping are dropped and listed.
//   Then it removes filler and politeness ("um", "please", "hey robot", "could you"); parses
//   numbers in digits and words ("2.5", "two and a half", "a hundred and twenty", "one point
//   five", "half a meter", "a meter") into slots, dropping a hedge before one ("about 3 m" is
//   3 m); converts units (metres,
//   centimetres, feet, inches, yards, degrees, radians); splits sequences on "then", "and
//   then", "after that", ... and on "and" or "," before a new motion verb.
// - Status: kOk when a motion word (verb, direction) or a unit remains; kEmpty when nothing
//   but filler/punctuation was said; kNotAMotion otherwise ("banana purple"); kUnplacedGoal
//   when a part goes to a place it names but says neither how far nor which way ("go to the
//   kitchen", "come here": no map names it, and guessing 1 m ahead would be a silent wrong path).
// - Canonical text: lower-case ASCII words separated by single spaces. Every number becomes the
//   word kNumberToken ("<num>"), followed by its canonical unit word: "m" for distances, "deg"
//   for angles, nothing for a bare count. Vague quantities ("a couple of", "a few", "a little",
//   "a bit", "slightly") stay words. Segments of a sequence are joined with " then ".
// - Units of slot values: metres for distances, radians for angles, the number for counts.
// - Work is capped: at most Options::max_chars bytes and Options::max_words words are read;
//   beyond that the result says `truncated` and the message tells the limits.
// - Thread-safety: standardize() is const and safe to call from many threads at once; word
//   look-ups (WordNet, spelling) are cached inside, guarded by a shared mutex.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dlm/text/spoken_numbers.h"  // QuantityKind

namespace s2t::dlm::text {

/// One number of the command, in the order it appears in the canonical text.
struct NumericSlot {
  double value = 0.0;  ///< metres (distance), radians (angle), the number (count)
  QuantityKind kind = QuantityKind::kCount;
  double spoken = 0.0;      ///< the number as said, before unit conversion
  std::string spoken_unit;  ///< unit as canonicalised before conversion ("ft", "cm", "deg"...)
  std::size_t segment = 0;  ///< index of the sequence segment holding it
};

/// Overall answer of the standardizer.
enum class StandardizeStatus {
  kOk,          ///< at least one motion word remained
  kEmpty,       ///< nothing but whitespace, punctuation, symbols or filler
  kNotAMotion,  ///< words remained, but none with a motion meaning ("banana purple")
  /// A going to a place the words name but do not place ("go to the kitchen", "come here"): the
  /// robot cannot find it; the message asks where. Segments and text are filled as for kOk.
  kUnplacedGoal,
};

/// How one input word became a vocabulary word (kept for inspection and tests). kMeaning is a
/// word no table lists, read by what WordNet says it means: it is the least certain method,
/// so a caller can tell a learnt word from a guessed one.
struct WordChange {
  /// kSound: a word said as a vocabulary word sounds ("write" for right), by pronunciation.
  enum class Method { kCanonical, kLemma, kSynonym, kHypernym, kSpelling, kMeaning, kSound };
  std::string from;
  std::string to;  ///< may be several words ("move back")
  Method method = Method::kCanonical;
};

/// The result of Standardizer::standardize().
struct StandardizedCommand {
  StandardizeStatus status = StandardizeStatus::kEmpty;
  std::string message;                     ///< why, for any status but kOk, and any warning
  std::string text;                        ///< canonical text, segments joined with " then "
  std::vector<std::string> segments;       ///< canonical text of each part of a sequence
  std::vector<NumericSlot> slots;          ///< one per kNumberToken in `text`, in order
  std::vector<std::string> unknown_words;  ///< words with no mapping (dropped unless kept)
  std::vector<WordChange> changes;         ///< non-trivial word mappings, in input order
  bool truncated = false;                  ///< input exceeded max_chars or max_words
  bool non_ascii = false;                  ///< non-ASCII characters were mapped or dropped
  bool invalid_utf8 = false;               ///< bytes that are not UTF-8 were dropped

  /// True when the command has a motion meaning.
  bool ok() const { return status == StandardizeStatus::kOk; }
};

/// Human-readable name of a status ("ok", "empty", "not a motion").
const char* toString(StandardizeStatus status);

/// Configuration of a Standardizer.
struct StandardizerOptions {
  std::size_t max_chars = 2000;  ///< bytes read; the rest is ignored (truncated = true)
  std::size_t max_words = 64;    ///< words kept after splitting (filler not counted); the rest ignored
  bool use_wordnet = true;       ///< lemmas and synonym/hypernym mapping
  /// The meaning reader (needs use_wordnet); off only to measure what it changes.
  bool read_meanings = true;
  bool spelling_correction = true;
  bool keep_unknown_words = false;  ///< keep unmapped words in the text instead of dropping
  /// Extra known words (e.g. the tokenizer's training vocabulary): kept as they are and used
  /// as spelling targets. Special tokens ("[PAD]", "<num>") are ignored.
  std::vector<std::string> extra_vocabulary;
};

/// Text -> canonical text and slots (see the contract above).
class Standardizer {
 public:
  /// The word that stands for each number in canonical text.
  static constexpr const char* kNumberToken = "<num>";

  explicit Standardizer(StandardizerOptions options = {});
  ~Standardizer();
  Standardizer(Standardizer&&) noexcept;
  Standardizer& operator=(Standardizer&&) noexcept;

  /// Standardizes one command. Never throws for bad text (only std::bad_alloc may escape).
  /// A moved-from Standardizer may only be assigned to or destroyed.
  StandardizedCommand standardize(std::string_view text) const;

  /// True when `word` is a vocabulary word (built-in or extra), before any mapping.
  bool isKnown(const std::string& word) const;
  /// True when `word` is a canonical word with a motion meaning (verb, direction, stop...).
  static bool isMotionWord(const std::string& word);
  /// The built-in vocabulary the standardizer maps into, canonical words and their variants.
  static const std::vector<std::string>& builtinVocabulary();
  /// The options in force.
  const StandardizerOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace s2t::dlm::text
