#pragma once
// The plugin, Nav2's shape: a Planner is configured once with a world, a
// loaded model and options, then plan()s many queries.
//
//   Planner planner(world, model, options);
//   planner.plan({command, start, stop (deadline + cancel), timeout_s, seed, samples})
//       -> {status, path, prior, samples, goal, goal_adjusted, min_clearance, timings, ...}
//
// Flow: the DLM samples K robot-frame trajectories -> they move to the world
// frame at the start -> a goal inside an obstacle moves to the nearest free
// pose (goal_adjusted) -> the DlmPlanner (dlm_planner.h) returns the consensus
// itself when it is collision-free, else plans with OMPL around the prior (the
// tube widened by the samples' spread) and projects the prior with Ipopt ->
// the final path is verified by FCL. planWithPrior() is the same flow from a
// prior already in hand (no network): the planner core never needs the DLM.
//
// Files: the planner never opens one. A library user loads the world
// (World::load / fromScenario, world.h: throws maps::MapError) and the model
// (dlm::model::DirectiveModel::load: throws dlm::model::ModelError), both
// core::Error naming the file, and configures the planner with them.
//
// Errors are statuses (plan_result.h), never throws and never a silent empty
// path: no model configured (plan()), or a model producing a non-finite pose,
// gives kBadModel; a query out of range (core/limits.h, docs/RELIABILITY.md: a
// non-positive or too large sample count, a non-finite start, a start outside
// the map or, with no map, over 1000 m from the origin, a timeout_s outside
// (0, 600] s, a command over 1000 bytes, a distance in it over 12 m or
// negative, "nan") kBadRequest, the error naming the field. A goal provably
// enclosed (reachability.h) or outside the area is kNoPath at once. Bytes of
// the command that are not UTF-8 are replaced by U+FFFD (PlanResult::warnings).
//
// Stopping: one StopCondition (stop_condition.h) per query, a deadline and a
// cancel flag, stops every stage; an unset deadline means `timeout_s` after
// the call starts. Frames: world frame of the map; metres and radians.
// Thread-safety: plan() and planWithPrior() are const: one configured Planner
// may serve several threads at once (the world and model are immutable and
// shared; each call builds its own OMPL problem; Ipopt solves are serialised
// inside). Determinism: the same query (seed included) gives the same path
// whatever the machine's load: iteration budgets end every stage, never a
// clock. The deadline only decides whether the plan finished; when it stopped
// a stage, the status says so (kTimedOut, or kDeadlineCut for a verified path
// whose projection it cut short). Never kOk for a plan that ran out of time.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "planning/plan_result.h"
#include "planning/planner_options.h"
#include "planning/stop_condition.h"
#include "planning/world.h"

namespace s2t::dlm::model {
class DirectiveModel;
}

namespace s2t::planning {

/// One plan.
/// A command that was heard rather than typed: the speech front end's confidence in its
/// transcript (planning/ knows no audio; the caller's recognizer fills this in).
struct HeardCommand {
  double confidence = 1.0;  ///< in [0, 1]
};

struct PlanQuery {
  std::string command;  ///< what the person said, as text (for a spoken query, the transcript)
  /// Set when the command was heard: an empty command is then "no speech", and a confidence
  /// under PlannerOptions::min_transcript_confidence is "ask to repeat"; neither moves.
  std::optional<HeardCommand> heard;
  geometry::Pose2 start;  ///< the robot's pose, world frame
  /// Deadline and cancel flag: the one stop of every stage. Unset deadline: `timeout_s` after the call starts.
  StopCondition stop;
  double timeout_s = 2.0;
  std::uint64_t seed = 0;  ///< same seed, same path
  int samples = 16;        ///< K, DLM samples (within the model's limit)
};

/// A DLM prior in the robot frame at the start (the origin implicit, as the
/// DLM gives it): the K samples, their consensus and the samples' spread per
/// consensus pose (m; empty: the tube's constant width). Empty consensus: "stop".
struct RobotFramePrior {
  std::vector<geometry::Path2> samples;
  geometry::Path2 consensus;
  std::vector<double> spread;
  std::string standardized;                ///< the canonical command, for the result
  std::vector<std::string> ignored_words;  ///< words the model dropped, for the result
  std::vector<std::string> mapped_words;   ///< words the model read by meaning, for the result
  std::vector<PlanPart> parts;             ///< each part's text and end, robot frame; for the result
  /// Optional, robot frame: a way from the start to the consensus's end that the projection may
  /// start from where the consensus is blocked, in place of OMPL's (a re-plan's rest of the path
  /// it is driving: reanchor.h). Used only when it ends at the plan's goal and is free on the
  /// planner's map by the dense FCL check; otherwise OMPL finds a way as without it.
  geometry::Path2 seed;
};

class Planner {
 public:
  /// `world` null: free space around each query's start (at least 24 m square,
  /// larger when a sample reaches farther). `model` null: plan() answers
  /// kBadModel, planWithPrior() works.
  Planner(std::shared_ptr<const World> world, std::shared_ptr<const dlm::model::DirectiveModel> model,
          PlannerOptions options = {});

  /// Plans a command (see the contract above).
  PlanResult plan(const PlanQuery& query) const;
  /// Plans from a prior already sampled; query.samples is not used (the command is copied to the result).
  PlanResult planWithPrior(const PlanQuery& query, const RobotFramePrior& prior) const;

  const std::shared_ptr<const World>& world() const { return world_; }
  const std::shared_ptr<const dlm::model::DirectiveModel>& model() const { return model_; }
  const PlannerOptions& options() const { return options_; }

 private:
  PlanResult planWithPrior(const PlanQuery& query, const RobotFramePrior& prior, const StopCondition& stop) const;

  std::shared_ptr<const World> world_;
  std::shared_ptr<const dlm::model::DirectiveModel> model_;
  PlannerOptions options_;
};

/// The nearest pose to `goal` (position first, then heading) where the body is
/// free by FCL and its clearance is at least `margin`, searched outwards up to
/// `max_distance` m, preferring the side facing `towards`; none if there is none.
std::optional<geometry::Pose2> nearestFreePose(const World& world, const geometry::Pose2& goal,
                                               const geometry::Pose2& towards, double margin, double max_distance);

}  // namespace s2t::planning
