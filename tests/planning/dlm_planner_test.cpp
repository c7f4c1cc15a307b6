#include "planning/dlm_planner.h"

#include <gtest/gtest.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include <cmath>

#include "maps/scenario.h"
#include "planning/prior_sampler.h"

namespace s2t::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

const std::string kScenarios = std::string(S2T_SOURCE_DIR) + "/scenarios/";

struct Problem {
  maps::Scenario scenario = maps::loadScenario(kScenarios + "single_target_one_obstacle.json");
  std::shared_ptr<const World> world = World::fromScenario(scenario);
  geometry::Path2 prior;  // straight through the box, (1.5, 4) to (6.5, 4)
  Problem() {
    for (int i = 0; i <= 50; ++i) prior.push_back({1.5 + 0.1 * i, 4.0, 0.0});
  }
};

const Problem& problem() {
  static const Problem p;
  return p;
}

void setStartGoal(og::SimpleSetup& ss, const geometry::Pose2& a, const geometry::Pose2& b) {
  ob::ScopedState<ob::SE2StateSpace> s(ss.getStateSpace()), g(ss.getStateSpace());
  s->setXY(a.x, a.y);
  s->setYaw(a.theta);
  g->setXY(b.x, b.y);
  g->setYaw(b.theta);
  ss.setStartAndGoalStates(s, g, 0.05);
}

TEST(DlmPlanner, SolvesInSimpleSetupAroundTheBox) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const Problem& p = problem();
  og::SimpleSetup ss(makeSpaceInformation(p.world));
  setStartGoal(ss, p.prior.front(), p.prior.back());
  auto planner = std::make_shared<DlmPlanner>(ss.getSpaceInformation(), p.world);
  planner->setPrior(p.prior);
  ss.setPlanner(planner);
  ASSERT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
  const DlmPlannerReport& report = planner->report();
  EXPECT_FALSE(report.prior_was_free);
  EXPECT_TRUE(report.projected);
  EXPECT_FALSE(report.ompl_path.empty());
  EXPECT_TRUE(p.world->checker().checkPath(report.path, 0.01).collision_free);
  EXPECT_GT(ss.getSolutionPath().getStateCount(), 10u);
  // The problem's own state space still samples uniformly.
  EXPECT_EQ(std::dynamic_pointer_cast<PriorStateSampler>(ss.getStateSpace()->allocStateSampler()), nullptr);
}

TEST(DlmPlanner, AFreePriorIsTheAnswerAsItIs) {
  const Problem& p = problem();
  geometry::Path2 above;
  for (const auto& q : p.prior) above.push_back({q.x, 6.5, 0.0});
  og::SimpleSetup ss(makeSpaceInformation(p.world));
  setStartGoal(ss, above.front(), above.back());
  auto planner = std::make_shared<DlmPlanner>(ss.getSpaceInformation(), p.world);
  planner->setPrior(above);
  ss.setPlanner(planner);
  ASSERT_EQ(ss.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(planner->report().prior_was_free);
  EXPECT_EQ(planner->report().path, above);
}

TEST(DlmPlanner, RunsInOmplsBenchmarkBesideRrtConnect) {
  const Problem& p = problem();
  og::SimpleSetup ss(makeSpaceInformation(p.world));
  setStartGoal(ss, p.prior.front(), p.prior.back());
  auto dlm = std::make_shared<DlmPlanner>(ss.getSpaceInformation(), p.world);
  dlm->setPrior(p.prior);
  ompl::tools::Benchmark benchmark(ss, "dlm planner test");
  benchmark.addPlanner(dlm);
  benchmark.addPlanner(std::make_shared<og::RRTConnect>(ss.getSpaceInformation()));
  ompl::tools::Benchmark::Request request(2.0, 4096.0, 2, 0.5, false, false, false);
  benchmark.benchmark(request);
  const auto& results = benchmark.getRecordedExperimentData();
  ASSERT_EQ(results.planners.size(), 2u);
  for (const auto& planner : results.planners) {
    ASSERT_EQ(planner.runs.size(), 2u) << planner.name;
    for (const auto& run : planner.runs) EXPECT_EQ(run.at("solved BOOLEAN"), "1") << planner.name;
  }
}

// The prior sampler reaches the planners DESIGN.md says it does: each draws from the tube.
TEST(PriorStateSampler, ReachesRrtConnectRrtStarAndPrmStar) {
  const Problem& p = problem();
  auto tube = std::make_shared<std::vector<geometry::Path2>>(std::vector<geometry::Path2>{p.prior});
  for (int which = 0; which < 3; ++which) {
    og::SimpleSetup ss(makeSpaceInformation(p.world));
    auto allocated = std::make_shared<std::vector<std::shared_ptr<PriorStateSampler>>>();
    const auto inner = priorSamplerAllocator(tube, {});
    ss.getStateSpace()->setStateSamplerAllocator([inner, allocated](const ob::StateSpace* space) {
      auto s = std::dynamic_pointer_cast<PriorStateSampler>(inner(space));
      allocated->push_back(s);
      return s;
    });
    setStartGoal(ss, p.prior.front(), p.prior.back());
    ob::PlannerPtr planner;
    if (which == 0) planner = std::make_shared<og::RRTConnect>(ss.getSpaceInformation());
    if (which == 1) planner = std::make_shared<og::RRTstar>(ss.getSpaceInformation());
    if (which == 2) planner = std::make_shared<og::PRMstar>(ss.getSpaceInformation());
    ss.setPlanner(planner);
    ss.solve(0.3);
    std::size_t tube_draws = 0;
    for (const auto& s : *allocated) tube_draws += s->tubeDraws();
    EXPECT_GT(tube_draws, 0u) << planner->getName();
  }
}

TEST(PriorStateSampler, MixesTubeAndUniformDrawsAndRepeatsWithTheSeed) {
  const Problem& p = problem();
  auto tube = std::make_shared<std::vector<geometry::Path2>>(std::vector<geometry::Path2>{p.prior});
  const ob::SpaceInformationPtr si = makeSpaceInformation(p.world);
  PriorSamplerOptions o;
  o.weight = 0.7;
  o.width = 0.2;
  o.seed = 5;
  PriorStateSampler a(si->getStateSpace().get(), tube, o), b(si->getStateSpace().get(), tube, o);
  ob::ScopedState<ob::SE2StateSpace> sa(si->getStateSpace()), sb(si->getStateSpace());
  int near = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    a.sampleUniform(sa.get());
    b.sampleUniform(sb.get());
    ASSERT_EQ(sa->getX(), sb->getX());
    ASSERT_EQ(sa->getYaw(), sb->getYaw());
    if (std::abs(sa->getY() - 4.0) < 0.6 && sa->getX() > 1.0 && sa->getX() < 7.0) ++near;
    ASSERT_TRUE(si->satisfiesBounds(sa.get()));
  }
  EXPECT_NEAR(double(a.tubeDraws()) / n, 0.7, 0.03);
  // Tube draws fall within 3 sigma of the line; a uniform draw does so 15 % of the time.
  EXPECT_NEAR(double(near) / n, 0.7 + 0.3 * (6.0 * 1.2 / 64.0), 0.04);
}

}  // namespace
}  // namespace s2t::planning
