// The simulated person: when it stops, when it turns, how it speaks, and that
// its strategy reaches the target when every directive is executed exactly.

#include "guidance/simulated_leader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/random.h"
#include "dlm/synthetic/directive.h"
#include "dlm/synthetic/leader.h"
#include "geometry/pose.h"

namespace s2t::guidance {
namespace {

using dlm::synthetic::Action;
using geometry::kPi;

LeaderOptions options(LeaderMode mode = LeaderMode::kExplicit, std::uint64_t seed = 7) {
  LeaderOptions o;
  o.style = dlm::synthetic::testLeaders()[1];  // test-leader-01-plain-words: thinks in metres
  o.mode = mode;
  o.seed = seed;
  return o;
}

// The target at `bearing` (robot frame), `dist` m from a robot at the origin facing +x.
Eigen::Vector2d at(double dist, double bearing) {
  return {dist * std::cos(bearing), dist * std::sin(bearing)};
}

TEST(SimulatedLeader, SaysNothingOnceWithinTheSuccessRadius) {
  const SimulatedLeader leader(options());
  EXPECT_FALSE(leader.next({}, at(0.45, 1.0), 0).has_value());
  EXPECT_TRUE(leader.next({}, at(0.6, 1.0), 0).has_value());
  LeaderOptions wide = options();
  wide.success_radius = 1.0;  // the paper's simulation radius
  EXPECT_FALSE(SimulatedLeader(wide).next({}, at(0.9, 1.0), 0).has_value());
}

TEST(SimulatedLeader, GivesUpAfterItsDirectiveBudget) {
  const SimulatedLeader leader(options());
  EXPECT_TRUE(leader.next({}, at(3, 0.2), 14).has_value());
  EXPECT_FALSE(leader.next({}, at(3, 0.2), 15).has_value());
}

TEST(SimulatedLeader, TurnsTowardsTheTargetWhenTheBearingIsOff) {
  const SimulatedLeader leader(options());
  const auto left = leader.decide({}, at(4, 1.0), 0);  // 57 deg to the left
  ASSERT_TRUE(left);
  ASSERT_EQ(left->steps.front().action, Action::Turn);
  EXPECT_GT(left->steps.front().angle, 0);
  EXPECT_NEAR(left->steps.front().angle, 1.0, 0.14);  // rounded to 15 deg (or 5 below 30)
  const auto right = leader.decide({}, at(4, -0.7), 0);
  ASSERT_TRUE(right);
  ASSERT_EQ(right->steps.front().action, Action::Turn);
  EXPECT_LT(right->steps.front().angle, 0);
  const auto behind = leader.decide({}, at(4, 3.0), 0);
  ASSERT_TRUE(behind);
  EXPECT_EQ(behind->steps.front().action, Action::TurnAround);
}

TEST(SimulatedLeader, GoesStraightWithARoundedDistanceWhenAligned) {
  const SimulatedLeader leader(options());
  const auto d = leader.decide({}, at(2.63, 0.02), 0);
  ASSERT_TRUE(d);
  ASSERT_EQ(d->steps.size(), 1u);
  EXPECT_EQ(d->steps.front().action, Action::Forward);
  const double x = d->steps.front().distance;
  EXPECT_NEAR(x, 2.63, 0.26);
  EXPECT_NEAR(std::fmod(x * 4, 1.0), 0.0, 1e-9) << x;  // a quarter or half metre, as people say
  // Seen from a pose that is not the origin, the same target relation gives the same answer.
  const geometry::Pose2 robot{2.0, 1.0, 0.8};
  const geometry::Pose2 t = geometry::compose(robot, {2.63 * std::cos(0.02), 2.63 * std::sin(0.02), 0});
  EXPECT_EQ(leader.decide(robot, {t.x, t.y}, 0)->steps.front().action, Action::Forward);
}

TEST(SimulatedLeader, ApproachesAFarTargetInStages) {
  const SimulatedLeader leader(options());
  const auto d = leader.decide({}, at(5.0, 0.0), 0);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->steps.front().action, Action::Forward);
  EXPECT_NEAR(d->steps.front().distance, 4.0, 0.26);  // stops about a metre short
  // A small bearing is not worth a turn (small turns overshoot): straight on, correct later.
  const auto small = leader.decide({}, at(2.5, 0.15), 0);
  ASSERT_TRUE(small);
  EXPECT_EQ(small->steps.front().action, Action::Forward);
}

TEST(SimulatedLeader, NeverAsksTheRobotToStopOnAnObstacleItCanSee) {
  LeaderOptions o = options();
  maps::Obstacle box;
  box.pose = {4.0, 0.0, 0.0};  // where a staged approach to a target 5 m ahead would stop
  box.size = {0.6, 1.2};
  o.obstacles = {box};
  const auto d = SimulatedLeader(o).decide({}, at(5.0, 0.0), 0);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->steps.front().action, Action::Forward);
  const double x = d->steps.front().distance;
  EXPECT_GT(std::abs(x - 4.0), 0.3 + 0.6) << x;  // clear of the box by the keep-clear distance
}

TEST(SimulatedLeader, SidestepsWhenTheTargetIsBesideTheRobot) {
  const SimulatedLeader leader(options());
  const auto d = leader.decide({}, at(2.0, -kPi / 2), 0);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->steps.front().action, Action::Right);
  EXPECT_NEAR(d->steps.front().distance, 2.0, 0.26);
}

TEST(SimulatedLeader, SpeaksImplicitlyInTheImplicitMode) {
  const SimulatedLeader leader(options(LeaderMode::kImplicit));
  const auto u = leader.next({}, at(3.0, kPi / 2), 0);
  ASSERT_TRUE(u);
  ASSERT_EQ(u->directive.steps.front().action, Action::Goal);
  EXPECT_NEAR(u->directive.steps.front().angle, kPi / 2, 1e-9);
  EXPECT_NEAR(u->directive.steps.front().distance, 3.0, 1e-9);
  EXPECT_NE(u->text.find("left"), std::string::npos) << u->text;
  const auto behind = leader.decide({}, at(2.5, kPi - 0.1), 0);
  ASSERT_TRUE(behind);
  EXPECT_EQ(behind->steps.front().action, Action::Goal);
  EXPECT_NEAR(std::abs(behind->steps.front().angle), kPi, 1e-9);
  // The explicit person says the same place as a command.
  EXPECT_NE(SimulatedLeader(options()).decide({}, at(3.0, kPi / 2), 0)->steps.front().action, Action::Goal);
}

TEST(SimulatedLeader, SameSeedSameWordsOtherSeedOtherWords) {
  int differing = 0;
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector2d t = at(1.0 + 0.2 * i, -2.0 + 0.2 * i);
    const auto a = SimulatedLeader(options(LeaderMode::kExplicit, 11)).next({}, t, i % 5);
    const auto b = SimulatedLeader(options(LeaderMode::kExplicit, 11)).next({}, t, i % 5);
    const auto c = SimulatedLeader(options(LeaderMode::kExplicit, 12)).next({}, t, i % 5);
    ASSERT_TRUE(a && b && c);
    EXPECT_EQ(a->text, b->text);
    differing += a->text != c->text;
  }
  EXPECT_GT(differing, 5);
}

TEST(SimulatedLeader, DefaultStyleIsAHeldOutTestLeader) {
  EXPECT_TRUE(LeaderOptions{}.style.held_out);
}

// With every directive executed exactly as COMMANDS.md defines it, the
// person's strategy (rounding included) must reach any target in the budget.
TEST(SimulatedLeader, ReachesEveryTargetWhenDirectivesAreExecutedExactly) {
  for (LeaderMode mode : {LeaderMode::kExplicit, LeaderMode::kImplicit}) {
    core::SplitMix64 r(3);
    int total = 0;
    double error = 0;
    for (int session = 0; session < 200; ++session) {
      LeaderOptions o = options(mode, std::uint64_t(session));
      o.style = dlm::synthetic::testLeaders()[std::size_t(session) % dlm::synthetic::kTestLeaders];
      const SimulatedLeader leader(o);
      geometry::Pose2 robot{r.uniform(1, 7), r.uniform(1, 7), r.uniform(-kPi, kPi)};
      const Eigen::Vector2d target{r.uniform(1, 7), r.uniform(1, 7)};
      int said = 0;
      while (const auto d = leader.decide(robot, target, said)) {
        robot = geometry::compose(robot, dlm::synthetic::finalPose(*d));
        ++said;
      }
      EXPECT_TRUE(leader.satisfied(robot, target)) << "session " << session << " after " << said;
      total += said;
      error += (target - Eigen::Vector2d(robot.x, robot.y)).norm() / 200.0;
    }
    EXPECT_LT(total / 200.0, 5.0);  // a handful of directives, as the paper's people needed
    // The person's rounding alone must leave the final error under the trials' 0.25 m target.
    EXPECT_LT(error, 0.25);
    ::testing::Test::RecordProperty(mode == LeaderMode::kImplicit ? "implicit_error_mm" : "explicit_error_mm",
                                    int(error * 1000));
  }
}

}  // namespace
}  // namespace s2t::guidance
