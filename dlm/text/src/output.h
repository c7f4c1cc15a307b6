#pragma once
// Private to dlm/text: the standardizer's answer from its final segments.
//
// Contract: finish() writes out.segments and out.text (segments joined with " then "), sets
// each slot's segment, the status (kOk when a motion word, a unit or a distance/angle slot
// remains; kEmpty when nothing was said; kNotAMotion otherwise; kUnplacedGoal for a motion one
// of whose parts names a place it does not place, unplaced_goals.h) and the message, with the
// warnings (truncation, bad or non-ASCII bytes, unknown words dropped). `out.slots` must hold one
// slot per kNumberToken of `segments`. Pure, thread-safe.

#include <vector>

#include "dlm/text/src/words.h"
#include "dlm/text/standardizer.h"

namespace s2t::dlm::text::detail {

void finish(const std::vector<Words>& segments, const StandardizerOptions& options, StandardizedCommand& out);

}  // namespace s2t::dlm::text::detail
