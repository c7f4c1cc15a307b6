#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <thread>

#include "constraints/collision_checker.h"
#include "dlm/model/directive_model.h"
#include "maps/map_error.h"
#include "maps/octomap_io.h"
#include "maps/scenario.h"
#include "planning/planner.h"
#include "planning/test_priors.h"

namespace s2t::planning {
namespace {

using geometry::Path2;
using geometry::Pose2;

const std::string kScenarios = std::string(S2T_SOURCE_DIR) + "/scenarios/";

// The shipped model, loaded once per test binary: only the end-to-end tests
// (text -> path) use it; every test about planning gives a fixed prior.
std::shared_ptr<const dlm::model::DirectiveModel> shippedModel() {
  static const std::shared_ptr<const dlm::model::DirectiveModel> model =
      dlm::model::DirectiveModel::load(std::string(S2T_SOURCE_DIR) + "/" + dlm::model::kDefaultModelFile);
  return model;
}

using testing_support::straight;
using testing_support::straightPrior;

struct ScenarioWorld {
  maps::Scenario scenario;
  std::shared_ptr<const World> world;
  Planner planner;  // no model: these tests give the prior
  explicit ScenarioWorld(const std::string& file)
      : scenario(maps::loadScenario(kScenarios + file)),
        world(World::fromScenario(scenario)),
        planner(world, nullptr) {}
};

const ScenarioWorld& oneObstacle() {
  static const ScenarioWorld w("single_target_one_obstacle.json");
  return w;
}

PlanQuery queryIn(const ScenarioWorld& w) {
  PlanQuery q;
  q.command = "move forward five meters";
  q.start = w.scenario.start;
  q.seed = 7;
  return q;
}

// Least distance from a point to a path's polyline.
double distanceToPath(const Eigen::Vector2d& p, const Path2& path) {
  double best = 1e9;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d a(path[i].x, path[i].y), b(path[i + 1].x, path[i + 1].y);
    const double len2 = (b - a).squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(b - a) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * (b - a) - p).norm());
  }
  return best;
}

TEST(PlannerPlugin, OnAnEmptyMapAStraightPriorIsThePathAsItIs) {
  const Planner planner(nullptr, nullptr);  // no map: free space around the start
  PlanQuery query;
  query.start = {1.0, -2.0, 0.3};
  const RobotFramePrior prior = straightPrior(2.0);
  const PlanResult r = planner.planWithPrior(query, prior);
  ASSERT_EQ(r.status, PlanStatus::kOk) << r.error;
  EXPECT_TRUE(r.prior_was_free);
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.front(), query.start);
  EXPECT_EQ(r.path, r.prior);  // bit for bit, through the ProblemDefinition's solution path
  EXPECT_EQ(r.samples.size(), prior.samples.size());
  EXPECT_EQ(r.standardized, prior.standardized);
  EXPECT_EQ(r.timings.dlm_ms, 0.0);
  EXPECT_GT(r.min_clearance, 0.0);
}

// End to end through the shipped model: text -> prior -> path; words it does not know; no motion.
TEST(PlannerPlugin, TheShippedModelPlansTextEndToEnd) {
  const Planner planner(nullptr, shippedModel());
  PlanQuery query;
  query.command = "move forward two meters";
  query.start = {1.0, -2.0, 0.3};
  const PlanResult r = planner.plan(query);
  ASSERT_EQ(r.status, PlanStatus::kOk) << r.error;
  EXPECT_TRUE(r.prior_was_free);
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.front(), query.start);
  for (const auto& p : r.prior) EXPECT_LT(distanceToPath({p.x, p.y}, r.path), 0.02);
  EXPECT_NEAR(geometry::distance(r.path.front(), r.path.back()), 2.0, 0.3);
  EXPECT_EQ(r.samples.size(), 16u);
  EXPECT_FALSE(r.standardized.empty());
  EXPECT_TRUE(r.ignored_words.empty());
  EXPECT_GT(r.timings.dlm_ms, 0.0);
  const PlanResult again = planner.plan(query);  // same seed, same prior and path
  EXPECT_EQ(again.prior, r.prior);
  EXPECT_EQ(again.path, r.path);
  query.command = "move forward two meters zorblingly";
  EXPECT_EQ(planner.plan(query).ignored_words, std::vector<std::string>{"zorblingly"});
  query.command = "banana purple";
  const PlanResult none = planner.plan(query);
  EXPECT_EQ(none.status, PlanStatus::kNotAMotion);
  EXPECT_TRUE(none.path.empty());
  EXPECT_FALSE(none.error.empty());
  query.command = "";
  EXPECT_EQ(planner.plan(query).status, PlanStatus::kNotAMotion);
  query.command = "go to the kitchen";  // no map names it: asked where, nothing moves
  const PlanResult where = planner.plan(query);
  EXPECT_EQ(where.status, PlanStatus::kAskWhere);
  EXPECT_TRUE(where.path.empty());
  EXPECT_NE(where.error.find("where is that"), std::string::npos);
}

// Sampling split over two threads (PlannerOptions::sample_threads) plans the same path as one
// thread: the samples are the same, only who computes them differs.
TEST(PlannerPlugin, SamplingOnTwoThreadsPlansTheSamePath) {
  PlannerOptions one, two;
  one.sample_threads = 1;
  two.sample_threads = 2;
  const Planner one_thread(nullptr, shippedModel(), one), two_threads(nullptr, shippedModel(), two);
  PlanQuery query;
  query.command = "turn left then move forward 2 meters";
  query.seed = 4;
  const PlanResult a = one_thread.plan(query), b = two_threads.plan(query);
  ASSERT_EQ(a.status, PlanStatus::kOk) << a.error;
  ASSERT_EQ(b.status, PlanStatus::kOk) << b.error;
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) EXPECT_LT(geometry::distance(a.path[i], b.path[i]), 1e-4) << i;
}

// The model's limits are the query's: out of range is a bad request, not a bad model.
TEST(PlannerPlugin, SampleCountsOutsideTheModelsLimitsAreBadRequests) {
  const Planner planner(nullptr, shippedModel());
  PlanQuery query;
  query.command = "move forward";
  query.samples = 0;
  EXPECT_EQ(planner.plan(query).status, PlanStatus::kBadRequest);
  query.samples = -3;
  EXPECT_EQ(planner.plan(query).status, PlanStatus::kBadRequest);
  query.samples = 5000;  // DirectiveModel::sample takes [1, 4096]
  const PlanResult r = planner.plan(query);
  EXPECT_EQ(r.status, PlanStatus::kBadRequest) << r.error;
  EXPECT_NE(r.error.find("4096"), std::string::npos) << r.error;
  query.samples = 16;
  query.start.x = std::nan("");
  EXPECT_EQ(planner.plan(query).status, PlanStatus::kBadRequest);
}

// A re-plan hands the planner the rest of the path it drives (RobotFramePrior::seed): when that
// way is free, Ipopt starts from it and OMPL does not run; a seed through the box is not used.
TEST(PlannerPlugin, AFreeSeedReplacesOmplAndABlockedOneIsIgnored) {
  const ScenarioWorld& w = oneObstacle();
  const PlanQuery query = queryIn(w);
  const PlanResult first = w.planner.planWithPrior(query, straightPrior(5.0));
  ASSERT_EQ(first.status, PlanStatus::kOk) << first.error;
  ASSERT_FALSE(first.seeded);
  RobotFramePrior seeded = straightPrior(5.0);
  for (std::size_t i = 1; i < first.path.size(); ++i)
    seeded.seed.push_back(geometry::relative(query.start, first.path[i]));
  const PlanResult again = w.planner.planWithPrior(query, seeded);
  ASSERT_EQ(again.status, PlanStatus::kOk) << again.error;
  EXPECT_TRUE(again.seeded);
  EXPECT_TRUE(again.projected);
  EXPECT_EQ(again.timings.planning_ms, 0.0);  // no OMPL
  const constraints::CollisionChecker checker(maps::buildOcTree(w.scenario), w.scenario.robot);
  EXPECT_TRUE(checker.checkPath(again.path, 0.01).collision_free);
  EXPECT_LT(geometry::distance(again.path.back(), first.path.back()), 1e-6);
  // Started at its own answer, Ipopt needs fewer iterations than from OMPL's way.
  EXPECT_LT(again.optimizer_iterations, first.optimizer_iterations);
  RobotFramePrior blocked = straightPrior(5.0);
  blocked.seed = blocked.consensus;  // straight through the box
  const PlanResult through = w.planner.planWithPrior(query, blocked);
  ASSERT_EQ(through.status, PlanStatus::kOk) << through.error;
  EXPECT_FALSE(through.seeded);
  EXPECT_TRUE(checker.checkPath(through.path, 0.01).collision_free);
}

TEST(PlannerPlugin, ABoxInTheWayIsAvoidedAndThePathStaysOnThePriorAwayFromIt) {
  const ScenarioWorld& w = oneObstacle();
  const PlanResult r = w.planner.planWithPrior(queryIn(w), straightPrior(5.0));
  ASSERT_EQ(r.status, PlanStatus::kOk) << r.error;
  EXPECT_FALSE(r.prior_was_free);
  // An independent check: a fresh FCL checker of the scenario's tree, at 1 cm.
  const constraints::CollisionChecker checker(maps::buildOcTree(w.scenario), w.scenario.robot);
  EXPECT_TRUE(checker.checkPath(r.path, 0.01).collision_free);
  EXPECT_LT(geometry::distance(r.path.back(), {6.5, 4.0, 0.0}), 0.10);
  const maps::Obstacle& box = w.scenario.obstacles.front();
  int far = 0;
  for (const auto& p : r.prior)
    if (box.signedDistanceXY({p.x, p.y}) > 1.0) {
      ++far;
      EXPECT_LT(distanceToPath({p.x, p.y}, r.path), 0.10) << p.x << ", " << p.y;
    }
  EXPECT_GT(far, 5);
  EXPECT_GT(r.min_clearance, 0.0);
  EXPECT_GT(r.timings.planning_ms, 0.0);
  EXPECT_GT(r.timings.optimization_ms, 0.0);
}

// Least clearance of the footprint's rectangle (its outline sampled every centimetre) to any
// obstacle of the scenario at every pose of the path densified at 1 cm, by the obstacles'
// analytic distance: a check independent of the distance field the planner uses.
double analyticClearance(const maps::Scenario& s, const Path2& path) {
  const double l = s.robot.length() / 2, h = s.robot.width() / 2;
  std::vector<Eigen::Vector2d> outline;
  for (double t = -l; t < l; t += 0.01) outline.push_back({t, -h}), outline.push_back({t, h});
  for (double t = -h; t < h; t += 0.01) outline.push_back({-l, t}), outline.push_back({l, t});
  outline.push_back({l, h});
  double least = 1e9;
  for (const Pose2& p : geometry::densify(path, 0.01, s.robot.boundingRadius()))
    for (const Eigen::Vector2d& q : outline) {
      const Eigen::Vector2d w(p.x + std::cos(p.theta) * q.x() - std::sin(p.theta) * q.y(),
                              p.y + std::sin(p.theta) * q.x() + std::cos(p.theta) * q.y());
      for (const maps::Obstacle& o : s.obstacles) least = std::min(least, o.signedDistanceXY(w));
    }
  return least;
}

TEST(PlannerPlugin, TheDefaultSafetyMarginIsFifteenCentimetres) {
  EXPECT_DOUBLE_EQ(PlannerOptions{}.safety_margin, 0.15);
  const ScenarioWorld& w = oneObstacle();
  EXPECT_DOUBLE_EQ(w.planner.planWithPrior(queryIn(w), straightPrior(1.0)).safety_margin, 0.15);
}

// "Move forward five meters" straight through the box: the path keeps 15 cm from it.
TEST(PlannerPlugin, APathPastABoxKeepsTheSafetyMargin) {
  const ScenarioWorld& w = oneObstacle();
  const PlanResult r = w.planner.planWithPrior(queryIn(w), straightPrior(5.0));
  ASSERT_EQ(r.status, PlanStatus::kOk) << r.error;
  EXPECT_TRUE(r.margin_met);
  EXPECT_DOUBLE_EQ(r.safety_margin, 0.15);
  EXPECT_GE(r.min_clearance, 0.15 - 1e-3);
  EXPECT_GE(analyticClearance(w.scenario, r.path), 0.15 - 1e-3);
}

// A prior FCL finds free but that passes 12 cm from the box (8 cm by the circle cover) is not
// the answer as it is: it is planned 15 cm away.
TEST(PlannerPlugin, AFreePriorTooCloseToABoxIsPlannedAwayFromIt) {
  const ScenarioWorld& w = oneObstacle();
  PlanQuery query = queryIn(w);
  query.start = {1.5, 4.6 + 0.155 + 0.12, 0.0};  // the body's right side 12 cm above the box's top face
  const PlanResult r = w.planner.planWithPrior(query, straightPrior(5.0));
  ASSERT_EQ(r.status, PlanStatus::kOk) << r.error;
  EXPECT_FALSE(r.prior_was_free);
  EXPECT_TRUE(r.margin_met);
  EXPECT_GE(analyticClearance(w.scenario, r.path), 0.15 - 1e-3);
  PlannerOptions zero;  // with no margin beyond the floor (6 cm) the same prior is the answer as it is
  zero.safety_margin = 0.0;
  const PlanResult z = Planner(w.world, nullptr, zero).planWithPrior(query, straightPrior(5.0));
  ASSERT_EQ(z.status, PlanStatus::kOk) << z.error;
  EXPECT_TRUE(z.prior_was_free);
}

// A gap between two boxes wide enough for the body but not for 15 cm either side: a path
// through it all the same, keeping what it can, and saying the margin was not met.
TEST(PlannerPlugin, AGapTooNarrowForTheMarginStillGivesAPathAndSaysSo) {
  const maps::Scenario s = maps::parseScenario(R"({"format": "s2t-scenario", "version": 1,
      "area": {"min": [0, 0], "max": [8, 4]}, "start": [1, 2, 0],
      "obstacles": [{"type": "box", "center": [3.5, 0.85], "size": [0.6, 1.7], "height": 1},
                    {"type": "box", "center": [3.5, 3.15], "size": [0.6, 1.7], "height": 1}]})");
  const Planner planner(World::fromScenario(s), nullptr);
  PlanQuery query;
  query.start = s.start;
  query.timeout_s = 10.0;  // up to three solves; room for a loaded machine, not a timing
  const PlanResult r = planner.planWithPrior(query, straightPrior(5.0));
  ASSERT_EQ(r.status, PlanStatus::kOk) << r.error;
  EXPECT_FALSE(r.margin_met);
  EXPECT_GT(r.min_clearance, 0.0);
  EXPECT_LT(r.min_clearance, 0.15);
  const double analytic = analyticClearance(s, r.path);
  EXPECT_GT(analytic, 0.0);
  EXPECT_LT(analytic, 0.15);
  const constraints::CollisionChecker checker(maps::buildOcTree(s), s.robot);
  EXPECT_TRUE(checker.checkPath(r.path, 0.01).collision_free);
  EXPECT_LT(geometry::distance(r.path.back(), {6.0, 2.0, 0.0}), 0.10);
}

// The robot stopped 5 cm from a box (after driving): the margin gives way near the start.
TEST(PlannerPlugin, AStartCloseToABoxStillPlans) {
  const ScenarioWorld& w = oneObstacle();
  PlanQuery query = queryIn(w);
  query.start = {4.0, 3.4 - 0.155 - 0.05, 0.0};  // the body's left side 5 cm under the box
  const PlanResult r = w.planner.planWithPrior(query, straightPrior(2.0));
  ASSERT_EQ(r.status, PlanStatus::kOk) << r.error;
  EXPECT_EQ(r.path.front(), query.start);
  EXPECT_GT(r.min_clearance, 0.0);
  const constraints::CollisionChecker checker(maps::buildOcTree(w.scenario), w.scenario.robot);
  EXPECT_TRUE(checker.checkPath(r.path, 0.01).collision_free);
  EXPECT_NEAR(analyticClearance(w.scenario, {r.path.front()}), 0.05, 1e-3);
}

TEST(PlannerPlugin, ANegativeOrNonFiniteSafetyMarginIsABadRequest) {
  const ScenarioWorld& w = oneObstacle();
  for (double m : {-0.1, std::nan(""), std::numeric_limits<double>::infinity()}) {
    PlannerOptions o;
    o.safety_margin = m;
    const PlanResult r = Planner(w.world, nullptr, o).planWithPrior(queryIn(w), straightPrior(1.0));
    EXPECT_EQ(r.status, PlanStatus::kBadRequest) << m;
    EXPECT_FALSE(r.error.empty());
  }
}

TEST(PlannerPlugin, AGoalInsideABoxIsAdjustedAndSaysSo) {
  const ScenarioWorld& w = oneObstacle();
  // 2.5 m forward from (1.5, 4) ends at (4, 4): the box's centre.
  const PlanResult r = w.planner.planWithPrior(queryIn(w), straightPrior(2.5));
  ASSERT_EQ(r.status, PlanStatus::kGoalAdjusted) << r.error;
  EXPECT_TRUE(r.goal_adjusted);
  EXPECT_TRUE(r.ok());
  EXPECT_GT(geometry::distance(r.goal, r.command_goal), 0.3);
  EXPECT_LT(geometry::distance(r.goal, r.command_goal), 1.0);
  EXPECT_TRUE(w.world->isFree(r.goal));
  EXPECT_LT(geometry::distance(r.path.back(), r.goal), 0.05);
  const constraints::CollisionChecker checker(maps::buildOcTree(w.scenario), w.scenario.robot);
  EXPECT_TRUE(checker.checkPath(r.path, 0.01).collision_free);
}

// A free goal 3 cm short of the box: kept as asked by default; with goal_clearance (a robot
// that knows its estimate's error) moved off to keep the margin, unless no such pose is near.
TEST(PlannerPlugin, AGoalNearerABoxThanTheGoalClearanceIsMovedOff) {
  const ScenarioWorld& w = oneObstacle();
  // The box's near face at x = 3.7 (the map's voxels reach 3.65), the body 0.35 m ahead of its centre.
  const double d = 3.65 - 0.35 - 0.03 - 1.5;
  const PlanResult asked = w.planner.planWithPrior(queryIn(w), straightPrior(d));
  ASSERT_EQ(asked.status, PlanStatus::kOk) << asked.error;
  const double near = w.world->clearance()->clearance(asked.goal);
  ASSERT_LT(near, 0.05);
  ASSERT_GT(near, 0.0);

  PlannerOptions o;
  o.goal_clearance = 0.06;
  const PlanResult off = Planner(w.world, nullptr, o).planWithPrior(queryIn(w), straightPrior(d));
  ASSERT_EQ(off.status, PlanStatus::kGoalAdjusted) << off.error;
  EXPECT_TRUE(off.goal_adjusted);
  EXPECT_GE(w.world->clearance()->clearance(off.goal), o.safety_margin - 1e-3);
  EXPECT_LT(geometry::distance(off.goal, off.command_goal), 0.25);
  EXPECT_LT(geometry::distance(off.path.back(), off.goal), 0.05);
  const constraints::CollisionChecker checker(maps::buildOcTree(w.scenario), w.scenario.robot);
  EXPECT_TRUE(checker.checkPath(off.path, 0.01).collision_free);

  o.goal_clearance = 1.0;  // no pose near the box keeps 1 m, turned or not: the goal stays
  o.max_goal_adjustment = 0.05;
  const PlanResult stays = Planner(w.world, nullptr, o).planWithPrior(queryIn(w), straightPrior(d));
  ASSERT_EQ(stays.status, PlanStatus::kOk) << stays.error;
  EXPECT_FALSE(stays.goal_adjusted);
  EXPECT_EQ(stays.goal, asked.goal);
}

TEST(PlannerPlugin, AStartInsideABoxIsAStatus) {
  const ScenarioWorld& w = oneObstacle();
  PlanQuery query = queryIn(w);
  query.start = {4.0, 4.0, 0.0};
  const PlanResult r = w.planner.planWithPrior(query, straightPrior(1.0));
  EXPECT_EQ(r.status, PlanStatus::kStartInCollision);
  EXPECT_TRUE(r.path.empty());
  EXPECT_FALSE(r.error.empty());
}

// Files are loaded by the library's public calls, which throw core::Error
// subclasses naming the file; a planner without a model says so as a status.
TEST(PlannerPlugin, ACorruptMapAndACorruptModelThrowTheirErrorsAndNoModelIsAStatus) {
  const std::string map = testing::TempDir() + "/corrupt.bt", model = testing::TempDir() + "/corrupt.model";
  std::ofstream(map) << "# Octomap OcTree binary file\nid OcTree\nsize 99\nres 0.05\ndata\n\x01\x02";
  std::ofstream(model) << "S2TDLMMD this is not a model";
  try {
    World::load(map);
    ADD_FAILURE() << "a corrupt map loaded";
  } catch (const maps::MapError& e) {
    EXPECT_EQ(e.source(), map);
  }
  EXPECT_THROW(World::load(testing::TempDir() + "/missing.bt"), maps::MapError);
  try {
    dlm::model::DirectiveModel::load(model);
    ADD_FAILURE() << "a corrupt model loaded";
  } catch (const dlm::model::ModelError& e) {
    EXPECT_EQ(e.source(), model);
  }
  EXPECT_THROW(dlm::model::DirectiveModel::load(testing::TempDir() + "/missing.model"), core::Error);

  PlanQuery query = queryIn(oneObstacle());
  const PlanResult r = oneObstacle().planner.plan(query);  // configured without a model
  EXPECT_EQ(r.status, PlanStatus::kBadModel);
  EXPECT_TRUE(r.path.empty());
  EXPECT_FALSE(r.error.empty());
}

TEST(PlannerPlugin, BadRequestsAreStatuses) {
  const ScenarioWorld& w = oneObstacle();
  PlanQuery query = queryIn(w);
  query.start.theta = std::nan("");
  EXPECT_EQ(w.planner.planWithPrior(query, straightPrior(1.0)).status, PlanStatus::kBadRequest);
  query.start = {20.0, 4.0, 0.0};
  EXPECT_EQ(w.planner.planWithPrior(query, straightPrior(1.0)).status, PlanStatus::kBadRequest);
  query = queryIn(w);
  query.samples = 0;
  EXPECT_EQ(w.planner.plan(query).status, PlanStatus::kBadRequest);
}

TEST(PlannerPlugin, SameSeedSamePath) {
  const ScenarioWorld& w = oneObstacle();
  const PlanResult a = w.planner.planWithPrior(queryIn(w), straightPrior(5.0));
  const PlanResult b = w.planner.planWithPrior(queryIn(w), straightPrior(5.0));
  ASSERT_TRUE(a.ok()) << a.error;
  EXPECT_FALSE(a.prior_was_free);
  EXPECT_EQ(a.path, b.path);
}

// One configured planner, two threads planning with it at once, against the
// same plans made one after the other: the same bytes, since a plan depends on
// its query and seed alone (docs/RELIABILITY.md, "Deadlines and determinism").
// A stress test, not ThreadSanitizer: LibTorch and OpenBLAS are not built with
// TSan, so their thread pools would be reported as races we cannot fix or
// suppress precisely. Each thread plans several commands, so the two overlap.
TEST(PlannerPlugin, TwoThreadsPlanningAtOnceGiveTheSequentialResults) {
  const maps::Scenario scenario = maps::loadScenario(kScenarios + "single_target_one_obstacle.json");
  const Planner planner(World::fromScenario(scenario), shippedModel());
  const std::vector<std::string> commands[2] = {
      {"move forward five meters", "turn left and go two meters", "go back one meter"},
      {"go a bit to the right", "move forward four meters then turn right", "turn around"}};
  auto planAll = [&](const std::vector<std::string>& list, std::vector<PlanResult>& out) {
    for (const std::string& c : list) {
      PlanQuery q;
      q.command = c;
      q.start = scenario.start;
      q.seed = 3;
      q.timeout_s = 120;  // the deadline must not decide: this test is about threads, on any load
      out.push_back(planner.plan(q));
    }
  };
  std::vector<PlanResult> alone[2], together[2];
  planAll(commands[0], alone[0]);
  planAll(commands[1], alone[1]);
  std::thread t0([&] { planAll(commands[0], together[0]); });
  std::thread t1([&] { planAll(commands[1], together[1]); });
  t0.join();
  t1.join();
  for (int t = 0; t < 2; ++t)
    for (std::size_t i = 0; i < commands[t].size(); ++i) {
      const PlanResult& a = alone[t][i];
      const PlanResult& b = together[t][i];
      EXPECT_TRUE(a.ok()) << commands[t][i] << ": " << a.error;
      EXPECT_EQ(a.status, b.status) << commands[t][i];
      EXPECT_EQ(a.path, b.path) << commands[t][i];
      EXPECT_EQ(a.prior, b.prior) << commands[t][i];
    }
}

TEST(PlannerPlugin, DeadlineAndCancellationAreHonoured) {
  const ScenarioWorld& w = oneObstacle();
  PlanQuery query = queryIn(w);
  query.stop = StopCondition(std::chrono::steady_clock::now() - std::chrono::milliseconds(1));
  EXPECT_EQ(w.planner.planWithPrior(query, straightPrior(5.0)).status, PlanStatus::kTimedOut);
  std::atomic<bool> cancel{true};
  query = queryIn(w);
  query.stop = StopCondition(std::nullopt, &cancel);
  EXPECT_EQ(w.planner.planWithPrior(query, straightPrior(5.0)).status, PlanStatus::kCancelled);
  // Lowered again, the same query plans.
  cancel = false;
  EXPECT_EQ(w.planner.planWithPrior(query, straightPrior(5.0)).status, PlanStatus::kOk);
}

TEST(StopCondition, SaysWhichStopAndIsOmplsToo) {
  EXPECT_FALSE(StopCondition().stop());
  EXPECT_FALSE(StopCondition().toOmpl());
  std::atomic<bool> flag{false};
  const StopCondition c = StopCondition::after(3600.0, &flag);
  EXPECT_FALSE(c.stop());
  const auto ptc = c.toOmpl();
  flag = true;
  EXPECT_TRUE(c.cancelled());
  EXPECT_FALSE(c.timedOut());
  EXPECT_TRUE(ptc);
  const StopCondition late = c.withDeadline(std::chrono::steady_clock::now() - std::chrono::seconds(1));
  EXPECT_TRUE(late.timedOut());
  EXPECT_EQ(late.cancelFlag(), &flag);
}

TEST(PlannerPlugin, AnUnreachableGoalIsNoPath) {
  // The goal sits in a closed ring of boxes: free, but no way in.
  const maps::Scenario s = maps::parseScenario(R"({"format": "s2t-scenario", "version": 1,
      "area": {"min": [0, 0], "max": [8, 4]}, "start": [1, 2, 0],
      "obstacles": [{"type": "box", "center": [5, 3.3], "size": [2.4, 0.4], "height": 1},
                    {"type": "box", "center": [5, 0.7], "size": [2.4, 0.4], "height": 1},
                    {"type": "box", "center": [4, 2], "size": [0.4, 3.0], "height": 1},
                    {"type": "box", "center": [6, 2], "size": [0.4, 3.0], "height": 1}]})");
  const Planner planner(World::fromScenario(s), nullptr);
  PlanQuery query;
  query.start = s.start;
  query.timeout_s = 0.5;
  const PlanResult r = planner.planWithPrior(query, straightPrior(4.0));
  EXPECT_TRUE(r.status == PlanStatus::kNoPath || r.status == PlanStatus::kTimedOut) << toString(r.status);
  EXPECT_TRUE(r.path.empty());
}

TEST(PlannerPlugin, StopIsAnEmptyMotion) {
  RobotFramePrior stop;
  const PlanResult r = oneObstacle().planner.planWithPrior(queryIn(oneObstacle()), stop);
  ASSERT_EQ(r.status, PlanStatus::kOk);
  ASSERT_EQ(r.path.size(), 1u);
  EXPECT_EQ(r.path.front(), oneObstacle().scenario.start);
}

TEST(World, AnOctoMapFileAndAScenarioFileGiveTheSameWorld) {
  const ScenarioWorld& w = oneObstacle();
  const std::string bt = testing::TempDir() + "/one_obstacle.bt";
  maps::saveOcTree(*maps::buildOcTree(w.scenario), bt);
  const auto from_bt = World::load(bt);
  const auto from_json = World::load(kScenarios + "single_target_one_obstacle.json");
  EXPECT_FALSE(from_bt->scenario().has_value());
  EXPECT_TRUE(from_json->scenario().has_value());
  for (const Pose2& p : {Pose2{4.0, 4.0, 0.0}, Pose2{2.0, 2.0, 0.0}, Pose2{3.3, 4.0, 0.0}})
    EXPECT_EQ(from_bt->isFree(p), from_json->isFree(p)) << p.x << ", " << p.y;
  EXPECT_NEAR(from_bt->area().max.x(), 8.0, 0.06);
  EXPECT_EQ(Planner(from_bt, nullptr).planWithPrior(queryIn(w), straightPrior(5.0)).status, PlanStatus::kOk);
  const auto free = World::freeSpace({1, 2, 0});
  EXPECT_TRUE(free->isFreeSpace());
  EXPECT_TRUE(free->isFree({10, 10, 1}));
  EXPECT_FALSE(free->isFree({14, 2, 0}));  // outside its 24 m square
}

TEST(PlannerPlugin, StatusNames) {
  EXPECT_EQ(toString(PlanStatus::kGoalAdjusted), "goal adjusted");
  EXPECT_EQ(toString(PlanStatus::kNotAMotion), "not a motion");
  EXPECT_EQ(toString(PlanStatus::kBadModel), "bad model");
  EXPECT_EQ(toString(PlanStatus::kAskWhere), "ask where");
}

}  // namespace
}  // namespace s2t::planning
