#include "dlm/directive_model.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "dlm/dataset.h"
#include "dlm/trainer.h"

namespace s2t::dlm {
namespace {

/// A small training set: a few sessions with two paraphrases each.
const Dataset& smallDataset() {
  static const Dataset d = [] {
    DatasetConfig c = DatasetConfig::training(3);
    c.sessions = 12;
    c.paraphrases = 2;
    return generate(c);
  }();
  return d;
}

TrainingConfig tinyConfig(int steps) {
  TrainingConfig c;
  c.steps = steps;
  c.batch = 32;
  c.warmup = 10;
  c.learning_rate = 2e-3;
  c.checkpoint_every = 10;
  c.shape.width = 32;
  c.shape.heads = 2;
  c.shape.encoder_layers = 1;
  c.shape.decoder_layers = 1;
  c.shape.feedforward = 64;
  return c;
}

std::shared_ptr<DirectiveModel> untrainedModel() {
  static Trainer trainer(tinyConfig(1), smallDataset());
  return trainer.emaModel();
}

TEST(DirectiveModel, SamplesHaveTheRightShapeAndFiniteValues) {
  const auto model = untrainedModel();
  SampleOptions o;
  o.samples = 5;
  o.atld = false;
  const MotionSamples m = model->sample("move forward five meters", o);
  ASSERT_TRUE(m.ok()) << m.message;
  ASSERT_EQ(m.samples.size(), 5u);
  for (const auto& s : m.samples) {
    ASSERT_EQ(s.size(), 22u);
    for (const auto& p : s) ASSERT_TRUE(maps::isFinite(p));
  }
  EXPECT_EQ(m.consensus.size(), 22u);
  EXPECT_EQ(m.spread.size(), 22u);
  EXPECT_NE(m.standardized.find("forward"), std::string::npos);
}

TEST(DirectiveModel, SameSeedSameSamplesDifferentSeedDifferentSamples) {
  const auto model = untrainedModel();
  SampleOptions o;
  o.samples = 4;
  o.seed = 42;
  const MotionSamples a = model->sample("turn left", o), b = model->sample("turn left", o);
  o.seed = 43;
  const MotionSamples c = model->sample("turn left", o);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) EXPECT_EQ(a.samples[k], b.samples[k]);
  EXPECT_NE(a.samples[0], c.samples[0]);
}

TEST(DirectiveModel, NonsenseAndEmptyTextAreNotMotions) {
  const auto model = untrainedModel();
  const MotionSamples nonsense = model->sample("banana purple");
  EXPECT_EQ(nonsense.status, MotionSamples::Status::kNotAMotion);
  EXPECT_TRUE(nonsense.samples.empty());
  EXPECT_FALSE(nonsense.message.empty());
  EXPECT_EQ(model->sample("   ").status, MotionSamples::Status::kEmpty);
  EXPECT_TRUE(model->sample(std::string(10000, 'x')).samples.empty());
}

TEST(DirectiveModel, WordsItCouldNotReadAreNamed) {
  const auto model = untrainedModel();
  const MotionSamples m = model->sample("turn left zorblingly");
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m.ignored_words, std::vector<std::string>{"zorblingly"});
  EXPECT_TRUE(model->sample("turn left slightly").ignored_words.empty());
}

TEST(DirectiveModel, TwoThreadsSampleAtOnceAndAgreeWithOne) {
  const auto model = untrainedModel();
  SampleOptions o;
  o.samples = 3;
  o.seed = 7;
  const MotionSamples alone = model->sample("go back two meters", o);
  MotionSamples in_thread[2];
  std::thread t0([&] { in_thread[0] = model->sample("go back two meters", o); });
  std::thread t1([&] { in_thread[1] = model->sample("go back two meters", o); });
  t0.join();
  t1.join();
  EXPECT_EQ(in_thread[0].samples, alone.samples);
  EXPECT_EQ(in_thread[1].samples, alone.samples);
}

TEST(DirectiveModel, FileRoundTripsAndBadFilesAreRefused) {
  const auto model = untrainedModel();
  const std::string path = testing::TempDir() + "tiny.dlm";
  model->save(path);
  const auto loaded = DirectiveModel::load(path);
  SampleOptions o;
  o.samples = 2;
  EXPECT_EQ(loaded->sample("turn right", o).samples, model->sample("turn right", o).samples);

  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto refused = [&](const std::string& content, const std::string& why, const std::string& says = "") {
    const std::string bad = testing::TempDir() + "bad.dlm";
    std::ofstream(bad, std::ios::binary) << content;
    try {
      DirectiveModel::load(bad);
      ADD_FAILURE() << "accepted a model file that is " << why;
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  refused(bytes.substr(0, bytes.size() / 2), "truncated", "checksum");
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x40;
  refused(flipped, "corrupt");
  std::string version = bytes;
  version[8] = 9;
  refused(version, "of another version", "version 9");
  refused("not a model at all", "not a model", "wrong magic");
  // A header that promises another shape, with a valid checksum: the tensors do not fit.
  std::string reshaped = bytes;
  const std::size_t at = reshaped.find("\"width\":32");
  ASSERT_NE(at, std::string::npos);
  reshaped.replace(at, 10, "\"width\":48");
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i + 8 < reshaped.size(); ++i) h = (h ^ static_cast<unsigned char>(reshaped[i])) * 1099511628211ull;
  std::memcpy(&reshaped[reshaped.size() - 8], &h, 8);
  refused(reshaped, "of the wrong shape", "wrong shape");
  EXPECT_THROW(DirectiveModel::load("/nonexistent/model.dlm"), ModelError);
}

TEST(DirectiveModel, ConsensusIsTheMedianOfPositionsAndOfHeadings) {
  const std::vector<maps::Path2> t = {{{0, 0, 3.0}}, {{1, 0, -3.0}}, {{5, 0, 3.1}}};
  std::vector<double> spread;
  const maps::Path2 c = consensusOf(t, &spread);
  EXPECT_DOUBLE_EQ(c[0].x, 1.0);
  EXPECT_NEAR(c[0].theta, 3.1, 1e-9);  // across +-pi, not the median of 3.0, -3.0, 3.1
  EXPECT_GT(spread[0], 1.0);
  // Three samples have not started turning, one has: the median heading is where three
  // are, the circular mean (about 0.37) where none is.
  const maps::Path2 late = consensusOf({{{0, 0, 0.0}}, {{0, 0, 0.0}}, {{0, 0, 0.0}}, {{0, 0, 1.5}}});
  EXPECT_NEAR(late[0].theta, 0.0, 1e-9);
}

TEST(DirectiveModel, PaddingTokensDoNotChangeTheMemoryOfRealOnes) {
  const auto model = untrainedModel();
  const Encoding e = model->tokenizer().encode(Standardizer().standardize("move forward 2 m"));
  ASSERT_LT(e.length, e.ids.size());
  const auto row = [&](std::int64_t n) {
    torch::Tensor ids = torch::tensor(std::vector<std::int64_t>(e.ids.begin(), e.ids.begin() + n)).unsqueeze(0);
    torch::Tensor numeric = torch::tensor(std::vector<float>(e.numeric.begin(), e.numeric.begin() + n)).unsqueeze(0);
    torch::Tensor attention = torch::tensor(std::vector<std::int64_t>(e.attention.begin(), e.attention.begin() + n)).unsqueeze(0);
    return model->network()->encode(ids, numeric, attention).first;
  };
  const std::int64_t real = static_cast<std::int64_t>(e.length);
  const torch::Tensor padded = row(static_cast<std::int64_t>(e.ids.size())).narrow(1, 0, real);
  EXPECT_TRUE(torch::allclose(padded, row(real), 1e-5, 1e-6));
}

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
  EXPECT_EQ(resumed.run(checkpoint, [&](const TrainingProgress& p) { if (first_step < 0) first_step = p.step; }), 40);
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
  other.utterances.front().text = "turn around twice";  // one more word in the vocabulary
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

TEST(TrainingConfig, PretrainingNeedsAnEncoder) {
  EXPECT_THROW(TrainingConfig::fromJson(R"({"mlm_steps": 10, "bag_of_words": true})", "cfg.json"), std::runtime_error);
  EXPECT_THROW(TrainingConfig::fromJson(R"({"mlm_steps": -1})", "cfg.json"), std::runtime_error);
  // Unused, the keys stay out of the JSON, so older configs and checkpoints still match.
  EXPECT_EQ(TrainingConfig::fromJson("{}", "cfg.json").toJson().find("mlm"), std::string::npos);
}

}  // namespace
}  // namespace s2t::dlm
