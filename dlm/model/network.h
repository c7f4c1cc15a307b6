#pragma once
// The DLM's network, in LibTorch: a BERT-style bidirectional text encoder and
// a transformer noise predictor in the manner of Chi et al.'s Diffusion Policy.
//
// Encoder: token embedding + a projection of the tokenizer's numeric channel
// (so a distance never seen in training still reaches the model) + learned
// positions -> transformer encoder layers (post-norm, GELU) -> memory (B, L, d).
// With `bag_of_words` (the "without encoder" ablation) the memory is the mean
// of the embeddings, a single token with no attention between words.
// Noise predictor: trajectory tokens (B, H, 4) = (x/S, y/S, cos theta, sin theta)
// -> linear + learned positions + diffusion-step embedding -> transformer
// decoder layers that self-attend over the trajectory and cross-attend to
// [step token; text memory] -> epsilon (B, H, 4).
// Forward passes are const in effect: concurrent calls under InferenceMode are
// safe; training is single-threaded. Sampling evaluates the noise predictor
// through dlm/model/denoiser.h, which reads these weights and computes the same.

#include <torch/torch.h>

#include <cstdint>

namespace s2t::dlm::model {

/// Shape of the network; stored in the model file.
struct NetworkShape {
  std::int64_t vocabulary = 0;   ///< tokens, special ones included
  std::int64_t max_tokens = 32;  ///< L
  std::int64_t horizon = 22;     ///< H
  std::int64_t width = 64;       ///< d
  std::int64_t heads = 4;
  std::int64_t encoder_layers = 2;
  std::int64_t decoder_layers = 2;
  std::int64_t feedforward = 256;
  bool bag_of_words = false;  ///< ablation: no encoder layers, mean-pooled memory
};

constexpr std::int64_t kPoseFeatures = 4;  ///< x, y, cos theta, sin theta

class DlmNetworkImpl : public torch::nn::Module {
 public:
  explicit DlmNetworkImpl(const NetworkShape& shape);

  /// Text memory (B, L', d) and its padding mask (B, L', true = ignore) from
  /// token ids (B, L) int64, numeric channel (B, L) float and attention (B, L) {0, 1}.
  std::pair<torch::Tensor, torch::Tensor> encode(const torch::Tensor& ids, const torch::Tensor& numeric,
                                                 const torch::Tensor& attention);

  /// Predicted noise (B, H, 4) for noisy trajectories (B, H, 4) at integer
  /// steps (B) int64, given the memory and mask from encode().
  torch::Tensor predictNoise(const torch::Tensor& noisy, const torch::Tensor& steps, const torch::Tensor& memory,
                             const torch::Tensor& memory_mask);

  const NetworkShape& shape() const { return shape_; }

 private:
  friend class Denoiser;  // dlm/model/denoiser.h: the same network evaluated for inference, from these weights

  torch::Tensor stepEmbedding(const torch::Tensor& steps);

  NetworkShape shape_;
  torch::nn::Embedding token_embedding_{nullptr};
  torch::nn::Linear numeric_projection_{nullptr};
  torch::Tensor token_positions_;
  torch::nn::TransformerEncoder encoder_{nullptr};
  torch::nn::LayerNorm memory_norm_{nullptr};
  torch::nn::Linear pose_in_{nullptr};
  torch::Tensor pose_positions_;
  torch::nn::Sequential step_mlp_{nullptr};
  torch::nn::TransformerDecoder decoder_{nullptr};
  torch::nn::LayerNorm out_norm_{nullptr};
  torch::nn::Linear pose_out_{nullptr};
};
TORCH_MODULE(DlmNetwork);

}  // namespace s2t::dlm::model
