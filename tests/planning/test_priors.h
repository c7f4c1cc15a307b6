#pragma once
// Shared by the planning tests that must not depend on the network: a fixed,
// human-like straight prior, so a test of the planner asserts the planner's
// behaviour and not the model's. Robot frame, metres, radians.

#include <algorithm>
#include <string>

#include "geometry/pose.h"
#include "planning/planner.h"

namespace s2t::planning::testing_support {

/// A straight motion of `d` m (and `lateral` m to the left) in the robot frame:
/// 22 poses 1 s apart, accelerating, cruising, braking, then holding.
inline geometry::Path2 straight(double d, double lateral = 0.0) {
  geometry::Path2 p;
  for (int i = 1; i <= 22; ++i) {
    const double s = std::min(1.0, i / 14.0);
    const double smooth = s * s * (3 - 2 * s);
    p.push_back({d * smooth, lateral * smooth, 0.0});
  }
  return p;
}

/// `straight(d, lateral)` as the consensus with five samples spread by +-10 %
/// in length and +-0.1 m sideways, as a DLM prior would give them.
inline RobotFramePrior straightPrior(double d, double lateral = 0.0) {
  RobotFramePrior prior;
  prior.consensus = straight(d, lateral);
  for (double l : {-0.1, -0.05, 0.0, 0.05, 0.1}) prior.samples.push_back(straight(d * (1 + l), lateral + l));
  prior.standardized = "forward " + std::to_string(d) + " meter";
  return prior;
}

}  // namespace s2t::planning::testing_support
