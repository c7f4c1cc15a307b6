#include "guidance/localization.h"

#include <algorithm>
#include <cmath>

namespace s2t::guidance {
namespace {

double markov(double x, double sigma, double a, core::SplitMix64& r) {
  return sigma > 0 ? a * x + sigma * std::sqrt(1 - a * a) * r.normal() : 0.0;
}

}  // namespace

Localization::Localization(LocalizationNoise noise, std::uint64_t seed) : noise_(noise), rng_(seed) {
  ex_ = noise_.position_m * rng_.normal();
  ey_ = noise_.position_m * rng_.normal();
  et_ = noise_.heading_deg * geometry::kPi / 180.0 * rng_.normal();
}

geometry::Pose2 Localization::estimate(const geometry::Pose2& truth, double dt) {
  const double a = std::exp(-std::max(dt, 0.0) / std::max(noise_.correlation_s, 1e-3));
  ex_ = markov(ex_, noise_.position_m, a, rng_);
  ey_ = markov(ey_, noise_.position_m, a, rng_);
  et_ = markov(et_, noise_.heading_deg * geometry::kPi / 180.0, a, rng_);
  return current(truth);
}

geometry::Pose2 Localization::current(const geometry::Pose2& truth) const {
  return {truth.x + ex_, truth.y + ey_, truth.theta + et_};
}

}  // namespace s2t::guidance
