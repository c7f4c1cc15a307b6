#pragma once
// Driver styles: how one synthetic person drives the robot with a joystick.
//
// Contract: a DriverStyle is plain data (SI units: m, s, rad). The catalog is
// fixed (it does not depend on any dataset seed), so "training driver 3" is the
// same person in every dataset: 19 training drivers and 10 test drivers that
// training never sees, all drawn from the same ranges (kinds of people, not
// kinds of noise). slowestDriver() is the corner of those ranges that takes
// longest for any motion; the dataset bounds its motions with it.
// All functions are pure and thread-safe.

#include <cstdint>
#include <string>
#include <vector>

namespace s2t::dlm::synthetic {

/// One person's driving habits and subjective sense of distance and angle.
struct DriverStyle {
  std::string name;              ///< "train-driver-03", "test-driver-07", ...
  double top_speed = 0.8;        ///< m/s, in [0.5, 1.2]
  double acceleration = 0.6;     ///< m/s^2, linear acceleration and braking
  double turn_rate = 1.0;        ///< rad/s, top angular speed
  double turn_acceleration = 2;  ///< rad/s^2
  /// A heading change up to this (rad) is taken while moving (an arc); the
  /// rest of a larger one is turned in place first. ~0.1: turn-then-go.
  double arc_threshold = 0.1;
  double reaction_delay = 0.5;  ///< s between the command and the first motion
  /// Relative standard deviation of the subjective distance (a few per cent)
  /// and of the subjective angle; zero-mean, never a bias.
  double distance_spread = 0.03;
  double angle_spread = 0.03;
};

/// Number of styles in each catalog.
constexpr int kTrainingDrivers = 19;
constexpr int kTestDrivers = 10;

/// The fixed catalogs (sizes kTrainingDrivers, kTestDrivers).
std::vector<DriverStyle> trainingDrivers();
std::vector<DriverStyle> testDrivers();

/// A fresh driver from the same ranges, for property tests ("1,000 drivers").
DriverStyle randomDriver(std::uint64_t seed);

/// The slowest corner of the ranges: lowest speeds and accelerations, longest
/// delay, always turning in place first, at the largest subjective overshoot.
DriverStyle slowestDriver();

}  // namespace s2t::dlm::synthetic
