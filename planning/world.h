#pragma once
// The world one plan needs, bundled: the OcTree, the FCL collision checker of
// the robot's body against it, the 2-D signed distance field of its slice over
// the body's height band and the footprint clearance built on that field, and
// the floor rectangle (area) a plan may use. The area's edge is a wall: the
// whole body must stay inside it (isFree, pathFree), and the distance field
// counts the edge as an obstacle, so a clearance is the distance to the
// nearest obstacle or the edge.
//
// Built from a scenario, from an OctoMap file (.bt/.ot) or a scenario file
// (.json), or as free space of a default size around a start pose (no map).
// Frames: world, metres. Errors: the factories throw maps::MapError for a map
// that cannot be used (missing, corrupt, empty, beyond the limits of
// core/limits.h: resolution, extent, floor cells; maps/occupancy_grid.h). Immutable after construction;
// share it as std::shared_ptr<const World> between threads.

#include <octomap/OcTree.h>

#include <memory>
#include <optional>
#include <string>

#include "constraints/collision_checker.h"
#include "constraints/footprint_clearance.h"
#include "geometry/pose.h"
#include "maps/distance_field.h"
#include "maps/footprint.h"
#include "maps/scenario.h"

namespace s2t::planning {

class World {
 public:
  /// The world of a scenario: its OcTree of `which` obstacles (kAll: the world as it is;
  /// kKnownAtStart: the robot's first map, without the hidden ones), area and robot.
  /// scenario() keeps every obstacle, hidden ones included, for pictures.
  static std::shared_ptr<const World> fromScenario(const maps::Scenario& scenario,
                                                   maps::ObstacleSet which = maps::ObstacleSet::kAll);
  /// A map file: a scenario (.json) or an OctoMap (.bt/.ot, the area is the
  /// tree's bounding box). Throws maps::MapError.
  static std::shared_ptr<const World> load(const std::string& path, const maps::Footprint& robot = {});
  /// An OcTree as the map; `area` defaults to the tree's bounding box.
  /// Throws maps::MapError for a null or empty tree.
  static std::shared_ptr<const World> fromOcTree(std::shared_ptr<const octomap::OcTree> tree,
                                                 const maps::Footprint& robot = {},
                                                 const std::optional<geometry::Area>& area = std::nullopt,
                                                 std::optional<maps::Scenario> scenario = std::nullopt);
  /// No map: obstacle-free space, `size` m square centred on `center`.
  static std::shared_ptr<const World> freeSpace(const geometry::Pose2& center, double size = 24.0,
                                                const maps::Footprint& robot = {});

  const geometry::Area& area() const { return area_; }                    ///< floor a plan may use, m
  const maps::Footprint& robot() const { return checker_->footprint(); }  ///< the body
  double resolution() const { return tree_->getResolution(); }            ///< voxel edge, m
  const std::shared_ptr<const octomap::OcTree>& tree() const { return tree_; }
  const constraints::CollisionChecker& checker() const { return *checker_; }
  const std::shared_ptr<const constraints::FootprintClearance>& clearance() const { return clearance_; }
  /// The scenario it came from, if any (for pictures).
  const std::optional<maps::Scenario>& scenario() const { return scenario_; }
  /// True when the world has no obstacle information (freeSpace()).
  bool isFreeSpace() const { return free_space_; }

  /// True when every corner of the body at `pose` lies inside the area.
  bool bodyInside(const geometry::Pose2& pose) const;
  /// True when the body at `pose` is inside the area and collides with nothing (FCL).
  bool isFree(const geometry::Pose2& pose) const;
  /// True when the path densified at `step` (m) keeps the body inside the area and FCL finds
  /// no collision along it.
  bool pathFree(const geometry::Path2& path, double step) const;

 private:
  World() = default;
  std::shared_ptr<const octomap::OcTree> tree_;
  std::unique_ptr<constraints::CollisionChecker> checker_;
  std::shared_ptr<const constraints::FootprintClearance> clearance_;
  geometry::Area area_;
  std::optional<maps::Scenario> scenario_;
  bool free_space_ = false;
};

}  // namespace s2t::planning
