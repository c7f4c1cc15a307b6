#pragma once
// How fast a moving base has been coming nearer the obstacles than its own
// commands explain: after each control step, the clearance the collision
// monitor predicted for that step (the command, no noise) against the
// clearance then measured, low-passed. A real base drifts (wheel slip, a
// legged gait: unicycle_robot.h's disturbance, a velocity error correlated
// over a second), and a monitor that predicts only the commanded motion lets
// the drift carry the body in a few millimetres a step: each prediction starts
// where the last step's drift left it, and finds the command itself harmless.
// The monitor (collision_monitor.h) takes the rate and subtracts rate * t from
// every clearance it predicts t seconds ahead.
//
// Contract: update() takes one step's predicted and measured footprint
// clearance (m) and its length dt (s); the innovation (predicted - measured)
// / dt, in m/s, is low-passed with `time_constant_s` while the base moves.
// While it stands there is nothing to measure (a standing base does not slip),
// and the rate decays as the drift's own correlation does
// (`drift_correlation_s`): a base that stopped for its drift and starts again
// within a second meets the same drift.
// approachRate() is that filter's value where positive (drift toward an
// obstacle) and 0 where the drift has been carrying the body away.
//
// Units: metres, seconds, m/s. Deterministic; one per robot, not thread-safe.

namespace s2t::guidance {

class ApproachObserver {
 public:
  /// `time_constant_s`: the low-pass's time constant (s), a few control steps and under the
  /// drift's own correlation time, so that it follows a drift that turns within a second;
  /// `drift_correlation_s`: how long the drift keeps its value (ActuationNoise::correlation_s).
  explicit ApproachObserver(double time_constant_s = 0.5, double drift_correlation_s = 1.0);

  /// One control step of `dt` s: the clearance predicted for its end and the one measured there
  /// (m); `moving`: whether the base moved during it.
  void update(double predicted_m, double measured_m, double dt, bool moving);

  /// m/s, >= 0: how fast motion the commands do not explain has been bringing the body nearer.
  double approachRate() const { return rate_ > 0 ? rate_ : 0.0; }

  /// Forgets the drift seen so far (a fresh start).
  void reset() { rate_ = 0.0; }

 private:
  double time_constant_s_;
  double drift_correlation_s_;
  double rate_ = 0.0;  ///< m/s, signed: positive when the body came nearer than predicted
};

}  // namespace s2t::guidance
