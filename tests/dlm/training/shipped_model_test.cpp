// The accuracy gates of the model that ships in the repository, on fixed slices: 300 commands of
// the held-out test set, 160 of the fresh blind set (tests/dlm/blind/, written from COMMANDS.md
// alone) and 160 of the old blind set (the blind leaders' phrasings, as measured before issue 12).
// The shipped model must reach each floor and an untrained model of the same shape must not, so
// every gate can fail. Floors sit a few points under the shipped figures of docs/RESULTS.md.

#include <gtest/gtest.h>

#include "dlm/synthetic/dataset.h"
#include "dlm/training/command_set.h"
#include "dlm/training/evaluation.h"

namespace s2t::dlm::training {
using namespace s2t::dlm::synthetic;
using model::DirectiveModel;
namespace {

// The shipped model (md5 5dc24a8d..., trained on the long-coverage set) measures 96.7 %, 94.4 %
// and 90.0 % on these slices with the default sampler and the reading of 2026-12-24, 98.0, 95.0
// and 90.0 % with the reading rules of that evening, 98.0, 98.1 and 93.8 % with those of that
// night (the model before it, md5 4a999ea4..., trained on people's range alone: 96.3, 91.9 and
// 90.0 % with the reading of 2026-12-24).
constexpr double kTestFloor = 0.94;        // pose SR on the test slice
constexpr double kFreshBlindFloor = 0.94;  // pose SR on the fresh blind slice
constexpr double kOldBlindFloor = 0.90;    // pose SR on the old blind slice
const std::string kModel = std::string(S2T_SOURCE_DIR) + "/" + model::kDefaultModelFile;
const std::string kBlind = std::string(S2T_SOURCE_DIR) + "/tests/dlm/blind/";

const Dataset& testSet() {
  static const Dataset d = generate(DatasetConfig::testSet(1));
  return d;
}

const DirectiveModel& shipped() {
  static const auto m = DirectiveModel::load(kModel);
  return *m;
}

const DirectiveModel& untrained() {
  static const DirectiveModel m(shipped().config(), shipped().tokenizer(), 12345);
  return m;
}

EvaluationOptions slice(std::size_t size, std::size_t limit) {
  EvaluationOptions o;
  o.limit = limit;
  o.stride = size / limit;  // spread over every session, style and kind
  return o;
}

double testSlice(const DirectiveModel& m) {
  const EvaluationResult r = evaluate(m, testSet(), slice(testSet().utterances.size(), 300));
  EXPECT_EQ(r.commands, 300u);
  return r.pose_success_rate;
}

double blindSlice(const DirectiveModel& m, const std::string& file) {
  const CommandSet set = readCommandSet(kBlind + file);
  const CommandSetResult r = evaluateCommandSet(m, set, slice(set.cases.size(), 160));
  EXPECT_EQ(r.commands, 160u);
  return r.pose_success_rate;
}

TEST(ShippedModel, ReachesTheTestFloor) {
  EXPECT_GE(testSlice(shipped()), kTestFloor);
}
TEST(ShippedModel, ReachesTheFreshBlindFloor) {
  EXPECT_GE(blindSlice(shipped(), "fresh_commands.tsv"), kFreshBlindFloor);
}
TEST(ShippedModel, ReachesTheOldBlindFloor) {
  EXPECT_GE(blindSlice(shipped(), "old_blind_commands.tsv"), kOldBlindFloor);
}

TEST(ShippedModel, AnUntrainedModelOfTheSameShapeFailsEveryGate) {
  EXPECT_LT(testSlice(untrained()), kTestFloor);
  EXPECT_LT(blindSlice(untrained(), "fresh_commands.tsv"), kFreshBlindFloor);
  EXPECT_LT(blindSlice(untrained(), "old_blind_commands.tsv"), kOldBlindFloor);
}

}  // namespace
}  // namespace s2t::dlm::training
