#pragma once
// Whether a running Ipopt solve of the projection should stop, asked at every iteration by both
// problems' intermediate_callback (private to constraints/): the options' cancel flag or
// should_stop (a cancellation), their time_limit_s since the solve began or their deadline (a
// time-out). Reads the clock; not thread-safe (one per solve).

#include <chrono>

#include "constraints/trajectory_projection.h"

namespace s2t::constraints::detail {

struct SolveStop {
  bool by_time = false;    ///< the time limit or the deadline stopped it
  bool by_cancel = false;  ///< the cancel flag or should_stop stopped it

  /// True, with the reason set, when the solve begun at `started` should stop now.
  bool requested(const ProjectionOptions& o, std::chrono::steady_clock::time_point started) {
    const auto now = std::chrono::steady_clock::now();
    if ((o.cancel && o.cancel->load()) || (o.should_stop && o.should_stop())) return by_cancel = true;
    if (std::chrono::duration<double>(now - started).count() > o.time_limit_s) return by_time = true;
    if (o.deadline && now > *o.deadline) return by_time = true;
    return false;
  }
};

}  // namespace s2t::constraints::detail
