#pragma once
// What the robot believes its pose is: the true pose plus a localisation
// error, as a real estimator (odometry fused with a map, a motion-capture
// system) gives it. The error is a first-order Gauss-Markov process per axis
// (x, y in m, heading in rad) with a correlation time of two seconds and the
// stationary deviations of the options: slowly wandering, not white, because
// a real estimate is smooth and wrong by about the same amount for a while.
//
// Units: metres, degrees in the option that says so, seconds. Determinism:
// the same seed and the same sequence of calls give the same estimates.
// Thread-safety: one per thread.

#include <cstdint>

#include "core/random.h"
#include "geometry/pose.h"

namespace s2t::guidance {

/// How wrong the estimate is (1 sigma; 0: the robot knows its pose).
struct LocalizationNoise {
  double position_m = 0.0;   ///< per axis
  double heading_deg = 0.0;  ///< heading
  double correlation_s = 2.0;
};

class Localization {
 public:
  Localization(LocalizationNoise noise, std::uint64_t seed);

  /// Advances the error by dt seconds and returns the estimate of `truth`.
  geometry::Pose2 estimate(const geometry::Pose2& truth, double dt);
  /// The estimate of `truth` with the error as it is now (no time passes).
  geometry::Pose2 current(const geometry::Pose2& truth) const;

 private:
  LocalizationNoise noise_;
  core::SplitMix64 rng_;
  double ex_ = 0, ey_ = 0, et_ = 0;
};

}  // namespace s2t::guidance
