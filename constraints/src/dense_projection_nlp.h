#pragma once
// The dense-pose form of the projection's Ipopt problem (private to constraints/): the original
// problem, kept to compare the knot problem against (ProjectionVariables::kDensePoses).
// - Variables: (x, y, theta) of each of the N poses; poses 0 and N-1 are fixed by their bounds.
// - Rows: for each free pose, one per footprint circle (clearance >= that pose's margin); then,
//   for differential drive, one per segment (knot_arc.h's chordLateral = 0).
// - Objective: the projection's prior pull and smoothness (trajectory_projection.h). Its Hessian
//   is exact (it is quadratic) and so is the nonholonomic rows'; the clearance rows' curvature
//   (second derivatives of the distance field) is left out, a Gauss-Newton-like model that
//   converges far faster here than L-BFGS on the stiff smoothness term.

#include <chrono>
#include <coin/IpTNLP.hpp>
#include <limits>
#include <vector>

#include "constraints/footprint_clearance.h"
#include "constraints/src/hessian_pattern.h"
#include "constraints/src/solve_stop.h"
#include "constraints/trajectory_projection.h"

namespace s2t::constraints::detail {

class DenseProjectionNlp : public Ipopt::TNLP {
 public:
  using Index = Ipopt::Index;
  using Number = Ipopt::Number;

  /// `prior` and `guess`: N poses each (headings continuous). All are referenced, not copied:
  /// they outlive the solve.
  DenseProjectionNlp(const FootprintClearance& clearance, const geometry::Path2& prior, const geometry::Path2& guess,
                     const ProjectionOptions& options);

  geometry::Path2 solution;  ///< N poses of the last iterate Ipopt reported
  double objective = 0.0;
  /// The last iterate's largest row or bound violation (Ipopt's unscaled max norm).
  double violation = std::numeric_limits<double>::infinity();
  SolveStop stop;  ///< why a caller's stop ended the solve, if it did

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
  Index clearanceRows() const { return (n_ - 2) * circles_; }
  Index lateralRows() const { return o_.kinematics == Kinematics::kDifferentialDrive ? n_ - 1 : 0; }
  static geometry::Pose2 poseAt(const Number* x, Index i) { return {x[3 * i], x[3 * i + 1], x[3 * i + 2]}; }
  void buildHessianStructure();

  HessianPattern hessian_;

  const FootprintClearance& clearance_;
  const geometry::Path2& prior_;
  const geometry::Path2& guess_;
  const ProjectionOptions& o_;
  const Index n_, circles_;
  const std::chrono::steady_clock::time_point started_;
};

}  // namespace s2t::constraints::detail
