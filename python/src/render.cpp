// s2t.render_png: a plan drawn on its world, the picture dlm-plan --png writes
// (the same layers, styles and title as writePicture() in examples/dlm_plan.cpp:
// render/ may not know a PlanResult, so each program that has one fills the
// MapPicture itself). Releases the GIL while drawing; a file that cannot be
// written raises OSError naming it.
#include <pybind11/pybind11.h>

#include <stdexcept>

#include "core/error.h"
#include "maps/occupancy_grid.h"
#include "python/src/bindings.h"
#include "render/map_picture.h"

namespace py = pybind11;

namespace s2t::python {
namespace {

render::MapPicture pictureOf(const planning::PlanResult& r, const WorldHandle* handle) {
  render::MapPicture pic;
  const planning::World* world = handle ? handle->world.get() : nullptr;
  if (world && world->scenario() && !world->isFreeSpace()) {
    pic = render::pictureOf(*world->scenario());
  } else if (world && !world->isFreeSpace()) {
    pic.robot = world->robot();
    pic.occupancy = maps::sliceOcTree(*world->tree(), pic.robot.groundClearance(), pic.robot.height(), world->area());
    pic.area = world->area();
  }
  const std::string name = handle && !world->isFreeSpace() ? handle->name : "";
  pic.title = "\"" + r.command + "\": " + planning::toString(r.status) + (name.empty() ? "" : " on " + name);
  pic.start = r.start;
  pic.targets.clear();
  if (!r.prior.empty()) pic.targets.push_back({r.goal.x, r.goal.y});
  for (const auto& s : r.samples) pic.paths.push_back({s, "DLM samples", render::PathStyle::kFaint, {}, ""});
  if (!r.prior.empty()) pic.paths.push_back({r.prior, "DLM prior (consensus)", render::PathStyle::kNormal, {}, ""});
  if (!r.path.empty()) pic.paths.push_back({r.path, "planned path", render::PathStyle::kBold, {}, ""});
  if (!world || world->isFreeSpace()) pic.area = render::areaAround(pic.paths);
  return pic;
}

}  // namespace

void bindRender(py::module_& m) {
  m.def(
      "render_png",
      [](const std::shared_ptr<WorldHandle>& world, const planning::PlanResult& result, const std::string& path) {
        Eigen::Vector2i size;
        try {
          py::gil_scoped_release unlocked;
          size = render::writePng(pictureOf(result, world.get()), path);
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
