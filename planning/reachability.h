#pragma once
// Whether a goal is provably out of reach: a flood fill of the world's floor
// slice from the start, so an enclosed goal is answered "no path" at once
// instead of letting OMPL search until the deadline.
//
// Sound, not complete: true only when no path exists. The robot's centre can
// only be where the distance field (obstacles and the area's edge, world.h)
// leaves room for the body's inscribed half-width; cells are passed with a
// margin of two cells for the field's discretisation, and diagonally
// (8-connected), so a gap the body might fit through is never called closed.
// Frames: world, metres. Pure function of its arguments; thread-safe.

#include "geometry/pose.h"
#include "planning/world.h"

namespace s2t::planning {

/// True when the free floor reachable from `start` provably does not reach `goal`.
bool provablyUnreachable(const World& world, const geometry::Pose2& start, const geometry::Pose2& goal);

}  // namespace s2t::planning
