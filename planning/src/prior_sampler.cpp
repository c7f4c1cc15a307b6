#include "planning/prior_sampler.h"

#include <ompl/base/spaces/SE2StateSpace.h>

#include <algorithm>
#include <cmath>

#include "planning/se2.h"

namespace s2t::planning {

namespace ob = ompl::base;

PriorStateSampler::PriorStateSampler(const ob::StateSpace* space,
                                     std::shared_ptr<const std::vector<geometry::Path2>> prior,
                                     const PriorSamplerOptions& options,
                                     std::shared_ptr<const std::vector<double>> spread)
    : ob::StateSampler(space),
      prior_(std::move(prior)),
      spread_(std::move(spread)),
      options_(options),
      rng_(options.seed) {
  if (prior_)
    for (const auto& path : *prior_) {
      std::vector<double> s(path.size(), 0.0);
      for (std::size_t i = 1; i < path.size(); ++i) s[i] = s[i - 1] + geometry::distance(path[i - 1], path[i]);
      cumulative_.push_back(std::move(s));
    }
}

double PriorStateSampler::widthAt(double index) const {
  if (!spread_ || spread_->empty() || !(options_.spread_gain > 0)) return options_.width;
  const std::vector<double>& s = *spread_;
  const double at = std::clamp(index, 0.0, double(s.size() - 1));
  const std::size_t i = std::min(static_cast<std::size_t>(at), s.size() - 1);
  const double f = at - double(i);
  const double spread = i + 1 < s.size() ? s[i] + f * (s[i + 1] - s[i]) : s[i];
  return std::isfinite(spread) ? std::max(options_.width, options_.spread_gain * spread) : options_.width;
}

void PriorStateSampler::set(ob::State* state, double x, double y, double theta) const {
  const auto& bounds = space_->as<ob::SE2StateSpace>()->getBounds();
  toState({std::clamp(x, bounds.low[0], bounds.high[0]), std::clamp(y, bounds.low[1], bounds.high[1]), theta}, state);
}

void PriorStateSampler::sampleUniform(ob::State* state) {
  if (!cumulative_.empty() && rng_.uniform() < options_.weight)
    sampleTube(state);
  else
    sampleBox(state);
}

void PriorStateSampler::sampleTube(ob::State* state) {
  ++tube_draws_;
  const std::size_t k = rng_.below(cumulative_.size());
  const geometry::Path2& path = (*prior_)[k];
  const std::vector<double>& s = cumulative_[k];
  geometry::Pose2 p = path.empty() ? geometry::Pose2{} : path.front();
  double index = 0;  // the pose index of the drawn point, fractional
  if (path.size() > 1 && s.back() > 0) {
    // By arc length, so the tube is even along the path however the poses are spaced in time.
    const double at = rng_.uniform(0.0, s.back());
    const std::size_t i = std::min<std::size_t>(std::upper_bound(s.begin(), s.end(), at) - s.begin(), s.size() - 1);
    const double span = s[i] - s[i - 1];
    const double f = span > 0 ? (at - s[i - 1]) / span : 0.0;
    p = geometry::interpolate(path[i - 1], path[i], f);
    index = double(i - 1) + f;
  } else if (path.size() > 1) {
    const std::size_t i = rng_.below(path.size());
    p = path[i];
    index = double(i);
  }
  const double width = widthAt(index);
  const double dx = width * rng_.normal(), dy = width * rng_.normal();
  set(state, p.x + dx, p.y + dy, p.theta + options_.heading_width * rng_.normal());
}

void PriorStateSampler::sampleBox(ob::State* state) {
  ++uniform_draws_;
  const auto& bounds = space_->as<ob::SE2StateSpace>()->getBounds();
  const double x = rng_.uniform(bounds.low[0], bounds.high[0]);
  const double y = rng_.uniform(bounds.low[1], bounds.high[1]);
  set(state, x, y, rng_.uniform(-M_PI, M_PI));
}

void PriorStateSampler::sampleUniformNear(ob::State* state, const ob::State* near, double distance) {
  const geometry::Pose2 n = poseOf(near);
  const double dx = rng_.uniform(-distance, distance), dy = rng_.uniform(-distance, distance);
  set(state, n.x + dx, n.y + dy, n.theta + rng_.uniform(-distance, distance));
}

void PriorStateSampler::sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) {
  const geometry::Pose2 m = poseOf(mean);
  const double dx = stdDev * rng_.normal(), dy = stdDev * rng_.normal();
  set(state, m.x + dx, m.y + dy, m.theta + stdDev * rng_.normal());
}

ob::StateSamplerAllocator priorSamplerAllocator(std::shared_ptr<const std::vector<geometry::Path2>> prior,
                                                const PriorSamplerOptions& options,
                                                std::shared_ptr<const std::vector<double>> spread) {
  auto counter = std::make_shared<std::atomic<std::uint64_t>>(0);
  return [prior, options, spread, counter](const ob::StateSpace* space) -> ob::StateSamplerPtr {
    PriorSamplerOptions o = options;
    o.seed = options.seed + counter->fetch_add(1);
    return std::make_shared<PriorStateSampler>(space, prior, o, spread);
  };
}

}  // namespace s2t::planning
