#pragma once
// The Ipopt projection of a motion prior onto a collision-free SE(2) path.
//
// Contract: input a prior (N >= 2 world-frame poses, time-ordered; headings
// are unwrapped here, so wrapped ones are fine), an initial guess (any number >= 2 of poses; it is
// resampled to N by arc length, so an OMPL path can seed the solve) and the
// clearance of the robot's footprint (the distance field's circle cover).
// Output N poses, one per prior pose (the prior is time-aligned with the
// result): pose 0 is the prior's first pose and pose N-1 its last (both are
// fixed), every other pose i keeps each footprint circle at least `margins[i]`
// (m; `margin` everywhere when `margins` is empty) from the obstacles, and the path stays as near the prior as the
// obstacles allow while being smooth. With the differential-drive option the body-frame lateral velocity between
// consecutive poses is zero (the nonholonomic constraint); the holonomic default (a quadruped) leaves it free.
//
// The prior should be dense (see geometry::densify): clearance is constrained at
// the poses only, so the margin must cover the motion between two of them;
// a final dense FCL check of the result is the caller's job.
//
// Objective: prior_weight * sum_i (|p_i - prior_i|^2 + heading_weight *
// (theta_i - prior_theta_i)^2) + smoothness_weight * sum_i |second difference
// of (x, y, sqrt(heading_weight) theta)|^2. Metres and radians throughout.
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
  int iterations = 0;          ///< Ipopt iterations taken
  double objective = 0.0;      ///< final objective value
  double min_clearance = 0.0;  ///< least circle clearance over the free poses, m
  double max_lateral = 0.0;    ///< largest |body-frame lateral step|, m (differential drive check)
  /// Only with derivative_test: true when Ipopt's checker reported no error.
  bool derivative_test_passed = false;
  std::string message;  ///< Ipopt's status in words
  /// True for kSolved and kAcceptable.
  bool ok() const { return status == ProjectionStatus::kSolved || status == ProjectionStatus::kAcceptable; }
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
