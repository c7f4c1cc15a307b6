// Paraphrases keep the meaning: the same numbers in SI, the same direction
// words in the same order, K of them, mostly distinct, and no forbidden word.
#include "dlm/synthetic/paraphraser.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <set>

#include "dlm/synthetic/leader.h"
#include "geometry/pose.h"

using namespace s2t::dlm::synthetic;

namespace {
using s2t::geometry::kPi;

void expectSameQuantities(const std::string& a, const std::string& b) {
  const auto qa = Paraphraser::quantities(a), qb = Paraphraser::quantities(b);
  ASSERT_EQ(qa.size(), qb.size()) << "'" << a << "' vs '" << b << "'";
  for (std::size_t i = 0; i < qa.size(); ++i) {
    EXPECT_EQ(int(qa[i].kind), int(qb[i].kind)) << "'" << a << "' vs '" << b << "'";
    EXPECT_NEAR(qa[i].value, qb[i].value, 1e-9) << "'" << a << "' vs '" << b << "'";
  }
}
}  // namespace

TEST(Paraphraser, ReadsEveryNumberForm) {
  auto one = [](const std::string& s) {
    const auto q = Paraphraser::quantities(s);
    EXPECT_EQ(q.size(), 1u) << s;
    return q.empty() ? SpokenQuantity{} : q[0];
  };
  EXPECT_NEAR(one("move forward two and a half meters").value, 2.5, 1e-12);
  EXPECT_NEAR(one("go back a hundred and twenty centimeters").value, 1.2, 1e-12);
  EXPECT_NEAR(one("one point five m to the left").value, 1.5, 1e-12);
  EXPECT_NEAR(one("half a meter forward").value, 0.5, 1e-12);
  EXPECT_NEAR(one("a meter forward").value, 1.0, 1e-12);
  EXPECT_NEAR(one("forward 6ft").value, 6 * 0.3048, 1e-12);
  EXPECT_NEAR(one("left 18 inches").value, 18 * 0.0254, 1e-12);
  EXPECT_EQ(int(one("turn left thirty degrees").kind), int(SpokenQuantity::Kind::Angle));
  EXPECT_EQ(int(one("rotate clockwise 90").kind), int(SpokenQuantity::Kind::Bare));
  EXPECT_TRUE(Paraphraser::quantities("a couple of meters to the left").empty());
}

TEST(Paraphraser, SynonymsComeFromWordNetInTheirMotionSense) {
  const Paraphraser p;
  const auto go = p.synonymsOf("go");
  EXPECT_NE(std::find(go.begin(), go.end(), "travel"), go.end());  // WordNet's first sense
  const auto fwd = p.synonymsOf("forward");
  for (const auto& s : fwd) EXPECT_EQ(Paraphraser::protectedWords(s), std::vector<std::string>{"forward"}) << s;
  // "turn" is never "become" or "change state".
  for (const auto& s : p.synonymsOf("turn")) EXPECT_TRUE(s == "rotate") << s;
  const Paraphraser strict({30, {"travel", "proceed"}});
  for (const auto& s : strict.synonymsOf("go")) EXPECT_TRUE(s != "travel" && s != "proceed") << s;
}

TEST(Paraphraser, KeepsNumbersAndDirectionsOfEveryLeaderCommand) {
  ParaphraseConfig cfg;
  cfg.forbidden_words = heldOutWords();
  const Paraphraser p(cfg);
  const std::set<std::string> held(heldOutWords().begin(), heldOutWords().end());
  const std::vector<Directive> ds = {Directive(Step::forward(2.5)),
                                     Directive(Step::left(4)),
                                     Directive(Step::backward(3 * 0.3048)),
                                     Directive(Step::right(1.2)),
                                     Directive(Step::turn(-30 * kPi / 180)),
                                     Directive(Step::turnAround()),
                                     Directive(Step::turn(1, Magnitude::Slight)),
                                     Directive(Step::goal(3, kPi / 2)),
                                     Directive(Step::goal(3, kPi)),
                                     Directive({Step::forward(2), Step::left(2)}),
                                     Directive(Step::stop()),
                                     Directive(Step::diagonal(2, kPi / 4)),
                                     Directive(Step::vague(Action::Right, Magnitude::Couple)),
                                     Directive(Step::undirected(0.5))};
  int distinct_total = 0, total = 0;
  for (const auto& st : trainingLeaders())
    for (std::size_t i = 0; i < ds.size(); ++i) {
      const std::string text = speak(ds[i], st, i * 17 + 3);
      const auto out = p.paraphrase(text, i);
      ASSERT_EQ(out.size(), 30u);
      std::set<std::string> uniq(out.begin(), out.end());
      distinct_total += int(uniq.size()), total += 30;
      for (const auto& q : out) {
        expectSameQuantities(text, q);
        EXPECT_EQ(Paraphraser::protectedWords(text), Paraphraser::protectedWords(q)) << text << " -> " << q;
        std::string lower;
        for (char c : q) lower += char(std::tolower(static_cast<unsigned char>(c)));
        for (const auto& w : held) EXPECT_EQ((" " + lower + " ").find(" " + w + " "), std::string::npos) << q;
      }
    }
  EXPECT_GT(distinct_total, total * 9 / 10);  // nearly all distinct
}

TEST(Paraphraser, RewritesNumbersAndUnitsExactly) {
  const Paraphraser p;
  const auto out = p.paraphrase("move forward 2 meters", 11);
  std::set<std::string> forms(out.begin(), out.end());
  bool words = false, cm = false, reordered = false;
  for (const auto& s : forms) {
    words |= s.find("two") != std::string::npos;
    cm |= s.find("200") != std::string::npos || s.find("two hundred") != std::string::npos;
    reordered |= s.find("meters forward") != std::string::npos || s.find("m forward") != std::string::npos ||
                 s.find("metres forward") != std::string::npos;
  }
  EXPECT_TRUE(words);
  EXPECT_TRUE(cm);
  EXPECT_TRUE(reordered);
  // Contractions both ways.
  bool contracted = false;
  for (const auto& s : p.paraphrase("do not move", 3)) contracted |= s.find("don't") != std::string::npos;
  EXPECT_TRUE(contracted);
  EXPECT_EQ(p.paraphrase("I am on your left, 3 m", 5), p.paraphrase("I am on your left, 3 m", 5));
  EXPECT_NE(p.paraphrase("I am on your left, 3 m", 5), p.paraphrase("I am on your left, 3 m", 6));
}

TEST(Paraphraser, CountAndOddInput) {
  const Paraphraser p({7, {}});
  EXPECT_EQ(p.paraphrase("stop", 1).size(), 7u);
  EXPECT_EQ(p.paraphrase("", 1).size(), 7u);
  EXPECT_EQ(p.paraphrase(std::string(5000, 'x'), 1).size(), 7u);
  EXPECT_EQ(p.paraphrase("\xc3\xa9tape \xe2\x82\xac", 1).size(), 7u);
  EXPECT_TRUE(Paraphraser({0, {}}).paraphrase("stop", 1).empty());
  EXPECT_THROW(Paraphraser({-1, {}}), std::invalid_argument);
}
