// Property tests of the synthetic human drivers: on average over 1,000
// drivers every directive kind ends at its COMMANDS.md pose (2 cm, 0.5 deg),
// each driver's spread is a few per cent, nothing is NaN, short motions pad.
#include "dlm/synthetic/demonstrator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "geometry/pose.h"

using namespace s2t::dlm::synthetic;
using s2t::geometry::Pose2;

namespace {
using s2t::geometry::kPi;
constexpr int kDrivers = 1000;
double rad(double deg) {
  return deg * kPi / 180.0;
}

struct Case {
  std::string name;
  Directive directive;
};

std::vector<Case> everyKind() {
  return {
      {"forward 5", Directive(Step::forward(5))},
      {"backward 3", Directive(Step::backward(3))},
      {"left 4", Directive(Step::left(4))},
      {"right 5", Directive(Step::right(5))},
      {"forward-left 2", Directive(Step::diagonal(2, rad(45)))},
      {"back-right 2", Directive(Step::diagonal(2, rad(-135)))},
      {"turn left", Directive(Step::turn(1, Magnitude::Unstated))},
      {"turn right 30", Directive(Step::turn(-rad(30)))},
      {"turn around", Directive(Step::turnAround())},
      {"slightly right", Directive(Step::turn(-1, Magnitude::Slight))},
      {"forward a little", Directive(Step::vague(Action::Forward, Magnitude::Small))},
      {"couple left", Directive(Step::vague(Action::Left, Magnitude::Couple))},
      {"few back", Directive(Step::vague(Action::Backward, Magnitude::Few))},
      {"go left", Directive(Step::vague(Action::Left, Magnitude::Unstated))},
      {"move 2 meters", Directive(Step::undirected(2))},
      {"stop", Directive(Step::stop())},
      {"on your left 3", Directive(Step::goal(3, rad(90)))},
      {"behind 3", Directive(Step::goal(3, kPi))},
      {"dock 2 ahead", Directive(Step::goal(2, 0))},
      {"turn left, forward 2", Directive({Step::turn(1, Magnitude::Unstated), Step::forward(2)})},
      {"forward 2, left 2", Directive({Step::forward(2), Step::left(2)})},
      {"forward 6", Directive(Step::forward(6))},
  };
}

Pose2 endOf(const Demonstration& d) {
  return d.poses.back();
}
}  // namespace

TEST(Demonstrator, MeanOverAThousandDriversIsTheConvention) {
  for (const Case& c : everyKind()) {
    const Pose2 want = finalPose(c.directive);
    double sx = 0, sy = 0, ss = 0, sc = 0;
    for (int i = 0; i < kDrivers; ++i) {
      const Demonstration d = demonstrate(c.directive, randomDriver(1000 + i), 77 + i);
      ASSERT_TRUE(d.finished) << c.name;
      const Pose2 e = endOf(d);
      sx += e.x, sy += e.y;
      ss += std::sin(e.theta - want.theta), sc += std::cos(e.theta - want.theta);
    }
    EXPECT_NEAR(sx / kDrivers, want.x, 0.02) << c.name;
    EXPECT_NEAR(sy / kDrivers, want.y, 0.02) << c.name;
    EXPECT_LT(std::abs(std::atan2(ss, sc)), rad(0.5)) << c.name;  // circular mean error
  }
}

TEST(Demonstrator, EachDriverSpreadsAFewPerCent) {
  // Repeated demonstrations by one driver: the end distance and angle vary
  // by between 1 and 10 per cent (relative standard deviation).
  for (const DriverStyle& drv : trainingDrivers()) {
    double s1 = 0, s2 = 0, a1 = 0, a2 = 0;
    const int n = 300;
    for (int i = 0; i < n; ++i) {
      const double dist = std::hypot(endOf(demonstrate(Directive(Step::forward(4)), drv, i)).x,
                                     endOf(demonstrate(Directive(Step::forward(4)), drv, i)).y) /
                          4.0;
      const double ang = endOf(demonstrate(Directive(Step::turn(rad(90))), drv, 5000 + i)).theta / rad(90);
      s1 += dist, s2 += dist * dist, a1 += ang, a2 += ang * ang;
    }
    const double sd = std::sqrt(s2 / n - (s1 / n) * (s1 / n));
    const double sa = std::sqrt(a2 / n - (a1 / n) * (a1 / n));
    EXPECT_GT(sd, 0.01) << drv.name;
    EXPECT_LT(sd, 0.10) << drv.name;
    EXPECT_GT(sa, 0.01) << drv.name;
    EXPECT_LT(sa, 0.10) << drv.name;
  }
}

TEST(Demonstrator, NoNaNAndShortMotionsHoldTheirFinalPose) {
  for (const Case& c : everyKind()) {
    for (int i = 0; i < 50; ++i) {
      const Demonstration d = demonstrate(c.directive, randomDriver(i), i);
      ASSERT_EQ(d.poses.size(), 22u);
      for (const Pose2& p : d.poses) ASSERT_TRUE(s2t::geometry::isFinite(p)) << c.name;
      ASSERT_LE(d.moving_poses, 22);
      for (std::size_t k = std::size_t(std::max(d.moving_poses, 1)); k < d.poses.size(); ++k)
        ASSERT_EQ(d.poses[k], d.poses.back()) << c.name << " pose " << k;
    }
  }
  const Demonstration stop = demonstrate(Directive(Step::stop()), trainingDrivers()[0], 1);
  EXPECT_EQ(stop.moving_poses, 0);
  for (const Pose2& p : stop.poses) EXPECT_EQ(p, Pose2{});
  // A short motion really is short: the padding is most of the horizon.
  EXPECT_LT(demonstrate(Directive(Step::turn(-1, Magnitude::Slight)), trainingDrivers()[1], 2).moving_poses, 5);
}

TEST(Demonstrator, HumanLikeShape) {
  const DriverStyle drv = trainingDrivers()[2];
  const Demonstration back = demonstrate(Directive(Step::backward(3)), drv, 3);
  for (const Pose2& p : back.poses) EXPECT_LT(std::abs(p.theta), rad(10));  // reverses, nose forward
  EXPECT_LT(back.poses.back().x, -2.5);
  // The first poses wait out the reaction delay or start slowly (no jump).
  const Demonstration fwd = demonstrate(Directive(Step::forward(5)), drv, 4);
  EXPECT_LT(fwd.poses[0].x, drv.top_speed * 1.0);
  for (std::size_t k = 1; k < fwd.poses.size(); ++k)
    EXPECT_LE(fwd.poses[k].x - fwd.poses[k - 1].x, drv.top_speed * 1.0 + 1e-6);
  // Left: faces left and ends there.
  const Pose2 l = demonstrate(Directive(Step::left(4)), drv, 5).poses.back();
  EXPECT_NEAR(l.y, 4, 0.5);
  EXPECT_NEAR(l.theta, rad(90), rad(10));
}

TEST(Demonstrator, DeterministicPerSeedAndConfigurable) {
  const DriverStyle drv = trainingDrivers()[4];
  const Directive dir(Step::left(3));
  EXPECT_EQ(demonstrate(dir, drv, 9).poses, demonstrate(dir, drv, 9).poses);
  EXPECT_NE(demonstrate(dir, drv, 9).poses, demonstrate(dir, drv, 10).poses);
  const Demonstration fine = demonstrate(dir, drv, 9, DemoConfig{16, 0.25});
  EXPECT_EQ(fine.poses.size(), 16u);
  EXPECT_FALSE(fine.finished);  // 4 s is too short for 3 m plus a turn
  EXPECT_THROW(demonstrate(dir, drv, 9, DemoConfig{0, 1.0}), std::invalid_argument);
  EXPECT_THROW(demonstrate(dir, drv, 9, DemoConfig{22, 0.0}), std::invalid_argument);
}

TEST(Demonstrator, SlowestDriverBoundsTheHorizon) {
  const DriverStyle slow = slowestDriver();
  for (const DriverStyle& d : trainingDrivers()) {
    EXPECT_LE(d.top_speed, 1.2);
    EXPECT_GE(d.top_speed, slow.top_speed);
  }
  const Directive six(Step::forward(6));
  EXPECT_LE(worstCaseDuration(six, slow, 1.15), 22.0);
  for (const DriverStyle& d : testDrivers())
    EXPECT_LE(worstCaseDuration(six, d, 1.15), worstCaseDuration(six, slow, 1.15) + 1e-9) << d.name;
}
