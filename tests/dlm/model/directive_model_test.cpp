#include "dlm/model/directive_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <thread>

#include "core/hash.h"
#include "dlm/tiny_training.h"

namespace s2t::dlm::model {
using namespace s2t::dlm::text;
using testing_support::smallDataset;
using testing_support::tinyConfig;
using training::Trainer;
namespace {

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
    for (const auto& p : s) ASSERT_TRUE(geometry::isFinite(p));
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
  const std::uint64_t h = core::fnv1a(reshaped.data(), reshaped.size() - 8, core::kModelFileBasis);
  std::memcpy(&reshaped[reshaped.size() - 8], &h, 8);
  refused(reshaped, "of the wrong shape", "wrong shape");
  EXPECT_THROW(DirectiveModel::load("/nonexistent/model.dlm"), ModelError);
  // The same bytes from memory: the same model, and errors name the given source.
  EXPECT_EQ(DirectiveModel::fromBytes(bytes, "<memory>")->sample("turn right", o).samples,
            model->sample("turn right", o).samples);
  try {
    DirectiveModel::fromBytes(flipped, "<memory>");
    ADD_FAILURE() << "accepted corrupt bytes";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("<memory>"), std::string::npos) << e.what();
  }
}

TEST(DirectiveModel, ConsensusIsTheMedianOfPositionsAndOfHeadings) {
  const std::vector<geometry::Path2> t = {{{0, 0, 3.0}}, {{1, 0, -3.0}}, {{5, 0, 3.1}}};
  std::vector<double> spread;
  const geometry::Path2 c = consensusOf(t, &spread);
  EXPECT_DOUBLE_EQ(c[0].x, 1.0);
  EXPECT_NEAR(c[0].theta, 3.1, 1e-9);  // across +-pi, not the median of 3.0, -3.0, 3.1
  EXPECT_GT(spread[0], 1.0);
  // Three samples have not started turning, one has: the median heading is where three
  // are, the circular mean (about 0.37) where none is.
  const geometry::Path2 late = consensusOf({{{0, 0, 0.0}}, {{0, 0, 0.0}}, {{0, 0, 0.0}}, {{0, 0, 1.5}}});
  EXPECT_NEAR(late[0].theta, 0.0, 1e-9);
}

TEST(DirectiveModel, MeanConsensusAveragesPositionsAndHeadingsOnTheCircle) {
  const std::vector<geometry::Path2> t = {{{0, 0, 3.0}}, {{1, 0, -3.0}}, {{5, 0, 3.1}}};
  const geometry::Path2 c = consensusOf(t, nullptr, Centre::kMean);
  EXPECT_DOUBLE_EQ(c[0].x, 2.0);  // the median would be 1
  // The circular mean of 3.0, -3.0 (= 3.28) and 3.1 is near 3.13, not the arithmetic 1.03.
  EXPECT_NEAR(geometry::wrapAngle(c[0].theta - 3.127), 0.0, 0.01);
}

// On the shipped model: an untrained network's noise predictions are arbitrary, so how far its
// samples spread says nothing about the temperature (it flipped when the test data changed).
TEST(DirectiveModel, ColderSamplesSpreadLess) {
  const auto model = DirectiveModel::load(std::string(S2T_SOURCE_DIR) + "/" + kDefaultModelFile);
  SampleOptions warm;
  warm.atld = false;
  SampleOptions cold = warm;
  cold.temperature = 0.25;
  const MotionSamples a = model->sample("move forward 2 m", warm), b = model->sample("move forward 2 m", cold);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_LT(b.spread.back(), a.spread.back());
}

// Over seeds, the consensus of a long move scatters about its end: the drivers' spread (a few per
// cent of 10 m) divided by K. Antithetic pairs cancel most of it; independent noise does not.
TEST(DirectiveModel, AntitheticPairsScatterTheConsensusLessThanIndependentNoise) {
  const auto model = DirectiveModel::load(std::string(S2T_SOURCE_DIR) + "/" + kDefaultModelFile);
  const auto scatter = [&](bool antithetic) {
    double sum = 0, squares = 0;
    const int seeds = 24;
    for (int seed = 0; seed < seeds; ++seed) {
      SampleOptions o;
      o.seed = static_cast<std::uint64_t>(seed);
      o.antithetic = antithetic;
      const MotionSamples m = model->sample("move forward ten meters", o);
      EXPECT_TRUE(m.ok()) << m.message;
      if (!m.ok()) return 0.0;
      sum += m.consensus.back().x;
      squares += m.consensus.back().x * m.consensus.back().x;
    }
    return std::sqrt(squares / seeds - (sum / seeds) * (sum / seeds));
  };
  const double paired = scatter(true), independent = scatter(false);
  EXPECT_LT(paired, 0.6 * independent) << "paired " << paired << " m, independent " << independent << " m";
}

TEST(DirectiveModel, PaddingTokensDoNotChangeTheMemoryOfRealOnes) {
  const auto model = untrainedModel();
  const Encoding e = model->tokenizer().encode(Standardizer().standardize("move forward 2 m"));
  ASSERT_LT(e.length, e.ids.size());
  const auto row = [&](std::int64_t n) {
    torch::Tensor ids = torch::tensor(std::vector<std::int64_t>(e.ids.begin(), e.ids.begin() + n)).unsqueeze(0);
    torch::Tensor numeric = torch::tensor(std::vector<float>(e.numeric.begin(), e.numeric.begin() + n)).unsqueeze(0);
    torch::Tensor attention =
        torch::tensor(std::vector<std::int64_t>(e.attention.begin(), e.attention.begin() + n)).unsqueeze(0);
    return model->network()->encode(ids, numeric, attention).first;
  };
  const std::int64_t real = static_cast<std::int64_t>(e.length);
  const torch::Tensor padded = row(static_cast<std::int64_t>(e.ids.size())).narrow(1, 0, real);
  EXPECT_TRUE(torch::allclose(padded, row(real), 1e-5, 1e-6));
}

}  // namespace
}  // namespace s2t::dlm::model
