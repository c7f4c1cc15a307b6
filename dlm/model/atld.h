#pragma once
// Adaptive Trajectory Length Determination (ATLD), the paper's termination
// criterion: a generated trajectory of H poses is cut where it has converged,
// i.e. where the motion over a window of lambda poses stays below epsilon for
// the rest of the horizon. Defaults are the paper's: lambda = 7, epsilon = 0.03.
//
// Displacement between two poses is the Euclidean norm of (dx, dy, dtheta):
// metres and radians, the paper's SE(2) norm. Pure functions, thread-safe.

#include "geometry/pose.h"

namespace s2t::dlm::model {

struct AtldOptions {
  int window = 7;         ///< lambda, poses
  double epsilon = 0.03;  ///< threshold of the windowed displacement (m and rad)
};

/// The number of poses to keep, h in [1, H]: the smallest h such that at
/// least lambda poses follow from h on (h included) and every pose i > h lies
/// within epsilon of the pose max(h, i - lambda) (indices 1-based, poses after
/// the implicit origin). A trajectory that never settles, or settles too late
/// to show it over a window, keeps all H poses. An empty one gives 0.
int atldLength(const geometry::Path2& trajectory, const AtldOptions& options = {});

/// The trajectory cut to atldLength() poses, the last one replaced by the mean
/// of the converged tail it stands for (so the hold's small jitter averages out).
geometry::Path2 atldCut(const geometry::Path2& trajectory, const AtldOptions& options = {});

}  // namespace s2t::dlm::model
