#include "geometry/pose.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace s2t::geometry {

double wrapAngle(double angle) {
  double a = std::remainder(angle, 2.0 * M_PI);  // in [-pi, pi]
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

bool isFinite(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

Pose2 compose(const Pose2& f, const Pose2& l) {
  const double c = std::cos(f.theta), s = std::sin(f.theta);
  return {f.x + c * l.x - s * l.y, f.y + s * l.x + c * l.y, wrapAngle(f.theta + l.theta)};
}

Pose2 relative(const Pose2& f, const Pose2& w) {
  const double c = std::cos(f.theta), s = std::sin(f.theta);
  const double dx = w.x - f.x, dy = w.y - f.y;
  return {c * dx + s * dy, -s * dx + c * dy, wrapAngle(w.theta - f.theta)};
}

Path2 compose(const Pose2& frame, const Path2& local) {
  Path2 out;
  out.reserve(local.size());
  for (const Pose2& p : local) out.push_back(compose(frame, p));
  return unwrapHeadings(out);
}

Path2 unwrapHeadings(const Path2& path) {
  Path2 out = path;
  for (std::size_t i = 1; i < out.size(); ++i)
    if (std::isfinite(out[i].theta) && std::isfinite(out[i - 1].theta))
      out[i].theta = out[i - 1].theta + wrapAngle(out[i].theta - out[i - 1].theta);
  return out;
}

Pose2 interpolate(const Pose2& a, const Pose2& b, double t) {
  const double dtheta = wrapAngle(b.theta - a.theta);
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), wrapAngle(a.theta + t * dtheta)};
}

double distance(const Pose2& a, const Pose2& b) {
  return std::hypot(b.x - a.x, b.y - a.y);
}

double angularDistance(const Pose2& a, const Pose2& b) {
  return std::abs(wrapAngle(b.theta - a.theta));
}

double pathLength(const Path2& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += distance(path[i - 1], path[i]);
  return length;
}

Path2 densify(const Path2& path, double max_step, double body_radius) {
  if (!(max_step > 0.0)) throw std::invalid_argument("densify: max_step must be positive");
  Path2 out;
  if (path.empty()) return out;
  out.push_back(path.front());
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Pose2& a = path[i - 1];
    const Pose2& b = path[i];
    const double sweep = distance(a, b) + body_radius * angularDistance(a, b);
    const int steps = std::max(1, static_cast<int>(std::ceil(sweep / max_step)));
    for (int k = 1; k < steps; ++k) out.push_back(interpolate(a, b, static_cast<double>(k) / steps));
    out.push_back(b);
  }
  return out;
}

Pose2 parsePose(const std::string& text) {
  std::string s = text;
  std::replace(s.begin(), s.end(), ',', ' ');
  std::istringstream in(s);
  Pose2 p;
  std::string rest;
  if (!(in >> p.x >> p.y >> p.theta) || (in >> rest) || !isFinite(p))
    throw std::invalid_argument("'" + text + "' is not a pose: expected x,y,theta (m, m, rad)");
  return p;
}

}  // namespace s2t::geometry
