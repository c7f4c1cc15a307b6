#include "guidance/unicycle_robot.h"

#include <algorithm>
#include <cmath>

namespace s2t::guidance {
namespace {

double towards(double from, double to, double max_change) {
  return from + std::clamp(to - from, -max_change, max_change);
}

// One step of a Gauss-Markov process of stationary deviation `sigma`.
double markov(double x, double sigma, double dt, double tau, core::SplitMix64& r) {
  if (sigma <= 0) return 0.0;
  const double a = std::exp(-dt / tau);
  return a * x + sigma * std::sqrt(1 - a * a) * r.normal();
}

}  // namespace

UnicycleRobot::UnicycleRobot(const geometry::Pose2& start, RobotLimits limits, ActuationNoise noise, std::uint64_t seed,
                             double speed, double turn_rate)
    : pose_(start), limits_(limits), noise_(noise), rng_(seed), v_(speed), omega_(turn_rate) {
  // Start the disturbance in its stationary state, so the first second drifts as every other.
  along_ = noise_.actuation_m * rng_.normal();
  across_ = noise_.actuation_m * rng_.normal();
  turn_ = noise_.heading_deg * geometry::kPi / 180.0 * rng_.normal();
}

void UnicycleRobot::step(double v, double omega, double dt) {
  if (!(dt > 0)) return;
  v = std::clamp(v, -limits_.max_reverse_speed, limits_.max_speed);
  omega = std::clamp(omega, -limits_.max_turn_rate, limits_.max_turn_rate);
  v_ = towards(v_, v, limits_.max_acceleration * dt);
  omega_ = towards(omega_, omega, limits_.max_turn_acceleration * dt);
  const double tau = std::max(noise_.correlation_s, dt);
  along_ = markov(along_, noise_.actuation_m, dt, tau, rng_);
  across_ = markov(across_, noise_.actuation_m, dt, tau, rng_);
  turn_ = markov(turn_, noise_.heading_deg * geometry::kPi / 180.0, dt, tau, rng_);
  // A base standing still does not slip.
  const bool moving = std::abs(v_) > 1e-3 || std::abs(omega_) > 1e-3;
  const double va = v_ + (moving ? along_ : 0.0), vc = moving ? across_ : 0.0;
  const double w = omega_ + (moving ? turn_ : 0.0);
  // Exact integration of constant body velocities (va, vc, w) over dt.
  const double th = pose_.theta, dth = w * dt;
  double fx, fy;  // body-frame displacement
  if (std::abs(dth) < 1e-9) {
    fx = va * dt;
    fy = vc * dt;
  } else {
    const double s = std::sin(dth) / w, c = (1 - std::cos(dth)) / w;
    fx = va * s - vc * c;
    fy = va * c + vc * s;
  }
  pose_.x += fx * std::cos(th) - fy * std::sin(th);
  pose_.y += fx * std::sin(th) + fy * std::cos(th);
  pose_.theta = th + dth;
}

}  // namespace s2t::guidance
