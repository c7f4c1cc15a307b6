#pragma once
// Private to dlm/text: a correction said in the same breath, read as what the person finally
// meant, on the words as lexed (before filler is removed and words are mapped).
//
// Contract: readCorrections() below. Pure, thread-safe.

#include "dlm/text/src/words.h"

namespace s2t::dlm::text::detail {

/// A correction said in the same breath is what the person finally meant: after a mark ("no",
/// "sorry", "i mean", "no wait", "make it", "or rather"; ", actually", ", rather"), a direction
/// replaces the last one of its kind (a side for a side, ahead or back for ahead or back) in the
/// part before ("go left, no, right, two metres" -> "go right, two metres"), a number the last
/// number, with its unit when it says one ("go forward 3 m, no wait, 4 m", "turn left 30
/// degrees, sorry, 60"), and a verb or a direction with a number of its own says the part again
/// ("turn around, then go forward, sorry, go right" -> "turn around, then go right"); a sentence
/// that opens with a mark and a verb says the sentence before it again ("go left 2 m. Actually
/// no, go forward 2 m"), one that opens with a mark and a way says that way of it ("go back 2 m.
/// No, forward."). A way may come with its preposition ("or rather to the right"); "wait" is a
/// pause before another mark ("wait, make that three"). A way said with "not" beside another of
/// its kind is not meant ("not left, right", "not left but right", "go right, not left", "to
/// your right not your left"); after a mark "the other way" is the other side ("go left 2 m, no,
/// the other way"); "hang on", "forget that", "never mind", "nope", "let me rephrase" are marks.
/// A number may be a vague count or "half a" of its unit ("back up a few metres, correction: four
/// metres", "no, half a metre"), after a hedge ("no, only 120 degrees"); a part of only a number
/// goes with the verb and way before it ("drive over to the left, five meters, no, sorry, go
/// ahead just a little" -> "go ahead just a little"); a way with an amount of its own, or "back
/// up", says the part again ("go right 2.5 m, oops, I meant back up a little"); a word a number
/// follows is a verb ("actually, swivel 45 degrees"), after "you" too; a word a recogniser writes
/// for a side ("write", homophones.h) is the side it corrects. A mark with nothing before it, or
/// before anything else, is left to the filler.
Words readCorrections(const Words& words);

}  // namespace s2t::dlm::text::detail
