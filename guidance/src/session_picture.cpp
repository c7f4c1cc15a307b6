#include "guidance/session_picture.h"

#include <cmath>

namespace s2t::guidance {
namespace {

// Distinct hues so that neighbouring legs and their labels read apart.
const render::Color kLegColors[] = {
    {0.12, 0.47, 0.71}, {0.84, 0.15, 0.16}, {0.17, 0.63, 0.17}, {0.58, 0.40, 0.74},
    {1.00, 0.50, 0.05}, {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.09, 0.75, 0.81},
};

}  // namespace

render::MapPicture pictureOfSession(const maps::Scenario& layout, const std::vector<Leg>& legs,
                                    const std::string& title) {
  render::MapPicture pic = render::pictureOf(layout);
  pic.title = title;
  std::size_t n = 0, last = legs.size();
  bool replan_in_legend = false;  // one legend entry for every re-plan point
  for (std::size_t i = 0; i < legs.size(); ++i)
    if (!legs[i].executed.empty()) last = i;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const Leg& leg = legs[i];
    const render::Color color = kLegColors[n++ % (sizeof kLegColors / sizeof kLegColors[0])];
    std::string said = std::to_string(i + 1) + ". \"" + leg.command + "\"";
    if (leg.executed.empty()) said += " (" + planning::toString(leg.status) + ")";
    render::StyledPath p;
    // One legend entry for the legs, one for the last; colours only separate neighbours.
    p.label = leg.collision ? "collision" : i == last ? "last leg" : i == 0 ? "legs, each with its command" : "";
    p.style = i == last ? render::PathStyle::kBold : render::PathStyle::kNormal;
    p.color = color;
    p.poses = leg.executed.empty() ? geometry::Path2{leg.start} : leg.executed;
    // A turn in place is labelled where it happened; a move beside its middle, so that the words of
    // a turn and of the move after it do not overlap.
    const bool moved = geometry::pathLength(p.poses) > 0.3;
    if (!moved) p.annotation = said;
    // A robot does not drive its plan exactly: the plan (and each re-plan) faint beneath what it drove.
    if (!leg.replans.empty() || (!leg.planned.empty() && leg.planned != leg.executed)) {
      render::StyledPath plan{leg.planned, "planned (and re-planned) paths", render::PathStyle::kFaint, color, ""};
      pic.paths.push_back(plan);
      for (const Replan& r : leg.replans) {
        if (!r.path.empty())
          pic.paths.push_back({r.path, "planned (and re-planned) paths", render::PathStyle::kFaint, color, ""});
        const geometry::Pose2 ahead{r.at.x + 0.25 * std::cos(r.at.theta), r.at.y + 0.25 * std::sin(r.at.theta),
                                    r.at.theta};
        pic.paths.push_back({{r.at, ahead},
                             replan_in_legend ? "" : "re-plan points",
                             render::PathStyle::kNormal,
                             render::Color{0, 0, 0},
                             "re-plan: " + r.reason});
        replan_in_legend = true;
      }
    }
    pic.paths.push_back(p);
    if (moved) {
      render::StyledPath words;
      words.poses.assign(p.poses.begin() + std::ptrdiff_t(p.poses.size() / 2), p.poses.end());
      words.color = color;
      words.annotation = said;
      pic.paths.push_back(std::move(words));
    }
  }
  return pic;
}

}  // namespace s2t::guidance
