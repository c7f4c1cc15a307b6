#include "maps/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/limits.h"
#include "maps/map_error.h"

namespace s2t::maps {

OccupancyGrid::OccupancyGrid(const Eigen::Vector2d& origin, double resolution, int width, int height)
    : origin_(origin), resolution_(resolution), width_(width), height_(height) {
  if (!(resolution > 0.0) || width <= 0 || height <= 0)
    throw std::invalid_argument("occupancy grid: resolution and size must be positive");
  cells_.assign(static_cast<std::size_t>(width) * height, Cell::kUnknown);
}

geometry::Area OccupancyGrid::bounds() const {
  return {origin_, origin_ + Eigen::Vector2d(width_, height_) * resolution_};
}

std::optional<Eigen::Vector2i> OccupancyGrid::cellOf(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d u = (p - origin_) / resolution_;
  if (!(u.x() >= 0.0 && u.y() >= 0.0 && u.x() < width_ && u.y() < height_)) return std::nullopt;
  return Eigen::Vector2i(static_cast<int>(u.x()), static_cast<int>(u.y()));
}

Eigen::Vector2d OccupancyGrid::center(int ix, int iy) const {
  return origin_ + (Eigen::Vector2d(ix, iy).array() + 0.5).matrix() * resolution_;
}

std::size_t OccupancyGrid::count(Cell c) const {
  return static_cast<std::size_t>(std::count(cells_.begin(), cells_.end(), c));
}

OccupancyGrid walledIn(const OccupancyGrid& grid) {
  const double res = grid.resolution();
  OccupancyGrid out(grid.origin() - Eigen::Vector2d(res, res), res, grid.width() + 2, grid.height() + 2);
  for (int iy = 0; iy < out.height(); ++iy)
    for (int ix = 0; ix < out.width(); ++ix) {
      const bool rim = ix == 0 || iy == 0 || ix == out.width() - 1 || iy == out.height() - 1;
      out.set(ix, iy, rim ? Cell::kOccupied : grid.at(ix - 1, iy - 1));
    }
  return out;
}

void checkSliceExtent(const octomap::OcTree& tree, const geometry::Area& area, double z_low, double z_high) {
  const double res = tree.getResolution();
  if (!(res >= core::limits::kMinResolution && res <= core::limits::kMaxResolution))
    throw MapError("<OcTree>", "resolution: " + std::to_string(res) + " m lies outside [" +
                                   std::to_string(core::limits::kMinResolution) + ", " +
                                   std::to_string(core::limits::kMaxResolution) + "] m (the limit)");
  const double reach = core::limits::kMaxVoxelsFromOrigin * res;
  const bool finite = area.min.allFinite() && area.max.allFinite() && std::isfinite(z_low) && std::isfinite(z_high);
  if (!finite || area.min.cwiseAbs().maxCoeff() > reach || area.max.cwiseAbs().maxCoeff() > reach ||
      std::abs(z_low) > reach || std::abs(z_high) > reach)
    throw MapError("<OcTree>", "area: the map reaches farther than " + std::to_string(reach) +
                                   " m from the origin, beyond OctoMap's range at resolution " + std::to_string(res) +
                                   " m (the limit: " + std::to_string(core::limits::kMaxVoxelsFromOrigin) + " voxels)");
  const Eigen::Vector2d cells = (area.max - area.min) / res;
  if (!(cells.x() >= 0 && cells.y() >= 0) || (cells.x() + 1) * (cells.y() + 1) > core::limits::kMaxCells)
    throw MapError("<OcTree>", "area: the map has more than " + std::to_string(core::limits::kMaxCells) +
                                   " floor cells at resolution " + std::to_string(res) + " m (the limit)");
}

OccupancyGrid sliceOcTree(const octomap::OcTree& tree, double z_low, double z_high,
                          const std::optional<geometry::Area>& bounds) {
  if (tree.size() == 0) throw MapError("<OcTree>", "the map is empty (0 nodes)");
  if (!(z_high > z_low)) throw MapError("<OcTree>", "the height band is empty (z_high <= z_low)");
  const double res = tree.getResolution();
  geometry::Area area;
  if (bounds) {
    area = *bounds;
  } else {
    double x0, y0, z0, x1, y1, z1;
    tree.getMetricMin(x0, y0, z0);
    tree.getMetricMax(x1, y1, z1);
    area = {{x0, y0}, {x1, y1}};
  }
  checkSliceExtent(tree, area, z_low, z_high);
  // Snap the grid to the voxel lattice so every cell is exactly one voxel column.
  const Eigen::Vector2d origin = (area.min / res).array().floor().matrix() * res;
  const Eigen::Vector2i cells = ((area.max - origin) / res).array().ceil().cast<int>().max(1).matrix();
  OccupancyGrid grid(origin, res, cells.x(), cells.y());

  const double eps = res * 1e-3;
  const octomap::point3d lo(origin.x() + eps, origin.y() + eps, z_low + eps);
  const octomap::point3d hi(origin.x() + cells.x() * res - eps, origin.y() + cells.y() * res - eps, z_high - eps);
  octomap::OcTreeKey key;
  // An unaddressable corner makes octomap's bbx iterator a null one: refuse it here instead.
  if (!tree.coordToKeyChecked(lo, key) || !tree.coordToKeyChecked(hi, key))
    throw MapError("<OcTree>", "the map's area lies beyond OctoMap's addressable range at this resolution");
  for (auto it = tree.begin_leafs_bbx(lo, hi), end = tree.end_leafs_bbx(); it != end; ++it) {
    const bool occupied = tree.isNodeOccupied(*it);
    const double half = it.getSize() / 2.0;
    // A pruned leaf covers several cells: mark each of them.
    const int x0 = std::max(0, static_cast<int>(std::floor((it.getX() - half - origin.x()) / res + 1e-6)));
    const int y0 = std::max(0, static_cast<int>(std::floor((it.getY() - half - origin.y()) / res + 1e-6)));
    const int x1 = std::min(cells.x(), static_cast<int>(std::ceil((it.getX() + half - origin.x()) / res - 1e-6)));
    const int y1 = std::min(cells.y(), static_cast<int>(std::ceil((it.getY() + half - origin.y()) / res - 1e-6)));
    for (int iy = y0; iy < y1; ++iy)
      for (int ix = x0; ix < x1; ++ix)
        if (occupied)
          grid.set(ix, iy, Cell::kOccupied);
        else if (grid.at(ix, iy) == Cell::kUnknown)
          grid.set(ix, iy, Cell::kFree);
  }
  return grid;
}

}  // namespace s2t::maps
