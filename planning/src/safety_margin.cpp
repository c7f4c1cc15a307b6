#include "planning/safety_margin.h"

#include <algorithm>
#include <cmath>

namespace s2t::planning {

std::vector<double> requiredClearance(const geometry::Path2& path, double body_radius, double safety_margin,
                                      double floor, double start_clearance, double goal_clearance) {
  std::vector<double> s(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i)
    s[i] =
        s[i - 1] + geometry::distance(path[i - 1], path[i]) + body_radius * std::abs(path[i].theta - path[i - 1].theta);
  const double total = s.empty() ? 0.0 : s.back();
  const double wanted = std::max(safety_margin, floor);
  std::vector<double> required(path.size());
  for (std::size_t i = 0; i < path.size(); ++i)
    required[i] = std::min({wanted, start_clearance + s[i], goal_clearance + (total - s[i])});
  return required;
}

double marginFloor(const PlannerOptions& options, const World& world) {
  return std::max(options.projection.margin, world.resolution());
}

std::vector<double> marginLevels(double safety_margin, double floor) {
  if (!(safety_margin > floor)) return {floor};
  if (0.75 * safety_margin <= floor) return {safety_margin, floor};
  return {safety_margin, std::sqrt(safety_margin * floor), floor};
}

MarginCheck checkMargin(const World& world, const geometry::Path2& path, double step, double safety_margin,
                        double floor) {
  MarginCheck check;
  if (path.empty()) return check;
  const double radius = world.robot().boundingRadius();
  const geometry::Path2 dense = geometry::densify(path, step, radius);
  std::vector<double> clearance(dense.size());
  for (std::size_t i = 0; i < dense.size(); ++i) clearance[i] = world.clearance()->clearance(dense[i]);
  const std::vector<double> required =
      requiredClearance(dense, radius, safety_margin, floor, clearance.front(), clearance.back());
  for (std::size_t i = 0; i < dense.size(); ++i) {
    check.min_clearance = std::min(check.min_clearance, clearance[i]);
    if (clearance[i] < required[i] - kMarginTolerance) check.met = false;
  }
  return check;
}

}  // namespace s2t::planning
