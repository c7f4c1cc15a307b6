// The trials: layouts keep the scenario's promise (obstacles between robot and
// target), and with the shipped model every bundled scenario, over a fixed set
// of seeds, reaches every target without a collision and with a mean final
// error below 0.25 m.

#include "guidance/trial.h"

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include <filesystem>

#include "dlm/model/directive_model.h"
#include "guidance/report.h"
#include "maps/scenario.h"
#include "planning/world.h"

namespace s2t::guidance {
namespace {

const std::string kSource = S2T_SOURCE_DIR;
const std::vector<std::string> kScenarios = {"single_target_clear", "two_targets_clear", "single_target_one_obstacle",
                                             "single_target_three_obstacles", "single_target_implicit"};
constexpr int kSessions = 20;  // per scenario, as the CLI: a mean over fewer is mostly noise

maps::Scenario bundled(const std::string& name) {
  return maps::loadScenario(kSource + "/scenarios/" + name + ".json");
}

std::shared_ptr<const dlm::model::DirectiveModel> shippedModel() {
  static const std::shared_ptr<const dlm::model::DirectiveModel> m =
      dlm::model::DirectiveModel::load(kSource + "/" + dlm::model::kDefaultModelFile);
  return m;
}

bool crossesAnObstacle(const maps::Scenario& s) {
  const Eigen::Vector2d a(s.start.x, s.start.y), b = s.targets.front();
  for (const auto& o : s.obstacles)
    for (int i = 0; i <= 100; ++i)
      if (o.containsXY(a + (b - a) * (i / 100.0))) return true;
  return false;
}

TEST(TrialLayout, IsSeededAndPlacesEverythingInsideTheAreaAndFree) {
  for (const std::string& name : kScenarios) {
    const maps::Scenario base = bundled(name);
    for (std::uint64_t seed = 0; seed < 30; ++seed) {
      const maps::Scenario s = layOut(base, seed);
      EXPECT_EQ(maps::toJson(s), maps::toJson(layOut(base, seed)));
      EXPECT_EQ(s.targets.size(), base.targets.size()) << name;
      EXPECT_EQ(s.obstacles.size(), base.obstacles.size()) << name;
      const auto world = planning::World::fromScenario(s);
      EXPECT_TRUE(world->isFree(s.start)) << name << " seed " << seed;
      for (const auto& t : s.targets) {
        EXPECT_TRUE(s.area.contains(t)) << name;
        EXPECT_TRUE(world->isFree({t.x(), t.y(), 0.0})) << name << " seed " << seed;
      }
      if (!s.obstacles.empty()) EXPECT_TRUE(crossesAnObstacle(s)) << name << " seed " << seed;
    }
    EXPECT_NE(maps::toJson(layOut(base, 1)), maps::toJson(layOut(base, 2))) << name;
  }
}

TEST(TrialLayout, TheImplicitPersonStandsWherePeopleSayTheyStand) {
  const maps::Scenario base = bundled("single_target_implicit");
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const maps::Scenario s = layOut(base, seed);
    const geometry::Pose2 rel = geometry::relative(s.start, {s.targets[0].x(), s.targets[0].y(), 0});
    const double b = std::atan2(rel.y, rel.x);
    const double off = std::abs(geometry::wrapAngle(b - std::round(b / (M_PI / 2)) * (M_PI / 2)));
    EXPECT_LE(off, 0.1 + 1e-9) << "seed " << seed;  // ahead, left, right or behind, roughly
  }
}

TEST(TrialReport, HoldsTheTableAndTheJsonFields) {
  TrialStats t;
  t.scenario = "single_target_clear";
  t.kind = TrialKind::kSingleTargetClear;
  t.sessions = 4;
  t.successes = 3;
  t.mean_error_m = 0.123;
  const std::string md = markdownTable({t});
  t.mean_replans = 1.5;
  t.mean_stops = 0.25;
  t.min_clearance_m = 0.1234;
  EXPECT_NE(md.find("| single_target_clear | 4 | 75 % | 0 | 0.000 | 0.00 | 0.00 | 0.12 |"), std::string::npos) << md;
  EXPECT_NE(markdownTable({t}).find("| single_target_clear | 4 | 75 % | 0 | 0.123 | 1.50 | 0.25 | 0.12 |"),
            std::string::npos);
  const std::string js = jsonReport({t});
  for (const char* key : {"\"scenario\"", "\"sessions\"", "\"success_rate\"", "\"collisions\"", "\"mean_error_m\"",
                          "\"mean_directives\"", "\"mean_planning_s\"", "\"mean_driving_s\"", "\"replans\"",
                          "\"stops\"", "\"min_clearance_m\"", "\"median_replan_ms\""})
    EXPECT_NE(js.find(key), std::string::npos) << key;
}

class ScenarioTrial : public ::testing::TestWithParam<std::string> {};

TEST_P(ScenarioTrial, EverySessionReachesItsTargetsWithoutCollision) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  TrialOptions o;
  o.sessions = kSessions;
  o.seed = 2026;
  const TrialStats t = runTrial(bundled(GetParam()), shippedModel(), o);
  for (std::size_t i = 0; i < t.runs.size(); ++i) {
    const SessionResult& s = t.runs[i].result;
    std::string said;
    for (const Leg& l : s.legs) said += "\n  \"" + l.command + "\" -> " + planning::toString(l.status);
    EXPECT_TRUE(s.success) << "session " << i << " (" << t.runs[i].leader << "), error " << s.meanError() << said;
    EXPECT_FALSE(s.collision) << "session " << i << said;
  }
  EXPECT_EQ(t.collisions, 0);
  EXPECT_LT(t.mean_error_m, 0.25);
  EXPECT_LE(t.mean_directives, 15.0 * t.runs.front().result.target_errors.size());
}

TEST(ScenarioTrialSeed, SameSeedSameSessions) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  TrialOptions o;
  o.sessions = 2;
  o.seed = 5;
  const maps::Scenario s = bundled("single_target_one_obstacle");
  const TrialStats a = runTrial(s, shippedModel(), o), b = runTrial(s, shippedModel(), o);
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    ASSERT_EQ(a.runs[i].result.legs.size(), b.runs[i].result.legs.size());
    for (std::size_t k = 0; k < a.runs[i].result.legs.size(); ++k) {
      EXPECT_EQ(a.runs[i].result.legs[k].command, b.runs[i].result.legs[k].command);
      EXPECT_EQ(a.runs[i].result.legs[k].end, b.runs[i].result.legs[k].end);
    }
  }
  EXPECT_EQ(a.mean_error_m, b.mean_error_m);
}

INSTANTIATE_TEST_SUITE_P(BundledScenarios, ScenarioTrial, ::testing::ValuesIn(kScenarios),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace s2t::guidance
