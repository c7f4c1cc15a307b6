// The motion measures: the shape distance ignores timing and the end pose, and the driving
// style tells the held-out arcing drivers from the turn-then-go ones.

#include "dlm/training/motion_measures.h"

#include <gtest/gtest.h>

#include "dlm/synthetic/demonstrator.h"
#include "dlm/synthetic/driver.h"

namespace s2t::dlm::training {
namespace {

geometry::Path2 straight(double length, int poses, int hold) {
  geometry::Path2 p;
  for (int i = 1; i <= poses; ++i) p.push_back({length * i / poses, 0, 0});
  for (int i = 0; i < hold; ++i) p.push_back(p.back());
  return p;
}

TEST(MotionMeasures, TheShapeDistanceIgnoresTimingAndTheEnd) {
  EXPECT_NEAR(shapeDistance(straight(3, 5, 0), straight(3, 12, 8)), 0.0, 1e-9);  // fast or slow, one shape
  EXPECT_NEAR(shapeDistance(straight(3, 5, 0), straight(2, 5, 0)), 0.0, 1e-9);   // a shorter walk, one shape
  geometry::Path2 bent;  // left 1 m then forward 1 m, against a straight 2 m
  for (int i = 1; i <= 10; ++i) bent.push_back({0, 0.1 * i, 0});
  for (int i = 1; i <= 10; ++i) bent.push_back({0.1 * i, 1, 0});
  EXPECT_GT(shapeDistance(bent, straight(2, 20, 0)), 0.2);
}

TEST(MotionMeasures, TheStyleOfTheHeldOutDriversIsTheirs) {
  const synthetic::Directive left(synthetic::Step::left(3));
  ASSERT_TRUE(styleDirective(left));
  EXPECT_FALSE(styleDirective(synthetic::Directive(synthetic::Step::forward(3))));
  EXPECT_FALSE(styleDirective(synthetic::Directive(synthetic::Step::turn(1.0))));
  const std::vector<geometry::Path2> demos = heldOutDemonstrations(left, 22, 1.0, 5);
  const std::vector<synthetic::DriverStyle> drivers = synthetic::testDrivers();
  ASSERT_EQ(demos.size(), drivers.size());
  for (std::size_t i = 0; i < demos.size(); ++i)
    EXPECT_EQ(drivingStyle(demos[i]),
              drivers[i].arc_threshold >= 0.5 ? DrivingStyle::kArcing : DrivingStyle::kTurnThenGo)
        << drivers[i].name << " arc threshold " << drivers[i].arc_threshold;
  EXPECT_EQ(drivingStyle(straight(3, 5, 0)), DrivingStyle::kUndefined);
}

}  // namespace
}  // namespace s2t::dlm::training
