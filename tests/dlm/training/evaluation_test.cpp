// The evaluation's reference row: the driver floor, a "model" that reads every
// command perfectly and answers with the training drivers' own consensus.

#include "dlm/training/evaluation.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "dlm/synthetic/dataset.h"

namespace s2t::dlm::training {
using namespace s2t::dlm::text;
using namespace s2t::dlm::synthetic;
using namespace s2t::dlm::model;
namespace {

const Dataset& smallTestSet() {
  static const Dataset d = [] {
    DatasetConfig c = DatasetConfig::testSet(5);
    c.sessions = 6;
    return generate(c);
  }();
  return d;
}

TEST(DriverFloor, ReachesEveryGoalButNotTheUnseenDriversPoses) {
  const EvaluationResult r = evaluateDriverFloor(smallTestSet());
  ASSERT_EQ(r.commands, smallTestSet().utterances.size());
  EXPECT_EQ(r.refused, 0u);
  // The median of 57 demonstrations ends on the convention: subjective errors are zero-mean.
  EXPECT_GE(r.success_rate, 0.97);
  // Unseen drivers start, speed up and turn at their own times: a floor above zero.
  EXPECT_GT(r.rmse_cm, 2.0);
  EXPECT_GT(r.maoe_deg, 0.5);
  EXPECT_LT(r.maoe_deg, 10.0);
}

TEST(DriverFloor, SameSeedSameFloorAndMoreDemonstrationsChangeIt) {
  EvaluationOptions o;
  o.limit = 40;
  const EvaluationResult a = evaluateDriverFloor(smallTestSet(), o, 2), b = evaluateDriverFloor(smallTestSet(), o, 2);
  EXPECT_EQ(a.maoe_deg, b.maoe_deg);
  EXPECT_EQ(a.rmse_cm, b.rmse_cm);
  EXPECT_NE(evaluateDriverFloor(smallTestSet(), o, 1).maoe_deg, a.maoe_deg);
}

TEST(DriverFloor, PoseSuccessAlsoAsksForTheHeading) {
  EvaluationOptions o;
  o.limit = 60;
  const EvaluationResult r = evaluateDriverFloor(smallTestSet(), o);
  EXPECT_GE(r.pose_success_rate, 0.95);
  EXPECT_LE(r.pose_success_rate, r.success_rate);
  o.heading_tolerance = 0.0;  // no consensus ends on the exact heading
  const EvaluationResult strict = evaluateDriverFloor(smallTestSet(), o);
  EXPECT_EQ(strict.success_rate, r.success_rate);
  EXPECT_LT(strict.pose_success_rate, 0.2);
}

TEST(DriverFloor, NeedsADemonstration) {
  EXPECT_THROW(evaluateDriverFloor(smallTestSet(), {}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace s2t::dlm::training
