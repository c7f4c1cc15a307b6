// Python values <-> geometry (see arrays.h for the conventions).
#include "python/src/arrays.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace py = pybind11;

namespace s2t::python {
namespace {

std::string typeName(py::handle value) {
  return Py_TYPE(value.ptr())->tp_name;
}

std::string dtypeName(const py::dtype& dtype) {
  return dtype.attr("name").cast<std::string>();
}

std::string shapeOf(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// numpy would turn None into NaN and a string into its characters' codes or a
// parse; neither is what a caller meant, so both are refused before it tries.
py::array_t<double> numericArray(py::handle value, const std::string& name) {
  if (value.is_none() || py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value))
    throw py::type_error(name + ": expected numbers, got " + typeName(value));
  if (py::isinstance<py::array>(value)) {
    const py::dtype dtype = py::reinterpret_borrow<py::array>(value).dtype();
    if (std::string("biuf").find(dtype.kind()) == std::string::npos)
      throw py::type_error(name + ": expected a numeric array, got dtype " + dtypeName(dtype));
  }
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a) throw py::type_error(name + ": expected numbers, got " + typeName(value));
  return a;
}

void requireFinite(const py::array_t<double>& a, const std::string& name) {
  const double* p = a.data();
  for (py::ssize_t i = 0; i < a.size(); ++i)
    if (!std::isfinite(p[i])) throw py::value_error(name + ": every value must be finite (found NaN or infinity)");
}

}  // namespace

geometry::Pose2 poseArg(py::handle value, const char* name) {
  const auto a = numericArray(value, name);
  if (a.ndim() != 1 || a.size() != 3)
    throw py::value_error(std::string(name) + ": expected (x, y, theta), got shape " + shapeOf(a));
  requireFinite(a, name);
  return {a.data()[0], a.data()[1], a.data()[2]};
}

Eigen::Vector2d pointArg(py::handle value, const char* name) {
  const auto a = numericArray(value, name);
  if (a.ndim() != 1 || a.size() != 2)
    throw py::value_error(std::string(name) + ": expected (x, y), got shape " + shapeOf(a));
  requireFinite(a, name);
  return {a.data()[0], a.data()[1]};
}

geometry::Path2 pathArg(py::handle value, const char* name) {
  const auto a = numericArray(value, name);
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error(std::string(name) + ": expected an N x 3 array of (x, y, theta), got shape " + shapeOf(a));
  requireFinite(a, name);
  geometry::Path2 path(static_cast<std::size_t>(a.shape(0)));
  for (std::size_t i = 0; i < path.size(); ++i) path[i] = {a.at(i, 0), a.at(i, 1), a.at(i, 2)};
  return path;
}

double positiveArg(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw py::value_error(std::string(name) + ": must be a finite number > 0, got " + std::to_string(value));
  return value;
}

py::tuple poseTuple(const geometry::Pose2& pose) {
  return py::make_tuple(pose.x, pose.y, pose.theta);
}

py::array_t<double> pathArray(const geometry::Path2& path) {
  py::array_t<double> a({static_cast<py::ssize_t>(path.size()), py::ssize_t{3}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < path.size(); ++i) {
    m(i, 0) = path[i].x;
    m(i, 1) = path[i].y;
    m(i, 2) = path[i].theta;
  }
  return a;
}

py::array_t<double> samplesArray(const std::vector<geometry::Path2>& samples, const geometry::Pose2& rest) {
  std::size_t h = 0;
  for (const auto& s : samples) h = std::max(h, s.size());
  py::array_t<double> a({static_cast<py::ssize_t>(samples.size()), static_cast<py::ssize_t>(h), py::ssize_t{3}});
  auto m = a.mutable_unchecked<3>();
  for (std::size_t k = 0; k < samples.size(); ++k) {
    for (std::size_t i = 0; i < h; ++i) {
      const geometry::Pose2& p = i < samples[k].size() ? samples[k][i] : samples[k].empty() ? rest : samples[k].back();
      m(k, i, 0) = p.x;
      m(k, i, 1) = p.y;
      m(k, i, 2) = p.theta;
    }
  }
  return a;
}

py::array_t<std::int64_t> lengthsArray(const std::vector<geometry::Path2>& samples) {
  py::array_t<std::int64_t> a(static_cast<py::ssize_t>(samples.size()));
  for (std::size_t k = 0; k < samples.size(); ++k) a.mutable_at(k) = static_cast<std::int64_t>(samples[k].size());
  return a;
}

maps::OccupancyGrid gridArg(py::handle value, double resolution, const Eigen::Vector2d& origin) {
  if (!py::isinstance<py::array>(value))
    throw py::type_error("array: expected a 2-D numpy array of bool or integers, got " + typeName(value));
  const auto raw = py::reinterpret_borrow<py::array>(value);
  const char kind = raw.dtype().kind();
  if (kind != 'b' && kind != 'i' && kind != 'u')
    throw py::type_error("array: expected bool or integer cells (0 free, > 0 occupied, < 0 unknown), got dtype " +
                         dtypeName(raw.dtype()));
  if (raw.ndim() != 2) throw py::value_error("array: expected 2 dimensions (rows along y), got shape " + shapeOf(raw));
  if (raw.size() == 0) throw py::value_error("array: the grid is empty, shape " + shapeOf(raw));
  // Wider than int64 there is nothing: every bool and integer dtype converts exactly.
  const auto cells = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(raw);
  const int height = static_cast<int>(cells.shape(0)), width = static_cast<int>(cells.shape(1));
  maps::OccupancyGrid grid(origin, positiveArg(resolution, "resolution"), width, height);
  const auto c = cells.unchecked<2>();
  for (int iy = 0; iy < height; ++iy)
    for (int ix = 0; ix < width; ++ix)
      grid.set(ix, iy,
               c(iy, ix) > 0   ? maps::Cell::kOccupied
               : c(iy, ix) < 0 ? maps::Cell::kUnknown
                               : maps::Cell::kFree);
  return grid;
}

py::array_t<std::int8_t> gridArray(const maps::OccupancyGrid& grid) {
  py::array_t<std::int8_t> a({static_cast<py::ssize_t>(grid.height()), static_cast<py::ssize_t>(grid.width())});
  auto m = a.mutable_unchecked<2>();
  for (int iy = 0; iy < grid.height(); ++iy)
    for (int ix = 0; ix < grid.width(); ++ix) {
      const maps::Cell c = grid.at(ix, iy);
      m(iy, ix) = c == maps::Cell::kOccupied ? 100 : c == maps::Cell::kFree ? 0 : -1;
    }
  return a;
}

}  // namespace s2t::python
