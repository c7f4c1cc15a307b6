#pragma once
// Private to dlm/text: a statement of where the goal is ("the door is 2 m to your left", "I'm
// behind you and to your left, 4 m"), said in the words the model was trained on; one step of
// the direction wording (direction_phrases.h), on one segment.
//
// Contract: readPlaceStatement() rewrites the segment in place, `slots` its slots in order, one
// per "<num>". Its subject is said as trained, a determiner and a noun ("the person waiting for
// you is ..." -> "the person is ...", "your target is" -> "the target is", "toilet is" -> "the
// object is", things said as one thing: "are" -> "is"); a verb or a thing the goal stands at
// between "am|is|are" and the place only names it; the rear is "behind you"; a place behind and to
// one side with one distance is the rear diagonal's motion; a place by two offsets ahead and to a
// side is the angled translation to it (two new slots), behind and to a side the turn to face it
// and the drive there, "turn <side> <num> deg then move forward <num> m" (the caller splits at
// "then"). Returns true when it said such a sequence (nothing more of the wording applies).
// Pure, thread-safe.

#include <vector>

#include "dlm/text/src/words.h"
#include "dlm/text/standardizer.h"

namespace s2t::dlm::text::detail {

bool readPlaceStatement(Words& segment, std::vector<NumericSlot>& slots);

}  // namespace s2t::dlm::text::detail
