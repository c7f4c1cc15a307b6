// The accuracy gate of the model that ships in the repository: a fixed slice
// of 300 commands of the held-out test set, where the shipped model must reach
// the floor and an untrained model of the same shape must not (so the gate can
// fail). The gate: SR >= 90 %; the shipped model measures 95.3 % on this
// slice (docs/RESULTS.md).

#include <gtest/gtest.h>

#include "dlm/synthetic/dataset.h"
#include "dlm/training/evaluation.h"

namespace s2t::dlm::training {
using namespace s2t::dlm::synthetic;
using model::DirectiveModel;
namespace {

constexpr double kFloor = 0.90;
const std::string kModel = std::string(S2T_SOURCE_DIR) + "/" + model::kDefaultModelFile;

const Dataset& testSet() {
  static const Dataset d = generate(DatasetConfig::testSet(1));
  return d;
}

EvaluationOptions gateSlice() {
  EvaluationOptions o;
  o.limit = 300;
  o.stride = testSet().utterances.size() / 300;  // spread over every session and style
  return o;
}

TEST(ShippedModel, ReachesTheAccuracyFloor) {
  const auto model = DirectiveModel::load(kModel);
  const EvaluationResult r = evaluate(*model, testSet(), gateSlice());
  EXPECT_EQ(r.commands, 300u);
  EXPECT_GE(r.success_rate, kFloor) << "RMSE " << r.rmse_cm << " cm, MAOE " << r.maoe_deg << " deg";
}

TEST(ShippedModel, AnUntrainedModelOfTheSameShapeFailsTheGate) {
  const auto shipped = DirectiveModel::load(kModel);
  const DirectiveModel untrained(shipped->config(), shipped->tokenizer(), 12345);
  const EvaluationResult r = evaluate(untrained, testSet(), gateSlice());
  EXPECT_LT(r.success_rate, kFloor);
}

}  // namespace
}  // namespace s2t::dlm::training
