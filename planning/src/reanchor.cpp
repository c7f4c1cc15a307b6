#include "planning/reanchor.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace s2t::planning {
namespace {

double combined(const geometry::Pose2& a, const geometry::Pose2& b, double radius) {
  return geometry::distance(a, b) + radius * std::abs(b.theta - a.theta);
}

// path[from..] moved to begin at `robot`, the shift fading over blend_m; robot frame, origin implicit.
geometry::Path2 restFrom(const geometry::Path2& path, std::size_t from, const geometry::Pose2& robot,
                         const ReanchorOptions& o) {
  const geometry::Pose2& at = path[from];
  const double dx = robot.x - at.x, dy = robot.y - at.y, dth = geometry::wrapAngle(robot.theta - at.theta);
  std::vector<double> s{0.0};
  for (std::size_t i = from + 1; i < path.size(); ++i)
    s.push_back(s.back() + combined(path[i - 1], path[i], o.body_radius));
  const double fade = std::min(o.blend_m, s.back());
  // The shifted headings continue the robot's own (continuous) heading, not path's branch.
  const double branch = robot.theta - (at.theta + dth);
  geometry::Path2 local;
  for (std::size_t i = from + 1; i < path.size(); ++i) {
    const double u = fade > 1e-9 ? std::min(s[i - from] / fade, 1.0) : 1.0;
    const double w = 1.0 - u * u * (3 - 2 * u);
    const geometry::Pose2 p{path[i].x + w * dx, path[i].y + w * dy, path[i].theta + w * dth};
    geometry::Pose2 q = geometry::relative(robot, p);
    q.theta = p.theta + branch - robot.theta;
    local.push_back(q);
  }
  return local;
}

}  // namespace

std::size_t nearestPose(const geometry::Path2& path, const geometry::Pose2& robot, std::size_t from,
                        double body_radius) {
  std::size_t best = std::min(from, path.empty() ? 0 : path.size() - 1);
  double best_cost = std::numeric_limits<double>::infinity();
  for (std::size_t i = best; i < path.size(); ++i) {
    const double cost =
        geometry::distance(path[i], robot) + body_radius * std::abs(geometry::wrapAngle(path[i].theta - robot.theta));
    if (cost < best_cost) best_cost = cost, best = i;
  }
  return best;
}

RobotFramePrior reanchorPrior(const PlanResult& plan, const geometry::Pose2& robot, std::size_t& progress,
                              const ReanchorOptions& o) {
  RobotFramePrior out;
  out.standardized = plan.standardized;
  out.ignored_words = plan.ignored_words;
  out.mapped_words = plan.mapped_words;
  for (const PlanPart& part : plan.parts)
    out.parts.push_back({part.standardized, geometry::relative(robot, part.goal)});
  if (plan.prior.empty()) return out;
  progress = nearestPose(plan.prior, robot, progress, o.body_radius);
  out.consensus = restFrom(plan.prior, progress, robot, o);
  if (out.consensus.empty()) return out;
  if (plan.path.size() >= 2) out.seed = restFrom(plan.path, nearestPose(plan.path, robot, 0, o.body_radius), robot, o);
  for (const geometry::Path2& sample : plan.samples) {
    if (sample.empty()) continue;
    geometry::Path2 rest = restFrom(sample, nearestPose(sample, robot, 0, o.body_radius), robot, o);
    if (!rest.empty()) out.samples.push_back(std::move(rest));
  }
  return out;
}

}  // namespace s2t::planning
