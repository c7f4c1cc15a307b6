#pragma once
// The DLM planner as an OMPL planner, so SimpleSetup and tools::Benchmark run
// it beside RRTConnect, RRT* and PRM* on the same problem.
//
// Contract: the problem's SpaceInformation must be over an SE2StateSpace in
// the World's frame; the problem has one start and a goal that is a
// GoalState (or any GoalSampleableRegion: one goal state is sampled). The
// prior (setPrior: world-frame poses, metres and radians, start first) is the
// DLM's consensus and its samples. solve():
//   1. if the prior is collision-free by the dense FCL check and ends at the
//      goal, it is the answer as it is;
//   2. else an inner RRTConnect, whose StateSampler draws around the prior
//      (prior_sampler.h), finds a way to the goal;
//   3. Ipopt projects the prior (start and goal fixed) onto the free space,
//      using that way as its initial guess; with no prior the OMPL path itself
//      is smoothed the same way;
//   4. the result is verified by the dense FCL check; a failed projection is
//      retried once with a wider margin, then the verified OMPL path is
//      returned rather than nothing.
// The termination condition is honoured by every stage. The planner does not
// change the problem's state space (the prior sampler lives on an inner copy).
// One solve at a time per planner object; Ipopt solves are serialised process-wide.

#include <ompl/base/Planner.h>

#include <memory>
#include <vector>

#include "constraints/trajectory_projection.h"
#include "geometry/pose.h"
#include "planning/prior_sampler.h"
#include "planning/world.h"

namespace s2t::planning {

/// Options of the planner's stages.
struct DlmPlannerOptions {
  PriorSamplerOptions sampler;
  constraints::ProjectionOptions projection;
  bool use_prior_sampler = true;  ///< false: the inner RRTConnect samples uniformly
  bool accept_free_prior = true;  ///< false: always plan and project (benchmarks)
  double waypoint_step = 0.05;    ///< m, most a body point moves between optimised poses
  double verify_step = 0.02;      ///< m, dense FCL check
};

/// What the last solve did, stage by stage.
struct DlmPlannerReport {
  bool prior_was_free = false;  ///< step 1 answered
  bool projected = false;       ///< step 3 produced the answer
  constraints::ProjectionStatus projection = constraints::ProjectionStatus::kSolved;
  int iterations = 0;  ///< Ipopt iterations, all tries
  double planning_ms = 0, optimization_ms = 0, verification_ms = 0;
  geometry::Path2 ompl_path;  ///< step 2's path (headings continuous), empty if it did not run
  geometry::Path2 path;       ///< the verified answer, empty on failure
};

class DlmPlanner : public ompl::base::Planner {
 public:
  DlmPlanner(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const World> world,
             DlmPlannerOptions options = {});
  ~DlmPlanner() override;

  /// The consensus (the projection's reference) and the samples (the tube);
  /// world frame, start first. An empty prior: plan and smooth only.
  void setPrior(geometry::Path2 prior, std::vector<geometry::Path2> samples = {});
  void setOptions(const DlmPlannerOptions& options) { options_ = options; }
  const DlmPlannerOptions& options() const { return options_; }

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;

  /// The stages of the last solve.
  const DlmPlannerReport& report() const { return report_; }

 private:
  geometry::Path2 runOmpl(const geometry::Pose2& start, const geometry::Pose2& goal,
                      const ompl::base::PlannerTerminationCondition& ptc);
  geometry::Path2 project(const geometry::Path2& reference, const geometry::Path2& guess,
                      const ompl::base::PlannerTerminationCondition& ptc);

  std::shared_ptr<const World> world_;
  DlmPlannerOptions options_;
  geometry::Path2 prior_;
  std::vector<geometry::Path2> samples_;
  DlmPlannerReport report_;
};

/// An SE(2) state space bounded by the world's area, and a SpaceInformation on
/// it whose validity checker is World::isFree and whose motion checks are
/// `step` m apart: the setup the plugin, the tests and the benchmark share.
ompl::base::SpaceInformationPtr makeSpaceInformation(const std::shared_ptr<const World>& world, double step = 0.02);

/// OMPL's SE(2) path as poses, headings unwrapped to be continuous.
geometry::Path2 toPath(const std::vector<ompl::base::State*>& states);

}  // namespace s2t::planning
