#include "dlm/model/diffusion_schedule.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace s2t::dlm::model {

DiffusionSchedule::DiffusionSchedule(int steps) {
  if (steps < 2) throw std::invalid_argument("diffusion schedule: at least 2 steps");
  // alpha_bar(t) = f(t) / f(0), f(t) = cos^2(((t/T) + s) / (1 + s) * pi/2), with each
  // step's beta clipped at 0.999 so the last steps stay invertible.
  const double s = 0.008;
  auto f = [&](double t) { return std::pow(std::cos((t / steps + s) / (1 + s) * M_PI / 2), 2); };
  double product = 1.0;
  for (int t = 0; t < steps; ++t) {
    const double beta = std::min(1.0 - f(t + 1) / f(t), 0.999);
    product *= 1.0 - beta;
    alpha_bar_.push_back(product);
  }
}

std::vector<int> DiffusionSchedule::samplingSteps(int count) const {
  const int T = steps();
  if (count < 1 || count > T) throw std::invalid_argument("diffusion schedule: sampling steps must lie in [1, T]");
  std::vector<int> out;
  // Evenly spaced from T - 1 down to 0, both ends included: the last update
  // always starts from the least noisy step.
  for (int i = 0; i < count; ++i) {
    const double fraction = count == 1 ? 0.0 : static_cast<double>(i) / (count - 1);
    const int t = static_cast<int>(std::lround((T - 1) * (1.0 - fraction)));
    if (out.empty() || t < out.back()) out.push_back(t);
  }
  return out;
}

DiffusionSchedule::Update DiffusionSchedule::ddimUpdate(int t, int t_prev, double eta) const {
  const double ab = alphaBar(t);
  const double ab_prev = t_prev < 0 ? 1.0 : alphaBar(t_prev);
  // Song et al. (2021), eq. 12: predict x_0, then step to t_prev with a
  // sigma-controlled share of fresh noise.
  const double sigma = eta * std::sqrt((1 - ab_prev) / (1 - ab) * (1 - ab / ab_prev));
  const double direction = std::sqrt(std::max(1 - ab_prev - sigma * sigma, 0.0));
  return {std::sqrt(ab_prev), direction, sigma};
}

}  // namespace s2t::dlm::model
