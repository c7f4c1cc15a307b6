// Word errors of a transcript against what was said: the alignment behind the word error rate.
//
// Contract
// - wordErrors() aligns `heard` to `said` by the minimum number of substitutions, deletions and
//   insertions (Levenshtein over words, each edit costing one); ties prefer substitutions.
// - The word error rate of a set is the sum of its edits over the sum of its reference words
//   (WordErrors::add, then rate()), not the mean of per-utterance rates.
// - Pure: thread-safe.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace s2t::speech {

struct WordErrors {
  std::size_t substitutions = 0;
  std::size_t deletions = 0;
  std::size_t insertions = 0;
  std::size_t reference_words = 0;

  std::size_t edits() const { return substitutions + deletions + insertions; }
  /// Edits per reference word (0 for no reference words).
  double rate() const { return reference_words ? double(edits()) / reference_words : 0.0; }
  void add(const WordErrors& other);
};

/// The edits that turn `said` into `heard`.
WordErrors wordErrors(const std::vector<std::string>& said, const std::vector<std::string>& heard);

/// `text` split at spaces.
std::vector<std::string> splitWords(const std::string& text);

}  // namespace s2t::speech
