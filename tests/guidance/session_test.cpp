// One guided session: executing a path, the FCL check of what was driven, and
// how a collision ends the session; no model needed.

#include "guidance/session.h"

#include <gtest/gtest.h>

#include <cmath>

#include "guidance/box_world.h"
#include "maps/scenario.h"
#include "planning/world.h"

namespace s2t::guidance {
namespace {

using test::boxWorld;

geometry::Path2 line(const geometry::Pose2& a, const geometry::Pose2& b, int n = 50) {
  geometry::Path2 p;
  for (int i = 0; i <= n; ++i) p.push_back(geometry::interpolate(a, b, double(i) / n));
  return p;
}

TEST(GuidedSession, APathThroughAnObstacleIsACollisionAndFailsTheSession) {
  GuidedSession session(boxWorld(), nullptr, {1.5, 4.0, 0.0});
  const Leg& leg = session.follow(line({1.5, 4.0, 0}, {6.5, 4.0, 0}), "straight through the box");
  EXPECT_TRUE(leg.collision);
  EXPECT_TRUE(session.collided());
  const SessionResult r = session.result({{6.5, 4.0}}, 0.5);
  EXPECT_NEAR(r.target_errors.at(0), 0.0, 1e-9);  // it did arrive...
  EXPECT_TRUE(r.collision);
  EXPECT_FALSE(r.success);  // ...but through the obstacle
  // Once collided, the robot moves no more.
  const Leg& after = session.follow(line({6.5, 4.0, 0}, {6.5, 6.0, 0}), "again");
  EXPECT_TRUE(after.executed.empty());
  EXPECT_NEAR(session.pose().x, 6.5, 1e-9);
}

TEST(GuidedSession, APathAroundTheObstacleIsFreeAndReachesTheTarget) {
  GuidedSession session(boxWorld(), nullptr, {1.5, 4.0, 0.0});
  geometry::Path2 around = line({1.5, 4.0, 0}, {4.0, 2.5, 0});
  const geometry::Path2 rest = line({4.0, 2.5, 0}, {6.5, 4.0, 0});
  around.insert(around.end(), rest.begin() + 1, rest.end());
  const Leg& leg = session.follow(around, "around the box");
  EXPECT_FALSE(leg.collision);
  EXPECT_NEAR(leg.driving_s, geometry::pathLength(around) / SessionOptions{}.speed, 1e-6);
  const SessionResult r = session.result({{6.5, 4.0}}, 0.5);
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.directives(), 1);
}

// An obstacle between two waypoints that are both free is still caught:
// the check interpolates at 1 cm.
TEST(GuidedSession, AnObstacleBetweenTwoFreeWaypointsIsACollision) {
  GuidedSession session(boxWorld(), nullptr, {3.0, 3.0, 0.0});
  const Leg& leg = session.follow({{3.0, 3.0, 0.0}, {5.0, 5.0, 0.0}}, "diagonal over the box");
  EXPECT_TRUE(leg.collision);
}

TEST(GuidedSession, WithoutAModelACommandMovesNothing) {
  GuidedSession session(boxWorld(), nullptr, {1.5, 4.0, 0.0});
  const Leg& leg = session.command("move forward two meters");
  EXPECT_EQ(leg.status, planning::PlanStatus::kBadModel);
  EXPECT_TRUE(leg.executed.empty());
  EXPECT_EQ(session.pose(), (geometry::Pose2{1.5, 4.0, 0.0}));
}

TEST(GuidedSession, TrackingNoiseIsSeededAndGrowsWithTheDistance) {
  SessionOptions noisy;
  noisy.tracking_noise = 0.05;
  noisy.seed = 4;
  const geometry::Path2 path = line({1.0, 1.0, 0}, {1.0, 7.0, 0});
  GuidedSession a(boxWorld(), nullptr, {1.0, 1.0, 0}, noisy), b(boxWorld(), nullptr, {1.0, 1.0, 0}, noisy);
  const Leg& la = a.follow(path, "north");
  const Leg& lb = b.follow(path, "north");
  EXPECT_EQ(la.end, lb.end);
  EXPECT_GT(geometry::distance(la.end, path.back()), 1e-4);
  EXPECT_EQ(la.executed.front(), path.front());  // drift starts at zero
  GuidedSession exact(boxWorld(), nullptr, {1.0, 1.0, 0});
  EXPECT_EQ(exact.follow(path, "north").end, path.back());
}

TEST(GuidedSession, TwoTargetsAreScoredWhereTheGuidanceMovedOn) {
  GuidedSession session(boxWorld(), nullptr, {1.0, 1.0, 0});
  session.follow(line({1.0, 1.0, 0}, {1.0, 3.0, 0}), "to the first", 0);
  session.follow(line({1.0, 3.0, 0}, {2.0, 6.0, 0}), "to the second", 1);
  const SessionResult r = session.result({{1.2, 3.0}, {2.0, 6.3}}, 0.5);
  ASSERT_EQ(r.target_errors.size(), 2u);
  EXPECT_NEAR(r.target_errors[0], 0.2, 1e-9);
  EXPECT_NEAR(r.target_errors[1], 0.3, 1e-9);
  EXPECT_NEAR(r.meanError(), 0.25, 1e-9);
  EXPECT_TRUE(r.success);
}

SessionOptions asARobot(bool replan = true, bool monitor = true) {
  SessionOptions o;
  o.seed = 3;
  o.execution.mode = Execution::kRobot;
  o.execution.actuation = {0.05, 3.0, 1.0};
  o.execution.localization = {0.02, 1.0, 2.0};
  o.execution.replan = replan;
  o.execution.monitor.enabled = monitor;
  o.plan.projection.kinematics = constraints::Kinematics::kDifferentialDrive;  // plans a unicycle can drive
  return o;
}

TEST(GuidedSession, AsARobotItDrivesNearThePlanNotOnIt) {
  const geometry::Path2 path = line({1.0, 1.0, 0}, {6.0, 1.0, 0}, 100);
  GuidedSession session(boxWorld(), nullptr, {1.0, 1.0, 0}, asARobot());
  const Leg& leg = session.follow(path, "east");
  EXPECT_FALSE(leg.collision);
  EXPECT_NE(leg.executed, path);
  EXPECT_LT(geometry::distance(leg.end, path.back()), 0.15);
  // 20 Hz: 5 m at 0.8 m/s is over a hundred steps, each checked.
  EXPECT_GT(leg.executed.size(), 100u);
  EXPECT_GT(leg.driving_s, 5.0 / 0.8);
  // Far from the box; the nearest wall is the area's edge, 1 m to the side (issue 16: the edge
  // counts), less the body's half width and the tracking's sway.
  EXPECT_GT(leg.min_clearance, 0.4);
  EXPECT_LT(leg.min_clearance, 1.0);
  // The same seed drives the same way.
  GuidedSession again(boxWorld(), nullptr, {1.0, 1.0, 0}, asARobot());
  EXPECT_EQ(again.follow(path, "east").executed, leg.executed);
}

// The box is in the world but not in the robot's map: its range sensor sees it, and the rest of
// the path is re-planned around it. Without re-planning the robot drives into it.
TEST(GuidedSession, AnObstacleSeenLateIsDrivenAroundByReplanning) {
  maps::Scenario s = boxWorld()->scenario().value();
  s.obstacles[0].hidden = true;
  const auto truth = planning::World::fromScenario(s);
  const std::shared_ptr<const octomap::OcTree> map = maps::buildOcTree(s, maps::ObstacleSet::kKnownAtStart);
  const geometry::Path2 through = line({1.5, 4.0, 0}, {6.5, 4.0, 0}, 100);
  GuidedSession session(truth, nullptr, {1.5, 4.0, 0}, asARobot(), map);
  EXPECT_TRUE(session.knownWorld().isFree({4.0, 4.0, 0}));
  const Leg& leg = session.follow(through, "straight on");
  EXPECT_FALSE(leg.collision);
  ASSERT_FALSE(leg.replans.empty());
  EXPECT_EQ(leg.replans.front().reason, "obstacle ahead");
  EXPECT_TRUE(leg.replans.front().status == planning::PlanStatus::kOk);
  EXPECT_FALSE(session.knownWorld().isFree({4.0, 4.0, 0}));  // the map has it now
  EXPECT_LT(geometry::distance(leg.end, through.back()), 0.25);
  EXPECT_GT(leg.min_clearance, 0.0);

  // Without re-planning the collision monitor stops the robot short of the box; without both it hits it.
  GuidedSession stopped(truth, nullptr, {1.5, 4.0, 0}, asARobot(false), map);
  const Leg& short_of_it = stopped.follow(through, "straight on");
  EXPECT_FALSE(short_of_it.collision);
  EXPECT_GE(short_of_it.stops, 1);
  EXPECT_GT(geometry::distance(short_of_it.end, through.back()), 1.0);
  GuidedSession blind(truth, nullptr, {1.5, 4.0, 0}, asARobot(false, false), map);
  EXPECT_TRUE(blind.follow(through, "straight on").collision);
}

TEST(GuidedSession, AMapOfItsOwnNeedsTheRobotsLoop) {
  const auto world = boxWorld();
  EXPECT_THROW(GuidedSession(world, nullptr, {1.0, 1.0, 0}, SessionOptions{}, world->tree()), std::invalid_argument);
}

}  // namespace
}  // namespace s2t::guidance
