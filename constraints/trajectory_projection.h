#pragma once
// The Ipopt projection of a motion prior onto a collision-free SE(2) path.
//
// Contract: input a prior (N >= 2 world-frame poses, time-ordered; headings
// are unwrapped here, so wrapped ones are fine), an initial guess (any number >= 2 of poses; it is
// resampled to N by arc length, so an OMPL path can seed the solve) and the
// clearance of the robot's footprint (the distance field's circle cover).
// Output N poses, one per prior pose (the prior is time-aligned with the
// result): pose 0 is the prior's first pose and pose N-1 its last (both are
// fixed), and when ok() every other pose i keeps each footprint circle at least `margins[i]`
// (m; `margin` everywhere when `margins` is empty; to Ipopt's 1e-5 m) from the obstacles, and the
// path stays as near the prior as the obstacles allow while being smooth. With the
// differential-drive option the body-frame lateral velocity between consecutive poses is zero
// (the nonholonomic constraint); the holonomic default (a quadruped) leaves it free.
//
// What Ipopt optimises (ProjectionOptions::variables):
// - kKnots, the default: the (x, y, theta) of a pose every `knot_spacing` m of the prior's
//   combined length (`arc_knot_spacing` for differential drive; constraints/knot_path.h; ends
//   fixed), the N output poses being a fixed, sparse, linear (convex) image of them (on arcs
//   between them for differential drive, below). Clearance rows are taken for the footprint circles
//   of the dense poses that are near an obstacle only (that circle's clearance at the prior or the
//   start below margin + `constraint_band`), with exact first derivatives by the chain rule; after a
//   solve any other circle below its margin joins them and the problem is solved again from the
//   answer (at most `max_rounds` solves, all within max_iterations). A pose still below its margin
//   after the last round is kFailed. The start is the prior where the prior keeps its margin and the
//   guess where it crosses an obstacle (`seed_from_prior`). The solve stops as kAcceptable at a
//   feasible iterate once the objective has stalled (`stall_tolerance`). For differential drive each
//   knot span is driven as a circular arc (its chord along the mean of its end headings, one row per
//   span; at least three spans, since one arc joins two poses only when they already lie on one),
//   the dense poses lie on the arcs, and the clearance rows are taken there: the output has no
//   sideways motion at any spacing, to Ipopt's tolerance (`max_lateral`).
// - kDensePoses: the (x, y, theta) of every pose, clearance rows at every free pose (the
//   original problem, kept to compare against).
// Either way clearance holds at the N poses only, so the prior should be dense (see
// geometry::densify) and the margin must cover the motion between two of them; a final dense FCL
// check of the result is the caller's job.
//
// Objective, on the N poses: prior_weight * sum_i (|p_i - prior_i|^2 + heading_weight *
// (theta_i - prior_theta_i)^2) + smoothness_weight * sum_i |second difference of (x, y,
// sqrt(heading_weight) theta)|^2; for the knot problem the smoothness weight is scaled by
// (K-1)/(N-1) (knot_path.h says why). It is quadratic, so its Hessian is exact (A^T Q A for the
// knots); the clearance rows' curvature is left out. Metres and radians throughout.
//
// Determinism: iteration counts, not clocks, end a solve unless a time limit, deadline or stop is
// set: the same input gives the same output.
//
// Thread-safety: project() is const and may be called from several threads,
// but Ipopt's linear solver (MUMPS) is not thread-safe, so every solve of the
// process takes one global lock: solves run one at a time.

#include <atomic>
#include <chrono>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "constraints/footprint_clearance.h"
#include "geometry/pose.h"
#include "maps/scenario.h"

namespace s2t::constraints {

/// Which motions the base can make between two poses.
enum class Kinematics {
  kHolonomic,          ///< any SE(2) motion (a quadruped, an omni base): the default
  kDifferentialDrive,  ///< no sideways motion in the body frame (nonholonomic)
};

/// What the projection's Ipopt problem optimises.
enum class ProjectionVariables {
  kKnots,       ///< (x, y, theta) of the knots of a KnotPath; the dense poses are their linear image
  kDensePoses,  ///< (x, y, theta) of every dense pose (the original, larger problem)
};

/// Weights, limits and switches of one projection.
struct ProjectionOptions {
  double margin = 0.06;  ///< m, least circle clearance; at least one voxel
  /// m, per-pose least circle clearance, one per prior pose (0 and N-1, fixed, are not
  /// constrained), replacing `margin`: a caller ramps it near an end that is itself close to an
  /// obstacle (planning/safety_margin.h). Empty: `margin` everywhere. Another size, or a
  /// non-finite value, is kBadInput.
  std::vector<double> margins;
  double prior_weight = 1.0;          ///< pull towards the time-aligned prior
  double heading_weight = 0.1;        ///< m^2 per rad^2: how much a radian of heading counts
  double smoothness_weight = 1000.0;  ///< penalty on second differences (per pose, at 5 cm spacing)
  Kinematics kinematics = Kinematics::kHolonomic;
  int max_iterations = 300;  ///< Ipopt iterations: what bounds a solve by default
  /// Wall-clock limit of the solve itself; none by default, since a clock makes the answer
  /// depend on the machine's load (the same prior gave another path under ASan or ctest -j2).
  double time_limit_s = std::numeric_limits<double>::infinity();
  double tolerance = 1e-6;  ///< Ipopt's convergence tolerance
  /// Keep x, y inside this rectangle (the map's area); none: unbounded.
  std::optional<geometry::Area> bounds;
  /// Stop early when this is reached (a caller's deadline), as a time limit.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  /// Stop early when this becomes true (cancellation); not owned.
  const std::atomic<bool>* cancel = nullptr;
  /// Stop early when this returns true (e.g. an OMPL termination condition); counts as cancelled.
  std::function<bool()> should_stop;
  /// Use Ipopt's L-BFGS instead of the exact objective Hessian (slower here:
  /// the smoothness term is stiff). The clearance curvature is never used.
  bool limited_memory_hessian = false;
  /// Run Ipopt's first-order derivative test at the initial point (slow; tests).
  bool derivative_test = false;
  /// What Ipopt optimises (see the contract at the top): the knots (the default), or every
  /// dense pose (the original problem, kept to compare against; bench_planner --compare-projection).
  ProjectionVariables variables = ProjectionVariables::kKnots;
  /// m of combined length (translation + body radius * rotation) between two knots
  /// (constraints/knot_path.h). Not positive or not finite: every pose a knot.
  double knot_spacing = 0.25;
  /// m, the same for differential drive, whose spans are arcs: at 0.25 m the arcs bent too
  /// coarsely for the tracker near obstacles (a guided session's box, driven round on 4 of 8
  /// seeds against 8 of 8 at 0.1 m; tests/guidance/session_test.cpp).
  double arc_knot_spacing = 0.1;
  /// m: a footprint circle of a dense pose gets a clearance row when its clearance at the prior
  /// or at the start is below the pose's margin plus this (knot problem; the dense-pose problem
  /// constrains every circle of every free pose); infinite: every circle of every free pose.
  double constraint_band = 0.1;
  /// Knot problem: start from the prior where it keeps its margin and from the guess only where
  /// the prior crosses an obstacle (blended over two knot spacings each side); false: the guess.
  bool seed_from_prior = true;
  /// Knot problem: stop as kAcceptable at a feasible iterate once the objective has changed by
  /// at most this (relative to max(1, |f|)) for 3 iterations in a row; 0: Ipopt's tolerances only.
  double stall_tolerance = 1e-4;
  /// Knot solves at most: after each, a dense pose below its margin joins the constrained ones
  /// and the problem is solved again from the last answer.
  int max_rounds = 3;
};

/// How a projection ended, for a caller to branch on.
enum class ProjectionStatus {
  kSolved,         ///< converged: every constraint holds
  kAcceptable,     ///< converged to Ipopt's acceptable level
  kMaxIterations,  ///< stopped at max_iterations; the path may violate constraints
  kTimedOut,       ///< time limit or deadline reached
  kCancelled,      ///< the cancel flag was raised
  kInfeasible,     ///< Ipopt found the constraints infeasible (e.g. a gap narrower than the body)
  kBadInput,       ///< fewer than 2 prior poses, a non-finite pose in the prior or the guess, bad margins
  kFailed,         ///< any other Ipopt failure
};

/// The answer of project().
struct ProjectionResult {
  ProjectionStatus status = ProjectionStatus::kFailed;
  geometry::Path2 path;        ///< N poses (the last iterate when not converged; empty for kBadInput)
  int iterations = 0;          ///< Ipopt iterations taken (all rounds together)
  int variables = 0;           ///< Ipopt's variables (3 per knot or per dense pose)
  int constrained_poses = 0;   ///< dense poses with clearance rows, in the last round
  int clearance_rows = 0;      ///< Ipopt's clearance rows (one per constrained circle), in the last round
  int rounds = 0;              ///< Ipopt solves (the knot problem's rounds; 1 for dense poses)
  double objective = 0.0;      ///< final objective value
  double min_clearance = 0.0;  ///< least circle clearance over the free poses, m
  double max_lateral = 0.0;    ///< largest |body-frame lateral step|, m (differential drive check)
  /// Only with derivative_test: true when Ipopt's checker reported no error.
  bool derivative_test_passed = false;
  /// The path keeps every row to Ipopt's constr_viol_tol (each pose's margins, and for
  /// differential drive no sideways motion): true for a converged result, and for a
  /// kMaxIterations result whose last iterate was feasible though its objective was still falling.
  bool feasible = false;
  std::string message;  ///< Ipopt's status in words
  /// True for kSolved and kAcceptable.
  bool ok() const { return status == ProjectionStatus::kSolved || status == ProjectionStatus::kAcceptable; }
  /// ok(), or a feasible last iterate of a solve its iteration limit ended: a path that keeps the
  /// margins, not the nearest to the prior that does. (A margin that Ipopt reaches but cannot
  /// polish within the limit is kept, not given up for a smaller one.)
  bool usable() const { return ok() || (status == ProjectionStatus::kMaxIterations && feasible); }
};

/// Projects priors onto the free space of one map. Immutable.
class TrajectoryProjection {
 public:
  /// Throws std::invalid_argument for a null clearance.
  explicit TrajectoryProjection(std::shared_ptr<const FootprintClearance> clearance);

  /// Solves the projection (see the contract at the top). An empty guess
  /// means "start from the prior".
  ProjectionResult project(const geometry::Path2& prior, const geometry::Path2& initial_guess,
                           const ProjectionOptions& options = {}) const;

  const FootprintClearance& clearance() const { return *clearance_; }

 private:
  bool projectKnots(const geometry::Path2& prior, const geometry::Path2& guess, const ProjectionOptions& options,
                    ProjectionResult& result) const;

  std::shared_ptr<const FootprintClearance> clearance_;
};

/// `guess` resampled to one pose per prior pose: prior pose i, at fraction s
/// of the prior's combined length (translation + body_radius * rotation),
/// gets the guess's pose at fraction s of its own; each heading is unwrapped
/// to within pi of the prior's. How an OMPL path seeds the projection.
geometry::Path2 alignToPrior(const geometry::Path2& guess, const geometry::Path2& prior, double body_radius);

/// "solved", "acceptable", "max iterations", ...
std::string toString(ProjectionStatus status);

}  // namespace s2t::constraints
