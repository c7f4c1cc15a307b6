// The late-obstacle trial's layouts: like the one-obstacle trial's, the box
// stands across the line from start to target, 4 to 6.5 m apart, and stays
// hidden, so the robot's first map has a clear line where the world has none.

#include <gtest/gtest.h>

#include "guidance/trial.h"
#include "maps/scenario.h"
#include "planning/world.h"

namespace s2t::guidance {
namespace {

const maps::Scenario& lateObstacle() {
  static const maps::Scenario s =
      maps::loadScenario(std::string(S2T_SOURCE_DIR) + "/scenarios/single_target_late_obstacle.json");
  return s;
}

TEST(LateObstacleLayout, PutsTheHiddenBoxAcrossTheStartTargetLine) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const maps::Scenario s = layOut(lateObstacle(), seed);
    ASSERT_EQ(s.obstacles.size(), 1u);
    ASSERT_EQ(s.targets.size(), 1u);
    const maps::Obstacle& box = s.obstacles[0];
    EXPECT_TRUE(box.hidden) << seed;
    const Eigen::Vector2d a(s.start.x, s.start.y), b = s.targets[0];
    EXPECT_GE((b - a).norm(), 4.0) << seed;
    EXPECT_LE((b - a).norm(), 6.5) << seed;
    bool crosses = false;
    for (int i = 0; i <= 100; ++i) crosses |= box.containsXY(a + (b - a) * (i / 100.0));
    EXPECT_TRUE(crosses) << seed;
    // In the world the middle of the line is blocked; in the robot's first map it is free.
    const Eigen::Vector2d mid = box.pose.x * Eigen::Vector2d::UnitX() + box.pose.y * Eigen::Vector2d::UnitY();
    const double heading = std::atan2(b.y() - a.y(), b.x() - a.x());
    const auto world = planning::World::fromScenario(s);
    const auto known = planning::World::fromScenario(s, maps::ObstacleSet::kKnownAtStart);
    EXPECT_FALSE(world->isFree({mid.x(), mid.y(), heading})) << seed;
    EXPECT_TRUE(known->isFree({mid.x(), mid.y(), heading})) << seed;
    EXPECT_TRUE(world->isFree(s.start)) << seed;
    EXPECT_TRUE(world->isFree({b.x(), b.y(), heading})) << seed;
    ASSERT_TRUE(known->scenario().has_value());
    EXPECT_TRUE(known->scenario()->obstacles[0].hidden);  // pictures still know the box
  }
}

}  // namespace
}  // namespace s2t::guidance
