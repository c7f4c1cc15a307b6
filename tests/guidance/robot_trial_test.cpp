// The trials driven as a robot does (guidance/execution.h): with the noise of
// a real base and its pose estimate, a fixed-seed subset of sessions reaches
// its targets without a collision; the late-obstacle scenario's hidden box is
// seen and driven around by re-planning; with re-planning and the collision
// monitor off the robot drives into it (so this test can fail), and with the
// monitor alone it stops short of it. The full 20-session table is
// `dlm-scenario --all` (docs/RESULTS.md).

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "dlm/model/directive_model.h"
#include "guidance/trial.h"
#include "maps/scenario.h"

namespace s2t::guidance {
namespace {

const std::string kSource = S2T_SOURCE_DIR;

std::shared_ptr<const dlm::model::DirectiveModel> shippedModel() {
  static const std::shared_ptr<const dlm::model::DirectiveModel> m =
      dlm::model::DirectiveModel::load(kSource + "/" + dlm::model::kDefaultModelFile);
  return m;
}

TrialStats drive(const std::string& scenario, int sessions, bool replan, bool monitor = true) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  TrialOptions o;
  o.sessions = sessions;
  o.seed = 2026;
  o.session.execution.mode = Execution::kRobot;
  o.session.execution.replan = replan;
  o.session.execution.monitor.enabled = monitor;
  o.session.plan.projection.kinematics = constraints::Kinematics::kDifferentialDrive;
  return runTrial(maps::loadScenario(kSource + "/scenarios/" + scenario + ".json"), shippedModel(), o);
}

std::string said(const SessionResult& s) {
  std::string out;
  for (const Leg& l : s.legs) {
    out += "\n  \"" + l.command + "\" -> " + planning::toString(l.status);
    for (const Replan& r : l.replans) out += ", re-plan (" + r.reason + ")";
  }
  return out;
}

TEST(RobotTrial, TheLateObstacleIsSeenAndDrivenAround) {
  const TrialStats t = drive("single_target_late_obstacle", 3, true);
  for (const TrialSession& run : t.runs) {
    EXPECT_FALSE(run.result.collision) << said(run.result);
    EXPECT_GE(run.result.replans, 1) << said(run.result);
  }
  EXPECT_GE(t.successes, 2);
  EXPECT_GT(t.min_clearance_m, 0.0);
}

TEST(RobotTrial, WithoutReplanningOrTheMonitorTheLateObstacleIsHit) {
  const TrialStats t = drive("single_target_late_obstacle", 3, false, false);
  EXPECT_GE(t.collisions, 1);
  EXPECT_EQ(t.mean_replans, 0.0);
  EXPECT_EQ(t.mean_stops, 0.0);
}

TEST(RobotTrial, WithoutReplanningTheMonitorStopsTheRobotShortOfTheLateObstacle) {
  const TrialStats t = drive("single_target_late_obstacle", 3, false, true);
  EXPECT_EQ(t.collisions, 0);
  EXPECT_GT(t.mean_stops, 0.0);
  EXPECT_EQ(t.mean_replans, 0.0);
}

// dlm-scenario's seed 0, whose session 10 touched a box when its plan fell from the 0.15 m
// margin to 6 cm after the margin's solve ran out of iterations at a feasible iterate
// (docs/RESULTS.md, issue 14): now every session passes the three boxes untouched.
TEST(RobotTrial, TheThreeObstaclesOfSeedZeroAreDrivenPastUntouched) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  TrialOptions o;  // dlm-scenario's defaults
  o.sessions = 11;
  o.seed = 0;
  o.leader.success_radius = 0.5;
  o.leader.max_directives = 15;
  o.session.speed = 0.8;
  o.session.samples = 16;
  o.session.plan.safety_margin = 0.15;
  o.session.plan.projection.kinematics = constraints::Kinematics::kDifferentialDrive;
  ExecutionOptions& x = o.session.execution;
  x.mode = Execution::kRobot;
  x.actuation.actuation_m = 0.05;
  x.actuation.heading_deg = 3.0;
  x.localization.position_m = 0.02;
  x.localization.heading_deg = 1.0;
  const TrialStats t =
      runTrial(maps::loadScenario(kSource + "/scenarios/single_target_three_obstacles.json"), shippedModel(), o);
  for (const TrialSession& run : t.runs) EXPECT_FALSE(run.result.collision) << said(run.result);
  EXPECT_GE(t.successes, 10);
}

TEST(RobotTrial, ANoisyRobotPassesTheObstacleWithoutTouchingIt) {
  const TrialStats t = drive("single_target_one_obstacle", 3, true);
  EXPECT_EQ(t.collisions, 0);
  EXPECT_GE(t.successes, 2);
  EXPECT_LT(t.mean_error_m, 0.35);
}

}  // namespace
}  // namespace s2t::guidance
