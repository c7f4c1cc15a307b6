// The evaluation's reference row: the driver floor, a "model" that reads every
// command perfectly and answers with the training drivers' own consensus.

#include "dlm/training/evaluation.h"

#include <gtest/gtest.h>

#include <map>
#include <stdexcept>

#include "dlm/synthetic/dataset.h"
#include "dlm/tiny_training.h"
#include "dlm/training/trainer.h"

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

TEST(Breakdown, BinsOfTheLargestTranslationAndOfTheSteps) {
  EXPECT_EQ(magnitudeBin(directiveFromSpec("forward 2")), "0-2");  // "two meters" is in 0-2
  EXPECT_EQ(magnitudeBin(directiveFromSpec("forward 2.01")), "2-4");
  EXPECT_EQ(magnitudeBin(directiveFromSpec("turn 30; backward 0.5; left 6")), "4-6");
  EXPECT_EQ(magnitudeBin(directiveFromSpec("forward 1; right 7")), "6-9");
  EXPECT_EQ(magnitudeBin(directiveFromSpec("goal 12 90")), "9-12");
  EXPECT_EQ(magnitudeBin(directiveFromSpec("diagonal 13 45")), "9-12");  // beyond the conventions: the last bin
  EXPECT_EQ(magnitudeBin(directiveFromSpec("turn -15")), "turn/stop");
  EXPECT_EQ(magnitudeBin(directiveFromSpec("around; turn 90")), "turn/stop");
  EXPECT_EQ(magnitudeBin(directiveFromSpec("stop")), "turn/stop");
  EXPECT_EQ(stepsBin(directiveFromSpec("stop")), "1");
  EXPECT_EQ(stepsBin(directiveFromSpec("turn 90; forward 2")), "2");
  EXPECT_EQ(stepsBin(directiveFromSpec("turn 90; forward 2; left 1")), "3+");
  EXPECT_EQ(stepsBin(directiveFromSpec("turn 90; forward 2; left 1; stop")), "3+");
}

// Counts each picked utterance's directive into the bins by hand.
std::map<std::string, std::size_t> countsOf(const Dataset& test, std::size_t limit, bool steps) {
  std::map<std::string, std::size_t> counts;
  for (std::size_t i = 0; i < std::min(limit, test.utterances.size()); ++i) {
    const Directive& d = test.trajectories[test.utterances[i].trajectory].directive;
    ++counts[steps ? stepsBin(d) : magnitudeBin(d)];
  }
  return counts;
}

TEST(Breakdown, EveryCommandLandsInOneBinOfEachTable) {
  EvaluationOptions o;
  o.limit = 80;
  const EvaluationResult r = evaluateDriverFloor(smallTestSet(), o, 1);
  ASSERT_EQ(r.by_magnitude.size(), magnitudeBins().size());
  ASSERT_EQ(r.by_steps.size(), stepsBins().size());
  for (const auto& [table, steps] : {std::pair{&r.by_magnitude, false}, std::pair{&r.by_steps, true}}) {
    const auto counts = countsOf(smallTestSet(), o.limit, steps);
    std::size_t commands = 0, pose_successes = 0;
    double rmse = 0, maoe = 0;  // command-weighted sums of the bins' means
    for (const BinResult& b : *table) {
      SCOPED_TRACE(b.bin);
      EXPECT_EQ(b.commands, counts.count(b.bin) ? counts.at(b.bin) : 0u);
      EXPECT_LE(b.pose_successes, b.successes);
      EXPECT_LE(b.successes, b.commands);
      if (b.commands) EXPECT_DOUBLE_EQ(b.pose_success_rate, double(b.pose_successes) / b.commands);
      // A bin of a test set is scored against its demonstrations; an empty one is not.
      EXPECT_EQ(b.rmse_cm >= 0, b.commands > 0);
      if (b.commands) rmse += b.rmse_cm * b.commands, maoe += b.maoe_deg * b.commands;
      commands += b.commands;
      pose_successes += b.pose_successes;
    }
    EXPECT_EQ(commands, r.commands);
    EXPECT_DOUBLE_EQ(double(pose_successes) / r.commands, r.pose_success_rate);
    EXPECT_NEAR(rmse / r.commands, r.rmse_cm, 1e-9);
    EXPECT_NEAR(maoe / r.commands, r.maoe_deg, 1e-9);
  }
  EXPECT_GT(r.by_magnitude.back().commands, 0u);  // the test set has turns and stops
}

TEST(Breakdown, ARefusingModelFillsTheBinsWithRefusals) {
  static Trainer trainer(testing_support::tinyConfig(1), testing_support::smallDataset());
  Dataset nonsense = smallTestSet();
  for (Utterance& u : nonsense.utterances) u.text = "banana purple";
  EvaluationOptions o;
  o.limit = 40;
  o.sampling.samples = 2;
  const EvaluationResult r = evaluate(*trainer.emaModel(), nonsense, o);
  EXPECT_EQ(r.refused, r.commands);
  const auto counts = countsOf(nonsense, o.limit, false);
  for (const BinResult& b : r.by_magnitude) {
    SCOPED_TRACE(b.bin);
    EXPECT_EQ(b.commands, counts.count(b.bin) ? counts.at(b.bin) : 0u);
    EXPECT_EQ(b.refused, b.commands);
    // A refusal stays at the origin: only a stop (in "turn/stop") is reached by not moving.
    if (b.bin != "turn/stop") EXPECT_EQ(b.pose_successes, 0u);
  }
}

TEST(Breakdown, ThePapersMixedSpeakerHearsTheRestOfTheSetWhateverTheSlice) {
  EvaluationOptions o;
  o.corruption = CorruptionKind::kPaperMixedSpeaker;
  o.limit = 10;
  const EvaluationResult a = evaluateDriverFloor(smallTestSet(), o, 1);
  o.limit = 5;
  const EvaluationResult b = evaluateDriverFloor(smallTestSet(), o, 1);
  for (std::size_t i = 0; i < b.per_command.size(); ++i) {
    EXPECT_EQ(a.per_command[i].text, b.per_command[i].text);
    EXPECT_NE(a.per_command[i].text, smallTestSet().utterances[i].text);
  }
}

}  // namespace
}  // namespace s2t::dlm::training
