#include "dlm/model/atld.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dlm/model/diffusion_schedule.h"

namespace s2t::dlm::model {
namespace {

/// A forward motion that reaches `end` metres after `moving` poses, then holds.
geometry::Path2 padded(int moving, int horizon, double end, double jitter = 0.0) {
  geometry::Path2 p;
  for (int i = 1; i <= horizon; ++i) {
    const double s = std::min(1.0, double(i) / moving);
    const double wobble = i > moving ? jitter * std::sin(7.0 * i) : 0.0;
    p.push_back({end * s + wobble, 0.0, 0.0});
  }
  return p;
}

TEST(Atld, CutsAPaddedTrajectoryWhereTheMotionEnds) {
  for (int moving : {1, 5, 9, 14, 16}) {
    EXPECT_EQ(atldLength(padded(moving, 22, 3.0)), moving) << moving;
    // Jitter below epsilon in the hold does not move the cut.
    EXPECT_EQ(atldLength(padded(moving, 22, 3.0, 0.01)), moving) << moving;
  }
}

TEST(Atld, KeepsEverythingWhenTheMotionNeverSettles) {
  EXPECT_EQ(atldLength(padded(22, 22, 5.0)), 22);
  // Settled for fewer than lambda poses: not enough to tell, nothing is cut.
  EXPECT_EQ(atldLength(padded(17, 22, 5.0)), 22);
  EXPECT_EQ(atldLength({}), 0);
}

TEST(Atld, SlowCreepAboveEpsilonOverTheWindowIsNotConverged) {
  // 1 cm per pose: 7 cm over the lambda = 7 window, above epsilon = 3 cm.
  geometry::Path2 p = padded(5, 22, 2.0);
  for (int i = 5; i < 22; ++i) p[i].x += 0.01 * (i - 4);
  EXPECT_EQ(atldLength(p), 22);
  // A wider epsilon accepts it.
  EXPECT_LT(atldLength(p, {7, 0.2}), 22);
}

TEST(Atld, CutReplacesTheLastPoseByTheMeanOfTheHold) {
  geometry::Path2 p = padded(4, 12, 2.0);
  for (int i = 4; i < 12; ++i) p[i].y = (i % 2 ? 0.01 : -0.01);  // alternating jitter around 0
  p[3].y = 0.0;
  const geometry::Path2 cut = atldCut(p);
  ASSERT_EQ(cut.size(), 4u);
  EXPECT_NEAR(cut.back().x, 2.0, 1e-12);
  EXPECT_LT(std::abs(cut.back().y), 0.005);
}

TEST(DiffusionSchedule, CosineScheduleDecreasesFromNearlyOne) {
  const DiffusionSchedule s(100);
  EXPECT_GT(s.alphaBar(0), 0.99);
  EXPECT_LT(s.alphaBar(99), 1e-3);
  for (int t = 1; t < 100; ++t) EXPECT_LT(s.alphaBar(t), s.alphaBar(t - 1));
  EXPECT_THROW(DiffusionSchedule(1), std::invalid_argument);
}

TEST(DiffusionSchedule, SamplingStepsDescendToZero) {
  const DiffusionSchedule s(100);
  const std::vector<int> steps = s.samplingSteps(10);
  ASSERT_EQ(steps.size(), 10u);
  EXPECT_EQ(steps.front(), 99);
  EXPECT_EQ(steps[1], 88);
  EXPECT_EQ(steps.back(), 0);
  EXPECT_EQ(s.samplingSteps(100).back(), 0);
  EXPECT_THROW(s.samplingSteps(0), std::invalid_argument);
}

TEST(DiffusionSchedule, DeterministicDdimRecoversTheDataFromExactNoise) {
  // With the true noise as the prediction, eta = 0 steps land exactly on x0.
  const DiffusionSchedule s(100);
  const double x0 = 0.7, eps = -1.3;
  double x = std::sqrt(s.alphaBar(99)) * x0 + std::sqrt(1 - s.alphaBar(99)) * eps;
  const std::vector<int> steps = s.samplingSteps(5);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const int t = steps[i], prev = i + 1 < steps.size() ? steps[i + 1] : -1;
    const double x0_hat = (x - std::sqrt(1 - s.alphaBar(t)) * eps) / std::sqrt(s.alphaBar(t));
    const auto u = s.ddimUpdate(t, prev, 0.0);
    EXPECT_EQ(u.noise, 0.0);
    x = u.signal * x0_hat + u.direction * eps;
  }
  EXPECT_NEAR(x, x0, 1e-9);
}

}  // namespace
}  // namespace s2t::dlm::model
