// Re-planning keeps the command's motion: the rest of a plan's prior,
// re-anchored at the robot's pose, starts where the robot is, ends where the
// prior ends, and never goes back past what was driven.

#include "planning/reanchor.h"

#include <gtest/gtest.h>

#include <cmath>

namespace s2t::planning {
namespace {

using geometry::Path2;
using geometry::Pose2;

PlanResult straightPlan(double length = 5.0) {
  PlanResult plan;
  plan.status = PlanStatus::kOk;
  plan.standardized = "move forward <num> m";
  for (int i = 0; i <= 50; ++i) plan.prior.push_back({length * i / 50.0, 0.0, 0.0});
  plan.samples = {plan.prior};
  for (Pose2& p : plan.samples[0]) p.y += 0.1;
  plan.parts = {{"move forward <num> m", plan.prior.back()}};
  return plan;
}

TEST(Reanchor, TheRestStartsAtTheRobotAndEndsAtThePriorsEnd) {
  const PlanResult plan = straightPlan();
  const Pose2 robot{2.0, 0.3, 0.1};
  std::size_t progress = 0;
  const RobotFramePrior rest = reanchorPrior(plan, robot, progress);
  EXPECT_EQ(progress, 20u);  // the prior's pose at x = 2
  ASSERT_FALSE(rest.consensus.empty());
  // Robot frame, origin implicit: the first pose is one prior step (10 cm) ahead, still near the robot.
  EXPECT_LT(std::hypot(rest.consensus.front().x, rest.consensus.front().y), 0.15);
  const Pose2 end = geometry::compose(robot, rest.consensus.back());
  EXPECT_NEAR(end.x, 5.0, 1e-9);
  EXPECT_NEAR(end.y, 0.0, 1e-9);
  EXPECT_NEAR(end.theta, 0.0, 1e-9);
  // After the blend (1 m) the rest is the prior itself.
  const Pose2 later = geometry::compose(robot, rest.consensus[15]);
  EXPECT_NEAR(later.y, 0.0, 1e-9);
  ASSERT_EQ(rest.samples.size(), 1u);
  EXPECT_NEAR(geometry::compose(robot, rest.samples[0].back()).y, 0.1, 1e-9);
  EXPECT_EQ(rest.standardized, plan.standardized);
  EXPECT_NEAR(geometry::compose(robot, rest.parts[0].goal).x, 5.0, 1e-9);
}

// The rest of the plan's answer (its path, here round a box 1 m to the side) comes along as the
// re-plan's seed, from the robot to the path's end.
TEST(Reanchor, TheRestOfThePathDrivenIsTheSeed) {
  PlanResult plan = straightPlan();
  for (int i = 0; i <= 50; ++i) plan.path.push_back({0.1 * i, std::sin(M_PI * i / 50.0), 0.0});
  const Pose2 robot{2.5, 1.05, 0.0};
  std::size_t progress = 0;
  const RobotFramePrior rest = reanchorPrior(plan, robot, progress);
  ASSERT_GE(rest.seed.size(), 2u);
  EXPECT_LT(std::hypot(rest.seed.front().x, rest.seed.front().y), 0.15);  // begins at the robot
  const Pose2 end = geometry::compose(robot, rest.seed.back());
  EXPECT_NEAR(end.x, 5.0, 1e-9);
  EXPECT_NEAR(end.y, 0.0, 1e-9);
  // Its middle is the detour's, not the straight prior's.
  const Pose2 mid = geometry::compose(robot, rest.seed[rest.seed.size() / 2]);
  EXPECT_GT(mid.y, 0.3);
  // A plan without a path (the prior alone) gives no seed.
  plan.path.clear();
  EXPECT_TRUE(reanchorPrior(plan, robot, progress = 0).seed.empty());
}

TEST(Reanchor, NeverGoesBackPastWhatWasDriven) {
  const PlanResult plan = straightPlan();
  std::size_t progress = 30;
  reanchorPrior(plan, {1.0, 0.0, 0.0}, progress);
  EXPECT_EQ(progress, 30u);
}

TEST(Reanchor, AtTheEndNothingIsLeft) {
  const PlanResult plan = straightPlan();
  std::size_t progress = 0;
  EXPECT_TRUE(reanchorPrior(plan, {5.2, 0.0, 0.0}, progress).consensus.empty());
}

TEST(Reanchor, HeadingsContinueTheRobotsOwn) {
  // A prior that turns 270 degrees in place, and a robot whose continuous heading is 2 pi further on.
  PlanResult plan;
  for (int i = 0; i <= 30; ++i) plan.prior.push_back({0.0, 0.0, 1.5 * geometry::kPi * i / 30.0});
  std::size_t progress = 0;
  const Pose2 robot{0.0, 0.0, 2 * geometry::kPi + 0.5 * geometry::kPi};
  const RobotFramePrior rest = reanchorPrior(plan, robot, progress);
  EXPECT_EQ(progress, 10u);
  ASSERT_FALSE(rest.consensus.empty());
  EXPECT_NEAR(rest.consensus.back().theta, geometry::kPi, 1e-9);  // what is left: half a turn more
}

}  // namespace
}  // namespace s2t::planning
