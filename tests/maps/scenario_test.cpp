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
                           "single_target_three_obstacles", "single_target_implicit", "single_target_late_obstacle"}) {
    const Scenario s = loadScenario(kScenarios + name + ".json");
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(s.trial, name);
    EXPECT_DOUBLE_EQ(s.area.size().x() * s.area.size().y(), 64.0) << name;
    EXPECT_FALSE(s.targets.empty()) << name;
  }
  EXPECT_EQ(loadScenario(kScenarios + "two_targets_clear.json").targets.size(), 2u);
  EXPECT_EQ(loadScenario(kScenarios + "single_target_three_obstacles.json").obstacles.size(), 3u);
  // Only the late-obstacle scenario hides anything: the paper's five are known from the start.
  for (const char* name : {"single_target_clear", "two_targets_clear", "single_target_one_obstacle",
                           "single_target_three_obstacles", "single_target_implicit"})
    for (const Obstacle& o : loadScenario(kScenarios + name + ".json").obstacles) EXPECT_FALSE(o.hidden) << name;
  const Scenario late = loadScenario(kScenarios + "single_target_late_obstacle.json");
  ASSERT_EQ(late.obstacles.size(), 1u);
  EXPECT_TRUE(late.obstacles[0].hidden);
}

TEST(Scenario, JsonRoundTrips) {
  const Scenario a = loadScenario(kScenarios + "single_target_three_obstacles.json");
  const Scenario b = parseScenario(toJson(a));
  EXPECT_EQ(toJson(a), toJson(b));
  EXPECT_EQ(b.obstacles[1].shape, Obstacle::Shape::kCylinder);
}

TEST(Scenario, HiddenRoundTripsAndIsWrittenOnlyWhenTrue) {
  const Scenario a = parseScenario(minimal(R"(, "obstacles": [
      {"type": "box", "center": [0.5, 0.5], "size": [0.2, 0.2], "height": 1, "hidden": true},
      {"type": "cylinder", "center": [1.5, 1.5], "radius": 0.2, "height": 1, "hidden": false},
      {"type": "cylinder", "center": [1.5, 0.5], "radius": 0.2, "height": 1}])"));
  ASSERT_EQ(a.obstacles.size(), 3u);
  EXPECT_TRUE(a.obstacles[0].hidden);
  EXPECT_FALSE(a.obstacles[1].hidden);
  EXPECT_FALSE(a.obstacles[2].hidden);
  const std::string text = toJson(a);
  std::size_t count = 0;
  for (std::size_t at = text.find("\"hidden\""); at != std::string::npos; at = text.find("\"hidden\"", at + 1)) ++count;
  EXPECT_EQ(count, 1u) << text;
  const Scenario b = parseScenario(text);
  EXPECT_TRUE(b.obstacles[0].hidden);
  EXPECT_FALSE(b.obstacles[1].hidden);
  EXPECT_EQ(toJson(b), text);
}

TEST(Scenario, AHiddenThatIsNotABooleanIsRefused) {
  for (const char* value : {"\"yes\"", "1", "null", "[true]"}) {
    const std::string e = errorOf(minimal(
        std::string(
            R"(, "obstacles": [{"type": "box", "center": [1, 1], "size": [0.2, 0.2], "height": 1, "hidden": )") +
        value + "}]"));
    EXPECT_NE(e.find("test.json: 'obstacles[0].hidden' must be true or false"), std::string::npos)
        << value << ": " << e;
  }
}

TEST(Scenario, HiddenObstaclesAreLeftOutOfTheMapKnownAtStart) {
  const Scenario s = parseScenario(minimal(R"(, "obstacles": [
      {"type": "box", "center": [0.5, 0.5], "size": [0.4, 0.4], "height": 1, "hidden": true},
      {"type": "cylinder", "center": [1.5, 1.5], "radius": 0.2, "height": 1}])"));
  const auto all = buildOcTree(s), same = buildOcTree(s, ObstacleSet::kAll);
  const auto known = buildOcTree(s, ObstacleSet::kKnownAtStart);
  const auto occupied = [](const octomap::OcTree& t, double x, double y) {
    const octomap::OcTreeNode* n = t.search(x, y, 0.2);
    if (!n) ADD_FAILURE() << "unknown voxel at " << x << ", " << y;
    return n && t.isNodeOccupied(n);
  };
  EXPECT_TRUE(occupied(*all, 0.5, 0.5));     // the hidden box is in the world...
  EXPECT_FALSE(occupied(*known, 0.5, 0.5));  // ...but free in the robot's first map, not unknown
  EXPECT_TRUE(occupied(*all, 1.5, 1.5));     // the known cylinder is in both
  EXPECT_TRUE(occupied(*known, 1.5, 1.5));
  EXPECT_EQ(all->size(), same->size());  // kAll is the default
  std::size_t in_all = 0, in_known = 0;
  for (auto it = all->begin_leafs(); it != all->end_leafs(); ++it) in_all += all->isNodeOccupied(*it);
  for (auto it = known->begin_leafs(); it != known->end_leafs(); ++it) in_known += known->isNodeOccupied(*it);
  EXPECT_LT(in_known, in_all);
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
