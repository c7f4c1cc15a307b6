#include "geometry/pose.h"

#include <gtest/gtest.h>

#include <cmath>

namespace s2t::geometry {
namespace {

TEST(Pose, WrapAngleMapsIntoHalfOpenInterval) {
  EXPECT_NEAR(s2t::geometry::wrapAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(s2t::geometry::wrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(s2t::geometry::wrapAngle(-3 * M_PI / 2), M_PI / 2, 1e-12);
  EXPECT_NEAR(s2t::geometry::wrapAngle(0.25), 0.25, 1e-15);
}

TEST(Pose, ComposeThenRelativeIsIdentity) {
  const Pose2 frame{1.0, -2.0, 0.7};
  const Pose2 local{0.3, 0.4, -2.0};
  const Pose2 back = relative(frame, compose(frame, local));
  EXPECT_NEAR(back.x, local.x, 1e-12);
  EXPECT_NEAR(back.y, local.y, 1e-12);
  EXPECT_NEAR(back.theta, local.theta, 1e-12);
}

TEST(Pose, ComposeFollowsRep103) {
  // Facing +y (theta = 90 deg), one metre forward in the robot frame is +y.
  const Pose2 p = compose(Pose2{0, 0, M_PI / 2}, s2t::geometry::Pose2{1, 0, 0});
  EXPECT_NEAR(p.x, 0.0, 1e-12);
  EXPECT_NEAR(p.y, 1.0, 1e-12);
}

TEST(Pose, InterpolateTakesTheShortArc) {
  const Pose2 mid = interpolate(Pose2{0, 0, 3.0}, s2t::geometry::Pose2{2, 0, -3.0}, 0.5);
  EXPECT_NEAR(mid.x, 1.0, 1e-12);
  EXPECT_NEAR(std::abs(mid.theta), M_PI, 1e-9);
}

TEST(Pose, DensifyBoundsTheStepOfEveryBodyPoint) {
  const Path2 path{{0, 0, 0}, {1, 0, 0}, {1, 0, M_PI / 2}};
  const Path2 dense = densify(path, 0.02, 0.4);
  ASSERT_GT(dense.size(), 80u);
  for (std::size_t i = 1; i < dense.size(); ++i)
    EXPECT_LE(distance(dense[i - 1], dense[i]) + 0.4 * s2t::geometry::angularDistance(dense[i - 1], dense[i]),
              0.02 + 1e-9);
  EXPECT_EQ(dense.back(), path.back());
  EXPECT_THROW(s2t::geometry::densify(path, 0.0), std::invalid_argument);
}

TEST(Pose, ParsePoseRefusesBadText) {
  const Pose2 p = parsePose("1.5,-2,0.25");
  EXPECT_DOUBLE_EQ(p.y, -2.0);
  EXPECT_THROW(s2t::geometry::parsePose("1,2"), std::invalid_argument);
  EXPECT_THROW(s2t::geometry::parsePose("1,2,3,4"), std::invalid_argument);
  EXPECT_THROW(s2t::geometry::parsePose("nan,0,0"), std::invalid_argument);
  EXPECT_THROW(s2t::geometry::parsePose("a,b,c"), std::invalid_argument);
}

}  // namespace
}  // namespace s2t::geometry
