#include "dlm/model/src/row_kernels.h"

#include <cblas.h>
#include <immintrin.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>

namespace s2t::dlm::model::kernels {

namespace {

int asInt(std::int64_t v) {
  return static_cast<int>(v);
}

// Reductions in eight lanes, so that the compiler may vectorize them (it keeps a single float sum
// in order). Inline: in the cloned functions below they are compiled for each target.
inline float sum(const float* p, std::int64_t n) {
  float lanes[8] = {};
  std::int64_t i = 0;
  for (; i + 8 <= n; i += 8)
    for (int j = 0; j < 8; ++j) lanes[j] += p[i + j];
  float total = ((lanes[0] + lanes[1]) + (lanes[2] + lanes[3])) + ((lanes[4] + lanes[5]) + (lanes[6] + lanes[7]));
  for (; i < n; ++i) total += p[i];
  return total;
}

inline float sumOfSquares(const float* p, std::int64_t n) {
  float lanes[8] = {};
  std::int64_t i = 0;
  for (; i + 8 <= n; i += 8)
    for (int j = 0; j < 8; ++j) lanes[j] += p[i + j] * p[i + j];
  float total = ((lanes[0] + lanes[1]) + (lanes[2] + lanes[3])) + ((lanes[4] + lanes[5]) + (lanes[6] + lanes[7]));
  for (; i < n; ++i) total += p[i] * p[i];
  return total;
}

inline float maximum(const float* p, std::int64_t n) {
  float lanes[8];
  std::fill(lanes, lanes + 8, p[0]);
  std::int64_t i = 0;
  for (; i + 8 <= n; i += 8)
    for (int j = 0; j < 8; ++j) lanes[j] = lanes[j] < p[i + j] ? p[i + j] : lanes[j];
  float top = *std::max_element(lanes, lanes + 8);
  for (; i < n; ++i) top = std::max(top, p[i]);
  return top;
}

// The row loops, compiled twice, for AVX2 and for the x86-64 baseline; the loader picks one
// (GCC's and clang's function multiversioning, an ifunc).
#define S2T_ROW_LOOP_CLONES __attribute__((target_clones("avx2", "default")))

/// Each run of `group` of the n values less its maximum.
S2T_ROW_LOOP_CLONES void subtractGroupMaxima(float* v, std::int64_t n, std::int64_t group) {
  for (std::int64_t g = 0; g < n; g += group) {
    float* p = v + g;
    const float top = maximum(p, group);
    for (std::int64_t i = 0; i < group; ++i) p[i] -= top;
  }
}

/// Each run of `group` of the n values over its sum.
S2T_ROW_LOOP_CLONES void divideByGroupSums(float* v, std::int64_t n, std::int64_t group) {
  for (std::int64_t g = 0; g < n; g += group) {
    float* p = v + g;
    const float inverse = 1.0f / sum(p, group);
    for (std::int64_t i = 0; i < group; ++i) p[i] *= inverse;
  }
}

/// out = LayerNorm(x (+ residual, when given)) row by row (biased variance, as LibTorch); out may be x.
S2T_ROW_LOOP_CLONES void normalizeRows(ConstRowMatrix x, const ConstRowMatrix* residual, const float* weight,
                                       const float* bias, double eps, RowMatrix out) {
  const std::int64_t n = x.cols;
  const float inverse_n = 1.0f / static_cast<float>(n);
  for (std::int64_t r = 0; r < x.rows; ++r) {
    const float* in = x.data + r * x.stride;
    float* o = out.data + r * out.stride;
    if (residual) {
      const float* add = residual->data + r * residual->stride;
      for (std::int64_t i = 0; i < n; ++i) o[i] = in[i] + add[i];
      in = o;
    }
    const float mean = sum(in, n) * inverse_n;
    for (std::int64_t i = 0; i < n; ++i) o[i] = in[i] - mean;
    const float scale = 1.0f / std::sqrt(sumOfSquares(o, n) * inverse_n + static_cast<float>(eps));
    for (std::int64_t i = 0; i < n; ++i) o[i] = o[i] * scale * weight[i] + bias[i];
  }
}

// exp and erf from glibc's vector math library (libmvec, GLIBC 2.22 / 2.35), 8 lanes where the CPU
// has AVX2 and FMA, 4 (SSE2) elsewhere: what -ffast-math loops would call, without -ffast-math.
// The tails go to the scalar functions.
extern "C" {
__m128 _ZGVbN4v_expf(__m128);
__m128 _ZGVbN4v_erff(__m128);
__attribute__((target("avx2,fma"))) __m256 _ZGVdN8v_expf(__m256);
__attribute__((target("avx2,fma"))) __m256 _ZGVdN8v_erff(__m256);
}

__attribute__((target("avx2,fma"))) void expAvx2(float* v, std::int64_t n) {
  std::int64_t i = 0;
  for (; i + 8 <= n; i += 8) _mm256_storeu_ps(v + i, _ZGVdN8v_expf(_mm256_loadu_ps(v + i)));
  for (; i < n; ++i) v[i] = std::exp(v[i]);
}

void expSse(float* v, std::int64_t n) {
  std::int64_t i = 0;
  for (; i + 4 <= n; i += 4) _mm_storeu_ps(v + i, _ZGVbN4v_expf(_mm_loadu_ps(v + i)));
  for (; i < n; ++i) v[i] = std::exp(v[i]);
}

void vectorExp(float* v, std::int64_t n, VectorIsa isa) {
  isa == VectorIsa::kAvx2 ? expAvx2(v, n) : expSse(v, n);
}

float geluOf(float x) {
  return 0.5f * x * (1.0f + std::erf(x * static_cast<float>(M_SQRT1_2)));
}

__attribute__((target("avx2,fma"))) void geluAvx2(float* v, std::int64_t n) {
  const __m256 half = _mm256_set1_ps(0.5f), root = _mm256_set1_ps(static_cast<float>(M_SQRT1_2));
  std::int64_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 x = _mm256_loadu_ps(v + i), hx = _mm256_mul_ps(half, x);
    _mm256_storeu_ps(v + i, _mm256_fmadd_ps(hx, _ZGVdN8v_erff(_mm256_mul_ps(x, root)), hx));
  }
  for (; i < n; ++i) v[i] = geluOf(v[i]);
}

void geluSse(float* v, std::int64_t n) {
  const __m128 half = _mm_set1_ps(0.5f), root = _mm_set1_ps(static_cast<float>(M_SQRT1_2));
  std::int64_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const __m128 x = _mm_loadu_ps(v + i), hx = _mm_mul_ps(half, x);
    _mm_storeu_ps(v + i, _mm_add_ps(_mm_mul_ps(hx, _ZGVbN4v_erff(_mm_mul_ps(x, root))), hx));
  }
  for (; i < n; ++i) v[i] = geluOf(v[i]);
}

void vectorGelu(float* v, std::int64_t n, VectorIsa isa) {
  isa == VectorIsa::kAvx2 ? geluAvx2(v, n) : geluSse(v, n);
}

}  // namespace

VectorIsa bestVectorIsa() {
  static const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return avx2 ? VectorIsa::kAvx2 : VectorIsa::kSse2;
}

void multiplyTransposed(ConstRowMatrix a, ConstRowMatrix b, RowMatrix c, float alpha, float beta) {
  assert(a.rows == c.rows && b.rows == c.cols && a.cols == b.cols);
  cblas_sgemm(CblasRowMajor, CblasNoTrans, CblasTrans, asInt(c.rows), asInt(c.cols), asInt(a.cols), alpha, a.data,
              asInt(a.stride), b.data, asInt(b.stride), beta, c.data, asInt(c.stride));
}

void multiply(ConstRowMatrix a, ConstRowMatrix b, RowMatrix c, float alpha, float beta) {
  assert(a.rows == c.rows && b.cols == c.cols && a.cols == b.rows);
  cblas_sgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, asInt(c.rows), asInt(c.cols), asInt(a.cols), alpha, a.data,
              asInt(a.stride), b.data, asInt(b.stride), beta, c.data, asInt(c.stride));
}

void fillRows(RowMatrix m, const float* row) {
  for (std::int64_t r = 0; r < m.rows; ++r) std::memcpy(m.data + r * m.stride, row, sizeof(float) * m.cols);
}

void linear(ConstRowMatrix a, ConstRowMatrix w, const float* bias, RowMatrix c) {
  fillRows(c, bias);
  multiplyTransposed(a, w, c, 1.0f, 1.0f);
}

void softmaxGroups(RowMatrix m, std::int64_t group, VectorIsa isa) {
  assert(group > 0 && m.cols % group == 0);
  // A contiguous matrix in one pass each: libmvec's lanes then leave no tail inside it.
  const std::int64_t runs = m.stride == m.cols ? 1 : m.rows, length = m.stride == m.cols ? m.rows * m.cols : m.cols;
  for (std::int64_t r = 0; r < runs; ++r) {
    float* v = m.data + r * m.stride;
    subtractGroupMaxima(v, length, group);
    vectorExp(v, length, isa);
    divideByGroupSums(v, length, group);
  }
}

void gelu(float* values, std::int64_t n, VectorIsa isa) {
  vectorGelu(values, n, isa);
}

void addLayerNorm(ConstRowMatrix y, ConstRowMatrix residual, const float* weight, const float* bias, double eps,
                  RowMatrix out) {
  normalizeRows(y, &residual, weight, bias, eps, out);
}

void layerNorm(ConstRowMatrix x, const float* weight, const float* bias, double eps, RowMatrix out) {
  normalizeRows(x, nullptr, weight, bias, eps, out);
}

}  // namespace s2t::dlm::model::kernels
