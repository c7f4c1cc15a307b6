#pragma once
// Python values <-> the project's geometry, checked at the border so that a bad
// argument is a TypeError or ValueError naming it, never a crash or a silent
// NaN deep in the planner.
//
// Conventions: a pose is (x, y, theta) in metres and radians; a path is an
// N x 3 float64 array of such poses; a set of samples is K x H x 3, each
// sample padded to the longest by holding its last pose (the robot stays where
// it stopped), with the true lengths beside it. Every array returned is a
// fresh copy owned by Python. Call with the GIL held.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <vector>

#include "geometry/pose.h"
#include "maps/occupancy_grid.h"

namespace s2t::python {

/// Any sequence of three finite numbers (tuple, list, array). TypeError when it
/// is not numbers, ValueError for another length or a NaN/infinite value.
geometry::Pose2 poseArg(pybind11::handle value, const char* name);
/// Two finite numbers, as poseArg.
Eigen::Vector2d pointArg(pybind11::handle value, const char* name);
/// An N x 3 array-like of finite numbers (N may be 0); errors as poseArg.
geometry::Path2 pathArg(pybind11::handle value, const char* name);
/// A finite number > 0; ValueError otherwise.
double positiveArg(double value, const char* name);

pybind11::tuple poseTuple(const geometry::Pose2& pose);
/// N x 3 float64.
pybind11::array_t<double> pathArray(const geometry::Path2& path);
/// K x H x 3 float64, H the longest sample; a sample shorter than H holds its
/// last pose (`rest` for an empty one).
pybind11::array_t<double> samplesArray(const std::vector<geometry::Path2>& samples, const geometry::Pose2& rest);
/// K int64: each sample's own length.
pybind11::array_t<std::int64_t> lengthsArray(const std::vector<geometry::Path2>& samples);

/// A 2-D array of cells, row iy along y and column ix along x (row 0 at the
/// origin, as ROS's nav_msgs/OccupancyGrid): bool (True occupied) or integers
/// (0 free, > 0 occupied, < 0 unknown). TypeError for another dtype, ValueError
/// for another number of dimensions or an empty array.
maps::OccupancyGrid gridArg(pybind11::handle array, double resolution, const Eigen::Vector2d& origin);
/// The grid as int8 in gridArg's layout: -1 unknown, 0 free, 100 occupied.
pybind11::array_t<std::int8_t> gridArray(const maps::OccupancyGrid& grid);

}  // namespace s2t::python
