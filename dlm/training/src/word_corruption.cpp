#include "dlm/training/src/word_corruption.h"

#include <vector>

#include "dlm/text/tokenizer.h"

namespace s2t::dlm::training {
namespace {

using text::Tokenizer;

void replaceByUnknown(TokenRow& row, double p, core::SplitMix64& rng) {
  for (std::int64_t j = 1; j < row.length; ++j)
    if (row.ids[j] > Tokenizer::kNum && rng.chance(p)) row.ids[j] = Tokenizer::kUnk;
}

void dropWord(TokenRow& row, core::SplitMix64& rng) {
  std::vector<std::int64_t> words;
  for (std::int64_t j = 1; j < row.length; ++j)
    if (row.ids[j] >= Tokenizer::kNum) words.push_back(j);
  if (words.size() < 2) return;
  const std::int64_t gone = words[rng.below(words.size())];
  for (std::int64_t j = gone; j + 1 < row.length; ++j) row.ids[j] = row.ids[j + 1], row.numeric[j] = row.numeric[j + 1];
  --row.length;
  row.ids[row.length] = Tokenizer::kPad, row.numeric[row.length] = 0.0f, row.attention[row.length] = 0;
}

void insertUnknown(TokenRow& row, core::SplitMix64& rng) {
  const std::int64_t at = 1 + std::int64_t(rng.below(std::size_t(row.length - 1)));
  for (std::int64_t j = row.length; j > at; --j)
    row.ids[j] = row.ids[j - 1], row.numeric[j] = row.numeric[j - 1], row.attention[j] = 1;
  row.ids[at] = Tokenizer::kUnk, row.numeric[at] = 0.0f;
  ++row.length;
}

}  // namespace

void corruptWords(TokenRow& row, const WordCorruption& c, core::SplitMix64& rng) {
  if (c.unknown_replace > 0) replaceByUnknown(row, c.unknown_replace, rng);
  if (c.word_dropout > 0 && rng.chance(c.word_dropout)) dropWord(row, rng);
  if (row.length < 2 || row.length >= row.capacity || c.unknown_insert <= 0 || !rng.chance(c.unknown_insert)) return;
  insertUnknown(row, rng);
}

}  // namespace s2t::dlm::training
