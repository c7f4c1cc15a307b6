#include "constraints/src/knot_projection_nlp.h"

#include <algorithm>
#include <cmath>
#include <coin/IpIpoptCalculatedQuantities.hpp>

#include "constraints/src/knot_arc.h"

namespace s2t::constraints::detail {

KnotProjectionNlp::KnotProjectionNlp(const FootprintClearance& clearance, const KnotPath& knots,
                                     const geometry::Path2& prior, const geometry::Path2& start,
                                     const std::vector<double>& margins, const std::vector<ClearanceRow>& rows,
                                     const ProjectionOptions& options)
    : clearance_(clearance),
      knots_(knots),
      prior_(prior),
      start_(start),
      margins_(margins),
      rows_(rows),
      o_(options),
      k_(static_cast<Index>(knots.knots())),
      started_(std::chrono::steady_clock::now()),
      coordinate_weight_{1.0, 1.0, options.heading_weight} {
  const std::size_t n = knots.poses();
  // Row i of A: weight 1 - t_i on knot j, t_i on knot j+1.
  const auto addRow = [&](std::size_t i, double scale, std::vector<std::pair<Index, double>>& row) {
    const Index j = static_cast<Index>(knots.segment(i));
    row.emplace_back(j, scale * (1 - knots.weight(i)));
    row.emplace_back(j + 1, scale * knots.weight(i));
  };
  m_ = Eigen::MatrixXd::Zero(k_, k_);
  b_ = Eigen::MatrixXd::Zero(k_, 3);
  e_[0] = e_[1] = e_[2] = 0.0;
  std::vector<std::pair<Index, double>> row;
  for (std::size_t i = 0; i < n; ++i) {
    row.clear();
    addRow(i, 1.0, row);
    const double p[3] = {prior[i].x, prior[i].y, prior[i].theta};
    for (const auto& [a, va] : row) {
      for (const auto& [b, vb] : row) m_(a, b) += options.prior_weight * va * vb;
      for (int c = 0; c < 3; ++c) b_(a, c) += options.prior_weight * va * p[c];
    }
    for (int c = 0; c < 3; ++c) e_[c] += options.prior_weight * p[c] * p[c];
  }
  const double smoothness =
      options.smoothness_weight * double(knots.knots() - 1) / double(std::max<std::size_t>(1, n - 1));
  for (std::size_t i = 1; i + 1 < n; ++i) {
    row.clear();
    addRow(i - 1, 1.0, row);
    addRow(i, -2.0, row);
    addRow(i + 1, 1.0, row);
    for (const auto& [a, va] : row)
      for (const auto& [b, vb] : row) m_(a, b) += smoothness * va * vb;
  }
  // Every dense pose lies in one knot span, so a second difference reaches at most 3 knots on.
  for (Index j = 0; j < k_; ++j)
    for (Index l = std::max<Index>(0, j - 3); l <= j; ++l)
      for (Index c = 0; c < 3; ++c) hessian_.add(3 * j + c, 3 * l + c);
  objective_entries_ = hessian_.size();
  for (Index j = 0; j < arcRows(); ++j) hessian_.addChordLateral(3 * j);
}

bool KnotProjectionNlp::get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) {
  n = 3 * k_;
  m = clearanceRows() + arcRows();
  nnz_jac = 6 * m;
  nnz_h = static_cast<Index>(hessian_.size());
  style = C_STYLE;
  return true;
}

bool KnotProjectionNlp::get_bounds_info(Index, Number* xl, Number* xu, Index m, Number* gl, Number* gu) {
  const double inf = 2e19;
  const auto& index = knots_.knotIndices();
  for (Index j = 0; j < k_; ++j) {
    const bool fixed = j == 0 || j == k_ - 1;
    const geometry::Pose2& p = prior_[index[j]];
    const double v[3] = {p.x, p.y, p.theta};
    for (int c = 0; c < 3; ++c) {
      xl[3 * j + c] = fixed ? v[c] : -inf;
      xu[3 * j + c] = fixed ? v[c] : inf;
    }
    // Each dense pose is a convex combination of two knots: bounding the knots bounds them all.
    if (!fixed && o_.bounds) {
      xl[3 * j] = o_.bounds->min.x();
      xu[3 * j] = o_.bounds->max.x();
      xl[3 * j + 1] = o_.bounds->min.y();
      xu[3 * j + 1] = o_.bounds->max.y();
    }
    // Arcs: a quarter turn either way of the prior's heading keeps every span's half turn h far
    // inside the arc's |h| < pi (knot_arc.h), whatever Ipopt tries.
    if (!fixed && arcRows() > 0) {
      xl[3 * j + 2] = p.theta - kHalfPi;
      xu[3 * j + 2] = p.theta + kHalfPi;
    }
  }
  for (Index r = 0; r < m; ++r) {
    const bool clearance_row = r < clearanceRows();
    gl[r] = clearance_row ? margins_[rows_[r].pose] : 0.0;
    gu[r] = clearance_row ? inf : 0.0;
  }
  return true;
}

bool KnotProjectionNlp::get_starting_point(Index, bool init_x, Number* x, bool, Number*, Number*, Index, bool,
                                           Number*) {
  if (!init_x) return false;
  const auto& index = knots_.knotIndices();
  for (Index j = 0; j < k_; ++j) {
    // The fixed ends come from the prior whatever the start says.
    const geometry::Pose2& p = (j == 0 || j == k_ - 1) ? prior_[index[j]] : start_[j];
    x[3 * j] = p.x;
    x[3 * j + 1] = p.y;
    x[3 * j + 2] = p.theta;
  }
  return true;
}

// f = sum_c w_c (z_c^T M z_c - 2 b_c^T z_c + e_c), z_c the knots' coordinate c (stride 3).
bool KnotProjectionNlp::eval_f(Index, const Number* x, bool, Number& f) {
  f = 0.0;
  for (int c = 0; c < 3; ++c) {
    const Eigen::Map<const Eigen::VectorXd, 0, Eigen::InnerStride<3>> z(x + c, k_);
    f += coordinate_weight_[c] * (z.dot(m_ * z) - 2 * b_.col(c).dot(z) + e_[c]);
  }
  return true;
}

bool KnotProjectionNlp::eval_grad_f(Index, const Number* x, bool, Number* g) {
  for (int c = 0; c < 3; ++c) {
    const Eigen::Map<const Eigen::VectorXd, 0, Eigen::InnerStride<3>> z(x + c, k_);
    Eigen::Map<Eigen::VectorXd, 0, Eigen::InnerStride<3>> out(g + c, k_);
    out = 2 * coordinate_weight_[c] * (m_ * z - b_.col(c));
  }
  return true;
}

geometry::Pose2 KnotProjectionNlp::densePose(const Number* x, std::size_t i, SpanJacobian* jacobian) const {
  const Index j = static_cast<Index>(knots_.segment(i));
  const double t = knots_.weight(i);
  const Number *a = x + 3 * j, *b = x + 3 * (j + 1);
  if (arcRows() > 0) return arcPose({a[0], a[1], a[2]}, {b[0], b[1], b[2]}, t, jacobian);
  if (jacobian) {
    jacobian->setZero();
    for (int k = 0; k < 3; ++k) {
      (*jacobian)(k, k) = 1 - t;
      (*jacobian)(k, 3 + k) = t;
    }
  }
  return {(1 - t) * a[0] + t * b[0], (1 - t) * a[1] + t * b[1], (1 - t) * a[2] + t * b[2]};
}

geometry::Pose2 KnotProjectionNlp::knot(const Number* x, Index j) {
  return {x[3 * j], x[3 * j + 1], x[3 * j + 2]};
}

bool KnotProjectionNlp::eval_g(Index, const Number* x, bool, Index, Number* g) {
  geometry::Pose2 pose;
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    if (r == 0 || rows_[r].pose != rows_[r - 1].pose) pose = densePose(x, rows_[r].pose);  // rows come by pose
    g[r] = clearance_.circleClearance(pose, rows_[r].circle);
  }
  for (Index j = 0; j < arcRows(); ++j) g[clearanceRows() + j] = chordLateral(knot(x, j), knot(x, j + 1));
  return true;
}

// d g / d (knot_j, knot_j+1) = grad^T d pose / d (knot_j, knot_j+1): the chain rule through the
// map (two weights per coordinate) or the arc (knot_arc.h).
bool KnotProjectionNlp::eval_jac_g(Index, const Number* x, bool, Index, Index, Index* rows, Index* cols,
                                   Number* values) {
  Index e = 0;
  if (!values) {
    for (std::size_t r = 0; r < rows_.size(); ++r) {
      const Index j = static_cast<Index>(knots_.segment(rows_[r].pose));
      for (Index v = 0; v < 6; ++v, ++e) {
        rows[e] = static_cast<Index>(r);
        cols[e] = 3 * j + v;  // x_j, y_j, theta_j, x_j+1, y_j+1, theta_j+1
      }
    }
    for (Index j = 0; j < arcRows(); ++j)
      for (Index v = 0; v < 6; ++v, ++e) {
        rows[e] = clearanceRows() + j;
        cols[e] = 3 * j + v;
      }
    return true;
  }
  SpanJacobian jacobian;
  Eigen::Vector3d gradient;
  geometry::Pose2 pose;
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    if (r == 0 || rows_[r].pose != rows_[r - 1].pose) pose = densePose(x, rows_[r].pose, &jacobian);
    clearance_.circleClearance(pose, rows_[r].circle, &gradient);
    const Eigen::Matrix<double, 1, 6> row = gradient.transpose() * jacobian;
    for (int k = 0; k < 6; ++k) values[e++] = row[k];
  }
  Eigen::Matrix<double, 6, 1> d;
  for (Index j = 0; j < arcRows(); ++j) {
    chordLateral(knot(x, j), knot(x, j + 1), &d);
    for (int k = 0; k < 6; ++k) values[e++] = d[k];
  }
  return true;
}

// The objective's Hessian, exact and constant (2 w_c M per coordinate), and the arc rows' exact
// curvature. The clearance rows' curvature is left out, as in the dense problem: a
// Gauss-Newton-like model. Measured: adding their exact heading curvature (the circles turning
// with the body), or the field's own by central differences, made the Lagrangian's Hessian
// indefinite where the heading weight is small and took Ipopt several times more iterations.
bool KnotProjectionNlp::eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool,
                               Index, Index* rows, Index* cols, Number* values) {
  if (!values) {
    hessian_.copyTo(rows, cols);
    return true;
  }
  std::fill(values, values + hessian_.size(), 0.0);
  for (std::size_t e = 0; e < objective_entries_; ++e) {
    const Index c = hessian_.row(e) % 3;
    values[e] = obj_factor * 2 * coordinate_weight_[c] * m_(hessian_.row(e) / 3, hessian_.column(e) / 3);
  }
  if (!lambda) return true;
  Eigen::Matrix<double, 6, 6> h;
  for (Index j = 0; j < arcRows(); ++j) {
    chordLateral(knot(x, j), knot(x, j + 1), nullptr, &h);
    hessian_.addBlock(values, 3 * j, h, lambda[clearanceRows() + j]);
  }
  return true;
}

bool KnotProjectionNlp::intermediate_callback(Ipopt::AlgorithmMode mode, Index, Number obj_value, Number inf_pr, Number,
                                              Number, Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                                              Ipopt::IpoptCalculatedQuantities*) {
  // A feasible iterate whose objective has stopped moving is the answer: without the field's
  // curvature the last digits of Ipopt's tolerance come at a linear rate, dozens of iterations
  // that move the path by less than a millimetre.
  if (mode == Ipopt::RegularMode && o_.stall_tolerance > 0) {
    const bool still = inf_pr <= kFeasible &&
                       std::abs(last_objective_ - obj_value) <= o_.stall_tolerance * std::max(1.0, std::abs(obj_value));
    still_ = still ? still_ + 1 : 0;
    last_objective_ = obj_value;
    if (still_ >= 3) return !(stalled = true);
  }
  return !stop.requested(o_, started_);
}

void KnotProjectionNlp::finalize_solution(Ipopt::SolverReturn, Index, const Number* x, const Number*, const Number*,
                                          Index, const Number*, const Number*, Number obj, const Ipopt::IpoptData*,
                                          Ipopt::IpoptCalculatedQuantities* ip_cq) {
  if (ip_cq) violation = ip_cq->unscaled_curr_nlp_constraint_violation(Ipopt::NORM_MAX);
  solution.resize(k_);
  for (Index j = 0; j < k_; ++j) solution[j] = {x[3 * j], x[3 * j + 1], x[3 * j + 2]};
  objective = obj;
}

}  // namespace s2t::constraints::detail
