#include "maps/distance_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "maps/scenario.h"

namespace s2t::maps {
namespace {

const std::string kScenarios = std::string(S2T_SOURCE_DIR) + "/scenarios/";

class DistanceFieldOnScenario : public testing::Test {
 protected:
  void SetUp() override {
    scenario_ = loadScenario(kScenarios + "single_target_three_obstacles.json");
    const auto tree = buildOcTree(scenario_);
    grid_ = std::make_unique<OccupancyGrid>(
        sliceOcTree(*tree, scenario_.robot.groundClearance(), scenario_.robot.height(), scenario_.area));
    field_ = std::make_unique<DistanceField>(*grid_);
  }
  /// The exact signed distance to the scenario's obstacles.
  double exact(const Eigen::Vector2d& p) const {
    double d = 1e9;
    for (const Obstacle& o : scenario_.obstacles) d = std::min(d, o.signedDistanceXY(p));
    return d;
  }
  Scenario scenario_;
  std::unique_ptr<OccupancyGrid> grid_;
  std::unique_ptr<DistanceField> field_;
};

TEST_F(DistanceFieldOnScenario, SliceCoversTheAreaWithKnownCells) {
  EXPECT_EQ(grid_->width(), 160);
  EXPECT_EQ(grid_->height(), 160);
  EXPECT_EQ(grid_->count(Cell::kUnknown), 0u);
  EXPECT_GT(grid_->count(Cell::kOccupied), 100u);
}

TEST_F(DistanceFieldOnScenario, MatchesTheExactDistanceWithinAVoxel) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 8.0);
  const double r = scenario_.resolution;
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector2d p(u(rng), u(rng));
    EXPECT_NEAR(field_->distance(p), exact(p), r) << p.transpose();
  }
}

TEST_F(DistanceFieldOnScenario, SignIsNegativeInsideAndPositiveOutside) {
  const Obstacle& cylinder = scenario_.obstacles[1];
  EXPECT_LT(field_->distance({cylinder.pose.x, cylinder.pose.y}), -0.25);
  EXPECT_GT(field_->distance({1.0, 1.0}), 1.0);
}

TEST_F(DistanceFieldOnScenario, GradientMatchesFiniteDifferences) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.3, 7.7);
  const double h = 1e-6;
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector2d p(u(rng), u(rng));
    Eigen::Vector2d g;
    field_->distance(p, g);
    const double gx =
        (field_->distance(p + Eigen::Vector2d(h, 0)) - field_->distance(p - Eigen::Vector2d(h, 0))) / (2 * h);
    const double gy =
        (field_->distance(p + Eigen::Vector2d(0, h)) - field_->distance(p - Eigen::Vector2d(0, h))) / (2 * h);
    EXPECT_NEAR(g.x(), gx, 1e-4) << p.transpose();
    EXPECT_NEAR(g.y(), gy, 1e-4) << p.transpose();
    ++checked;
  }
  EXPECT_EQ(checked, 2000);
}

TEST_F(DistanceFieldOnScenario, GradientPointsAwayFromTheObstacle) {
  const Obstacle& cylinder = scenario_.obstacles[1];
  Eigen::Vector2d g;
  field_->distance({cylinder.pose.x + 0.8, cylinder.pose.y}, g);
  EXPECT_GT(g.x(), 0.8);
  EXPECT_NEAR(g.norm(), 1.0, 0.15);
}

TEST(DistanceField, FreeGridGivesTheCap) {
  OccupancyGrid grid({0, 0}, 0.1, 10, 10);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x) grid.set(x, y, Cell::kFree);
  const DistanceField field(grid, false, 2.5);
  EXPECT_DOUBLE_EQ(field.distance({0.5, 0.5}), 2.5);
  // Unknown cells can be made to count as obstacles.
  grid.set(0, 0, Cell::kUnknown);
  const DistanceField cautious(grid, true);
  EXPECT_LT(cautious.cellDistance(0, 0), 0.0);
  EXPECT_NEAR(cautious.cellDistance(3, 0), 0.25, 1e-12);
}

}  // namespace
}  // namespace s2t::maps
