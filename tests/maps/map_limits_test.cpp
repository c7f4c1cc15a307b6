// The limits of core/limits.h on maps: every one is a MapError naming the
// field, never a crash, a hang or memory without bound (issue 16).
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "maps/map_error.h"
#include "maps/occupancy_grid.h"
#include "maps/octomap_io.h"
#include "maps/scenario.h"

namespace s2t::maps {
namespace {

const std::string kScenarios = std::string(S2T_SOURCE_DIR) + "/scenarios/";

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const MapError& e) {
    return e.what();
  }
  return "";
}

std::string scenarioText(const std::string& obstacles, const std::string& extra = "") {
  return R"({"format": "s2t-scenario", "version": 1, "area": {"min": [0, 0], "max": [8, 8]})" + extra +
         R"(, "obstacles": [)" + obstacles + "]}";
}

// A valid .bt whose header line "res" says another resolution.
std::string btWithResolution(const std::string& res) {
  const Scenario s = loadScenario(kScenarios + "single_target_one_obstacle.json");
  const std::string path = testing::TempDir() + "/res_" + res + ".bt";
  saveOcTree(*buildOcTree(s), path);
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  std::string text = bytes.str();
  const std::size_t at = text.find("\nres ");
  const std::size_t end = text.find('\n', at + 1);
  text.replace(at, end - at, "\nres " + res);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(MapLimits, ABtResolutionOutsideTheLimitIsABadMapNotACrash) {
  for (const std::string res : {"1e-5", "1e-7", "1e-9", "1e300", "0.001", "2"}) {
    const std::string path = btWithResolution(res);
    const std::string e = errorOf([&] { loadOcTree(path); });
    EXPECT_NE(e.find("res"), std::string::npos) << res << ": " << e;
    EXPECT_NE(e.find("the limit"), std::string::npos) << res << ": " << e;
  }
  EXPECT_EQ(errorOf([&] { loadOcTree(btWithResolution("0.05")); }), "");
}

TEST(MapLimits, ATreeBeyondOctomapsRangeIsABadMapInTheSlice) {
  octomap::OcTree tree(0.1);
  tree.updateNode(octomap::point3d(0, 0, 0.2f), true);
  const geometry::Area far{{1e4 - 12, -12}, {1e4 + 12, 12}};
  const std::string e = errorOf([&] { sliceOcTree(tree, 0.05, 0.4, far); });
  EXPECT_NE(e.find("area"), std::string::npos) << e;
  octomap::OcTree fine(1e-5);
  fine.updateNode(octomap::point3d(0, 0, 0), true);
  EXPECT_NE(errorOf([&] { sliceOcTree(fine, 0.0, 0.4); }).find("resolution"), std::string::npos);
}

TEST(MapLimits, EndlessStreamsAndDirectoriesAreRefusedQuickly) {
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_NE(errorOf([] { loadOcTree("/dev/zero"); }).find("larger than"), std::string::npos);
  EXPECT_NE(errorOf([] { loadScenario("/dev/zero"); }).find("larger than"), std::string::npos);
  EXPECT_NE(errorOf([] { loadScenario(testing::TempDir()); }).find("directory"), std::string::npos);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
}

TEST(MapLimits, ATallObstacleIsRefusedOrBuiltQuickly) {
  for (const std::string h : {"1e6", "1e9", "1000", "101"}) {
    const std::string e = errorOf([&] {
      parseScenario(scenarioText(R"({"type": "box", "center": [4, 4], "size": [1, 1], "height": )" + h + "}"));
    });
    EXPECT_NE(e.find("obstacles[0].height"), std::string::npos) << h << ": " << e;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Scenario s = parseScenario(scenarioText(R"({"type": "box", "center": [4, 4], "size": [1, 1], "height": 100})"));
  buildOcTree(s);
  // A bound on a hang, not a speed figure: the old builder spun without end at 1e6 m. The
  // tallest allowed box takes about a second in Release and 6 s under ASan on a loaded CPU.
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 60.0);
  Scenario made = s;  // made in code, past the parser: the builder refuses it too
  made.obstacles[0].height = 1e6;
  EXPECT_NE(errorOf([&] { buildOcTree(made); }).find("height"), std::string::npos);
}

TEST(MapLimits, TooManyObstaclesAreRefusedAndTheLimitBuildsInSeconds) {
  auto boxes = [](int n) {
    std::string text;
    for (int i = 0; i < n; ++i)
      text += std::string(i ? "," : "") + R"({"type": "cylinder", "radius": 0.05, "height": 1, "center": [)" +
              std::to_string(0.5 + (i % 30) * 0.25) + ", " + std::to_string(0.5 + (i / 30) * 0.2) + "]}";
    return text;
  };
  EXPECT_NE(errorOf([&] { parseScenario(scenarioText(boxes(1001))); }).find("obstacles"), std::string::npos);
  const auto t0 = std::chrono::steady_clock::now();
  buildOcTree(parseScenario(scenarioText(boxes(1000))));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
}

TEST(MapLimits, AnAreaFarFromTheOriginOrARobotTooLargeIsNamed) {
  const std::string far = R"({"format": "s2t-scenario", "version": 1, "area": {"min": [5000, 0], "max": [5008, 8]}})";
  EXPECT_NE(errorOf([&] { parseScenario(far); }).find("'area'"), std::string::npos);
  EXPECT_NE(errorOf([&] { parseScenario(scenarioText("", R"(, "robot": {"length": 1e300})")); }).find("robot.length"),
            std::string::npos);
}

TEST(MapLimits, TheAreasEdgeIsAWallInTheWalledGrid) {
  OccupancyGrid g({0, 0}, 0.5, 4, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) g.set(x, y, Cell::kFree);
  const OccupancyGrid w = walledIn(g);
  EXPECT_EQ(w.width(), 6);
  EXPECT_EQ(w.height(), 5);
  EXPECT_EQ(w.origin(), Eigen::Vector2d(-0.5, -0.5));
  EXPECT_EQ(w.count(Cell::kOccupied), 6u * 5u - 12u);
  EXPECT_EQ(w.at(1, 1), Cell::kFree);
}

}  // namespace
}  // namespace s2t::maps
