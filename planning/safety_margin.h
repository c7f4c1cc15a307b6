#pragma once
// The safety margin: the footprint clearance (World::clearance(), the distance
// field's circle cover) a path keeps from every obstacle, and how it gives way
// near the ends. The start (where the robot stands, perhaps close to a box
// after driving) and the goal are fixed, so no pose can be asked for more
// clearance than the way from an end could have gained: pose i, s_i along the
// path from the start and S - s_i from the goal, must keep
//   required_i = min(max(safety_margin, floor), c_start + s_i, c_goal + (S - s_i)),
// c_start and c_goal being the ends' own clearances. The floor (the
// projection's margin, at least one voxel: what the circle cover's
// approximation needs) is the least any pose keeps unless an end is itself
// closer. s is the combined length geometry::densify steps by (translation +
// body radius * rotation): the farthest any body point has moved, so the most
// the clearance can have grown.
//
// Units: metres. Pure functions of their arguments (checkMargin reads the
// immutable World): thread-safe and deterministic.

#include <limits>
#include <vector>

#include "geometry/pose.h"
#include "planning/planner_options.h"
#include "planning/world.h"

namespace s2t::planning {

/// How far below its requirement a pose may fall and still count as meeting it, m.
constexpr double kMarginTolerance = 1e-3;

/// required_i above for every pose of `path` (its own ends are the ends). Empty path: empty.
std::vector<double> requiredClearance(const geometry::Path2& path, double body_radius, double safety_margin,
                                      double floor, double start_clearance, double goal_clearance);

/// The floor in `world`: the projection's margin, at least one voxel.
double marginFloor(const PlannerOptions& options, const World& world);

/// The margins to try, largest first, when the requested one cannot be met: the safety margin,
/// one geometric step between it and the floor when they are far apart (more than 1 / 0.75),
/// and the floor; at most 3 (each costs an Ipopt solve). Only the floor when the margin is not
/// above it.
std::vector<double> marginLevels(double safety_margin, double floor);

/// A path's clearance against its requirement.
struct MarginCheck {
  double min_clearance = std::numeric_limits<double>::infinity();  ///< least clearance of the dense path, m
  bool met = true;  ///< every dense pose keeps its required_i within kMarginTolerance
};

/// `path` densified at `step` (m a body point moves), each pose's clearance against
/// requiredClearance of the dense path.
MarginCheck checkMargin(const World& world, const geometry::Path2& path, double step, double safety_margin,
                        double floor);

}  // namespace s2t::planning
