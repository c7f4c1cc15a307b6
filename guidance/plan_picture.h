#pragma once
// A picture of one plan on its world, the one `dlm-plan --png` and Python's
// `s2t.render_png` write: the world (a scenario's obstacles, or the occupancy
// slice of a loaded OctoMap), the DLM's samples faint, its consensus prior, the
// planned path bold, start and goal, titled with the command and the status.
// It lives here, not in render/, because render/ may not know a PlanResult.
//
// Frames and units: world frame, metres. Pure function; the caller writes the
// picture with render::writePng(). Throws maps::MapError when a loaded map
// cannot be sliced.

#include <string>

#include "planning/planner.h"
#include "render/map_picture.h"

namespace s2t::guidance {

/// The picture of `plan` on `world` (nullptr or free space: the area around
/// the paths), with " on `map_name`" in the title when a map was given.
render::MapPicture pictureOfPlan(const planning::PlanResult& plan, const planning::World* world,
                                 const std::string& map_name);

}  // namespace s2t::guidance
