#include "dlm/model/denoiser.h"

#include <cmath>
#include <stdexcept>

namespace s2t::dlm::model {

namespace nn = torch::nn;

namespace {

// A layer's in_proj weight scaled like its query: nn::MultiheadAttention multiplies q by
// 1/sqrt(head_dim) after the projection; folding it into the first third of the rows is the same
// product (exactly so for the power of two of head_dim 16).
std::pair<torch::Tensor, torch::Tensor> scaledInProjection(const nn::MultiheadAttentionImpl& a, double scale) {
  const std::int64_t d = a.in_proj_weight.size(1);
  torch::Tensor w = a.in_proj_weight.detach().clone(), b = a.in_proj_bias.detach().clone();
  w.narrow(0, 0, d).mul_(scale);
  b.narrow(0, 0, d).mul_(scale);
  return {w, b};
}

/// (heads, S + L, m), rows by head for the S step tokens then the L memory tokens, to (S, heads,
/// 1 + L, m): each step's own token, then the memory.
torch::Tensor perStep(const torch::Tensor& by_head, std::int64_t S) {
  const std::int64_t heads = by_head.size(0), L = by_head.size(1) - S, m = by_head.size(2);
  torch::Tensor out = torch::empty({S, heads, 1 + L, m});
  out.narrow(2, 0, 1).copy_(by_head.narrow(1, 0, S).permute({1, 0, 2}).unsqueeze(2));
  out.narrow(2, 1, L).copy_(by_head.narrow(1, S, L).unsqueeze(0));
  return out;
}

}  // namespace

Denoiser::Denoiser(DlmNetworkImpl& network, const torch::Tensor& memory, const torch::Tensor& memory_mask,
                   const std::vector<int>& steps, std::int64_t samples)
    : samples_(samples),
      horizon_(network.shape().horizon),
      width_(network.shape().width),
      heads_(network.shape().heads) {
  if (memory.dim() != 3 || memory.size(0) != 1 || memory_mask.sizes() != torch::IntArrayRef{1, memory.size(1)})
    throw std::invalid_argument("Denoiser: the memory of one part, (1, L, d) with its (1, L) mask");
  if (steps.empty() || samples < 1) throw std::invalid_argument("Denoiser: at least one step and one sample");
  // Padding keys get -inf before the softmax, weight 0: leaving them out is the same attention.
  const torch::Tensor real = memory[0].index_select(0, memory_mask[0].logical_not().nonzero().squeeze(1));
  keys_ = 1 + real.size(0);
  const torch::Tensor step_embeddings =
      network.stepEmbedding(torch::tensor(std::vector<std::int64_t>(steps.begin(), steps.end()), torch::kLong));
  const double scale = 1.0 / std::sqrt(static_cast<double>(width_ / heads_));
  for (std::size_t i = 0; i < network.decoder_->layers->size(); ++i) {
    const auto& source = network.decoder_->layers->at<nn::TransformerDecoderLayerImpl>(i);
    Layer layer;
    auto [qkv_weight, qkv_bias] = scaledInProjection(*source.self_attn, scale);
    layer.qkv_weight_t = qkv_weight.t();
    layer.qkv_bias = qkv_bias;
    layer.self_out_weight_t = source.self_attn->out_proj->weight.t();
    layer.self_out_bias = source.self_attn->out_proj->bias;
    prepareCrossAttention(*source.multihead_attn, real, step_embeddings, layer);
    layer.ff1_weight_t = source.linear1->weight.t();
    layer.ff1_bias = source.linear1->bias;
    layer.ff2_weight_t = source.linear2->weight.t();
    layer.ff2_bias = source.linear2->bias;
    const nn::LayerNorm* norms[3] = {&source.norm1, &source.norm2, &source.norm3};
    for (int n = 0; n < 3; ++n) {
      layer.norm_weight[n] = (*norms[n])->weight;
      layer.norm_bias[n] = (*norms[n])->bias;
      layer.norm_eps[n] = (*norms[n])->options.eps();
    }
    layers_.push_back(std::move(layer));
  }
  prepareInput(network, step_embeddings);
  out_norm_weight_ = network.out_norm_->weight;
  out_norm_bias_ = network.out_norm_->bias;
  out_norm_eps_ = network.out_norm_->options.eps();
  pose_out_weight_t_ = network.pose_out_->weight.t();
  pose_out_bias_ = network.pose_out_->bias;

  const std::int64_t rows = samples_ * horizon_, d = width_, hd = width_ / heads_, K = samples_, H = horizon_;
  tokens_ = torch::empty({rows, d});
  qkv_ = torch::empty({rows, 3 * d});
  // 1 in each head's own columns, 0 elsewhere, placed for queries (K, heads, H, d) and values (K, H, heads, d).
  torch::Tensor block = torch::zeros({heads_, d});
  for (std::int64_t h = 0; h < heads_; ++h) block[h].narrow(0, h * hd, hd).fill_(1.0f);
  query_mask_ = block.view({1, heads_, 1, d});
  value_mask_ = block.view({1, 1, heads_, d});
  masked_queries_ = torch::empty({K, heads_, H, d});
  masked_values_ = torch::empty({K, H, heads_, d});
  masked_queries_flat_ = masked_queries_.view({K, heads_ * H, d});
  masked_values_flat_ = masked_values_.view({K, H * heads_, d});
  scores_ = torch::empty({K, H, heads_ * H});
  probs_ = torch::empty_like(scores_);
  probs_flat_ = probs_.view({K, H * heads_, H});
  merged_ = torch::empty({rows, d});
  merged_by_sample_ = merged_.view({K, H, d});
  y_ = torch::empty({rows, d});
  cross_scores_ = torch::empty({heads_ * keys_, rows});
  cross_probs_ = torch::empty_like(cross_scores_);
  cross_scores_by_head_ = cross_scores_.view({heads_, keys_, rows});
  cross_probs_by_head_ = cross_probs_.view({heads_, keys_, rows});
  hidden_ = torch::empty({rows, layers_.empty() ? 1 : layers_.front().ff1_bias.size(0)});
  noise_ = torch::empty({samples_, horizon_, kPoseFeatures});
  noise_rows_ = noise_.view({rows, kPoseFeatures});
}

void Denoiser::prepareInput(DlmNetworkImpl& network, const torch::Tensor& step_embeddings) {
  // tokens = pose_in(x) + positions + step = x W_in^T + (b_in + positions + step), per step (S, H, d).
  input_weight_t_ = network.pose_in_->weight.t();
  input_bias_ = (network.pose_in_->bias + network.pose_positions_[0]).unsqueeze(0) + step_embeddings.unsqueeze(1);
  if (layers_.empty()) return;
  // The first layer's qkv = tokens W^T + b = x (W W_in)^T + (input_bias W^T + b).
  const Layer& first = layers_.front();
  first_qkv_weight_t_ = network.pose_in_->weight.t().mm(first.qkv_weight_t).contiguous();
  first_qkv_bias_ = (at::matmul(input_bias_, first.qkv_weight_t) + first.qkv_bias).contiguous();
}

void Denoiser::prepareCrossAttention(const nn::MultiheadAttentionImpl& attention, const torch::Tensor& memory,
                                     const torch::Tensor& step_embeddings, Layer& layer) const {
  const std::int64_t d = width_, hd = width_ / heads_, S = step_embeddings.size(0), n = keys_;
  const torch::Tensor w = attention.in_proj_weight, b = attention.in_proj_bias;
  // Step s's context is [step token s; memory]: project the S + L' distinct rows once, by head.
  const torch::Tensor rows = torch::cat({step_embeddings, memory}, 0);
  const torch::Tensor kv = at::addmm(b.narrow(0, d, 2 * d), rows, w.narrow(0, d, 2 * d).t());
  const torch::Tensor keys = kv.narrow(1, 0, d).reshape({-1, heads_, hd}).permute({1, 0, 2});
  const torch::Tensor values = kv.narrow(1, d, d).reshape({-1, heads_, hd}).permute({1, 0, 2});
  // scores[h n + j, row] = scale q_h . k_hj with q = t Wq^T + bq: (scale k_hj Wq_h) t^T + scale bq_h . k_hj.
  const double scale = 1.0 / std::sqrt(static_cast<double>(hd));
  const torch::Tensor wq = w.narrow(0, 0, d).view({heads_, hd, d}), bq = b.narrow(0, 0, d).view({heads_, hd, 1});
  layer.score_weight_t = perStep(at::bmm(keys, wq).mul_(scale), S).view({S, heads_ * n, d});
  layer.score_bias_column = perStep(at::bmm(keys, bq).mul_(scale), S).view({S, heads_ * n, 1});
  // out_proj(concat_h p_h v_h) = sum_h p_h (v_h Wo_h^T) + bo: one (rows, heads n) x (heads n, d) product.
  const torch::Tensor wo_by_head = attention.out_proj->weight.t().view({heads_, hd, d});
  layer.value_out = perStep(at::bmm(values, wo_by_head), S).view({S, heads_ * n, d});
  layer.cross_out_bias = attention.out_proj->bias;
}

torch::Tensor Denoiser::addAndNorm(const Layer& layer, int which, const torch::Tensor& residual) {
  y_.add_(residual);  // the layer's tgt + tgt2
  return at::layer_norm(y_, {width_}, layer.norm_weight[which], layer.norm_bias[which], layer.norm_eps[which]);
}

torch::Tensor Denoiser::selfAttention(const Layer& layer, const torch::Tensor& tokens) {
  const std::int64_t K = samples_, H = horizon_, d = width_;
  // LibTorch's bmm makes one small BLAS call per batch item, and its cost is the call, not the
  // arithmetic: rather than K * heads products of (H, hd) matrices, K products of (H, d) ones,
  // with each head's copy of the queries and values masked to its own columns (the masks), so
  // that one product per sample gives all its heads (the zeros add exact zeros). The scores come
  // out transposed, (K, keys, heads * queries), so that the softmax runs along a non-last
  // dimension with a long inner one (LibTorch's softmax along a last dimension of 22 costs twice
  // as much), and the values are ordered (key, head), so that the transposed probabilities are
  // already the left operand of the second product.
  const torch::Tensor by_part = qkv_.view({K, H, 3, d});
  at::mul_out(masked_queries_, by_part.select(2, 0).unsqueeze(1), query_mask_);
  at::mul_out(masked_values_, by_part.select(2, 2).unsqueeze(2), value_mask_);
  at::bmm_out(scores_, by_part.select(2, 1), masked_queries_flat_.transpose(1, 2));
  at::_softmax_out(probs_, scores_, 1, false);
  at::bmm_out(merged_by_sample_, probs_flat_.transpose(1, 2), masked_values_flat_);
  at::addmm_out(y_, layer.self_out_bias, merged_, layer.self_out_weight_t);
  return addAndNorm(layer, 0, tokens);
}

torch::Tensor Denoiser::crossAttention(const Layer& layer, const torch::Tensor& tokens, std::size_t index) {
  const auto s = static_cast<std::int64_t>(index);
  // Transposed, (heads * n, rows): the softmax over each head's n keys runs along a non-last dimension.
  at::addmm_out(cross_scores_, layer.score_bias_column[s], layer.score_weight_t[s], tokens.t());
  at::_softmax_out(cross_probs_by_head_, cross_scores_by_head_, 1, false);
  at::addmm_out(y_, layer.cross_out_bias, cross_probs_.t(), layer.value_out[s]);
  return addAndNorm(layer, 1, tokens);
}

torch::Tensor Denoiser::feedForward(const Layer& layer, const torch::Tensor& tokens) {
  at::addmm_out(hidden_, layer.ff1_bias, tokens, layer.ff1_weight_t);
  at::gelu_(hidden_);
  at::addmm_out(y_, layer.ff2_bias, hidden_, layer.ff2_weight_t);
  return addAndNorm(layer, 2, tokens);
}

const torch::Tensor& Denoiser::predictNoise(const torch::Tensor& noisy, std::size_t index) {
  const auto s = static_cast<std::int64_t>(index);
  if (s >= input_bias_.size(0)) throw std::out_of_range("Denoiser: no such step");
  const std::int64_t rows = samples_ * horizon_;
  const torch::Tensor x = noisy.view({rows, kPoseFeatures});
  at::mm_out(tokens_, x, input_weight_t_);
  tokens_.view({samples_, horizon_, width_}).add_(input_bias_[s]);
  torch::Tensor h = tokens_;
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    if (l == 0) {
      at::mm_out(qkv_, x, first_qkv_weight_t_);
      qkv_.view({samples_, horizon_, 3 * width_}).add_(first_qkv_bias_[s]);
    } else {
      at::addmm_out(qkv_, layers_[l].qkv_bias, h, layers_[l].qkv_weight_t);
    }
    h = selfAttention(layers_[l], h);
    h = crossAttention(layers_[l], h, index);
    h = feedForward(layers_[l], h);
  }
  const torch::Tensor z = at::layer_norm(h, {width_}, out_norm_weight_, out_norm_bias_, out_norm_eps_);
  at::addmm_out(noise_rows_, pose_out_bias_, z, pose_out_weight_t_);
  return noise_;
}

}  // namespace s2t::dlm::model
