#pragma once
// The project's portable random numbers. std::*_distribution differ between
// standard libraries, which would break "same seed, same bytes" of datasets
// and corruptions; every draw in dlm/ goes through this instead.
//
// SplitMix64 (Steele, Lea, Flood 2014): a tiny, fast, fully specified 64-bit
// generator. Plain value type; one per thread.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace s2t::core {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

  /// Next 64 random bits.
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform double in [0, 1), 53 bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform double in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// True with probability p.
  bool chance(double p) { return uniform() < p; }
  /// Uniform integer in [0, n); n must be > 0 (bias below 2^-32 for the small n used here).
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }
  /// A uniformly chosen element of a non-empty vector.
  template <class T>
  const T& pick(const std::vector<T>& v) {
    return v[below(v.size())];
  }
  /// The whole state: SplitMix64(state()) continues this stream exactly.
  std::uint64_t state() const { return state_; }
  /// Standard normal draw (Box-Muller, one value per two uniforms).
  double normal() {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

 private:
  std::uint64_t state_;
};

/// A seed for draw `index` of a stream derived from `seed`: distinct streams (each module picks
/// its own odd constant) keep, say, a session's noise apart from its trial's layout even where
/// their seeds and indices coincide.
inline std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t index, std::uint64_t stream) {
  return SplitMix64(seed * 0x9E3779B97F4A7C15ull ^ (index + stream)).next();
}

}  // namespace s2t::core
