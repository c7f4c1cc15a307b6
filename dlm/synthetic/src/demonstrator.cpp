#include "dlm/synthetic/demonstrator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "geometry/pose.h"

namespace s2t::dlm::synthetic {
namespace {

using geometry::kPi;
using geometry::Pose2;
constexpr double kClipSigmas = 3.0;  // symmetric clipping keeps the noise zero-mean
constexpr double kArcStep = 0.02;    // m between knots along a path
constexpr double kTurnStep = 0.02;   // rad between knots of an in-place turn

// xoshiro256** seeded through splitmix64: portable and fast.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) {
    for (auto& w : s_) w = splitmix(seed);
  }
  std::uint64_t next() {
    const std::uint64_t r = rotl(s_[1] * 5, 7) * 9, t = s_[1] << 17;
    s_[2] ^= s_[0], s_[3] ^= s_[1], s_[1] ^= s_[2], s_[0] ^= s_[3], s_[2] ^= t, s_[3] = rotl(s_[3], 45);
    return r;
  }
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }
  // Box-Muller; std::normal_distribution differs between standard libraries.
  double normal() {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
  }
  double clippedNormal() { return std::clamp(normal(), -kClipSigmas, kClipSigmas); }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix(std::uint64_t& s) {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::uint64_t s_[4];
};

// One step's subjective error, in units of the driver's spreads.
struct StepNoise {
  double along = 0, cross = 0, angle = 0;
};

// Time-stamped poses; theta continuous. Built in order, sampled at the end.
struct Timeline {
  std::vector<double> t{0.0};
  geometry::Path2 poses{Pose2{}};

  void wait(double seconds) {
    if (seconds <= 0) return;
    t.push_back(t.back() + seconds);
    poses.push_back(poses.back());
  }

  // Appends knots visited in order: each segment i has a progress length
  // (m or rad) and a speed limit; the motion starts and ends at rest.
  void move(const geometry::Path2& knots, const std::vector<double>& len, const std::vector<double>& vmax,
            double accel) {
    const std::size_t n = len.size();
    if (n == 0) return;
    std::vector<double> v(n + 1, 0.0);
    for (std::size_t i = 1; i < n; ++i) v[i] = std::min(vmax[i - 1], vmax[i]);
    for (std::size_t i = 0; i < n; ++i) v[i + 1] = std::min(v[i + 1], std::sqrt(v[i] * v[i] + 2 * accel * len[i]));
    for (std::size_t i = n; i-- > 0;) v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + 2 * accel * len[i]));
    for (std::size_t i = 0; i < n; ++i) {
      const double vs = v[i] + v[i + 1];
      const double dt = vs > 1e-9 ? 2 * len[i] / vs : 2 * std::sqrt(len[i] / accel);
      t.push_back(t.back() + dt);
      poses.push_back(knots[i + 1]);
    }
  }

  const Pose2& end() const { return poses.back(); }
};

// Turns in place by `angle` (rad) with the driver's trapezoidal profile.
void rotate(Timeline& tl, double angle, const DriverStyle& d) {
  const int n = std::max(1, int(std::ceil(std::abs(angle) / kTurnStep)));
  geometry::Path2 knots{tl.end()};
  for (int i = 1; i <= n; ++i) knots.push_back({tl.end().x, tl.end().y, tl.end().theta + angle * i / n});
  tl.move(knots, std::vector<double>(n, std::abs(angle) / n), std::vector<double>(n, d.turn_rate), d.turn_acceleration);
}

// Drives a cubic Hermite curve from the current pose to `goal` (same frame),
// leaving along travel direction `t0` and arriving along `t1` (world rad,
// continuous). `reverse`: the nose points against the travel.
void drive(Timeline& tl, const Pose2& goal, double t0, double t1, bool reverse, const DriverStyle& d) {
  const Pose2 a = tl.end();
  const double chord = std::hypot(goal.x - a.x, goal.y - a.y);
  if (chord < 1e-6) return;
  const int n = std::max(4, int(std::ceil(chord / kArcStep)));
  const double m0x = chord * std::cos(t0), m0y = chord * std::sin(t0);
  const double m1x = chord * std::cos(t1), m1y = chord * std::sin(t1);
  geometry::Path2 knots{a};
  std::vector<double> len, vmax;
  double travel = t0;
  for (int i = 1; i <= n; ++i) {
    const double s = double(i) / n, s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    const double dh00 = 6 * s2 - 6 * s, dh10 = 3 * s2 - 4 * s + 1, dh01 = -6 * s2 + 6 * s, dh11 = 3 * s2 - 2 * s;
    const double x = h00 * a.x + h10 * m0x + h01 * goal.x + h11 * m1x;
    const double y = h00 * a.y + h10 * m0y + h01 * goal.y + h11 * m1y;
    const double dx = dh00 * a.x + dh10 * m0x + dh01 * goal.x + dh11 * m1x;
    const double dy = dh00 * a.y + dh10 * m0y + dh01 * goal.y + dh11 * m1y;
    // The exact end tangent is t1; elsewhere unwrap the tangent onto the running heading.
    travel = i == n ? t1 : travel + geometry::wrapAngle(std::atan2(dy, dx) - travel);
    const Pose2 p{x, y, travel - (reverse ? kPi : 0.0)};
    const double ds = std::hypot(p.x - knots.back().x, p.y - knots.back().y);
    const double dth = std::abs(p.theta - knots.back().theta);
    len.push_back(ds);
    vmax.push_back(dth > 1e-9 ? std::min(d.top_speed, d.turn_rate * ds / dth) : d.top_speed);
    knots.push_back(p);
  }
  tl.move(knots, len, vmax, d.acceleration);
}

// Heading of travel toward a subjective target `p` in the step frame, taken
// on the branch nearest the nominal bearing (so "behind" stays near +pi).
double bearingNear(double px, double py, double nominal) {
  return nominal + geometry::wrapAngle(std::atan2(py, px) - nominal);
}

// One step of the directive, from the timeline's current pose.
void execute(Timeline& tl, const Step& s, const DriverStyle& d, const StepNoise& e) {
  const Pose2 start = tl.end();
  const double along = 1.0 + d.distance_spread * e.along;
  const double cross = d.angle_spread * e.cross;
  if (s.action == Action::Stop) return;
  if (s.action == Action::Turn || s.action == Action::TurnAround) {
    const double angle = s.action == Action::Turn ? s.angle : kPi;
    rotate(tl, angle * (1.0 + d.angle_spread * e.angle), d);
    return;
  }
  if (s.distance <= 0) return;
  if (s.action == Action::Backward) {
    // Reverse with a little drift; the nose keeps (almost) its heading.
    const double px = -s.distance * along, py = s.distance * cross;
    const double heading = bearingNear(-px, -py, 0.0);
    const Pose2 g = geometry::compose(start, Pose2{px, py, heading});
    drive(tl, g, start.theta + kPi, start.theta + heading + kPi, true, d);
    return;
  }
  // Subjective target: along-track scale and cross-track offset, both zero-mean.
  const double b = travelBearing(s);
  const double px = s.distance * (along * std::cos(b) - cross * std::sin(b));
  const double py = s.distance * (along * std::sin(b) + cross * std::cos(b));
  const double heading = bearingNear(px, py, b);
  // Turn in place for the part of the heading change beyond the arc threshold.
  const double excess = std::abs(heading) - d.arc_threshold;
  if (excess > 0) rotate(tl, std::copysign(excess, heading), d);
  const Pose2 g = geometry::compose(start, Pose2{px, py, heading});
  drive(tl, g, tl.end().theta, start.theta + heading, false, d);
}

Timeline build(const Directive& dir, const DriverStyle& d, const std::vector<StepNoise>& noise) {
  Timeline tl;
  bool moved = false;
  for (std::size_t i = 0; i < dir.steps.size(); ++i) {
    if (dir.steps[i].action == Action::Stop) continue;
    // The first motion waits the full reaction; later parts of a sequence were already heard.
    tl.wait(moved ? 0.5 * d.reaction_delay : d.reaction_delay);
    execute(tl, dir.steps[i], d, noise[i]);
    moved = true;
  }
  return tl;
}

Pose2 sample(const Timeline& tl, double t) {
  if (t >= tl.t.back()) return tl.poses.back();
  const auto it = std::upper_bound(tl.t.begin(), tl.t.end(), t);
  const std::size_t j = std::size_t(it - tl.t.begin());
  const double span = tl.t[j] - tl.t[j - 1];
  const double w = span > 0 ? (t - tl.t[j - 1]) / span : 1.0;
  const Pose2& a = tl.poses[j - 1];
  const Pose2& b = tl.poses[j];
  return {a.x + w * (b.x - a.x), a.y + w * (b.y - a.y), a.theta + w * (b.theta - a.theta)};
}

}  // namespace

Demonstration demonstrate(const Directive& dir, const DriverStyle& d, std::uint64_t seed, const DemoConfig& cfg) {
  if (cfg.horizon < 1) throw std::invalid_argument("dlm::synthetic::demonstrate: horizon must be >= 1");
  if (!(cfg.time_step > 0)) throw std::invalid_argument("dlm::synthetic::demonstrate: time_step must be > 0");
  Rng rng(seed);
  std::vector<StepNoise> noise(dir.steps.size());
  for (auto& e : noise) e = {rng.clippedNormal(), rng.clippedNormal(), rng.clippedNormal()};
  const Timeline tl = build(dir, d, noise);

  Demonstration out;
  out.duration = tl.t.back();
  out.finished = out.duration <= cfg.horizon * cfg.time_step + 1e-9;
  out.moving_poses = std::min(cfg.horizon, int(std::ceil(out.duration / cfg.time_step - 1e-9)));
  out.poses.reserve(std::size_t(cfg.horizon));
  for (int k = 1; k <= cfg.horizon; ++k) out.poses.push_back(sample(tl, k * cfg.time_step));
  return out;
}

DemoConfig demoConfigFor(const Directive& directive, const DemoConfig& base) {
  double travel = 0.0;
  for (const Step& s : directive.steps)
    if (isTranslation(s.action)) travel += s.distance;
  DemoConfig out = base;
  out.time_step = base.time_step * std::max(1.0, travel / kTimeScaleDistance);
  return out;
}

double worstCaseDuration(const Directive& dir, const DriverStyle& d, double overshoot) {
  DriverStyle unit = d;
  unit.distance_spread = unit.angle_spread = overshoot - 1.0;
  return build(dir, unit, std::vector<StepNoise>(dir.steps.size(), {1.0, 0.0, 1.0})).t.back();
}

}  // namespace s2t::dlm::synthetic
