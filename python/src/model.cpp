// s2t.load_model and s2t.Model: the DLM alone, text in, robot-frame samples out.
//
// Frames: every pose of a sample is in the robot frame at the pose the command
// was given (x forward, y left, m; theta rad, continuous), without the implicit
// origin, as dlm/model/directive_model.h gives them. Thread safety: sampling
// releases the GIL; one Model may sample in several threads at once (sample()
// is const in C++). Same command, options and seed: the same samples.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <stdexcept>

#include "python/src/arrays.h"
#include "python/src/bindings.h"

namespace py = pybind11;

namespace s2t::python {
namespace {

using dlm::model::MotionSamples;

// As s2t.Planner's sample_threads option: more threads than cores only cost.
constexpr int kMaxThreads = 16;

// The model refuses options outside its limits with std::invalid_argument; said as the
// argument's fault, in Python's terms.
MotionSamples sampleOf(const ModelHandle& h, const std::string& command, int k, std::uint64_t seed, int ddim_steps,
                       int threads) {
  if (k < 1 || k > 4096) throw py::value_error("k: the sample count must lie in [1, 4096], got " + std::to_string(k));
  if (threads < 1 || threads > kMaxThreads)
    throw py::value_error("threads: must lie in [1, " + std::to_string(kMaxThreads) + "], got " +
                          std::to_string(threads));
  // The model would clamp the step count silently; a script asking for 0 or 500 steps has a bug.
  const int T = h.model->config().diffusion_steps;
  if (ddim_steps < 1 || ddim_steps > T)
    throw py::value_error("ddim_steps: must lie in [1, " + std::to_string(T) + "], got " + std::to_string(ddim_steps));
  dlm::model::SampleOptions options;
  options.samples = k;
  options.seed = seed;
  options.ddim_steps = ddim_steps;
  options.threads = threads;
  try {
    py::gil_scoped_release unlocked;
    return h.model->sample(command, options);
  } catch (const std::invalid_argument& e) {  // a limit of the model's beyond the two checked here
    throw py::value_error(std::string("model.sample: ") + e.what());
  }
}

py::list partsList(const MotionSamples& m) {
  py::list parts;
  for (const auto& p : m.parts)
    parts.append(py::dict(py::arg("standardized") = p.standardized, py::arg("goal") = poseTuple(p.final_pose)));
  return parts;
}

}  // namespace

void bindModel(py::module_& m) {
  py::enum_<MotionSamples::Status>(m, "MotionStatus", "What the DLM made of a command.")
      .value("OK", MotionSamples::Status::kOk)
      .value("NOT_A_MOTION", MotionSamples::Status::kNotAMotion)
      .value("EMPTY", MotionSamples::Status::kEmpty)
      .value("OUT_OF_RANGE", MotionSamples::Status::kOutOfRange)
      .value("UNPLACED_GOAL", MotionSamples::Status::kUnplacedGoal);

  py::class_<MotionSamples>(m, "Motion",
                            "The DLM's answer for one command (robot frame at the command's pose, m and rad).")
      .def_readonly("status", &MotionSamples::status)
      .def_readonly("message", &MotionSamples::message, "why, when status is not OK")
      .def_readonly("standardized", &MotionSamples::standardized)
      .def_readonly("ignored_words", &MotionSamples::ignored_words)
      .def_readonly("mapped_words", &MotionSamples::mapped_words)
      .def_property_readonly(
          "samples", [](const MotionSamples& s) { return samplesArray(s.samples, {}); },
          "K x H x 3 float64; a sample cut shorter by ATLD holds its last pose (see sample_lengths)")
      .def_property_readonly(
          "sample_lengths", [](const MotionSamples& s) { return lengthsArray(s.samples); },
          "K int64, each sample's own number of poses")
      .def_property_readonly(
          "consensus", [](const MotionSamples& s) { return pathArray(s.consensus); }, "H x 3 float64")
      .def_property_readonly(
          "spread", [](const MotionSamples& s) { return py::array_t<double>(s.spread.size(), s.spread.data()); },
          "per consensus pose: RMS distance of the samples from it, m")
      .def_property_readonly("parts", &partsList, "[{'standardized': str, 'goal': (x, y, theta)}], in order")
      .def_property_readonly("ok", &MotionSamples::ok)
      .def("__repr__", [](const MotionSamples& s) {
        return "<s2t.Motion '" + s.standardized + "': " + std::to_string(s.samples.size()) + " samples>";
      });

  py::class_<ModelHandle, std::shared_ptr<ModelHandle>>(m, "Model", "A loaded Directive Language Model (immutable).")
      .def(
          "sample",
          [](const ModelHandle& h, const std::string& command, int k, std::uint64_t seed, int ddim_steps, int threads) {
            const MotionSamples s = sampleOf(h, command, k, seed, ddim_steps, threads);
            return samplesArray(s.samples, {});
          },
          py::arg("command"), py::arg("k") = 16, py::arg("seed") = 0, py::arg("ddim_steps") = 10,
          py::arg("threads") = 1,
          "K x H x 3 float64 samples of the command, robot frame (cut by ATLD; a shorter sample holds its "
          "last pose). A command with no motion meaning gives shape (0, 0, 3): sample_motion() says why. "
          "threads: the samples (or a sequence's parts) split over that many threads; the same samples to "
          "float rounding.")
      .def("sample_motion", &sampleOf, py::arg("command"), py::arg("k") = 16, py::arg("seed") = 0,
           py::arg("ddim_steps") = 10, py::arg("threads") = 1,
           "Everything the DLM answers for the command, as an s2t.Motion.")
      .def(
          "standardize",
          [](const ModelHandle& h, const std::string& command) { return h.model->prepare(command).canonical; },
          py::arg("command"), "The canonical text the model reads for a command.")
      .def_property_readonly("path", [](const ModelHandle& h) { return h.path; })
      .def_property_readonly("parameter_count", [](const ModelHandle& h) { return h.model->parameterCount(); })
      .def("__repr__", [](const ModelHandle& h) { return "<s2t.Model '" + h.path + "'>"; });

  m.def(
      "load_model",
      [](const std::string& path) {
        auto h = std::make_shared<ModelHandle>();
        {
          py::gil_scoped_release unlocked;
          h->model = dlm::model::DirectiveModel::load(path);
        }
        h->path = path;
        return h;
      },
      py::arg("path") = dlm::model::kDefaultModelFile,
      "Reads a model file (default models/dlm.model, relative to the working directory). Raises s2t.ModelError.");
}

}  // namespace s2t::python
