#pragma once
// The noise predictor of the DDIM loop, for the K samples of one command part, at inference.
//
// What it computes: DlmNetworkImpl::predictNoise(noisy, steps, memory, mask) with the memory
// repeated for the K samples, from the network's own weights and with LibTorch's own kernels; the
// same numbers up to float rounding (tests/dlm/model/denoiser_test.cpp holds it, step by step and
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
// And per step, the self-attention of every sample and head takes two batched products of K items
// instead of K * heads (see selfAttention(): LibTorch's bmm pays one BLAS call per item).
// Each step writes into buffers allocated here, through out= and in-place kernels; the only tensor
// data allocated per step is LayerNorm's output (LibTorch 1.13 has no out= kernel for it: its out
// variant allocates and copies).
//
// Units: poses as the network's features (x/S, y/S, cos theta, sin theta); steps are the
// diffusion schedule's integers in [0, T).
// Thread safety: one object per thread (it owns its buffers); the network is only read, so several
// objects on one network may run at once. Build and call it under c10::InferenceMode.
// Determinism: no randomness; the same inputs give the same output.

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

  /// The predicted noise (K, H, 4) for `noisy` (K, H, 4), contiguous, at steps[index]: a buffer of
  /// this object, overwritten by the next call.
  const torch::Tensor& predictNoise(const torch::Tensor& noisy, std::size_t index);

 private:
  /// One decoder layer's weights in the forms the loop uses; *_t are transposed for addmm.
  struct Layer {
    torch::Tensor qkv_weight_t, qkv_bias;  // the query's third scaled by 1/sqrt(head_dim)
    torch::Tensor self_out_weight_t, self_out_bias;
    torch::Tensor score_weight_t, score_bias_column;  // per step: (S, heads * n, d), (S, heads * n, 1)
    torch::Tensor value_out, cross_out_bias;          // per step: (S, heads * n, d); (d)
    torch::Tensor ff1_weight_t, ff1_bias, ff2_weight_t, ff2_bias;
    torch::Tensor norm_weight[3], norm_bias[3];
    double norm_eps[3] = {1e-5, 1e-5, 1e-5};
  };

  void prepareInput(DlmNetworkImpl& network, const torch::Tensor& step_embeddings);
  void prepareCrossAttention(const torch::nn::MultiheadAttentionImpl& attention, const torch::Tensor& memory,
                             const torch::Tensor& step_embeddings, Layer& layer) const;
  torch::Tensor selfAttention(const Layer& layer, const torch::Tensor& tokens);
  torch::Tensor crossAttention(const Layer& layer, const torch::Tensor& tokens, std::size_t index);
  torch::Tensor feedForward(const Layer& layer, const torch::Tensor& tokens);
  torch::Tensor addAndNorm(const Layer& layer, int which, const torch::Tensor& residual);

  std::int64_t samples_, horizon_, width_, heads_, keys_;  // keys_: n = 1 + the memory's real tokens
  std::vector<Layer> layers_;
  // The first layer's input, folded: tokens = x W_in^T + input_bias[s], qkv = x first_qkv_weight_t + first_qkv_bias[s].
  torch::Tensor input_weight_t_, input_bias_, first_qkv_weight_t_, first_qkv_bias_;
  torch::Tensor out_norm_weight_, out_norm_bias_, pose_out_weight_t_, pose_out_bias_;
  double out_norm_eps_ = 1e-5;
  torch::Tensor query_mask_, value_mask_;  // 1 in each head's own columns, 0 elsewhere
  // Buffers, and views of them that the out= kernels write through.
  torch::Tensor tokens_, qkv_, masked_queries_, masked_values_, scores_, probs_, merged_, y_, cross_scores_,
      cross_probs_, hidden_, noise_;
  torch::Tensor masked_queries_flat_, masked_values_flat_, probs_flat_, merged_by_sample_, cross_scores_by_head_,
      cross_probs_by_head_, noise_rows_;
};

}  // namespace s2t::dlm::model
