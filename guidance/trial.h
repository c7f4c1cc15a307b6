#pragma once
// A scenario's trials, as in the paper's real-robot table: many guided
// sessions, each with the robot and its targets placed at random in the
// scenario's area, and the statistics over them.
//
// Contract: layOut() turns a bundled scenario into one session's layout: a
// random start pose and random targets inside the area (away from its edges);
// where the scenario's trial has obstacles between the robot and the target,
// they are moved (shapes kept) so that the straight line from the start to the
// target crosses them. runTrial() runs `sessions` sessions of
// runGuidedSession() (session.h) on such layouts, each with a simulated
// leader of a held-out test style (implicit speech in the implicit scenario),
// and averages. A scenario with hidden obstacles gives the robot the map
// without them (maps::ObstacleSet::kKnownAtStart) when it drives as a robot:
// its range sensor finds them; driven as planned, it knows them all. Units: metres, radians, seconds. Determinism: the
// same scenario, model, options and seed give the same statistics (wall-clock planning times aside). Thread-safety:
// pure functions over shared inputs.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "guidance/session.h"
#include "guidance/simulated_leader.h"
#include "guidance/trial_kind.h"
#include "maps/scenario.h"

namespace s2t::dlm::model {
class DirectiveModel;
}

namespace s2t::guidance {

/// What a trial runs.
struct TrialOptions {
  int sessions = 20;       ///< sessions per scenario (the paper had 3)
  std::uint64_t seed = 0;  ///< layouts, leaders, plans
  LeaderOptions leader;    ///< the person's habits; style and mode are set per session
  SessionOptions session;  ///< the robot's planning and driving
};

/// One session of a trial.
struct TrialSession {
  maps::Scenario layout;  ///< where the robot, targets and obstacles were
  std::string leader;     ///< the leader style's name
  SessionResult result;
};

/// A trial's statistics (means over sessions).
struct TrialStats {
  std::string scenario;  ///< the scenario's name
  TrialKind kind = TrialKind::kFree;
  int sessions = 0;
  int successes = 0;            ///< every target within the success radius, no collision
  int collisions = 0;           ///< sessions with a collision
  int failed_plans = 0;         ///< commands the planner could not answer (the robot stayed)
  double success_radius = 0.5;  ///< m
  double mean_error_m = 0, median_error_m = 0, max_error_m = 0;
  double mean_directives = 0;
  double mean_planning_s = 0;  ///< wall-clock compute per session
  double mean_driving_s = 0;   ///< simulated driving per session
  double mean_replans = 0;     ///< re-plans while driving, per session
  int sessions_with_replans = 0;
  double mean_stops = 0;  ///< collision-monitor stops, per session
  /// Least footprint clearance of every executed path of every session (the world's distance
  /// field, m; negative inside an obstacle; +infinity when nothing moved).
  double min_clearance_m = 0;
  double median_replan_ms = 0;  ///< wall-clock of one re-plan (0: none)
  std::vector<TrialSession> runs;

  double successRate() const { return sessions ? double(successes) / sessions : 0.0; }
};

/// The leader's way of speaking for a scenario: implicit for the implicit trial.
LeaderMode modeFor(TrialKind kind);

/// One session's layout of `scenario` (see the contract above). Throws
/// std::runtime_error when no layout fits the area (a scenario far smaller than 8 m x 8 m).
maps::Scenario layOut(const maps::Scenario& scenario, std::uint64_t seed);

/// Runs the trial (see the contract above). Throws std::invalid_argument for a null model.
TrialStats runTrial(const maps::Scenario& scenario, std::shared_ptr<const dlm::model::DirectiveModel> model,
                    const TrialOptions& options = {});

}  // namespace s2t::guidance
