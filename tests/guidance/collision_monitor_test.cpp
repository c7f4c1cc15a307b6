// The collision monitor: a base driven at a wall brakes in time and stands off it; a base
// moving away or along is left alone; a plan that itself passes nearer lowers the floor; a base
// that drifts toward a wall its commands only pass is stopped off it once the drift observer
// has seen the drift, and without the observer the drift carries it into the wall.

#include "guidance/collision_monitor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "guidance/approach_observer.h"
#include "guidance/box_world.h"
#include "planning/world.h"

namespace s2t::guidance {
namespace {

constexpr double kDt = 0.05;  // 20 Hz

using test::boxWorld;

// Drives `command` from `start`, braking whenever the monitor says so (monitor null: never);
// returns the least clearance on the way and where the base ended.
double driveAt(const planning::World& world, const CollisionMonitor* monitor, const geometry::Pose2& start,
               VelocityCommand command, double planned_clearance, geometry::Pose2* end = nullptr) {
  UnicycleRobot base(start, {}, {}, 1);
  double least = world.clearance()->clearance(start);
  for (int i = 0; i < 200; ++i) {
    VelocityCommand c = command;
    if (monitor &&
        monitor->mustStop(*world.clearance(), base.pose(), base.speed(), base.turnRate(), c, kDt, planned_clearance))
      c = monitor->brakingCommand(base.speed(), base.turnRate(), kDt);
    base.step(c.v, c.omega, kDt);
    least = std::min(least, world.clearance()->clearance(base.pose()));
  }
  if (end) *end = base.pose();
  return least;
}

// Drives `command` from `start` while a drift of `drift` (m/s, world frame) the commands do not
// explain moves the base whenever it moves, braking whenever the monitor says so; with
// `observe` the monitor is given the drift observer's rate. Returns the least clearance.
double driveDrifting(const planning::World& world, const CollisionMonitor& monitor, const geometry::Pose2& start,
                     VelocityCommand command, const Eigen::Vector2d& drift, bool observe) {
  const constraints::FootprintClearance& known = *world.clearance();
  UnicycleRobot base(start, {}, {}, 1);
  ApproachObserver observer;
  double least = known.clearance(start);
  for (int i = 0; i < 200; ++i) {
    VelocityCommand c = command;
    const double rate = observe ? observer.approachRate() : 0.0;
    if (monitor.mustStop(known, base.pose(), base.speed(), base.turnRate(), c, kDt, 1.0, rate))
      c = monitor.brakingCommand(base.speed(), base.turnRate(), kDt);
    const double predicted = monitor.predictedClearance(known, base.pose(), base.speed(), base.turnRate(), c, kDt);
    base.step(c.v, c.omega, kDt);
    const bool moving = std::abs(base.speed()) > 1e-3 || std::abs(base.turnRate()) > 1e-3;
    if (moving) {
      geometry::Pose2 p = base.pose();
      p.x += drift.x() * kDt;
      p.y += drift.y() * kDt;
      base = UnicycleRobot(p, {}, {}, 1, base.speed(), base.turnRate());
    }
    observer.update(predicted, known.clearance(base.pose()), kDt, moving);
    least = std::min(least, known.clearance(base.pose()));
  }
  return least;
}

TEST(CollisionMonitor, ABaseDrivenAtAWallStopsOffItAndWithoutTheMonitorItHitsIt) {
  const auto world = boxWorld();
  const CollisionMonitor monitor({}, {});
  const VelocityCommand full{1.0, 0.0};
  geometry::Pose2 end;
  const double least = driveAt(*world, &monitor, {1.5, 4.0, 0.0}, full, 1.0, &end);
  EXPECT_GE(least, monitor.options().stop_clearance - 0.005);
  EXPECT_LT(least, monitor.options().stop_clearance + 0.05);  // it got near: it was not stopped early
  EXPECT_FALSE(world->checker().inCollision(end));
  EXPECT_LT(driveAt(*world, nullptr, {1.5, 4.0, 0.0}, full, 1.0), 0.0);
}

TEST(CollisionMonitor, ItBrakesEarlierTheFasterTheBaseGoes) {
  const auto world = boxWorld();
  const CollisionMonitor monitor({}, {});
  const VelocityCommand go{0.8, 0.0};
  const geometry::Pose2 near{2.9, 4.0, 0.0};  // front 0.45 m from the face
  EXPECT_FALSE(monitor.mustStop(*world->clearance(), near, 0.0, 0.0, go, kDt, 1.0));
  EXPECT_TRUE(monitor.mustStop(*world->clearance(), near, 0.8, 0.0, go, kDt, 1.0));
}

TEST(CollisionMonitor, AwayFromOrAlongAnObstacleItLetsTheBaseGoEvenWhenClose) {
  const auto world = boxWorld();
  const CollisionMonitor monitor({}, {});
  // 3 cm from the face: backing away is free, so is driving along it (heading along y).
  const geometry::Pose2 facing{3.32, 4.0, 0.0}, along{3.52, 3.0, geometry::kPi / 2};
  ASSERT_LT(world->clearance()->clearance(facing), monitor.options().stop_clearance);
  EXPECT_FALSE(monitor.mustStop(*world->clearance(), facing, 0.0, 0.0, {-0.5, 0.0}, kDt, 1.0));
  EXPECT_TRUE(monitor.mustStop(*world->clearance(), facing, 0.0, 0.0, {0.3, 0.0}, kDt, 1.0));
  const double beside = world->clearance()->clearance(along);
  ASSERT_GT(beside, 0.0);
  ASSERT_LT(beside, 0.3);
  EXPECT_FALSE(monitor.mustStop(*world->clearance(), {along.x, 1.0, along.theta}, 0.0, 0.0, {0.5, 0.0}, kDt, 1.0));
}

TEST(CollisionMonitor, APlanThatPassesNearerLowersTheFloor) {
  const auto world = boxWorld();
  const CollisionMonitor monitor({}, {});
  const VelocityCommand slow{0.2, 0.0};
  // The planned clearance 0.04 m puts the floor 3 cm under it, at least_clearance (0.03 m): the
  // base gets nearer than the 5 cm stop clearance, and no nearer than the floor.
  const double least = driveAt(*world, &monitor, {2.8, 4.0, 0.0}, slow, 0.04);
  EXPECT_LT(least, monitor.options().stop_clearance - 0.01);
  EXPECT_GE(least, monitor.options().least_clearance - 0.005);
}

TEST(CollisionMonitor, ADriftTowardAWallTheCommandsOnlyPassIsStoppedOffItOnceObserved) {
  const auto world = boxWorld();
  const CollisionMonitor monitor({}, {});
  // Along the box's face x = 3.7 (heading +y), 9 cm off it, pushed toward it at 4 cm/s.
  const geometry::Pose2 start{3.32, 2.9, geometry::kPi / 2};
  ASSERT_GT(world->clearance()->clearance({start.x, 4.0, start.theta}), 0.07);
  const VelocityCommand along{0.2, 0.0};
  const Eigen::Vector2d drift(0.04, 0.0);
  // Each step's noise-free prediction finds the command harmless, so without the observer the
  // monitor lets the drift carry the body in a few millimetres at a time.
  EXPECT_LT(driveDrifting(*world, monitor, start, along, drift, false), 0.0);
  EXPECT_GT(driveDrifting(*world, monitor, start, along, drift, true), 0.01);
}

TEST(CollisionMonitor, BrakingKeepsTheArcAndReachesAStandInTheLimitsTime) {
  const CollisionMonitor monitor({}, {});
  // 0.8 m/s at 1 m/s^2 takes 0.8 s; 0.4 rad/s at 3 rad/s^2 less: the speed sets the pace.
  VelocityCommand c{0.8, 0.4};
  int steps = 0;
  while ((std::abs(c.v) > 1e-9 || std::abs(c.omega) > 1e-9) && steps < 100) {
    c = monitor.brakingCommand(c.v, c.omega, kDt);
    if (std::abs(c.v) > 1e-9) EXPECT_NEAR(c.omega / c.v, 0.5, 1e-9);
    ++steps;
  }
  EXPECT_EQ(steps, 16);
}

TEST(CollisionMonitor, DisabledItNeverStops) {
  const auto world = boxWorld();
  CollisionMonitorOptions off;
  off.enabled = false;
  const CollisionMonitor monitor(off, {});
  EXPECT_LT(driveAt(*world, &monitor, {1.5, 4.0, 0.0}, {1.0, 0.0}, 1.0), 0.0);
}

}  // namespace
}  // namespace s2t::guidance
