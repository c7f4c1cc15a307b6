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
  const bool way = isOneOf(last, {"behind", "front", "ahead", "m", "left", "right"});  // "to the left of you"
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

// A tail that names a place or a thing: a preposition of place, or after a verb its object
// ("move the small box", "follow me": unplaced_goals.h reads them). After a way or a number
// a thing named with no preposition is no place of the motion ("shift 0.2 m to the right, my
// sister won't believe this").
bool namesAPlaceOrThing(const std::string& w, const std::string& last) {
  if (isOneOf(w, {"to", "toward", "at", "into", "by", "next", "near", "on", "in", "over", "from", "beside"}))
    return true;
  if (!isMotionVerb(last)) return false;
  return isOneOf(w, {"the", "a", "an", "my", "your", "this", "these", "those", "me", "us", "it", "them", "him", "her"});
}

// The words before the first word of motion at `first`, when they are a remark: how many.
// Before a verb that opens the motion ("i hope i am doing this properly, move back 3 m", "my
// brother was telling me all about these robots, anyway, go straight 11 m") every lead is one
// but a caution ("do not move"); before a way or a number the lead may be the subject of a
// statement of place ("i am <num> m behind you"), and is a remark only when it names things or
// people with no statement.
std::size_t leadRemark(const Words& s, std::size_t first) {
  // A word of motion before "is|are" is the subject's noun: the lead is the subject's ("the bus
  // stop is twelve meters in front of you").
  if (first + 1 < s.size() && isOneOf(s[first + 1], {"is", "are"})) return 0;
  // A verb after "am|is|are" is the statement's own ("i am parked behind you"); after a
  // determiner the word is a noun of the motion ("take a step forward").
  const bool verb = isMotionVerb(s[first]) &&
                    !(first > 0 && isOneOf(s[first - 1], {"am", "is", "are", "was", "were", "be", "a", "an", "the"}));
  if (verb) {
    bool caution = false;  // "do not", "not to", "never", "no" ("isnt this clever" is no caution)
    for (std::size_t i = 0; i < first; ++i)
      caution =
          caution || matchesAt(s, i, {"do", "not"}) || matchesAt(s, i, {"not", "to"}) || isOneOf(s[i], {"never", "no"});
    return caution ? 0 : first;
  }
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

// A verb a statement's subject says ("be", "have" or a modal): "my late husband would have loved
// you".
bool isAStatementsVerb(const std::string& w) {
  return isBe(w) || isOneOf(w, {"has", "have", "had", "will", "would", "can", "could", "should", "might", "must"});
}

// "the fish are watching", "there is a good robot", "my late husband would have loved you": a
// tail that says a verb of its own subject is a statement, not the motion's place ("to the door
// that is open" keeps its "to").
bool isAStatement(const Words& s, std::size_t from) {
  if (from >= s.size() ||
      (s[from] != "there" && !isOneOf(s[from], {"the", "a", "an", "my", "your", "this", "these", "those"})))
    return false;
  return std::any_of(s.begin() + static_cast<std::ptrdiff_t>(from), s.end(), isAStatementsVerb);
}

// "turn right is that how it works", "go back 2 m, is that okay", "can we play later": a question asked after the
// motion (a form of "be" or "do" before its subject), cut where it opens; how many words stay.
std::size_t beforeAQuestion(const Words& s) {
  bool motion = false;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    if (motion && isOneOf(s[i], {"is", "are", "was", "does", "did"}) &&
        isOneOf(s[i + 1], {"that", "this", "it", "there", "everything"}))
      return i;
    // "turn a little bit left can we play hide and seek later": a question of the speaker's own.
    if (motion && isOneOf(s[i], {"can", "could", "shall", "will"}) && isOneOf(s[i + 1], {"we", "i"})) return i;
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
  // "advance ahead a small increment": the amount said with a noun of its own.
  if (matchesAt(s, keep, {"a", "small"}) || matchesAt(s, keep, {"a", "tiny"})) return;
  s.resize(keep);
}

}  // namespace

// "try to be quiet for the puppies, go 0.4 m to the left" ("try" read "move"), "guten tag
// robot, turn round" ("tag" read "move"): a verb that opens the part and says nothing before the
// next verb (no way, number or amount between) is no motion of its own; a hold always is one
// ("freeze, you got this").
std::size_t firstWordOfMotion(const Words& s) {
  std::size_t first = 0;
  while (first < s.size() && !isOfTheMotion(s[first])) ++first;
  while (first < s.size() && isMotionVerb(s[first]) && !isOneOf(s[first], {"stop", "stay", "wait", "hold"})) {
    std::size_t next = first + 1;
    while (next < s.size() && !isOfTheMotion(s[next])) ++next;
    if (next == s.size() || !isMotionVerb(s[next])) break;
    first = next;
  }
  return first;
}

void dropEndRemarks(std::vector<Words>& segments) {
  for (Words& s : segments) {
    dropTailRemark(s);
    const auto first = s.begin() + static_cast<std::ptrdiff_t>(firstWordOfMotion(s));
    if (first != s.end()) s.erase(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(leadRemark(s, first - s.begin())));
  }
}

}  // namespace s2t::dlm::text::detail
