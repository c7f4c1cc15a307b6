#pragma once
// The human-driver demonstrator: the trajectory a person with a joystick
// drives for a directive.
//
// Contract: input a Directive (dlm/directive.h), a DriverStyle (dlm/driver.h)
// and a seed for this one demonstration's subjective noise. Output H poses in
// the robot frame at the pose the command was given (x forward, y left, m;
// theta rad), sampled at t = dt, 2 dt, ..., H dt: the first pose is the first
// step *after* the origin, which is implicit (it is always (0,0,0) and the
// model need not predict it). Theta is continuous along a trajectory (not
// wrapped), so a turn around may end at +-pi. A motion that ends early is padded
// with its final pose. The same inputs give the same poses on every platform.
// Noise: the driver aims at a subjective target, the COMMANDS.md pose with a
// zero-mean multiplicative error (along-track distance, cross-track, angle) of
// the style's spread, clipped symmetrically at 3 sigma; the mean over many
// drivers is the convention. Pure functions, thread-safe.

#include <cstdint>

#include "dlm/synthetic/directive.h"
#include "dlm/synthetic/driver.h"
#include "geometry/pose.h"

namespace s2t::dlm::synthetic {

/// Sampling of a demonstration. dt = 1 s and H = 22 cover 22 s: the slowest
/// driver's longest motion up to kTimeScaleDistance fits (dataset.h bounds it).
struct DemoConfig {
  int horizon = 22;        ///< H, poses per trajectory
  double time_step = 1.0;  ///< dt, seconds between poses
};

/// Travel (m, the translations of a directive summed) sampled at the base time step. A longer motion is sampled at a
/// time step longer in proportion, so that H poses cover a 12 m walk as they cover a 6 m one:
/// the model's trajectory is relative to the spoken magnitude in time as in space, and the
/// pose index, not the clock, is what it predicts (nothing downstream reads the time step).
inline constexpr double kTimeScaleDistance = 6.0;

/// `base` with its time step stretched for `directive`: base.time_step * max(1, travel /
/// kTimeScaleDistance). Turns and short motions keep the base time step.
DemoConfig demoConfigFor(const Directive& directive, const DemoConfig& base);

/// One demonstration.
struct Demonstration {
  geometry::Path2 poses;  ///< exactly H poses, t = dt .. H dt
  int moving_poses = 0;   ///< poses up to and including the first at which the motion has ended (<= H)
  double duration = 0;    ///< seconds the driver took, reaction delays included
  bool finished = true;   ///< false when the motion did not end within H dt (then the poses are cut)
};

/// The trajectory `driver` drives for `directive`, with this demonstration's
/// noise drawn from `seed`. Throws std::invalid_argument for H < 1 or dt <= 0.
Demonstration demonstrate(const Directive& directive, const DriverStyle& driver, std::uint64_t seed,
                          const DemoConfig& config = {});

/// The same motion without noise but with every distance and angle scaled by
/// `overshoot` (e.g. 1.15, the 3-sigma subjective overshoot): its duration in
/// seconds. Used to bound what the dataset asks of the slowest driver.
double worstCaseDuration(const Directive& directive, const DriverStyle& driver, double overshoot);

}  // namespace s2t::dlm::synthetic
