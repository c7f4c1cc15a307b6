#pragma once
// The trials as the paper's real-robot table: Markdown for people, JSON for
// tools. Both list one row / object per scenario, in the order given.
//
// JSON: a list of objects with scenario, trial, sessions, successes,
// success_rate, collisions, failed_plans, success_radius_m, mean_error_m,
// median_error_m, max_error_m, mean_directives, mean_planning_s,
// mean_driving_s, replans (mean per session), sessions_with_replans,
// median_replan_ms, min_clearance_m (least clearance of the executed paths;
// null when nothing moved), and the paper's values for the same trial (paper_error_m,
// paper_directives, paper_time_s; null where the paper has none). Metres and
// seconds. Pure functions.

#include <optional>
#include <string>
#include <vector>

#include "guidance/trial.h"
#include "maps/scenario.h"

namespace s2t::guidance {

/// The paper's real-robot result for a trial kind ("Guiding a quadruped" table).
struct PaperRow {
  double error_m;     ///< mean error, robot centre to target
  double directives;  ///< mean number of directives
  double time_s;      ///< mean gross session time (people speaking included)
};

/// The paper's row for `kind`, none for kFree.
std::optional<PaperRow> paperRow(TrialKind kind);

/// The Markdown table (a header line, a rule line, one line per trial).
std::string markdownTable(const std::vector<TrialStats>& trials);

/// The JSON list (see the contract above), indented by `indent` (-1: one line).
std::string jsonReport(const std::vector<TrialStats>& trials, int indent = 2);

}  // namespace s2t::guidance
