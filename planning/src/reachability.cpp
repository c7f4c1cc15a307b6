#include "planning/reachability.h"

#include <algorithm>
#include <vector>

namespace s2t::planning {

bool provablyUnreachable(const World& world, const geometry::Pose2& start, const geometry::Pose2& goal) {
  const maps::DistanceField& field = world.clearance()->field();
  const maps::OccupancyGrid& grid = field.grid();
  const auto from = grid.cellOf({start.x, start.y}), to = grid.cellOf({goal.x, goal.y});
  if (!from || !to) return false;  // nothing to prove off the grid
  // The body holds a disc of its inscribed half-width around its centre.
  const double room = 0.5 * std::min(world.robot().length(), world.robot().width()) - 2.0 * grid.resolution();
  const int w = grid.width(), h = grid.height();
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(w) * h, 0);
  auto index = [w](int ix, int iy) { return static_cast<std::size_t>(iy) * w + ix; };
  auto passable = [&](int ix, int iy) { return field.cellDistance(ix, iy) > room || (ix == to->x() && iy == to->y()); };
  std::vector<Eigen::Vector2i> stack{*from};
  seen[index(from->x(), from->y())] = 1;
  while (!stack.empty()) {
    const Eigen::Vector2i c = stack.back();
    stack.pop_back();
    if (c == *to) return false;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = c.x() + dx, y = c.y() + dy;
        if (x < 0 || y < 0 || x >= w || y >= h || seen[index(x, y)] || !passable(x, y)) continue;
        seen[index(x, y)] = 1;
        stack.emplace_back(x, y);
      }
  }
  return true;
}

}  // namespace s2t::planning
