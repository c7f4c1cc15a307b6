// The trainer: a tiny run learns, an interrupted run resumes to the same
// weights, a checkpoint of other data or another config is refused, masked-LM
// pretraining learns and resumes, and the config's own checks.

#include "dlm/training/trainer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "dlm/tiny_training.h"

namespace s2t::dlm::training {
using namespace s2t::dlm::synthetic;
namespace {

using synthetic::Dataset;
using testing_support::smallDataset;
using testing_support::tinyConfig;

TEST(Trainer, ATinyRunLowersTheLoss) {
  Trainer trainer(tinyConfig(80), smallDataset());
  EXPECT_EQ(trainer.run(""), 80);
  EXPECT_LT(trainer.meanLossOfLast(10), 0.7 * trainer.meanLossOfFirst(10));
}

/// Runs `config` into `checkpoint` until an "interruption" at `stop_at`.
void trainUntilInterrupted(const TrainingConfig& config, const std::string& checkpoint, int stop_at) {
  std::remove(checkpoint.c_str());
  Trainer interrupted(config, smallDataset());
  EXPECT_THROW(interrupted.run(checkpoint,
                               [stop_at](const TrainingProgress& p) {
                                 if (p.step == stop_at) throw std::runtime_error("interrupted");
                               }),
               std::runtime_error);
}

void expectSameWeights(const Trainer& a, const Trainer& b) {
  const auto pa = a.emaModel()->network()->parameters(), pb = b.emaModel()->network()->parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) EXPECT_TRUE(torch::equal(pa[i], pb[i])) << "parameter " << i;
}

TEST(Trainer, AnInterruptedRunResumesToTheSameWeights) {
  const TrainingConfig config = tinyConfig(40);
  Trainer straight(config, smallDataset());
  straight.run("");

  const std::string checkpoint = testing::TempDir() + "tiny_checkpoint.pt";
  trainUntilInterrupted(config, checkpoint, 20);
  Trainer resumed(config, smallDataset());
  int first_step = -1;
  EXPECT_EQ(resumed.run(checkpoint,
                        [&](const TrainingProgress& p) {
                          if (first_step < 0) first_step = p.step;
                        }),
            40);
  EXPECT_EQ(first_step, 21);
  expectSameWeights(straight, resumed);

  TrainingConfig other = config;
  other.learning_rate *= 2;
  Trainer mismatched(other, smallDataset());
  EXPECT_THROW(mismatched.run(checkpoint), std::runtime_error);
}

TEST(Trainer, ACheckpointOfOtherDataIsRefusedWithAMessage) {
  const TrainingConfig config = tinyConfig(20);
  const std::string checkpoint = testing::TempDir() + "tiny_other_data_checkpoint.pt";
  trainUntilInterrupted(config, checkpoint, 10);
  Dataset other = smallDataset();
  other.utterances.front().text = "turn around toward the station";  // one more word in the vocabulary
  Trainer mismatched(config, other);
  try {
    mismatched.run(checkpoint);
    FAIL() << "resumed a checkpoint of other data";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("vocabulary differs"), std::string::npos) << e.what();
  }
}

TEST(Trainer, MaskedLmPretrainingLearnsAndResumesExactly) {
  TrainingConfig config = tinyConfig(20);
  config.mlm_steps = 60;
  Trainer straight(config, smallDataset());
  double early = 0, late = 0;
  int pretraining_steps = 0;
  EXPECT_EQ(straight.run("",
                         [&](const TrainingProgress& p) {
                           pretraining_steps += p.pretraining;
                           if (p.step == 10) early = p.loss;  // mean of the first 10 masked-LM losses
                           if (p.step == 60) late = p.loss;   // mean of all 60
                         }),
            80);
  EXPECT_EQ(pretraining_steps, 60);
  EXPECT_LT(late, early) << "the masked-LM loss does not fall";

  const std::string checkpoint = testing::TempDir() + "tiny_mlm_checkpoint.pt";
  trainUntilInterrupted(config, checkpoint, 30);  // inside the pretraining
  Trainer resumed(config, smallDataset());
  EXPECT_EQ(resumed.run(checkpoint), 80);
  expectSameWeights(straight, resumed);
}

TEST(Trainer, BatchThreadsGiveTheSameWeightsRunToRunAndNearlyOneThreads) {
  const TrainingConfig config = tinyConfig(40);
  Trainer one(config, smallDataset()), two(config, smallDataset()), again(config, smallDataset());
  two.setBatchThreads(2);
  again.setBatchThreads(2);
  one.run("");
  two.run("");
  again.run("");
  expectSameWeights(two, again);
  const auto a = one.emaModel()->network()->parameters(), b = two.emaModel()->network()->parameters();
  double largest = 0, differs = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    largest = std::max(largest, (a[i] - b[i]).abs().max().item<double>());
    differs += !torch::equal(a[i], b[i]);
  }
  EXPECT_LT(largest, 1e-3);  // rounding, not another batch
  EXPECT_GT(differs, 0);     // the shards did run apart: a sum in another order
  EXPECT_LT(two.meanLossOfLast(10), 0.8 * two.meanLossOfFirst(10));
  EXPECT_THROW(one.setBatchThreads(0), std::invalid_argument);
}

TEST(TrainingConfig, PretrainingNeedsAnEncoder) {
  EXPECT_THROW(TrainingConfig::fromJson(R"({"mlm_steps": 10, "bag_of_words": true})", "cfg.json"), std::runtime_error);
  EXPECT_THROW(TrainingConfig::fromJson(R"({"mlm_steps": -1})", "cfg.json"), std::runtime_error);
  // Unused, the keys stay out of the JSON, so older configs and checkpoints still match.
  EXPECT_EQ(TrainingConfig::fromJson("{}", "cfg.json").toJson().find("mlm"), std::string::npos);
}

TEST(TrainingConfig, WordDropoutIsAProbabilityAndStaysOutOfTheJsonUnused) {
  EXPECT_THROW(TrainingConfig::fromJson(R"({"word_dropout": 1.5})", "cfg.json"), std::runtime_error);
  EXPECT_THROW(TrainingConfig::fromJson(R"({"word_dropout": -0.1})", "cfg.json"), std::runtime_error);
  EXPECT_EQ(TrainingConfig::fromJson("{}", "cfg.json").toJson().find("word_dropout"), std::string::npos);
  EXPECT_DOUBLE_EQ(
      TrainingConfig::fromJson(TrainingConfig::fromJson(R"({"word_dropout": 0.1})", "c").toJson(), "c").word_dropout,
      0.1);
}

TEST(Trainer, ATinyRunWithWordDropoutLowersTheLoss) {
  TrainingConfig config = tinyConfig(80);
  config.word_dropout = 0.3;
  Trainer trainer(config, smallDataset());
  EXPECT_EQ(trainer.run(""), 80);
  EXPECT_LT(trainer.meanLossOfLast(10), 0.7 * trainer.meanLossOfFirst(10));
}

}  // namespace
}  // namespace s2t::dlm::training
