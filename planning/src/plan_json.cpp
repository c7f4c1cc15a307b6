#include "planning/plan_json.h"

#include "core/utf8.h"

namespace s2t::planning {
namespace {

using nlohmann::json;

json poseJson(const geometry::Pose2& p) {
  return json::array({p.x, p.y, p.theta});
}

json pathJson(const geometry::Path2& path) {
  json a = json::array();
  for (const auto& p : path) a.push_back(poseJson(p));
  return a;
}

json text(const std::string& s) {
  return core::toValidUtf8(s);
}

json texts(const std::vector<std::string>& v) {
  json a = json::array();
  for (const auto& s : v) a.push_back(text(s));
  return a;
}

}  // namespace

json toJson(const PlanResult& r, std::optional<double> map_ms) {
  json j;
  j["status"] = toString(r.status);
  j["command"] = text(r.command);
  if (r.transcript) {
    j["transcript"] = text(*r.transcript);
    j["transcript_confidence"] = r.transcript_confidence ? json(*r.transcript_confidence) : json(nullptr);
  }
  j["standardized"] = text(r.standardized);
  j["ignored_words"] = texts(r.ignored_words);
  j["mapped_words"] = texts(r.mapped_words);
  j["parts"] = json::array();
  for (const PlanPart& p : r.parts)
    j["parts"].push_back({{"standardized", text(p.standardized)}, {"goal", poseJson(p.goal)}});
  j["start"] = poseJson(r.start);
  j["goal"] = r.prior.empty() ? json(nullptr) : poseJson(r.goal);
  j["command_goal"] = r.prior.empty() ? json(nullptr) : poseJson(r.command_goal);
  j["goal_adjusted"] = r.goal_adjusted;
  j["path"] = pathJson(r.path);
  j["prior"] = pathJson(r.prior);
  j["samples"] = r.samples.size();
  j["prior_was_free"] = r.prior_was_free;
  j["optimizer_iterations"] = r.optimizer_iterations;
  j["min_clearance_m"] = r.hasPath() ? json(r.min_clearance) : json(nullptr);
  j["safety_margin"] = r.safety_margin;
  j["margin_met"] = r.hasPath() ? json(r.margin_met) : json(nullptr);
  j["timing_ms"] = {{"dlm", r.timings.dlm_ms},
                    {"planning", r.timings.planning_ms},
                    {"optimization", r.timings.optimization_ms},
                    {"verification", r.timings.verification_ms},
                    {"total", r.timings.total_ms}};
  if (map_ms) j["timing_ms"]["map"] = *map_ms;
  j["warnings"] = texts(r.warnings);
  if (!r.ok()) j["error"] = text(r.error);
  return j;
}

std::string dumpLine(const json& j) {
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace s2t::planning
