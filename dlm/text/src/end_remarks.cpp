#include "dlm/text/src/end_remarks.h"

#include <algorithm>
#include <cstddef>
#include <string>

#include "dlm/text/src/lexicon.h"
#include "dlm/text/src/number_slots.h"
#include "dlm/text/src/way_words.h"
#include "dlm/text/standardizer.h"

namespace s2t::dlm::text::detail {
namespace {

// A word a part's motion is said with ("angle": "at a <num> deg angle", read before the
// wordings are canonical). "toward" is not one: it opens the place it points at.
bool isOfTheMotion(const std::string& w) {
  return (isMotionWord(w) && w != "toward") || w == Standardizer::kNumberToken || isUnitWord(w) || isAmountWord(w) ||
         w == "angle";
}

// The tails of a place that training says after `last` (its last word of motion), longest first.
std::size_t trainedTailAt(const Words& s, std::size_t i, const std::string& last) {
  const bool way = isOneOf(last, {"behind", "front", "ahead", "m"});
  const bool verb = isMotionVerb(last);
  for (const Words& tail :
       {Words{"over", "to", "me"}, Words{"where", "you", "are"}, Words{"your", "position"}, Words{"over", "there"},
        Words{"over", "here"}, Words{"to", "it"}, Words{"to", "me"}, Words{"there"}, Words{"here"}})
    if (verb && matchesAt(s, i, tail)) return tail.size();
  if (matchesAt(s, i, {"here"}) || matchesAt(s, i, {"there"})) return 1;  // "turn right here"
  if (way && matchesAt(s, i, {"of", "you"})) return 2;
  if (last == "behind" && matchesAt(s, i, {"you"})) return 1;
  return 0;
}

// A tail that names a place or a thing: a preposition of place, a determiner, or after a verb
// its object ("move the small box", "follow me": unplaced_goals.h reads them).
bool namesAPlaceOrThing(const std::string& w, const std::string& last) {
  return isOneOf(w, {"to",   "toward", "at",  "into", "by", "next", "near", "on",   "in",    "over",
                     "from", "beside", "the", "a",    "an", "my",   "your", "this", "these", "those"}) ||
         (isMotionVerb(last) && isOneOf(w, {"me", "us", "it", "them", "him", "her"}));
}

// The words before the first word of motion at `first`, when they are a remark: how many.
std::size_t leadRemark(const Words& s, std::size_t first) {
  bool names = false;
  for (std::size_t i = 0; i < first; ++i) {
    if (isOneOf(s[i], {"is", "am", "are", "be", "there", "not", "do", "i", "you"})) return 0;
    names = names || isOneOf(s[i], {"object", "person", "we", "they"});
  }
  if (!names) return 0;
  // The words the motion's own words open with stay: "to the left", "on your right", "a little".
  const auto preposition = [&](std::size_t k) { return isOneOf(s[k], {"to", "on", "in", "at"}); };
  if (first >= 2 && isOneOf(s[first - 1], {"the", "your"}) && preposition(first - 2)) return first - 2;
  if (first >= 1 && (preposition(first - 1) || (s[first - 1] == "a" && !isMotionVerb(s[first])))) return first - 1;
  return first;
}

bool isBe(const std::string& w) {
  return isOneOf(w, {"is", "am", "are", "was", "were"});
}

// "the fish are watching", "there is a good robot": a tail that says a form of "be" of its own
// subject is a statement, not the motion's place ("to the door that is open" keeps its "to").
bool isAStatement(const Words& s, std::size_t from) {
  if (from >= s.size() ||
      (s[from] != "there" && !isOneOf(s[from], {"the", "a", "an", "my", "your", "this", "these", "those"})))
    return false;
  return std::any_of(s.begin() + static_cast<std::ptrdiff_t>(from), s.end(), isBe);
}

// "turn right is that how it works", "go back 2 m, is that okay": a question asked after the
// motion (a form of "be" or "do" before its subject), cut where it opens; how many words stay.
std::size_t beforeAQuestion(const Words& s) {
  bool motion = false;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    if (motion && isOneOf(s[i], {"is", "are", "was", "does", "did"}) &&
        isOneOf(s[i + 1], {"that", "this", "it", "there", "everything"}))
      return i;
    motion = motion || isOfTheMotion(s[i]);
  }
  return s.size();
}

void dropTailRemark(Words& s) {
  s.resize(beforeAQuestion(s));
  std::size_t last = s.size();
  for (std::size_t i = s.size(); i-- > 0;)
    if (isOfTheMotion(s[i])) {
      last = i;
      break;
    }
  if (last == s.size()) return;
  std::size_t keep = last + 1;
  if (isAStatement(s, keep)) {
    s.resize(keep);
    return;
  }
  keep += trainedTailAt(s, keep, s[last]);
  if (keep == last + 1 && keep < s.size() && namesAPlaceOrThing(s[keep], s[last])) return;
  s.resize(keep);
}

}  // namespace

void dropEndRemarks(std::vector<Words>& segments) {
  for (Words& s : segments) {
    dropTailRemark(s);
    const auto first = std::find_if(s.begin(), s.end(), isOfTheMotion);
    if (first != s.end()) s.erase(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(leadRemark(s, first - s.begin())));
  }
}

}  // namespace s2t::dlm::text::detail
