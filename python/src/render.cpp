// s2t.render_png: a plan drawn on its world, the picture dlm-plan --png writes
// (guidance::pictureOfPlan). Releases the GIL while drawing; a file that cannot
// be written raises OSError naming it.
#include <pybind11/pybind11.h>

#include <stdexcept>

#include "core/error.h"
#include "guidance/plan_picture.h"
#include "python/src/bindings.h"
#include "render/map_picture.h"

namespace py = pybind11;

namespace s2t::python {

void bindRender(py::module_& m) {
  m.def(
      "render_png",
      [](const std::shared_ptr<WorldHandle>& world, const planning::PlanResult& result, const std::string& path) {
        Eigen::Vector2i size;
        try {
          py::gil_scoped_release unlocked;
          const planning::World* w = world ? world->world.get() : nullptr;
          size = render::writePng(guidance::pictureOfPlan(result, w, world ? world->name : ""), path);
        } catch (const core::Error&) {
          throw;  // a map that cannot be sliced: s2t.MapError, as everywhere
        } catch (const std::runtime_error& e) {
          PyErr_SetString(PyExc_OSError, e.what());  // writePng names the file it could not write
          throw py::error_already_set();
        }
        return py::make_tuple(size.x(), size.y());
      },
      py::arg("world"), py::arg("result"), py::arg("path"),
      "Draws result on world (None: free space) as a PNG at path: the occupancy slice and obstacles, the DLM's "
      "samples faint, its prior, the path bold, start and goal. Returns (width, height) in pixels.");
}

}  // namespace s2t::python
