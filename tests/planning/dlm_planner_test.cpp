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
#include <sstream>

#include "maps/scenario.h"
#include "planning/prior_sampler.h"
#include "planning/safety_margin.h"
#include "planning/se2.h"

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
  ss.setStartAndGoalStates(stateOf(ss.getStateSpace(), a), stateOf(ss.getStateSpace(), b), 0.05);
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
  const DlmPlannerStats& stats = planner->stats();
  EXPECT_FALSE(stats.prior_was_free);
  EXPECT_TRUE(stats.projected);
  EXPECT_FALSE(stats.ompl_path.empty());
  // The answer is the problem definition's solution path.
  const geometry::Path2 path = toPath(ss.getSolutionPath().getStates(), p.prior.front().theta);
  EXPECT_TRUE(p.world->checker().checkPath(path, 0.01).collision_free);
  EXPECT_GT(path.size(), 10u);
  EXPECT_EQ(path.front(), p.prior.front());
  // The problem's own state space still samples uniformly.
  EXPECT_EQ(std::dynamic_pointer_cast<PriorStateSampler>(ss.getStateSpace()->allocStateSampler()), nullptr);
}

// OMPL's path seeds Ipopt and is the fallback answer: where room allows it keeps the safety
// margin (ramped from the ends' own clearance), not merely the body's own outline.
TEST(DlmPlanner, OmplsPathKeepsTheSafetyMarginWhereThereIsRoom) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const Problem& p = problem();
  const double radius = p.world->robot().boundingRadius();
  for (unsigned seed = 1; seed <= 4; ++seed) {
    og::SimpleSetup ss(makeSpaceInformation(p.world));
    setStartGoal(ss, p.prior.front(), p.prior.back());
    PlannerOptions o;
    o.sampler.seed = seed;
    auto planner = std::make_shared<DlmPlanner>(ss.getSpaceInformation(), p.world, o);
    planner->setPrior(p.prior);  // straight through the box: the tube draws OMPL close to it
    ss.setPlanner(planner);
    ASSERT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION) << seed;
    const geometry::Path2 dense = geometry::densify(planner->stats().ompl_path, 0.02, radius);
    ASSERT_FALSE(dense.empty());
    const std::vector<double> required = requiredClearance(dense, radius, o.safety_margin, marginFloor(o, *p.world),
                                                           p.world->clearance()->clearance(dense.front()),
                                                           p.world->clearance()->clearance(dense.back()));
    for (std::size_t i = 0; i < dense.size(); ++i)
      // OMPL checks its motions every verify_step (2 cm), so between two checks a pose may dip by
      // what the body sweeps in 2 cm.
      ASSERT_GE(p.world->clearance()->clearance(dense[i]), required[i] - 0.02) << "seed " << seed << ", pose " << i;
  }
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
  EXPECT_TRUE(planner->stats().prior_was_free);
  EXPECT_EQ(toPath(ss.getSolutionPath().getStates(), above.front().theta), above);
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

// Its settings are OMPL parameters: printSettings and tools::Benchmark see them.
TEST(DlmPlanner, SettingsAreOmplParameters) {
  const Problem& p = problem();
  DlmPlanner planner(makeSpaceInformation(p.world), p.world);
  for (const char* name : {"tube_width", "heading_width", "tube_weight", "spread_gain", "use_prior_sampler",
                           "accept_free_prior", "waypoint_step", "verify_step", "margin", "margin_floor"})
    EXPECT_TRUE(planner.params().hasParam(name)) << name;
  EXPECT_TRUE(planner.params().setParam("tube_width", "0.5"));
  EXPECT_DOUBLE_EQ(planner.options().sampler.width, 0.5);
  EXPECT_TRUE(planner.params().setParam("accept_free_prior", "0"));
  EXPECT_FALSE(planner.options().accept_free_prior);
  EXPECT_EQ(planner.params().getParam("tube_width")->getValue(), "0.5");
  // "margin" is the safety margin; the projection's own margin is its floor.
  EXPECT_TRUE(planner.params().setParam("margin", "0.25"));
  EXPECT_DOUBLE_EQ(planner.options().safety_margin, 0.25);
  EXPECT_TRUE(planner.params().setParam("margin_floor", "0.07"));
  EXPECT_DOUBLE_EQ(planner.options().projection.margin, 0.07);
  std::ostringstream settings;
  planner.printSettings(settings);
  EXPECT_NE(settings.str().find("spread_gain"), std::string::npos) << settings.str();
}

// Continuous headings survive the trip through OMPL's wrapped states exactly.
TEST(Se2, PosesRoundTripThroughStatesWithContinuousHeadings) {
  const ob::SpaceInformationPtr si = makeSpaceInformation(problem().world);
  geometry::Path2 path;
  for (int i = 0; i <= 40; ++i) path.push_back({1.0 + 0.1 * i, 2.0 - 0.03 * i, 0.3 + 0.35 * i});  // past 4 pi
  std::vector<ob::State*> states;
  for (const auto& q : path) {
    states.push_back(si->allocState());
    toState(q, states.back());
    EXPECT_LE(std::abs(poseOf(states.back()).theta), M_PI);
  }
  const geometry::Path2 back = toPath(states, path.front().theta);
  ASSERT_EQ(back.size(), path.size());
  for (std::size_t i = 0; i < path.size(); ++i) EXPECT_NEAR(back[i].theta, path[i].theta, 1e-12) << i;
  for (std::size_t i = 0; i < path.size() && std::abs(path[i].theta) < 3 * M_PI; ++i)
    EXPECT_EQ(back[i], path[i]) << i;  // bit for bit within two turns
  for (ob::State* st : states) si->freeState(st);
}

// The samples' spread widens the tube; the width is its floor.
TEST(PriorStateSampler, TheSpreadWidensTheTubeAboveItsFloor) {
  const Problem& p = problem();
  auto tube = std::make_shared<std::vector<geometry::Path2>>(std::vector<geometry::Path2>{p.prior});
  const ob::SpaceInformationPtr si = makeSpaceInformation(p.world);
  PriorSamplerOptions o;
  o.width = 0.1;
  o.weight = 1.0;
  std::vector<double> spread(p.prior.size(), 0.0);
  for (std::size_t i = 0; i < spread.size(); ++i) spread[i] = 0.02 * double(i);  // 0 at the start, 1 m at the end
  auto shared_spread = std::make_shared<const std::vector<double>>(spread);
  PriorStateSampler plain(si->getStateSpace().get(), tube, o), wide(si->getStateSpace().get(), tube, o, shared_spread);
  EXPECT_DOUBLE_EQ(plain.widthAt(30), 0.1);
  EXPECT_DOUBLE_EQ(wide.widthAt(0), 0.1);  // below the floor
  EXPECT_DOUBLE_EQ(wide.widthAt(30), 0.6);
  EXPECT_DOUBLE_EQ(wide.widthAt(30.5), 0.61);  // interpolated
  EXPECT_DOUBLE_EQ(wide.widthAt(99), 1.0);     // held past the end
  o.spread_gain = 0;
  EXPECT_DOUBLE_EQ(PriorStateSampler(si->getStateSpace().get(), tube, o, shared_spread).widthAt(30), 0.1);
  // Across the tube near its end (x > 5.5), the spread's draws scatter far wider.
  ob::ScopedState<ob::SE2StateSpace> s(si->getStateSpace());
  double plain_sq = 0, wide_sq = 0;
  int plain_n = 0, wide_n = 0;
  for (int i = 0; i < 4000; ++i) {
    plain.sampleUniform(s.get());
    if (s->getX() > 5.5) plain_sq += std::pow(s->getY() - 4.0, 2), ++plain_n;
    wide.sampleUniform(s.get());
    if (s->getX() > 5.5) wide_sq += std::pow(s->getY() - 4.0, 2), ++wide_n;
  }
  ASSERT_GT(plain_n, 100);
  ASSERT_GT(wide_n, 100);
  EXPECT_LT(std::sqrt(plain_sq / plain_n), 0.15);
  EXPECT_GT(std::sqrt(wide_sq / wide_n), 0.6);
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
