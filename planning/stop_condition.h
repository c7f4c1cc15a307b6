#pragma once
// The one way to stop a running plan: a deadline and a cancel flag, as one
// value. Every stage asks the same object: OMPL through toOmpl() (a
// PlannerTerminationCondition), Ipopt through the projection's should_stop,
// the planner between stages.
//
// Contract: stop() is true once the deadline has passed or the flag is
// raised; cancelled() and timedOut() say which (a raised flag wins). An unset
// deadline never expires by time; a null flag never cancels. The flag is not
// owned and must outlive every plan using it. Thread-safety: a value; reading
// it from several threads at once is safe (the flag is atomic).

#include <ompl/base/PlannerTerminationCondition.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <optional>

namespace s2t::planning {

class StopCondition {
 public:
  using Clock = std::chrono::steady_clock;

  /// Never stops.
  StopCondition() = default;
  /// Stops at `deadline` (unset: never by time) or when `*cancel` becomes true (null: never).
  explicit StopCondition(std::optional<Clock::time_point> deadline, const std::atomic<bool>* cancel = nullptr)
      : deadline_(deadline), cancel_(cancel) {}
  /// Stops `seconds` from now, or when `*cancel` becomes true.
  static StopCondition after(double seconds, const std::atomic<bool>* cancel = nullptr) {
    return StopCondition(Clock::now() + std::chrono::microseconds(static_cast<long long>(std::max(0.0, seconds) * 1e6)),
                         cancel);
  }

  /// The same flag, with this deadline.
  StopCondition withDeadline(Clock::time_point deadline) const { return StopCondition(deadline, cancel_); }

  const std::optional<Clock::time_point>& deadline() const { return deadline_; }
  const std::atomic<bool>* cancelFlag() const { return cancel_; }

  bool cancelled() const { return cancel_ && cancel_->load(); }
  bool timedOut() const { return deadline_ && Clock::now() > *deadline_; }
  /// True when the plan must stop now.
  bool stop() const { return cancelled() || timedOut(); }
  explicit operator bool() const { return stop(); }

  /// The same condition as OMPL's (it copies this value).
  ompl::base::PlannerTerminationCondition toOmpl() const {
    const StopCondition self = *this;
    return ompl::base::PlannerTerminationCondition([self] { return self.stop(); });
  }

 private:
  std::optional<Clock::time_point> deadline_;
  const std::atomic<bool>* cancel_ = nullptr;
};

}  // namespace s2t::planning
