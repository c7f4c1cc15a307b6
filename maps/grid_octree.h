#pragma once
// A map that is only 2-D (a floor plan, a ROS occupancy grid) as the OcTree the
// rest of the project plans on: the inverse of sliceOcTree (occupancy_grid.h).
// Units: metres; the floor is z = 0. Pure function of its inputs; thread-safe.

#include <octomap/OcTree.h>

#include <memory>

#include "maps/occupancy_grid.h"

namespace s2t::maps {

/// An OcTree of the grid's resolution whose voxel columns from the floor (z = 0) up to `height`
/// (m) are occupied over an occupied cell, free over a free one and left unknown over an unknown
/// one. A voxel takes the cell its centre lies in, so a grid whose origin lies on the voxel
/// lattice (a multiple of the resolution) maps cell to column one to one. Inner occupancy is
/// updated and the tree pruned. Throws MapError ("<occupancy grid>") for a non-positive or
/// non-finite height or origin, a grid with no known cell, or one beyond OctoMap's key range.
std::shared_ptr<octomap::OcTree> ocTreeOfGrid(const OccupancyGrid& grid, double height);

}  // namespace s2t::maps
