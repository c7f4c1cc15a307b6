#include "planning/safety_margin.h"

#include <gtest/gtest.h>

#include <cmath>

namespace s2t::planning {
namespace {

// A straight 2 m line along x, 0.1 m apart: s_i = 0.1 i, S = 2.
geometry::Path2 line() {
  geometry::Path2 p;
  for (int i = 0; i <= 20; ++i) p.push_back({0.1 * i, 0.0, 0.0});
  return p;
}

TEST(SafetyMargin, FarFromBothEndsTheMarginHolds) {
  const std::vector<double> r = requiredClearance(line(), 0.4, 0.15, 0.06, 1.0, 1.0);
  ASSERT_EQ(r.size(), 21u);
  for (double v : r) EXPECT_DOUBLE_EQ(v, 0.15);
}

// The start 2 cm from a box: the requirement grows from those 2 cm by the distance moved
// (slope 1), until it reaches the margin; the goal 5 cm off does the same backwards.
TEST(SafetyMargin, NearAnEndThatIsItselfCloseTheRequirementRampsFromIt) {
  const std::vector<double> r = requiredClearance(line(), 0.4, 0.15, 0.06, 0.02, 0.05);
  EXPECT_DOUBLE_EQ(r[0], 0.02);  // the start's own clearance, below the floor
  EXPECT_NEAR(r[1], 0.12, 1e-12);
  EXPECT_DOUBLE_EQ(r[2], 0.15);
  EXPECT_DOUBLE_EQ(r[10], 0.15);
  EXPECT_NEAR(r[19], 0.15, 1e-12);  // 0.05 + 0.1 = 0.15
  EXPECT_DOUBLE_EQ(r[20], 0.05);
}

// A turn moves the body's far points: it counts as body_radius per radian.
TEST(SafetyMargin, TurningCountsAsMotion) {
  const geometry::Path2 turn{{0, 0, 0}, {0, 0, 0.25}, {0, 0, 0.5}};
  const std::vector<double> r = requiredClearance(turn, 0.4, 0.15, 0.06, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(r[0], 0.0);
  EXPECT_NEAR(r[1], 0.1, 1e-12);
  EXPECT_NEAR(r[2], 0.15, 1e-12);
}

// A margin below the floor asks for the floor: the cover's approximation needs it.
TEST(SafetyMargin, BelowTheFloorTheFloorHolds) {
  const std::vector<double> r = requiredClearance(line(), 0.4, 0.0, 0.06, 1.0, 1.0);
  for (double v : r) EXPECT_DOUBLE_EQ(v, 0.06);
  EXPECT_TRUE(requiredClearance({}, 0.4, 0.15, 0.06, 1.0, 1.0).empty());
}

TEST(SafetyMargin, LevelsStepDownToTheFloorInAtMostThreeSolves) {
  const std::vector<double> l = marginLevels(0.15, 0.06);
  ASSERT_EQ(l.size(), 3u);
  EXPECT_DOUBLE_EQ(l[0], 0.15);
  EXPECT_GT(l[1], 0.06);
  EXPECT_LT(l[1], 0.15);
  EXPECT_DOUBLE_EQ(l[2], 0.06);
  EXPECT_EQ(marginLevels(0.07, 0.06), (std::vector<double>{0.07, 0.06}));
  EXPECT_EQ(marginLevels(0.06, 0.06), std::vector<double>{0.06});
  EXPECT_EQ(marginLevels(0.0, 0.06), std::vector<double>{0.06});
  EXPECT_EQ(marginLevels(1.0, 0.06).size(), 3u);
}

}  // namespace
}  // namespace s2t::planning
