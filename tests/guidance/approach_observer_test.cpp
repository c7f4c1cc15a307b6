// The drift observer: a steady approach the commands do not explain is measured at its rate, a
// drift away reads as none, and at a stand the drift it had fades as the drift's correlation does.

#include "guidance/approach_observer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace s2t::guidance {
namespace {

constexpr double kDt = 0.05;

// Feeds `steps` steps in which the body ends `rate` m/s nearer than predicted (0.5 m predicted).
void feed(ApproachObserver& o, double rate, int steps, bool moving = true) {
  for (int i = 0; i < steps; ++i) o.update(0.5, 0.5 - rate * kDt, kDt, moving);
}

TEST(ApproachObserver, ASteadyApproachIsMeasuredAtItsRateWithinTheTimeConstant) {
  ApproachObserver o(0.5);
  feed(o, 0.04, 10);  // one time constant: 1 - 1/e of it
  EXPECT_NEAR(o.approachRate(), 0.04 * (1 - std::exp(-1.0)), 0.002);
  feed(o, 0.04, 60);
  EXPECT_NEAR(o.approachRate(), 0.04, 0.001);
}

TEST(ApproachObserver, ADriftAwayReadsAsNoApproach) {
  ApproachObserver o;
  feed(o, -0.05, 40);
  EXPECT_EQ(o.approachRate(), 0.0);
}

TEST(ApproachObserver, AtAStandTheDriftFadesAsItsCorrelationDoes) {
  ApproachObserver o(0.5, 1.0);
  feed(o, 0.05, 80);
  const double moving = o.approachRate();
  ASSERT_GT(moving, 0.049);
  feed(o, 0.05, 20, false);  // 1 s standing, whatever the (meaningless) clearances say
  EXPECT_NEAR(o.approachRate(), moving * std::exp(-1.0), 1e-4);
  feed(o, 0.05, 60, false);  // 4 s in all
  EXPECT_LT(o.approachRate(), 0.001);
  feed(o, 0.05, 40);
  o.reset();
  EXPECT_EQ(o.approachRate(), 0.0);
}

TEST(ApproachObserver, ANonFiniteClearanceIsIgnored) {
  ApproachObserver o;
  feed(o, 0.03, 40);
  const double before = o.approachRate();
  o.update(std::numeric_limits<double>::quiet_NaN(), 0.5, kDt, true);
  o.update(0.5, std::numeric_limits<double>::infinity(), kDt, true);
  EXPECT_EQ(o.approachRate(), before);
}

}  // namespace
}  // namespace s2t::guidance
