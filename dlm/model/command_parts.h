#pragma once
// A standardized command cut into the parts the model samples one at a time, and the length
// scale of each part's poses.
//
// Contract
// - splitParts(): one StandardizedCommand per segment of `command` (a sequence's parts, in
//   order; a single motion gives one), each holding only its own canonical text and numeric
//   slots, status kOk. Words say what they say about their own part ("turn left", "go forward
//   two meters"), so each part is encoded and sampled on its own words, and a sequence of any
//   length is as easy as its hardest part.
// - partScale(): metres per unit of the network's position features for one part: the larger of
//   `floor` and the part's first spoken distance (metres). A part's final position is then near
//   unit length whatever its size (a 12 m walk has the shape of a 3 m one), so accuracy in metres
//   does not depend on a fixed scale that long commands overflow. Turns, stops and vague amounts
//   ("a few meters": no number) get `floor`. With `bare_metres`, a part with no distance but a
//   number said without a unit (at most the largest distance a command may ask), and no word of
//   turning, takes that number as metres
//   (COMMANDS.md: "a distance with no unit is metres"; "forward 7" is 7 m, not a count).
//   The same rule serves training and sampling (ModelConfig::bare_metres). Since 2026-12-24 the
//   standardizer gives a translation's bare number its unit itself ("forward <num> m"), so the
//   rule only reaches what the standardizer leaves a count ("take 7 steps forward").
// Pure functions of their arguments; thread-safe.

#include <vector>

#include "dlm/text/standardizer.h"

namespace s2t::dlm::model {

/// The parts of a standardized command (see the contract). Empty for a command with no segment.
std::vector<text::StandardizedCommand> splitParts(const text::StandardizedCommand& command);

/// Metres per position unit for one part: max(floor, first distance slot in metres), or, with
/// `bare_metres`, of its first unitless number where it has no distance and does not turn.
double partScale(const text::StandardizedCommand& part, double floor, bool bare_metres = false);

}  // namespace s2t::dlm::model
