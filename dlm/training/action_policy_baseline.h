#pragma once
// The discrete-action baseline (the paper's D3QN, trained offline by imitation): a policy that
// chooses, at every one of the H steps, a forward-displacement bin and a heading-change bin from
// the text and the pose reached so far, and integrates them like a unicycle.
//
// Contract
// - Actions, per step k, in part units: ds (signed displacement along the mid-step heading,
//   x / scale units) and dtheta (rad); pose update x += ds cos(theta + dtheta / 2), y += ds
//   sin(...), theta += dtheta, which is exact for an arc. ds takes `speed_bins` values and
//   dtheta `turn_bins` values, both symmetric with zero exact and spaced quadratically (fine
//   near zero, where the last steps of a motion and the hold are): value = sign(u) u^2 max,
//   u uniform in [-1, 1]. An action is one of speed_bins x turn_bins joint classes.
// - Cloning targets: the demonstration replayed through the bins from the origin, each step
//   taking the bins nearest to what reaches the demonstration's next pose from the pose the
//   replay has reached (heading first, then the displacement along the new mid-step heading),
//   so the states the policy learns from are the ones its own bins reach and the replay never
//   drifts from the demonstration by more than a bin. Offline: no environment, no reward.
// - Policy: the DLM's encoder, its memory mean-pooled over the real tokens, and the state
//   (x, y, cos theta, sin theta, k / H) -> MLP (two hidden layers of 4 d, GELU) -> joint logits.
//   Loss: cross-entropy of the replay's classes at every step.
// - sample(): K rollouts of H steps, each step's class drawn from the softmax (temperature 1)
//   from the part's generator: stochastic.
// Thread-safety as learned_baseline.h.

#include "dlm/training/learned_baseline.h"

namespace s2t::dlm::training {

/// The action grid; stored in the file.
struct ActionSettings {
  int speed_bins = 41;
  double max_speed = 0.8;  ///< part units per step
  int turn_bins = 41;
  double max_turn = 3.2;  ///< rad per step
};

/// The policy network: (pooled memory, state) -> joint action logits.
class ActionPolicyImpl : public torch::nn::Module {
 public:
  ActionPolicyImpl(const model::NetworkShape& shape, const ActionSettings& settings);
  /// Logits (B, speed_bins * turn_bins) for pooled memories (B, d) and states (B, 5).
  torch::Tensor forward(const torch::Tensor& pooled, const torch::Tensor& state);

 private:
  torch::nn::Sequential mlp_{nullptr};
};
TORCH_MODULE(ActionPolicy);

class ActionPolicyBaseline : public LearnedBaseline {
 public:
  ActionPolicyBaseline(std::shared_ptr<model::DirectiveModel> front, const ActionSettings& settings);

  BaselineKind kind() const override { return BaselineKind::kDiscreteAction; }
  std::string describe() const override;
  torch::Tensor loss(const torch::Tensor& memory, const torch::Tensor& mask, const torch::Tensor& targets) override;
  const ActionSettings& settings() const { return settings_; }

  /// The replay of targets (B, H, 3) through the bins: the states (B, H, 5) the policy sees
  /// before each step and the joint classes (B, H) it should choose.
  std::pair<torch::Tensor, torch::Tensor> replay(const torch::Tensor& targets) const;
  /// The poses (B, H, 3) that classes (B, H) reach from the origin.
  torch::Tensor rollout(const torch::Tensor& classes) const;

 protected:
  torch::Tensor sampleHead(const torch::Tensor& memory, const torch::Tensor& mask, int samples,
                           at::Generator& generator) const override;
  torch::nn::Module* head() const override { return policy_.ptr().get(); }
  std::string headSettings() const override;

 private:
  ActionSettings settings_;
  torch::Tensor speeds_, turns_;  // (speed_bins), (turn_bins)
  ActionPolicy policy_{nullptr};
};

}  // namespace s2t::dlm::training
