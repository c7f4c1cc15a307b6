#pragma once
// Private to dlm/text: raw text to the standardizer's first words.
//
// Contract: lexWords() reads at most options.max_chars bytes (cut at a space) and max_words
// words; folds case; maps the few meaningful non-ASCII characters ("°" -> deg, "½" -> 0.5,
// curly quotes, dashes) and drops the rest, and bytes that are not UTF-8; splits into words,
// keeping numbers whole ("2.5", "-3", "1/2", "1,000" -> "1000", the decimal comma "2,5" -> "2.5":
// one or two digits after a comma between digits) and splitting glued units
// ("5m" -> "5" "m", "5in" -> "5" "inch", "2nd" -> "2"); "..." is a pause, a ","; a sentence end becomes kBoundary and a
// ',' or ':' stays a word ","; contractions are expanded ("don't" -> "do not", "robot's" ->
// "robot"; a "'s" before a word of place or a number is "is": "grandma's at the table"). Steps numbered 1, 2, 3 ... in
// order from the start ("1) forward 3 m 2) turn right", "Step one, turn left. Step two, ..."; at least two) are
// sentences: each number and its mark becomes kBoundary, as a number it would be read as a distance. Typed step marks
// end a step as a full stop does ("->", "=>", "|", a line break, a "/" between spaces); a count of steps announced
// before a colon at the start ("three steps: ...") is dropped. The truncated / non_ascii / invalid_utf8 flags of `out`
// are set. Pure, thread-safe.

#include <string_view>

#include "dlm/text/src/words.h"
#include "dlm/text/standardizer.h"

namespace s2t::dlm::text::detail {

/// The words of `text` (see above); sets out.truncated, out.non_ascii, out.invalid_utf8.
Words lexWords(std::string_view text, const StandardizerOptions& options, StandardizedCommand& out);

}  // namespace s2t::dlm::text::detail
