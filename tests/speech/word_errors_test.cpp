#include "speech/word_errors.h"

#include <gtest/gtest.h>

namespace s2t::speech {
namespace {

TEST(WordErrors, CountsEachKindOfEdit) {
  const WordErrors e = wordErrors(splitWords("move forward three meters"), splitWords("move four three meters please"));
  EXPECT_EQ(e.substitutions, 1u);
  EXPECT_EQ(e.insertions, 1u);
  EXPECT_EQ(e.deletions, 0u);
  EXPECT_EQ(e.reference_words, 4u);
  EXPECT_DOUBLE_EQ(e.rate(), 0.5);
  const WordErrors lost = wordErrors(splitWords("turn left"), {});
  EXPECT_EQ(lost.deletions, 2u);
  EXPECT_DOUBLE_EQ(lost.rate(), 1.0);
}

TEST(WordErrors, ASetRateIsEditsOverWordsNotAMeanOfRates) {
  WordErrors total;
  total.add(wordErrors(splitWords("go"), splitWords("no")));                                        // 1 of 1
  total.add(wordErrors(splitWords("go forward two meters"), splitWords("go forward two meters")));  // 0 of 4
  EXPECT_DOUBLE_EQ(total.rate(), 0.2);
}

}  // namespace
}  // namespace s2t::speech
