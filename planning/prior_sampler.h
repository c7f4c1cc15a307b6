#pragma once
// An OMPL state sampler for SE(2) that draws around the DLM's prior.
//
// Contract: given world-frame trajectories (the DLM samples and their
// consensus, metres and radians), sampleUniform() draws with probability
// `weight` from a Gaussian tube along them (a random trajectory, a random
// point along it by arc length, Gaussian noise of sigma m on x and y and of
// `heading_width` rad on theta, clamped to the space's bounds) and otherwise
// uniformly from the space, so a planner using it stays probabilistically
// complete. sampleUniformNear() and sampleGaussian() are the plain SE(2) ones.
// Installed with StateSpace::setStateSamplerAllocator(priorSamplerAllocator(...)),
// it reaches RRT, RRTConnect, RRT* (non-informed), PRM/PRM* and LazyPRM;
// informed planners bypass it in OMPL 1.5.
//
// Tube width: sigma = max(width, spread_gain * spread(i)), where spread(i) is
// the DLM samples' spread (MotionSamples::spread: RMS distance of the samples
// from the consensus, m) at the drawn point's pose index i, linearly
// interpolated between the two poses the point lies between and held at the
// last value beyond the end (every trajectory shares the consensus's time
// index: pose i is i time steps after the start). No spread given (or
// spread_gain 0): sigma = width everywhere. `width` is the floor.
//
// Randomness: each sampler has its own core::SplitMix64 (core/random.h, the
// same draws with every standard library) seeded from the allocator's seed and
// a counter of samplers allocated, so the same seed gives the same draws. The
// trajectories are shared read-only between samplers; one sampler is used by
// one thread (OMPL allocates them per thread).

#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/random.h"
#include "geometry/pose.h"

namespace s2t::planning {

/// The shape of the tube and the mix.
struct PriorSamplerOptions {
  double width = 0.3;          ///< m, standard deviation across the tube: the floor when a spread is given
  double spread_gain = 1.0;    ///< sigma = max(width, spread_gain * spread) where a spread is given
  double heading_width = 0.4;  ///< rad, standard deviation of the heading
  double weight = 0.7;         ///< fraction of draws from the tube, in [0, 1]
  std::uint64_t seed = 1;      ///< generator seed
};

class PriorStateSampler : public ompl::base::StateSampler {
 public:
  /// `space` must be an SE2StateSpace. An empty prior makes every draw uniform.
  /// `spread`: per pose index, m (see the contract above); null or empty: `width` everywhere.
  PriorStateSampler(const ompl::base::StateSpace* space, std::shared_ptr<const std::vector<geometry::Path2>> prior,
                    const PriorSamplerOptions& options, std::shared_ptr<const std::vector<double>> spread = nullptr);

  /// The tube's standard deviation across it, m, at (fractional) pose index `index`.
  double widthAt(double index) const;

  /// A draw from the tube with probability `weight`, else uniform.
  void sampleUniform(ompl::base::State* state) override;
  /// Uniform within `distance` of `near` (positions), heading uniform nearby.
  void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near, double distance) override;
  /// Gaussian around `mean` with standard deviation `stdDev` on x, y and heading.
  void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean, double stdDev) override;

  /// Draws from the tube so far (for tests and statistics).
  std::size_t tubeDraws() const { return tube_draws_; }
  std::size_t uniformDraws() const { return uniform_draws_; }

 private:
  void set(ompl::base::State* state, double x, double y, double theta) const;
  void sampleTube(ompl::base::State* state);
  void sampleBox(ompl::base::State* state);

  std::shared_ptr<const std::vector<geometry::Path2>> prior_;
  std::shared_ptr<const std::vector<double>> spread_;
  std::vector<std::vector<double>> cumulative_;  // arc length along each prior path
  PriorSamplerOptions options_;
  core::SplitMix64 rng_;
  std::size_t tube_draws_ = 0, uniform_draws_ = 0;
};

/// An allocator for StateSpace::setStateSamplerAllocator. The k-th sampler it
/// makes is seeded with options.seed + k; `spread` as for PriorStateSampler.
ompl::base::StateSamplerAllocator priorSamplerAllocator(std::shared_ptr<const std::vector<geometry::Path2>> prior,
                                                        const PriorSamplerOptions& options,
                                                        std::shared_ptr<const std::vector<double>> spread = nullptr);

}  // namespace s2t::planning
