// s2t.Planner: configure once with a world, a model and options, then plan()
// many commands, as planning/planner.h and dlm-plan do.
//
// Options are keyword arguments named as PlannerOptions' fields (and the CLI's
// per-plan defaults timeout_s and samples); an unknown or ill-typed one is a
// TypeError, an out-of-range one a ValueError, at construction. The defaults
// are dlm-plan's, so the same command, start and seed give the CLI's answer.
// Thread safety: plan() and plan_audio() release the GIL for the whole plan;
// one Planner may plan in several Python threads at once (Planner::plan() is
// const; the speech recognizer serialises its own decoding).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <functional>
#include <map>
#include <mutex>
#include <type_traits>

#include "python/src/arrays.h"
#include "python/src/bindings.h"
#include "speech/listener.h"

namespace py = pybind11;

namespace s2t::python {
namespace {

// Everything a Planner is configured with, before it is built.
struct Settings {
  planning::PlannerOptions options;
  double timeout_s = 2.0;
  int samples = 16;
  speech::RecognizerConfig recognizer;
};

template <typename T>
T cast(py::handle value, const std::string& name) {
  // pybind11 would turn a float into an int or a str into a bool silently-ish; refuse those too.
  if constexpr (std::is_same_v<T, bool>) {
    if (!py::isinstance<py::bool_>(value)) throw py::type_error(name + ": expected True or False");
  } else if constexpr (std::is_integral_v<T>) {
    if (!py::isinstance<py::int_>(value) || py::isinstance<py::bool_>(value))
      throw py::type_error(name + ": expected an int");
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!py::isinstance<py::str>(value)) throw py::type_error(name + ": expected a str");
  }
  try {
    return value.cast<T>();
  } catch (const py::cast_error&) {
    throw py::type_error(name + ": expected a " + (std::is_floating_point_v<T> ? "number" : "value of its type") +
                         ", got " + py::type::handle_of(value).attr("__name__").cast<std::string>());
  }
}

double number(py::handle value, const std::string& name, double low, double high) {
  const double v = cast<double>(value, name);
  if (!(v >= low && v <= high))
    throw py::value_error(name + ": must lie in [" + std::to_string(low) + ", " + std::to_string(high) + "], got " +
                          std::to_string(v));
  return v;
}

double positive(py::handle value, const std::string& name) {
  const double v = cast<double>(value, name);
  return positiveArg(v, name.c_str());
}

using Setter = std::function<void(Settings&, py::handle, const std::string&)>;

const std::map<std::string, Setter>& setters() {
  static const std::map<std::string, Setter> table = {
      {"safety_margin",
       [](Settings& s, py::handle v, const std::string& n) { s.options.safety_margin = number(v, n, 0.0, 1e3); }},
      {"kinematics",
       [](Settings& s, py::handle v, const std::string& n) {
         const std::string k = cast<std::string>(v, n);
         if (k != "holonomic" && k != "differential")
           throw py::value_error(n + ": 'holonomic' or 'differential', got '" + k + "'");
         s.options.projection.kinematics =
             k == "differential" ? constraints::Kinematics::kDifferentialDrive : constraints::Kinematics::kHolonomic;
       }},
      {"use_prior_sampler",
       [](Settings& s, py::handle v, const std::string& n) { s.options.use_prior_sampler = cast<bool>(v, n); }},
      {"accept_free_prior",
       [](Settings& s, py::handle v, const std::string& n) { s.options.accept_free_prior = cast<bool>(v, n); }},
      {"waypoint_step",
       [](Settings& s, py::handle v, const std::string& n) { s.options.waypoint_step = positive(v, n); }},
      {"verify_step", [](Settings& s, py::handle v, const std::string& n) { s.options.verify_step = positive(v, n); }},
      {"goal_tolerance",
       [](Settings& s, py::handle v, const std::string& n) { s.options.goal_tolerance = positive(v, n); }},
      {"max_goal_adjustment",
       [](Settings& s, py::handle v, const std::string& n) { s.options.max_goal_adjustment = number(v, n, 0.0, 1e3); }},
      {"goal_clearance",
       [](Settings& s, py::handle v, const std::string& n) { s.options.goal_clearance = number(v, n, 0.0, 1e3); }},
      {"ddim_steps",
       [](Settings& s, py::handle v, const std::string& n) {
         s.options.ddim_steps = cast<int>(v, n);
         number(v, n, 1, 1000);
       }},
      {"sample_threads",
       [](Settings& s, py::handle v, const std::string& n) {
         s.options.sample_threads = cast<int>(v, n);
         number(v, n, 1, 16);
       }},
      {"min_transcript_confidence",
       [](Settings& s, py::handle v, const std::string& n) {
         s.options.min_transcript_confidence = number(v, n, 0.0, 1.0);
       }},
      {"timeout_s", [](Settings& s, py::handle v, const std::string& n) { s.timeout_s = number(v, n, 1e-3, 3600); }},
      {"samples",
       [](Settings& s, py::handle v, const std::string& n) {
         s.samples = cast<int>(v, n);
         number(v, n, 1, 4096);
       }},
      {"language_model",
       [](Settings& s, py::handle v, const std::string& n) { s.recognizer.language_model = cast<std::string>(v, n); }},
      {"dictionary",
       [](Settings& s, py::handle v, const std::string& n) { s.recognizer.dictionary = cast<std::string>(v, n); }},
  };
  return table;
}

// The per-handle state plan_audio() needs: one recognizer, loaded at its first use.
struct Speech {
  speech::RecognizerConfig config;
  std::mutex mutex;
  std::shared_ptr<const speech::Recognizer> recognizer;
};

/// A configured planner, with the handles it was configured with (kept alive with it).
struct PlannerHandle {
  std::shared_ptr<const planning::Planner> planner;
  std::shared_ptr<WorldHandle> world;  ///< null: free space around each start
  std::shared_ptr<ModelHandle> model;
  Settings settings;
  std::shared_ptr<Speech> speech = std::make_shared<Speech>();
};

std::shared_ptr<PlannerHandle> configure(std::shared_ptr<WorldHandle> world, std::shared_ptr<ModelHandle> model,
                                         const py::kwargs& kwargs) {
  if (!model) throw py::type_error("model: expected an s2t.Model (s2t.load_model(path)), got None");
  auto h = std::make_shared<PlannerHandle>();
  // dlm-plan's defaults: its transcript threshold is the recognizer's recommendation.
  h->settings.options.min_transcript_confidence = speech::kRecommendedMinConfidence;
  for (const auto& [key, value] : kwargs) {
    const std::string name = key.cast<std::string>();
    const auto it = setters().find(name);
    if (it == setters().end()) {
      std::string known;
      for (const auto& [k, unused] : setters()) known += (known.empty() ? "" : ", ") + k;
      throw py::type_error("Planner: unknown option '" + name + "' (options: " + known + ")");
    }
    it->second(h->settings, value, name);
  }
  const int T = model->model->config().diffusion_steps;  // the planner would clamp it silently
  if (h->settings.options.ddim_steps > T)
    throw py::value_error("ddim_steps: must lie in [1, " + std::to_string(T) + "] for this model, got " +
                          std::to_string(h->settings.options.ddim_steps));
  h->world = std::move(world);
  h->model = std::move(model);
  h->speech->config = h->settings.recognizer;
  h->planner = std::make_shared<const planning::Planner>(h->world ? h->world->world : nullptr, h->model->model,
                                                         h->settings.options);
  return h;
}

planning::PlanQuery queryOf(const PlannerHandle& h, const py::object& start, std::uint64_t seed,
                            const std::optional<double>& timeout_s, const std::optional<int>& samples) {
  planning::PlanQuery q;
  if (!start.is_none())
    q.start = poseArg(start, "start");
  else if (h.world && h.world->world->scenario())
    q.start = h.world->world->scenario()->start;  // dlm-plan --scenario's default
  q.seed = seed;
  q.timeout_s = timeout_s ? positiveArg(*timeout_s, "timeout_s") : h.settings.timeout_s;
  q.samples = samples.value_or(h.settings.samples);
  if (q.samples < 1 || q.samples > 4096)
    throw py::value_error("samples: must lie in [1, 4096], got " + std::to_string(q.samples));
  return q;
}

planning::PlanResult plan(const PlannerHandle& h, const std::string& command, const py::object& start,
                          std::uint64_t seed, const std::optional<double>& timeout_s,
                          const std::optional<int>& samples) {
  planning::PlanQuery q = queryOf(h, start, seed, timeout_s, samples);
  q.command = command;
  py::gil_scoped_release unlocked;
  return h.planner->plan(q);
}

planning::PlanResult planAudio(const PlannerHandle& h, const std::string& path, const py::object& start,
                               std::uint64_t seed, const std::optional<double>& timeout_s,
                               const std::optional<int>& samples) {
  planning::PlanQuery q = queryOf(h, start, seed, timeout_s, samples);
  py::gil_scoped_release unlocked;
  // The recording first, as dlm-plan: the recognizer's models load only for a usable one.
  const speech::Audio audio = speech::readWav(path);
  std::shared_ptr<const speech::Recognizer> recognizer;
  {
    std::lock_guard<std::mutex> lock(h.speech->mutex);
    if (!h.speech->recognizer) h.speech->recognizer = std::make_shared<const speech::Recognizer>(h.speech->config);
    recognizer = h.speech->recognizer;
  }
  const auto heard = speech::Listener(recognizer).hearCommand(audio);
  q.command = heard ? heard->transcript.text : "";
  q.heard = planning::HeardCommand{heard ? heard->transcript.confidence : 0.0};
  return h.planner->plan(q);
}

py::dict optionsOf(const PlannerHandle& h) {
  const planning::PlannerOptions& o = h.settings.options;
  py::dict d;
  d["safety_margin"] = o.safety_margin;
  d["kinematics"] =
      o.projection.kinematics == constraints::Kinematics::kDifferentialDrive ? "differential" : "holonomic";
  d["use_prior_sampler"] = o.use_prior_sampler;
  d["accept_free_prior"] = o.accept_free_prior;
  d["waypoint_step"] = o.waypoint_step;
  d["verify_step"] = o.verify_step;
  d["goal_tolerance"] = o.goal_tolerance;
  d["max_goal_adjustment"] = o.max_goal_adjustment;
  d["goal_clearance"] = o.goal_clearance;
  d["ddim_steps"] = o.ddim_steps;
  d["sample_threads"] = o.sample_threads;
  d["min_transcript_confidence"] = o.min_transcript_confidence;
  d["timeout_s"] = h.settings.timeout_s;
  d["samples"] = h.settings.samples;
  d["language_model"] = h.settings.recognizer.language_model;
  d["dictionary"] = h.settings.recognizer.dictionary;
  return d;
}

}  // namespace

void bindPlanner(py::module_& m) {
  py::class_<PlannerHandle, std::shared_ptr<PlannerHandle>>(
      m, "Planner",
      "Planner(world, model, **options): world an s2t.World (None: free space around each start), model an "
      "s2t.Model. Options (dlm-plan's defaults): safety_margin=0.15 m, kinematics='holonomic' or 'differential', "
      "use_prior_sampler=True, accept_free_prior=True, waypoint_step=0.05, verify_step=0.02, goal_tolerance=0.05, "
      "max_goal_adjustment=1.5, goal_clearance=0 (m: a free goal nearer an obstacle moves off), ddim_steps=10, "
      "min_transcript_confidence=1e-5, timeout_s=2.0, samples=16, "
      "language_model and dictionary (plan_audio's, relative to the working directory).")
      .def(py::init(&configure), py::arg("world"), py::arg("model"))
      .def("plan", &plan, py::arg("command"), py::arg("start") = py::none(), py::arg("seed") = 0,
           py::arg("timeout_s") = py::none(), py::arg("samples") = py::none(),
           "Plans a command from start (x, y, theta; default the scenario's start, else the origin). The GIL is "
           "released while it plans. Outcomes are statuses (result.status); a bad argument raises.")
      .def("plan_audio", &planAudio, py::arg("wav_path"), py::arg("start") = py::none(), py::arg("seed") = 0,
           py::arg("timeout_s") = py::none(), py::arg("samples") = py::none(),
           "Plans the command spoken in a WAV file (as dlm-plan --audio): result.transcript says what was heard. "
           "Raises s2t.AudioError for a recording that cannot be read, s2t.RecognizerError for missing speech "
           "models.")
      .def_property_readonly("world", [](const PlannerHandle& h) { return h.world; })
      .def_property_readonly("model", [](const PlannerHandle& h) { return h.model; })
      .def_property_readonly("options", &optionsOf, "the options as configured, defaults included")
      .def("__repr__", [](const PlannerHandle& h) {
        return "<s2t.Planner on '" + (h.world ? h.world->name : std::string("free space")) + "'>";
      });
}

}  // namespace s2t::python
