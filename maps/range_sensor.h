#pragma once
// A simulated 2-D range sensor (a planar lidar) on the robot, and how what it
// sees goes into the robot's map: obstacles seen late.
//
// scanOcTree() casts the rays against the world as it is (the tree of every
// obstacle, buildOcTree(scenario, ObstacleSet::kAll)); integrateScan() writes
// the scan into the robot's own tree (at the start
// buildOcTree(scenario, ObstacleSet::kKnownAtStart)) with OctoMap's ray
// casting, so its distance field and collision checks follow once the caller
// builds a new planning::World from the updated tree (World::fromOcTree).
//
// Units and frames: metres and radians, world frame; the rays lie in the
// horizontal plane at one height above the floor. Deterministic: no noise, no
// randomness; the same trees and pose give the same scan and the same map.
// Thread safety: pure functions of their arguments; scanOcTree only reads its
// tree (concurrent scans of one tree are safe), integrateScan mutates `map`
// only (no other access to that tree meanwhile).

#include <octomap/OcTree.h>

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "geometry/pose.h"
#include "maps/footprint.h"

namespace s2t::maps {

/// The sensor. Throws std::invalid_argument (from scanOcTree) for a non-positive
/// or non-finite range, a field of view outside (0, 2 pi], or fewer than one ray.
struct RangeSensorOptions {
  double range = 4.0;                        ///< m: farther than this the sensor sees nothing
  double field_of_view = 2 * geometry::kPi;  ///< rad, centred on the heading; 2 pi: all round
  int rays = 360;                            ///< evenly spread over the field of view
  /// m above the floor; < 0: the middle of the robot's height band (maps/footprint.h), where
  /// the body would touch what the sensor sees.
  double height = -1;
};

/// One sweep: per ray, where it ended and whether it hit.
struct RangeScan {
  Eigen::Vector3d origin;             ///< the sensor, world frame, m
  std::vector<Eigen::Vector3d> ends;  ///< one per ray: a hit's point, else the point at the range
  /// One per ray: true when it met an occupied voxel within the range. A hit's end is where
  /// the ray enters that voxel, a hair inside it, so the voxel it names is the one it hit.
  std::vector<bool> hit;
};

/// Casts the sensor's rays from the robot's centre at `pose` against `world`
/// (OcTree::castRay; unknown voxels, such as outside a scenario's area, count
/// as free). The rays are ordered counter-clockwise from the field of view's
/// right edge (all round: from straight behind).
RangeScan scanOcTree(const octomap::OcTree& world, const geometry::Pose2& pose, const Footprint& robot,
                     const RangeSensorOptions& options = {});

/// Inserts the scan into `map` with OctoMap's ray casting (OccupancyOcTreeBase::
/// computeUpdate, the update insertPointCloud makes, with the scan's origin):
/// every voxel a ray crosses becomes more free, a hit's voxel occupied; a ray
/// that hit nothing clears free space up to `range` (m, the sensor's range) and
/// marks no end occupied. Inner occupancy is updated afterwards.
///
/// The sensor is simulated and noise-free, and the world static, so two rules
/// depart from insertPointCloud's probabilistic update: a hit is certain (its
/// voxel is set to the occupied clamping value at once, so one scan shows a new
/// obstacle), and a voxel the map already holds occupied is never made freer (a
/// ray grazing a known obstacle's corner, traversed a hair differently from
/// castRay's traversal, must not wear it away). Rays reach beyond a scenario's
/// area, so the map's bounding box may grow; give World::fromOcTree the area,
/// or set a bounding box on `map` (OcTree::useBBXLimit), which the update honours.
///
/// `surface_depth` (m, >= 0): each hit also marks the voxels behind it along its
/// ray occupied, up to that depth. A range sensor sees surfaces only, and a wall
/// one voxel thick misleads a planner's distance field: the far side of the
/// wall reads as free space beyond an obstacle, whose gradient pushes a body
/// through it. Assuming seen surfaces have some depth (less than the thinnest
/// real obstacle, or what lies behind stays marked: known occupied voxels are
/// never freed) keeps the field's gradients pointing out of the obstacle.
///
/// Returns how many voxels went from not occupied (free or unknown) to
/// occupied: 0 means the map's occupancy is unchanged and its World need not be
/// rebuilt. Throws std::invalid_argument for a non-positive or non-finite range,
/// a negative or non-finite depth, ends and hit of different lengths, or a
/// non-finite point.
std::size_t integrateScan(octomap::OcTree& map, const RangeScan& scan, double range, double surface_depth = 0.0);

}  // namespace s2t::maps
