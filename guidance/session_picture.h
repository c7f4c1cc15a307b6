#pragma once
// A picture of one guided session: the layout's map (obstacles, start,
// targets) and every executed leg, each labelled with the words that were
// said for it (a move beside its middle, a turn in place where it turned), in
// alternating colours; the final leg bold
// (the robot's body drawn where it ended). Where the robot drove as a robot,
// each leg's plan and re-plans are drawn faint beneath what it drove, and each
// re-plan point is marked (a short black stroke along the heading, labelled
// with the reason).
//
// Frames and units: world frame, metres. Pure function; the caller writes the
// picture with render::writePng().

#include <string>
#include <vector>

#include "guidance/session.h"
#include "maps/scenario.h"
#include "render/map_picture.h"

namespace s2t::guidance {

/// The picture of `legs` driven on `layout`, titled `title`.
render::MapPicture pictureOfSession(const maps::Scenario& layout, const std::vector<Leg>& legs,
                                    const std::string& title);

}  // namespace s2t::guidance
