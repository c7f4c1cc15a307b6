// s2t.Status and s2t.PlanResult: what a plan answers, as Python values.
//
// The attributes are those of dlm-plan's JSON (examples/dlm_plan.cpp) under
// the same names, so a script and the CLI read alike: paths as N x 3 float64
// arrays (world frame, start first, m and rad, headings continuous), samples
// K x H x 3, goals as (x, y, theta) tuples (None when the DLM gave no prior),
// clearance and margin_met None without a path. A result is a plain value.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "python/src/arrays.h"
#include "python/src/bindings.h"

namespace py = pybind11;

namespace s2t::python {
namespace {

using planning::PlanResult;
using planning::PlanStatus;

py::object goalOrNone(const PlanResult& r, const geometry::Pose2& pose) {
  return r.prior.empty() ? py::object(py::none()) : py::object(poseTuple(pose));
}

py::dict timings(const PlanResult& r) {
  py::dict d;
  d["dlm"] = r.timings.dlm_ms;
  d["planning"] = r.timings.planning_ms;
  d["optimization"] = r.timings.optimization_ms;
  d["verification"] = r.timings.verification_ms;
  d["total"] = r.timings.total_ms;
  return d;
}

}  // namespace

void bindResult(py::module_& m) {
  py::enum_<PlanStatus>(m, "Status", "How a plan ended; OK, GOAL_ADJUSTED and DEADLINE_CUT carry a path.")
      .value("OK", PlanStatus::kOk)
      .value("GOAL_ADJUSTED", PlanStatus::kGoalAdjusted)
      .value("NOT_A_MOTION", PlanStatus::kNotAMotion)
      .value("START_IN_COLLISION", PlanStatus::kStartInCollision)
      .value("NO_PATH", PlanStatus::kNoPath)
      .value("TIMED_OUT", PlanStatus::kTimedOut)
      .value("CANCELLED", PlanStatus::kCancelled)
      .value("BAD_MAP", PlanStatus::kBadMap)
      .value("BAD_MODEL", PlanStatus::kBadModel)
      .value("BAD_REQUEST", PlanStatus::kBadRequest)
      .value("BAD_AUDIO", PlanStatus::kBadAudio)
      .value("NO_SPEECH", PlanStatus::kNoSpeech)
      .value("ASK_TO_REPEAT", PlanStatus::kAskToRepeat)
      .value("ASK_WHERE", PlanStatus::kAskWhere)
      .value("DEADLINE_CUT", PlanStatus::kDeadlineCut)
      .def_property_readonly(
          "text", [](PlanStatus s) { return planning::toString(s); }, "as dlm-plan's JSON says it: 'goal adjusted'");

  py::class_<PlanResult>(m, "PlanResult", "The answer of Planner.plan() (world frame, m and rad).")
      .def_readonly("status", &PlanResult::status)
      .def_property_readonly("ok", &PlanResult::ok, "True for OK and GOAL_ADJUSTED: path is verified collision-free")
      .def_property_readonly(
          "has_path", &PlanResult::hasPath,
          "True for ok and DEADLINE_CUT: path is verified collision-free (cut short by the deadline)")
      .def_readonly("warnings", &PlanResult::warnings, "what was changed or cut on the way in (bytes, words, tokens)")
      .def_readonly("error", &PlanResult::error, "why, when not ok (empty when ok)")
      .def_readonly("command", &PlanResult::command)
      .def_readonly("transcript", &PlanResult::transcript, "for plan_audio(): what the recognizer heard")
      .def_readonly("transcript_confidence", &PlanResult::transcript_confidence)
      .def_readonly("standardized", &PlanResult::standardized, "the canonical text the model saw")
      .def_readonly("ignored_words", &PlanResult::ignored_words, "words not understood and dropped")
      .def_readonly("mapped_words", &PlanResult::mapped_words, "unknown words read by meaning, 'from -> to'")
      .def_property_readonly(
          "parts",
          [](const PlanResult& r) {
            py::list parts;
            for (const auto& p : r.parts)
              parts.append(py::dict(py::arg("standardized") = p.standardized, py::arg("goal") = poseTuple(p.goal)));
            return parts;
          },
          "[{'standardized': str, 'goal': (x, y, theta)}]: each part of the command, in order")
      .def_property_readonly("start", [](const PlanResult& r) { return poseTuple(r.start); })
      .def_property_readonly(
          "goal", [](const PlanResult& r) { return goalOrNone(r, r.goal); }, "where the path ends (adjusted or not)")
      .def_property_readonly(
          "command_goal", [](const PlanResult& r) { return goalOrNone(r, r.command_goal); },
          "where the DLM's consensus ends")
      .def_readonly("goal_adjusted", &PlanResult::goal_adjusted)
      .def_property_readonly(
          "path", [](const PlanResult& r) { return pathArray(r.path); }, "N x 3 float64, empty unless ok")
      .def_property_readonly(
          "prior", [](const PlanResult& r) { return pathArray(r.prior); }, "the DLM's consensus, N x 3 float64")
      .def_property_readonly(
          "samples", [](const PlanResult& r) { return samplesArray(r.samples, r.start); },
          "the DLM's samples, K x H x 3 float64, start first; a shorter sample holds its last pose")
      .def_property_readonly(
          "sample_lengths", [](const PlanResult& r) { return lengthsArray(r.samples); },
          "K int64, each sample's own number of poses")
      .def_property_readonly(
          "min_clearance_m",
          [](const PlanResult& r) { return r.ok() ? py::object(py::float_(r.min_clearance)) : py::object(py::none()); },
          "least footprint clearance along the path, m (None without a path)")
      .def_readonly("safety_margin", &PlanResult::safety_margin, "m, as asked")
      .def_property_readonly(
          "margin_met",
          [](const PlanResult& r) { return r.ok() ? py::object(py::bool_(r.margin_met)) : py::object(py::none()); },
          "the path keeps the margin (less only near a closer end); None without a path")
      .def_readonly("prior_was_free", &PlanResult::prior_was_free, "the consensus itself was the answer")
      .def_readonly("optimizer_iterations", &PlanResult::optimizer_iterations)
      .def_property_readonly("timing_ms", &timings, "{'dlm', 'planning', 'optimization', 'verification', 'total'}")
      .def("__repr__", [](const PlanResult& r) {
        return "<s2t.PlanResult '" + r.command + "': " + planning::toString(r.status) + ", " +
               std::to_string(r.path.size()) + " poses>";
      });
}

}  // namespace s2t::python
