#pragma once
// The consensus of the DLM's samples: one typical trajectory and how far the
// samples spread around it, pose by pose. Pure functions; thread-safe.

#include <vector>

#include "geometry/pose.h"

namespace s2t::dlm::model {

/// The per-pose consensus of equally long trajectories and its spread: median
/// x and y, median of theta about its circular mean (unwrapped along the
/// result). `spread` (if given) gets, per pose, the RMS distance (m) of the
/// samples from the consensus. No trajectories: an empty path.
geometry::Path2 consensusOf(const std::vector<geometry::Path2>& trajectories, std::vector<double>* spread = nullptr);

}  // namespace s2t::dlm::model
