#pragma once
// A picture of the robot's world, written as PNG with Cairo: the occupancy
// slice, obstacle outlines (hidden ones, maps::Obstacle::hidden, dashed), the
// start pose and targets as markers, any number of SE(2) paths (many faint
// ones and one bold, with heading arrows), a metre grid, a scale bar, a legend
// and a title.
//
// The caller fills a MapPicture and calls writePng(); nothing is drawn before.
// World units are metres (x right, y up in the image, REP-103).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "maps/footprint.h"
#include "maps/occupancy_grid.h"
#include "maps/scenario.h"

namespace s2t::render {

/// How a path is drawn.
enum class PathStyle {
  kFaint,   ///< thin and translucent: one of many samples
  kNormal,  ///< a plain line
  kBold,    ///< the answer: thick, heading arrows, the body at the end
};

/// An RGB colour, components in [0, 1].
struct Color {
  double r = 0, g = 0, b = 0;
};

/// One path to draw.
struct StyledPath {
  geometry::Path2 poses;
  std::string label;  ///< shown in the legend (faint paths share one entry per label)
  PathStyle style = PathStyle::kNormal;
  std::optional<Color> color;  ///< default: by style
  /// Text written beside the path's first pose (e.g. the command of a leg).
  std::string annotation;
};

/// Everything one picture shows.
struct MapPicture {
  std::string title;
  geometry::Area area;  ///< the floor rectangle to show
  std::optional<maps::OccupancyGrid> occupancy;
  std::vector<maps::Obstacle> obstacles;
  maps::Footprint robot;
  std::optional<geometry::Pose2> start;
  std::vector<Eigen::Vector2d> targets;
  std::vector<StyledPath> paths;
};

/// The picture of a scenario: its area, obstacles, start and targets, and the
/// occupancy slice over the robot's height band of the map the robot starts
/// with (ObstacleSet::kKnownAtStart): a hidden obstacle shows only as its
/// dashed, lightly filled outline, the robot's map being free there.
MapPicture pictureOf(const maps::Scenario& scenario);

/// The smallest area that holds all paths, with a margin (m); for pictures
/// without a map.
geometry::Area areaAround(const std::vector<StyledPath>& paths, double margin = 1.0);

/// Layout options.
struct PngOptions {
  double pixels_per_metre = 80.0;
  int max_side_px = 1600;  ///< large areas are scaled down to fit
};

/// Draws and writes the picture. Returns the image size in pixels. Throws
/// std::runtime_error naming the file when it cannot be written.
Eigen::Vector2i writePng(const MapPicture& picture, const std::string& path, const PngOptions& options = {});

}  // namespace s2t::render
