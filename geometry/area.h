#pragma once
// The flat working area: an axis-aligned rectangle of the floor, in the world
// frame, metres. The paper's trials use 8 m x 8 m. Plain value type.

#include <Eigen/Core>

namespace s2t::geometry {

/// An axis-aligned rectangle of the floor, metres, edges included.
struct Area {
  Eigen::Vector2d min{0.0, 0.0};  ///< lower-left corner
  Eigen::Vector2d max{8.0, 8.0};  ///< upper-right corner

  /// True when the point lies inside or on the edge.
  bool contains(const Eigen::Vector2d& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  }
  /// Width (x) and depth (y), m.
  Eigen::Vector2d size() const { return max - min; }
};

}  // namespace s2t::geometry
