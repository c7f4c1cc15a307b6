#include "guidance/report.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace s2t::guidance {
namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string paperCells(TrialKind kind) {
  const std::optional<PaperRow> p = paperRow(kind);
  if (!p) return " - | - | - |";
  return " " + fixed(p->error_m, 2) + " | " + fixed(p->directives, 2) + " | " + fixed(p->time_s, 0) + " |";
}

std::string clearanceCell(double c) {
  return std::isfinite(c) ? fixed(c, 3) : "-";
}

nlohmann::json finiteOrNull(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

std::optional<PaperRow> paperRow(TrialKind kind) {
  switch (kind) {
    case TrialKind::kSingleTargetClear:
      return PaperRow{0.23, 3.6, 52};
    case TrialKind::kTwoTargetsClear:
      return PaperRow{0.25, 7, 103};
    case TrialKind::kSingleTargetOneObstacle:
      return PaperRow{0.4, 2.8, 72};
    case TrialKind::kSingleTargetThreeObstacles:
      return PaperRow{0.2, 3, 93};
    case TrialKind::kSingleTargetImplicit:
      return PaperRow{0.43, 1.33, 53};
    default:
      return std::nullopt;
  }
}

std::string markdownTable(const std::vector<TrialStats>& trials) {
  std::string s =
      "| Scenario | Sessions | Success | Collisions | Min. clearance (m) | Re-plans | Stops | Error (m) | Num. "
      "directives "
      "| Planning (s) | Driving (s) | Paper error (m) | Paper steps | Paper time (s) |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const TrialStats& t : trials) {
    s += "| " + t.scenario + " | " + std::to_string(t.sessions) + " | " + fixed(100 * t.successRate(), 0) + " % | " +
         std::to_string(t.collisions) + " | " + clearanceCell(t.min_clearance_m) + " | " + fixed(t.mean_replans, 2) +
         " | " + fixed(t.mean_stops, 2) + " | " + fixed(t.mean_error_m, 2) + " | " + fixed(t.mean_directives, 2) +
         " | " + fixed(t.mean_planning_s, 2) + " | " + fixed(t.mean_driving_s, 1) + " |" + paperCells(t.kind) + "\n";
  }
  return s;
}

std::string jsonReport(const std::vector<TrialStats>& trials, int indent) {
  nlohmann::json list = nlohmann::json::array();
  for (const TrialStats& t : trials) {
    const std::optional<PaperRow> p = paperRow(t.kind);
    list.push_back({{"scenario", t.scenario},
                    {"trial", toString(t.kind)},
                    {"sessions", t.sessions},
                    {"successes", t.successes},
                    {"success_rate", t.successRate()},
                    {"collisions", t.collisions},
                    {"failed_plans", t.failed_plans},
                    {"success_radius_m", t.success_radius},
                    {"mean_error_m", t.mean_error_m},
                    {"median_error_m", t.median_error_m},
                    {"max_error_m", t.max_error_m},
                    {"mean_directives", t.mean_directives},
                    {"mean_planning_s", t.mean_planning_s},
                    {"mean_driving_s", t.mean_driving_s},
                    {"replans", t.mean_replans},
                    {"sessions_with_replans", t.sessions_with_replans},
                    {"stops", t.mean_stops},
                    {"median_replan_ms", t.median_replan_ms},
                    {"min_clearance_m", finiteOrNull(t.min_clearance_m)},
                    {"paper_error_m", p ? nlohmann::json(p->error_m) : nlohmann::json(nullptr)},
                    {"paper_directives", p ? nlohmann::json(p->directives) : nlohmann::json(nullptr)},
                    {"paper_time_s", p ? nlohmann::json(p->time_s) : nlohmann::json(nullptr)}});
  }
  return list.dump(indent);
}

}  // namespace s2t::guidance
