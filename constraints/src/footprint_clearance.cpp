#include "constraints/footprint_clearance.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace s2t::constraints {

FootprintClearance::FootprintClearance(std::shared_ptr<const maps::DistanceField> field, maps::Footprint footprint)
    : field_(std::move(field)), footprint_(std::move(footprint)) {
  if (!field_) throw std::invalid_argument("footprint clearance: no distance field");
}

void FootprintClearance::circleClearances(const geometry::Pose2& pose, std::vector<double>& values,
                                          std::vector<Eigen::Vector3d>* gradients) const {
  const auto& circles = footprint_.circles();
  values.resize(circles.size());
  if (gradients) gradients->resize(circles.size());
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  for (std::size_t i = 0; i < circles.size(); ++i) {
    const Eigen::Vector2d& l = circles[i].center;
    const Eigen::Vector2d centre(pose.x + c * l.x() - s * l.y(), pose.y + s * l.x() + c * l.y());
    Eigen::Vector2d g;
    values[i] = field_->distance(centre, g) - circles[i].radius;
    if (gradients) {
      const Eigen::Vector2d dcentre_dtheta(-s * l.x() - c * l.y(), c * l.x() - s * l.y());
      (*gradients)[i] = Eigen::Vector3d(g.x(), g.y(), g.dot(dcentre_dtheta));
    }
  }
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
