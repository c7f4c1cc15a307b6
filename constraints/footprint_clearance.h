#pragma once
// Clearance of the robot's body at a pose, with its gradient, for the
// optimiser: the signed distance (m) from each circle of the footprint's cover
// to the nearest obstacle, d(centre) - radius, from the 2-D distance field.
// Negative means the circle overlaps an obstacle. Because the cover contains
// the box, a clearance above the field's accuracy (one voxel) implies the box
// is free: constrain clearance >= a margin of at least one voxel.
//
// Immutable after construction; concurrent queries are safe.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "geometry/pose.h"
#include "maps/distance_field.h"
#include "maps/footprint.h"

namespace s2t::constraints {

class FootprintClearance {
 public:
  /// Throws std::invalid_argument for a null field.
  FootprintClearance(std::shared_ptr<const maps::DistanceField> field, maps::Footprint footprint);

  /// The smallest circle clearance at `pose` (m).
  double clearance(const geometry::Pose2& pose) const;
  /// The smallest circle clearance and its gradient d/d(x, y, theta) (the
  /// gradient of the active circle; the minimum is only piecewise smooth).
  double clearance(const geometry::Pose2& pose, Eigen::Vector3d& gradient) const;
  /// Circle `circle`'s clearance (0-based, footprint().circles()' order; an index out of range
  /// is the caller's bug), and when `gradient` is given its gradient d/d(x, y, theta).
  double circleClearance(const geometry::Pose2& pose, std::size_t circle, Eigen::Vector3d* gradient = nullptr) const;
  /// Every circle's clearance, and when `gradients` is given each one's
  /// gradient d/d(x, y, theta): one smooth constraint per circle for Ipopt.
  void circleClearances(const geometry::Pose2& pose, std::vector<double>& values,
                        std::vector<Eigen::Vector3d>* gradients = nullptr) const;

  const maps::Footprint& footprint() const { return footprint_; }
  const maps::DistanceField& field() const { return *field_; }

 private:
  std::shared_ptr<const maps::DistanceField> field_;
  maps::Footprint footprint_;
};

}  // namespace s2t::constraints
