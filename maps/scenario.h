#pragma once
// A scenario: the flat area the robot works in, its obstacles, the robot's
// start and the targets a person may guide it to. Scenarios are JSON files
// (format "s2t-scenario", version 1; see scenarios/README.md) and become an
// octomap::OcTree with buildOcTree().
//
// Units: metres and radians. Obstacles stand on the floor (z = 0) and rise to
// their height; the floor itself is not an obstacle.

#include <octomap/OcTree.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "geometry/area.h"
#include "geometry/pose.h"
#include "maps/footprint.h"

namespace s2t::maps {

/// A box or an upright cylinder standing on the floor.
struct Obstacle {
  enum class Shape { kBox, kCylinder };
  Shape shape = Shape::kBox;
  geometry::Pose2 pose;            ///< centre on the floor and yaw (yaw unused by cylinders)
  Eigen::Vector2d size{0.5, 0.5};  ///< box: extent along its own x and y, m
  double radius = 0.25;            ///< cylinder radius, m
  double height = 1.0;             ///< m above the floor
  /// Present in the world but unknown to the robot at the start: it is left out of the
  /// robot's first map (ObstacleSet::kKnownAtStart) and found with a range sensor
  /// (maps/range_sensor.h). JSON key "hidden", written only when true.
  bool hidden = false;

  /// The centre on the floor, m.
  Eigen::Vector2d center() const { return {pose.x, pose.y}; }
  /// Half the size of the outline's axis-aligned bounding box, m.
  Eigen::Vector2d halfExtentXY() const;
  /// True when the floor point lies inside the obstacle's outline.
  bool containsXY(const Eigen::Vector2d& p) const;
  /// Signed distance (m) from the floor point to the outline: negative inside.
  double signedDistanceXY(const Eigen::Vector2d& p) const;
};

/// A parsed, validated scenario.
struct Scenario {
  std::string name;
  std::string description;
  /// The name of the paper's trial this scenario stages ("free": none); lower-case letters,
  /// digits and '_'. What the names mean is guidance's business (guidance/trial_kind.h).
  std::string trial = "free";
  geometry::Area area;
  double resolution = 0.05;  ///< OcTree voxel edge, m
  Footprint robot;
  geometry::Pose2 start;
  std::vector<Eigen::Vector2d> targets;
  std::vector<Obstacle> obstacles;
};

/// Parses scenario JSON text. `source` names the text in errors (a path).
/// Throws MapError for malformed JSON, an unknown key, a missing or wrong-typed
/// field (a "hidden" that is not true or false), NaN or infinity, a non-positive size, a start or target outside the
/// area, a wrong format or version, and a value beyond core/limits.h (resolution in [0.01, 1] m,
/// an area within OctoMap's range (kMaxVoxelsFromOrigin voxels of the origin) of at most 4e7 floor
/// cells, at most 1000 obstacles, heights up to 100 m, robot sizes up to 10 m, a tree of at most
/// 2e7 voxels); the message names the field.
Scenario parseScenario(const std::string& json_text, const std::string& source = "<scenario JSON>");

/// Reads and parses a scenario file. Throws MapError as parseScenario, and for
/// a missing or unreadable file, a directory, or one larger than 4 MiB (kMaxScenarioFileBytes).
Scenario loadScenario(const std::string& path);

/// The scenario as JSON text that parseScenario reads back to an equal scenario.
std::string toJson(const Scenario& scenario);

/// Which obstacles a tree is built from.
enum class ObstacleSet {
  kAll,           ///< the world as it is: every obstacle, hidden ones included
  kKnownAtStart,  ///< the robot's map at the start: the hidden obstacles left out (their voxels free)
};

/// The number of voxels buildOcTree() sets for `scenario` (an upper bound: area columns
/// to the robot's height, plus each obstacle's bounding box above it).
double treeVoxels(const Scenario& scenario);

/// Builds the OcTree of `which` obstacles: every voxel of the area from the floor to the robot's
/// height is known, occupied where its centre lies inside an obstacle and free
/// elsewhere; obstacles taller than the robot are occupied to their full
/// height. Inner occupancy is updated and the tree pruned. Deterministic.
/// Throws MapError for a scenario beyond the limits parseScenario enforces (one made in code).
std::shared_ptr<octomap::OcTree> buildOcTree(const Scenario& scenario, ObstacleSet which = ObstacleSet::kAll);

}  // namespace s2t::maps
