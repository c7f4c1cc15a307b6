#include "planning/prior_sampler.h"

#include <ompl/base/spaces/SE2StateSpace.h>

#include <algorithm>
#include <cmath>

namespace s2t::planning {

namespace ob = ompl::base;

PriorStateSampler::PriorStateSampler(const ob::StateSpace* space, std::shared_ptr<const std::vector<geometry::Path2>> prior,
                                     const PriorSamplerOptions& options)
    : ob::StateSampler(space), prior_(std::move(prior)), options_(options), rng_(options.seed) {
  if (prior_)
    for (const auto& path : *prior_) {
      std::vector<double> s(path.size(), 0.0);
      for (std::size_t i = 1; i < path.size(); ++i) s[i] = s[i - 1] + geometry::distance(path[i - 1], path[i]);
      cumulative_.push_back(std::move(s));
    }
}

void PriorStateSampler::set(ob::State* state, double x, double y, double theta) const {
  const auto& bounds = space_->as<ob::SE2StateSpace>()->getBounds();
  auto* s = state->as<ob::SE2StateSpace::StateType>();
  s->setX(std::clamp(x, bounds.low[0], bounds.high[0]));
  s->setY(std::clamp(y, bounds.low[1], bounds.high[1]));
  s->setYaw(geometry::wrapAngle(theta));
}

void PriorStateSampler::sampleUniform(ob::State* state) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (!cumulative_.empty() && u(rng_) < options_.weight)
    sampleTube(state);
  else
    sampleBox(state);
}

void PriorStateSampler::sampleTube(ob::State* state) {
  ++tube_draws_;
  std::uniform_int_distribution<std::size_t> which(0, cumulative_.size() - 1);
  const std::size_t k = which(rng_);
  const geometry::Path2& path = (*prior_)[k];
  const std::vector<double>& s = cumulative_[k];
  geometry::Pose2 p = path.empty() ? geometry::Pose2{} : path.front();
  if (path.size() > 1 && s.back() > 0) {
    // By arc length, so the tube is even along the path however the poses are spaced in time.
    const double at = std::uniform_real_distribution<double>(0.0, s.back())(rng_);
    const std::size_t i = std::min<std::size_t>(std::upper_bound(s.begin(), s.end(), at) - s.begin(), s.size() - 1);
    const double span = s[i] - s[i - 1];
    p = geometry::interpolate(path[i - 1], path[i], span > 0 ? (at - s[i - 1]) / span : 0.0);
  } else if (path.size() > 1) {
    p = path[std::uniform_int_distribution<std::size_t>(0, path.size() - 1)(rng_)];
  }
  std::normal_distribution<double> across(0.0, options_.width), turn(0.0, options_.heading_width);
  set(state, p.x + across(rng_), p.y + across(rng_), p.theta + turn(rng_));
}

void PriorStateSampler::sampleBox(ob::State* state) {
  ++uniform_draws_;
  const auto& bounds = space_->as<ob::SE2StateSpace>()->getBounds();
  std::uniform_real_distribution<double> x(bounds.low[0], bounds.high[0]), y(bounds.low[1], bounds.high[1]),
      theta(-M_PI, M_PI);
  set(state, x(rng_), y(rng_), theta(rng_));
}

void PriorStateSampler::sampleUniformNear(ob::State* state, const ob::State* near, double distance) {
  const auto* n = near->as<ob::SE2StateSpace::StateType>();
  std::uniform_real_distribution<double> d(-distance, distance);
  set(state, n->getX() + d(rng_), n->getY() + d(rng_), n->getYaw() + d(rng_));
}

void PriorStateSampler::sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) {
  const auto* m = mean->as<ob::SE2StateSpace::StateType>();
  std::normal_distribution<double> g(0.0, stdDev);
  set(state, m->getX() + g(rng_), m->getY() + g(rng_), m->getYaw() + g(rng_));
}

ob::StateSamplerAllocator priorSamplerAllocator(std::shared_ptr<const std::vector<geometry::Path2>> prior,
                                                const PriorSamplerOptions& options) {
  auto counter = std::make_shared<std::atomic<std::uint64_t>>(0);
  return [prior, options, counter](const ob::StateSpace* space) -> ob::StateSamplerPtr {
    PriorSamplerOptions o = options;
    o.seed = options.seed + counter->fetch_add(1);
    return std::make_shared<PriorStateSampler>(space, prior, o);
  };
}

}  // namespace s2t::planning
