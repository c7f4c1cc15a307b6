#pragma once
// Private to dlm/text: what is said before or after a part's motion that says nothing of it
// ("travel 30 feet to the left, you cannot miss it", "rotate right 70 degrees, I need a nap",
// "mind the oil on the floor, back up 4.5 m", "look mummy, go 2.2 m"): a remark, dropped, since
// the model has only ever read a part that opens with a statement of place, a caution or its
// motion, and ends at its motion or at the tail of a place it was taught.
//
// Contract: dropEndRemarks(), on each segment, before its directions are given their one
// wording (direction_phrases.h). The part's motion opens at its first word of motion, way,
// number, unit or amount; a verb there that says nothing before the next verb (no way, number or
// amount between) is none ("try to be quiet, go 0.4 m left": "try" read "move"), a hold always
// is one. Before a verb that opens the motion every lead is dropped but a caution ("not",
// "never", "no": "do not move"), a statement's own verb ("i am parked behind you") and a noun
// after a determiner ("take a step forward"); before a way or a number only words that name a
// thing or a person ("object", "person") or a subject ("we", "they") with no statement or caution
// (no "is|am|are|be", "there", "not", "do", "i", "you") are, past a word the motion opens with
// ("to the", "on your", "in"); a word of motion before "is|are" is a subject's noun and keeps its
// lead ("the bus stop is 12 m in front of you"). After the motion: a question ("is that okay",
// "is that how it works") and a statement with its own "be" ("the fish are watching", "there is a
// good robot") are dropped; the tail of a place as training says it is kept ("behind you",
// "ahead of you", "to the left of you", "move to it", "come over here", "stay where you are",
// "hold your position"); so is a tail that opens with a preposition of place, or after a verb its
// object ("move to the door", "move the box", "follow me": unplaced_goals.h answers them), or the
// amount said with a noun ("ahead a small increment"); any other tail, or what follows a kept
// one, is dropped ("shift 0.2 m to the right my sister won't believe this").
// A tail never holds a number, so the slots are untouched. Pure, thread-safe.

#include <vector>

#include "dlm/text/src/words.h"

namespace s2t::dlm::text::detail {

void dropEndRemarks(std::vector<Words>& segments);

}  // namespace s2t::dlm::text::detail
