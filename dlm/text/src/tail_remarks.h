#pragma once
// Private to dlm/text: what is said after a part's motion that says nothing of it ("travel 30
// feet to the left, you cannot miss it", "rotate right 70 degrees, I need a nap", "scoot back
// seven meters, where were we"): a remark, dropped, since the model has only ever read a part
// that ends at its motion or at the tail of a place it was taught.
//
// Contract: on each final segment (canonical words), the tail after its last word of motion, way,
// number, unit or amount is read: the tail of a place as training says it is kept ("behind you",
// "ahead of you", "move to it", "come over here", "stay where you are", "hold your position");
// so is a tail that opens with a preposition of place or a determiner, or after a verb with its
// object ("move to the door", "move the box", "follow me": a place or thing the words name, which
// unplaced_goals.h answers); any other tail, or what follows a kept one, is dropped.
// A tail never holds a number, so the slots are untouched. Pure, thread-safe.

#include <vector>

#include "dlm/text/src/words.h"

namespace s2t::dlm::text::detail {

void dropTailRemarks(std::vector<Words>& segments);

}  // namespace s2t::dlm::text::detail
