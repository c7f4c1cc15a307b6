// The fast inference path (dlm/model/denoiser.h) against the straightforward one
// (DlmNetworkImpl::predictNoise on K copies of the memory, the path training uses): the same
// predicted noise at every DDIM step and the same whole samples, within 1e-4, on the shipped
// model and on a small untrained one of another shape.
#include "dlm/model/denoiser.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dlm/model/diffusion_schedule.h"
#include "dlm/model/directive_model.h"
#include "dlm/tiny_training.h"

namespace s2t::dlm::model {
namespace {

constexpr double kTolerance = 1e-4;

std::shared_ptr<DirectiveModel> shippedModel() {
  static const auto model = DirectiveModel::load(std::string(S2T_SOURCE_DIR) + "/" + kDefaultModelFile);
  return model;
}

/// Random weights in another shape: width 24 with 4 heads (head_dim 6, whose 1/sqrt is not a power
/// of two) and 3 decoder layers.
std::shared_ptr<DirectiveModel> otherShapeModel() {
  static training::Trainer trainer(testing_support::tinyConfig(1), testing_support::smallDataset());
  static const auto model = [] {
    ModelConfig config = trainer.emaModel()->config();
    config.shape.width = 24;
    config.shape.heads = 4;
    config.shape.encoder_layers = 1;
    config.shape.decoder_layers = 3;
    config.shape.feedforward = 40;
    return std::make_shared<DirectiveModel>(config, trainer.emaModel()->tokenizer(), 3);
  }();
  return model;
}

/// Memory and mask of a part's first `length` tokens (all of them, padding included, when 0).
std::pair<torch::Tensor, torch::Tensor> encoded(DirectiveModel& model, const text::Encoding& e, std::size_t length) {
  const auto n = static_cast<std::int64_t>(length ? length : e.ids.size());
  const torch::Tensor ids = torch::tensor(std::vector<std::int64_t>(e.ids.begin(), e.ids.begin() + n)).unsqueeze(0);
  const torch::Tensor numeric =
      torch::tensor(std::vector<float>(e.numeric.begin(), e.numeric.begin() + n)).unsqueeze(0);
  const torch::Tensor attention =
      torch::tensor(std::vector<std::int64_t>(e.attention.begin(), e.attention.begin() + n)).unsqueeze(0);
  return model.network()->encode(ids, numeric, attention);
}

/// The largest |fast - reference| of the predicted noise over every step of a 10-step loop,
/// at noisy inputs drawn from `seed`; `shift` asks the fast path for the step `shift` later
/// (a wrong answer the comparison must see).
double largestNoiseDifference(DirectiveModel& model, const std::string& command, std::size_t length, int shift = 0) {
  c10::InferenceMode guard;
  const PreparedCommand prepared = model.prepare(command);
  EXPECT_EQ(prepared.status, MotionSamples::Status::kOk) << command;
  if (prepared.parts.empty()) return INFINITY;
  const auto [memory, mask] = encoded(model, prepared.parts.front().encoding, length);
  const std::vector<int> steps = DiffusionSchedule(model.config().diffusion_steps).samplingSteps(10);
  const std::int64_t K = 16;
  Denoiser denoiser(*model.network().ptr(), memory, mask, steps, K);
  const torch::Tensor memories = memory.expand({K, memory.size(1), memory.size(2)});
  const torch::Tensor masks = mask.expand({K, mask.size(1)});
  auto generator = at::detail::createCPUGenerator(11);
  double largest = 0;
  for (std::size_t i = 0; i + shift < steps.size(); ++i) {
    const torch::Tensor x = torch::randn({K, model.config().shape.horizon, kPoseFeatures}, generator);
    const torch::Tensor reference =
        model.network()->predictNoise(x, torch::full({K}, steps[i], torch::kLong), memories, masks);
    const torch::Tensor fast = denoiser.predictNoise(x, i + shift);
    largest = std::max(largest, (fast - reference).abs().max().item<double>());
  }
  return largest;
}

/// The largest difference in x, y (m) or theta (rad) between two sample() answers' poses.
double largestPoseDifference(const MotionSamples& a, const MotionSamples& b) {
  EXPECT_EQ(a.samples.size(), b.samples.size());
  double largest = 0;
  auto compare = [&](const geometry::Path2& p, const geometry::Path2& q) {
    EXPECT_EQ(p.size(), q.size());
    for (std::size_t i = 0; i < std::min(p.size(), q.size()); ++i)
      largest =
          std::max({largest, std::abs(p[i].x - q[i].x), std::abs(p[i].y - q[i].y), std::abs(p[i].theta - q[i].theta)});
  };
  for (std::size_t k = 0; k < std::min(a.samples.size(), b.samples.size()); ++k) compare(a.samples[k], b.samples[k]);
  compare(a.consensus, b.consensus);
  return largest;
}

const char* const kCommands[] = {"move forward five meters", "turn slightly right", "go 4 meters to the left",
                                 "I'm standing behind you, three meters", "turn left then move forward 2 meters"};

TEST(Denoiser, PredictsTheNoiseOfTheNetworkAtEveryStep) {
  for (const char* command : kCommands) EXPECT_LE(largestNoiseDifference(*shippedModel(), command, 0), kTolerance);
}

TEST(Denoiser, LeavesOutPaddingAsTheMaskDoes) {
  // Every token of the encoding, padding included: the reference masks the padding, the fast path drops it.
  const PreparedCommand prepared = shippedModel()->prepare("turn right");
  ASSERT_LT(prepared.parts.front().encoding.length, prepared.parts.front().encoding.ids.size());
  const std::size_t all = prepared.parts.front().encoding.ids.size();
  EXPECT_LE(largestNoiseDifference(*shippedModel(), "turn right", all), kTolerance);
}

TEST(Denoiser, TheComparisonSeesAWrongAnswer) {
  // The noise predicted for the next step instead: far outside the tolerance, so the tests above can fail.
  EXPECT_GT(largestNoiseDifference(*shippedModel(), "move forward five meters", 0, 1), 100 * kTolerance);
}

TEST(Denoiser, WholeSamplesMatchTheReferencePath) {
  for (double eta : {1.0, 0.0}) {
    for (const char* command : kCommands) {
      SampleOptions fast;
      fast.seed = 5;
      fast.eta = eta;
      SampleOptions reference = fast;
      reference.path = InferencePath::kReference;
      const MotionSamples a = shippedModel()->sample(command, fast), b = shippedModel()->sample(command, reference);
      ASSERT_TRUE(a.ok() && b.ok()) << command;
      EXPECT_EQ(a.parts.size(), b.parts.size()) << command;
      EXPECT_LE(largestPoseDifference(a, b), kTolerance) << command << ", eta " << eta;
    }
  }
}

// Threads split a part's samples (16 as 8 + 8, and as 6 + 6 + 4), or take a sequence's parts one
// a thread (two parts on two threads; three on three; three on two: two whole, the third split).
TEST(Denoiser, SamplesSplitOverThreadsAreTheSame) {
  SampleOptions one;
  one.seed = 9;
  for (int threads : {2, 3}) {
    SampleOptions split = one;
    split.threads = threads;
    for (const char* command : {"go 4 meters to the left", "turn left then move forward 2 meters",
                                "move forward 1 meter then turn right then go back 2 meters"})
      EXPECT_LE(largestPoseDifference(shippedModel()->sample(command, one), shippedModel()->sample(command, split)),
                kTolerance)
          << command << ", " << threads << " threads";
  }
}

TEST(Denoiser, AnotherShapeMatchesToo) {
  EXPECT_LE(largestNoiseDifference(*otherShapeModel(), "move forward five meters", 0), kTolerance);
  SampleOptions fast;
  fast.samples = 3;
  fast.atld = false;
  SampleOptions reference = fast;
  reference.path = InferencePath::kReference;
  // An untrained network's samples: ten DDIM steps amplify the paths' rounding differences more
  // than the trained model's do, and by the compiler (clang -O1 under ASan measured 2.8e-4 where
  // the Release build passes 1e-4). A wrong computation differs by about 1.
  constexpr double kUntrainedTolerance = 1e-3;
  EXPECT_LE(largestPoseDifference(otherShapeModel()->sample("turn left", fast),
                                  otherShapeModel()->sample("turn left", reference)),
            kUntrainedTolerance);
}

// A v-predicting model (ModelConfig::v_prediction): both paths turn v into the same noise, and
// the flag is the model file's.
TEST(Denoiser, AVPredictingModelMatchesTooAndKeepsItsFlag) {
  ModelConfig config = otherShapeModel()->config();
  config.v_prediction = true;
  const DirectiveModel v(config, otherShapeModel()->tokenizer(), 3);
  SampleOptions fast;
  fast.samples = 3;
  fast.atld = false;
  SampleOptions reference = fast;
  reference.path = InferencePath::kReference;
  EXPECT_LE(largestPoseDifference(v.sample("move forward five meters", fast),
                                  v.sample("move forward five meters", reference)),
            1e-3);
  // The same weights read as predicting the noise give other samples: the flag is used.
  EXPECT_GT(largestPoseDifference(v.sample("move forward five meters", fast),
                                  otherShapeModel()->sample("move forward five meters", fast)),
            1e-2);
  const std::string file = ::testing::TempDir() + "v_prediction.model";
  v.save(file);
  EXPECT_TRUE(DirectiveModel::load(file)->config().v_prediction);
  std::remove(file.c_str());
}

TEST(Denoiser, TimesEveryStage) {
  SampleOptions o;
  o.ddim_steps = 4;
  const MotionSamples m = shippedModel()->sample("turn left then move forward 2 meters", o);
  ASSERT_TRUE(m.ok());
  ASSERT_EQ(m.timings.step_ms.size(), 4u);
  double parts = m.timings.prepare_ms + m.timings.encode_ms + m.timings.setup_ms + m.timings.update_ms +
                 m.timings.wait_ms + m.timings.decode_ms + m.timings.consensus_ms + m.timings.atld_ms;
  for (double ms : m.timings.step_ms) {
    EXPECT_GT(ms, 0.0);
    parts += ms;
  }
  EXPECT_GT(m.timings.encode_ms, 0.0);
  EXPECT_LE(parts, m.timings.total_ms * 1.001 + 1e-3);
}

}  // namespace
}  // namespace s2t::dlm::model
