#pragma once
// Private to dlm/text: what is said before or after a part's motion that says nothing of it
// ("travel 30 feet to the left, you cannot miss it", "rotate right 70 degrees, I need a nap",
// "mind the oil on the floor, back up 4.5 m", "look mummy, go 2.2 m"): a remark, dropped, since
// the model has only ever read a part that opens with a statement of place, a caution or its
// motion, and ends at its motion or at the tail of a place it was taught.
//
// Contract: dropEndRemarks(), on each final segment (canonical words). Before its first word of
// motion, way, number, unit or amount: words that name a thing or a person ("object", "person",
// as the mapper reads nouns) or a subject ("we", "they") but make no statement or caution (no
// "is|am|are|be", "there", "not", "do") are dropped ("mind the object on the object move back
// <num> m" -> "move back <num> m"), past a word the motion opens with ("to the", "on your", "in").
// After the last word of motion, way,
// number, unit or amount is read: the tail of a place as training says it is kept ("behind you",
// "ahead of you", "move to it", "come over here", "stay where you are", "hold your position");
// so is a tail that opens with a preposition of place or a determiner, or after a verb with its
// object ("move to the door", "move the box", "follow me": a place or thing the words name, which
// unplaced_goals.h answers); any other tail, or what follows a kept one, is dropped.
// A tail never holds a number, so the slots are untouched. Pure, thread-safe.

#include <vector>

#include "dlm/text/src/words.h"

namespace s2t::dlm::text::detail {

void dropEndRemarks(std::vector<Words>& segments);

}  // namespace s2t::dlm::text::detail
