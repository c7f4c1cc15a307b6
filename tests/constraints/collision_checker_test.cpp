#include "constraints/collision_checker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "maps/distance_field.h"
#include "maps/scenario.h"

namespace s2t::constraints {
namespace {

using geometry::Pose2;

const std::string kScenarios = std::string(S2T_SOURCE_DIR) + "/scenarios/";

maps::Scenario boxScenario() {
  return maps::parseScenario(R"({"format": "s2t-scenario", "version": 1,
      "area": {"min": [0, 0], "max": [4, 4]},
      "obstacles": [{"type": "box", "center": [2, 2], "size": [0.4, 0.4], "height": 1.0}]})");
}

TEST(CollisionChecker, BoxAtAndAwayFromAnObstacle) {
  const maps::Scenario s = boxScenario();
  const CollisionChecker checker(maps::buildOcTree(s), s.robot);
  EXPECT_TRUE(checker.inCollision({2.0, 2.0, 0.3}));
  EXPECT_TRUE(checker.inCollision({2.5, 2.0, 0.0}));       // the nose reaches into the box
  EXPECT_FALSE(checker.inCollision({2.6, 2.0, 0.0}));      // 0.05 in front of it
  EXPECT_FALSE(checker.inCollision({2.0, 2.4, 0.0}));      // beside it: half-width 0.155
  EXPECT_TRUE(checker.inCollision({2.0, 2.4, M_PI / 2}));  // turned, the body reaches it
  EXPECT_TRUE(checker.inCollision({std::nan(""), 1.0, 0.0}));
}

TEST(CollisionChecker, PathCheckCatchesACornerClippedBetweenValidWaypoints) {
  const maps::Scenario s = boxScenario();
  const CollisionChecker checker(maps::buildOcTree(s), s.robot);
  const Pose2 a{1.6, 2.9, 0.0}, b{2.9, 1.6, 0.0};
  ASSERT_FALSE(checker.inCollision(a));
  ASSERT_FALSE(checker.inCollision(b));
  const PathCheck clipped = checker.checkPath({{1.0, 2.9, 0.0}, a, b});
  EXPECT_FALSE(clipped.collision_free);
  EXPECT_EQ(clipped.segment, 1u);
  EXPECT_TRUE(checker.inCollision(clipped.first_collision));
  // Around the box instead: free, and checked at least every 2 cm.
  const geometry::Path2 around{a, {3.0, 2.9, 0.0}, {3.0, 2.9, -M_PI / 2}, {3.0, 1.6, -M_PI / 2}};
  const PathCheck ok = checker.checkPath(around);
  EXPECT_TRUE(ok.collision_free);
  EXPECT_GE(ok.poses_checked, static_cast<std::size_t>(geometry::pathLength(around) / 0.02));
}

TEST(CollisionChecker, FclAndTheDistanceFieldAgreeExceptAtTheBoundary) {
  const maps::Scenario s = maps::loadScenario(kScenarios + "single_target_three_obstacles.json");
  const auto tree = maps::buildOcTree(s);
  const CollisionChecker checker(tree, s.robot);
  const maps::DistanceField field(maps::sliceOcTree(*tree, s.robot.groundClearance(), s.robot.height(), s.area));
  // The field's own verdict on the box: the least distance over a 2 cm lattice of body points.
  auto fieldClearance = [&](const Pose2& p) {
    double least = 1e9;
    const double hl = s.robot.length() / 2, hw = s.robot.width() / 2;
    for (double lx = -hl; lx <= hl + 1e-9; lx += hl / 17.5)
      for (double ly = -hw; ly <= hw + 1e-9; ly += hw / 7.75) {
        const Pose2 w = geometry::compose(p, Pose2{lx, ly, 0.0});
        least = std::min(least, field.distance({w.x, w.y}));
      }
    return least;
  };
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> along(0.0, 1.0), angle(-M_PI, M_PI), jitter(-1.2, 1.2);
  int collide = 0, free = 0, boundary = 0;
  for (int i = 0; i < 10000; ++i) {
    // Half the poses near an obstacle, half anywhere, so both verdicts occur often.
    const maps::Obstacle& o = s.obstacles[i % s.obstacles.size()];
    const Pose2 p = i % 2 ? Pose2{o.pose.x + jitter(rng), o.pose.y + jitter(rng), angle(rng)}
                          : Pose2{8.0 * along(rng), 8.0 * along(rng), angle(rng)};
    const double d = fieldClearance(p);
    if (std::abs(d) <= s.resolution) {
      ++boundary;
      continue;
    }
    const bool fcl = checker.inCollision(p);
    EXPECT_EQ(fcl, d < 0.0) << "pose " << p.x << ", " << p.y << ", " << p.theta << " field clearance " << d;
    (fcl ? collide : free)++;
  }
  EXPECT_GT(collide, 1000);
  EXPECT_GT(free, 5000);
  EXPECT_LT(boundary, 2500);
}

TEST(CollisionChecker, RefusesAnEmptyMap) {
  EXPECT_THROW(CollisionChecker(std::make_shared<octomap::OcTree>(0.05), maps::Footprint()), std::invalid_argument);
  EXPECT_THROW(CollisionChecker(nullptr, maps::Footprint()), std::invalid_argument);
}

}  // namespace
}  // namespace s2t::constraints
