#pragma once
// Private to dlm/text: rewriting the word sequence with the lexicon's phrase tables.
//
// Contract: applyRewrites() replaces, left to right, the longest `from` matching at each
// position by its `to` (non-overlapping; the first of equally long ones wins); cleanUp() is the
// standardizer's pass before and after word mapping: filler removed, then idioms rewritten.
// collapseRepeats() says a word said twice in a row once, never numbers. Pure, thread-safe.

#include <vector>

#include "dlm/text/src/lexicon.h"
#include "dlm/text/src/words.h"

namespace s2t::dlm::text::detail {

Words applyRewrites(const Words& words, const std::vector<Rewrite>& rewrites);

/// applyRewrites() with the filler table, then with the phrase table.
Words cleanUp(const Words& words);

/// "go go forward", "proceed onward" (-> "move forward forward"): one of each repeat. Digits
/// and number words are kept ("1 1" and "one one" are two numbers).
Words collapseRepeats(const Words& words);

}  // namespace s2t::dlm::text::detail
