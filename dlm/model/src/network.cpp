#include "dlm/model/network.h"

#include <cmath>

namespace s2t::dlm::model {

namespace nn = torch::nn;

DlmNetworkImpl::DlmNetworkImpl(const NetworkShape& s) : shape_(s) {
  const std::int64_t d = s.width;
  token_embedding_ = register_module("token_embedding", nn::Embedding(s.vocabulary, d));
  numeric_projection_ = register_module("numeric_projection", nn::Linear(1, d));
  token_positions_ = register_parameter("token_positions", torch::randn({1, s.max_tokens, d}) * 0.02);
  if (!s.bag_of_words) {
    auto layer = nn::TransformerEncoderLayerOptions(d, s.heads)
                     .dim_feedforward(s.feedforward)
                     .dropout(0.0)
                     .activation(torch::kGELU);
    encoder_ =
        register_module("encoder", nn::TransformerEncoder(nn::TransformerEncoderOptions(layer, s.encoder_layers)));
  }
  memory_norm_ = register_module("memory_norm", nn::LayerNorm(nn::LayerNormOptions({d})));
  pose_in_ = register_module("pose_in", nn::Linear(kPoseFeatures, d));
  pose_positions_ = register_parameter("pose_positions", torch::randn({1, s.horizon, d}) * 0.02);
  step_mlp_ = register_module("step_mlp", nn::Sequential(nn::Linear(d, 2 * d), nn::SiLU(), nn::Linear(2 * d, d)));
  auto layer = nn::TransformerDecoderLayerOptions(d, s.heads)
                   .dim_feedforward(s.feedforward)
                   .dropout(0.0)
                   .activation(torch::kGELU);
  decoder_ = register_module("decoder", nn::TransformerDecoder(nn::TransformerDecoderOptions(layer, s.decoder_layers)));
  out_norm_ = register_module("out_norm", nn::LayerNorm(nn::LayerNormOptions({d})));
  pose_out_ = register_module("pose_out", nn::Linear(d, kPoseFeatures));
}

std::pair<torch::Tensor, torch::Tensor> DlmNetworkImpl::encode(const torch::Tensor& ids, const torch::Tensor& numeric,
                                                               const torch::Tensor& attention) {
  const auto length = ids.size(1);
  torch::Tensor x =
      token_embedding_(ids) + numeric_projection_(numeric.unsqueeze(-1)) + token_positions_.narrow(1, 0, length);
  torch::Tensor pad = attention.eq(0);  // (B, L): true where there is no token
  if (shape_.bag_of_words) {
    const torch::Tensor keep = attention.unsqueeze(-1).to(x.dtype());
    torch::Tensor pooled = (x * keep).sum(1, true) / keep.sum(1, true).clamp_min(1.0);
    return {memory_norm_(pooled), torch::zeros({ids.size(0), 1}, torch::kBool)};
  }
  // nn::Transformer* take (sequence, batch, feature).
  torch::Tensor memory = encoder_->forward(x.transpose(0, 1), torch::Tensor(), pad).transpose(0, 1);
  return {memory_norm_(memory), pad};
}

torch::Tensor DlmNetworkImpl::stepEmbedding(const torch::Tensor& steps) {
  const std::int64_t half = shape_.width / 2;
  const torch::Tensor freqs = torch::exp(-std::log(10000.0) * torch::arange(half, torch::kFloat) / half);
  const torch::Tensor angles = steps.to(torch::kFloat).unsqueeze(1) * freqs.unsqueeze(0);
  return step_mlp_->forward(torch::cat({torch::sin(angles), torch::cos(angles)}, 1));
}

torch::Tensor DlmNetworkImpl::predictNoise(const torch::Tensor& noisy, const torch::Tensor& steps,
                                           const torch::Tensor& memory, const torch::Tensor& memory_mask) {
  const torch::Tensor step = stepEmbedding(steps).unsqueeze(1);  // (B, 1, d)
  const torch::Tensor tokens = pose_in_(noisy) + pose_positions_ + step;
  // The step is also a memory token, so every layer's cross-attention sees it.
  const torch::Tensor context = torch::cat({step, memory}, 1);
  const torch::Tensor context_mask = torch::cat({torch::zeros({memory_mask.size(0), 1}, torch::kBool), memory_mask}, 1);
  torch::Tensor h = decoder_->forward(tokens.transpose(0, 1), context.transpose(0, 1), torch::Tensor(), torch::Tensor(),
                                      torch::Tensor(), context_mask);
  return pose_out_(out_norm_(h.transpose(0, 1)));
}

}  // namespace s2t::dlm::model
