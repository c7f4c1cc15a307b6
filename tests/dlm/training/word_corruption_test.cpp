// The trainer's word corruption: a dropped word is a word (never [CLS] or [SEP]) and the row
// closes up; every setting at 0 leaves a row and the random draws alone; replacement and
// insertion as the contract says.

#include "dlm/training/src/word_corruption.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "dlm/text/tokenizer.h"

namespace s2t::dlm::training {
namespace {

using text::Tokenizer;

/// [CLS] w1 .. wn [SEP] in a row of `capacity`; words are ids 10, 11, ... and numbers have a value.
struct Row {
  std::vector<std::int64_t> ids, attention;
  std::vector<float> numeric;
  TokenRow view;
  Row(std::vector<std::int64_t> tokens, std::int64_t capacity)
      : ids(tokens), attention(tokens.size(), 1), numeric(tokens.size(), 0.0f) {
    ids.resize(capacity, Tokenizer::kPad), attention.resize(capacity, 0), numeric.resize(capacity, 0.0f);
    for (std::size_t j = 0; j < tokens.size(); ++j)
      if (ids[j] == Tokenizer::kNum) numeric[j] = 5.0f;
    view = {ids.data(), numeric.data(), attention.data(), capacity, std::int64_t(tokens.size())};
  }
  std::vector<std::int64_t> real() const { return {ids.begin(), ids.begin() + view.length}; }
};

const std::vector<std::int64_t> kCommand{Tokenizer::kCls, 10, 11, Tokenizer::kNum, 12, Tokenizer::kSep};

TEST(WordCorruption, ADroppedWordIsAWordAndTheRowClosesUp) {
  std::set<std::int64_t> dropped;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Row row(kCommand, 8);
    core::SplitMix64 rng(seed);
    corruptWords(row.view, {0.0, 1.0, 0.0}, rng);
    ASSERT_EQ(row.view.length, 5);
    const auto r = row.real();
    EXPECT_EQ(r.front(), Tokenizer::kCls);
    EXPECT_EQ(r.back(), Tokenizer::kSep);
    EXPECT_EQ(row.attention[5], 0);
    EXPECT_EQ(row.ids[5], Tokenizer::kPad);
    for (std::int64_t w : kCommand)
      if (std::count(r.begin(), r.end(), w) == 0) dropped.insert(w);
    // The number's value moves with its token.
    for (std::size_t j = 0; j < r.size(); ++j) EXPECT_EQ(row.numeric[j], r[j] == Tokenizer::kNum ? 5.0f : 0.0f);
  }
  EXPECT_EQ(dropped, (std::set<std::int64_t>{10, 11, Tokenizer::kNum, 12}));  // each word, and only words
}

TEST(WordCorruption, AOneWordCommandKeepsItsWord) {
  Row row({Tokenizer::kCls, 10, Tokenizer::kSep}, 4);
  core::SplitMix64 rng(3);
  corruptWords(row.view, {0.0, 1.0, 0.0}, rng);
  EXPECT_EQ(row.real(), (std::vector<std::int64_t>{Tokenizer::kCls, 10, Tokenizer::kSep}));
}

TEST(WordCorruption, SettingsAtZeroChangeNothingAndDrawNothing) {
  Row row(kCommand, 8);
  core::SplitMix64 rng(7), untouched(7);
  corruptWords(row.view, {}, rng);
  EXPECT_EQ(row.real(), kCommand);
  EXPECT_EQ(rng.next(), untouched.next());
}

TEST(WordCorruption, ReplacementSparesNumbersAndInsertionNeedsRoom) {
  Row row(kCommand, 8);
  core::SplitMix64 rng(1);
  corruptWords(row.view, {1.0, 0.0, 0.0}, rng);
  EXPECT_EQ(row.real(), (std::vector<std::int64_t>{Tokenizer::kCls, Tokenizer::kUnk, Tokenizer::kUnk, Tokenizer::kNum,
                                                   Tokenizer::kUnk, Tokenizer::kSep}));
  Row full(kCommand, 6);
  corruptWords(full.view, {0.0, 0.0, 1.0}, rng);
  EXPECT_EQ(full.real(), kCommand);
  Row roomy(kCommand, 8);
  corruptWords(roomy.view, {0.0, 0.0, 1.0}, rng);
  ASSERT_EQ(roomy.view.length, 7);
  EXPECT_EQ(std::count(roomy.ids.begin(), roomy.ids.end(), Tokenizer::kUnk), 1);
  EXPECT_NE(roomy.ids[0], Tokenizer::kUnk);
  EXPECT_EQ(roomy.ids[6], Tokenizer::kSep);
}

}  // namespace
}  // namespace s2t::dlm::training
