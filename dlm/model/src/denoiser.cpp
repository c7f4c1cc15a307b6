#include "dlm/model/denoiser.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "dlm/model/src/row_kernels.h"

namespace s2t::dlm::model {

namespace nn = torch::nn;
using kernels::ConstRowMatrix;
using kernels::RowMatrix;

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

torch::Tensor weight(const torch::Tensor& t) {
  return t.detach().contiguous();
}

/// A contiguous tensor as a kernel operand of `cols` columns, from element `offset` on.
RowMatrix operand(torch::Tensor& t, std::int64_t cols, std::int64_t offset = 0) {
  return {t.data_ptr<float>() + offset, (t.numel() - offset) / cols, cols, cols};
}
ConstRowMatrix operand(const torch::Tensor& t, std::int64_t cols, std::int64_t offset = 0) {
  return {t.data_ptr<float>() + offset, (t.numel() - offset) / cols, cols, cols};
}

/// Each of m's samples (runs of `horizon` rows) set to `per_sample` (horizon x m.cols values).
void fillSamples(RowMatrix m, const float* per_sample, std::int64_t horizon) {
  for (std::int64_t r = 0; r < m.rows; r += horizon)
    std::memcpy(m.data + r * m.stride, per_sample, sizeof(float) * horizon * m.cols);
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
    layer.qkv_weight = qkv_weight;
    layer.qkv_bias = qkv_bias;
    layer.self_out_weight = weight(source.self_attn->out_proj->weight);
    layer.self_out_bias = weight(source.self_attn->out_proj->bias);
    prepareCrossAttention(*source.multihead_attn, real, step_embeddings, layer);
    layer.ff1_weight = weight(source.linear1->weight);
    layer.ff1_bias = weight(source.linear1->bias);
    layer.ff2_weight = weight(source.linear2->weight);
    layer.ff2_bias = weight(source.linear2->bias);
    const nn::LayerNorm* norms[3] = {&source.norm1, &source.norm2, &source.norm3};
    for (int n = 0; n < 3; ++n) {
      layer.norm_weight[n] = weight((*norms[n])->weight);
      layer.norm_bias[n] = weight((*norms[n])->bias);
      layer.norm_eps[n] = (*norms[n])->options.eps();
    }
    layers_.push_back(std::move(layer));
  }
  prepareInput(network, step_embeddings);
  out_norm_weight_ = weight(network.out_norm_->weight);
  out_norm_bias_ = weight(network.out_norm_->bias);
  out_norm_eps_ = network.out_norm_->options.eps();
  pose_out_weight_ = weight(network.pose_out_->weight);
  pose_out_bias_ = weight(network.pose_out_->bias);

  allocateBuffers();
}

Denoiser::Denoiser(const Denoiser& prepared, std::int64_t samples) : Denoiser(prepared) {
  if (samples < 1) throw std::invalid_argument("Denoiser: at least one sample");
  samples_ = samples;
  allocateBuffers();
}

void Denoiser::allocateBuffers() {
  const std::int64_t rows = samples_ * horizon_, d = width_;
  tokens_ = torch::empty({rows, d});
  qkv_ = torch::empty({rows, 3 * d});
  scores_ = torch::empty({samples_ * heads_ * horizon_, horizon_});
  merged_ = torch::empty({rows, d});
  y_ = torch::empty({rows, d});
  cross_ = torch::empty({rows, heads_ * keys_});
  hidden_ = torch::empty({rows, layers_.empty() ? 1 : layers_.front().ff1_bias.size(0)});
  noise_ = torch::empty({samples_, horizon_, kPoseFeatures});
}

void Denoiser::prepareInput(DlmNetworkImpl& network, const torch::Tensor& step_embeddings) {
  // tokens = pose_in(x) + positions + step = x W_in^T + (b_in + positions + step), per step (S, H, d).
  input_weight_ = weight(network.pose_in_->weight);
  const torch::Tensor positions = network.pose_in_->bias + network.pose_positions_[0];  // (H, d)
  input_bias_ = weight(positions.unsqueeze(0) + step_embeddings.unsqueeze(1));
  if (layers_.empty()) return;
  // The first layer's qkv = tokens W^T + b = x (W W_in)^T + (input_bias W^T + b), and input_bias
  // W^T is the positions' part (H, 3d) plus each step's (S, 3d): two small products, not S * H rows.
  const Layer& first = layers_.front();
  first_qkv_weight_ = weight(first.qkv_weight.mm(input_weight_));
  const torch::Tensor by_position = at::addmm(first.qkv_bias, positions, first.qkv_weight.t());
  const torch::Tensor by_step = step_embeddings.mm(first.qkv_weight.t());
  first_qkv_bias_ = weight(by_position.unsqueeze(0) + by_step.unsqueeze(1));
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
  // scores[h n + j] = scale q_h . k_hj with q = t Wq^T + bq: t (scale k_hj Wq_h)^T + scale bq_h . k_hj.
  const double scale = 1.0 / std::sqrt(static_cast<double>(hd));
  const torch::Tensor wq = w.narrow(0, 0, d).view({heads_, hd, d}), bq = b.narrow(0, 0, d).view({heads_, hd, 1});
  layer.score_weight = weight(perStep(at::bmm(keys, wq).mul_(scale), S).view({S, heads_ * n, d}));
  layer.score_bias = weight(perStep(at::bmm(keys, bq).mul_(scale), S).view({S, heads_ * n}));
  // out_proj(concat_h p_h v_h) = sum_h p_h (v_h Wo_h^T) + bo: one (rows, heads n) x (heads n, d) product.
  const torch::Tensor wo_by_head = attention.out_proj->weight.t().view({heads_, hd, d});
  layer.value_out = weight(perStep(at::bmm(values, wo_by_head), S).view({S, heads_ * n, d}));
  layer.cross_out_bias = weight(attention.out_proj->bias);
}

void Denoiser::projectQkv(const Layer& layer, std::size_t l, const float* x, std::int64_t s) {
  const std::int64_t rows = samples_ * horizon_, d3 = 3 * width_;
  const RowMatrix qkv = operand(qkv_, d3);
  if (l == 0) {
    fillSamples(qkv, first_qkv_bias_.data_ptr<float>() + s * horizon_ * d3, horizon_);
    kernels::multiplyTransposed({x, rows, kPoseFeatures, kPoseFeatures}, operand(first_qkv_weight_, kPoseFeatures), qkv,
                                1.0f, 1.0f);
  } else {
    kernels::linear(operand(tokens_, width_), operand(layer.qkv_weight, width_), layer.qkv_bias.data_ptr<float>(), qkv);
  }
}

void Denoiser::selfAttention(const Layer& layer) {
  const std::int64_t H = horizon_, d = width_, hd = width_ / heads_, d3 = 3 * width_;
  // Per sample and head, scores = q k^T (the scale is in q) on the head's own hd columns of qkv.
  const float* qkv = qkv_.data_ptr<float>();
  float* scores = scores_.data_ptr<float>();
  for (std::int64_t k = 0; k < samples_; ++k)
    for (std::int64_t h = 0; h < heads_; ++h) {
      const float* q = qkv + k * H * d3 + h * hd;
      kernels::multiplyTransposed({q, H, hd, d3}, {q + d, H, hd, d3}, {scores + (k * heads_ + h) * H * H, H, H, H});
    }
  kernels::softmaxGroups(operand(scores_, H), H);
  float* merged = merged_.data_ptr<float>();
  for (std::int64_t k = 0; k < samples_; ++k)
    for (std::int64_t h = 0; h < heads_; ++h)
      kernels::multiply({scores + (k * heads_ + h) * H * H, H, H, H}, {qkv + k * H * d3 + 2 * d + h * hd, H, hd, d3},
                        {merged + k * H * d + h * hd, H, hd, d});
  const RowMatrix y = operand(y_, d), tokens = operand(tokens_, d);
  kernels::linear(operand(merged_, d), operand(layer.self_out_weight, d), layer.self_out_bias.data_ptr<float>(), y);
  kernels::addLayerNorm(y, tokens, layer.norm_weight[0].data_ptr<float>(), layer.norm_bias[0].data_ptr<float>(),
                        layer.norm_eps[0], tokens);
}

void Denoiser::crossAttention(const Layer& layer, std::int64_t s) {
  const std::int64_t d = width_, scored = heads_ * keys_;
  const RowMatrix cross = operand(cross_, scored), y = operand(y_, d), tokens = operand(tokens_, d);
  kernels::linear(tokens, operand(layer.score_weight, d, s * scored * d),
                  layer.score_bias.data_ptr<float>() + s * scored, cross);
  kernels::softmaxGroups(cross, keys_);  // each head's n keys
  kernels::fillRows(y, layer.cross_out_bias.data_ptr<float>());
  kernels::multiply(cross, {layer.value_out.data_ptr<float>() + s * scored * d, scored, d, d}, y, 1.0f, 1.0f);
  kernels::addLayerNorm(y, tokens, layer.norm_weight[1].data_ptr<float>(), layer.norm_bias[1].data_ptr<float>(),
                        layer.norm_eps[1], tokens);
}

void Denoiser::feedForward(const Layer& layer) {
  const std::int64_t d = width_, f = layer.ff1_bias.size(0);
  const RowMatrix hidden = operand(hidden_, f), y = operand(y_, d), tokens = operand(tokens_, d);
  kernels::linear(tokens, operand(layer.ff1_weight, d), layer.ff1_bias.data_ptr<float>(), hidden);
  kernels::gelu(hidden.data, hidden_.numel());
  kernels::linear(hidden, operand(layer.ff2_weight, f), layer.ff2_bias.data_ptr<float>(), y);
  kernels::addLayerNorm(y, tokens, layer.norm_weight[2].data_ptr<float>(), layer.norm_bias[2].data_ptr<float>(),
                        layer.norm_eps[2], tokens);
}

const torch::Tensor& Denoiser::predictNoise(const torch::Tensor& noisy, std::size_t index) {
  const auto s = static_cast<std::int64_t>(index);
  if (s >= input_bias_.size(0)) throw std::out_of_range("Denoiser: no such step");
  if (noisy.sizes() != noise_.sizes() || !noisy.is_contiguous() || noisy.scalar_type() != torch::kFloat)
    throw std::invalid_argument("Denoiser: noisy poses (K, H, 4), contiguous floats");
  const std::int64_t rows = samples_ * horizon_, d = width_;
  const float* x = noisy.data_ptr<float>();
  const RowMatrix tokens = operand(tokens_, d);
  fillSamples(tokens, input_bias_.data_ptr<float>() + s * horizon_ * d, horizon_);
  kernels::multiplyTransposed({x, rows, kPoseFeatures, kPoseFeatures}, operand(input_weight_, kPoseFeatures), tokens,
                              1.0f, 1.0f);
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    projectQkv(layers_[l], l, x, s);
    selfAttention(layers_[l]);
    crossAttention(layers_[l], s);
    feedForward(layers_[l]);
  }
  const RowMatrix z = operand(y_, d), noise = operand(noise_, kPoseFeatures);
  kernels::layerNorm(tokens, out_norm_weight_.data_ptr<float>(), out_norm_bias_.data_ptr<float>(), out_norm_eps_, z);
  kernels::linear(z, operand(pose_out_weight_, d), pose_out_bias_.data_ptr<float>(), noise);
  return noise_;
}

}  // namespace s2t::dlm::model
