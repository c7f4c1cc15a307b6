#pragma once
// Private to planning/: the clock both the plugin and the planner time their stages with.

#include <chrono>

namespace s2t::planning::detail {

using Clock = std::chrono::steady_clock;

/// Milliseconds of wall time since `t0`.
inline double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace s2t::planning::detail
