#pragma once
// Private to dlm/text: rewriting the word sequence with the lexicon's phrase tables.
//
// Contract: applyRewrites() replaces, left to right, the longest `from` matching at each
// position by its `to` (non-overlapping; the first of equally long ones wins); cleanUp() is the
// standardizer's pass before and after word mapping: corrections read (corrections.h), filler
// removed, then idioms rewritten.
// collapseRepeats() says a word said twice in a row once, never numbers. Pure, thread-safe.

#include <vector>

#include "dlm/text/src/lexicon.h"
#include "dlm/text/src/words.h"

namespace s2t::dlm::text::detail {

Words applyRewrites(const Words& words, const std::vector<Rewrite>& rewrites);

/// "do a 180", "pull a one eighty" (a verb, "a", the number 180 with no unit after it): the
/// idiom of a half turn, rewritten "turn around"; so is a verb of turning before "one eighty"
/// ("spin one-eighty"). "make a 180 degree turn" is left as it is.
Words readHalfTurns(const Words& words);

/// "reverse 7 m so the group can gather here", "go left 2 m because the door opens": a clause of
/// reason or purpose right after a direction, a number or a unit is said apart, as after a comma
/// (segments.h drops it as a remark when it says nothing of where).
Words readReasons(const Words& words);

/// "First you turn left, after go front two meter": "after" at the start of a clause, right
/// before a verb in its bare form (no "you", not "going"), is "then", as a learner says it; "after
/// you go" and "after going" stay clauses of time.
Words readAfterAsThen(const Words& words);

/// "Right then, go forward ten metres" (it went 10 m to the right): "right then" and a comma
/// opening a sentence is a word of starting, no side ("turn right then, go" keeps it).
Words readOpeningRight(const Words& words);

/// A fraction of a whole turn said after a verb of turning, with or without its side between
/// ("rotate a quarter to the right", "turn left a quarter", "rotate to the right by a quarter",
/// "spin halfway round", "turn a half of a circle"): a quarter is the 90 degrees of COMMANDS.md's
/// turn ("rotate 90 degrees to the right"), an eighth 45 degrees, a half is "turn around",
/// whatever its side. "a quarter turn" is a phrase of the lexicon; a fraction of a length ("turn
/// left, then a quarter of a meter") is left as it is.
Words readTurnFractions(const Words& words);

/// Words that mean "directly", dropped: "right" before "behind" or "in front", and between a
/// form of "be" and a word of place ("I'm right behind you", "the door is right there"; "turn
/// right here" keeps it); "straight" before any direction but forward ("straight back",
/// "straight to the left"; the training texts say "straight" of forward only, and keep it).
Words dropIntensifiers(const Words& words);

/// "inch" as a verb ("inch forward", "inch back please"): a direction right after it and no
/// number or article before it (so "one inch forward", "an inch back" stay lengths); read
/// "move a little", the small move it means.
Words readInchAsVerb(const Words& words);

/// "about ate meters", "turn for degrees": a word a recogniser writes for the sound of a number
/// ("ate", "won", "to", "too", "for", "fore", "free") right before a unit of length or angle, with no
/// number before it, is that number ("from five to ten metres" keeps its "to").
Words readNumberSounds(const Words& words);

/// "seventy five decrees": a word of five letters or more one edit from a unit's formal spelling,
/// right after a number, is that unit (a recogniser's near miss, and a word WordNet knows, which
/// spelling correction leaves alone).
Words readMisheardUnits(const Words& words);

/// "finally, do five metres", "cover nought point six metres", "do ninety degrees left": a verb
/// of doing or covering with a length after it is the going, with an angle the turn.
Words readDoneDistances(const Words& words);

/// "turn a round", "anti clock wise", "side ways", "be hind": a way a recogniser wrote as two or
/// three words, said whole (never "a way": "find a way" is no "away"; never when the last word
/// is a way of its own, "back left"). Two words that sound as a way said together are that way
/// ("for word", "back words": homophones.h), when neither is a way of its own and the first is
/// no hesitation ("uh head" is the verb, not "ahead").
Words joinSplitWays(const Words& words);

/// "you can rotate right 75 degrees", "you must go back", "you should give me a 30 degree turn"
/// ("give me" is dropped before): "you" and a modal verb right before a verb of motion, of doing
/// or giving, or the turn said as a noun, is a request's framing, as "can you" is.
Words readModalRequests(const Words& words);

/// "small" said of how far, not of a thing ("you go forward, only small", "turn small to the
/// left", "reverse a small increment" with its noun dropped: at the end, or before a direction,
/// "to", "and" or a comma): the small amount "a little". "a small step" is a phrase of the lexicon.
Words readSmallAsAmount(const Words& words);

/// "a few feet", "a couple of inches": COMMANDS.md's vague counts (a few = 3, a couple = 2) of a
/// unit other than metres are that number of the unit. With metres they keep the trained
/// wording ("a few meters"), which the model reads as 3 m.
Words readVagueCounts(const Words& words);

/// applyRewrites() with the filler table, then with the phrase table, then the readings above.
Words cleanUp(const Words& words);

/// "go go forward", "proceed onward" (-> "move forward forward"): one of each repeat. Digits
/// and number words are kept ("1 1" and "one one" are two numbers).
Words collapseRepeats(const Words& words);

}  // namespace s2t::dlm::text::detail
