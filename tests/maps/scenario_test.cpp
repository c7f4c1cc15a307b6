#include "maps/scenario.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "maps/map_error.h"

namespace s2t::maps {
namespace {

const std::string kScenarios = std::string(S2T_SOURCE_DIR) + "/scenarios/";

std::string minimal(const std::string& extra = "") {
  return R"({"format": "s2t-scenario", "version": 1, "area": {"min": [0, 0], "max": [2, 2]})" + extra + "}";
}

/// The error message parseScenario gives, or "" when it parses.
std::string errorOf(const std::string& json) {
  try {
    parseScenario(json, "test.json");
  } catch (const MapError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, AllBundledScenariosLoad) {
  for (const char* name : {"single_target_clear", "two_targets_clear", "single_target_one_obstacle",
                           "single_target_three_obstacles", "single_target_implicit"}) {
    const Scenario s = loadScenario(kScenarios + name + ".json");
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(s.trial, name);
    EXPECT_DOUBLE_EQ(s.area.size().x() * s.area.size().y(), 64.0) << name;
    EXPECT_FALSE(s.targets.empty()) << name;
  }
  EXPECT_EQ(loadScenario(kScenarios + "two_targets_clear.json").targets.size(), 2u);
  EXPECT_EQ(loadScenario(kScenarios + "single_target_three_obstacles.json").obstacles.size(), 3u);
}

TEST(Scenario, JsonRoundTrips) {
  const Scenario a = loadScenario(kScenarios + "single_target_three_obstacles.json");
  const Scenario b = parseScenario(toJson(a));
  EXPECT_EQ(toJson(a), toJson(b));
  EXPECT_EQ(b.obstacles[1].shape, Obstacle::Shape::kCylinder);
}

TEST(Scenario, BadInputNamesTheFileAndTheProblem) {
  EXPECT_EQ(errorOf(minimal()), "");
  EXPECT_NE(errorOf("{not json").find("test.json: not valid JSON"), std::string::npos);
  EXPECT_NE(errorOf(minimal(R"(, "colour": "red")")).find("'colour' is not a known key"), std::string::npos);
  EXPECT_NE(errorOf(R"({"format": "s2t-scenario", "version": 1, "area": {"min": [0, 0], "max": [-2, 2]}})")
                .find("positive size"),
            std::string::npos);
  EXPECT_NE(errorOf(minimal(R"(, "resolution": -0.05)")).find("'resolution' must be positive"), std::string::npos);
  EXPECT_NE(errorOf(minimal(R"(, "start": [NaN, 0, 0])")).find("not valid JSON"), std::string::npos);
  EXPECT_NE(errorOf(minimal(R"(, "start": [1e999, 0, 0])")).find("overflow"), std::string::npos);
  EXPECT_NE(errorOf(minimal(R"(, "start": [5, 0, 0])")).find("'start' lies outside the area"), std::string::npos);
  EXPECT_NE(errorOf(minimal(R"(, "obstacles": [{"type": "box", "center": [1, 1], "size": [-1, 1], "height": 1}])"))
                .find("obstacles[0].size"),
            std::string::npos);
  EXPECT_NE(errorOf(minimal(R"(, "obstacles": [{"type": "cone", "center": [1, 1], "height": 1}])"))
                .find("\"box\" or \"cylinder\""),
            std::string::npos);
  EXPECT_NE(
      errorOf(
          minimal(
              R"(, "obstacles": [{"type": "cylinder", "center": [1, 1], "radius": 0.2, "height": 1, "yaw": 0, "colour": 1}])"))
          .find("obstacles[0].colour"),
      std::string::npos);
  EXPECT_NE(
      errorOf(R"({"format": "s2t-scenario", "version": 2, "area": {"min": [0, 0], "max": [2, 2]}})").find("version"),
      std::string::npos);
  EXPECT_NE(errorOf(R"({"version": 1, "area": {"min": [0, 0], "max": [2, 2]}})").find("'format' is missing"),
            std::string::npos);
  // The map keeps a trial's name (guidance knows the trials), but it must be a name.
  EXPECT_EQ(errorOf(minimal(R"(, "trial": "some_other_trial")")), "");
  EXPECT_NE(errorOf(minimal(R"(, "trial": "Two Targets!")")).find("is not a trial name"), std::string::npos);
}

TEST(Scenario, MissingAndEmptyFilesAreRefused) {
  try {
    loadScenario("/nonexistent/dir/scene.json");
    FAIL() << "no error for a missing file";
  } catch (const MapError& e) {
    EXPECT_EQ(e.source(), "/nonexistent/dir/scene.json");
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
  const std::string empty = testing::TempDir() + "empty_scenario.json";
  std::ofstream(empty).close();
  EXPECT_THROW(loadScenario(empty), MapError);
}

TEST(Scenario, ObstacleSignedDistance) {
  Obstacle box;
  box.pose = {1.0, 1.0, M_PI / 2};  // a 2 x 0.5 box turned to lie along y
  box.size = {2.0, 0.5};
  EXPECT_NEAR(box.signedDistanceXY({1.0, 1.0}), -0.25, 1e-12);
  EXPECT_NEAR(box.signedDistanceXY({1.0, 2.5}), 0.5, 1e-12);
  EXPECT_NEAR(box.signedDistanceXY({2.0, 1.0}), 0.75, 1e-12);
  Obstacle cylinder;
  cylinder.shape = Obstacle::Shape::kCylinder;
  cylinder.pose = {0, 0, 0};
  cylinder.radius = 0.5;
  EXPECT_NEAR(cylinder.signedDistanceXY({1.0, 0.0}), 0.5, 1e-12);
}

TEST(Scenario, OcTreeOccupiedVoxelsMatchTheObstacles) {
  const Scenario s = loadScenario(kScenarios + "single_target_three_obstacles.json");
  const auto tree = buildOcTree(s);
  // Every occupied leaf voxel lies inside some obstacle, below its height.
  std::size_t occupied_leaves = 0;
  for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it) {
    if (!tree->isNodeOccupied(*it)) continue;
    ++occupied_leaves;
    bool inside = false;
    for (const Obstacle& o : s.obstacles)
      inside |= o.containsXY({it.getX(), it.getY()}) && it.getZ() < o.height && it.getZ() > 0.0;
    EXPECT_TRUE(inside) << "occupied voxel at " << it.getX() << ", " << it.getY() << ", " << it.getZ();
  }
  EXPECT_GT(occupied_leaves, 0u);
  // Every voxel centre of the robot's band is occupied exactly when it is inside an obstacle.
  const double r = s.resolution;
  std::size_t inside_count = 0;
  for (double x = s.area.min.x() + r / 2; x < s.area.max.x(); x += r)
    for (double y = s.area.min.y() + r / 2; y < s.area.max.y(); y += r) {
      bool inside = false;
      for (const Obstacle& o : s.obstacles) inside |= o.containsXY({x, y});
      const octomap::OcTreeNode* node = tree->search(x, y, 0.2);
      ASSERT_NE(node, nullptr) << "unknown voxel inside the area at " << x << ", " << y;
      EXPECT_EQ(tree->isNodeOccupied(node), inside) << x << ", " << y;
      inside_count += inside;
    }
  // The voxel count matches the obstacles' floor area within the boundary voxels.
  double area = 0.0;
  for (const Obstacle& o : s.obstacles)
    area += o.shape == Obstacle::Shape::kBox ? o.size.x() * o.size.y() : M_PI * o.radius * o.radius;
  EXPECT_NEAR(inside_count * r * r, area, 0.15 * area);
  // The floor is not an obstacle, and the band above the robot is left unknown in free space.
  EXPECT_EQ(tree->search(0.5, 0.5, -0.025), nullptr);
  EXPECT_FALSE(tree->isNodeOccupied(tree->search(0.5, 0.5, 0.025)));
}

}  // namespace
}  // namespace s2t::maps
