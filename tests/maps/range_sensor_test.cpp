// The simulated range sensor: rays stop at the first occupied voxel, within
// its range; a scan of an obstacle the robot did not know makes it occupied
// in the robot's map (and in the distance field built on it); known obstacles
// survive any number of scans; everything is deterministic and bad input is
// refused.

#include "maps/range_sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "maps/distance_field.h"
#include "maps/occupancy_grid.h"
#include "maps/scenario.h"

namespace s2t::maps {
namespace {

const std::string kScenarios = std::string(S2T_SOURCE_DIR) + "/scenarios/";

// An 8 m x 8 m room with one 0.6 m x 1.2 m box at (4, 4): its face towards -x at x = 3.7.
Scenario room(bool hidden) {
  Scenario s;
  s.name = "room";
  s.area = {{0, 0}, {8, 8}};
  Obstacle box;
  box.pose = {4.0, 4.0, 0.0};
  box.size = {0.6, 1.2};
  box.height = 0.8;
  box.hidden = hidden;
  s.obstacles = {box};
  return s;
}

bool occupiedAt(const octomap::OcTree& t, double x, double y, double z = 0.225) {
  const octomap::OcTreeNode* n = t.search(x, y, z);
  return n && t.isNodeOccupied(n);
}

RangeSensorOptions oneRay(double range = 4.0) {
  RangeSensorOptions o;
  o.rays = 1;
  o.range = range;
  return o;
}

TEST(RangeSensor, ARayTwoMetresFromABoxHitsItsFace) {
  const auto world = buildOcTree(room(false));
  const RangeScan scan = scanOcTree(*world, {1.7, 4.0, 0.0}, Footprint(), oneRay());
  ASSERT_EQ(scan.ends.size(), 1u);
  ASSERT_TRUE(scan.hit[0]);
  EXPECT_NEAR(scan.origin.z(), 0.5 * (0.05 + 0.40), 1e-12);  // the middle of the body's band
  EXPECT_NEAR(scan.ends[0].x(), 3.7, 0.05);                  // the face, within a voxel
  EXPECT_NEAR(scan.ends[0].y(), 4.0, 1e-6);
  EXPECT_NEAR((scan.ends[0] - scan.origin).norm(), 2.0, 0.05);
  EXPECT_TRUE(occupiedAt(*world, scan.ends[0].x(), scan.ends[0].y(), scan.ends[0].z()));
  // Slanted rays hit the face too, where the line through the origin meets it.
  RangeSensorOptions fan;
  fan.rays = 5;
  fan.field_of_view = 0.4;
  const RangeScan slanted = scanOcTree(*world, {1.7, 4.0, 0.0}, Footprint(), fan);
  for (std::size_t i = 0; i < slanted.ends.size(); ++i) {
    ASSERT_TRUE(slanted.hit[i]) << i;
    const double a = -0.2 + 0.1 * i;
    EXPECT_NEAR(slanted.ends[i].x(), 3.7, 0.05) << i;
    EXPECT_NEAR(slanted.ends[i].y(), 4.0 + 2.0 * std::tan(a), 0.05) << i;
  }
}

TEST(RangeSensor, ARayWithNothingInRangeReportsNoHit) {
  const auto world = buildOcTree(room(false));
  // Along +y nothing stands; towards the box, the box is 2 m off and the range 1.5 m.
  for (const auto& [theta, range] : {std::pair{geometry::kPi / 2, 3.0}, std::pair{0.0, 1.5}}) {
    const RangeScan scan = scanOcTree(*world, {1.7, 4.0, theta}, Footprint(), oneRay(range));
    ASSERT_EQ(scan.hit.size(), 1u);
    EXPECT_FALSE(scan.hit[0]) << theta;
    EXPECT_NEAR((scan.ends[0] - scan.origin).norm(), range, 1e-9) << theta;
  }
  // Past the area's edge the tree knows nothing; unknown is not an obstacle.
  const RangeScan out = scanOcTree(*world, {1.0, 4.0, geometry::kPi}, Footprint(), oneRay(3.0));
  EXPECT_FALSE(out.hit[0]);
}

TEST(RangeSensor, TheRaysSpreadOverTheFieldOfViewCentredOnTheHeading) {
  const auto world = buildOcTree(room(false));
  RangeSensorOptions o;
  o.rays = 4;
  o.range = 1.0;
  const RangeScan all_round = scanOcTree(*world, {6.0, 6.0, 0.3}, Footprint(), o);
  ASSERT_EQ(all_round.ends.size(), 4u);
  for (int i = 0; i < 4; ++i) {  // from straight behind, counter-clockwise, a quarter turn apart
    const Eigen::Vector3d d = all_round.ends[i] - all_round.origin;
    EXPECT_NEAR(std::atan2(d.y(), d.x()), geometry::wrapAngle(0.3 - geometry::kPi + i * geometry::kPi / 2), 1e-9);
  }
  o.field_of_view = 1.0;
  o.rays = 3;
  const RangeScan fan = scanOcTree(*world, {6.0, 6.0, 0.3}, Footprint(), o);
  for (int i = 0; i < 3; ++i) {  // both edges seen
    const Eigen::Vector3d d = fan.ends[i] - fan.origin;
    EXPECT_NEAR(std::atan2(d.y(), d.x()), 0.3 - 0.5 + 0.5 * i, 1e-9);
  }
  o.height = 0.1;
  EXPECT_DOUBLE_EQ(scanOcTree(*world, {6.0, 6.0, 0.3}, Footprint(), o).origin.z(), 0.1);
}

TEST(RangeSensor, AScanOfAHiddenBoxPutsItInTheMapAndTheDistanceField) {
  const Scenario s = room(true);
  const auto world = buildOcTree(s, ObstacleSet::kAll);
  const auto map = buildOcTree(s, ObstacleSet::kKnownAtStart);
  const Footprint robot;
  const auto field = [&] { return DistanceField(sliceOcTree(*map, robot.groundClearance(), robot.height(), s.area)); };
  ASSERT_FALSE(occupiedAt(*map, 3.725, 4.0));
  EXPECT_GT(field().distance({3.6, 4.0}), 1.0);

  const RangeSensorOptions sensor;
  const RangeScan scan = scanOcTree(*world, {1.7, 4.0, 0.0}, robot, sensor);
  const std::size_t seen = integrateScan(*map, scan, sensor.range);
  // The face towards the robot, 1.2 m wide: about 24 voxels in the band, more where rays meet the corners.
  EXPECT_GE(seen, 20u);
  for (double y = 3.45; y < 4.55; y += 0.05) EXPECT_TRUE(occupiedAt(*map, 3.725, y)) << y;
  EXPECT_FALSE(occupiedAt(*map, 3.675, 4.0));  // nothing grew in front of the face
  EXPECT_LT(field().distance({3.6, 4.0}), 0.15);
  EXPECT_LT(field().distance({3.75, 4.0}), 0.0);  // inside what was seen
  // The same scan again brings nothing new: the caller keeps its World.
  EXPECT_EQ(integrateScan(*map, scan, sensor.range), 0u);
  // Free space was seen too: what the rays crossed is free, not occupied.
  EXPECT_FALSE(occupiedAt(*map, 2.5, 4.0));
  EXPECT_FALSE(occupiedAt(*map, 1.7, 6.0));
}

TEST(RangeSensor, RaysThatHitNothingMarkNoEndOccupied) {
  const Scenario s = room(true);
  const auto world = buildOcTree(s);
  auto map = buildOcTree(s, ObstacleSet::kKnownAtStart);
  const RangeScan scan = scanOcTree(*world, {6.0, 6.0, 0.0}, Footprint(), oneRay(1.0));
  ASSERT_FALSE(scan.hit[0]);
  EXPECT_EQ(integrateScan(*map, scan, 1.0), 0u);
  for (double x = 6.0; x < 7.2; x += 0.05) EXPECT_FALSE(occupiedAt(*map, x, 6.0)) << x;
}

TEST(RangeSensor, KnownBoxesSurviveRepeatedScansFromAllAround) {
  const Scenario s = room(false);
  const auto world = buildOcTree(s);
  auto map = buildOcTree(s, ObstacleSet::kKnownAtStart);
  std::vector<octomap::OcTreeKey> box;
  const double r = s.resolution;
  for (double x = s.area.min.x() + r / 2; x < s.area.max.x(); x += r)
    for (double y = s.area.min.y() + r / 2; y < s.area.max.y(); y += r)
      for (double z = r / 2; z < 0.4; z += r)
        if (occupiedAt(*map, x, y, z)) box.push_back(map->coordToKey(x, y, z));
  ASSERT_GT(box.size(), 100u);
  // Poses on circles round the box, their rays grazing its faces and corners at every angle, and
  // at the band's voxel boundaries: more scans than the misses a voxel at the clamping maximum takes.
  RangeSensorOptions sensor;
  sensor.rays = 720;
  for (int round = 0; round < 2; ++round)
    for (double radius : {0.9, 1.5, 2.5})
      for (int k = 0; k < 24; ++k) {
        const double a = 2 * geometry::kPi * k / 24 + 0.013 * round;
        const geometry::Pose2 pose{4.0 + radius * std::cos(a), 4.0 + radius * std::sin(a), a + geometry::kPi};
        for (double height : {0.1, 0.35}) {
          sensor.height = height;
          EXPECT_EQ(integrateScan(*map, scanOcTree(*world, pose, Footprint(), sensor), sensor.range), 0u);
        }
      }
  std::size_t lost = 0;
  for (const octomap::OcTreeKey& k : box) lost += !map->isNodeOccupied(map->search(k));
  EXPECT_EQ(lost, 0u) << "of " << box.size() << " voxels of the known box";
}

TEST(RangeSensor, AMissThroughAKnownObstacleDoesNotWearItAway) {
  // A ray that, traversed voxel by voxel, crosses a voxel the map holds occupied: what a ray grazing
  // a corner does when its traversal differs by a hair from castRay's. Taken as OctoMap's
  // probabilistic update, ten such scans would make the box's face free.
  auto map = buildOcTree(room(false));
  RangeScan scan;
  scan.origin = {1.7, 4.0, 0.225};
  scan.ends = {{5.7, 4.0, 0.225}};
  scan.hit = {false};
  for (int i = 0; i < 20; ++i) EXPECT_EQ(integrateScan(*map, scan, 4.0), 0u);
  for (double x = 3.725; x < 4.3; x += 0.05) EXPECT_TRUE(occupiedAt(*map, x, 4.0)) << x;
  EXPECT_FALSE(occupiedAt(*map, 4.5, 4.0));  // beyond the box the ray still clears
}

TEST(RangeSensor, IsDeterministic) {
  const Scenario s = loadScenario(kScenarios + "single_target_three_obstacles.json");
  const auto world = buildOcTree(s);
  const RangeScan a = scanOcTree(*world, s.start, s.robot), b = scanOcTree(*world, s.start, s.robot);
  EXPECT_EQ(a.ends, b.ends);
  EXPECT_EQ(a.hit, b.hit);
  auto m1 = buildOcTree(s), m2 = buildOcTree(s);
  integrateScan(*m1, a, 4.0);
  integrateScan(*m2, b, 4.0);
  std::ostringstream t1, t2;
  m1->writeBinaryConst(t1);
  m2->writeBinaryConst(t2);
  EXPECT_EQ(t1.str(), t2.str());
}

TEST(RangeSensor, BadInputIsRefused) {
  const auto world = buildOcTree(room(false));
  const geometry::Pose2 pose{1.7, 4.0, 0.0};
  RangeSensorOptions o;
  o.range = 0;
  EXPECT_THROW(scanOcTree(*world, pose, Footprint(), o), std::invalid_argument);
  o = {};
  o.range = std::nan("");
  EXPECT_THROW(scanOcTree(*world, pose, Footprint(), o), std::invalid_argument);
  o = {};
  o.rays = 0;
  EXPECT_THROW(scanOcTree(*world, pose, Footprint(), o), std::invalid_argument);
  o = {};
  o.field_of_view = 7.0;
  EXPECT_THROW(scanOcTree(*world, pose, Footprint(), o), std::invalid_argument);
  EXPECT_THROW(scanOcTree(*world, {std::nan(""), 0, 0}, Footprint()), std::invalid_argument);
  RangeScan scan = scanOcTree(*world, pose, Footprint(), oneRay());
  auto map = buildOcTree(room(false));
  EXPECT_THROW(integrateScan(*map, scan, -1.0), std::invalid_argument);
  scan.hit.push_back(false);
  EXPECT_THROW(integrateScan(*map, scan, 4.0), std::invalid_argument);
  scan.hit.pop_back();
  scan.ends[0].x() = std::nan("");
  EXPECT_THROW(integrateScan(*map, scan, 4.0), std::invalid_argument);
}

}  // namespace
}  // namespace s2t::maps
