#pragma once
// Private to dlm/text: how fast and for how long, said of a motion ("go forward at 2 m per second
// for 3 seconds", "drive forward for 5 seconds"). A speed or a duration is no distance: read as
// one, "for 3 seconds" went 3 m and "at 2 m per second" 2 m. The goal is what the words say of
// where the robot ends; COMMANDS.md gives the driver's speed, not the goal's.
//
// Contract: readSpeedsAndDurations(), on the words as lexed (before mapping, which drops
// "seconds" as unknown). A speed (a number, a unit of distance or angle, "per|a|every" and
// "second|sec") and a duration (a number and "second(s)|sec(s)|minute(s)") in the same clause are
// the distance or angle they make, said as "<speed x time> <unit>" in place of the speed, the
// duration and its "for" dropped ("go forward at 2 m per second for 3 seconds" -> "go forward 6
// m"). A speed alone is dropped with its "at", a duration alone with its "for" (no distance
// said: COMMANDS.md's 1 m). Pure, thread-safe.

#include "dlm/text/src/words.h"

namespace s2t::dlm::text::detail {

Words readSpeedsAndDurations(const Words& words);

}  // namespace s2t::dlm::text::detail
