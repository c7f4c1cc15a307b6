#include "guidance/trial_kind.h"

#include <utility>

#include "maps/map_error.h"

namespace s2t::guidance {
namespace {

const std::pair<TrialKind, const char*> kTrialNames[] = {
    {TrialKind::kSingleTargetClear, "single_target_clear"},
    {TrialKind::kTwoTargetsClear, "two_targets_clear"},
    {TrialKind::kSingleTargetOneObstacle, "single_target_one_obstacle"},
    {TrialKind::kSingleTargetThreeObstacles, "single_target_three_obstacles"},
    {TrialKind::kSingleTargetImplicit, "single_target_implicit"},
    {TrialKind::kSingleTargetLateObstacle, "single_target_late_obstacle"},
    {TrialKind::kFree, "free"},
};

}  // namespace

TrialKind trialKindOf(const maps::Scenario& scenario) {
  for (const auto& [kind, text] : kTrialNames)
    if (scenario.trial == text) return kind;
  throw maps::MapError(scenario.name.empty() ? "<scenario>" : scenario.name,
                       "trial: is not a known trial kind ('" + scenario.trial + "')");
}

std::string toString(TrialKind kind) {
  for (const auto& [k, text] : kTrialNames)
    if (k == kind) return text;
  return "free";
}

}  // namespace s2t::guidance
