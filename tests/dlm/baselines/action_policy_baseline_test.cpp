// The action policy baseline: a short run on the tiny training set lowers its loss, it answers K
// samples part by part, and its file round-trips to the same answers.

#include "dlm/training/action_policy_baseline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "baseline_test_support.h"

namespace s2t::dlm::training {
namespace {

TEST(ActionPolicyBaseline, ATinyRunLowersTheLossAndTheFileRoundTrips) {
  testing_support::expectATinyRunLearnsAndRoundTrips(BaselineKind::kDiscreteAction, 60, 0.7);
}

TEST(ActionPolicyBaseline, TheReplayOfADemonstrationStaysOnIt) {
  // The cloning targets: the bins nearest to the demonstration from where the replay is, so
  // the replay never drifts from the demonstration by more than a bin.
  const auto front = std::make_shared<model::DirectiveModel>(
      [] {
        model::ModelConfig c;
        c.shape.width = 32, c.shape.heads = 2, c.shape.encoder_layers = 1, c.shape.decoder_layers = 1;
        c.shape.feedforward = 64;
        return c;
      }(),
      text::Tokenizer::build(std::vector<std::string>{"move forward <num> m"}));
  const ActionPolicyBaseline b(front, {});
  const synthetic::Dataset& d = testing_support::smallDataset();
  std::vector<float> values;
  for (std::size_t t = 0; t < 8; ++t)
    for (const geometry::Pose2& p : d.trajectories[t].poses) {
      values.push_back(float(p.x / 4)), values.push_back(float(p.y / 4)), values.push_back(float(p.theta));
    }
  const torch::Tensor targets = torch::tensor(values).view({8, 22, 3});
  const auto [states, classes] = b.replay(targets);
  EXPECT_EQ(states.sizes(), (std::vector<std::int64_t>{8, 22, 5}));
  const torch::Tensor reached = b.rollout(classes);
  // Within a bin on the way (the coarsest bins, of fast turns, are 0.16 rad wide) ...
  const torch::Tensor error = (reached - targets).abs();
  EXPECT_LT(error.max().item<double>(), 0.1);
  // ... and at the end, where the motion is slow and the bins are fine, to a few millimetres per
  // unit travelled: the heading's bins are fine but not exact, and a long move (12.5 m, 3 units)
  // carries their error sideways.
  for (std::int64_t t = 0; t < 8; ++t) {
    const double travelled = std::hypot(targets[t][21][0].item<double>(), targets[t][21][1].item<double>());
    EXPECT_LT(error[t][21].max().item<double>(), 0.005 * std::max(1.0, travelled)) << t << ": " << error[t][21];
  }
}

}  // namespace
}  // namespace s2t::dlm::training
