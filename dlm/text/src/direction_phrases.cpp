#include "dlm/text/src/direction_phrases.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>

#include "dlm/text/src/lexicon.h"
#include "dlm/text/src/number_slots.h"
#include "dlm/text/src/place_statements.h"
#include "dlm/text/src/way_words.h"
#include "dlm/text/src/words.h"

namespace s2t::dlm::text::detail {
namespace {

bool isGlue(const std::string& w) {
  return w == "and" || w == "to" || w == "the" || w == "your" || w == "diagonally";
}
bool isHold(const std::string& w) {
  return w == "stop" || w == "stay" || w == "wait" || w == "hold";
}

bool hasNumber(const Words& s) {
  return std::any_of(s.begin(), s.end(), isNumber);
}

/// Index of the slot of the "<num>" at `i`.
std::size_t slotIndex(const Words& s, std::size_t i) {
  return static_cast<std::size_t>(
      std::count(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(i), std::string(Standardizer::kNumberToken)));
}

/// Erases s[first, last) and the slots of the numbers in it.
void eraseRange(Words& s, std::vector<NumericSlot>& slots, std::size_t first, std::size_t last) {
  for (std::size_t i = last; i-- > first;) {
    if (isNumber(s[i])) slots.erase(slots.begin() + static_cast<std::ptrdiff_t>(slotIndex(s, i)));
    s.erase(s.begin() + static_cast<std::ptrdiff_t>(i));
  }
}

void dropOverBeforeTo(Words& s) {
  for (std::size_t i = 0; i + 2 < s.size(); ++i) {
    if (s[i] == "over" && s[i + 1] == "to" && (s[i + 2] == "the" || s[i + 2] == "your")) {
      s.erase(s.begin() + static_cast<std::ptrdiff_t>(i));
    }
  }
}

// "turn right 60", "rotate clockwise 90": a turn's number without a unit is degrees.
void degreesOfABareTurn(Words& s, std::vector<NumericSlot>& slots) {
  for (std::size_t i = s.size(); i-- > 0;) {
    if (!isNumber(s[i]) || (i + 1 < s.size() && s[i + 1] == "deg")) continue;
    NumericSlot& slot = slots[slotIndex(s, i)];
    if (slot.kind != QuantityKind::kCount || !(slot.value > 0 && slot.value <= 360)) continue;
    slot.kind = QuantityKind::kAngle;
    slot.spoken_unit = "deg";
    slot.value = slot.spoken * kDiagonal / 45.0;
    s.insert(s.begin() + static_cast<std::ptrdiff_t>(i + 1), "deg");
  }
}

// A number whose next word is a noun counts that noun ("two steps", "3 times"), not a distance:
// a bare magnitude ends its clause or is followed by a direction or by glue.
bool endsBare(const Words& s, std::size_t i) {
  if (i + 1 >= s.size()) return true;
  const std::string& next = s[i + 1];
  return isNumber(next) || isDirection(next) || isGlue(next) || isOneOf(next, {"at", "then", "for", "away"});
}

// "go right 9", "backward 7": a distance with no unit is metres (COMMANDS.md), said as the
// trained wording says it, "move right <num> m". A translation has one distance, so a bare
// number after it or after "at" is the angle said ("1.2 m 25 right", "2 m at forty five to the
// front left"). Only for a segment that does not turn: there a bare number is degrees
// (degreesOfABareTurn).
void unitsOfBareNumbers(Words& s, std::vector<NumericSlot>& slots) {
  bool has_distance =
      std::any_of(slots.begin(), slots.end(), [](const NumericSlot& n) { return n.kind == QuantityKind::kDistance; });
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!isNumber(s[i]) || !endsBare(s, i)) continue;
    NumericSlot& slot = slots[slotIndex(s, i)];
    if (slot.kind != QuantityKind::kCount || !(slot.value > 0)) continue;
    const bool angle = (has_distance || (i > 0 && s[i - 1] == "at")) && slot.value <= 180;
    slot.kind = angle ? QuantityKind::kAngle : QuantityKind::kDistance;
    slot.spoken_unit = angle ? "deg" : "m";
    slot.value = angle ? slot.spoken * kDiagonal / 45.0 : slot.spoken;
    s.insert(s.begin() + static_cast<std::ptrdiff_t>(i + 1), angle ? "deg" : "m");
    has_distance = has_distance || !angle;
  }
}

// A turn segment: "to the left" is the side, "by" only introduces the angle, and "in place" ("on
// the spot") says what every turn of COMMANDS.md is.
void canonicalizeTurn(Words& s) {
  for (std::size_t i = 1; i + 1 < s.size() && s.size() > 3; ++i) {  // a bare "turn in place" keeps it
    if (s[i] == "in" && s[i + 1] == "place")
      s.erase(s.begin() + static_cast<std::ptrdiff_t>(i), s.begin() + static_cast<std::ptrdiff_t>(i + 2));
    if (i + 2 < s.size() && s[i] == "on" && s[i + 1] == "the" && s[i + 2] == "spot")
      s.erase(s.begin() + static_cast<std::ptrdiff_t>(i), s.begin() + static_cast<std::ptrdiff_t>(i + 3));
  }
  for (std::size_t i = 1; i + 2 < s.size(); ++i) {
    if (s[i] == "to" && (s[i + 1] == "the" || s[i + 1] == "your") && isSide(s[i + 2])) {
      s.erase(s.begin() + static_cast<std::ptrdiff_t>(i), s.begin() + static_cast<std::ptrdiff_t>(i + 2));
    }
  }
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {  // "to left", "left side": the side said plainly
    if (s[i] == "to" && isSide(s[i + 1])) s.erase(s.begin() + static_cast<std::ptrdiff_t>(i));
    if (isSide(s[i]) && s[i + 1] == "side") s.erase(s.begin() + static_cast<std::ptrdiff_t>(i + 1));
  }
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {  // "by 30 deg", "of seventy five degree"
    if ((s[i] == "by" || s[i] == "of") && isNumber(s[i + 1])) s.erase(s.begin() + static_cast<std::ptrdiff_t>(i));
  }
  // With no angle said, a turn is a quarter turn to its side (COMMANDS.md), and clockwise is
  // the right: "turn clockwise" is "turn right". With an angle the spin words stay as trained.
  if (hasNumber(s)) return;
  // A half turn ends facing back whichever way it goes: "turn around to the left" is "turn around".
  if (s.size() > 2 && s[1] == "around") {
    s.erase(
        std::remove_if(s.begin() + 2, s.end(),
                       [](const std::string& w) { return isSide(w) || w == "clockwise" || w == "counterclockwise"; }),
        s.end());
  }
  for (auto& w : s) {
    if (w == "clockwise") w = "right";
    if (w == "counterclockwise") w = "left";
  }
}

// "take a left", "make a right turn", "hang a left" (mapped to "move a left"): a turn, when
// the segment has no number (with one, "move a left 2 m" is something else).
bool canonicalizeTurnNoun(Words& s) {
  if (hasNumber(s) || s.size() < 3) return false;
  if (!isOneOf(s[0], {"move", "take", "make", "do", "turn"}) || s[1] != "a" || !isSide(s[2])) return false;
  const std::string side = s[2];
  const bool trailing_turn = s.size() > 3 && s[3] == "turn";
  s.erase(s.begin(), s.begin() + (trailing_turn ? 4 : 3));
  s.insert(s.begin(), {"turn", side});
  return true;
}

// "make a turn to the left", "make turn to left", "then a left turn", "followed by a u-turn"
// (read "a turn around"): a turn said as a noun, with or without a verb of doing, is the turn
// ("a left turn" turned 18 deg, "make a turn to the left" 16).
// "make a 90 deg turn to the left", "do a 170 deg turn left" (it turned 154): so is one whose
// angle is said before the noun, "turn <num> deg <side>".
void turnOfATurnNoun(Words& s) {
  std::size_t i = isOneOf(s[0], {"make", "take", "do"}) ? 1 : 0;
  if (i < s.size() && s[i] == "a") ++i;
  if (i == 0 || i + 1 >= s.size()) return;
  if (i + 2 < s.size() && isNumber(s[i]) && s[i + 1] == "deg" && s[i + 2] == "turn") {
    std::size_t k = i + 3;  // the side, past "to the|your"
    if (k < s.size() && s[k] == "to") ++k;
    if (k < s.size() && isOneOf(s[k], {"the", "your"})) ++k;
    if (k >= s.size() || !isSide(s[k])) return;
    Words said = {"turn", s[k], s[i], "deg"};
    said.insert(said.end(), s.begin() + static_cast<std::ptrdiff_t>(k + 1), s.end());
    s = std::move(said);
    return;
  }
  if (s[i] == "turn") {
    s.erase(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(i));
  } else if (i + 1 < s.size() && isSide(s[i]) && s[i + 1] == "turn") {
    const std::string side = s[i];
    s.erase(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(i + 2));
    s.insert(s.begin(), {"turn", side});
  }
}

// The first front/rear ... side window, widened over the glue words around it.
struct Window {
  std::size_t first = 0, last = 0;  // [first, last)
  std::string along;                // "forward" or "back"
  std::string side;
};

bool findDiagonal(const Words& s, Window& w) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!isFront(s[i]) && !isRear(s[i])) continue;
    std::size_t j = i + 1;
    while (j < s.size() && isGlue(s[j])) ++j;
    if (j >= s.size() || !isSide(s[j])) continue;
    w.first = i;
    while (w.first > 0 && isGlue(s[w.first - 1]) && s[w.first - 1] != "and") --w.first;
    w.last = j + 1;
    while (w.last < s.size() && s[w.last] == "diagonally") ++w.last;
    w.along = isFront(s[i]) ? "forward" : "back";
    w.side = s[j];
    return true;
  }
  return false;
}

// "diagonally left", "to the right diagonally" name no front or rear: COMMANDS.md's diagonals go
// forward unless told back.
void frontOfBareDiagonal(Words& s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != "diagonally") continue;
    std::size_t j = i + 1;
    while (j < s.size() && isGlue(s[j]) && s[j] != "diagonally") ++j;
    if (j < s.size() && isSide(s[j]) && (j + 1 >= s.size() || (!isFront(s[j + 1]) && !isRear(s[j + 1])))) {
      s.insert(s.begin() + static_cast<std::ptrdiff_t>(j), "forward");
      return;
    }
  }
  // "to the right diagonally", "off to the right on a diagonal": the side said first.
  if (std::any_of(s.begin(), s.end(), [](const std::string& w) { return isFront(w) || isRear(w); })) return;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (s[i] != "diagonally" || !isSide(s[i - 1])) continue;
    std::size_t k = i - 1;
    while (k > 0 && isGlue(s[k - 1]) && s[k - 1] != "diagonally" && s[k - 1] != "and") --k;
    s.insert(s.begin() + static_cast<std::ptrdiff_t>(k), "forward");
    return;
  }
}

// "at a 60 deg angle", "at an angle of 60 deg": the angle said in one wording, "at <num> deg".
// "30 deg left of straight ahead", "15 deg to the right of forward", "30 deg off straight
// ahead": the angle is from the
// heading, as every angle of a translation is, so the reference says nothing more.
void canonicalizeAngleWording(Words& s) {
  // "forward and to the left at an angle, about two metres": with no angle said, "at an angle"
  // says the diagonal itself.
  for (std::size_t i = 0; i + 2 < s.size(); ++i) {
    if (s[i] != "at" || !isOneOf(s[i + 1], {"a", "an"}) || s[i + 2] != "angle") continue;
    if (i + 3 < s.size() && s[i + 3] == "of") continue;
    const bool diagonal =
        std::find(s.begin(), s.end(), "diagonally") != s.end() ||
        (std::any_of(s.begin(), s.end(), [](const std::string& w) { return isFront(w) || isRear(w); }) &&
         std::any_of(s.begin(), s.end(), isSide));
    if (!diagonal) continue;
    s.erase(s.begin() + static_cast<std::ptrdiff_t>(i), s.begin() + static_cast<std::ptrdiff_t>(i + 3));
  }
  for (std::size_t i = 0; i + 2 < s.size(); ++i) {
    if (!isSide(s[i]) && s[i] != "deg") continue;
    // "off" is no known word: "30 deg off straight ahead" arrives as "<num> deg straight ahead".
    const bool preposition = isOneOf(s[i + 1], {"of", "off", "from"});
    if (!preposition && !(s[i] == "deg" && s[i + 1] == "straight")) continue;
    const std::size_t after = preposition ? i + 2 : i + 1;
    const std::size_t front = s[after] == "straight" ? after + 1 : after;
    if (front < s.size() && isFront(s[front]))
      s.erase(s.begin() + static_cast<std::ptrdiff_t>(i + 1), s.begin() + static_cast<std::ptrdiff_t>(front + 1));
  }
  for (std::size_t i = 0; i + 2 < s.size(); ++i) {
    if (s[i] != "at") continue;
    const bool article = s[i + 1] == "a" || s[i + 1] == "an";
    if (article && i + 4 < s.size() && isNumber(s[i + 2]) && s[i + 3] == "deg" && s[i + 4] == "angle") {
      s.erase(s.begin() + static_cast<std::ptrdiff_t>(i + 4));
      s.erase(s.begin() + static_cast<std::ptrdiff_t>(i + 1));
    } else if (article && i + 5 < s.size() && s[i + 2] == "angle" && s[i + 3] == "of" && isNumber(s[i + 4]) &&
               s[i + 5] == "deg") {
      s.erase(s.begin() + static_cast<std::ptrdiff_t>(i + 1), s.begin() + static_cast<std::ptrdiff_t>(i + 4));
    }
  }
  // "go 3 m forward, angled 45 deg to your left", "go forward at an angle of 60
  // deg to the left" (after the angle's wording is one): the way the angle is measured from.
  for (std::size_t i = 0; i + 3 < s.size(); ++i) {
    if (isFront(s[i]) && s[i + 1] == "at" && isNumber(s[i + 2]) && s[i + 3] == "deg")
      s.erase(s.begin() + static_cast<std::ptrdiff_t>(i));
  }
}

/// The angle (rad) of the first "<num> deg" of the segment ("at" before it or not: "forward-left
/// diagonal, 45 degrees, 9.5 m"), if any.
std::optional<double> saidAngle(const Words& s, const std::vector<NumericSlot>& slots) {
  for (std::size_t i = 0; i + 1 < s.size(); ++i)
    if (isNumber(s[i]) && s[i + 1] == "deg") {
      const NumericSlot& slot = slots[slotIndex(s, i)];
      if (slot.kind == QuantityKind::kAngle) return slot.value;
    }
  return std::nullopt;
}

// "a couple m at 40 deg to your left": beside an angle, COMMANDS.md's vague count of metres is the
// distance of the angled translation, a slot like a number's (alone, "a few m" keeps the trained
// words).
void addVagueDistance(const Words& s, std::vector<NumericSlot>& slots) {
  if (slots.size() != 1 || slots[0].kind != QuantityKind::kAngle) return;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto vague = vagueCountAt(s, i);
    if (!vague || i + vague->words >= s.size() || s[i + vague->words] != "m") continue;
    NumericSlot distance;
    distance.kind = QuantityKind::kDistance;
    distance.value = distance.spoken = vague->count;
    distance.spoken_unit = "m";
    distance.segment = slots[0].segment;
    slots.insert(slots.begin(), distance);
    return;
  }
}

// "go 75 deg to the right for 2 m", "move 3 m 30 deg left", "travel 11 m in a direction 15 deg
// to the left": one distance, one angle of at most a right angle and one side, and no front, rear
// or place, is a translation at the angle said, whatever the words between. Said in the wording
// the model reads most precisely, "move <num> m at <num> deg to the left" (the others left it
// 5-15 deg and up to half a metre off on the same command), and at 45 deg as the diagonal
// ("at 45 deg" 12 cm off at 6-10 m where "diagonally forward left" is 1.5-3 cm).
bool canonicalizeAngledTranslation(Words& s, std::vector<NumericSlot>& slots) {
  addVagueDistance(s, slots);
  if (slots.size() != 2) return false;
  const bool distance_first = slots[0].kind == QuantityKind::kDistance && slots[1].kind == QuantityKind::kAngle;
  const bool angle_first = slots[0].kind == QuantityKind::kAngle && slots[1].kind == QuantityKind::kDistance;
  if (!distance_first && !angle_first) return false;
  const NumericSlot distance = slots[distance_first ? 0 : 1], angle = slots[distance_first ? 1 : 0];
  if (!(angle.value > 0 && angle.value <= 2 * kDiagonal)) return false;
  std::string side;
  for (const std::string& w : s) {
    if (isFront(w) || isRear(w) || isOneOf(w, {"is", "am", "are", "around"})) return false;
    if (!isSide(w)) continue;
    if (!side.empty() && side != w) return false;
    side = w;
  }
  if (side.empty()) return false;
  sayAngledTranslation(s, slots, distance, angle, side);
  return true;
}

void canonicalizeDiagonal(Words& s, std::vector<NumericSlot>& slots) {
  canonicalizeAngleWording(s);
  if (canonicalizeAngledTranslation(s, slots)) return;
  Window w;
  if (!findDiagonal(s, w)) frontOfBareDiagonal(s);
  if (!findDiagonal(s, w)) return;
  // "forward and to the right at 40 deg": the angle said is the motion's; the window only says
  // the side, as "at 40 deg to the right" does.
  const std::optional<double> angle = saidAngle(s, slots);
  if (angle && w.along == "forward" && std::abs(*angle - kDiagonal) > 1e-6) {
    eraseRange(s, slots, w.first, w.last);
    s.insert(s.begin() + static_cast<std::ptrdiff_t>(w.first), {"to", "the", w.side});
    canonicalizeAngledTranslation(s, slots);
    return;
  }
  std::size_t first = w.first;
  // "at 45 deg to the front left" restates the diagonal.
  if (first >= 3 && s[first - 3] == "at" && isNumber(s[first - 2]) && s[first - 1] == "deg") {
    const NumericSlot& angle = slots[slotIndex(s, first - 2)];
    if (angle.kind == QuantityKind::kAngle && std::abs(angle.value - kDiagonal) < 1e-6) first -= 3;
  }
  // So does one right after it ("forward and to the left at 45 deg", "forward-left, 45 deg").
  std::size_t last = w.last;
  const std::size_t at = last < s.size() && s[last] == "at" ? 1 : 0;
  if (last + at + 1 < s.size() && isNumber(s[last + at]) && s[last + at + 1] == "deg") {
    const NumericSlot& angle = slots[slotIndex(s, last + at)];
    if (angle.kind == QuantityKind::kAngle && std::abs(angle.value - kDiagonal) < 1e-6) last += at + 2;
  }
  eraseRange(s, slots, first, last);
  // A "diagonally" elsewhere ("diagonally 2 m back left") says it once more.
  for (std::size_t i = s.size(); i-- > 0;) {
    if (s[i] != "diagonally") continue;
    s.erase(s.begin() + static_cast<std::ptrdiff_t>(i));
    if (i < first) --first;
  }
  s.insert(s.begin() + static_cast<std::ptrdiff_t>(first), {"diagonally", w.along, w.side});
}

}  // namespace

// "move left 75 deg" (a verb of turning the mapper read as going, or none: "left 30 deg"): a
// motion whose only magnitude is an angle turns in place; with a distance it would go.
// "clockwise 120", "go counterclockwise": a spin word has no sense but rotation, so a motion
// with one and no distance turns in place whatever its verb (a bare number is then degrees).
void turnOfAnAngleAlone(Words& s, const std::vector<NumericSlot>& slots) {
  const auto angle = [](const NumericSlot& n) { return n.kind == QuantityKind::kAngle; };
  const auto distance = [](const NumericSlot& n) { return n.kind == QuantityKind::kDistance; };
  const auto spin = [](const std::string& w) { return w == "clockwise" || w == "counterclockwise"; };
  const bool vague_distance = std::find(s.begin(), s.end(), std::string("m")) != s.end();  // "a couple m"
  const bool angle_alone = !slots.empty() && std::all_of(slots.begin(), slots.end(), angle) && !vague_distance;
  const bool spins = std::any_of(s.begin(), s.end(), spin) && std::none_of(slots.begin(), slots.end(), distance);
  if (!angle_alone && !spins) return;
  if (s[0] == "move")
    s[0] = "turn";
  else if (isSide(s[0]) || spin(s[0]) || isNumber(s[0]))
    s.insert(s.begin(), "turn");
}

// "left of you", "to the right of you": the place at the listener's side, as trained: "on your
// left", "to your right".
void sideOfYou(Words& s) {
  for (std::size_t i = 0; i + 2 < s.size(); ++i) {
    if (!isSide(s[i]) || s[i + 1] != "of" || s[i + 2] != "you") continue;
    const std::string side = s[i];
    const bool the = i >= 1 && s[i - 1] == "the";
    const bool prefixed = the && i >= 2 && (s[i - 2] == "to" || s[i - 2] == "on");
    const std::size_t first = the ? i - 1 : i;
    s.erase(s.begin() + static_cast<std::ptrdiff_t>(first), s.begin() + static_cast<std::ptrdiff_t>(i + 3));
    if (prefixed)
      s.insert(s.begin() + static_cast<std::ptrdiff_t>(first), {"your", side});
    else
      s.insert(s.begin() + static_cast<std::ptrdiff_t>(first), {"on", "your", side});
  }
}

// "advance a little", "move slightly", "go a little further": a small move that names no
// direction goes forward (COMMANDS.md: no direction is forward), said as trained.
void smallMoveAhead(Words& s) {
  if (s[0] != "move" || hasNumber(s)) return;
  bool small = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (isDirection(s[i]) || isOneOf(s[i], {"straight", "is", "am", "are"})) return;
    small = small || s[i] == "slightly" || (s[i] == "a" && i + 1 < s.size() && isOneOf(s[i + 1], {"little", "bit"}));
  }
  if (!small) return;
  std::replace(s.begin(), s.end(), std::string("slightly"), std::string("little"));
  for (std::size_t i = 1; i < s.size(); ++i)
    if (s[i] == "little" && s[i - 1] != "a") s.insert(s.begin() + static_cast<std::ptrdiff_t>(i++), "a");
  s.insert(s.begin() + 1, "forward");
}

// "cut left, eight yards" (WordNet's "cut" is a turn), "turn right 3 m": a turn to one side with
// a distance and nothing else ends where going that way ends (COMMANDS.md: it turns to face that
// side and goes), so it is said as the going ("move left <num> m").
void goOfADistanceTurned(Words& s, const std::vector<NumericSlot>& slots) {
  if (s[0] != "turn" || slots.empty()) return;
  for (const auto& slot : slots)
    if (slot.kind != QuantityKind::kDistance) return;
  // "cut diagonally ahead to the right, 8 metres": a diagonal with a distance is the going too.
  if (std::find(s.begin(), s.end(), "diagonally") != s.end()) {
    s[0] = "move";
    return;
  }
  int sides = 0;
  for (const auto& w : s) {
    if (isOneOf(w, {"and", "around", "back", "then"}) || isFront(w)) return;
    sides += isSide(w) ? 1 : 0;
  }
  if (sides == 1) s[0] = "move";
}

// "move diagonally ahead-left ten metres toward the far corner", "go back 3 m to the door": a
// way and a distance said, a place it leads to that has no direction or number of its own only
// names where that is ("corner" read as "turn"); "you go to back, four meter": "to" before a
// bare way says the way.
void dropPlaceOfAMotion(Words& s) {
  if (!isMotionVerb(s[0]) || isHold(s[0]) || !hasNumber(s)) return;
  for (std::size_t i = 1; i + 2 < s.size(); ++i) {
    // "make your way to the lifebuoy a couple of meters straight ahead": the place's noun unknown
    // and dropped, "to the" before the distance names nothing.
    const bool named_nothing = s[i] == "to" && s[i + 1] == "the" && s[i + 2] == "a" && i + 3 < s.size() &&
                               isOneOf(s[i + 3], {"couple", "few"});
    if (named_nothing)
      s.erase(s.begin() + static_cast<std::ptrdiff_t>(i), s.begin() + static_cast<std::ptrdiff_t>(i + 2));
  }
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {
    if (s[i] == "to" && isOneOf(s[i + 1], {"back", "forward", "ahead"}) && (i + 2 == s.size() || isNumber(s[i + 2]))) {
      s.erase(s.begin() + static_cast<std::ptrdiff_t>(i));
      continue;
    }
    if (!isOneOf(s[i], {"toward", "to"}) || !isOneOf(s[i + 1], {"the", "a", "my", "your", "our"})) continue;
    const bool said_before = std::any_of(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(i), isNumber) &&
                             std::any_of(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(i), isDirection);
    // Nothing of where after it, and no verb but "turn", the mapper's corner: a place, not a
    // second turn, once a motion is said.
    const bool names_a_place =
        std::none_of(s.begin() + static_cast<std::ptrdiff_t>(i + 1), s.end(), [](const std::string& w) {
          return isNumber(w) || isDirection(w) || isUnitWord(w) || (isMotionVerb(w) && w != "turn");
        });
    if (said_before && names_a_place) {
      s.erase(s.begin() + static_cast<std::ptrdiff_t>(i), s.end());
      return;
    }
  }
}

// "walk down the corridor 8 m", "walk on down the platform", "go along the fence 3 m": a motion
// along a path it names goes ahead; the path says which way ahead is, not where (the model read
// "down the object" as a place and went 3.4 m of 8).
void dropPathOfAMotion(Words& s) {
  if (!isMotionVerb(s[0]) || isHold(s[0]) || s[0] == "turn") return;
  for (std::size_t i = 1; i + 2 < s.size(); ++i) {
    const bool path = isOneOf(s[i], {"down", "up", "along", "across", "through"}) &&
                      isOneOf(s[i + 1], {"the", "this", "that", "a"}) && !isDirection(s[i + 2]) &&
                      !isNumber(s[i + 2]) && !isUnitWord(s[i + 2]) && !isOneOf(s[i + 2], {"you", "me"});
    if (!path) continue;
    const std::size_t first = s[i - 1] == "on" && i >= 2 ? i - 1 : i;  // "walk on down"
    s.erase(s.begin() + static_cast<std::ptrdiff_t>(first), s.begin() + static_cast<std::ptrdiff_t>(i + 3));
    if (std::none_of(s.begin(), s.end(), isDirection)) s.insert(s.begin() + 1, "forward");
    return;
  }
}

// "wait 5", "stay there for 10 seconds": a number said with a verb of holding and with no
// direction or unit of distance or angle is how long to hold ("seconds" is no known word), not
// how far: the motion is the empty one ("wait 5" moved 15 cm).
void holdForATime(Words& s, std::vector<NumericSlot>& slots) {
  if (!isHold(s[0]) || !hasNumber(s)) return;
  for (const auto& w : s)
    if (isDirection(w) || isUnitWord(w)) return;
  for (std::size_t i = s.size(); i-- > 1;)
    if (isNumber(s[i])) eraseRange(s, slots, i, i + 1);
}

// "nudge forward a little" ("nudge" is read "slightly": "a little forward a little"): a small
// amount said twice in one motion is one small amount (it went 36 cm, not 50).
void smallAmountOnce(Words& s) {
  bool said = false;
  for (std::size_t i = 0; i + 1 < s.size();) {
    const bool small = s[i] == "a" && (s[i + 1] == "little" || s[i + 1] == "bit");
    if (small && said) {
      s.erase(s.begin() + static_cast<std::ptrdiff_t>(i), s.begin() + static_cast<std::ptrdiff_t>(i + 2));
      continue;
    }
    said = said || small;
    ++i;
  }
}

// "then 3 m more", "two more meters": "more" beside a distance says it adds to what was done,
// which every part of a sequence does (each runs from where the last ended); the distance is said
// as trained ("go forward 1 m then two meters more" ended 0.82 m short).
void dropMoreOfADistance(Words& s) {
  for (std::size_t i = 1; i < s.size();) {
    const bool after_distance =
        isUnitWord(s[i - 1]) || (isNumber(s[i - 1]) && i + 1 < s.size() && isUnitWord(s[i + 1]));
    if (s[i] == "more" && after_distance)
      s.erase(s.begin() + static_cast<std::ptrdiff_t>(i));
    else
      ++i;
  }
}

bool sayAngledTranslation(Words& s, std::vector<NumericSlot>& slots, const NumericSlot& distance,
                          const NumericSlot& angle, const std::string& side) {
  const std::string num = Standardizer::kNumberToken;
  if (std::abs(angle.value - kDiagonal) < 1e-6) {  // 45 degrees is the diagonal, as said at the front
    s = {"move", num, "m", "diagonally", "forward", side};
    slots = {distance};
    return false;
  }
  if (angle.value <= kWidestTrainedBearing + 1e-9 && distance.value < kFarthestPreciseAngledTranslation) {
    s = {"move", num, "m", "at", num, "deg", "to", "the", side};
    slots = {distance, angle};
    return false;
  }
  sayTurnAndDrive(s, slots, distance, angle, side);
  return true;
}

void sayTurnAndDrive(Words& s, std::vector<NumericSlot>& slots, const NumericSlot& distance, const NumericSlot& angle,
                     const std::string& side) {
  const std::string num = Standardizer::kNumberToken;
  s = {"turn", side, num, "deg", "then", "move", "forward", num, "m"};
  slots = {angle, distance};
}

void canonicalizeDirections(Words& s, std::vector<NumericSlot>& slots) {
  if (s.empty()) return;
  dropMoreOfADistance(s);
  dropOverBeforeTo(s);
  smallAmountOnce(s);
  sideOfYou(s);
  if (readPlaceStatement(s, slots)) return;
  turnOfAnAngleAlone(s, slots);
  if (canonicalizeTurnNoun(s)) return;
  turnOfATurnNoun(s);
  goOfADistanceTurned(s, slots);
  if (s[0] == "turn") {
    degreesOfABareTurn(s, slots);
    canonicalizeTurn(s);
    return;
  }
  holdForATime(s, slots);
  if (isHold(s[0]) && !hasNumber(s)) {
    s.erase(std::remove(s.begin() + 1, s.end(), std::string("right")), s.end());
    return;
  }
  smallMoveAhead(s);
  dropPathOfAMotion(s);
  dropPlaceOfAMotion(s);
  if (!isHold(s[0])) unitsOfBareNumbers(s, slots);
  canonicalizeDiagonal(s, slots);
}

}  // namespace s2t::dlm::text::detail
