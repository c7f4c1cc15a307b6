#pragma once
// SE(2) poses and paths, the one geometric vocabulary every module shares.
// Pure value types and functions: thread-safe, deterministic.
//
// Conventions (../shared/COMMANDS.md, REP-103): x forward, y left, theta
// counter-clockwise in radians, theta = 0 facing +x. Lengths in metres.

#include <cstddef>
#include <string>
#include <vector>

namespace s2t::geometry {

/// The one pi of the project.
inline constexpr double kPi = 3.14159265358979323846;

/// A planar pose: position (m) and heading (rad, any value; see wrapAngle).
struct Pose2 {
  double x = 0.0;      ///< metres
  double y = 0.0;      ///< metres
  double theta = 0.0;  ///< radians, counter-clockwise

  bool operator==(const Pose2& o) const { return x == o.x && y == o.y && theta == o.theta; }
  bool operator!=(const Pose2& o) const { return !(*this == o); }
};

/// A sequence of poses, in order of travel. For trajectories the poses are
/// samples at a fixed time step; for paths only the order matters.
using Path2 = std::vector<Pose2>;

/// Maps an angle to (-pi, pi].
double wrapAngle(double angle);

/// True when all three fields are finite (no NaN, no infinity).
bool isFinite(const Pose2& pose);

/// `local` expressed in the frame whose origin is `frame`: frame (+) local.
Pose2 compose(const Pose2& frame, const Pose2& local);

/// The pose `world` seen from `frame`: inverse(frame) (+) world.
Pose2 relative(const Pose2& frame, const Pose2& world);

/// Transforms every pose of a robot-frame path into the world frame at `frame`.
/// The first heading is wrapped to (-pi, pi]; each later one stays within pi of
/// the one before (continuous headings: a path that turns 270 degrees ends at
/// +-3 pi / 2 from its start, not wrapped back), as planners and the projection
/// need them.
Path2 compose(const Pose2& frame, const Path2& local);

/// The path with each heading moved by a multiple of 2 pi to within pi of the
/// previous one (the first kept): continuous headings, for paths from code that
/// wraps them (OMPL's SE(2) space, interpolate()).
Path2 unwrapHeadings(const Path2& path);

/// Linear interpolation of position and shortest-arc interpolation of heading,
/// t in [0, 1].
Pose2 interpolate(const Pose2& a, const Pose2& b, double t);

/// Euclidean distance between the positions of two poses (m).
double distance(const Pose2& a, const Pose2& b);

/// Absolute heading difference along the shortest arc (rad, in [0, pi]).
double angularDistance(const Pose2& a, const Pose2& b);

/// Length of the polyline through the positions (m).
double pathLength(const Path2& path);

/// The path densified so that between consecutive poses no point of a body of
/// radius `body_radius` (m) moves more than `max_step` (m): both the
/// translation and the rotation (rotation moves a point at body_radius by
/// body_radius * dtheta). The original poses are kept. Throws
/// std::invalid_argument for a non-positive step.
Path2 densify(const Path2& path, double max_step, double body_radius = 0.0);

/// "x,y,theta" parsed from text, theta in radians. Throws
/// std::invalid_argument naming the text when it is not three finite numbers.
Pose2 parsePose(const std::string& text);

}  // namespace s2t::geometry
