#pragma once
// The autoregressive baseline (the paper's T5, and VIMA's transformer policy without vision):
// a small encoder-decoder that writes a part's trajectory as a sequence of discrete tokens.
//
// Contract
// - Tokens: each of the H poses is three tokens, x, y, theta, in that order (3 H tokens); x / scale
//   and y / scale are cut into `position_bins` uniform bins over [-position_range,
//   position_range], theta into `heading_bins` over [-heading_range, heading_range] rad; values
//   outside are clamped to the end bins, and a token stands for its bin's centre.
// - Network: the DLM's encoder (learned_baseline.h) and a causal transformer decoder
//   (`layers` post-norm layers of the DLM's width, heads and feed-forward size, GELU) over
//   [BOS, t_1 .. t_{3H-1}]: token embedding + learned position, self-attention masked to the
//   past, cross-attention to the text memory; one output layer per coordinate gives that
//   coordinate's bin logits.
// - Loss: cross-entropy of every token given the demonstration's earlier tokens (teacher
//   forcing).
// - sample(): each of the K samples draws its 3 H tokens one at a time from the softmax
//   (temperature 1), from the part's generator: stochastic, so K samples may differ in style.
// Thread-safety as learned_baseline.h.

#include "dlm/training/learned_baseline.h"

namespace s2t::dlm::training {

/// The token grid and the decoder's depth; stored in the file.
struct AutoregressiveSettings {
  int position_bins = 256;
  double position_range = 2.0;  ///< part units (positions / scale)
  int heading_bins = 180;
  double heading_range = 3.6;  ///< rad
  int layers = 2;
};

/// The decoder (B, T) tokens -> (B, T, d) hidden states, causal.
class AutoregressiveDecoderImpl : public torch::nn::Module {
 public:
  AutoregressiveDecoderImpl(const model::NetworkShape& shape, const AutoregressiveSettings& settings);
  /// Hidden states (B, T, d) of `tokens` (B, T) int64, with token 0 the BOS.
  torch::Tensor forward(const torch::Tensor& tokens, const torch::Tensor& memory, const torch::Tensor& mask);
  /// Bin logits of the coordinate (0 x, 1 y, 2 theta) from hidden states.
  torch::Tensor logits(int coordinate, const torch::Tensor& hidden);

 private:
  torch::nn::Embedding embedding_{nullptr};
  torch::Tensor positions_;
  torch::nn::TransformerDecoder decoder_{nullptr};
  torch::nn::LayerNorm norm_{nullptr};
  torch::nn::Linear out_x_{nullptr}, out_y_{nullptr}, out_theta_{nullptr};
};
TORCH_MODULE(AutoregressiveDecoder);

class AutoregressiveBaseline : public LearnedBaseline {
 public:
  AutoregressiveBaseline(std::shared_ptr<model::DirectiveModel> front, const AutoregressiveSettings& settings);

  BaselineKind kind() const override { return BaselineKind::kAutoregressive; }
  std::string describe() const override;
  torch::Tensor loss(const torch::Tensor& memory, const torch::Tensor& mask, const torch::Tensor& targets) override;
  const AutoregressiveSettings& settings() const { return settings_; }

  /// Targets (B, H, 3) -> decoder input tokens (B, 3 H): [BOS, t_1, ...], and the class of
  /// every token (B, 3 H) within its coordinate's bins.
  std::pair<torch::Tensor, torch::Tensor> tokensOf(const torch::Tensor& targets) const;

 protected:
  torch::Tensor sampleHead(const torch::Tensor& memory, const torch::Tensor& mask, int samples,
                           at::Generator& generator) const override;
  torch::nn::Module* head() const override { return decoder_.ptr().get(); }
  std::string headSettings() const override;

 private:
  AutoregressiveSettings settings_;
  AutoregressiveDecoder decoder_{nullptr};
};

}  // namespace s2t::dlm::training
