#include "dlm/text/spoken_numbers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace s2t::dlm::text {
namespace {

using Words = std::vector<std::string>;

Words split(const std::string& s) {
  Words out;
  std::size_t start = 0;
  while (start < s.size()) {
    std::size_t sp = s.find(' ', start);
    if (sp == std::string::npos) sp = s.size();
    if (sp > start) out.push_back(s.substr(start, sp - start));
    start = sp + 1;
  }
  return out;
}

TEST(SpokenNumbers, ReadsNumberWordsWithDecimalsAndUnit) {
  const Words w = split("twenty one point five meters");
  const auto n = readNumber(w, 0);
  ASSERT_TRUE(n.has_value());
  EXPECT_DOUBLE_EQ(n->value, 21.5);
  EXPECT_EQ(n->end, 4u);
  const auto unit = readUnit(w[n->end]);
  ASSERT_TRUE(unit.has_value());
  EXPECT_EQ(*unit, SpokenUnit::kMetre);
  EXPECT_EQ(unitInfo(*unit).symbol, "m");
  EXPECT_EQ(unitInfo(*unit).kind, QuantityKind::kDistance);
  EXPECT_DOUBLE_EQ(unitInfo(*unit).factor, 1.0);
}

TEST(SpokenNumbers, ReadsHundredsThousandsAndTails) {
  EXPECT_DOUBLE_EQ(readNumber(split("a hundred and twenty"), 0)->value, 120.0);
  EXPECT_DOUBLE_EQ(readNumber(split("two thousand three hundred"), 0)->value, 2300.0);
  EXPECT_DOUBLE_EQ(readNumber(split("two and a quarter"), 0)->value, 2.25);
  EXPECT_DOUBLE_EQ(readNumber(split("point two five"), 0)->value, 0.25);
  EXPECT_DOUBLE_EQ(readNumber(split("2 1/2"), 0)->value, 2.5);
  // "one two" is two numbers: the first ends after one word.
  EXPECT_EQ(readNumber(split("one two"), 0)->end, 1u);
  EXPECT_FALSE(readNumber(split("left"), 0).has_value());
}

TEST(SpokenNumbers, HundredsSaidWithoutTheWordHundred) {
  // "turn left one eighty", "one thirty five": as people say angles (read 1 and 80 before).
  EXPECT_DOUBLE_EQ(readNumber(split("one eighty"), 0)->value, 180.0);
  const auto n = readNumber(split("one thirty five degrees"), 0);
  ASSERT_TRUE(n.has_value());
  EXPECT_DOUBLE_EQ(n->value, 135.0);
  EXPECT_EQ(n->end, 3u);
  // Only after "one" (an angle of a turn is at most 180): "three thirty degrees" is 3 m at 30
  // degrees in the leaders' words, "twenty thirty", "zero twenty", "twelve thirty" stay apart.
  EXPECT_EQ(readNumber(split("three thirty degrees"), 0)->end, 1u);
  EXPECT_EQ(readNumber(split("twenty thirty"), 0)->end, 1u);
  EXPECT_EQ(readNumber(split("zero twenty"), 0)->end, 1u);
  EXPECT_EQ(readNumber(split("twelve thirty"), 0)->end, 1u);
  EXPECT_EQ(readNumber(split("one two"), 0)->end, 1u);
}

TEST(SpokenNumbers, ReadsAHalfAndImplicitQuantities) {
  double value = 3.0;
  EXPECT_EQ(readFractionTail(split("and a half"), 0, value), 3u);
  EXPECT_DOUBLE_EQ(value, 3.5);
  const auto half = readImplicitQuantity(split("half a meter"), 0);
  ASSERT_TRUE(half.has_value());
  EXPECT_DOUBLE_EQ(half->value, 0.5);
  EXPECT_EQ(half->end, 2u);  // the unit word's index
  const auto one = readImplicitQuantity(split("a metre"), 0);
  ASSERT_TRUE(one.has_value());
  EXPECT_DOUBLE_EQ(one->value, 1.0);
  EXPECT_FALSE(readImplicitQuantity(split("a half"), 0).has_value());  // no unit: not a quantity
  // Quarters, counted or not ("a quarter meter" went 2.6 m, "three quarters of a meter" 1.4).
  for (const auto& [said, value] : std::vector<std::pair<const char*, double>>{{"a quarter of a meter", 0.25},
                                                                               {"quarter of a metre", 0.25},
                                                                               {"a quarter meter", 0.25},
                                                                               {"three quarters of a meter", 0.75},
                                                                               {"one quarter foot", 0.25}}) {
    const auto q = readImplicitQuantity(split(said), 0);
    ASSERT_TRUE(q.has_value()) << said;
    EXPECT_DOUBLE_EQ(q->value, value) << said;
    EXPECT_TRUE(readUnit(split(said)[q->end]).has_value()) << said;  // ends at the unit
  }
  EXPECT_FALSE(readImplicitQuantity(split("quarters of a meter"), 0).has_value());  // "quarters" needs its count
  EXPECT_FALSE(readImplicitQuantity(split("a quarter turn"), 0).has_value());
}

TEST(SpokenNumbers, ReadsFeetAndDegrees) {
  const Words w = split("three feet");
  const auto n = readNumber(w, 0);
  ASSERT_TRUE(n.has_value());
  EXPECT_DOUBLE_EQ(n->value, 3.0);
  const auto unit = readUnit(w[n->end]);
  ASSERT_TRUE(unit.has_value());
  EXPECT_EQ(*unit, SpokenUnit::kFoot);
  EXPECT_NEAR(n->value * unitInfo(*unit).factor, 0.9144, 1e-12);
  EXPECT_NEAR(unitInfo(*readUnit("degrees")).factor * 180.0, 3.14159265358979323846, 1e-12);
  EXPECT_EQ(unitInfo(*readUnit("degree")).kind, QuantityKind::kAngle);
}

TEST(SpokenNumbers, InformalSpellingsOnlyWhenAsked) {
  EXPECT_EQ(readUnit("mtrs"), SpokenUnit::kMetre);
  EXPECT_FALSE(readUnit("mtrs", /*informal_too=*/false).has_value());
  EXPECT_EQ(readUnit("cm", false), SpokenUnit::kCentimetre);
  EXPECT_FALSE(readUnit("banana").has_value());
}

TEST(SpokenNumbers, ReadsDigits) {
  EXPECT_DOUBLE_EQ(*readDigits("2.5"), 2.5);
  EXPECT_DOUBLE_EQ(*readDigits("-3"), -3.0);
  EXPECT_DOUBLE_EQ(*readDigits("1/4"), 0.25);
  EXPECT_FALSE(readDigits("1/0").has_value());
  EXPECT_FALSE(readDigits("five").has_value());
  EXPECT_TRUE(isPlainDecimal("12.5"));
  EXPECT_FALSE(isPlainDecimal("-3"));
  EXPECT_FALSE(isPlainDecimal("5."));
  EXPECT_FALSE(isPlainDecimal("1/2"));
}

TEST(SpokenNumbers, WritableNumbersReadBack) {
  const auto n = readWritableNumber(split("a hundred and five point two five"), 0);
  ASSERT_TRUE(n.has_value());
  EXPECT_DOUBLE_EQ(n->value, 105.25);
  EXPECT_EQ(n->end, 7u);
  // Below 1000 only: "thousand" is left unread.
  EXPECT_EQ(readWritableNumber(split("two thousand"), 0)->end, 1u);
  EXPECT_DOUBLE_EQ(readWritableNumber(split("2.5 m"), 0)->value, 2.5);
  EXPECT_FALSE(readWritableNumber(split("-2"), 0).has_value());
}

TEST(SpokenNumbers, NumberWordTables) {
  ASSERT_NE(numberWord("forty"), nullptr);
  EXPECT_EQ(numberWord("forty")->value, 40);
  EXPECT_EQ(numberWord("forty")->kind, NumberWord::Kind::kTen);
  EXPECT_EQ(numberWord("ten")->kind, NumberWord::Kind::kTeen);
  EXPECT_EQ(numberWord("nonsense"), nullptr);
  EXPECT_EQ(numberWordList().front(), "zero");
  EXPECT_EQ(numberWordList().back(), "thousand");
  EXPECT_EQ(numberWordList().size(), 30u);
  EXPECT_EQ(onesWord(13), "thirteen");
  EXPECT_EQ(tensWord(7), "seventy");
}

TEST(SpokenNumbers, WritesNumbersInWords) {
  EXPECT_EQ(numberInWords(2), "two");
  EXPECT_EQ(numberInWords(21), "twenty one");
  EXPECT_EQ(numberInWords(120), "a hundred and twenty");
  EXPECT_EQ(numberInWords(100), "a hundred");
  EXPECT_EQ(numberInWords(300), "three hundred");
  NumberWording plain;
  plain.a_hundred = false;
  plain.with_and = false;
  plain.and_a_half = false;
  EXPECT_EQ(numberInWords(120, plain), "one hundred twenty");
  EXPECT_EQ(numberInWords(2.5), "two and a half");
  EXPECT_EQ(numberInWords(2.5, plain), "two point five");
  EXPECT_EQ(numberInWords(0.5), "zero point five");  // no "zero and a half"
  EXPECT_EQ(numberInWords(0.25), "zero point two five");
  EXPECT_EQ(integerInWords(999), "nine hundred and ninety nine");
}

TEST(SpokenNumbers, WritesNumbersInDigits) {
  EXPECT_EQ(numberInDigits(2), "2");
  EXPECT_EQ(numberInDigits(2.5), "2.5");
  EXPECT_EQ(numberInDigits(0.126), "0.13");  // two decimals by default
  EXPECT_EQ(numberInDigits(0.125, 3), "0.125");
  EXPECT_EQ(numberInDigits(1.999, 2), "2");
  EXPECT_EQ(numberInDigits(30.0, 3), "30");
}

TEST(SpokenNumbers, WordsReadBackToTheSameValue) {
  for (int cents = 0; cents < 100000; cents += 37) {
    const double v = cents / 100.0;
    for (const bool a_hundred : {false, true}) {
      NumberWording w;
      w.a_hundred = a_hundred;
      w.with_and = !a_hundred;
      const Words words = split(numberInWords(v, w));
      const auto n = readWritableNumber(words, 0);
      ASSERT_TRUE(n.has_value()) << v;
      EXPECT_EQ(n->end, words.size()) << v;
      EXPECT_NEAR(n->value, v, 1e-9) << v;
      EXPECT_NEAR(readNumber(words, 0)->value, v, 1e-9) << v;
    }
  }
}

}  // namespace
}  // namespace s2t::dlm::text
