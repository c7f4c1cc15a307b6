#pragma once
// A PlanResult as JSON, the one object per plan that dlm-plan writes (its
// --help lists the fields). Writing never throws on a user's bytes: strings
// are made valid UTF-8 first (U+FFFD for a bad byte; PlanResult::warnings
// says so), and the dump replaces anything left.
// Units: metres, radians, milliseconds. Pure functions; thread-safe.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "planning/plan_result.h"

namespace s2t::planning {

/// The result's JSON object. `map_ms`: the map's loading and building, which is not part of
/// any one plan (timing_ms.map; omitted when none).
nlohmann::json toJson(const PlanResult& result, std::optional<double> map_ms = std::nullopt);

/// One line of JSON text (no newline), valid UTF-8 whatever the strings held.
std::string dumpLine(const nlohmann::json& j);

}  // namespace s2t::planning
