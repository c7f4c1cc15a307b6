// The autoregressive baseline: a short run on the tiny training set lowers its loss, it answers K
// samples part by part, and its file round-trips to the same answers.

#include "dlm/training/autoregressive_baseline.h"

#include <gtest/gtest.h>

#include "baseline_test_support.h"

namespace s2t::dlm::training {
namespace {

TEST(AutoregressiveBaseline, ATinyRunLowersTheLossAndTheFileRoundTrips) {
  testing_support::expectATinyRunLearnsAndRoundTrips(BaselineKind::kAutoregressive, 60, 0.7);
}

TEST(AutoregressiveBaseline, TokensStandForTheirBinsCentres) {
  const auto front = std::make_shared<model::DirectiveModel>(
      [] {
        model::ModelConfig c;
        c.shape.width = 32, c.shape.heads = 2, c.shape.encoder_layers = 1, c.shape.decoder_layers = 1;
        c.shape.feedforward = 64;
        return c;
      }(),
      text::Tokenizer::build(std::vector<std::string>{"move forward <num> m"}));
  const AutoregressiveBaseline b(front, {});
  const torch::Tensor targets = torch::rand({3, 22, 3}) * 2 - 1;
  const auto [input, classes] = b.tokensOf(targets);
  ASSERT_EQ(input.size(1), 66);
  EXPECT_EQ(input[0][0].item<std::int64_t>(), 0);  // BOS
  const double half_bin = b.settings().position_range / b.settings().position_bins;
  const torch::Tensor x = -b.settings().position_range + (classes.select(1, 0).to(torch::kFloat) + 0.5) * 2 * half_bin;
  EXPECT_LE((x - targets.select(1, 0).select(1, 0)).abs().max().item<double>(), half_bin + 1e-6);
}

}  // namespace
}  // namespace s2t::dlm::training
