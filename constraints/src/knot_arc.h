#pragma once
// The arc a differential-drive base drives between two knots, and the condition that makes it
// drivable (private to constraints/).
//
// With h = (theta_b - theta_a) / 2, the pose at fraction t in [0, 1] of the span is
//   p(t) = p_a + S(t, h) R((t - 1) h) (p_b - p_a),   theta(t) = theta_a + 2 t h,
// S(t, h) = sin(t h) / sin(h), R a rotation. When the chord p_b - p_a points along the mean
// heading theta_a + h (or against it, reversing) -- chordLateral() = 0, which the projection
// imposes per knot span -- this is the circular arc through both knots tangent to both headings:
// a straight segment for h = 0, a turn in place for p_a = p_b. Every chord of such an arc points
// along its own mean heading, so the base drives it without sideways motion at any spacing of
// the poses taken on it. Off that condition (Ipopt's iterates) it is still a smooth curve from a
// to b, so rows evaluated on it keep exact derivatives. S is finite for |h| < pi; the projection
// bounds the knots' headings to keep |h| well inside that.
//
// Units: metres and radians. Pure functions; thread-safe.

#include <Eigen/Core>

#include "constraints/knot_path.h"
#include "geometry/pose.h"

namespace s2t::constraints::detail {

/// d(x, y, theta) of a pose / d(x_a, y_a, theta_a, x_b, y_b, theta_b) of the span's knots.
using SpanJacobian = Eigen::Matrix<double, 3, 6>;

/// The pose at fraction t of the arc from a to b (see the contract), and its derivatives.
geometry::Pose2 arcPose(const geometry::Pose2& a, const geometry::Pose2& b, double t, SpanJacobian* jacobian = nullptr);

/// The N dense poses of `knots` (K poses) on the arcs of their spans, at the map's weights: what
/// KnotPath::expand is for the chords.
geometry::Path2 expandOnArcs(const KnotPath& map, const geometry::Path2& knots);

/// Sideways displacement of the chord a -> b in the frame of the mean heading,
/// -sin(mid) (x_b - x_a) + cos(mid) (y_b - y_a), mid = (theta_a + theta_b) / 2: zero when a
/// differential-drive base can drive from a to b on one arc. With `gradient` / `hessian`, its
/// derivatives in (x_a, y_a, theta_a, x_b, y_b, theta_b) (the Hessian symmetric, full).
double chordLateral(const geometry::Pose2& a, const geometry::Pose2& b, Eigen::Matrix<double, 6, 1>* gradient = nullptr,
                    Eigen::Matrix<double, 6, 6>* hessian = nullptr);

}  // namespace s2t::constraints::detail
