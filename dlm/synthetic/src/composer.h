#pragma once
// The composer: training leaders' utterances built from parts instead of whole templates.
//
// Contract: compose() says `directive` (1 to 3 steps) as one English utterance assembled from
// independent choices: word order of each step (verb-direction-distance, distance-first,
// direction-last, verbless), the direction's wording ("to the left", "towards your left", "on
// your left", "in front", "straight ahead", "backwards", ...), implicit goals naming the leader,
// a friend or a thing ("the charger is 2 m ahead of you", "come to me, I'm 5 feet to your
// right"), the unit (m, metres, cm, feet, inches, yards; degrees for turns) and the number's
// form (digits or words), how the steps are joined ("and", "then", "followed by", "first ...
// then ... and finally ..."), politeness and hesitations. Why parts: a template list grows
// linearly while these choices multiply, and the model should not learn the templates.
// - Meaning is exact under ../shared/COMMANDS.md: a distance is said only in a unit in which it
//   is exact; vague magnitudes use the words whose value COMMANDS.md fixes; a small move to
//   the side (0.5 m left/right) is said as half a metre, since "a bit to the left" means a
//   slight turn there.
// - Only training words: nothing held out (heldOutWords()) or blind (blindWords()), and none
//   of the test or blind templates; the composer has its own word lists for that reason.
// - Units in: metres, radians. Covers distances 0.1 to 12 m, turns up to 180 degrees,
//   diagonals at +-45 / +-135 degrees, front diagonals at any whole angle said in degrees ("2 m at
//   30 degrees to the left"), and goals at bearings 0, +-45, +-90, 180 degrees; anything else
//   (or a distance exact in no unit) gives std::nullopt and the caller uses its templates.
// - Deterministic: the same (directive, style, seed) gives the same bytes (core::SplitMix64).
//   Pure function, thread-safe.

#include <cstdint>
#include <optional>
#include <string>

#include "dlm/synthetic/directive.h"
#include "dlm/synthetic/leader.h"

namespace s2t::dlm::synthetic::detail {

std::optional<std::string> compose(const Directive& directive, const LeaderStyle& style, std::uint64_t seed);

}  // namespace s2t::dlm::synthetic::detail
