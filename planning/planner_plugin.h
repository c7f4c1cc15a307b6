#pragma once
// The plugin call: a spoken command (as text), the robot's start and a map in;
// a verified collision-free SE(2) path, or a status saying why not, out.
//
//   plan({command, start, map, deadline, seed}) -> {status, path, prior, samples,
//                                                   goal, goal_adjusted, min_clearance, timings}
//
// Flow: the DLM samples K robot-frame trajectories -> they move to the world
// frame at the start -> a goal inside an obstacle moves to the nearest free
// pose (goal_adjusted) -> the DlmPlanner (dlm_planner.h) returns the consensus
// itself when it is collision-free, else plans with OMPL around the prior and
// projects the prior with Ipopt -> the final path is verified by FCL.
// planWithPrior() is the same flow from samples already in hand (no network):
// the planner core never needs the DLM.
//
// Errors are statuses (plan_result.h), never throws and never a silent empty
// path: a missing or corrupt model file gives kBadModel, a map file kBadMap.
// Frames: world frame of the map; metres and radians. Thread-safety: plan()
// may run in several threads at once with shared maps and models; Ipopt solves
// are serialised inside. Determinism: the same request (seed included) gives
// the same path, unless a deadline cuts a stage short.

#include <string>
#include <vector>

#include "geometry/pose.h"
#include "planning/plan_request.h"
#include "planning/plan_result.h"

namespace s2t::planning {

/// A DLM prior in the robot frame at the start (the origin implicit, as the
/// DLM gives it): the K samples and their consensus. Empty consensus: "stop".
struct RobotFramePrior {
  std::vector<geometry::Path2> samples;
  geometry::Path2 consensus;
  std::string standardized;  ///< the canonical command, for the result
  std::vector<std::string> ignored_words;  ///< words the model dropped, for the result
};

/// Plans a command (see the contract above).
PlanResult plan(const PlanRequest& request);

/// Plans from a prior already sampled; request.command, model and model_file
/// are not used (the command is copied to the result).
PlanResult planWithPrior(const PlanRequest& request, const RobotFramePrior& prior);

/// The nearest pose to `goal` (position first, then heading) where the body is
/// free by FCL and its clearance is at least `margin`, searched outwards up to
/// `max_distance` m, preferring the side facing `towards`; none if there is none.
std::optional<geometry::Pose2> nearestFreePose(const World& world, const geometry::Pose2& goal, const geometry::Pose2& towards,
                                           double margin, double max_distance);

}  // namespace s2t::planning
