#pragma once
// The options of every stage after the DLM, in one struct: the Planner
// (planner.h) is configured with it, and it hands the same struct to the
// DlmPlanner (dlm_planner.h), which reads the stage fields it needs.
// Units: metres, radians.

#include <algorithm>
#include <thread>

#include "constraints/trajectory_projection.h"
#include "planning/prior_sampler.h"

namespace s2t::planning {

/// 2, or 1 on a machine with one core (or one that does not say).
inline int defaultSampleThreads() {
  return std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 2);
}

struct PlannerOptions {
  /// The tube OMPL draws from. Its seed: the DlmPlanner uses it as given; the
  /// Planner replaces it by one derived from each query's seed.
  PriorSamplerOptions sampler;
  /// Ipopt. Its stop fields (deadline, cancel, should_stop) and its wall clock (time_limit_s)
  /// are not read: the plan's StopCondition (stop_condition.h) stops the projection too, and
  /// max_iterations bounds it, so the answer never depends on the machine's load. Its `margin`
  /// (at least one voxel) is the floor under safety_margin; its `margins` are not read
  /// (the DlmPlanner sets them).
  constraints::ProjectionOptions projection;
  /// m, the footprint clearance (World::clearance()) every path keeps from every obstacle,
  /// giving way near an end that is itself closer (safety_margin.h): a hard constraint where
  /// it can be met; else the largest of marginLevels() that can, down to the floor
  /// (projection.margin), and PlanResult::margin_met says so. Below the floor: the floor.
  /// Negative or not finite: kBadRequest.
  double safety_margin = 0.15;
  bool use_prior_sampler = true;     ///< false: the inner RRTConnect samples uniformly
  bool accept_free_prior = true;     ///< false: always plan and project (benchmarks)
  double waypoint_step = 0.05;       ///< m, most a body point moves between two optimised poses
  double verify_step = 0.02;         ///< m, the dense FCL check (and OMPL's motion checks)
  double goal_tolerance = 0.05;      ///< m, how near OMPL must reach the goal (Planner)
  double max_goal_adjustment = 1.5;  ///< m, farthest a goal inside an obstacle may move (Planner)
  /// m: a free goal whose footprint clearance is under this is moved like one inside an obstacle
  /// (to the nearest pose that keeps the safety margin, else this, within max_goal_adjustment;
  /// kept where it is when none is near). 0: only goals inside an obstacle move. A robot whose
  /// pose estimate is off by sigma sets a few sigma (guided sessions: 3 sigma).
  double goal_clearance = 0.0;
  int ddim_steps = 10;  ///< DLM denoising iterations (Planner)
  /// Threads the DLM's K samples are split over: the planning thread and sample_threads - 1
  /// helpers (dlm::model::SampleOptions::threads; the same samples). Default 2 where the machine
  /// has two cores or more: on the 2-core CPU sampling took 35 % less time with the second core
  /// free and 4 % more with it busy (docs/BENCHMARKS.md). Below 1 counts as 1.
  int sample_threads = defaultSampleThreads();
  /// A heard command (PlanQuery::heard) less sure than this is answered kAskToRepeat, not with
  /// a motion. 0: every transcript is planned. The speech front end's own recommendation,
  /// tuned on its tuning voices, is speech::kRecommendedMinConfidence (speech/recognizer.h).
  double min_transcript_confidence = 0.0;
};

}  // namespace s2t::planning
