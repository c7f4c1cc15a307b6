#include "guidance/collision_monitor.h"

#include <algorithm>
#include <cmath>

namespace s2t::guidance {

CollisionMonitor::CollisionMonitor(CollisionMonitorOptions options, RobotLimits limits)
    : options_(options), limits_(limits) {}

double CollisionMonitor::brakingTime(double speed, double turn_rate) const {
  return std::max(std::abs(speed) / std::max(1e-6, limits_.max_acceleration),
                  std::abs(turn_rate) / std::max(1e-6, limits_.max_turn_acceleration));
}

VelocityCommand CollisionMonitor::brakingCommand(double speed, double turn_rate, double dt) const {
  const double t = brakingTime(speed, turn_rate);
  const double left = t > dt ? 1.0 - dt / t : 0.0;
  return {speed * left, turn_rate * left};
}

UnicycleRobot CollisionMonitor::stepped(const geometry::Pose2& body, double speed, double turn_rate,
                                        const VelocityCommand& command, double dt) const {
  UnicycleRobot base(body, limits_, ActuationNoise{}, 0, speed, turn_rate);
  base.step(command.v, command.omega, dt);
  return base;
}

double CollisionMonitor::predictedClearance(const constraints::FootprintClearance& known, const geometry::Pose2& body,
                                            double speed, double turn_rate, const VelocityCommand& command,
                                            double dt) const {
  return known.clearance(stepped(body, speed, turn_rate, command, dt).pose());
}

bool CollisionMonitor::mustStop(const constraints::FootprintClearance& known, const geometry::Pose2& body, double speed,
                                double turn_rate, const VelocityCommand& command, double dt, double planned_clearance,
                                double approach_rate) const {
  if (!options_.enabled) return false;
  const double now = known.clearance(body);
  const double floor =
      std::max(options_.least_clearance, std::min(options_.stop_clearance, planned_clearance - options_.below_plan));
  // What a predicted pose must keep: the floor, or what the robot has now when that is less (it
  // may keep its distance; the 1 mm, so that the field's interpolation along an obstacle does
  // not stop it, allows at most 2 cm/s of creep at 20 Hz).
  const double least = std::min(floor, now - 1e-3);
  // The drift seen so far goes on for the whole prediction (it is correlated over a second).
  const double drift = std::max(approach_rate, 0.0);
  double ahead = 0;  // s predicted so far
  const auto unsafe = [&](const geometry::Pose2& p) { return known.clearance(p) - drift * ahead < least; };
  // The base itself, without noise, predicts the motion: the command for one step, then braking.
  UnicycleRobot base = stepped(body, speed, turn_rate, command, dt);
  ahead = dt;
  if (unsafe(base.pose())) return true;
  // Then braking along the arc it is on (both velocities scaled down together, at the limits): a
  // base following a curve around an obstacle keeps to the curve as it stops, not to its tangent.
  // (Steering on along the tracker's arc instead was measured worse: 2 collisions in 60 obstacle
  // sessions against 1.)
  const double step = std::max(1e-3, options_.prediction_step_s);
  const int steps = static_cast<int>(std::ceil(brakingTime(base.speed(), base.turnRate()) / step)) + 1;
  for (int i = 0; i < steps; ++i) {
    const VelocityCommand b = brakingCommand(base.speed(), base.turnRate(), step);
    base.step(b.v, b.omega, step);
    ahead += step;
    if (unsafe(base.pose())) return true;
  }
  return false;
}

}  // namespace s2t::guidance
