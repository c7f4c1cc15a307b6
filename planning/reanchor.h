#pragma once
// Re-planning while driving keeps the command's learnt motion: the rest of a
// plan's DLM prior (its consensus and samples, PlanResult::prior/samples),
// re-anchored at the robot's current pose, is the prior of the re-plan
// (Planner::planWithPrior), not a new command.
//
// Contract: for the consensus and for each sample, the pose nearest the robot
// (position plus body radius times heading difference, searched from
// `progress` on for the consensus, so the robot never re-plans backwards past
// what it drove) is where the rest starts; the rest is shifted so that it
// begins at the robot's pose, the shift fading out smoothly over `blend_m` of
// combined length (translation + body radius x rotation) or over the whole
// rest when it is shorter, so the goal and the shape after it are the prior's
// own. The answer is in the robot frame at `robot`, origin implicit, as the
// DLM gives a prior; the consensus is empty when nothing is left but the
// robot's own pose (the empty motion). Spread is left empty (the tube's
// constant width). The texts and parts are copied from the plan. The seed is
// the rest of the plan's path (its answer), re-anchored the same way from its
// pose nearest the robot (searched over the whole path): where the re-plan's
// prior is blocked, Ipopt starts from the way it last found, not from OMPL's.
//
// Units and frames: world frame in, robot frame out; metres, radians. Pure;
// thread-safe.

#include <cstddef>

#include "geometry/pose.h"
#include "planning/plan_result.h"
#include "planning/planner.h"

namespace s2t::planning {

struct ReanchorOptions {
  double blend_m = 1.0;      ///< m of combined length over which the shift fades
  double body_radius = 0.4;  ///< m per radian in the nearest-pose and length measures
};

/// The rest of `plan`'s prior from `robot` (see the contract above). `progress`, in and out: the
/// consensus index the search starts at, set to where the rest began.
RobotFramePrior reanchorPrior(const PlanResult& plan, const geometry::Pose2& robot, std::size_t& progress,
                              const ReanchorOptions& options = {});

/// The index of `path`'s pose nearest `robot` among those at `from` or later (same measure).
std::size_t nearestPose(const geometry::Path2& path, const geometry::Pose2& robot, std::size_t from,
                        double body_radius);

}  // namespace s2t::planning
