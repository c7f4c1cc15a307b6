#include "constraints/footprint_clearance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "constraints/collision_checker.h"
#include "maps/scenario.h"

namespace s2t::constraints {
namespace {

using geometry::Pose2;

class FootprintClearanceOnScenario : public testing::Test {
 protected:
  void SetUp() override {
    scenario_ = maps::loadScenario(std::string(S2T_SOURCE_DIR) + "/scenarios/single_target_three_obstacles.json");
    tree_ = maps::buildOcTree(scenario_);
    auto grid = maps::sliceOcTree(*tree_, scenario_.robot.groundClearance(), scenario_.robot.height(), scenario_.area);
    clearance_ = std::make_unique<FootprintClearance>(std::make_shared<maps::DistanceField>(grid), scenario_.robot);
  }
  maps::Scenario scenario_;
  std::shared_ptr<octomap::OcTree> tree_;
  std::unique_ptr<FootprintClearance> clearance_;
};

TEST_F(FootprintClearanceOnScenario, ClearanceAboveOneVoxelImpliesAFreeBody) {
  const CollisionChecker checker(tree_, scenario_.robot);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.5, 7.5), a(-M_PI, M_PI);
  int positive = 0, negative_and_colliding = 0, negative = 0;
  for (int i = 0; i < 3000; ++i) {
    const Pose2 p{u(rng), u(rng), a(rng)};
    const double c = clearance_->clearance(p);
    if (c > scenario_.resolution) {
      ++positive;
      EXPECT_FALSE(checker.inCollision(p)) << p.x << ", " << p.y << ", " << p.theta << " clearance " << c;
    } else if (c < -0.1) {
      ++negative;
      negative_and_colliding += checker.inCollision(p);
    }
  }
  EXPECT_GT(positive, 2000);
  EXPECT_GT(negative, 20);
  EXPECT_GT(negative_and_colliding, negative * 0.8);  // the cover overshoots the box, not by much
}

TEST_F(FootprintClearanceOnScenario, GradientMatchesFiniteDifferences) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(1.0, 7.0), a(-M_PI, M_PI);
  const double h = 1e-6;
  for (int i = 0; i < 500; ++i) {
    const Pose2 p{u(rng), u(rng), a(rng)};
    std::vector<double> values;
    std::vector<Eigen::Vector3d> gradients;
    clearance_->circleClearances(p, values, &gradients);
    for (int k = 0; k < 3; ++k) {
      Pose2 hi = p, lo = p;
      (k == 0 ? hi.x : k == 1 ? hi.y : hi.theta) += h;
      (k == 0 ? lo.x : k == 1 ? lo.y : lo.theta) -= h;
      std::vector<double> vh, vl;
      clearance_->circleClearances(hi, vh);
      clearance_->circleClearances(lo, vl);
      for (std::size_t c = 0; c < values.size(); ++c)
        EXPECT_NEAR(gradients[c][k], (vh[c] - vl[c]) / (2 * h), 1e-4) << "circle " << c << " coordinate " << k;
    }
  }
}

}  // namespace
}  // namespace s2t::constraints
