#pragma once
// Private to dlm/text: a goal the words name but do not place ("go to the kitchen", "come here",
// "follow me"): the robot has a map of obstacles, not of names, so it cannot find the kitchen,
// and COMMANDS.md's "no distance: 1 m" is a rule for a way said without a length ("go left"),
// not for a place said without a way. The standardizer answers such a command kUnplacedGoal
// (the planner asks where) rather than a motion nobody asked for.
//
// Contract: on one final segment (canonical words, "<num>" for a number). True when a going
// ("move", "come") names where it goes ("to|toward the <noun>", "here", "there", "me") and the
// segment says nothing of where that is: no direction, no number or unit, no vague amount.
// "move to the door <num> m ahead", "move to the left", "move" stay motions. Pure, thread-safe.

#include "dlm/text/src/words.h"

namespace s2t::dlm::text::detail {

bool namesAnUnplacedGoal(const Words& segment);

}  // namespace s2t::dlm::text::detail
