// The COMMANDS.md table, row by row: the final pose of every directive kind.
#include "dlm/synthetic/directive.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/pose.h"

using namespace s2t::dlm::synthetic;
using s2t::geometry::Pose2;

namespace {
using s2t::geometry::kPi;
double rad(double deg) {
  return deg * kPi / 180.0;
}

void expectPose(const Pose2& p, double x, double y, double theta_deg) {
  EXPECT_NEAR(p.x, x, 1e-12);
  EXPECT_NEAR(p.y, y, 1e-12);
  EXPECT_NEAR(s2t::geometry::wrapAngle(p.theta - rad(theta_deg)), 0.0, 1e-12);
}
}  // namespace

TEST(Directive, TranslationsFollowTheTable) {
  expectPose(finalPose(Step::forward(5)), 5, 0, 0);
  expectPose(finalPose(Step::backward(3)), -3, 0, 0);  // reverses, heading unchanged
  expectPose(finalPose(Step::left(4)), 0, 4, 90);
  expectPose(finalPose(Step::right(5)), 0, -5, -90);
  const double h = 2 / std::sqrt(2.0);
  expectPose(finalPose(Step::diagonal(2, rad(45))), h, h, 45);
  expectPose(finalPose(Step::diagonal(2, rad(-135))), -h, -h, -135);
}

TEST(Directive, TurnsFollowTheTable) {
  expectPose(finalPose(Step::turn(+1, Magnitude::Unstated)), 0, 0, 90);
  expectPose(finalPose(Step::turn(-1, Magnitude::Unstated)), 0, 0, -90);
  expectPose(finalPose(Step::turn(rad(30))), 0, 0, 30);
  expectPose(finalPose(Step::turn(-rad(90))), 0, 0, -90);  // "rotate clockwise 90"
  expectPose(finalPose(Step::turnAround()), 0, 0, 180);
  expectPose(finalPose(Step::turn(-1, Magnitude::Slight)), 0, 0, -15);
  expectPose(finalPose(Step::turn(+1, Magnitude::Slight)), 0, 0, 15);
}

TEST(Directive, VagueAndMissingMagnitudesResolve) {
  expectPose(finalPose(Step::vague(Action::Forward, Magnitude::Small)), 0.5, 0, 0);
  expectPose(finalPose(Step::vague(Action::Left, Magnitude::Couple)), 0, 2, 90);
  expectPose(finalPose(Step::vague(Action::Backward, Magnitude::Few)), -3, 0, 0);
  expectPose(finalPose(Step::vague(Action::Right, Magnitude::Unstated)), 0, -1, -90);
  const Step s = Step::undirected(2);
  EXPECT_FALSE(s.direction_stated);
  expectPose(finalPose(s), 2, 0, 0);
  EXPECT_THROW(Step::vague(Action::Turn, Magnitude::Small), std::invalid_argument);
  EXPECT_THROW(Step::forward(-1), std::invalid_argument);
  EXPECT_THROW(Step::forward(std::nan("")), std::invalid_argument);
}

TEST(Directive, StopAndImplicitGoals) {
  expectPose(finalPose(Step::stop()), 0, 0, 0);
  expectPose(finalPose(Step::goal(3, rad(90))), 0, 3, 90);     // "I am on your left, three meters away"
  expectPose(finalPose(Step::goal(2, 0)), 2, 0, 0);            // "the dock is 2 m ahead"
  expectPose(finalPose(Step::goal(3, rad(180))), -3, 0, 180);  // "I'm behind you 3 meters"
  expectPose(finalPose(Step::goal(3, -rad(180))), -3, 0, 180);
  EXPECT_NEAR(Step::goal(3, -kPi).angle, kPi, 1e-12);  // one label for "behind"
}

TEST(Directive, SequencesChainEachPartOnThePreviousEnd) {
  // "turn left and go forward two meters"
  const Directive a({Step::turn(1, Magnitude::Unstated), Step::forward(2)});
  EXPECT_TRUE(a.isSequence());
  const auto chain = poseChain(a);
  ASSERT_EQ(chain.size(), 2u);
  expectPose(chain[0], 0, 0, 90);
  expectPose(chain[1], 0, 2, 90);
  // "forward 2 m then left 2 m": left of the pose after the first part.
  expectPose(finalPose(Directive({Step::forward(2), Step::left(2)})), 2, 2, 90);
  // Two rights and a right: back at the start line, facing +90.
  expectPose(finalPose(Directive({Step::right(1), Step::right(1), Step::right(1)})), -1, 0, 90);
  expectPose(finalPose(Directive()), 0, 0, 0);
}

TEST(Directive, DescribeNamesTheParts) {
  const std::string d = describe(Directive({Step::left(3), Step::turn(-1, Magnitude::Slight)}));
  EXPECT_NE(d.find("left 3.00 m"), std::string::npos) << d;
  EXPECT_NE(d.find("turn -15.0 deg (slight)"), std::string::npos) << d;
  EXPECT_NE(describe(Directive(Step::undirected(2))).find("no direction"), std::string::npos);
}
