#pragma once
// Measures of a motion beyond its goal pose (issue 18): how human its shape is, and which way
// of driving it shows. The goal pose has its own metrics (evaluation.h); these ask what the
// DLM claims beyond it: human-like motion, and the spread of the ways people drive.
//
// Contract
// - Paths are robot-frame poses (m, rad) after the implicit origin, as everywhere in dlm/;
//   every function puts the origin (0, 0, 0) back in front.
// - shapeDistance(a, b): both paths resampled at `points` equally spaced fractions of their
//   own progress (arc length in pose space, a radian counting `heading_weight` metres, so that
//   a turn in place progresses too), then `a`'s end aligned on `b`'s by adding to its j-th
//   point the fraction j / (points - 1) of the end positions' difference; the mean distance of
//   the point pairs (m). Timing is ignored (a slow and a fast driver of one path are at 0) and
//   so is where the path ends (that is the goal metrics' job): what is left is the shape.
// - drivingStyle(path): kTurnThenGo or kArcing for a path that travels at least 0.3 m and
//   changes its heading by at least 0.6 rad from start to end, kUndefined otherwise. Arcing
//   when, at a tenth of its travel, more than 0.35 rad of its heading change is still to come:
//   the synthetic arcing drivers keep 0.5 to 1 rad of a turn for the drive, the turn-then-go
//   ones at most 0.2 (dlm/synthetic/driver.h).
// - styleDirective(d): a one-step translation whose heading changes by at least 0.6 rad (left,
//   right, diagonals, a goal to the side): where the two kinds of drivers differ. Sequences
//   are left out: several turns in one path have no one style.
// - heldOutDemonstrations(): one demonstration of `directive` by each held-out (test) driver
//   (synthetic::testDrivers(), half of them arcing), each with its own noise from `seed`,
//   sampled at demoConfigFor(directive, horizon, time_step) as the data are.
// Pure functions, thread-safe.

#include <cstdint>
#include <vector>

#include "dlm/synthetic/directive.h"
#include "geometry/pose.h"

namespace s2t::dlm::training {

struct ShapeOptions {
  int points = 32;
  double heading_weight = 0.5;  ///< m per rad in the progress of a path
};

/// The shape distance of `a` to `b` (m); see the contract.
double shapeDistance(const geometry::Path2& a, const geometry::Path2& b, const ShapeOptions& options = {});

enum class DrivingStyle { kUndefined, kTurnThenGo, kArcing };
DrivingStyle drivingStyle(const geometry::Path2& path);

/// True for a directive whose demonstrations differ by driving style (see the contract).
bool styleDirective(const synthetic::Directive& directive);

/// One demonstration per held-out driver (see the contract).
std::vector<geometry::Path2> heldOutDemonstrations(const synthetic::Directive& directive, int horizon, double time_step,
                                                   std::uint64_t seed);

}  // namespace s2t::dlm::training
