#pragma once
// Which of the paper's five real-robot trials (or this project's one more) a scenario stages. A scenario
// file names its trial ("trial": "single_target_clear"); the map keeps only
// the name (maps/scenario.h), and what each trial is lives here, beside the
// code that runs it. Pure functions; thread-safe.

#include <string>

#include "maps/scenario.h"

namespace s2t::guidance {

/// The paper's real-robot trials, the late-obstacle trial, and none.
enum class TrialKind {
  kSingleTargetClear,
  kTwoTargetsClear,
  kSingleTargetOneObstacle,
  kSingleTargetThreeObstacles,
  kSingleTargetImplicit,
  /// Not one of the paper's five: one obstacle between robot and target, as kSingleTargetOneObstacle,
  /// but hidden (maps::Obstacle::hidden): the robot finds it with its range sensor on the way.
  kSingleTargetLateObstacle,
  kFree,  ///< no trial attached
};

/// The trial the scenario names. Throws maps::MapError (source: the
/// scenario's name) for a name that is none of the trials.
TrialKind trialKindOf(const maps::Scenario& scenario);

/// The trial's name as scenario files write it ("single_target_clear", ...,
/// "single_target_late_obstacle", "free").
std::string toString(TrialKind kind);

}  // namespace s2t::guidance
