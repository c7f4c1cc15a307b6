#pragma once
// Private to dlm/text: numbers and units of mapped words to "<num> unit" and numeric slots.
//
// Contract: extractNumbers() replaces every quantity read by dlm/text/spoken_numbers.h
// ("two and a half meters", "half a meter", "30 deg", "3 times") by kNumberToken followed by
// the kind's canonical unit word ("m", "deg", none for a count) and appends one slot per number,
// in order, value converted to metres or radians ("two meters and a half" and "a quarter of a
// meter" tails included). A length said in two units, the larger first and the second less than
// one of it, is one slot of their sum ("five feet six inches", "2 m and 50 cm", and a bare second
// number ending its clause: "one metre twenty", "five foot six"). A unit word without a number
// becomes its symbol ("meters" -> "m").
// A hedge right before a number ("about", "approximately", "roughly") is dropped: the number is
// the target. The slots' segment is left 0 (the segment step sets it). Pure, thread-safe.

#include <vector>

#include "dlm/text/src/words.h"
#include "dlm/text/standardizer.h"

namespace s2t::dlm::text::detail {

Words extractNumbers(const Words& words, std::vector<NumericSlot>& slots);

/// True when `word` is a unit spelling or symbol ("m", "feet", "deg").
bool isUnitWord(const std::string& word);

}  // namespace s2t::dlm::text::detail
