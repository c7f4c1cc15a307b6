#include "planning/world.h"

#include <algorithm>
#include <cctype>
#include <fstream>

#include "maps/map_error.h"
#include "maps/occupancy_grid.h"
#include "maps/octomap_io.h"

namespace s2t::planning {
namespace {

geometry::Area boundsOf(const octomap::OcTree& tree) {
  double x0, y0, z0, x1, y1, z1;
  tree.getMetricMin(x0, y0, z0);
  tree.getMetricMax(x1, y1, z1);
  geometry::Area a;
  a.min = {x0, y0};
  a.max = {x1, y1};
  return a;
}

// A scenario file starts with '{'; OctoMap files with their "# Octomap" header.
bool looksLikeJson(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char c = 0;
  while (in.get(c))
    if (!std::isspace(static_cast<unsigned char>(c))) return c == '{';
  return false;
}

}  // namespace

std::shared_ptr<const World> World::fromOcTree(std::shared_ptr<const octomap::OcTree> tree,
                                               const maps::Footprint& robot, const std::optional<geometry::Area>& area,
                                               std::optional<maps::Scenario> scenario) {
  if (!tree || tree->size() == 0) throw maps::MapError("<OcTree>", "the map is empty");
  std::shared_ptr<World> w(new World);
  w->tree_ = tree;
  w->area_ = area ? *area : boundsOf(*tree);
  w->checker_ = std::make_unique<constraints::CollisionChecker>(tree, robot);
  if (!(w->area_.min.allFinite() && w->area_.max.allFinite() && w->area_.max.x() > w->area_.min.x() &&
        w->area_.max.y() > w->area_.min.y()))
    throw maps::MapError("<OcTree>", "area: must be finite with max greater than min");
  // The area's edge is a wall: the optimiser keeps the body inside, and clearance is the
  // distance to the nearest obstacle or the edge (never more than the area allows).
  auto field = std::make_shared<const maps::DistanceField>(
      maps::walledIn(maps::sliceOcTree(*tree, robot.groundClearance(), robot.height(), w->area_)));
  w->clearance_ = std::make_shared<const constraints::FootprintClearance>(field, robot);
  w->scenario_ = std::move(scenario);
  return w;
}

std::shared_ptr<const World> World::fromScenario(const maps::Scenario& scenario, maps::ObstacleSet which) {
  return fromOcTree(maps::buildOcTree(scenario, which), scenario.robot, scenario.area, scenario);
}

std::shared_ptr<const World> World::load(const std::string& path, const maps::Footprint& robot) {
  if (looksLikeJson(path)) return fromScenario(maps::loadScenario(path));
  return fromOcTree(maps::loadOcTree(path), robot);
}

std::shared_ptr<const World> World::freeSpace(const geometry::Pose2& center, double size,
                                              const maps::Footprint& robot) {
  maps::Scenario s;
  s.name = "free space";
  s.robot = robot;
  // Coarse voxels: there is nothing to resolve, and a fine empty tree costs time.
  s.resolution = 0.1;
  s.area.min = {center.x - size / 2, center.y - size / 2};
  s.area.max = {center.x + size / 2, center.y + size / 2};
  s.start = center;
  std::shared_ptr<World> w = std::const_pointer_cast<World>(fromScenario(s));
  w->free_space_ = true;
  return w;
}

bool World::bodyInside(const geometry::Pose2& pose) const {
  if (!geometry::isFinite(pose)) return false;
  for (const Eigen::Vector2d& c : robot().cornersAt(pose))
    if (!area_.contains(c)) return false;
  return true;
}

bool World::isFree(const geometry::Pose2& pose) const {
  return bodyInside(pose) && !checker_->inCollision(pose);
}

bool World::pathFree(const geometry::Path2& path, double step) const {
  for (const geometry::Pose2& p : geometry::densify(path, step, robot().boundingRadius()))
    if (!bodyInside(p)) return false;
  return checker_->checkPath(path, step).collision_free;
}

}  // namespace s2t::planning
