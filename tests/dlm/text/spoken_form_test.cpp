#include "dlm/text/spoken_form.h"

#include <gtest/gtest.h>

#include <set>

#include "dlm/text/shared_standardizer.h"

namespace s2t::dlm::text {
namespace {

TEST(SpokenForm, NumbersAreSaidInWordsAndUnitsByName) {
  EXPECT_EQ(spokenForm("Move forward 2.5m!"), "move forward two and a half meters");
  NumberWording point;
  point.and_a_half = false;
  EXPECT_EQ(spokenForm("Move forward 2.5m!", point), "move forward two point five meters");
  EXPECT_EQ(spokenForm("turn 165 deg clockwise"), "turn a hundred and sixty five degrees clockwise");
  EXPECT_EQ(spokenForm("rotate 90° left"), "rotate ninety degrees left");
  EXPECT_EQ(spokenForm("go 25 ft forward, then 50 cm back"), "go twenty five feet forward then fifty centimeters back");
  EXPECT_EQ(spokenForm("drive 2 1/2 metres"), "drive two and a half meters");
}

TEST(SpokenForm, WordsKeepTheirApostrophesAndLoseTheirHyphens) {
  EXPECT_EQ(spokenForm("Make a U-turn, that's it."), "make a u turn that's it");
  EXPECT_EQ(spokenForm("I'm standing behind you"), "i'm standing behind you");
  EXPECT_EQ(spokenForm("go forward-right"), "go forward right");
  EXPECT_EQ(spokenForm("turn counter-clockwise 30 degrees"), "turn counterclockwise thirty degrees");
}

TEST(SpokenForm, AUnitSymbolAloneIsALetterButASpelledUnitIsNot) {
  EXPECT_EQ(spokenForm("go to m"), "go to m");
  EXPECT_EQ(spokenForm("sixty deg right"), "sixty degrees right");
  EXPECT_EQ(spokenForm("a few metres"), "a few meters");
}

// A typo is said as the word it was meant to be; a word the dictionary has, or one with no
// correction, as written.
TEST(SpokenForm, ATypoTheDictionaryLacksIsSaidAsItsSpellingCorrection) {
  const std::set<std::string> dictionary = {"turn", "right", "ninety", "degrees", "please", "move", "forward"};
  const auto pronounceable = [&](const std::string& w) { return dictionary.count(w) != 0; };
  EXPECT_EQ(spokenFormAsMeant("tunr rigth 90 degres", test_support::standardizer(), pronounceable),
            "turn right ninety degrees");
  EXPECT_EQ(spokenFormAsMeant("move forward please", test_support::standardizer(), pronounceable),
            "move forward please");
  EXPECT_EQ(spokenFormAsMeant("move forward xqzv", test_support::standardizer(), pronounceable), "move forward xqzv");
}

TEST(SpokenForm, OtherNumbersReplaceEveryNumberAndNothingElse) {
  core::SplitMix64 rng(3), again(3);
  const std::string said = "turn a hundred and sixty five degrees left then go two and a half meters";
  const std::string other = withOtherNumbers(said, rng);
  EXPECT_EQ(other, withOtherNumbers(said, again));  // the same draws, the same sentence
  EXPECT_EQ(other.rfind("turn ", 0), 0u) << other;
  EXPECT_NE(other.find(" degrees left then go "), std::string::npos) << other;
  EXPECT_NE(other.find(" meters"), std::string::npos) << other;
  EXPECT_NE(other, said);
  EXPECT_EQ(withOtherNumbers("make a u turn", rng), "make a u turn");
}

}  // namespace
}  // namespace s2t::dlm::text
