#include "dlm/training/autoregressive_baseline.h"

#include <nlohmann/json.hpp>

namespace s2t::dlm::training {

namespace nn = torch::nn;
using torch::indexing::Slice;

namespace {

constexpr int kCoordinates = 3;  // x, y, theta per pose

/// The bins of `values` on a uniform grid over [-range, range], clamped at the ends.
torch::Tensor binsOf(const torch::Tensor& values, int bins, double range) {
  return ((values + range) / (2 * range) * bins).floor().clamp(0, bins - 1).to(torch::kLong);
}

torch::Tensor centresOf(const torch::Tensor& bins, int count, double range) {
  return -range + (bins.to(torch::kFloat) + 0.5) * (2 * range / count);
}

}  // namespace

AutoregressiveDecoderImpl::AutoregressiveDecoderImpl(const model::NetworkShape& s, const AutoregressiveSettings& a) {
  const std::int64_t d = s.width;
  embedding_ = register_module("embedding", nn::Embedding(1 + 2 * a.position_bins + a.heading_bins, d));
  positions_ = register_parameter("positions", torch::randn({1, kCoordinates * s.horizon, d}) * 0.02);
  auto layer = nn::TransformerDecoderLayerOptions(d, s.heads)
                   .dim_feedforward(s.feedforward)
                   .dropout(0.0)
                   .activation(torch::kGELU);
  decoder_ = register_module("decoder", nn::TransformerDecoder(nn::TransformerDecoderOptions(layer, a.layers)));
  norm_ = register_module("norm", nn::LayerNorm(nn::LayerNormOptions({d})));
  out_x_ = register_module("out_x", nn::Linear(d, a.position_bins));
  out_y_ = register_module("out_y", nn::Linear(d, a.position_bins));
  out_theta_ = register_module("out_theta", nn::Linear(d, a.heading_bins));
}

torch::Tensor AutoregressiveDecoderImpl::forward(const torch::Tensor& tokens, const torch::Tensor& memory,
                                                 const torch::Tensor& mask) {
  const std::int64_t T = tokens.size(1);
  const torch::Tensor x = embedding_(tokens) + positions_.narrow(1, 0, T);
  const torch::Tensor causal = nn::TransformerImpl::generate_square_subsequent_mask(T);
  // nn::Transformer* take (sequence, batch, feature).
  const torch::Tensor h =
      decoder_->forward(x.transpose(0, 1), memory.transpose(0, 1), causal, torch::Tensor(), torch::Tensor(), mask);
  return norm_(h.transpose(0, 1));
}

torch::Tensor AutoregressiveDecoderImpl::logits(int coordinate, const torch::Tensor& hidden) {
  return coordinate == 0 ? out_x_(hidden) : coordinate == 1 ? out_y_(hidden) : out_theta_(hidden);
}

AutoregressiveBaseline::AutoregressiveBaseline(std::shared_ptr<model::DirectiveModel> front,
                                               const AutoregressiveSettings& settings)
    : LearnedBaseline(std::move(front)), settings_(settings) {
  if (settings.position_bins < 2 || settings.heading_bins < 2 || settings.layers < 1 ||
      !(settings.position_range > 0) || !(settings.heading_range > 0))
    throw std::invalid_argument("autoregressive baseline: bins >= 2, layers >= 1, ranges positive");
  decoder_ = AutoregressiveDecoder(front_->config().shape, settings_);
}

std::string AutoregressiveBaseline::describe() const {
  const model::NetworkShape& s = front_->config().shape;
  return "autoregressive (DLM encoder, d = " + std::to_string(s.width) + ", " + std::to_string(s.encoder_layers) +
         " layers, + causal decoder of " + std::to_string(settings_.layers) + " layers over " +
         std::to_string(kCoordinates * s.horizon) + " tokens; " + std::to_string(settings_.position_bins) +
         " position bins, " + std::to_string(settings_.heading_bins) + " heading bins; " +
         std::to_string(parameterCount()) + " parameters)";
}

std::string AutoregressiveBaseline::headSettings() const {
  return nlohmann::json{{"position_bins", settings_.position_bins},
                        {"position_range", settings_.position_range},
                        {"heading_bins", settings_.heading_bins},
                        {"heading_range", settings_.heading_range},
                        {"layers", settings_.layers}}
      .dump();
}

std::pair<torch::Tensor, torch::Tensor> AutoregressiveBaseline::tokensOf(const torch::Tensor& targets) const {
  const std::int64_t B = targets.size(0);
  const int P = settings_.position_bins;
  const torch::Tensor x = binsOf(targets.index({Slice(), Slice(), 0}), P, settings_.position_range);
  const torch::Tensor y = binsOf(targets.index({Slice(), Slice(), 1}), P, settings_.position_range);
  const torch::Tensor t = binsOf(targets.index({Slice(), Slice(), 2}), settings_.heading_bins, settings_.heading_range);
  const torch::Tensor classes = torch::stack({x, y, t}, 2).view({B, -1});  // (B, 3 H)
  const torch::Tensor tokens = torch::stack({x + 1, y + 1 + P, t + 1 + 2 * P}, 2).view({B, -1});
  // The decoder reads BOS then every token but the last, and predicts every token.
  const torch::Tensor input =
      torch::cat({torch::zeros({B, 1}, torch::kLong), tokens.narrow(1, 0, tokens.size(1) - 1)}, 1);
  return {input, classes};
}

torch::Tensor AutoregressiveBaseline::loss(const torch::Tensor& memory, const torch::Tensor& mask,
                                           const torch::Tensor& targets) {
  const auto [input, classes] = tokensOf(targets);
  const torch::Tensor hidden = decoder_->forward(input, memory, mask);
  torch::Tensor total = torch::zeros({});
  for (int c = 0; c < kCoordinates; ++c) {
    const torch::Tensor h = hidden.index({Slice(), Slice(c, torch::indexing::None, kCoordinates)});
    const torch::Tensor logits = decoder_->logits(c, h);
    total = total + torch::cross_entropy_loss(
                        logits.reshape({-1, logits.size(-1)}),
                        classes.index({Slice(), Slice(c, torch::indexing::None, kCoordinates)}).reshape({-1}));
  }
  return total / kCoordinates;
}

torch::Tensor AutoregressiveBaseline::sampleHead(const torch::Tensor& memory, const torch::Tensor& mask, int samples,
                                                 at::Generator& generator) const {
  const std::int64_t K = samples, H = front_->config().shape.horizon, P = settings_.position_bins;
  const torch::Tensor memories = memory.expand({K, memory.size(1), memory.size(2)});
  const torch::Tensor masks = mask.expand({K, mask.size(1)});
  torch::Tensor tokens = torch::zeros({K, 1}, torch::kLong);
  std::vector<torch::Tensor> drawn;
  const std::int64_t offsets[kCoordinates] = {1, 1 + P, 1 + 2 * P};
  for (std::int64_t j = 0; j < kCoordinates * H; ++j) {
    const int c = int(j % kCoordinates);
    // No cache: the prefix is at most 3 H tokens, and the decoder is two layers of width d.
    const torch::Tensor last = decoder_.ptr()->forward(tokens, memories, masks).select(1, tokens.size(1) - 1);
    const torch::Tensor probabilities = torch::softmax(decoder_.ptr()->logits(c, last), -1);
    const torch::Tensor bin = torch::multinomial(probabilities, 1, false, generator);  // (K, 1)
    drawn.push_back(bin);
    tokens = torch::cat({tokens, bin + offsets[c]}, 1);
  }
  const torch::Tensor bins = torch::cat(drawn, 1).view({K, H, kCoordinates});
  return torch::stack({centresOf(bins.select(2, 0), settings_.position_bins, settings_.position_range),
                       centresOf(bins.select(2, 1), settings_.position_bins, settings_.position_range),
                       centresOf(bins.select(2, 2), settings_.heading_bins, settings_.heading_range)},
                      2);
}

}  // namespace s2t::dlm::training
