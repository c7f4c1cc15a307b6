// A World follows what the range sensor saw: built from the robot's first map
// (hidden box left out) a pose at the box is free; after one scan integrated
// into that map, World::fromOcTree reports a collision there and low clearance
// in front of the box.

#include <gtest/gtest.h>

#include "maps/range_sensor.h"
#include "maps/scenario.h"
#include "planning/world.h"

namespace s2t::planning {
namespace {

TEST(LateObstacleWorld, AWorldFromTheUpdatedMapSeesTheBox) {
  const maps::Scenario s =
      maps::loadScenario(std::string(S2T_SOURCE_DIR) + "/scenarios/single_target_late_obstacle.json");
  const auto truth = maps::buildOcTree(s, maps::ObstacleSet::kAll);
  std::shared_ptr<octomap::OcTree> map = maps::buildOcTree(s, maps::ObstacleSet::kKnownAtStart);
  const geometry::Pose2 at_face{3.5, 4.0, 0.0};  // the body's front 0.15 m into the box (face at x = 3.7)
  const geometry::Pose2 before{3.05, 4.0, 0.0};  // the front 0.3 m before the face
  const auto first = World::fromOcTree(map, s.robot, s.area, s);
  EXPECT_TRUE(first->isFree(at_face));
  EXPECT_GT(first->clearance()->clearance(before), 1.0);

  const maps::RangeSensorOptions sensor;
  const geometry::Pose2 robot{1.7, 4.0, 0.0};  // 2 m before the face
  const std::size_t seen = maps::integrateScan(*map, maps::scanOcTree(*truth, robot, s.robot, sensor), sensor.range);
  ASSERT_GT(seen, 0u);
  const auto updated = World::fromOcTree(map, s.robot, s.area, s);
  EXPECT_FALSE(updated->isFree(at_face));
  EXPECT_LT(updated->clearance()->clearance(before), 0.35);
  EXPECT_GT(updated->clearance()->clearance(before), 0.0);
  EXPECT_TRUE(updated->isFree(before));
  EXPECT_TRUE(updated->isFree(s.start));
}

}  // namespace
}  // namespace s2t::planning
