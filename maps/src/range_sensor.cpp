#include "maps/range_sensor.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace s2t::maps {
namespace {

octomap::point3d toPoint(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

Eigen::Vector3d toVector(const octomap::point3d& p) {
  return {p.x(), p.y(), p.z()};
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("maps::range sensor: " + what);
}

}  // namespace

RangeScan scanOcTree(const octomap::OcTree& world, const geometry::Pose2& pose, const Footprint& robot,
                     const RangeSensorOptions& options) {
  require(std::isfinite(options.range) && options.range > 0, "the range must be positive and finite");
  require(std::isfinite(options.field_of_view) && options.field_of_view > 0 &&
              options.field_of_view <= 2 * geometry::kPi + 1e-12,
          "the field of view must lie in (0, 2 pi]");
  require(options.rays >= 1, "there must be at least one ray");
  require(std::isfinite(options.height), "the height must be finite");
  require(geometry::isFinite(pose), "the pose must be finite");
  const double height = options.height >= 0 ? options.height : 0.5 * (robot.groundClearance() + robot.height());

  RangeScan scan;
  scan.origin = {pose.x, pose.y, height};
  const octomap::point3d origin = toPoint(scan.origin);
  // All round, the first and last ray would coincide; over a narrower field both edges are seen.
  const bool all_round = options.field_of_view >= 2 * geometry::kPi - 1e-9;
  const double step = options.rays == 1 ? 0.0
                      : all_round       ? options.field_of_view / options.rays
                                        : options.field_of_view / (options.rays - 1);
  const double first = options.rays == 1 ? pose.theta : pose.theta - options.field_of_view / 2;
  // getRayIntersection adds delta along the ray (its documentation says the opposite): positive
  // moves the entry point into the voxel, so the point names the voxel the ray hit.
  const double inside = 0.05 * world.getResolution();
  scan.ends.reserve(options.rays);
  scan.hit.reserve(options.rays);
  for (int i = 0; i < options.rays; ++i) {
    const double a = first + i * step;
    const Eigen::Vector3d direction(std::cos(a), std::sin(a), 0.0);
    octomap::point3d voxel;
    const bool hit = world.castRay(origin, toPoint(direction), voxel, /*ignoreUnknownCells=*/true, options.range);
    Eigen::Vector3d end = scan.origin + options.range * direction;
    if (hit) {
      end = toVector(voxel);  // the voxel's centre, unless the entry point names the same voxel
      octomap::point3d entry;
      octomap::OcTreeKey hit_key, entry_key;
      if (world.getRayIntersection(origin, toPoint(direction), voxel, entry, inside) &&
          world.coordToKeyChecked(voxel, hit_key) && world.coordToKeyChecked(entry, entry_key) && hit_key == entry_key)
        end = toVector(entry);
    }
    scan.ends.push_back(end);
    scan.hit.push_back(hit);
  }
  return scan;
}

std::size_t integrateScan(octomap::OcTree& map, const RangeScan& scan, double range, double surface_depth) {
  require(std::isfinite(range) && range > 0, "the range must be positive and finite");
  require(std::isfinite(surface_depth) && surface_depth >= 0, "the surface depth must be finite and not negative");
  require(scan.ends.size() == scan.hit.size(), "a scan needs one hit flag per end");
  require(scan.origin.allFinite(), "the scan's origin must be finite");
  const octomap::point3d origin = toPoint(scan.origin);
  // Two clouds, so each gets the maxrange meaning it needs: hits insert their whole ray and an
  // occupied end (maxrange < 0); misses are placed past the range, so computeUpdate cuts them
  // at `range` and marks no end.
  octomap::Pointcloud hits, misses;
  for (std::size_t i = 0; i < scan.ends.size(); ++i) {
    const Eigen::Vector3d& e = scan.ends[i];
    require(e.allFinite(), "ray " + std::to_string(i) + " has a non-finite end");
    if (scan.hit[i]) {
      hits.push_back(toPoint(e));
    } else {
      const Eigen::Vector3d d = e - scan.origin;
      if (d.norm() == 0) continue;  // no direction: the ray saw nothing and crossed nothing
      misses.push_back(toPoint(scan.origin + d.normalized() * (range + 2 * map.getResolution())));
    }
  }
  octomap::KeySet free_cells, occupied_cells, free_of_misses, unused;
  map.computeUpdate(hits, origin, free_cells, occupied_cells, -1.0);
  map.computeUpdate(misses, origin, free_of_misses, unused, range);
  free_cells.insert(free_of_misses.begin(), free_of_misses.end());
  // Behind each hit, along its ray: the depth a seen surface is assumed to have.
  const double step = 0.5 * map.getResolution();
  for (std::size_t i = 0; i < scan.ends.size() && surface_depth > 0; ++i) {
    if (!scan.hit[i]) continue;
    const Eigen::Vector3d d = (scan.ends[i] - scan.origin).normalized();
    for (double t = step; t <= surface_depth + 1e-9; t += step) {
      octomap::OcTreeKey k;
      if (map.coordToKeyChecked(toPoint(scan.ends[i] + t * d), k)) occupied_cells.insert(k);
    }
  }
  // As insertPointCloud: a voxel one ray ends in and another crosses is occupied.
  for (const octomap::OcTreeKey& k : occupied_cells) free_cells.erase(k);

  for (const octomap::OcTreeKey& k : free_cells) {
    const octomap::OcTreeNode* node = map.search(k);
    if (node && map.isNodeOccupied(node)) continue;  // the world is static: what was seen stays
    map.updateNode(k, false, /*lazy_eval=*/true);
  }
  std::size_t newly_occupied = 0;
  const float certain = map.getClampingThresMaxLog();
  for (const octomap::OcTreeKey& k : occupied_cells) {
    const octomap::OcTreeNode* node = map.search(k);
    if (!node || !map.isNodeOccupied(node)) ++newly_occupied;
    map.setNodeValue(k, certain, /*lazy_eval=*/true);
  }
  map.updateInnerOccupancy();
  return newly_occupied;
}

}  // namespace s2t::maps
