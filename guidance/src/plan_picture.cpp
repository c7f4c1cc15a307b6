#include "guidance/plan_picture.h"

#include "maps/occupancy_grid.h"

namespace s2t::guidance {

render::MapPicture pictureOfPlan(const planning::PlanResult& r, const planning::World* world,
                                 const std::string& map_name) {
  const bool has_map = world != nullptr && !world->isFreeSpace();
  render::MapPicture pic;
  if (has_map && world->scenario()) {
    pic = render::pictureOf(*world->scenario());
  } else if (has_map) {
    pic.robot = world->robot();
    pic.occupancy = maps::sliceOcTree(*world->tree(), pic.robot.groundClearance(), pic.robot.height(), world->area());
    pic.area = world->area();
  }
  const bool named = has_map && !map_name.empty();
  pic.title = "\"" + r.command + "\": " + planning::toString(r.status) + (named ? " on " + map_name : "");
  pic.start = r.start;
  pic.targets.clear();
  if (!r.prior.empty()) pic.targets.push_back({r.goal.x, r.goal.y});
  for (const auto& s : r.samples) pic.paths.push_back({s, "DLM samples", render::PathStyle::kFaint, {}, ""});
  if (!r.prior.empty()) pic.paths.push_back({r.prior, "DLM prior (consensus)", render::PathStyle::kNormal, {}, ""});
  if (!r.path.empty()) pic.paths.push_back({r.path, "planned path", render::PathStyle::kBold, {}, ""});
  if (!has_map) pic.area = render::areaAround(pic.paths);
  return pic;
}

}  // namespace s2t::guidance
