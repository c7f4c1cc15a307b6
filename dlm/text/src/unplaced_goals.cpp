#include "dlm/text/src/unplaced_goals.h"

#include <algorithm>
#include <cstddef>
#include <string>

#include "dlm/text/src/lexicon.h"
#include "dlm/text/src/number_slots.h"
#include "dlm/text/src/way_words.h"
#include "dlm/text/standardizer.h"

namespace s2t::dlm::text::detail {
namespace {

bool isGoing(const std::string& w) {
  return w == "move" || w == "come";
}

// Anything that says where, or how far: a way, a length or angle, a vague amount ("a bit").
// "toward" is in the direction list because "move toward me, 2 m" is trained; said alone it
// points at the place, as "to" does.
bool saysWhere(const std::string& w) {
  return (isDirection(w) && w != "toward") || w == Standardizer::kNumberToken || isUnitWord(w) || isAmountWord(w) ||
         isOneOf(w, {"half", "quarter"});
}

// "to the kitchen" (read "to the object"), "toward my desk": a place after "to", past its
// determiner; "to turn" is a purpose, not a place.
bool placeAfter(const Words& s, std::size_t to) {
  std::size_t i = to + 1;
  while (i < s.size() && isOneOf(s[i], {"the", "a", "an", "my", "your", "our", "this", "that"})) ++i;
  return i < s.size() && !isMotionVerb(s[i]);
}

}  // namespace

bool namesAnUnplacedGoal(const Words& s) {
  if (std::none_of(s.begin(), s.end(), isGoing) || std::any_of(s.begin(), s.end(), saysWhere)) return false;
  if (std::find(s.begin(), s.end(), "not") != s.end()) return false;  // "do not move, stay there": a hold
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == "here" || s[i] == "there") return true;
    if (s[i] == "me" && i > 0 && isGoing(s[i - 1])) return true;
    if ((s[i] == "to" || s[i] == "toward") && placeAfter(s, i)) return true;
  }
  return false;
}

}  // namespace s2t::dlm::text::detail
