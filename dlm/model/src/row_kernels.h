#pragma once
// The few kernels the noise predictor's inference loop is made of, on row-major float matrices
// in caller-owned memory (private to dlm/model).
//
// Why not LibTorch's: at the loop's sizes (16 x 22 = 352 rows of 64 features) a LibTorch call
// costs more in dispatch, allocation and per-item BLAS calls than its arithmetic (docs/BENCHMARKS.md,
// "The fast inference path"). Here a product is one OpenBLAS sgemm call (OpenBLAS picks its kernel
// for the CPU at run time), and the row-wise operations are loops over memory the caller owns, with
// exp and erf from glibc's vector math library (libmvec: AVX2 where the CPU has it, SSE2 elsewhere,
// chosen at run time). Nothing is allocated.
//
// Units: none (plain arithmetic). Thread safety: functions of their arguments only; OpenBLAS is
// called single-threaded when configureThreads() (dlm/model/threads.h) has run.
// Determinism: the same inputs give the same outputs.

#include <cstdint>

namespace s2t::dlm::model::kernels {

/// A row-major matrix in memory someone else owns: `rows` x `cols`, row r at data + r * stride.
struct RowMatrix {
  float* data = nullptr;
  std::int64_t rows = 0, cols = 0, stride = 0;
};
struct ConstRowMatrix {
  const float* data = nullptr;
  std::int64_t rows = 0, cols = 0, stride = 0;
  ConstRowMatrix() = default;
  ConstRowMatrix(const float* d, std::int64_t r, std::int64_t c, std::int64_t s)
      : data(d), rows(r), cols(c), stride(s) {}
  ConstRowMatrix(const RowMatrix& m) : data(m.data), rows(m.rows), cols(m.cols), stride(m.stride) {}  // NOLINT
};

/// Which of libmvec's vector functions exp and erf go to: 8 lanes (AVX2 + FMA) or 4 (SSE2, every
/// x86-64). The default is the best the CPU has; tests ask for both.
enum class VectorIsa { kSse2, kAvx2 };
VectorIsa bestVectorIsa();

/// c = alpha * a * b^T + beta * c, where b is given as stored (c.cols x a.cols), as a Linear
/// layer's weight (out, in) is. Shapes are the caller's promise (checked in debug builds).
void multiplyTransposed(ConstRowMatrix a, ConstRowMatrix b, RowMatrix c, float alpha = 1.0f, float beta = 0.0f);

/// c = alpha * a * b + beta * c, b (a.cols x c.cols).
void multiply(ConstRowMatrix a, ConstRowMatrix b, RowMatrix c, float alpha = 1.0f, float beta = 0.0f);

/// Every row of m set to `row` (m.cols values): a bias before a product with beta = 1.
void fillRows(RowMatrix m, const float* row);

/// c = a * w^T + bias on every row: a linear layer, w (c.cols x a.cols) as LibTorch keeps its
/// weight, bias c.cols values.
void linear(ConstRowMatrix a, ConstRowMatrix w, const float* bias, RowMatrix c);

/// Each run of `group` consecutive values of every row replaced by its softmax.
void softmaxGroups(RowMatrix m, std::int64_t group, VectorIsa isa = bestVectorIsa());

/// GELU, exact (erf) form, in place over n values.
void gelu(float* values, std::int64_t n, VectorIsa isa = bestVectorIsa());

/// out = LayerNorm(y + residual) over each row (biased variance, as LibTorch), weight and bias of
/// y.cols values; `out` may be `residual` itself.
void addLayerNorm(ConstRowMatrix y, ConstRowMatrix residual, const float* weight, const float* bias, double eps,
                  RowMatrix out);

/// out = LayerNorm(x) over each row.
void layerNorm(ConstRowMatrix x, const float* weight, const float* bias, double eps, RowMatrix out);

}  // namespace s2t::dlm::model::kernels
