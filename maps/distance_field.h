#pragma once
// A signed 2-D distance field over an occupancy slice, for the optimiser's
// clearance constraints: distance (m) to the nearest obstacle boundary,
// positive in free space and negative inside obstacles, with its gradient.
//
// Exact Euclidean transform of the cell centres (Felzenszwalb-Huttenlocher),
// corrected by half a cell so the zero level lies on the cell boundaries,
// then bicubic (Catmull-Rom) interpolation: the value is C1, so the gradient
// is continuous and is the analytic derivative of the returned distance.
// Immutable after construction; concurrent queries are safe.

#include <Eigen/Core>
#include <vector>

#include "maps/occupancy_grid.h"

namespace s2t::maps {

class DistanceField {
 public:
  /// Builds the field. Unknown cells count as free unless
  /// `unknown_is_occupied`. A grid with no obstacle gives `max_distance`
  /// everywhere (default: the grid's diagonal).
  explicit DistanceField(const OccupancyGrid& grid, bool unknown_is_occupied = false, double max_distance = -1.0);

  /// Signed distance (m) at a floor point. Outside the grid the value of the
  /// nearest grid point is returned (the field does not extrapolate).
  double distance(const Eigen::Vector2d& p) const;
  /// Signed distance and its gradient (dimensionless, d distance / d p).
  double distance(const Eigen::Vector2d& p, Eigen::Vector2d& gradient) const;
  /// The value at a cell centre, before interpolation.
  double cellDistance(int ix, int iy) const { return values_[index(ix, iy)]; }

  const OccupancyGrid& grid() const { return grid_; }

 private:
  std::size_t index(int ix, int iy) const { return static_cast<std::size_t>(iy) * grid_.width() + ix; }
  double value(int ix, int iy) const;  // clamped to the grid

  OccupancyGrid grid_;
  std::vector<double> values_;
};

}  // namespace s2t::maps
