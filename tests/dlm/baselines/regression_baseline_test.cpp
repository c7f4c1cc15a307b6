// The regression baseline: a short run on the tiny training set lowers its loss, it answers K
// samples part by part, and its file round-trips to the same answers.

#include "dlm/training/regression_baseline.h"

#include <gtest/gtest.h>

#include "baseline_test_support.h"

namespace s2t::dlm::training {
namespace {

TEST(RegressionBaseline, ATinyRunLowersTheLossAndTheFileRoundTrips) {
  testing_support::expectATinyRunLearnsAndRoundTrips(BaselineKind::kRegression, 60, 0.7);
}

}  // namespace
}  // namespace s2t::dlm::training
