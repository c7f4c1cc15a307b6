#pragma once
// Following a planned SE(2) path with a unicycle: the path timed under speed
// and acceleration limits, then tracked with Kanayama's law (Kanayama,
// Kimura, Miyazaki, Noguchi, "A stable tracking control method for an
// autonomous mobile robot", ICRA 1990).
//
// Contract: the path (world frame, continuous headings, >= 1 pose) is first
// made drivable by a unicycle: where it translates, the heading is the
// direction of travel (reversed where the displacement points behind the
// path's heading: driven in reverse), so a holonomic plan's sideways steps
// become turns; corners sharper than 0.2 rad and the path's final heading are
// turned in place. That path (path()) is timed segment by segment: each segment's speed is at most `speed` and at most
// `turn_rate` times its length per radian turned (so turns in place take
// |dtheta| / turn_rate), speeds change no faster than `acceleration`, and the
// robot stops where the path changes between forward and reverse and at the
// end. command() then gives, for the estimated pose at time t, the reference
// velocities plus Kanayama's feedback on the error e = (e_x, e_y, e_theta) in
// the robot frame:
//   v     = v_r cos(e_theta) + k_x e_x
//   omega = omega_r + v_r k_y e_y + (|v_r| k_theta + k_omega) sin(e_theta)
// The |v_r| (Kanayama writes v_r) keeps the heading loop stable in reverse,
// and k_omega corrects the heading where v_r is zero (turns in place, the
// end). After the reference ends the robot settles on the last pose until it
// is within the tolerances or `settle_s` has passed.
//
// Units: metres, radians, seconds. Pure: const methods, thread-safe.

#include <cstddef>
#include <vector>

#include "geometry/pose.h"

namespace s2t::guidance {

/// Kanayama's gains, and the heading gain where the reference does not move.
struct TrackerGains {
  double k_x = 2.0;      ///< 1/s, along-track
  double k_y = 12.0;     ///< 1/m^2, cross-track (2.8 rad/s at 0.8 m/s)
  double k_theta = 5.0;  ///< 1/m, heading while moving (damping 0.72)
  double k_omega = 2.0;  ///< 1/s, heading always
};

struct TrackerOptions {
  double speed = 0.8;         ///< m/s, cruising speed of the reference
  double turn_rate = 1.0;     ///< rad/s, turning speed of the reference
  double acceleration = 0.6;  ///< m/s^2, of the reference (below the base's, so it can follow)
  TrackerGains gains;
  double settle_s = 3.0;             ///< s allowed after the reference ends
  double goal_tolerance = 0.03;      ///< m
  double heading_tolerance = 0.035;  ///< rad (2 deg)
};

/// Velocities for the base, m/s and rad/s.
struct VelocityCommand {
  double v = 0, omega = 0;
};

class PathTracker {
 public:
  PathTracker(geometry::Path2 path, TrackerOptions options = {});

  /// The command for the estimated pose at time t (s since the path started).
  VelocityCommand command(const geometry::Pose2& estimate, double t) const;
  /// Where the reference is at time t (the last pose after duration()).
  geometry::Pose2 reference(double t) const;
  /// The index of the path pose the reference last passed at time t.
  std::size_t progress(double t) const;
  /// True once the reference has ended and the robot is within the tolerances (along its heading
  /// and in heading: a unicycle cannot step sideways), or settle_s is over.
  bool done(const geometry::Pose2& estimate, double t) const;

  double duration() const { return times_.back(); }      ///< s, the reference's length in time
  const geometry::Path2& path() const { return path_; }  ///< the drivable path it follows

 private:
  geometry::Path2 path_;
  TrackerOptions options_;
  std::vector<double> times_;   ///< per pose, s
  std::vector<int> direction_;  ///< per segment: +1 forward, -1 reverse
};

}  // namespace s2t::guidance
