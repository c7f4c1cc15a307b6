#pragma once
// The robot as a real base moves: a unicycle (differential-drive) model
// stepped at a fixed rate, with the velocity and acceleration limits of a
// Go2-sized robot and actuation noise.
//
// Contract: step() takes a commanded (v, omega), clips it to the limits,
// moves the actual velocities toward it no faster than the acceleration
// limits allow, adds the actuation disturbance and integrates the true pose
// over dt (exact arc integration). The disturbance is what makes a real base
// drift from where its wheels or legs were told to go: a velocity error
// (m/s along and across the heading, rad/s in heading) that is a first-order
// Gauss-Markov process with a correlation time of one second, applied only
// while the robot moves. Its standard deviation is the option's value, so
// open loop the robot drifts about `actuation_m` metres and `heading_deg`
// degrees per second of driving; a tracking controller closes that loop.
//
// Units and frames: world frame, metres, radians, seconds (degrees only in
// the option names that say so). Determinism: the same seed and the same
// commands give the same poses. Thread-safety: one robot per thread.

#include <cstdint>

#include "core/random.h"
#include "geometry/pose.h"

namespace s2t::guidance {

/// What the base can do: a Go2-sized quadruped driven as a unicycle.
struct RobotLimits {
  double max_speed = 1.0;              ///< m/s forward
  double max_reverse_speed = 0.5;      ///< m/s backward
  double max_turn_rate = 1.5;          ///< rad/s
  double max_acceleration = 1.0;       ///< m/s^2, speeding up and braking
  double max_turn_acceleration = 3.0;  ///< rad/s^2
};

/// How far the base strays from its commands (1 sigma; 0: exact).
struct ActuationNoise {
  double actuation_m = 0.0;  ///< m per second of driving (velocity error, along and across)
  double heading_deg = 0.0;  ///< deg per second of driving (turn-rate error)
  double correlation_s = 1.0;
};

/// The true state of the simulated base.
class UnicycleRobot {
 public:
  /// A base at `start`, moving at `speed` (m/s) and `turn_rate` (rad/s): a robot starts at a stand;
  /// a prediction (collision_monitor.h) starts from the velocities the base has now.
  UnicycleRobot(const geometry::Pose2& start, RobotLimits limits, ActuationNoise noise, std::uint64_t seed,
                double speed = 0.0, double turn_rate = 0.0);

  /// Applies the command (v m/s, omega rad/s) for dt seconds (see the contract above).
  void step(double v, double omega, double dt);

  const geometry::Pose2& pose() const { return pose_; }  ///< true pose, heading continuous
  double speed() const { return v_; }                    ///< actual forward speed, m/s
  double turnRate() const { return omega_; }             ///< actual turn rate, rad/s
  const RobotLimits& limits() const { return limits_; }

 private:
  geometry::Pose2 pose_;
  RobotLimits limits_;
  ActuationNoise noise_;
  core::SplitMix64 rng_;
  double v_ = 0, omega_ = 0;
  double along_ = 0, across_ = 0, turn_ = 0;  ///< the velocity disturbance now
};

}  // namespace s2t::guidance
