#include "dlm/text/src/place_statements.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>

#include "dlm/text/src/direction_phrases.h"
#include "dlm/text/src/lexicon.h"
#include "dlm/text/src/number_slots.h"
#include "dlm/text/src/way_words.h"

namespace s2t::dlm::text::detail {
namespace {

// "the person waiting for you is 2 m to your right", "your target is 6 m ahead": what a
// statement of place names is the goal wherever it is (COMMANDS.md: go to that place), and the
// words describing it say nothing of where. Its subject is said as the trained ones are, a
// determiner and a noun ("the person is ..."; "where I want you is ..." names a spot); a
// subject with a number or a direction in it keeps its words ("the door on the left").
void subjectOfAPlace(Words& s) {
  // "Toilet is at your left": the determiner people leave out.
  if (s.size() > 2 && isOneOf(s[1], {"is", "are"}) && !isMotionWord(s[0]) && !isNumber(s[0]) && !isUnitWord(s[0]) &&
      !isOneOf(s[0], {"i",     "you",  "we",  "he",    "she", "they", "there", "it", "that", "this", "here",
                      "where", "what", "who", "which", "a",   "an",   "the",   "my", "your", "our"}))
    s.insert(s.begin(), "the");
  // "our group is waiting ..." with its noun unknown (read "your is ..."): the goal, unnamed.
  if (s.size() > 2 && isOneOf(s[0], {"the", "my", "your", "our"}) && isOneOf(s[1], {"is", "are"}))
    s.insert(s.begin() + 1, "target");
  const auto is = std::find_if(s.begin(), s.end(), [](const std::string& w) { return w == "is" || w == "are"; });
  if (is == s.end() || is - s.begin() < 2) return;
  if (!isOneOf(s[0], {"the", "a", "an", "my", "your", "our", "this", "that", "where"})) return;
  // "the back door is 7 m ahead": a direction before the thing's own noun names the thing (read
  // as a motion, the robot went 6 m back); one after it ("the door on the left") says which.
  if (is - s.begin() >= 3 && isDirection(s[1]) && !isDirection(s[2]) && !isNumber(s[2]) && !isUnitWord(s[2]) &&
      s[2] != "of")
    s.erase(s.begin() + 1);
  const auto be = std::find_if(s.begin(), s.end(), [](const std::string& w) { return w == "is" || w == "are"; });
  for (auto w = s.begin() + 1; w != be; ++w)
    if (isNumber(*w) || isDirection(*w) || isUnitWord(*w)) return;
  const auto is_at = be;
  const std::string determiner = s[0] == "my" ? "my" : "the", noun = s[0] == "where" ? "spot" : s[1];
  s.erase(s.begin(), is_at);
  // "the chairs are on your right, 3 m": things are said as one thing is, as trained ("the
  // object are ..." went 0.75 m of 3).
  s.front() = "is";
  s.insert(s.begin(), {determiner, noun});
}

// "I'm parked behind you" (read "i am move behind you"), "our group is waiting 8 m behind you",
// "grandma's at the table, 2 m to your right" (read "... is at the object <num> m ..."): in a
// statement of place, a verb the mapper read between "am|is|are" and the place says how the
// goal stands there, and a thing it stands at, before the place said by a direction or a
// distance, only names it: neither says where.
void placeAfterBe(Words& s) {
  const auto be = std::find_if(s.begin(), s.end(), [](const std::string& w) {
    return isOneOf(w, {"am", "is", "are"});
  });
  if (be == s.end() || be == s.begin()) return;
  auto after = be + 1;
  while (after != s.end() && isOneOf(*after, {"move", "stay", "wait", "waiting", "hold", "keep", "come"}))
    after = s.erase(after);
  const bool named = after != s.end() && isOneOf(*after, {"at", "by", "near"}) && after + 2 < s.end() &&
                     isOneOf(*(after + 1), {"the", "a", "my", "your", "our"}) && !isMotionWord(*(after + 2));
  const bool placed_after =
      named && std::any_of(after + 3, s.end(), [](const std::string& w) { return isNumber(w) || isDirection(w); });
  if (placed_after) s.erase(after, after + 3);
  // "Toilet is at your left, 5 meter": a side of the listener is "on" it, as trained.
  for (std::size_t i = 0; i + 2 < s.size(); ++i)
    if (s[i] == "at" && s[i + 1] == "your" && isSide(s[i + 2])) s[i] = "on";
}

// "the station is 3 meters back", "the door is 3 m behind", "I'm 2 m back", "the cart is 4 m to
// the back": in a statement of place the rear is behind the listener, said as trained ("behind
// you"); read as a motion, "back" reversed the robot to the place facing away from it
// (COMMANDS.md: turn around and go). Said twice, it is said once.
void rearOfAPlace(Words& s) {
  const bool place = matchesAt(s, 0, {"i", "am"}) || matchesAt(s, 0, {"there", "is"}) ||
                     matchesAt(s, 0, {"it", "is"}) ||
                     (s.size() > 2 && isOneOf(s[0], {"the", "my"}) && isOneOf(s[2], {"is", "are"}));
  if (!place) return;
  for (std::size_t i = 2; i < s.size(); ++i) {
    const bool listener = i + 1 < s.size() && isOneOf(s[i + 1], {"you", "me"});
    if (s[i] == "behind" && !listener) {
      s.insert(s.begin() + static_cast<std::ptrdiff_t>(i + 1), "you");
    } else if (s[i] == "back" && !listener) {
      std::size_t first = i, last = i + 1;
      if (first >= 2 && s[first - 1] == "the" && s[first - 2] == "to") first -= 2;  // "to the back"
      if (first >= 3 && s[first - 1] == "move") --first;                            // "back from you", read "back away"
      if (matchesAt(s, last, {"from", "you"}) || matchesAt(s, last, {"of", "you"})) last += 2;
      if (last < s.size() && s[last] == "there") ++last;
      s.erase(s.begin() + static_cast<std::ptrdiff_t>(first), s.begin() + static_cast<std::ptrdiff_t>(last));
      // "I'm behind you, 2.5 m back": the rear said twice is said once.
      if (std::find(s.begin(), s.end(), "behind") != s.end()) {
        i = first - 1;
        continue;
      }
      s.insert(s.begin() + static_cast<std::ptrdiff_t>(first), {"behind", "you"});
      i = first + 1;
    }
  }
}

// The offsets of a place said by two, each a number (or a vague count of metres) and the way
// said after it before the next number, or else the last one before it ("two meters ahead and
// one to your left", "up ahead of you four metres, and one metre over to your left", "behind
// you on the left: 0.5 m back, 1.5 m to the left", "0.8 m ahead of you, 1.2 m to your left"):
// ahead (+) or behind (-), and to which side how far. Nothing when the words after "am|is|are"
// say another number or a way that disagrees.
struct TwoOffsets {
  double along = 0, aside = 0;
  std::string side;
};

// The metres of a vague count of metres at `i` ("a couple of m", COMMANDS.md's count) and the
// word after it.
std::optional<std::pair<double, std::size_t>> vagueMetresAt(const Words& s, std::size_t i) {
  const auto vague = vagueCountAt(s, i);
  if (!vague || i + vague->words >= s.size() || s[i + vague->words] != "m") return std::nullopt;
  return std::make_pair(static_cast<double>(vague->count), i + vague->words + 1);
}

// A way of a clause of place: "straight" before "ahead" only says it is straight ahead.
bool isWayOfAPlace(const Words& s, std::size_t i) {
  return isDirection(s[i]) && s[i] != "away" && !(s[i] == "straight" && i + 1 < s.size() && isFront(s[i + 1]));
}

struct Offset {
  std::size_t first = 0, end = 0;  ///< its words
  double value = 0;
};

std::optional<TwoOffsets> twoOffsetsAfter(const Words& s, std::size_t from, const std::vector<NumericSlot>& slots) {
  std::vector<Offset> said;
  std::size_t k = 0;
  for (std::size_t i = from; i < s.size();) {
    if (isNumber(s[i])) {
      if (k >= slots.size()) return std::nullopt;
      const NumericSlot& slot = slots[k++];
      if (!(slot.kind == QuantityKind::kDistance || slot.kind == QuantityKind::kCount)) return std::nullopt;
      said.push_back({i, i + 1, slot.value});
      ++i;
    } else if (const auto vague = vagueMetresAt(s, i)) {
      said.push_back({i, vague->second, vague->first});
      i = vague->second;
    } else {
      ++i;
    }
  }
  if (said.size() != 2 || k != slots.size()) return std::nullopt;
  // The way said after each number; else the last one before it of the axis the other's is not
  // ("behind you on the left: 0.5 m, 1.5 m to the left": behind). A number said "by" a way or
  // "away" from it is that way's, said before it ("in front of you by 0.8 m", "on your right,
  // 0.3 m away").
  const auto saidOfTheWayBefore = [&](const Offset& o) {
    return (o.first > 0 && s[o.first - 1] == "by") || matchesAt(s, o.end, {"m", "away"}) ||
           matchesAt(s, o.end, {"away"});
  };
  std::optional<std::size_t> ways[2];
  for (std::size_t q = 0; q < 2; ++q)
    for (std::size_t i = said[q].end;
         i < (q == 0 ? said[1].first : s.size()) && !ways[q] && !saidOfTheWayBefore(said[q]); ++i)
      if (isWayOfAPlace(s, i)) ways[q] = i;
  const auto sideways = [&](std::size_t i) { return isSide(s[i]); };
  for (std::size_t q = 0; q < 2; ++q) {
    const std::optional<std::size_t>& other = ways[1 - q];
    for (std::size_t i = said[q].first; !ways[q] && i-- > (q == 0 ? from : said[0].end);)
      if (isWayOfAPlace(s, i) && (!other || sideways(i) != sideways(*other))) ways[q] = i;
  }
  TwoOffsets o;
  for (std::size_t q = 0; q < 2; ++q) {
    const std::optional<std::size_t>& way = ways[q];
    if (!way || !(said[q].value > 0)) return std::nullopt;
    const std::string& w = s[*way];
    if ((isFront(w) || isRear(w)) && o.along == 0)
      o.along = isFront(w) ? said[q].value : -said[q].value;
    else if (isSide(w) && o.side.empty())
      o.aside = said[q].value, o.side = w;
    else
      return std::nullopt;
  }
  if (o.along == 0 || o.side.empty()) return std::nullopt;
  // Every other way said agrees ("behind you on the left: 0.5 m back").
  for (std::size_t i = from; i < s.size(); ++i) {
    if (!isWayOfAPlace(s, i)) continue;
    const bool agrees = isSide(s[i]) ? s[i] == o.side : isFront(s[i]) ? o.along > 0 : isRear(s[i]) && o.along < 0;
    if (!agrees) return std::nullopt;
  }
  return o;
}

// "my desk is two meters ahead and one to your left", "the bench is 3 m ahead and 2 m to your
// right", "the tractor is two metres behind you and one metre to your right": a place said by
// two offsets is where the translation at its bearing ends, facing the way travelled
// (COMMANDS.md's implicit goal). Training says no goal by two offsets (the model went to a point
// between them, a metre short), so it is said in trained words: the turn to face it and the
// drive there ("turn right <num> deg then move forward <num> m": the same final pose, within 5
// cm where the angled translation "move <num> m at <num> deg" ended up to 0.55 m off), a
// sequence the caller splits at "then"; at 45 degrees the diagonal. True when it said the
// sequence.
bool twoOffsetsOfAPlace(Words& s, std::vector<NumericSlot>& slots) {
  const auto be = std::find_if(s.begin(), s.end(), [](const std::string& w) {
    return isOneOf(w, {"am", "is", "are"});
  });
  // Each offset a number or a vague count of metres ("a couple of meters to your right"); the
  // slots written take the first one's place.
  if (be == s.end() || slots.empty() || slots.size() > 2 ||
      std::any_of(s.begin(), be, [](const std::string& w) { return isDirection(w) || isNumber(w); }))
    return false;
  const auto o = twoOffsetsAfter(s, static_cast<std::size_t>(be - s.begin()) + 1, slots);
  if (!o) return false;
  NumericSlot distance = slots[0], angle = slots[0];
  distance.kind = QuantityKind::kDistance;
  distance.value = distance.spoken = std::hypot(o->along, o->aside);
  distance.spoken_unit = "m";
  angle.kind = QuantityKind::kAngle;
  angle.value = std::atan2(o->aside, o->along);
  angle.spoken = angle.value * 45.0 / kDiagonal;
  angle.spoken_unit = "deg";
  if (std::abs(angle.value - kDiagonal) < 1e-6) return sayAngledTranslation(s, slots, distance, angle, o->side);
  sayTurnAndDrive(s, slots, distance, angle, o->side);
  return true;
}

// "I'm behind you and to your left, 4 m", "my cart is behind you on the right, six metres": a
// place behind and to one side is the diagonal back to that side (COMMANDS.md: go to the place
// and face the way travelled, which is that diagonal's pose). Training says goals ahead, to a
// side, behind and ahead to a side only, and read as one the model went some 25 degrees wide;
// said as the diagonal it is the motion it knows.
void rearDiagonalOfAPlace(Words& s, const std::vector<NumericSlot>& slots) {
  // A statement: its "am|is|are" with no direction or number before it ("go left 2 m, I am
  // behind you" is a motion and a remark).
  const auto be = std::find_if(s.begin(), s.end(), [](const std::string& w) {
    return isOneOf(w, {"am", "is", "are"});
  });
  // Shouted without a subject, "BEHIND YOU ON THE RIGHT! TWO METRES!" says the place alone.
  const bool subjectless = be == s.end() && s.front() == "behind";
  if (!subjectless &&
      (be == s.end() || std::any_of(s.begin(), be, [](const std::string& w) { return isDirection(w) || isNumber(w); })))
    return;
  if (slots.size() != 1 || slots[0].kind != QuantityKind::kDistance) return;
  if (std::find(s.begin(), s.end(), "behind") == s.end() || std::any_of(s.begin(), s.end(), isFront)) return;
  std::optional<std::string> side;
  for (const auto& w : s) {
    if (!isSide(w)) continue;
    if (side && *side != w) return;
    side = w;
  }
  if (!side) return;
  s = {"move", "diagonally", "back", *side, Standardizer::kNumberToken, "m"};
}

}  // namespace

bool readPlaceStatement(Words& s, std::vector<NumericSlot>& slots) {
  subjectOfAPlace(s);
  placeAfterBe(s);
  rearOfAPlace(s);
  if (twoOffsetsOfAPlace(s, slots)) return true;
  rearDiagonalOfAPlace(s, slots);
  return false;
}

}  // namespace s2t::dlm::text::detail
