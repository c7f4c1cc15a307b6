#include "maps/grid_octree.h"

#include <cmath>
#include <string>

#include "maps/map_error.h"

namespace s2t::maps {

std::shared_ptr<octomap::OcTree> ocTreeOfGrid(const OccupancyGrid& grid, double height) {
  const std::string source = "<occupancy grid>";
  if (!(height > 0.0) || !std::isfinite(height)) throw MapError(source, "the height must be positive and finite");
  if (!grid.origin().allFinite()) throw MapError(source, "the origin must be finite");
  if (grid.count(Cell::kUnknown) == static_cast<std::size_t>(grid.width()) * grid.height())
    throw MapError(source, "no cell is known (every cell is unknown)");
  const double r = grid.resolution();
  auto tree = std::make_shared<octomap::OcTree>(r);
  // Inset by a fraction of a voxel so the edges of the grid pick the voxels inside it.
  const double eps = r * 1e-3;
  const geometry::Area b = grid.bounds();
  octomap::OcTreeKey lo, hi;
  if (!tree->coordToKeyChecked(b.min.x() + eps, b.min.y() + eps, eps, lo) ||
      !tree->coordToKeyChecked(b.max.x() - eps, b.max.y() - eps, height - eps, hi))
    throw MapError(source, "the grid lies beyond OctoMap's key range at this resolution");
  const float occupied = tree->getClampingThresMaxLog(), free = tree->getClampingThresMinLog();
  for (unsigned kx = lo[0]; kx <= hi[0]; ++kx) {
    for (unsigned ky = lo[1]; ky <= hi[1]; ++ky) {
      octomap::OcTreeKey key(kx, ky, lo[2]);
      const octomap::point3d c = tree->keyToCoord(key);
      const auto cell = grid.cellOf({c.x(), c.y()});
      if (!cell) continue;
      const Cell state = grid.at(cell->x(), cell->y());
      if (state == Cell::kUnknown) continue;
      for (unsigned kz = lo[2]; (kz - lo[2] + 0.5) * r < height; ++kz) {
        key[2] = static_cast<octomap::key_type>(kz);
        tree->setNodeValue(key, state == Cell::kOccupied ? occupied : free, true);
      }
    }
  }
  tree->updateInnerOccupancy();
  tree->prune();
  return tree;
}

}  // namespace s2t::maps
