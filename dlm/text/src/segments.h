#pragma once
// Private to dlm/text: a command's words split into the parts of a sequence.
//
// Contract: toSegments() splits on sequence markers ("then", "and then", "after that", "followed
// by", a sentence end...), on "and", "," or "next" before a motion verb, on "," before a direction
// with its own number when the part already has both ("forward 1, left 1"), on "," or "and" before
// a way ahead or back after a turn that has its side ("turn left, forward 1 m"), before a verb of
// motion right after a complete part with no mark at all, as a speech recogniser writes it ("go
// forward two meters turn left"; not after an article, "toward the turn", nor a verb that ends
// its clause, nor after a way said without how far a second verb of going or a turn with no side
// of its own: "go straight proceed 1.5 m", "wheel left turn 45 degrees"), and around a
// clause of time ("after you ...", "once you've ...", "before you ..."), which it puts in the
// order it says and strips of its lead words ("once you're done backing up"; dropping one that
// only says when: "when you're ready"; one that only points at the place ends there, comma or not:
// "when you get there turn left"), and after a comma before another subject (", you're in the
// way"), and before "you" and a verb ("..., and you move forward 5 m"); with no mark, after a
// going with its distance and no way before a going with its own distance ("advance five feet go
// right five yards"; not before an angle: the mapper's "bearing"), and after a turn with its side
// before a distance and its way ("rotate anticlockwise five meters forward"). A statement said
// with no mark that says nothing of where ("we are rocking", "it is loud in here", "the deck is
// slippery") is dropped where it stands, up to the next verb of motion or the sentence's end, or
// to a way after a noun phrase of its own ("we are near the entrance forward 3 m"), when the
// command says where elsewhere; a keeping of a thing ("keep it quiet") is a remark, run on or not.
// A part said in a sentence of its own that is only an amount completes the part before it
// ("Go left? Like, four meters."), past a part that only names a thing and past a pointing at the
// place stated just before ("BEHIND YOU! THE LADDER! FIVE METRES!", "I'm on your left! Come to me!
// Three metres!"); of a turn only an angle or a bare number ("TURN LEFT! ONE THIRTY-FIVE!"). A
// part said apart that is only ways and sides its neighbour says too is that part said again and
// dropped ("BACK A BIT! BACK!", "Look left! Turn left!", "DIAGONAL! BACK-LEFT! 2 M!": the fuller
// kept). A turn to face a thing with no side or number of its own, beside a statement (no number)
// that the thing is on one side, is the turn to that side ("the bales are on your left, turn to
// face them" -> "turn left"). A segment the direction wording says as a sequence (a place behind
// and to a side: "turn right <num> deg then move forward <num> m") becomes its parts. A part said
// apart (after a comma or a sentence end) whose only motion is a verb of going with nothing of
// where or how far ("go go go", "go on") is dropped when another part moves. A clause said apart that says nothing of
// where, how far or how much and gives no order is a remark, dropped beside a part that says where ("forward 7 m,
// everyone is waiting at the next painting", "go left 10 m, across the lane", "keep facing me"); a clause a marker of
// order or time opens is never one. A part that says what not to do ("don't hit the wall", "careful not to
// ...", "never ...") is a caution, dropped beside a part that moves ("don't move" alone is kept). A part that is only a
// small amount ("a bit", "just a little further") is the small move "move a little [further]", except after a turn
// without "further" (more of that turn) and after a part that said a small amount already (the same amount, dropped).
// It drops a leading "first", a "you" before the verb ("you turn left"), stray "and"s and the commas; reads a part that
// opens with the amount noun "bit" before a way as a going ("nip forward", WordNet's "nip" a bit); joins a part that
// only points at a place ("go to it", "come here": no direction, number or unit, a pointing word, only verbs of going)
// to the part before it (after it, when it comes first); drops a part without motion meaning when another part has one
// ("be so kind and ..."), with its slots; rewrites each part's direction phrases to one wording (direction_phrases.h).
// `slots` are the command's, one per kNumberToken, in order; they are kept in step with the words. Pure, thread-safe.

#include <vector>

#include "dlm/text/src/words.h"
#include "dlm/text/standardizer.h"

namespace s2t::dlm::text::detail {

std::vector<Words> toSegments(const Words& words, std::vector<NumericSlot>& slots);

/// A motion word or a unit word other than a bare count's number.
bool hasMotionMeaning(const Words& segment);

}  // namespace s2t::dlm::text::detail
