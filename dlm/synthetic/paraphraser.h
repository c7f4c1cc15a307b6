#pragma once
// Semantic augmentation: K paraphrases of a command that keep its meaning.
//
// Contract: paraphrase() takes one command as text (any leader's, or a
// person's) and returns exactly K strings, each labelled downstream with the
// trajectory of the original, so no rewrite may change the motion: direction
// words (left/right/forward/back/clockwise/...) and negations are never
// touched, and every number keeps its value in SI (metres or degrees).
// Rewrites: WordNet synonyms of motion verbs and adverbs (dlm/text/wordnet.h, in
// their motion senses only), reordering (direction <-> distance, "please",
// sequence connectors), number and unit rewrites ("2 meters" <-> "two meters"
// <-> "200 centimeters", feet <-> inches, only when the value stays exact),
// contractions, filler added or removed, casing. Paraphrases are distinct from
// each other and from the original while the rewrites allow; a command with
// fewer variants repeats some (the count stays K). The same (text, seed) gives
// the same paraphrases. A Paraphraser is immutable after construction and safe
// to share between threads.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace s2t::dlm::synthetic {

/// Options of the augmentation.
struct ParaphraseConfig {
  int count = 30;  ///< K paraphrases per command
  /// Whole words a paraphrase must never contain (e.g. the test leaders'
  /// held-out words, so that augmentation does not leak them into training).
  std::vector<std::string> forbidden_words;
};

/// A number said in a command, in SI: what every paraphrase must keep.
struct SpokenQuantity {
  enum class Kind { Length, Angle, Bare };  ///< metres, degrees, or no unit
  Kind kind = Kind::Bare;
  double value = 0;  ///< metres for Length, degrees for Angle, the number for Bare
};

class Paraphraser {
 public:
  explicit Paraphraser(ParaphraseConfig config = {});
  ~Paraphraser();
  Paraphraser(Paraphraser&&) noexcept;
  Paraphraser& operator=(Paraphraser&&) noexcept;

  /// Exactly config.count paraphrases of `command`.
  std::vector<std::string> paraphrase(const std::string& command, std::uint64_t seed) const;

  /// The numbers of a command in order, in SI (digits, words, "half a meter",
  /// "a meter", units attached or apart). Used by the tests and by checks.
  static std::vector<SpokenQuantity> quantities(const std::string& command);

  /// The direction and negation words of a command in order (what no rewrite changes).
  static std::vector<std::string> protectedWords(const std::string& command);

  /// The synonyms the paraphraser may use for `word` (WordNet's, filtered).
  std::vector<std::string> synonymsOf(const std::string& word) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace s2t::dlm::synthetic
