#include "guidance/approach_observer.h"

#include <algorithm>
#include <cmath>

namespace s2t::guidance {

ApproachObserver::ApproachObserver(double time_constant_s, double drift_correlation_s)
    : time_constant_s_(std::max(time_constant_s, 1e-3)), drift_correlation_s_(std::max(drift_correlation_s, 1e-3)) {}

void ApproachObserver::update(double predicted_m, double measured_m, double dt, bool moving) {
  if (!(dt > 0) || !std::isfinite(predicted_m) || !std::isfinite(measured_m)) return;
  if (!moving) {
    rate_ *= std::exp(-dt / drift_correlation_s_);
    return;
  }
  const double a = std::exp(-dt / time_constant_s_);
  rate_ = a * rate_ + (1 - a) * (predicted_m - measured_m) / dt;
}

}  // namespace s2t::guidance
