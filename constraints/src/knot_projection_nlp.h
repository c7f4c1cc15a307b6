#pragma once
// The knot form of the projection's Ipopt problem (private to constraints/):
// the variables are the (x, y, theta) of the K knots of a KnotPath, the dense
// poses are the map's fixed linear image of them, and
// - the objective is the projection's prior pull and smoothness on the dense
//   poses (the contract in trajectory_projection.h), with the smoothness
//   weight scaled by K-1 over N-1: a linear map bends only at the knots, and
//   one kink at a knot then costs what the same turn spread over the dense
//   poses of a knot span cost the dense problem, so the two trade smoothness
//   against the prior alike. It is quadratic in the knots, A^T Q A, so its
//   Hessian is exact and constant;
// - one clearance row per (dense pose, footprint circle) in `rows` (the caller picks them: the
//   circles near an obstacle, not every circle of a pose near one), with exact first
//   derivatives by the chain rule (the field's gradient times the map's two
//   weights). Their curvature is left out, as in the dense problem.
// - for differential drive (ProjectionOptions::kinematics), the dense poses of the rows are
//   taken on the arc of their span (knot_arc.h) instead of its chord, and one more row per knot
//   span holds its chord along its mean heading (chordLateral = 0, exact first and second
//   derivatives), so that the arcs, and every dense pose on them, are drivable without sideways
//   motion. The objective stays on the chords' linear image, so its Hessian stays constant; an
//   arc leaves its chord by at most its sagitta, L tan(|dtheta| / 4) / 2 for a span of chord L
//   turning by dtheta (about 0.6 cm for 0.1 m, arc_knot_spacing, turning half a radian). The free knots' headings
//   are bounded to a quarter turn either way of the prior's.
// Knots 0 and K-1 are fixed to the prior's ends by their bounds.

#include <Eigen/Core>
#include <chrono>
#include <coin/IpTNLP.hpp>
#include <limits>
#include <vector>

#include "constraints/footprint_clearance.h"
#include "constraints/knot_path.h"
#include "constraints/src/hessian_pattern.h"
#include "constraints/src/knot_arc.h"
#include "constraints/src/solve_stop.h"
#include "constraints/trajectory_projection.h"

namespace s2t::constraints::detail {

/// One clearance row of the knot problem: circle `circle` of dense pose `pose` keeps its margin.
struct ClearanceRow {
  std::size_t pose;    ///< dense index, in 1..N-2
  std::size_t circle;  ///< index into the footprint's circles
};

class KnotProjectionNlp : public Ipopt::TNLP {
 public:
  using Index = Ipopt::Index;
  using Number = Ipopt::Number;

  /// `prior`: N dense poses (headings continuous); `start`: K knots; `margins`: N values (the
  /// per-pose least clearance); `rows`: the clearance rows, by increasing pose. All are
  /// referenced, not copied: they outlive the solve.
  KnotProjectionNlp(const FootprintClearance& clearance, const KnotPath& knots, const geometry::Path2& prior,
                    const geometry::Path2& start, const std::vector<double>& margins,
                    const std::vector<ClearanceRow>& rows, const ProjectionOptions& options);

  geometry::Path2 solution;  ///< K knots of the last iterate Ipopt reported
  double objective = 0.0;
  /// The last iterate's largest row or bound violation (Ipopt's unscaled max norm).
  double violation = std::numeric_limits<double>::infinity();
  SolveStop stop;  ///< why a caller's stop ended the solve, if it did
  /// Stopped at a feasible iterate whose objective stalled (options.stall_tolerance).
  bool stalled = false;
  /// Ipopt's constr_viol_tol: a primal infeasibility at most this is feasible.
  static constexpr double kFeasible = 1e-5;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override;
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override;
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_l, Number* z_u, Index m,
                          bool init_lambda, Number* lambda) override;
  bool eval_f(Index n, const Number* x, bool new_x, Number& f) override;
  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* g) override;
  bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override;
  bool eval_jac_g(Index n, const Number* x, bool new_x, Index m, Index nele, Index* rows, Index* cols,
                  Number* values) override;
  bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index m, const Number* lambda, bool new_lambda,
              Index nele, Index* rows, Index* cols, Number* values) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj_value, Number inf_pr, Number inf_du,
                             Number mu, Number d_norm, Number regularization_size, Number alpha_du, Number alpha_pr,
                             Index ls_trials, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_l, const Number* z_u,
                         Index m, const Number* g, const Number* lambda, Number obj_value,
                         const Ipopt::IpoptData* ip_data, Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  /// Dense pose i of the knots x: on its span's chord, or on its arc for differential drive.
  geometry::Pose2 densePose(const Number* x, std::size_t i, SpanJacobian* jacobian = nullptr) const;
  static geometry::Pose2 knot(const Number* x, Index j);
  Index clearanceRows() const { return static_cast<Index>(rows_.size()); }
  /// One per knot span for differential drive (after the clearance rows), none otherwise.
  Index arcRows() const { return o_.kinematics == Kinematics::kDifferentialDrive ? k_ - 1 : 0; }
  static constexpr double kHalfPi = 1.5707963267948966;

  const FootprintClearance& clearance_;
  const KnotPath& knots_;
  const geometry::Path2& prior_;
  const geometry::Path2& start_;
  const std::vector<double>& margins_;
  const std::vector<ClearanceRow>& rows_;
  const ProjectionOptions& o_;
  const Index k_;
  const std::chrono::steady_clock::time_point started_;
  double last_objective_ = std::numeric_limits<double>::infinity();
  int still_ = 0;                      ///< consecutive feasible iterations with a stalled objective
  double coordinate_weight_[3];        ///< 1, 1, heading_weight: x, y, theta
  Eigen::MatrixXd m_;                  ///< K x K: prior_weight A^T A + smoothness (D A)^T (D A)
  Eigen::MatrixXd b_;                  ///< K x 3: prior_weight A^T p, one column per coordinate
  double e_[3];                        ///< prior_weight |p|^2 per coordinate
  HessianPattern hessian_;             ///< M's band per coordinate first, then the arc rows' entries
  std::size_t objective_entries_ = 0;  ///< how many of hessian_'s first entries are M's band
};

}  // namespace s2t::constraints::detail
