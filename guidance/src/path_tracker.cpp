#include "guidance/path_tracker.h"

#include <algorithm>
#include <cmath>

namespace s2t::guidance {
namespace {

// +1 when the segment a -> b runs the way a faces (or does not translate), -1 when it runs behind.
int directionOf(const geometry::Pose2& a, const geometry::Pose2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  if (std::hypot(dx, dy) < 1e-6) return 1;
  const double mid = 0.5 * (a.theta + b.theta);
  return dx * std::cos(mid) + dy * std::sin(mid) < 0 ? -1 : 1;
}

constexpr double kTranslating = 1e-3;  // m: a shorter segment is a turn in place
constexpr double kCornerTurn = 0.2;    // rad: a heading change the base makes in place, not while driving

// The path a unicycle can drive: where a segment translates, the heading is its direction of
// travel (reversed when it runs behind the path's heading), so a holonomic path's sideways
// steps become turns; a corner sharper than kCornerTurn, and the path's own final heading,
// are turned in place.
geometry::Path2 unicyclePath(const geometry::Path2& path) {
  geometry::Path2 out{path.front()};
  const auto add = [&out](double x, double y, double heading) {
    const double h = out.back().theta + geometry::wrapAngle(heading - out.back().theta);
    if (std::abs(h - out.back().theta) > kCornerTurn) out.push_back({out.back().x, out.back().y, h});
    out.push_back({x, y, h});
  };
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const geometry::Pose2 &a = path[i], &b = path[i + 1];
    if (geometry::distance(a, b) < kTranslating) {
      out.push_back({b.x, b.y, out.back().theta + (b.theta - a.theta)});
      continue;
    }
    const double travel = std::atan2(b.y - a.y, b.x - a.x);
    add(b.x, b.y, directionOf(a, b) < 0 ? travel + geometry::kPi : travel);
  }
  const double end = out.back().theta + geometry::wrapAngle(path.back().theta - out.back().theta);
  if (std::abs(end - out.back().theta) > 1e-6) out.push_back({out.back().x, out.back().y, end});
  return out;
}

}  // namespace

PathTracker::PathTracker(geometry::Path2 path, TrackerOptions options) : options_(options) {
  if (path.empty()) path.push_back({});
  path_ = unicyclePath(path);
  const std::size_t n = path_.size();
  std::vector<double> length(n, 0.0), limit(n, 0.0);  // per segment i -> i+1 (last unused)
  direction_.assign(n, 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    length[i] = geometry::distance(path_[i], path_[i + 1]);
    direction_[i] = directionOf(path_[i], path_[i + 1]);
    const double turn = std::abs(path_[i + 1].theta - path_[i].theta);
    limit[i] = options_.speed;
    if (turn > 1e-9) limit[i] = std::min(limit[i], options_.turn_rate * length[i] / turn);
  }
  // Node speeds: the slower neighbouring segment, zero at the ends and where the direction flips,
  // then the acceleration limit forwards and backwards along the arc length.
  std::vector<double> v(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i)
    v[i] = direction_[i - 1] == direction_[i] ? std::min(limit[i - 1], limit[i]) : 0.0;
  const double a = std::max(options_.acceleration, 1e-3);
  for (std::size_t i = 1; i < n; ++i) v[i] = std::min(v[i], std::sqrt(v[i - 1] * v[i - 1] + 2 * a * length[i - 1]));
  for (std::size_t i = n - 1; i-- > 0;) v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + 2 * a * length[i]));
  times_.assign(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double mean = 0.5 * (v[i] + v[i + 1]);
    double dt = mean > 1e-6 ? length[i] / mean : (length[i] > 1e-9 ? std::sqrt(2 * length[i] / a) : 0.0);
    dt = std::max(dt, std::abs(path_[i + 1].theta - path_[i].theta) / options_.turn_rate);
    times_[i + 1] = times_[i] + dt;
  }
}

std::size_t PathTracker::progress(double t) const {
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  return it == times_.begin() ? 0 : std::size_t(it - times_.begin()) - 1;
}

geometry::Pose2 PathTracker::reference(double t) const {
  const std::size_t i = progress(t);
  if (i + 1 >= path_.size()) return path_.back();
  const double span = times_[i + 1] - times_[i];
  const double f = span > 0 ? (t - times_[i]) / span : 1.0;
  const geometry::Pose2& a = path_[i];
  const geometry::Pose2& b = path_[i + 1];
  return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.theta + f * (b.theta - a.theta)};
}

VelocityCommand PathTracker::command(const geometry::Pose2& p, double t) const {
  const std::size_t i = progress(t);
  double vr = 0, wr = 0;
  if (i + 1 < path_.size()) {
    const double span = times_[i + 1] - times_[i];
    if (span > 0) {
      vr = direction_[i] * geometry::distance(path_[i], path_[i + 1]) / span;
      wr = (path_[i + 1].theta - path_[i].theta) / span;
    }
  }
  const geometry::Pose2 r = reference(t);
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  const double ex = c * (r.x - p.x) + s * (r.y - p.y), ey = -s * (r.x - p.x) + c * (r.y - p.y);
  const double et = geometry::wrapAngle(r.theta - p.theta);
  const TrackerGains& g = options_.gains;
  return {vr * std::cos(et) + g.k_x * ex, wr + vr * g.k_y * ey + (std::abs(vr) * g.k_theta + g.k_omega) * std::sin(et)};
}

bool PathTracker::done(const geometry::Pose2& p, double t) const {
  if (t < duration()) return false;
  if (t >= duration() + options_.settle_s) return true;
  // Along the heading and in heading only: a unicycle cannot step sideways onto the end.
  const geometry::Pose2& end = path_.back();
  const double along = std::cos(p.theta) * (end.x - p.x) + std::sin(p.theta) * (end.y - p.y);
  return std::abs(along) <= options_.goal_tolerance &&
         std::abs(geometry::wrapAngle(end.theta - p.theta)) <= options_.heading_tolerance;
}

}  // namespace s2t::guidance
