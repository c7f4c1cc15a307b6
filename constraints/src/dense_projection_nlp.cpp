#include "constraints/src/dense_projection_nlp.h"

#include <algorithm>
#include <cmath>
#include <coin/IpIpoptCalculatedQuantities.hpp>

#include "constraints/src/knot_arc.h"

namespace s2t::constraints::detail {

DenseProjectionNlp::DenseProjectionNlp(const FootprintClearance& clearance, const geometry::Path2& prior,
                                       const geometry::Path2& guess, const ProjectionOptions& options)
    : clearance_(clearance),
      prior_(prior),
      guess_(guess),
      o_(options),
      n_(static_cast<Index>(prior.size())),
      circles_(static_cast<Index>(clearance.footprint().circles().size())),
      started_(std::chrono::steady_clock::now()) {}

bool DenseProjectionNlp::get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) {
  n = 3 * n_;
  m = clearanceRows() + lateralRows();
  nnz_jac = 3 * clearanceRows() + 6 * lateralRows();
  buildHessianStructure();
  nnz_h = static_cast<Index>(hessian_.size());
  style = C_STYLE;
  return true;
}

bool DenseProjectionNlp::get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) {
  const double inf = 2e19;
  for (Index i = 0; i < n / 3; ++i) {
    const bool fixed = i == 0 || i == n_ - 1;
    const geometry::Pose2& p = prior_[i];
    const double v[3] = {p.x, p.y, p.theta};
    for (int k = 0; k < 3; ++k) {
      xl[3 * i + k] = fixed ? v[k] : -inf;
      xu[3 * i + k] = fixed ? v[k] : inf;
    }
    if (!fixed && o_.bounds) {
      xl[3 * i] = o_.bounds->min.x();
      xu[3 * i] = o_.bounds->max.x();
      xl[3 * i + 1] = o_.bounds->min.y();
      xu[3 * i + 1] = o_.bounds->max.y();
    }
  }
  for (Index r = 0; r < m; ++r) {
    const bool clearance_row = r < clearanceRows();
    const double margin = o_.margins.empty() || !clearance_row ? o_.margin : o_.margins[1 + r / circles_];
    gl[r] = clearance_row ? margin : 0.0;
    gu[r] = clearance_row ? inf : 0.0;
  }
  return true;
}

bool DenseProjectionNlp::get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool,
                                            Number*) {
  if (!init_x) return false;
  for (Index i = 0; i < n / 3; ++i) {
    // The fixed ends come from the prior whatever the guess says.
    const geometry::Pose2& p = (i == 0 || i == n_ - 1) ? prior_[i] : guess_[i];
    x[3 * i] = p.x;
    x[3 * i + 1] = p.y;
    x[3 * i + 2] = p.theta;
  }
  return true;
}

bool DenseProjectionNlp::eval_f(Index n, const Number* x, bool, Number& f) {
  f = 0.0;
  const double wh = o_.heading_weight;
  for (Index i = 0; i < n / 3; ++i) {
    const double dx = x[3 * i] - prior_[i].x, dy = x[3 * i + 1] - prior_[i].y, dt = x[3 * i + 2] - prior_[i].theta;
    f += o_.prior_weight * (dx * dx + dy * dy + wh * dt * dt);
  }
  for (Index i = 1; i + 1 < n / 3; ++i)
    for (int k = 0; k < 3; ++k) {
      const double a = x[3 * (i + 1) + k] - 2 * x[3 * i + k] + x[3 * (i - 1) + k];
      f += o_.smoothness_weight * (k == 2 ? wh : 1.0) * a * a;
    }
  return true;
}

bool DenseProjectionNlp::eval_grad_f(Index n, const Number* x, bool, Number* g) {
  const double wh = o_.heading_weight;
  for (Index i = 0; i < n / 3; ++i) {
    g[3 * i] = 2 * o_.prior_weight * (x[3 * i] - prior_[i].x);
    g[3 * i + 1] = 2 * o_.prior_weight * (x[3 * i + 1] - prior_[i].y);
    g[3 * i + 2] = 2 * o_.prior_weight * wh * (x[3 * i + 2] - prior_[i].theta);
  }
  for (Index i = 1; i + 1 < n / 3; ++i)
    for (int k = 0; k < 3; ++k) {
      const double w = o_.smoothness_weight * (k == 2 ? wh : 1.0);
      const double a = x[3 * (i + 1) + k] - 2 * x[3 * i + k] + x[3 * (i - 1) + k];
      g[3 * (i + 1) + k] += 2 * w * a;
      g[3 * i + k] -= 4 * w * a;
      g[3 * (i - 1) + k] += 2 * w * a;
    }
  return true;
}

bool DenseProjectionNlp::eval_g(Index, const Number* x, bool, Index, Number* g) {
  std::vector<double> values;
  for (Index i = 1; i + 1 < n_; ++i) {
    clearance_.circleClearances(poseAt(x, i), values);
    for (Index c = 0; c < circles_; ++c) g[(i - 1) * circles_ + c] = values[c];
  }
  for (Index j = 0; j < lateralRows(); ++j) g[clearanceRows() + j] = chordLateral(poseAt(x, j), poseAt(x, j + 1));
  return true;
}

bool DenseProjectionNlp::eval_jac_g(Index, const Number* x, bool, Index, Index, Index* rows, Index* cols,
                                    Number* values) {
  if (!values) {
    Index e = 0;
    for (Index r = 0; r < clearanceRows(); ++r) {
      const Index pose = 1 + r / circles_;
      for (int k = 0; k < 3; ++k, ++e) {
        rows[e] = r;
        cols[e] = 3 * pose + k;
      }
    }
    for (Index j = 0; j < lateralRows(); ++j)
      for (int k = 0; k < 6; ++k, ++e) {
        rows[e] = clearanceRows() + j;
        cols[e] = 3 * j + k;  // x_j, y_j, theta_j, x_j+1, y_j+1, theta_j+1
      }
    return true;
  }
  std::vector<double> clear;
  std::vector<Eigen::Vector3d> grads;
  Index e = 0;
  for (Index i = 1; i + 1 < n_; ++i) {
    clearance_.circleClearances(poseAt(x, i), clear, &grads);
    for (Index c = 0; c < circles_; ++c)
      for (int k = 0; k < 3; ++k) values[e++] = grads[c][k];
  }
  Eigen::Matrix<double, 6, 1> d;
  for (Index j = 0; j < lateralRows(); ++j) {
    chordLateral(poseAt(x, j), poseAt(x, j + 1), &d);
    for (int k = 0; k < 6; ++k) values[e++] = d[k];
  }
  return true;
}

bool DenseProjectionNlp::eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool,
                                Index, Index* rows, Index* cols, Number* values) {
  if (!values) {
    hessian_.copyTo(rows, cols);
    return true;
  }
  std::fill(values, values + hessian_.size(), 0.0);
  const double wh = o_.heading_weight;
  for (Index i = 0; i < n_; ++i)
    for (int k = 0; k < 3; ++k)
      values[hessian_.entry(3 * i + k, 3 * i + k)] += obj_factor * 2 * o_.prior_weight * (k == 2 ? wh : 1.0);
  const double c[3] = {1.0, -2.0, 1.0};
  for (Index j = 1; j + 1 < n_; ++j)
    for (int k = 0; k < 3; ++k) {
      const double w = obj_factor * 2 * o_.smoothness_weight * (k == 2 ? wh : 1.0);
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q <= p; ++q)
          values[hessian_.entry(3 * (j - 1 + p) + k, 3 * (j - 1 + q) + k)] += w * c[p] * c[q];
    }
  if (!lambda) return true;
  Eigen::Matrix<double, 6, 6> h;
  for (Index j = 0; j < lateralRows(); ++j) {
    chordLateral(poseAt(x, j), poseAt(x, j + 1), nullptr, &h);
    hessian_.addBlock(values, 3 * j, h, lambda[clearanceRows() + j]);
  }
  return true;
}

bool DenseProjectionNlp::intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number,
                                               Number, Number, Number, Index, const Ipopt::IpoptData*,
                                               Ipopt::IpoptCalculatedQuantities*) {
  return !stop.requested(o_, started_);
}

void DenseProjectionNlp::finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*,
                                           Index, const Number*, const Number*, Number obj, const Ipopt::IpoptData*,
                                           Ipopt::IpoptCalculatedQuantities* ip_cq) {
  if (ip_cq) violation = ip_cq->unscaled_curr_nlp_constraint_violation(Ipopt::NORM_MAX);
  solution.resize(n / 3);
  for (Index i = 0; i < n / 3; ++i) solution[i] = poseAt(x, i);
  objective = obj;
}

// Lower-triangle entries: the smoothness band (same coordinate, poses up to two apart) and, for
// differential drive, each heading with its segment's positions and headings.
void DenseProjectionNlp::buildHessianStructure() {
  hessian_ = HessianPattern();
  for (Index i = 0; i < n_; ++i)
    for (int k = 0; k < 3; ++k)
      for (Index d = 0; d <= 2 && d <= i; ++d) hessian_.add(3 * i + k, 3 * (i - d) + k);
  for (Index j = 0; j < lateralRows(); ++j) hessian_.addChordLateral(3 * j);
}

}  // namespace s2t::constraints::detail
