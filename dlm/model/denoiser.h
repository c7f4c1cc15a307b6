#pragma once
// The noise predictor of the DDIM loop, for the K samples of one command part, at inference.
//
// What it computes: DlmNetworkImpl::predictNoise(noisy, steps, memory, mask) with the memory
// repeated for the K samples, from the network's own weights (LibTorch prepares them once per
// part; the loop's steps run on OpenBLAS and glibc's libmvec, below); the same numbers up to float
// rounding (tests/dlm/model/denoiser_test.cpp holds it, step by step and
// over whole samples of the shipped model, to 1e-4). The model file and the training forward are
// untouched: this is a second way of evaluating the same network.
//
// Why it is faster: predictNoise derives again at every step what does not change during the loop.
// Here that is done once, when the object is built for a part:
// - the step embeddings of all the loop's steps (one MLP call on a batch of S steps);
// - per decoder layer, the cross-attention's keys and values of [step token; text memory], once for
//   the part instead of for K copies at every step, folded with the layer's query and output
//   projections, so that a step's cross-attention is two matrix products and a softmax over the
//   part's few tokens (padding keys are dropped: their softmax weight is exactly 0);
// - the first layer's self-attention projection folded with the 4-feature input projection, the
//   positions and the step token (a 4-wide matrix product instead of a 64-wide one).
// And a step is not LibTorch calls but the kernels of dlm/model/src/row_kernels.h on buffers made
// here: one OpenBLAS product per projection, the self-attention per sample and head on the
// head's own columns, LayerNorm fused with its residual add, libmvec's vector exp and erf. At
// these sizes (352 rows of 64) LibTorch's per-call cost was most of a step (docs/BENCHMARKS.md);
// nothing is allocated per step.
// Units: poses as the network's features (x/S, y/S, cos theta, sin theta); steps are the
// diffusion schedule's integers in [0, T).
// Thread safety: one object per thread (it owns its buffers); the network and the prepared weights
// are only read, so several objects on one network, or sharing one part's weights, may run at once. Build and call it
// under c10::InferenceMode. Determinism: no randomness; the same inputs give the same output.

#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include "dlm/model/network.h"

namespace s2t::dlm::model {

class Denoiser {
 public:
  /// `memory` (1, L, d) and `memory_mask` (1, L), true where padding, from network.encode() of one
  /// part; `steps` the DDIM loop's steps in the order predictNoise() will be asked for them;
  /// `samples` K. The network is read, never changed (LibTorch's modules have no const forward).
  Denoiser(DlmNetworkImpl& network, const torch::Tensor& memory, const torch::Tensor& memory_mask,
           const std::vector<int>& steps, std::int64_t samples);

  /// A predictor for `samples` samples of the same part and steps as `prepared`, sharing its
  /// weights (read-only, so the two may run on two threads) with buffers of its own.
  Denoiser(const Denoiser& prepared, std::int64_t samples);

  /// The predicted noise (K, H, 4) for `noisy` (K, H, 4), contiguous, at steps[index]: a buffer of
  /// this object, overwritten by the next call.
  const torch::Tensor& predictNoise(const torch::Tensor& noisy, std::size_t index);

 private:
  /// One decoder layer's weights in the forms the loop uses, contiguous; a weight is (out, in) as
  /// a Linear layer stores it. Per-step tensors have the steps first.
  struct Layer {
    torch::Tensor qkv_weight, qkv_bias;  // (3d, d), (3d); the query's third scaled by 1/sqrt(head_dim)
    torch::Tensor self_out_weight, self_out_bias;
    torch::Tensor score_weight, score_bias;   // (S, heads * n, d), (S, heads * n)
    torch::Tensor value_out, cross_out_bias;  // (S, heads * n, d), (d)
    torch::Tensor ff1_weight, ff1_bias, ff2_weight, ff2_bias;
    torch::Tensor norm_weight[3], norm_bias[3];
    double norm_eps[3] = {1e-5, 1e-5, 1e-5};
  };

  void allocateBuffers();
  void prepareInput(DlmNetworkImpl& network, const torch::Tensor& step_embeddings);
  void prepareCrossAttention(const torch::nn::MultiheadAttentionImpl& attention, const torch::Tensor& memory,
                             const torch::Tensor& step_embeddings, Layer& layer) const;
  void projectQkv(const Layer& layer, std::size_t l, const float* x, std::int64_t s);
  void selfAttention(const Layer& layer);
  void crossAttention(const Layer& layer, std::int64_t s);
  void feedForward(const Layer& layer);

  std::int64_t samples_, horizon_, width_, heads_, keys_;  // keys_: n = 1 + the memory's real tokens
  std::vector<Layer> layers_;
  // The first layer's input, folded: tokens = x W_in^T + input_bias[s], qkv = x first_qkv_weight^T + first_qkv_bias[s].
  torch::Tensor input_weight_, input_bias_, first_qkv_weight_,
      first_qkv_bias_;  // (d, 4), (S, H, d), (3d, 4), (S, H, 3d)
  torch::Tensor out_norm_weight_, out_norm_bias_, pose_out_weight_, pose_out_bias_;
  double out_norm_eps_ = 1e-5;
  // Buffers, rows = K * H: tokens (rows, d), qkv (rows, 3d), scores (K * heads * H, H), merged and y
  // (rows, d), cross (rows, heads * n), hidden (rows, feedforward), noise (K, H, 4).
  torch::Tensor tokens_, qkv_, scores_, merged_, y_, cross_, hidden_, noise_;
};

}  // namespace s2t::dlm::model
