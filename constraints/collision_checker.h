#pragma once
// Yes/no collision of the robot's body against an OctoMap, by FCL.
//
// The body is the footprint's box, extruded over its height band, placed at an
// SE(2) pose; the world is an fcl::OcTree sharing the octomap tree. Only
// occupied voxels collide: free and unknown space do not (callers that must
// treat unknown space as blocked use the distance field's option instead).
// FCL is used for yes/no answers only; its octree *distance* has known bugs,
// so clearance comes from the distance field (footprint_clearance.h).
//
// Immutable after construction; concurrent queries are safe (each query builds
// its own body object; the tree object is shared read-only).

#include <octomap/OcTree.h>

#include <cstddef>
#include <memory>

#include "geometry/pose.h"
#include "maps/footprint.h"

namespace fcl {
template <typename S>
class CollisionObject;
}

namespace s2t::constraints {

/// The outcome of checking a whole path.
struct PathCheck {
  bool collision_free = true;
  std::size_t segment = 0;          ///< index i of the first segment [i, i+1] that collides
  geometry::Pose2 first_collision;  ///< the first colliding interpolated pose
  std::size_t poses_checked = 0;    ///< interpolated poses checked (all, when free)
};

class CollisionChecker {
 public:
  /// Throws std::invalid_argument for a null or empty tree.
  CollisionChecker(std::shared_ptr<const octomap::OcTree> tree, maps::Footprint footprint);
  ~CollisionChecker();

  /// True when the body at `pose` overlaps an occupied voxel. A pose with NaN
  /// or infinity counts as colliding: it is never a safe place to be.
  bool inCollision(const geometry::Pose2& pose) const;

  /// Checks the path with poses interpolated so that no point of the body moves
  /// more than `max_step` (m, default 2 cm) between checks, so a path that
  /// clips a corner between two valid waypoints is caught. A single pose is
  /// checked alone; an empty path is free.
  PathCheck checkPath(const geometry::Path2& path, double max_step = 0.02) const;

  const maps::Footprint& footprint() const { return footprint_; }
  const std::shared_ptr<const octomap::OcTree>& tree() const { return tree_; }

 private:
  std::shared_ptr<const octomap::OcTree> tree_;
  maps::Footprint footprint_;
  std::unique_ptr<fcl::CollisionObject<double>> world_;
};

}  // namespace s2t::constraints
