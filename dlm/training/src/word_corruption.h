#pragma once
// What the trainer does to a command's tokens so the network learns to read what is left of
// words the standardizer could not read, or that a speaker or a speech front end lost.
//
// Contract
// - A row is one encoded command: `ids`, `numeric` and `attention` of `capacity` tokens, the
//   first `length` real ([CLS], words, [SEP]s), the rest padding. Words are the ids from
//   Tokenizer::kNum on (a number counts); the special tokens are never touched.
// - In order: each word becomes [UNK] with probability `unknown_replace`; with probability
//   `word_dropout` one word, chosen uniformly, is removed and the row closes up (a row keeps
//   at least one word); with probability `unknown_insert` an [UNK] is put after [CLS] at a
//   uniform place before the last token, when the row has room.
// - `length` is updated. Deterministic in `rng`; a probability of 0 draws nothing from it, so
//   a setting left at 0 does not change the draws of the others.

#include <cstdint>

#include "core/random.h"

namespace s2t::dlm::training {

struct WordCorruption {
  double unknown_replace = 0.0;  ///< per word
  double word_dropout = 0.0;     ///< per command
  double unknown_insert = 0.0;   ///< per command

  bool any() const { return unknown_replace > 0 || word_dropout > 0 || unknown_insert > 0; }
};

/// A view of one encoded row (pointers into the trainer's tensors).
struct TokenRow {
  std::int64_t* ids;
  float* numeric;
  std::int64_t* attention;
  std::int64_t capacity;
  std::int64_t length;
};

/// Applies `c` to `row` in place (contract above).
void corruptWords(TokenRow& row, const WordCorruption& c, core::SplitMix64& rng);

}  // namespace s2t::dlm::training
