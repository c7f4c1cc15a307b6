#include "dlm/training/motion_measures.h"

#include <algorithm>
#include <cmath>

#include "core/random.h"
#include "dlm/synthetic/demonstrator.h"
#include "dlm/synthetic/driver.h"

namespace s2t::dlm::training {
namespace {

constexpr double kStyleTravel = 0.3;    // m
constexpr double kStyleTurn = 0.6;      // rad
constexpr double kArcRemaining = 0.35;  // rad still to turn at a tenth of the travel

geometry::Path2 withOrigin(const geometry::Path2& p) {
  geometry::Path2 out{geometry::Pose2{}};
  out.insert(out.end(), p.begin(), p.end());
  return out;
}

/// Cumulative progress along `p` (same size), each step counting sqrt(dx^2 + dy^2 + (w dtheta)^2).
std::vector<double> progressOf(const geometry::Path2& p, double w) {
  std::vector<double> c(p.size(), 0.0);
  for (std::size_t i = 1; i < p.size(); ++i)
    c[i] = c[i - 1] + std::sqrt(std::pow(p[i].x - p[i - 1].x, 2) + std::pow(p[i].y - p[i - 1].y, 2) +
                                std::pow(w * (p[i].theta - p[i - 1].theta), 2));
  return c;
}

/// The pose at progress `at` of `p` (cumulative `c`), interpolated linearly.
geometry::Pose2 poseAt(const geometry::Path2& p, const std::vector<double>& c, double at) {
  if (at <= c.front()) return p.front();
  if (at >= c.back()) return p.back();
  const std::size_t j = std::size_t(std::upper_bound(c.begin(), c.end(), at) - c.begin());
  const double span = c[j] - c[j - 1], f = span > 0 ? (at - c[j - 1]) / span : 1.0;
  return {p[j - 1].x + f * (p[j].x - p[j - 1].x), p[j - 1].y + f * (p[j].y - p[j - 1].y),
          p[j - 1].theta + f * (p[j].theta - p[j - 1].theta)};
}

geometry::Path2 resampled(const geometry::Path2& path, int points, double w) {
  const geometry::Path2 p = withOrigin(path);
  const std::vector<double> c = progressOf(p, w);
  geometry::Path2 out;
  for (int j = 0; j < points; ++j) out.push_back(poseAt(p, c, c.back() * j / std::max(1, points - 1)));
  return out;
}

}  // namespace

double shapeDistance(const geometry::Path2& a, const geometry::Path2& b, const ShapeOptions& o) {
  const int n = std::max(2, o.points);
  const geometry::Path2 ra = resampled(a, n, o.heading_weight), rb = resampled(b, n, o.heading_weight);
  const double ex = rb.back().x - ra.back().x, ey = rb.back().y - ra.back().y;
  double sum = 0;
  for (int j = 0; j < n; ++j) {
    const double f = double(j) / (n - 1);
    sum += std::hypot(ra[j].x + f * ex - rb[j].x, ra[j].y + f * ey - rb[j].y);
  }
  return sum / n;
}

DrivingStyle drivingStyle(const geometry::Path2& path) {
  const geometry::Path2 p = withOrigin(path);
  const std::vector<double> travel = progressOf(p, 0.0);  // positions only
  const double turn = p.back().theta - p.front().theta;
  if (travel.back() < kStyleTravel || std::abs(turn) < kStyleTurn) return DrivingStyle::kUndefined;
  const geometry::Pose2 early = poseAt(p, travel, 0.1 * travel.back());
  return std::abs(p.back().theta - early.theta) > kArcRemaining ? DrivingStyle::kArcing : DrivingStyle::kTurnThenGo;
}

bool styleDirective(const synthetic::Directive& d) {
  if (d.steps.size() != 1 || !synthetic::isTranslation(d.steps[0].action)) return false;
  return std::abs(synthetic::finalPose(d.steps[0]).theta) >= kStyleTurn && d.steps[0].distance >= kStyleTravel;
}

std::vector<geometry::Path2> heldOutDemonstrations(const synthetic::Directive& directive, int horizon, double time_step,
                                                   std::uint64_t seed) {
  synthetic::DemoConfig base;
  base.horizon = horizon;
  base.time_step = time_step;
  const synthetic::DemoConfig config = synthetic::demoConfigFor(directive, base);
  core::SplitMix64 seeds(seed ^ 0x4E1D0u);
  std::vector<geometry::Path2> out;
  for (const synthetic::DriverStyle& driver : synthetic::testDrivers())
    out.push_back(synthetic::demonstrate(directive, driver, seeds.next(), config).poses);
  return out;
}

}  // namespace s2t::dlm::training
