#include "constraints/footprint_clearance.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace s2t::constraints {

FootprintClearance::FootprintClearance(std::shared_ptr<const maps::DistanceField> field, maps::Footprint footprint)
    : field_(std::move(field)), footprint_(std::move(footprint)) {
  if (!field_) throw std::invalid_argument("footprint clearance: no distance field");
}

double FootprintClearance::circleClearance(const geometry::Pose2& pose, std::size_t circle,
                                           Eigen::Vector3d* gradient) const {
  const maps::FootprintCircle& f = footprint_.circles()[circle];
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const Eigen::Vector2d& l = f.center;
  const Eigen::Vector2d centre(pose.x + c * l.x() - s * l.y(), pose.y + s * l.x() + c * l.y());
  Eigen::Vector2d g;
  const double value = field_->distance(centre, g) - f.radius;
  if (gradient) {
    const Eigen::Vector2d dcentre_dtheta(-s * l.x() - c * l.y(), c * l.x() - s * l.y());
    *gradient = Eigen::Vector3d(g.x(), g.y(), g.dot(dcentre_dtheta));
  }
  return value;
}

void FootprintClearance::circleClearances(const geometry::Pose2& pose, std::vector<double>& values,
                                          std::vector<Eigen::Vector3d>* gradients) const {
  const std::size_t circles = footprint_.circles().size();
  values.resize(circles);
  if (gradients) gradients->resize(circles);
  for (std::size_t i = 0; i < circles; ++i)
    values[i] = circleClearance(pose, i, gradients ? &(*gradients)[i] : nullptr);
}

double FootprintClearance::clearance(const geometry::Pose2& pose) const {
  Eigen::Vector3d unused;
  return clearance(pose, unused);
}

double FootprintClearance::clearance(const geometry::Pose2& pose, Eigen::Vector3d& gradient) const {
  std::vector<double> values;
  std::vector<Eigen::Vector3d> gradients;
  circleClearances(pose, values, &gradients);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < values.size(); ++i)
    if (values[i] < best) {
      best = values[i];
      gradient = gradients[i];
    }
  return best;
}

}  // namespace s2t::constraints
