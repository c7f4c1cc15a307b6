// Driving as a robot does: the unicycle base's limits and noise, Kanayama's
// tracking law on timed paths (forward, turns in place, reverse), and how the
// feedback holds the robot on its path where open loop it would drift.

#include "guidance/path_tracker.h"

#include <gtest/gtest.h>

#include <cmath>

#include "guidance/localization.h"
#include "guidance/unicycle_robot.h"

namespace s2t::guidance {
namespace {

using geometry::kPi;
using geometry::Path2;
using geometry::Pose2;

constexpr double kDt = 0.05;  // 20 Hz

Path2 segment(const Pose2& a, const Pose2& b, Path2 into = {}, double step = 0.05) {
  const int n = std::max(1, int(std::ceil(std::max(geometry::distance(a, b), std::abs(b.theta - a.theta)) / step)));
  if (into.empty()) into.push_back(a);
  for (int i = 1; i <= n; ++i) {
    const double f = double(i) / n;
    into.push_back({a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.theta + f * (b.theta - a.theta)});
  }
  return into;
}

// Drives `path` closed loop (or with the feedback gains zeroed: open loop) and returns the true end.
Pose2 driveWith(const Path2& path, ActuationNoise noise, LocalizationNoise loc, std::uint64_t seed,
                bool feedback = true, double* least_speed = nullptr) {
  TrackerOptions o;
  if (!feedback) o.gains = {0, 0, 0, 0};
  const PathTracker tracker(path, o);
  UnicycleRobot robot(path.front(), {}, noise, seed);
  Localization localization(loc, seed + 1);
  double t = 0;
  for (int i = 0; i < 4000; ++i) {
    const Pose2 estimate = localization.estimate(robot.pose(), kDt);
    if (tracker.done(estimate, t)) break;
    const VelocityCommand c = tracker.command(estimate, t);
    robot.step(c.v, c.omega, kDt);
    if (least_speed) *least_speed = std::min(*least_speed, robot.speed());
    t += kDt;
  }
  return robot.pose();
}

TEST(UnicycleRobot, KeepsItsSpeedAndAccelerationLimits) {
  UnicycleRobot robot({0, 0, 0}, {}, {}, 1);
  robot.step(5.0, 9.0, kDt);
  EXPECT_NEAR(robot.speed(), RobotLimits{}.max_acceleration * kDt, 1e-12);
  EXPECT_NEAR(robot.turnRate(), RobotLimits{}.max_turn_acceleration * kDt, 1e-12);
  for (int i = 0; i < 100; ++i) robot.step(5.0, 9.0, kDt);
  EXPECT_DOUBLE_EQ(robot.speed(), RobotLimits{}.max_speed);
  EXPECT_DOUBLE_EQ(robot.turnRate(), RobotLimits{}.max_turn_rate);
  for (int i = 0; i < 100; ++i) robot.step(-5.0, 0.0, kDt);
  EXPECT_DOUBLE_EQ(robot.speed(), -RobotLimits{}.max_reverse_speed);
}

TEST(UnicycleRobot, WithoutNoiseItDrivesTheArcItIsTold) {
  RobotLimits instant;
  instant.max_acceleration = instant.max_turn_acceleration = 1e9;
  UnicycleRobot robot({0, 0, 0}, instant, {}, 1);
  // A quarter circle of radius 1: v = 0.5 m/s, omega = 0.5 rad/s for pi seconds.
  const int n = 2000;
  for (int i = 0; i < n; ++i) robot.step(0.5, 0.5, kPi / n);
  EXPECT_NEAR(robot.pose().x, 1.0, 1e-9);
  EXPECT_NEAR(robot.pose().y, 1.0, 1e-9);
  EXPECT_NEAR(robot.pose().theta, kPi / 2, 1e-9);
}

TEST(UnicycleRobot, ActuationNoiseDriftsAboutItsRatePerSecondOpenLoop) {
  // 400 robots told to drive straight for 1 s: the sideways error's spread is about the option's
  // 5 cm per second (the disturbance is correlated over a second, so it integrates to a bit less).
  ActuationNoise noise{0.05, 0.0, 1.0};
  double sum = 0;
  const int robots = 400;
  for (int k = 0; k < robots; ++k) {
    RobotLimits instant;
    instant.max_acceleration = 1e9;
    UnicycleRobot robot({0, 0, 0}, instant, noise, 100 + k);
    for (int i = 0; i < 20; ++i) robot.step(0.8, 0.0, kDt);
    sum += robot.pose().y * robot.pose().y;
  }
  const double rms = std::sqrt(sum / robots);
  EXPECT_GT(rms, 0.03);
  EXPECT_LT(rms, 0.06);
}

TEST(UnicycleRobot, TheSameSeedDrivesTheSamePoses) {
  ActuationNoise noise{0.05, 3.0, 1.0};
  UnicycleRobot a({0, 0, 0}, {}, noise, 7), b({0, 0, 0}, {}, noise, 7), c({0, 0, 0}, {}, noise, 8);
  for (int i = 0; i < 50; ++i) a.step(0.8, 0.2, kDt), b.step(0.8, 0.2, kDt), c.step(0.8, 0.2, kDt);
  EXPECT_EQ(a.pose(), b.pose());
  EXPECT_NE(a.pose(), c.pose());
}

TEST(PathTracker, FollowsForwardTurnInPlaceAndReverseToTheirEnds) {
  const Path2 forward = segment({0, 0, 0}, {3, 0, 0});
  Path2 ell = segment({0, 0, 0}, {2, 0, 0});
  ell = segment({2, 0, 0}, {2, 0, kPi / 2}, ell);
  ell = segment({2, 0, kPi / 2}, {2, 2, kPi / 2}, ell);
  const Path2 reverse = segment({0, 0, 0}, {-2, 0, 0});
  for (const Path2* path : std::vector<const Path2*>{&forward, &ell, &reverse}) {
    double least_speed = 0;
    const Pose2 end = driveWith(*path, {}, {}, 1, true, &least_speed);
    EXPECT_LT(geometry::distance(end, path->back()), 0.05);
    EXPECT_LT(std::abs(geometry::wrapAngle(end.theta - path->back().theta)), 0.05);
    if (path == &reverse) EXPECT_LT(least_speed, -0.3);  // it backed up, it did not turn round
  }
}

TEST(PathTracker, TheTimedReferenceKeepsTheSpeedAndStopsAtTheEnd) {
  const PathTracker tracker(segment({0, 0, 0}, {4, 0, 0}));
  // 4 m at 0.8 m/s with 0.6 m/s^2 ramps: 5 s cruising plus 4/3 s of ramps.
  EXPECT_NEAR(tracker.duration(), 4.0 / 0.8 + 0.8 / 0.6, 0.1);
  EXPECT_EQ(tracker.reference(1e3), tracker.path().back());
  const PathTracker turn(segment({0, 0, 0}, {0, 0, kPi}));
  EXPECT_NEAR(turn.duration(), kPi / 1.0, 1e-6);  // in place at the turn rate
}

TEST(PathTracker, FeedbackHoldsANoisyRobotOnItsPathWhereOpenLoopItDrifts) {
  Path2 path = segment({0, 0, 0}, {3, 0, 0});
  path = segment({3, 0, 0}, {3, 0, kPi / 2}, path);
  path = segment({3, 0, kPi / 2}, {3, 2, kPi / 2}, path);
  const ActuationNoise noise{0.05, 3.0, 1.0};
  const LocalizationNoise loc{0.02, 1.0, 2.0};
  double closed = 0, open = 0;
  const int runs = 20;
  for (int k = 0; k < runs; ++k) {
    closed += geometry::distance(driveWith(path, noise, loc, 10 + k, true), path.back()) / runs;
    open += geometry::distance(driveWith(path, noise, loc, 10 + k, false), path.back()) / runs;
  }
  EXPECT_LT(closed, 0.08);
  EXPECT_GT(open, 2 * closed);
}

TEST(Localization, TheEstimateWandersAboutItsDeviation) {
  Localization loc({0.02, 1.0, 2.0}, 3);
  double sum = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Pose2 e = loc.estimate({0, 0, 0}, kDt);
    sum += e.x * e.x;
  }
  EXPECT_NEAR(std::sqrt(sum / n), 0.02, 0.008);
  Localization exact({}, 3);
  EXPECT_EQ(exact.estimate({1, 2, 3}, kDt), (Pose2{1, 2, 3}));
}

}  // namespace
}  // namespace s2t::guidance
