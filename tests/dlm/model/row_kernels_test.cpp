// The inference loop's kernels (dlm/model/src/row_kernels.h) against plain double-precision
// arithmetic, on both of libmvec's vector widths (the 4-lane one is what a CPU without AVX2 runs),
// with lengths that leave a scalar tail, and the products against Eigen's.
#include "dlm/model/src/row_kernels.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

namespace s2t::dlm::model::kernels {
namespace {

std::vector<float> wave(std::size_t n, double amplitude) {
  std::vector<float> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<float>(amplitude * std::sin(0.37 * i + 0.1));
  return v;
}

std::vector<VectorIsa> isas() {
  std::vector<VectorIsa> out = {VectorIsa::kSse2};
  if (bestVectorIsa() == VectorIsa::kAvx2) out.push_back(VectorIsa::kAvx2);
  return out;
}

TEST(RowKernels, GeluIsTheErfForm) {
  for (VectorIsa isa : isas()) {
    std::vector<float> v = wave(45, 4.0);  // 5 lanes of 8 and a tail of 5
    const std::vector<float> in = v;
    gelu(v.data(), static_cast<std::int64_t>(v.size()), isa);
    for (std::size_t i = 0; i < v.size(); ++i)
      EXPECT_NEAR(v[i], 0.5 * in[i] * (1 + std::erf(in[i] / std::sqrt(2.0))), 2e-6) << i;
  }
}

TEST(RowKernels, SoftmaxOfEachGroupMatchesItsDefinition) {
  for (VectorIsa isa : isas()) {
    const std::int64_t rows = 3, cols = 3 * 7;       // groups of 7: every width leaves a tail
    std::vector<float> v = wave(rows * cols, 30.0);  // large scores: the maximum is subtracted first
    const std::vector<float> in = v;
    softmaxGroups({v.data(), rows, cols, cols}, 7, isa);
    for (std::int64_t g = 0; g < rows * cols; g += 7) {
      double top = in[g], total = 0;
      for (int i = 0; i < 7; ++i) top = std::max(top, static_cast<double>(in[g + i]));
      for (int i = 0; i < 7; ++i) total += std::exp(in[g + i] - top);
      for (int i = 0; i < 7; ++i) EXPECT_NEAR(v[g + i], std::exp(in[g + i] - top) / total, 1e-6);
    }
  }
}

TEST(RowKernels, AddLayerNormMatchesItsDefinition) {
  const std::int64_t rows = 2, cols = 13;
  std::vector<float> y = wave(rows * cols, 2.0), residual = wave(rows * cols + 5, 1.0), out(rows * cols);
  const std::vector<float> weight = wave(cols, 1.5), bias = wave(cols, 0.5);
  addLayerNorm({y.data(), rows, cols, cols}, {residual.data() + 5, rows, cols, cols}, weight.data(), bias.data(), 1e-5,
               {out.data(), rows, cols, cols});
  for (std::int64_t r = 0; r < rows; ++r) {
    double mean = 0, variance = 0;
    for (std::int64_t i = 0; i < cols; ++i) mean += y[r * cols + i] + residual[5 + r * cols + i];
    mean /= cols;
    for (std::int64_t i = 0; i < cols; ++i)
      variance += std::pow(y[r * cols + i] + residual[5 + r * cols + i] - mean, 2);
    variance /= cols;
    for (std::int64_t i = 0; i < cols; ++i) {
      const double z = (y[r * cols + i] + residual[5 + r * cols + i] - mean) / std::sqrt(variance + 1e-5);
      EXPECT_NEAR(out[r * cols + i], z * weight[i] + bias[i], 1e-5);
    }
  }
}

TEST(RowKernels, ProductsOnStridedBlocksMatchEigen) {
  using Rows = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Rows a = Rows::Random(5, 9), b = Rows::Random(4, 6), bt = Rows::Random(6, 3);  // blocks of them below
  Rows c = Rows::Constant(5, 7, 1.0f);
  // c[:, 1:5] = 2 * a[:, 2:8] * b[:, 0:6]^T + c[:, 1:5]: a strided block times a transposed one.
  multiplyTransposed({a.data() + 2, 5, 6, 9}, {b.data(), 4, 6, 6}, {c.data() + 1, 5, 4, 7}, 2.0f, 1.0f);
  const Rows expected = 2.0f * a.middleCols(2, 6) * b.transpose() + Rows::Constant(5, 4, 1.0f);
  EXPECT_LT((c.middleCols(1, 4) - expected).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_EQ(c(0, 0), 1.0f);  // outside the block: untouched
  Rows d(5, 3);
  multiply({a.data() + 3, 5, 6, 9}, {bt.data(), 6, 3, 3}, {d.data(), 5, 3, 3});
  EXPECT_LT((d - a.middleCols(3, 6) * bt).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(RowKernels, LinearIsTheProductWithTheTransposedWeightPlusTheBias) {
  using Rows = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Rows a = Rows::Random(5, 6), w = Rows::Random(4, 6);
  const Eigen::RowVectorXf bias = Eigen::RowVectorXf::Random(4);
  Rows c = Rows::Constant(5, 4, 7.0f);  // overwritten, not added to
  linear({a.data(), 5, 6, 6}, {w.data(), 4, 6, 6}, bias.data(), {c.data(), 5, 4, 4});
  const Rows expected = (a * w.transpose()).rowwise() + bias;
  EXPECT_LT((c - expected).cwiseAbs().maxCoeff(), 1e-5);
}

}  // namespace
}  // namespace s2t::dlm::model::kernels
