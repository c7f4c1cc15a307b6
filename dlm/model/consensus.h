#pragma once
// The consensus of the DLM's samples: one typical trajectory and how far the
// samples spread around it, pose by pose. Pure functions; thread-safe.

#include <vector>

#include "geometry/pose.h"

namespace s2t::dlm::model {

/// Which centre of the samples the consensus takes, pose by pose.
enum class Centre {
  kMedian,  ///< median x and y, median heading about the circular mean: robust to a stray sample
  kMean,    ///< mean x and y, circular mean heading: the most precise estimate of a unimodal centre
};

/// The per-pose consensus of equally long trajectories and its spread: the
/// `centre` of x, y and theta (headings unwrapped along the result). `spread`
/// (if given) gets, per pose, the RMS distance (m) of the samples from the
/// consensus. No trajectories: an empty path.
geometry::Path2 consensusOf(const std::vector<geometry::Path2>& trajectories, std::vector<double>* spread = nullptr,
                            Centre centre = Centre::kMedian);

}  // namespace s2t::dlm::model
