#pragma once
// The robot's body as seen from above: a box centred on the robot's origin,
// length along x (forward), width along y, and a height band [ground_clearance,
// height] above the floor. Default: a Unitree Go2-sized quadruped.
//
// The optimiser needs smooth clearance, which a box does not give; it uses a
// cover of circles instead. The cover contains the box (every point of the box
// lies in some circle), so a positive circle clearance implies a free box.

#include <Eigen/Core>
#include <vector>

#include "geometry/pose.h"

namespace s2t::maps {

/// One circle of the cover, in the robot frame.
struct FootprintCircle {
  Eigen::Vector2d center;  ///< metres, robot frame
  double radius = 0.0;     ///< metres
};

/// The robot's box and its circle cover. Throws std::invalid_argument for a
/// non-positive or non-finite size.
class Footprint {
 public:
  /// The Go2-sized default: 0.70 m x 0.31 m, 0.40 m tall, 3 circles.
  Footprint();
  /// A box of the given size (m) covered by `circles` circles along its length.
  Footprint(double length, double width, double height = 0.40, int circles = 3, double ground_clearance = 0.05);

  double length() const { return length_; }                     ///< along x, m
  double width() const { return width_; }                       ///< along y, m
  double height() const { return height_; }                     ///< top of the body above the floor, m
  double groundClearance() const { return ground_clearance_; }  ///< bottom of the body above the floor, m
  /// Half the diagonal: the largest distance of a body point from the origin.
  double boundingRadius() const;
  /// The circle cover in the robot frame, ordered back to front.
  const std::vector<FootprintCircle>& circles() const { return circles_; }
  /// The circle centres moved to the world frame at `pose`.
  std::vector<Eigen::Vector2d> circleCentersAt(const geometry::Pose2& pose) const;
  /// The four box corners in the world frame at `pose`, counter-clockwise.
  std::vector<Eigen::Vector2d> cornersAt(const geometry::Pose2& pose) const;

 private:
  double length_, width_, height_, ground_clearance_;
  std::vector<FootprintCircle> circles_;
};

}  // namespace s2t::maps
