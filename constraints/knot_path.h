#pragma once
// A dense SE(2) path as a fixed, sparse linear map of a few knots: what the
// Ipopt projection optimises instead of every dense pose.
//
// Contract: built from a reference path of N >= 2 poses (the densified prior,
// headings continuous) and a knot spacing (m of combined length, translation +
// body_radius * rotation, the measure geometry::densify steps by). The knots
// are reference poses: pose 0, then every pose at least `spacing` on from the
// previous knot, and pose N-1 (a last span shorter than half the spacing is
// merged into the one before, so no knot sits right beside the goal). Dense
// pose i, between knots j and j+1, is
//   pose_i = (1 - t_i) knot_j + t_i knot_{j+1}   (x, y and theta alike),
// t_i its fraction of the reference's combined length between the two knots.
// Linear, not cubic, interpolation, because each dense pose is then a convex
// combination of two knots: bounds on the knots bound every dense pose, the
// map has two nonzeros per row (a sparse Jacobian by the chain rule), a knot
// is itself a dense pose (t = 0), and the DLM's prior is itself piecewise
// linear at about this spacing (22 poses over a few metres).
// Units: metres and radians. Immutable after construction, deterministic, and
// safe to share between threads.

#include <cstddef>
#include <vector>

#include "geometry/pose.h"

namespace s2t::constraints {

class KnotPath {
 public:
  /// The knots of `reference` at `spacing` (see the contract). A spacing that is not
  /// positive and finite makes every pose a knot (the map is then the identity).
  /// Throws std::invalid_argument for fewer than 2 poses.
  KnotPath(const geometry::Path2& reference, double spacing, double body_radius);

  /// N, the dense poses.
  std::size_t poses() const { return segment_.size(); }
  /// K, the knots (2 <= K <= N).
  std::size_t knots() const { return knot_index_.size(); }
  /// The dense index of each knot, increasing, first 0 and last N-1.
  const std::vector<std::size_t>& knotIndices() const { return knot_index_; }
  /// j: dense pose i lies between knots j and j+1 (j <= K-2; the last pose is knot K-1 at t = 1).
  std::size_t segment(std::size_t i) const { return segment_[i]; }
  /// t_i in [0, 1]: the weight of knot j+1 in dense pose i.
  double weight(std::size_t i) const { return weight_[i]; }

  /// The N dense poses of `knots` (K poses), by the map.
  geometry::Path2 expand(const geometry::Path2& knots) const;
  /// `dense` (N poses) at the knot indices: the knots of a path given pose by pose.
  geometry::Path2 knotsOf(const geometry::Path2& dense) const;

 private:
  std::vector<std::size_t> knot_index_;
  std::vector<std::size_t> segment_;
  std::vector<double> weight_;
};

}  // namespace s2t::constraints
