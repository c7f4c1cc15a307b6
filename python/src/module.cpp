// The Python module `s2t`: the planner as a library for scripts, with NumPy
// arrays for poses, paths, samples and grids (python/README.md shows it).
//
// At import it sets up threads and logging as every program of the project
// does at start-up (dlm/model/threads.h: one BLAS thread, LibTorch's default
// intra-op threads; OMPL's informational messages off), so a plan from Python
// runs as, and answers the same as, the same plan from dlm-plan.
#include <ompl/util/Console.h>
#include <pybind11/pybind11.h>

#include "dlm/model/threads.h"
#include "python/src/bindings.h"

namespace py = pybind11;

PYBIND11_MODULE(s2t, m) {
  m.doc() =
      "Speech-to-Trajectory: plan a spoken or typed command (\"move forward five meters\") on a map. "
      "load_model(), World.from_scenario() / from_octomap() / from_grid(), Planner(world, model, **options), "
      "planner.plan(command, start=(x, y, theta), seed=0), model.sample(command), render_png(). "
      "World frame, metres and radians.";
  m.attr("__version__") = S2T_VERSION;
  s2t::dlm::model::configureThreads(0);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  s2t::python::bindErrors(m);
  s2t::python::bindModel(m);
  s2t::python::bindWorld(m);
  s2t::python::bindResult(m);
  s2t::python::bindPlanner(m);
  s2t::python::bindRender(m);
}
