#include "planning/planner_plugin.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>

#include "constraints/collision_checker.h"
#include "dlm/synthetic/dataset.h"
#include "dlm/model/directive_model.h"
#include "dlm/training/trainer.h"
#include "maps/octomap_io.h"
#include "maps/scenario.h"

namespace s2t::planning {
namespace {

using geometry::Path2;
using geometry::Pose2;

const std::string kScenarios = std::string(S2T_SOURCE_DIR) + "/scenarios/";

// A tiny model (seconds to train): its prior is garbage, so only tests whose
// behaviour holds for any prior use it.
std::shared_ptr<const dlm::model::DirectiveModel> tinyModel() {
  static const std::shared_ptr<const dlm::model::DirectiveModel> model = [] {
    dlm::synthetic::DatasetConfig c = dlm::synthetic::DatasetConfig::training(3);
    c.sessions = 6;
    c.paraphrases = 1;
    dlm::training::TrainingConfig t;
    t.steps = 50;
    t.batch = 32;
    t.warmup = 10;
    t.learning_rate = 2e-3;
    t.checkpoint_every = 1000;
    t.shape.width = 32;
    t.shape.heads = 2;
    t.shape.encoder_layers = 1;
    t.shape.decoder_layers = 1;
    t.shape.feedforward = 64;
    dlm::training::Trainer trainer(t, dlm::synthetic::generate(c));
    trainer.run("");  // no checkpoint: one left by an older build would be resumed
    return std::shared_ptr<const dlm::model::DirectiveModel>(trainer.emaModel());
  }();
  return model;
}

// A human-like straight motion of `d` m in the robot frame: 22 poses, 1 s
// apart, accelerating, cruising, braking, then holding.
Path2 straight(double d, double lateral = 0.0) {
  Path2 p;
  for (int i = 1; i <= 22; ++i) {
    const double s = std::min(1.0, i / 14.0);
    const double smooth = s * s * (3 - 2 * s);
    p.push_back({d * smooth, lateral * smooth, 0.0});
  }
  return p;
}

RobotFramePrior straightPrior(double d) {
  RobotFramePrior prior;
  prior.consensus = straight(d);
  for (double l : {-0.1, -0.05, 0.0, 0.05, 0.1}) prior.samples.push_back(straight(d * (1 + l), l));
  prior.standardized = "forward " + std::to_string(d) + " meter";
  return prior;
}

struct ScenarioWorld {
  maps::Scenario scenario;
  std::shared_ptr<const World> world;
  explicit ScenarioWorld(const std::string& file)
      : scenario(maps::loadScenario(kScenarios + file)), world(World::fromScenario(scenario)) {}
};

const ScenarioWorld& oneObstacle() {
  static const ScenarioWorld w("single_target_one_obstacle.json");
  return w;
}

PlanRequest requestIn(const ScenarioWorld& w) {
  PlanRequest r;
  r.command = "move forward five meters";
  r.start = w.scenario.start;
  r.map = w.world;
  r.seed = 7;
  return r;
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

TEST(PlannerPlugin, OnAnEmptyMapAStraightCommandsPathIsThePrior) {
  PlanRequest request;
  request.command = "move forward two meters";
  request.start = {1.0, -2.0, 0.3};
  request.model = tinyModel();
  const PlanResult r = plan(request);
  ASSERT_EQ(r.status, PlanStatus::kOk) << r.error;
  EXPECT_TRUE(r.prior_was_free);
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.front(), request.start);
  for (const auto& p : r.prior) EXPECT_LT(distanceToPath({p.x, p.y}, r.path), 0.02);
  EXPECT_LT(geometry::distance(r.path.back(), r.prior.back()), 0.02);
  EXPECT_EQ(r.samples.size(), 16u);
  EXPECT_FALSE(r.standardized.empty());
  EXPECT_TRUE(r.ignored_words.empty());
  EXPECT_GT(r.timings.dlm_ms, 0.0);
  request.command = "move forward two meters zorblingly";
  EXPECT_EQ(plan(request).ignored_words, std::vector<std::string>{"zorblingly"});
}

TEST(PlannerPlugin, ABoxInTheWayIsAvoidedAndThePathStaysOnThePriorAwayFromIt) {
  const ScenarioWorld& w = oneObstacle();
  const PlanResult r = planWithPrior(requestIn(w), straightPrior(5.0));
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

TEST(PlannerPlugin, AGoalInsideABoxIsAdjustedAndSaysSo) {
  const ScenarioWorld& w = oneObstacle();
  // 2.5 m forward from (1.5, 4) ends at (4, 4): the box's centre.
  const PlanResult r = planWithPrior(requestIn(w), straightPrior(2.5));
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

TEST(PlannerPlugin, AStartInsideABoxIsAStatus) {
  const ScenarioWorld& w = oneObstacle();
  PlanRequest request = requestIn(w);
  request.start = {4.0, 4.0, 0.0};
  const PlanResult r = planWithPrior(request, straightPrior(1.0));
  EXPECT_EQ(r.status, PlanStatus::kStartInCollision);
  EXPECT_TRUE(r.path.empty());
  EXPECT_FALSE(r.error.empty());
}

TEST(PlannerPlugin, NonsenseTextIsNotAMotionAndMovesNothing) {
  PlanRequest request;
  request.command = "banana purple";
  request.model = tinyModel();
  const PlanResult r = plan(request);
  EXPECT_EQ(r.status, PlanStatus::kNotAMotion);
  EXPECT_TRUE(r.path.empty());
  EXPECT_FALSE(r.error.empty());
  request.command = "";
  EXPECT_EQ(plan(request).status, PlanStatus::kNotAMotion);
}

TEST(PlannerPlugin, ACorruptMapAndACorruptModelGiveTheirStatuses) {
  const std::string map = testing::TempDir() + "/corrupt.bt", model = testing::TempDir() + "/corrupt.model";
  std::ofstream(map) << "# Octomap OcTree binary file\nid OcTree\nsize 99\nres 0.05\ndata\n\x01\x02";
  std::ofstream(model) << "S2TDLMMD this is not a model";
  PlanRequest request;
  request.command = "move forward";
  request.model = tinyModel();
  request.map_file = map;
  PlanResult r = plan(request);
  EXPECT_EQ(r.status, PlanStatus::kBadMap) << r.error;
  EXPECT_NE(r.error.find("corrupt.bt"), std::string::npos) << r.error;
  request.map_file = testing::TempDir() + "/missing.bt";
  EXPECT_EQ(plan(request).status, PlanStatus::kBadMap);

  request.map_file.clear();
  request.model = nullptr;
  request.model_file = model;
  r = plan(request);
  EXPECT_EQ(r.status, PlanStatus::kBadModel);
  EXPECT_TRUE(r.path.empty());
  request.model_file = testing::TempDir() + "/missing.model";
  EXPECT_EQ(plan(request).status, PlanStatus::kBadModel);
}

TEST(PlannerPlugin, BadRequestsAreStatuses) {
  PlanRequest request = requestIn(oneObstacle());
  request.start.theta = std::nan("");
  EXPECT_EQ(planWithPrior(request, straightPrior(1.0)).status, PlanStatus::kBadRequest);
  request.start = {20.0, 4.0, 0.0};
  EXPECT_EQ(planWithPrior(request, straightPrior(1.0)).status, PlanStatus::kBadRequest);
  request = requestIn(oneObstacle());
  request.samples = 0;
  request.model = tinyModel();
  EXPECT_EQ(plan(request).status, PlanStatus::kBadRequest);
}

TEST(PlannerPlugin, SameSeedSamePath) {
  const ScenarioWorld& w = oneObstacle();
  const PlanResult a = planWithPrior(requestIn(w), straightPrior(5.0));
  const PlanResult b = planWithPrior(requestIn(w), straightPrior(5.0));
  ASSERT_TRUE(a.ok()) << a.error;
  EXPECT_EQ(a.path, b.path);
  // Through the model too.
  PlanRequest request = requestIn(w);
  request.model = tinyModel();
  const PlanResult c = plan(request), d = plan(request);
  EXPECT_EQ(c.status, d.status);
  EXPECT_EQ(c.path, d.path);
  EXPECT_EQ(c.prior, d.prior);
}

TEST(PlannerPlugin, TwoThreadsPlanningAtOnceBothSucceed) {
  const ScenarioWorld& w = oneObstacle();
  PlanResult a, b;
  std::thread t1([&] { a = planWithPrior(requestIn(w), straightPrior(5.0)); });
  std::thread t2([&] { b = planWithPrior(requestIn(w), straightPrior(5.0)); });
  t1.join();
  t2.join();
  EXPECT_EQ(a.status, PlanStatus::kOk) << a.error;
  EXPECT_EQ(b.status, PlanStatus::kOk) << b.error;
  EXPECT_EQ(a.path, b.path);
}

TEST(PlannerPlugin, DeadlineAndCancellationAreHonoured) {
  const ScenarioWorld& w = oneObstacle();
  PlanRequest request = requestIn(w);
  request.deadline = std::chrono::steady_clock::now() - std::chrono::milliseconds(1);
  EXPECT_EQ(planWithPrior(request, straightPrior(5.0)).status, PlanStatus::kTimedOut);
  std::atomic<bool> cancel{true};
  request = requestIn(w);
  request.cancel = &cancel;
  EXPECT_EQ(planWithPrior(request, straightPrior(5.0)).status, PlanStatus::kCancelled);
}

TEST(PlannerPlugin, AnUnreachableGoalIsNoPath) {
  // The goal sits in a closed ring of boxes: free, but no way in.
  const maps::Scenario s = maps::parseScenario(R"({"format": "s2t-scenario", "version": 1,
      "area": {"min": [0, 0], "max": [8, 4]}, "start": [1, 2, 0],
      "obstacles": [{"type": "box", "center": [5, 3.3], "size": [2.4, 0.4], "height": 1},
                    {"type": "box", "center": [5, 0.7], "size": [2.4, 0.4], "height": 1},
                    {"type": "box", "center": [4, 2], "size": [0.4, 3.0], "height": 1},
                    {"type": "box", "center": [6, 2], "size": [0.4, 3.0], "height": 1}]})");
  PlanRequest request;
  request.start = s.start;
  request.map = World::fromScenario(s);
  request.timeout_s = 0.5;
  const PlanResult r = planWithPrior(request, straightPrior(4.0));
  EXPECT_TRUE(r.status == PlanStatus::kNoPath || r.status == PlanStatus::kTimedOut) << toString(r.status);
  EXPECT_TRUE(r.path.empty());
}

TEST(PlannerPlugin, StopIsAnEmptyMotion) {
  RobotFramePrior stop;
  const PlanResult r = planWithPrior(requestIn(oneObstacle()), stop);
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
  PlanRequest request = requestIn(w);
  request.map = nullptr;
  request.map_file = bt;
  EXPECT_EQ(planWithPrior(request, straightPrior(5.0)).status, PlanStatus::kOk);
  const auto free = World::freeSpace({1, 2, 0});
  EXPECT_TRUE(free->isFreeSpace());
  EXPECT_TRUE(free->isFree({10, 10, 1}));
  EXPECT_FALSE(free->isFree({14, 2, 0}));  // outside its 24 m square
}

TEST(PlannerPlugin, StatusNames) {
  EXPECT_EQ(toString(PlanStatus::kGoalAdjusted), "goal adjusted");
  EXPECT_EQ(toString(PlanStatus::kNotAMotion), "not a motion");
  EXPECT_EQ(toString(PlanStatus::kBadModel), "bad model");
}

}  // namespace
}  // namespace s2t::planning
