// The trial a scenario names: every bundled scenario (the paper's five and the
// late-obstacle one) names a known trial, the names round-trip, and a name the map accepted but no trial has is refused
// with the scenario in the message.

#include "guidance/trial_kind.h"

#include <gtest/gtest.h>

#include <string>

#include "maps/map_error.h"

namespace s2t::guidance {
namespace {

const std::string kScenarios = std::string(S2T_SOURCE_DIR) + "/scenarios/";

TEST(TrialKind, EveryBundledScenarioNamesItsTrial) {
  for (const std::string name :
       {"single_target_clear", "two_targets_clear", "single_target_one_obstacle", "single_target_three_obstacles",
        "single_target_implicit", "single_target_late_obstacle"}) {
    const maps::Scenario s = maps::loadScenario(kScenarios + name + ".json");
    EXPECT_EQ(toString(trialKindOf(s)), name);
  }
  EXPECT_EQ(trialKindOf(maps::Scenario{}), TrialKind::kFree);
  EXPECT_EQ(trialKindOf(maps::loadScenario(kScenarios + "single_target_late_obstacle.json")),
            TrialKind::kSingleTargetLateObstacle);
}

TEST(TrialKind, ANameNoTrialHasIsRefused) {
  maps::Scenario s;
  s.name = "my room";
  s.trial = "single_target_foggy";
  try {
    trialKindOf(s);
    FAIL() << "an unknown trial was accepted";
  } catch (const maps::MapError& e) {
    EXPECT_EQ(e.source(), "my room");
    EXPECT_NE(e.problem().find("single_target_foggy"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace s2t::guidance
