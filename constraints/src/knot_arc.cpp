#include "constraints/src/knot_arc.h"

#include <cmath>

namespace s2t::constraints::detail {
namespace {

// S(t, h) = sin(t h) / sin(h) and dS/dh; by their series where sin(h) / h is 1 to rounding,
// since both quotients cancel there.
void arcScale(double t, double h, double& s, double& ds) {
  if (std::abs(h) < 1e-4) {
    s = t * (1 + (1 - t * t) * h * h / 6);
    ds = t * (1 - t * t) * h / 3;
    return;
  }
  const double sh = std::sin(h), sth = std::sin(t * h);
  s = sth / sh;
  ds = (t * std::cos(t * h) * sh - sth * std::cos(h)) / (sh * sh);
}

}  // namespace

geometry::Pose2 arcPose(const geometry::Pose2& a, const geometry::Pose2& b, double t, SpanJacobian* jacobian) {
  const double h = 0.5 * (b.theta - a.theta);
  double s = 0, ds = 0;
  arcScale(t, h, s, ds);
  const double phi = (t - 1) * h, c = std::cos(phi), n = std::sin(phi);
  const Eigen::Vector2d chord(b.x - a.x, b.y - a.y);
  Eigen::Matrix2d rot;
  rot << c, -n, n, c;
  const Eigen::Vector2d turned = rot * chord;
  const geometry::Pose2 pose{a.x + s * turned.x(), a.y + s * turned.y(), a.theta + 2 * t * h};
  if (jacobian) {
    SpanJacobian& j = *jacobian;
    j.setZero();
    const Eigen::Matrix2d sr = s * rot;
    j.block<2, 2>(0, 0) = Eigen::Matrix2d::Identity() - sr;
    j.block<2, 2>(0, 3) = sr;
    // d p / d h: S' R c + S (t - 1) R' c, R' c being R c turned a quarter.
    const Eigen::Vector2d perpendicular(-turned.y(), turned.x());
    const Eigen::Vector2d dh = ds * turned + s * (t - 1) * perpendicular;
    j.block<2, 1>(0, 2) = -0.5 * dh;
    j.block<2, 1>(0, 5) = 0.5 * dh;
    j(2, 2) = 1 - t;
    j(2, 5) = t;
  }
  return pose;
}

geometry::Path2 expandOnArcs(const KnotPath& map, const geometry::Path2& knots) {
  geometry::Path2 out(map.poses());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = arcPose(knots[map.segment(i)], knots[map.segment(i) + 1], map.weight(i));
  return out;
}

double chordLateral(const geometry::Pose2& a, const geometry::Pose2& b, Eigen::Matrix<double, 6, 1>* gradient,
                    Eigen::Matrix<double, 6, 6>* hessian) {
  const double dx = b.x - a.x, dy = b.y - a.y, mid = 0.5 * (a.theta + b.theta);
  const double s = std::sin(mid), c = std::cos(mid);
  const double lateral = -dx * s + dy * c;
  if (gradient) {
    const double dmid = 0.5 * (-dx * c - dy * s);
    *gradient << s, -c, dmid, -s, c, dmid;
  }
  if (hessian) {
    // Variables (x_a, y_a, theta_a, x_b, y_b, theta_b) = 0..5. d/dmid of the heading's
    // gradient entries: 0.5 (dx s - dy c) = -0.5 lateral; each heading is half of mid.
    Eigen::Matrix<double, 6, 6>& H = *hessian;
    H.setZero();
    for (int t : {2, 5}) {
      H(t, 0) = H(0, t) = 0.5 * c;
      H(t, 1) = H(1, t) = 0.5 * s;
      H(t, 3) = H(3, t) = -0.5 * c;
      H(t, 4) = H(4, t) = -0.5 * s;
    }
    const double tt = -0.25 * lateral;
    H(2, 2) = H(5, 5) = H(2, 5) = H(5, 2) = tt;
  }
  return lateral;
}

}  // namespace s2t::constraints::detail
