#pragma once
// The robot's last line of defence, in the manner of Nav2's collision monitor:
// before each control step it asks whether the base, after obeying the next
// command for one step and then braking as hard as its limits allow, would
// come nearer an obstacle than `stop_clearance`, braking along the arc it
// is on. If so the robot brakes for this step instead (brakingCommand()).
// Near an obstacle the robot so drives no faster than it can stop in the room
// it has, and where any move brings it nearer, it stands. The plan keeps a
// safety margin; this keeps the body off the obstacles when noise, a late
// obstacle or a re-plan from a bad spot eat that margin.
//
// Contract: mustStop() predicts, without noise, the unicycle's motion from
// the pose estimate: one step of `dt` at the command (clipped to the limits
// and reached no faster than the accelerations allow from the current
// velocities), then braking to a stand at the acceleration limits with both
// velocities scaled down together (along the arc the base is on). It is true
// when a predicted pose has a footprint clearance (the distance field's circle
// cover on the map the robot knows) below the floor and below the clearance
// the robot has now (a robot already close may move away, or along, but not
// nearer). The floor is
// `stop_clearance`, or `below_plan` under the plan's own clearance where the
// robot is when that is less, but never under `least_clearance`: a plan that
// itself passes nearer (a turn in place beside a wall, a goal moved out of an
// obstacle) is followed, and the monitor catches the robot straying nearer
// than its plan. The monitor sees what the map holds: an obstacle not yet
// sensed does not stop it. Every predicted clearance t seconds ahead is taken
// `approach_rate` * t smaller: the drift the base has shown (approach_observer.h),
// which the noise-free prediction cannot see.
//
// The pose is where the body stands relative to the map as the robot's range
// sensor sees it: a collision monitor works in the body frame, from the scan,
// as Nav2's does, so the pose estimate's error does not enter it (the robot's
// plans and its tracker use the estimate).
//
// Units: metres, radians, seconds. Pure: const, thread-safe; deterministic.

#include "constraints/footprint_clearance.h"
#include "geometry/pose.h"
#include "guidance/path_tracker.h"
#include "guidance/unicycle_robot.h"

namespace s2t::guidance {

struct CollisionMonitorOptions {
  bool enabled = true;
  /// m: the least predicted clearance of the footprint's circle cover, above the pose estimate's
  /// error (2 cm, 1 sigma, by default) so that the true body keeps off what the estimate keeps off.
  double stop_clearance = 0.05;
  double below_plan = 0.03;       ///< m under the plan's clearance that the floor may go (see above)
  double least_clearance = 0.03;  ///< m: the floor never goes under this

  double prediction_step_s = 0.05;  ///< s between the predicted poses checked
};

class CollisionMonitor {
 public:
  CollisionMonitor(CollisionMonitorOptions options, RobotLimits limits);

  /// True when `command`, held for `dt` from `body` at the current velocities (m/s, rad/s)
  /// and followed by braking to a stand, brings the body under the floor (see above);
  /// `planned_clearance`: the plan's clearance at its pose nearest the robot (m);
  /// `approach_rate`: the drift toward obstacles seen so far (m/s, >= 0).
  bool mustStop(const constraints::FootprintClearance& known, const geometry::Pose2& body, double speed,
                double turn_rate, const VelocityCommand& command, double dt, double planned_clearance,
                double approach_rate = 0.0) const;

  /// The footprint clearance (m) after `command` held for `dt` from `body` at the current
  /// velocities, without noise: what the observer compares the measured clearance with.
  double predictedClearance(const constraints::FootprintClearance& known, const geometry::Pose2& body, double speed,
                            double turn_rate, const VelocityCommand& command, double dt) const;

  /// The command that brakes the base, moving at (speed, turn_rate), for one step of `dt` along
  /// the arc it is on: both scaled down together, at the acceleration limits (a stand once stopped).
  VelocityCommand brakingCommand(double speed, double turn_rate, double dt) const;

  const CollisionMonitorOptions& options() const { return options_; }

 private:
  double brakingTime(double speed, double turn_rate) const;  ///< s to a stand at the limits
  /// The noise-free base after `command` held for `dt` from `body` at the current velocities.
  UnicycleRobot stepped(const geometry::Pose2& body, double speed, double turn_rate, const VelocityCommand& command,
                        double dt) const;

  CollisionMonitorOptions options_;
  RobotLimits limits_;
};

}  // namespace s2t::guidance
