// Leaders: distinct styles, every unit and number form of COMMANDS.md, and the
// held-out words of the test leaders never said by a training leader.
#include "dlm/synthetic/leader.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "geometry/pose.h"

using namespace s2t::dlm::synthetic;

namespace {
using s2t::geometry::kPi;

std::vector<std::string> tokens(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : s) {
    const char c = char(std::tolower(static_cast<unsigned char>(ch)));
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '\'')
      cur += c;
    else if (!cur.empty())
      out.push_back(cur), cur.clear();
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

std::vector<Directive> everyKind() {
  return {Directive(Step::forward(2.5)),
          Directive(Step::backward(3)),
          Directive(Step::left(1.2)),
          Directive(Step::right(5)),
          Directive(Step::diagonal(2, kPi / 4)),
          Directive(Step::diagonal(1.5, -3 * kPi / 4)),
          Directive(Step::turn(1, Magnitude::Unstated)),
          Directive(Step::turn(-30 * kPi / 180)),
          Directive(Step::turnAround()),
          Directive(Step::turn(-1, Magnitude::Slight)),
          Directive(Step::vague(Action::Forward, Magnitude::Small)),
          Directive(Step::vague(Action::Left, Magnitude::Couple)),
          Directive(Step::vague(Action::Backward, Magnitude::Few)),
          Directive(Step::vague(Action::Right, Magnitude::Unstated)),
          Directive(Step::undirected(2)),
          Directive(Step::stop()),
          Directive(Step::goal(3, kPi / 2)),
          Directive(Step::goal(2, 0)),
          Directive(Step::goal(3, kPi)),
          Directive({Step::forward(2), Step::left(2)}),
          Directive(Step::forward(0.5)),
          Directive(Step::forward(1.2)),
          Directive(Step::forward(6 * 0.3048)),
          Directive(Step::left(18 * 0.0254))};
}

std::set<std::string> said(const std::vector<LeaderStyle>& styles, int seeds) {
  std::set<std::string> out;
  for (const auto& st : styles)
    for (const auto& d : everyKind())
      for (int s = 0; s < seeds; ++s) out.insert(speak(d, st, std::uint64_t(s) * 131 + 7));
  return out;
}
}  // namespace

TEST(Leader, CatalogHasTwentyFourDistinctStyles) {
  const auto train = trainingLeaders(), test = testLeaders();
  EXPECT_EQ(train.size(), 14u);
  EXPECT_EQ(test.size(), 10u);
  std::set<std::string> names;
  for (const auto& s : train) {
    names.insert(s.name);
    EXPECT_FALSE(s.held_out);
  }
  for (const auto& s : test) {
    names.insert(s.name);
    EXPECT_TRUE(s.held_out);
  }
  EXPECT_EQ(names.size(), 24u);
  std::set<Register> registers;
  for (const auto& s : train) registers.insert(s.reg);
  EXPECT_EQ(registers.size(), 4u);  // terse, plain, polite, chatty
}

TEST(Leader, StylesPhraseTheSameDirectiveDifferently) {
  const auto train = trainingLeaders();
  const Directive d(Step::forward(3));
  std::set<std::string> firsts;
  for (const auto& st : train) {
    std::set<std::string> own;
    for (int s = 0; s < 40; ++s) own.insert(speak(d, st, std::uint64_t(s)));
    EXPECT_GE(own.size(), 8u) << st.name;  // a style varies its own wording
    firsts.insert(own.begin(), own.end());
  }
  EXPECT_GE(firsts.size(), 150u);
  // Same inputs, same words.
  EXPECT_EQ(speak(d, train[3], 5), speak(d, train[3], 5));
  EXPECT_THROW(speak(Directive(), train[0], 1), std::invalid_argument);
}

TEST(Leader, HeldOutWordsNeverInTrainingButInTest) {
  const std::set<std::string> held(heldOutWords().begin(), heldOutWords().end());
  ASSERT_GE(held.size(), 20u);
  for (const auto& text : said(trainingLeaders(), 30))
    for (const auto& w : tokens(text))
      ASSERT_FALSE(held.count(w)) << "training leader said held-out '" << w << "': " << text;
  int with_held = 0, total = 0;
  for (const auto& text : said(testLeaders(), 10)) {
    ++total;
    for (const auto& w : tokens(text))
      if (held.count(w)) {
        ++with_held;
        break;
      }
  }
  EXPECT_GT(with_held, total / 5) << with_held << " of " << total;
}

// The blind set's words are its own: no training or test leader says them, and the blind
// leaders never fall back on the test set's held-out words.
TEST(Leader, BlindWordsOnlyInTheBlindSet) {
  const std::set<std::string> blind(blindWords().begin(), blindWords().end());
  const std::set<std::string> held(heldOutWords().begin(), heldOutWords().end());
  ASSERT_GE(blind.size(), 20u);
  for (const auto& w : blind) EXPECT_FALSE(held.count(w)) << w;
  for (const auto& leaders : {trainingLeaders(), testLeaders()})
    for (const auto& text : said(leaders, 30))
      for (const auto& w : tokens(text)) ASSERT_FALSE(blind.count(w)) << "said blind '" << w << "': " << text;
  int with_blind = 0, total = 0;
  for (const auto& text : said(blindLeaders(), 10)) {
    ++total;
    bool hit = false;
    for (const auto& w : tokens(text)) {
      ASSERT_FALSE(held.count(w)) << "blind leader said held-out '" << w << "': " << text;
      hit = hit || blind.count(w) > 0;
    }
    with_blind += hit;
  }
  EXPECT_GT(with_blind, total / 5) << with_blind << " of " << total;
  for (const auto& l : blindLeaders()) EXPECT_EQ(l.name.rfind("blind-leader-", 0), 0u) << l.name;
}

TEST(Leader, EveryUnitAndNumberFormIsSpoken) {
  std::string all;
  for (const auto& text : said(trainingLeaders(), 30)) all += " " + text + " ";
  for (const char* w : {" m ",
                        " meters ",
                        " metres ",
                        " cm ",
                        " centimeters ",
                        " feet ",
                        " ft ",
                        " inches ",
                        " degrees ",
                        " two and a half ",
                        " one hundred and twenty ",
                        " a hundred and twenty ",
                        " half a meter ",
                        " a meter",
                        " two point five ",
                        " 2.5 ",
                        " um",
                        " okay",
                        " hey robot",
                        " please ",
                        "I'm on your left",
                        "behind you",
                        " a couple ",
                        " a few ",
                        "slightly",
                        " u-turn",
                        "stop",
                        "clockwise",
                        " then "})
    EXPECT_NE(all.find(w), std::string::npos) << "never said: '" << w << "'";
}

TEST(Leader, NumbersInWordsAndDigits) {
  EXPECT_EQ(numberInWords(2), "two");
  EXPECT_EQ(numberInWords(2.5, 0), "two and a half");
  EXPECT_EQ(numberInWords(1.5, 1), "one point five");
  EXPECT_EQ(numberInWords(120, 0), "a hundred and twenty");
  EXPECT_EQ(numberInWords(120, 1), "one hundred and twenty");
  EXPECT_EQ(numberInWords(120, 2), "a hundred twenty");
  EXPECT_EQ(numberInWords(45), "forty five");
  EXPECT_EQ(numberInWords(0.25), "zero point two five");
  EXPECT_EQ(numberInDigits(2.0), "2");
  EXPECT_EQ(numberInDigits(2.5), "2.5");
  EXPECT_EQ(numberInDigits(0.25), "0.25");
  EXPECT_THROW(numberInWords(-1), std::invalid_argument);
}

TEST(Leader, ChosenDistancesAreExactInTheLeadersUnit) {
  const LeaderStyle feet = trainingLeaders()[3];  // thinks in feet
  int in_feet = 0;
  for (int s = 0; s < 200; ++s) {
    const double d = chooseDistance(0.3 + s * 0.02, feet, std::uint64_t(s));
    ASSERT_GE(d, 0.1);
    const double ft = d / 0.3048, cm = d * 100, in = d / 0.0254;
    const bool exact = std::abs(ft - std::round(ft)) < 1e-6 || std::abs(cm - std::round(cm)) < 1e-6 ||
                       std::abs(in - std::round(in)) < 1e-6;
    ASSERT_TRUE(exact) << d;
    if (std::abs(ft - std::round(ft)) < 1e-6 && std::abs(cm - std::round(cm)) > 1e-6) {
      ++in_feet;
      // And it is said in feet with the right number.
      std::string t = speak(Directive(Step::forward(d)), feet, std::uint64_t(s));
      for (char& ch : t) ch = char(std::tolower(static_cast<unsigned char>(ch)));
      const int n = int(std::lround(ft));
      auto has = [&](int k) {
        return t.find(std::to_string(k)) != std::string::npos || t.find(numberInWords(k)) != std::string::npos;
      };
      const bool feet_said = has(n) && (t.find("feet") != std::string::npos || t.find("ft") != std::string::npos ||
                                        t.find("foot") != std::string::npos);
      const bool inches_said = has(12 * n) && t.find("inch") != std::string::npos;
      const bool yards_said = n % 3 == 0 && has(n / 3) && t.find("yard") != std::string::npos;  // the composer's
      EXPECT_TRUE(feet_said || inches_said || yards_said) << d << " m: " << t;
    }
  }
  EXPECT_GT(in_feet, 50);
  for (int s = 0; s < 50; ++s) {
    const double a = chooseAngle(0.1 + s * 0.06, trainingLeaders()[0], std::uint64_t(s)) * 180 / kPi;
    EXPECT_NEAR(a, std::round(a / 5) * 5, 1e-9);
    EXPECT_GE(a, 10 - 1e-9);
    EXPECT_LE(a, 180 + 1e-9);
  }
}
