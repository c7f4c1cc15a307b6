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

}  // namespace s2t::dlm::text::detail
