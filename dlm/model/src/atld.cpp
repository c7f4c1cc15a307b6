#include "dlm/model/atld.h"

#include <algorithm>
#include <cmath>

namespace s2t::dlm::model {

namespace {

double displacement(const geometry::Pose2& a, const geometry::Pose2& b) {
  return std::sqrt(std::pow(b.x - a.x, 2) + std::pow(b.y - a.y, 2) + std::pow(b.theta - a.theta, 2));
}

/// True when the poses from index h (0-based) on have settled. A tail
/// shorter than the window cannot show convergence, so it never does.
bool settledFrom(const geometry::Path2& p, int h, const AtldOptions& o) {
  const int n = static_cast<int>(p.size());
  if (n - h < o.window) return false;
  for (int i = h + 1; i < n; ++i)
    if (displacement(p[std::max(h, i - o.window)], p[i]) >= o.epsilon) return false;
  return true;
}

}  // namespace

int atldLength(const geometry::Path2& trajectory, const AtldOptions& options) {
  const int n = static_cast<int>(trajectory.size());
  for (int h = 0; h < n; ++h)
    if (settledFrom(trajectory, h, options)) return h + 1;
  return n;
}

geometry::Path2 atldCut(const geometry::Path2& trajectory, const AtldOptions& options) {
  const int h = atldLength(trajectory, options);
  geometry::Path2 out(trajectory.begin(), trajectory.begin() + h);
  if (h == 0) return out;
  geometry::Pose2 mean{0, 0, 0};
  const int tail = static_cast<int>(trajectory.size()) - (h - 1);
  for (int i = h - 1; i < static_cast<int>(trajectory.size()); ++i) {
    mean.x += trajectory[i].x / tail;
    mean.y += trajectory[i].y / tail;
    mean.theta += trajectory[i].theta / tail;  // headings are continuous along a trajectory
  }
  out.back() = mean;
  return out;
}

}  // namespace s2t::dlm::model
