#include "maps/footprint.h"

#include <cmath>
#include <stdexcept>

namespace s2t::maps {

namespace {
bool positive(double v) {
  return std::isfinite(v) && v > 0.0;
}
}  // namespace

Footprint::Footprint() : Footprint(0.70, 0.31) {}

Footprint::Footprint(double length, double width, double height, int circles, double ground_clearance)
    : length_(length), width_(width), height_(height), ground_clearance_(ground_clearance) {
  if (!positive(length) || !positive(width) || !positive(height))
    throw std::invalid_argument("footprint: length, width and height must be positive and finite");
  if (!(std::isfinite(ground_clearance) && ground_clearance >= 0.0 && ground_clearance < height))
    throw std::invalid_argument("footprint: ground clearance must lie in [0, height)");
  if (circles < 1) throw std::invalid_argument("footprint: at least one circle is needed");
  // Equal slices along the length; each circle circumscribes its slice, so the
  // union contains the box and the overshoot is smallest for square slices.
  const double slice = length / circles;
  const double radius = std::hypot(slice / 2.0, width / 2.0);
  for (int i = 0; i < circles; ++i)
    circles_.push_back({Eigen::Vector2d(-length / 2.0 + slice * (i + 0.5), 0.0), radius});
}

double Footprint::boundingRadius() const {
  return std::hypot(length_ / 2.0, width_ / 2.0);
}

std::vector<Eigen::Vector2d> Footprint::circleCentersAt(const geometry::Pose2& pose) const {
  std::vector<Eigen::Vector2d> out;
  out.reserve(circles_.size());
  for (const FootprintCircle& c : circles_) {
    const geometry::Pose2 w = compose(pose, geometry::Pose2{c.center.x(), c.center.y(), 0.0});
    out.emplace_back(w.x, w.y);
  }
  return out;
}

std::vector<Eigen::Vector2d> Footprint::cornersAt(const geometry::Pose2& pose) const {
  const double hx = length_ / 2.0, hy = width_ / 2.0;
  std::vector<Eigen::Vector2d> out;
  const double local[4][2] = {{hx, -hy}, {hx, hy}, {-hx, hy}, {-hx, -hy}};
  for (const auto& corner : local) {
    const geometry::Pose2 w = compose(pose, geometry::Pose2{corner[0], corner[1], 0.0});
    out.emplace_back(w.x, w.y);
  }
  return out;
}

}  // namespace s2t::maps
