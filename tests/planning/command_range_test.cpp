// Commands the shipped model must not silently plan as something else (issue 16):
// a magnitude outside COMMANDS.md's range, a negative one, "nan", a terminal
// escape, a command cut at a limit.
#include <gtest/gtest.h>

#include "dlm/model/command_limits.h"
#include "dlm/model/directive_model.h"
#include "planning/planner.h"

namespace s2t::planning {
namespace {

const Planner& planner() {
  static const Planner p(
      nullptr, dlm::model::DirectiveModel::load(std::string(S2T_SOURCE_DIR) + "/" + dlm::model::kDefaultModelFile));
  return p;
}

PlanResult planned(const std::string& command) {
  PlanQuery q;
  q.command = command;
  q.seed = 1;
  return planner().plan(q);
}

TEST(CommandRange, ADistanceBeyondTheRangeIsABadRequestNamingIt) {
  for (const std::string c : {"move forward 999999 meters", "go back 13 m", "move forward 50 feet"}) {
    const PlanResult r = planned(c);
    EXPECT_EQ(r.status, PlanStatus::kBadRequest) << c;
    EXPECT_NE(r.error.find("12 m"), std::string::npos) << c << ": " << r.error;
  }
  EXPECT_NE(planned("move forward 999999 meters").error.find("999999"), std::string::npos);
  EXPECT_EQ(planned("move forward 12 meters").status, PlanStatus::kOk);
}

TEST(CommandRange, ANegativeDistanceIsABadRequestNotAForwardMove) {
  const PlanResult r = planned("move forward -3 m");
  EXPECT_EQ(r.status, PlanStatus::kBadRequest);
  EXPECT_NE(r.error.find("negative"), std::string::npos) << r.error;
}

TEST(CommandRange, NotANumberIsABadRequestNotAPerson) {
  for (const std::string c : {"move forward nan meters", "go inf m", "turn left -infinity degrees"}) {
    const PlanResult r = planned(c);
    EXPECT_EQ(r.status, PlanStatus::kBadRequest) << c << ": " << toString(r.status) << " " << r.standardized;
  }
}

TEST(CommandRange, ATerminalEscapeIsNoDistance) {
  const PlanResult r = planned("\x1b[31mturn left\x1b[0m");
  EXPECT_EQ(r.standardized.find("<num>"), std::string::npos) << r.standardized;
  EXPECT_EQ(r.status, PlanStatus::kOk) << r.error;
}

TEST(CommandRange, ACommandCutAtTheTokenizersLimitSaysSo) {
  std::string longest = "go forward";
  for (int i = 1; i <= 18; ++i) longest += " " + std::to_string(i % 10 + 1) + " m";  // 38 tokens in one part
  const PlanResult r = planned(longest);
  bool said = false;
  for (const auto& w : r.warnings) said = said || w.find("cut") != std::string::npos;
  EXPECT_TRUE(said) << r.standardized;
  EXPECT_TRUE(planned("move forward two meters").warnings.empty());
}

TEST(CommandRange, HesitationsBeforeACommandDoNotShrinkIt) {
  std::string hesitant;
  for (int i = 0; i < 70; ++i) hesitant += "um ";
  const PlanResult plain = planned("move forward two meters"), r = planned(hesitant + "move forward two meters");
  ASSERT_EQ(r.status, PlanStatus::kOk) << r.error;
  EXPECT_EQ(r.standardized, plain.standardized);
  EXPECT_NEAR(r.goal.x, plain.goal.x, 0.1);
}

TEST(CommandRange, TheChecksReadSlotsAndWords) {
  EXPECT_TRUE(dlm::model::notANumberProblem("forward NaN m"));
  EXPECT_FALSE(dlm::model::notANumberProblem("go to the infirmary, nana"));
  dlm::text::StandardizedCommand c;
  c.slots.push_back({400.0 * 3.14159265 / 180.0, dlm::text::QuantityKind::kAngle, 400, "deg", 0});
  EXPECT_TRUE(dlm::model::magnitudeProblem(c));
  c.slots[0].value = 3.14159265;
  EXPECT_FALSE(dlm::model::magnitudeProblem(c));
}

}  // namespace
}  // namespace s2t::planning
