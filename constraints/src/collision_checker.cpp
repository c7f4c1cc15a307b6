#include "constraints/collision_checker.h"

#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <stdexcept>

namespace s2t::constraints {

CollisionChecker::CollisionChecker(std::shared_ptr<const octomap::OcTree> tree, maps::Footprint footprint)
    : tree_(std::move(tree)), footprint_(std::move(footprint)) {
  if (!tree_ || tree_->size() == 0) throw std::invalid_argument("collision checker: the map is empty");
  auto geometry = std::make_shared<fcl::OcTree<double>>(tree_);
  world_ = std::make_unique<fcl::CollisionObject<double>>(geometry, fcl::Transform3d::Identity());
  world_->computeAABB();
}

CollisionChecker::~CollisionChecker() = default;

bool CollisionChecker::inCollision(const geometry::Pose2& pose) const {
  if (!geometry::isFinite(pose)) return true;
  const double z_low = footprint_.groundClearance(), z_high = footprint_.height();
  auto box = std::make_shared<fcl::Box<double>>(footprint_.length(), footprint_.width(), z_high - z_low);
  fcl::Transform3d placement = fcl::Transform3d::Identity();
  placement.translation() = fcl::Vector3d(pose.x, pose.y, (z_low + z_high) / 2.0);
  placement.linear() = Eigen::AngleAxisd(pose.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  fcl::CollisionObject<double> body(box, placement);
  body.computeAABB();
  fcl::CollisionRequest<double> request;  // first contact is enough
  fcl::CollisionResult<double> result;
  fcl::collide(&body, world_.get(), request, result);
  return result.isCollision();
}

PathCheck CollisionChecker::checkPath(const geometry::Path2& path, double max_step) const {
  PathCheck out;
  if (path.empty()) return out;
  if (inCollision(path.front())) {
    out.collision_free = false;
    out.first_collision = path.front();
    out.poses_checked = 1;
    return out;
  }
  ++out.poses_checked;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const geometry::Path2 segment = geometry::densify({path[i - 1], path[i]}, max_step, footprint_.boundingRadius());
    for (std::size_t k = 1; k < segment.size(); ++k) {
      ++out.poses_checked;
      if (inCollision(segment[k])) {
        out.collision_free = false;
        out.segment = i - 1;
        out.first_collision = segment[k];
        return out;
      }
    }
  }
  return out;
}

}  // namespace s2t::constraints
