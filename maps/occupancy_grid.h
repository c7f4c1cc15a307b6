#pragma once
// The 2-D occupancy slice of an OcTree: which floor cells are blocked anywhere
// within a height band (the band the robot's body occupies). Cells are aligned
// with the tree's voxels and have the tree's resolution.

#include <octomap/OcTree.h>

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "maps/scenario.h"

namespace s2t::maps {

/// What is known of one floor cell.
enum class Cell : std::uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

/// A row-major grid of cells; cell (ix, iy) covers
/// [origin + (ix, iy) * resolution, origin + (ix + 1, iy + 1) * resolution).
class OccupancyGrid {
 public:
  /// An all-unknown grid. Throws std::invalid_argument for non-positive sizes.
  OccupancyGrid(const Eigen::Vector2d& origin, double resolution, int width, int height);

  const Eigen::Vector2d& origin() const { return origin_; }  ///< min corner, m
  double resolution() const { return resolution_; }          ///< cell edge, m
  int width() const { return width_; }                       ///< cells along x
  int height() const { return height_; }                     ///< cells along y
  /// The floor rectangle the grid covers.
  geometry::Area bounds() const;

  Cell at(int ix, int iy) const { return cells_[index(ix, iy)]; }
  void set(int ix, int iy, Cell c) { cells_[index(ix, iy)] = c; }
  /// The cell containing the point, or nothing outside the grid.
  std::optional<Eigen::Vector2i> cellOf(const Eigen::Vector2d& p) const;
  /// Centre of a cell, m.
  Eigen::Vector2d center(int ix, int iy) const;
  /// Number of cells in the given state.
  std::size_t count(Cell c) const;

 private:
  std::size_t index(int ix, int iy) const { return static_cast<std::size_t>(iy) * width_ + ix; }

  Eigen::Vector2d origin_;
  double resolution_;
  int width_, height_;
  std::vector<Cell> cells_;
};

/// The slice of `tree` over the height band [z_low, z_high] (m): a cell is
/// occupied when any occupied voxel of the band lies over it, free when only
/// free voxels do, unknown when none. `bounds` defaults to the tree's metric
/// bounding box. Throws MapError ("<OcTree>") for an empty tree or an empty band, and
/// (checkSliceExtent) for a map beyond the limits of core/limits.h.
OccupancyGrid sliceOcTree(const octomap::OcTree& tree, double z_low, double z_high,
                          const std::optional<geometry::Area>& bounds = std::nullopt);

/// `grid` with one more cell on every side, occupied: the area's edge as a wall, so a
/// distance field over it measures the way to the nearest obstacle or the edge.
OccupancyGrid walledIn(const OccupancyGrid& grid);

/// Throws MapError ("<OcTree>", naming the field) unless the tree's resolution lies in
/// [kMinResolution, kMaxResolution], `area` and the band lie within kMaxVoxelsFromOrigin voxels
/// of the origin (octomap's 16-bit keys) and the area has at most kMaxCells floor cells.
void checkSliceExtent(const octomap::OcTree& tree, const geometry::Area& area, double z_low, double z_high);

}  // namespace s2t::maps
