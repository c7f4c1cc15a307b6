#pragma once
// The DLM planner as an OMPL planner, so SimpleSetup and tools::Benchmark run
// it beside RRTConnect, RRT* and PRM* on the same problem.
//
// Contract: the problem's SpaceInformation must be over an SE2StateSpace in
// the World's frame (makeSpaceInformation(), se2.h); the problem has one start
// and a goal that is a GoalState (or any GoalSampleableRegion: one goal state
// is sampled). The prior (setPrior: world-frame poses, metres and radians,
// start first) is the DLM's consensus, its samples and their spread. solve():
//   1. if the prior is collision-free by the dense FCL check, keeps the safety
//      margin (safety_margin.h: checkMargin) and ends at the goal, it is the
//      answer as it is;
//   2. else the seed (setSeed), when one was given, ends at the goal and is free
//      by the dense FCL check, is the way to the goal; otherwise an inner
//      RRTConnect, whose StateSampler draws around the prior (prior_sampler.h,
//      the tube widened where the samples spread), finds one: first among the
//      states that keep the safety margin (ramped from the ends' own
//      clearance), for at most 1000 iterations, then among all free states;
//   3. Ipopt projects the prior (start and goal fixed) onto the free space,
//      keeping the safety margin (ramped near the ends) as a hard constraint,
//      using that way as its initial guess; with no prior the OMPL path itself
//      is smoothed the same way;
//   4. the result is verified by the dense FCL check; a level's solve that its
//      iteration budget ends is kept when its last iterate is feasible
//      (ProjectionResult::usable()); where the margin cannot be met
//      (infeasible, or the check fails) the projection is retried with
//      the next of marginLevels() down to the floor (at most 3 solves, a 4th
//      with a wider floor when the floor's clips a corner), then the verified
//      OMPL path is returned rather than nothing.
// Determinism: iteration budgets (Ipopt's max_iterations) end every solve, never a
// wall clock (projection.time_limit_s is not read), so the answer depends on the
// seed alone; the termination condition only decides whether it finished, and
// when it stopped the projection, stats().deadline_cut says so.
// The answer is the ProblemDefinition's solution path (an exact solution, as
// OMPL states; toPath() in se2.h gives it back as poses with continuous
// headings); stats() explains how it was found. The termination condition is
// the one stop of every stage (OMPL and Ipopt). The planner does not change
// the problem's state space (the prior sampler lives on an inner copy).
//
// Settings: OMPL parameters (params(), printSettings(), tools::Benchmark):
// tube_width, heading_width, tube_weight, spread_gain, use_prior_sampler,
// accept_free_prior, waypoint_step, verify_step, margin (safety_margin),
// margin_floor (projection.margin); the same fields as options()
// (planner_options.h). One solve at a time per planner object; Ipopt
// solves are serialised process-wide.

#include <ompl/base/Planner.h>

#include <functional>
#include <memory>
#include <vector>

#include "constraints/trajectory_projection.h"
#include "geometry/pose.h"
#include "planning/planner_options.h"
#include "planning/prior_sampler.h"
#include "planning/se2.h"
#include "planning/world.h"

namespace s2t::planning {

/// What the last solve did, stage by stage (diagnostics; the path is the pdef's).
struct DlmPlannerStats {
  bool prior_was_free = false;  ///< step 1 answered
  bool projected = false;       ///< step 3 produced the answer
  bool seeded = false;          ///< step 2 took the seed (OMPL did not run)
  constraints::ProjectionStatus projection = constraints::ProjectionStatus::kSolved;
  int iterations = 0;       ///< Ipopt iterations, all tries
  double margin_level = 0;  ///< m, the margin the projected answer was solved for (0 unless projected)
  /// The termination condition stopped the projection before it finished: a projected answer is
  /// then Ipopt's last iterate, verified by FCL but not converged; without one, solve() answers
  /// TIMEOUT rather than the unprojected OMPL path.
  bool deadline_cut = false;
  double planning_ms = 0, optimization_ms = 0, verification_ms = 0;
  geometry::Path2 ompl_path;  ///< step 2's path, the seed or OMPL's (headings continuous); empty if it did not run
};

class DlmPlanner : public ompl::base::Planner {
 public:
  DlmPlanner(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const World> world,
             PlannerOptions options = {});
  ~DlmPlanner() override;

  /// The consensus (the projection's reference), the samples (the tube) and
  /// the samples' spread per consensus pose (m; empty: the tube's width
  /// everywhere); world frame, start first. An empty prior: plan and smooth only.
  void setPrior(geometry::Path2 prior, std::vector<geometry::Path2> samples = {}, std::vector<double> spread = {});
  /// A way to the goal (world frame, start first) to start the projection from instead of
  /// OMPL's, if it is free when solve() runs (step 2); empty: none. A re-plan passes the rest of
  /// the path it drives, so Ipopt starts near its last answer.
  void setSeed(geometry::Path2 seed) { seed_ = std::move(seed); }
  void setOptions(const PlannerOptions& options) { options_ = options; }
  const PlannerOptions& options() const { return options_; }

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;

  /// The stages of the last solve.
  const DlmPlannerStats& stats() const { return stats_; }

  // The OMPL parameters' accessors (fields of options()).
  void setTubeWidth(double v) { options_.sampler.width = v; }
  double getTubeWidth() const { return options_.sampler.width; }
  void setHeadingWidth(double v) { options_.sampler.heading_width = v; }
  double getHeadingWidth() const { return options_.sampler.heading_width; }
  void setTubeWeight(double v) { options_.sampler.weight = v; }
  double getTubeWeight() const { return options_.sampler.weight; }
  void setSpreadGain(double v) { options_.sampler.spread_gain = v; }
  double getSpreadGain() const { return options_.sampler.spread_gain; }
  void setUsePriorSampler(bool v) { options_.use_prior_sampler = v; }
  bool getUsePriorSampler() const { return options_.use_prior_sampler; }
  void setAcceptFreePrior(bool v) { options_.accept_free_prior = v; }
  bool getAcceptFreePrior() const { return options_.accept_free_prior; }
  void setWaypointStep(double v) { options_.waypoint_step = v; }
  double getWaypointStep() const { return options_.waypoint_step; }
  void setVerifyStep(double v) { options_.verify_step = v; }
  double getVerifyStep() const { return options_.verify_step; }
  void setMargin(double v) { options_.safety_margin = v; }
  double getMargin() const { return options_.safety_margin; }
  void setMarginFloor(double v) { options_.projection.margin = v; }
  double getMarginFloor() const { return options_.projection.margin; }

 private:
  geometry::Path2 runOmpl(const geometry::Pose2& start, const geometry::Pose2& goal,
                          const ompl::base::PlannerTerminationCondition& ptc);
  /// One RRTConnect search from `start` to `goal` among the valid states that `keeps` (if set)
  /// accepts too.
  geometry::Path2 searchOmpl(const geometry::Pose2& start, const geometry::Pose2& goal,
                             const ompl::base::PlannerTerminationCondition& ptc,
                             const std::function<bool(const geometry::Pose2&)>& keeps);
  geometry::Path2 project(const geometry::Path2& reference, const geometry::Path2& guess,
                          const ompl::base::PlannerTerminationCondition& ptc);

  std::shared_ptr<const World> world_;
  PlannerOptions options_;
  geometry::Path2 prior_;
  geometry::Path2 seed_;
  std::vector<geometry::Path2> samples_;
  std::vector<double> spread_;
  DlmPlannerStats stats_;
};

}  // namespace s2t::planning
