#pragma once
// Private to dlm/text: the words of ways and sides as the direction grammar reads them, after
// mapping ("<num>" for a number, "forward|ahead|front", "back|behind", "left|right"), shared by
// the direction wording (direction_phrases.cpp) and the statements of place
// (place_statements.cpp). Pure, thread-safe.

#include <string>

#include "dlm/text/standardizer.h"

namespace s2t::dlm::text::detail {

/// 45 degrees in radians: the diagonal's bearing.
constexpr double kDiagonal = 0.78539816339744831;

/// The number token a number was read into.
inline bool isNumber(const std::string& w) {
  return w == Standardizer::kNumberToken;
}
/// A side of the listener.
inline bool isSide(const std::string& w) {
  return w == "left" || w == "right";
}
/// The way ahead.
inline bool isFront(const std::string& w) {
  return w == "forward" || w == "ahead" || w == "front";
}
/// The way behind.
inline bool isRear(const std::string& w) {
  return w == "back" || w == "behind";
}

/// A word of a vague amount or count ("a little", "a bit", "slightly", "a couple", "a few",
/// "further"): it says how far as a number does. ("small" said of how far is "a little" by then:
/// rewrites.h; one left is said of a thing, "the small box".)
inline bool isAmountWord(const std::string& w) {
  for (const char* a : {"little", "bit", "slightly", "tad", "couple", "few", "several", "further", "more"})
    if (w == a) return true;
  return false;
}

}  // namespace s2t::dlm::text::detail
