// s2t.World: the map a plan needs, from a scenario, an OctoMap file, a NumPy
// occupancy grid or nothing (free space), and the questions a script asks of
// it (is a pose free, is a path, how far from the obstacles).
//
// Frames: world, metres and radians. Errors: a file or grid that cannot be
// used raises s2t.MapError naming it; a wrong argument TypeError/ValueError.
// Thread safety: immutable; queries release the GIL and may run in parallel.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "maps/grid_octree.h"
#include "maps/occupancy_grid.h"
#include "maps/octomap_io.h"
#include "maps/scenario.h"
#include "python/src/arrays.h"
#include "python/src/bindings.h"

namespace py = pybind11;

namespace s2t::python {
namespace {

std::shared_ptr<WorldHandle> handleOf(std::shared_ptr<const planning::World> world, std::string name) {
  auto h = std::make_shared<WorldHandle>();
  h->world = std::move(world);
  h->name = std::move(name);
  return h;
}

std::shared_ptr<WorldHandle> fromScenario(const std::string& path, bool known_at_start) {
  py::gil_scoped_release unlocked;
  const maps::Scenario s = maps::loadScenario(path);
  return handleOf(
      planning::World::fromScenario(s, known_at_start ? maps::ObstacleSet::kKnownAtStart : maps::ObstacleSet::kAll),
      s.name);
}

std::shared_ptr<WorldHandle> fromOctomap(const std::string& path) {
  py::gil_scoped_release unlocked;
  return handleOf(planning::World::fromOcTree(maps::loadOcTree(path)), path);
}

std::shared_ptr<WorldHandle> fromGrid(py::handle array, double resolution, py::handle origin) {
  const maps::OccupancyGrid grid = gridArg(array, resolution, pointArg(origin, "origin"));
  py::gil_scoped_release unlocked;
  // Each known cell a column as tall as the default robot's body, so it blocks its whole height band.
  const maps::Footprint robot;
  return handleOf(planning::World::fromOcTree(maps::ocTreeOfGrid(grid, robot.height()), robot, grid.bounds()),
                  "occupancy grid");
}

py::array_t<double> clearances(const WorldHandle& h, py::handle poses) {
  const geometry::Path2 path = pathArg(poses, "poses");
  std::vector<double> values(path.size());
  {
    py::gil_scoped_release unlocked;
    for (std::size_t i = 0; i < path.size(); ++i) values[i] = h.world->clearance()->clearance(path[i]);
  }
  return py::array_t<double>(values.size(), values.data());
}

py::object occupancy(const WorldHandle& h) {
  const planning::World& w = *h.world;
  const maps::OccupancyGrid grid =
      maps::sliceOcTree(*w.tree(), w.robot().groundClearance(), w.robot().height(), w.area());
  return py::make_tuple(gridArray(grid), grid.resolution(), py::make_tuple(grid.origin().x(), grid.origin().y()));
}

}  // namespace

void bindWorld(py::module_& m) {
  py::class_<WorldHandle, std::shared_ptr<WorldHandle>>(m, "World", "The map a plan needs (immutable, world frame, m).")
      .def_static("from_scenario", &fromScenario, py::arg("path"), py::arg("known_at_start") = false,
                  "A scenario file (.json, scenarios/README.md). known_at_start: leave out its hidden obstacles "
                  "(the robot's first map). Raises s2t.MapError.")
      .def_static("from_octomap", &fromOctomap, py::arg("path"),
                  "An OctoMap file (.bt or .ot; the area is the tree's bounding box). Raises s2t.MapError.")
      .def_static("from_grid", &fromGrid, py::arg("array"), py::arg("resolution"), py::arg("origin"),
                  "A 2-D occupancy grid: array[iy, ix] covers x in origin[0] + [ix, ix + 1) * resolution and y in "
                  "origin[1] + [iy, iy + 1) * resolution (row 0 at the origin, as ROS's OccupancyGrid); bool "
                  "(True occupied) or integers (0 free, > 0 occupied, < 0 unknown). Each known cell becomes a "
                  "column as tall as the robot. Raises TypeError/ValueError for a bad array, s2t.MapError for a "
                  "grid with no known cell.")
      .def_static(
          "free_space",
          [](py::handle center, double size) {
            const geometry::Pose2 c = poseArg(center, "center");
            positiveArg(size, "size");
            py::gil_scoped_release unlocked;
            return handleOf(planning::World::freeSpace(c, size), "free space");
          },
          py::arg("center") = py::make_tuple(0.0, 0.0, 0.0), py::arg("size") = 24.0,
          "Obstacle-free space, size m square around center.")
      .def_property_readonly("name", [](const WorldHandle& h) { return h.name; })
      .def_property_readonly(
          "area",
          [](const WorldHandle& h) {
            const auto& a = h.world->area();
            return py::make_tuple(py::make_tuple(a.min.x(), a.min.y()), py::make_tuple(a.max.x(), a.max.y()));
          },
          "((x_min, y_min), (x_max, y_max)), m: the floor a plan may use")
      .def_property_readonly("resolution", [](const WorldHandle& h) { return h.world->resolution(); })
      .def_property_readonly("is_free_space", [](const WorldHandle& h) { return h.world->isFreeSpace(); })
      .def_property_readonly(
          "start",
          [](const WorldHandle& h) -> py::object {
            if (!h.world->scenario()) return py::none();
            return poseTuple(h.world->scenario()->start);
          },
          "the scenario's start pose, or None")
      .def_property_readonly(
          "targets",
          [](const WorldHandle& h) {
            std::vector<double> xy;
            if (h.world->scenario())
              for (const auto& t : h.world->scenario()->targets) xy.insert(xy.end(), {t.x(), t.y()});
            return py::array_t<double>({static_cast<py::ssize_t>(xy.size() / 2), py::ssize_t{2}}, xy.data());
          },
          "the scenario's targets, N x 2 (empty without a scenario)")
      .def(
          "is_free", [](const WorldHandle& h, py::handle pose) { return h.world->isFree(poseArg(pose, "pose")); },
          py::arg("pose"), "True when the robot's body at (x, y, theta) is inside the area and hits nothing (FCL).")
      .def(
          "path_is_free",
          [](const WorldHandle& h, py::handle path, double step) {
            const geometry::Path2 p = pathArg(path, "path");
            positiveArg(step, "step");
            py::gil_scoped_release unlocked;
            return h.world->checker().checkPath(p, step).collision_free;
          },
          py::arg("path"), py::arg("step") = 0.02,
          "The dense FCL check of an N x 3 path: no body point moves more than step m between checks.")
      .def("clearance", &clearances, py::arg("poses"),
           "The footprint clearance (m, negative inside an obstacle) of each pose of an N x 3 array, from the "
           "distance field.")
      .def("occupancy", &occupancy,
           "(grid, resolution, origin): the slice over the robot's height band in from_grid's layout (int8: -1 "
           "unknown, 0 free, 100 occupied), so World.from_grid(*world.occupancy()) rebuilds it.")
      .def("__repr__", [](const WorldHandle& h) { return "<s2t.World '" + h.name + "'>"; });
}

}  // namespace s2t::python
