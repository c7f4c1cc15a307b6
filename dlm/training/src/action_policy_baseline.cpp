#include "dlm/training/action_policy_baseline.h"

#include <nlohmann/json.hpp>

namespace s2t::dlm::training {

namespace nn = torch::nn;
using torch::indexing::Slice;

namespace {

constexpr std::int64_t kStateFeatures = 5;  // x, y, cos theta, sin theta, k / H

/// Symmetric values with zero exact, quadratically spaced: fine near zero.
torch::Tensor quadraticBins(int count, double max) {
  const torch::Tensor u = torch::linspace(-1.0, 1.0, count);
  return u.sign() * u * u * max;
}

/// Index of the value of `bins` nearest to each of `values` (B).
torch::Tensor nearest(const torch::Tensor& values, const torch::Tensor& bins) {
  return (values.unsqueeze(1) - bins.unsqueeze(0)).abs().argmin(1);
}

/// Mean of the memory over its real tokens (mask: true = padding).
torch::Tensor pooled(const torch::Tensor& memory, const torch::Tensor& mask) {
  const torch::Tensor keep = mask.logical_not().unsqueeze(-1).to(memory.dtype());
  return (memory * keep).sum(1) / keep.sum(1).clamp_min(1.0);
}

/// The pose (B, 3) after one action per row, and the state features of a pose at step k.
torch::Tensor step(const torch::Tensor& pose, const torch::Tensor& ds, const torch::Tensor& dtheta) {
  const torch::Tensor theta = pose.select(1, 2);
  const torch::Tensor mid = theta + dtheta / 2;  // the chord of an arc lies along the mid-step heading
  return torch::stack({pose.select(1, 0) + ds * mid.cos(), pose.select(1, 1) + ds * mid.sin(), theta + dtheta}, 1);
}
torch::Tensor stateOf(const torch::Tensor& pose, std::int64_t k, std::int64_t H) {
  const torch::Tensor theta = pose.select(1, 2);
  return torch::stack(
      {pose.select(1, 0), pose.select(1, 1), theta.cos(), theta.sin(), torch::full_like(theta, double(k) / H)}, 1);
}

}  // namespace

ActionPolicyImpl::ActionPolicyImpl(const model::NetworkShape& s, const ActionSettings& a) {
  const std::int64_t d = s.width, hidden = 4 * s.width;
  mlp_ = register_module(
      "mlp", nn::Sequential(nn::Linear(d + kStateFeatures, hidden), nn::GELU(), nn::Linear(hidden, hidden), nn::GELU(),
                            nn::Linear(hidden, std::int64_t(a.speed_bins) * a.turn_bins)));
}

torch::Tensor ActionPolicyImpl::forward(const torch::Tensor& memory_pooled, const torch::Tensor& state) {
  return mlp_->forward(torch::cat({memory_pooled, state}, 1));
}

ActionPolicyBaseline::ActionPolicyBaseline(std::shared_ptr<model::DirectiveModel> front, const ActionSettings& settings)
    : LearnedBaseline(std::move(front)), settings_(settings) {
  if (settings.speed_bins < 3 || settings.turn_bins < 3 || settings.speed_bins % 2 == 0 ||
      settings.turn_bins % 2 == 0 || !(settings.max_speed > 0) || !(settings.max_turn > 0))
    throw std::invalid_argument("discrete-action baseline: odd bin counts >= 3 (zero exact), maxima positive");
  speeds_ = quadraticBins(settings.speed_bins, settings.max_speed);
  turns_ = quadraticBins(settings.turn_bins, settings.max_turn);
  policy_ = ActionPolicy(front_->config().shape, settings_);
}

std::string ActionPolicyBaseline::describe() const {
  const model::NetworkShape& s = front_->config().shape;
  return "discrete action (DLM encoder, d = " + std::to_string(s.width) + ", " + std::to_string(s.encoder_layers) +
         " layers, + MLP policy over " + std::to_string(settings_.speed_bins) + " x " +
         std::to_string(settings_.turn_bins) + " speed x turn bins, " + std::to_string(s.horizon) + " steps; " +
         std::to_string(parameterCount()) + " parameters)";
}

std::string ActionPolicyBaseline::headSettings() const {
  return nlohmann::json{{"speed_bins", settings_.speed_bins},
                        {"max_speed", settings_.max_speed},
                        {"turn_bins", settings_.turn_bins},
                        {"max_turn", settings_.max_turn}}
      .dump();
}

std::pair<torch::Tensor, torch::Tensor> ActionPolicyBaseline::replay(const torch::Tensor& targets) const {
  const std::int64_t B = targets.size(0), H = targets.size(1), W = settings_.turn_bins;
  torch::Tensor pose = torch::zeros({B, 3});
  std::vector<torch::Tensor> states, classes;
  for (std::int64_t k = 0; k < H; ++k) {
    const torch::Tensor goal = targets.select(1, k);
    states.push_back(stateOf(pose, k, H));
    const torch::Tensor w = nearest(goal.select(1, 2) - pose.select(1, 2), turns_);
    const torch::Tensor dtheta = turns_.index_select(0, w);
    const torch::Tensor mid = pose.select(1, 2) + dtheta / 2;
    const torch::Tensor along =
        (goal.select(1, 0) - pose.select(1, 0)) * mid.cos() + (goal.select(1, 1) - pose.select(1, 1)) * mid.sin();
    const torch::Tensor v = nearest(along, speeds_);
    classes.push_back(v * W + w);
    pose = step(pose, speeds_.index_select(0, v), dtheta);
  }
  return {torch::stack(states, 1), torch::stack(classes, 1)};
}

torch::Tensor ActionPolicyBaseline::rollout(const torch::Tensor& classes) const {
  const std::int64_t B = classes.size(0), H = classes.size(1), W = settings_.turn_bins;
  torch::Tensor pose = torch::zeros({B, 3});
  std::vector<torch::Tensor> poses;
  for (std::int64_t k = 0; k < H; ++k) {
    const torch::Tensor c = classes.select(1, k);
    pose = step(pose, speeds_.index_select(0, c.div(W, "floor")), turns_.index_select(0, c.remainder(W)));
    poses.push_back(pose);
  }
  return torch::stack(poses, 1);
}

torch::Tensor ActionPolicyBaseline::loss(const torch::Tensor& memory, const torch::Tensor& mask,
                                         const torch::Tensor& targets) {
  const std::int64_t B = targets.size(0), H = targets.size(1);
  torch::Tensor states, classes;
  {
    torch::NoGradGuard no_grad;  // the replay is data, not a function of the weights
    std::tie(states, classes) = replay(targets);
  }
  const torch::Tensor text = pooled(memory, mask).unsqueeze(1).expand({B, H, memory.size(2)}).reshape({B * H, -1});
  const torch::Tensor logits = policy_->forward(text, states.reshape({B * H, kStateFeatures}));
  return torch::cross_entropy_loss(logits, classes.reshape({B * H}));
}

torch::Tensor ActionPolicyBaseline::sampleHead(const torch::Tensor& memory, const torch::Tensor& mask, int samples,
                                               at::Generator& generator) const {
  const std::int64_t K = samples, H = front_->config().shape.horizon, W = settings_.turn_bins;
  const torch::Tensor text = pooled(memory, mask).expand({K, memory.size(2)});
  torch::Tensor pose = torch::zeros({K, 3});
  std::vector<torch::Tensor> poses;
  for (std::int64_t k = 0; k < H; ++k) {
    const torch::Tensor probabilities = torch::softmax(policy_.ptr()->forward(text, stateOf(pose, k, H)), -1);
    const torch::Tensor c = torch::multinomial(probabilities, 1, false, generator).squeeze(1);
    pose = step(pose, speeds_.index_select(0, c.div(W, "floor")), turns_.index_select(0, c.remainder(W)));
    poses.push_back(pose);
  }
  return torch::stack(poses, 1);
}

}  // namespace s2t::dlm::training
