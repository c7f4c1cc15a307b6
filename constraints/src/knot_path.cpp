#include "constraints/knot_path.h"

#include <cmath>
#include <stdexcept>

namespace s2t::constraints {

KnotPath::KnotPath(const geometry::Path2& reference, double spacing, double body_radius) {
  const std::size_t n = reference.size();
  if (n < 2) throw std::invalid_argument("knot path: fewer than 2 poses");
  std::vector<double> s(n, 0.0);
  for (std::size_t i = 1; i < n; ++i)
    s[i] = s[i - 1] + geometry::distance(reference[i - 1], reference[i]) +
           body_radius * std::abs(reference[i].theta - reference[i - 1].theta);
  const bool every_pose = !(spacing > 0) || !std::isfinite(spacing);
  knot_index_.push_back(0);
  for (std::size_t i = 1; i + 1 < n; ++i)
    if (every_pose || s[i] - s[knot_index_.back()] >= spacing - 1e-9) knot_index_.push_back(i);
  // A last span much shorter than the others would be a knot pinned beside the fixed goal.
  if (!every_pose && knot_index_.size() > 1 && s[n - 1] - s[knot_index_.back()] < 0.5 * spacing) knot_index_.pop_back();
  knot_index_.push_back(n - 1);

  segment_.assign(n, 0);
  weight_.assign(n, 0.0);
  for (std::size_t j = 0; j + 1 < knot_index_.size(); ++j) {
    const std::size_t a = knot_index_[j], b = knot_index_[j + 1];
    const double span = s[b] - s[a];
    for (std::size_t i = a; i < b; ++i) {
      segment_[i] = j;
      // Equal index steps where the reference does not move (a duplicate pose).
      weight_[i] = span > 0 ? (s[i] - s[a]) / span : double(i - a) / double(b - a);
    }
  }
  segment_[n - 1] = knot_index_.size() - 2;
  weight_[n - 1] = 1.0;
}

geometry::Path2 KnotPath::expand(const geometry::Path2& knots) const {
  geometry::Path2 out(poses());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const geometry::Pose2 &a = knots[segment_[i]], &b = knots[segment_[i] + 1];
    const double t = weight_[i];
    out[i] = {(1 - t) * a.x + t * b.x, (1 - t) * a.y + t * b.y, (1 - t) * a.theta + t * b.theta};
  }
  return out;
}

geometry::Path2 KnotPath::knotsOf(const geometry::Path2& dense) const {
  geometry::Path2 out;
  out.reserve(knots());
  for (std::size_t i : knot_index_) out.push_back(dense[i]);
  return out;
}

}  // namespace s2t::constraints
