#include "dlm/synthetic/src/composer.h"

#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "core/random.h"
#include "dlm/text/spoken_numbers.h"
#include "geometry/pose.h"

namespace s2t::dlm::synthetic::detail {
namespace {

using geometry::kPi;
using Words = std::vector<std::string>;
using Rng = core::SplitMix64;

// Its own stream, so that changing the composer never moves what the templates say.
Rng makeRng(std::uint64_t seed) {
  return Rng(seed ^ 0xC0B05EDull);
}

bool near(double a, double b) {
  return std::abs(a - b) < 1e-6;
}

// ---- the composer's own words: training words only (see the contract) ----
// "go" has no gerund here: its gerund is a blind word ("keep going").
const Words kMoveVerbs = {"move", "go", "drive", "head"};
const Words kTurnVerbs = {"turn", "rotate"};
const Words kObjects = {"dock", "door", "box", "chair", "charger", "table", "marker"};

std::string gerundOfFirstWord(const std::string& text) {
  static const std::vector<std::pair<std::string, std::string>> forms = {
      {"move", "moving"},   {"drive", "driving"},     {"head", "heading"}, {"turn", "turning"}, {"rotate", "rotating"},
      {"back", "backing"},  {"reverse", "reversing"}, {"make", "making"},  {"take", "taking"},  {"do", "doing"},
      {"stop", "stopping"}, {"stay", "staying"},      {"hold", "holding"}};
  const std::string first = text.substr(0, text.find(' '));
  for (const auto& [verb, ing] : forms)
    if (first == verb) return ing + text.substr(first.size());
  return "";
}

// ---- distances and angles, exact in the unit said ----
enum Unit { kM, kCm, kFt, kIn, kYd };
constexpr double kFactor[] = {1.0, 0.01, text::kMetresPerFoot, text::kMetresPerInch, 0.9144};

bool exactIn(double metres, Unit u) {
  const double v = metres / kFactor[u];
  switch (u) {
    case kM:
      return near(v * 20, std::round(v * 20));  // 0.05 m grid: two decimals, simple words
    case kCm:
      return near(v, std::round(v)) && metres <= 3.0;
    case kFt:
      return near(v * 2, std::round(v * 2));  // whole and half feet
    case kIn:
      return near(v, std::round(v)) && metres <= 1.22;
    case kYd:
      return near(v, std::round(v));
  }
  return false;
}

bool sayable(double metres) {
  for (int u = kM; u <= kYd; ++u)
    if (exactIn(metres, Unit(u))) return true;
  return false;
}

std::string sayNumber(double v, const LeaderStyle& st, Rng& r) {
  return r.chance(st.word_numbers) ? numberInWords(v, int(r.below(3))) : numberInDigits(v);
}

std::string distancePhrase(double metres, const LeaderStyle& st, Rng& r) {
  // The style's habits weigh the units; every exact unit keeps a little weight so that each
  // unit is heard from every style. Yards follow the feet thinkers.
  double w[5];
  double total = 0;
  for (int u = kM; u <= kYd; ++u) {
    const double habit = u == kYd ? 0.3 * st.unit_weights[kFt] : st.unit_weights[u];
    w[u] = exactIn(metres, Unit(u)) ? habit + 0.08 : 0.0;
    total += w[u];
  }
  Unit unit = kM;
  double x = r.uniform() * total;
  for (int u = kM; u <= kYd; ++u)
    if (w[u] > 0) {
      unit = Unit(u);
      if ((x -= w[u]) < 0) break;
    }
  const double v = std::round(metres / kFactor[unit] * 100) / 100;
  const bool words = r.chance(st.word_numbers);
  if (unit == kM && near(v, 0.5) && words && r.chance(0.5)) return r.pick(Words{"half a meter", "half a metre"});
  if (unit == kM && near(v, 1.0) && words && r.chance(0.4)) return r.pick(Words{"a meter", "a metre"});
  const std::string num = words ? numberInWords(v, int(r.below(3))) : numberInDigits(v);
  static const std::vector<Words> many = {{"meters", "metres", "m", "meters"},
                                          {"centimeters", "cm", "centimetres"},
                                          {"feet", "ft", "feet"},
                                          {"inches"},
                                          {"yards"}};
  static const std::vector<Words> one = {
      {"meter", "metre", "m"}, {"centimeter", "cm"}, {"foot", "ft"}, {"inches"}, {"yard"}};
  const std::string uw = near(v, 1.0) ? r.pick(one[unit]) : r.pick(many[unit]);
  const bool glue = !words && (uw == "m" || uw == "cm" || uw == "ft") && r.chance(0.4);  // "5m", never "five m"
  return num + (glue ? "" : " ") + uw;
}

// ---- one step: its text, and whether it starts with a verb (for "could you", "and", ...) ----
struct Part {
  std::string text;
  bool verb_first = true;
};

const char* sideOf(double signed_value) {
  return signed_value >= 0 ? "left" : "right";
}

std::string sideWords(const std::string& s, bool turning, Rng& r) {
  // "towards the left" is left out of turns: a blind template turns "toward the" side.
  if (turning) return r.pick(Words{s, s, "to the " + s, "to your " + s, "towards your " + s});
  return r.pick(Words{s, "to the " + s, "to your " + s, "towards your " + s, "towards the " + s, "toward your " + s,
                      "on your " + s});
}

std::string directionWords(Action a, bool verbless, Rng& r) {
  switch (a) {
    case Action::Forward:
      return verbless ? r.pick(Words{"forward", "forwards", "ahead", "straight ahead", "in front"})
                      : r.pick(Words{"forward", "forwards", "ahead", "straight ahead", "straight", "in front",
                                     "to the front", "straight forward"});
    case Action::Backward:
      return r.pick(Words{"back", "backward", "backwards"});
    case Action::Left:
      return sideWords("left", false, r);
    default:
      return sideWords("right", false, r);
  }
}

// A translation along an axis with amount `amount` ("3 meters", "a couple of meters"): word
// order is a free choice; verbless orders only where the direction stands on its own.
Part axisMove(Action a, const std::string& amount, Rng& r) {
  if (a == Action::Backward && r.chance(0.25))
    return {r.pick(Words{"back up ", "reverse ", "back up "}) + amount + r.pick(Words{"", "", " backwards"}), true};
  const std::string v = r.pick(kMoveVerbs);
  switch (r.below(5)) {
    case 0:
    case 1:
      return {v + " " + directionWords(a, false, r) + " " + amount, true};
    case 2:
      return {v + " " + amount + " " + directionWords(a, false, r), true};
    case 3:
      return {amount + " " + directionWords(a, true, r), false};
    default:
      return {directionWords(a, true, r) + " " + amount, false};
  }
}

std::optional<Part> translation(const Step& s, const LeaderStyle& st, Rng& r) {
  if (!s.direction_stated) {
    if (!sayable(s.distance)) return std::nullopt;
    return Part{r.pick(Words{"", "", "just "}) + r.pick(kMoveVerbs) + " " + distancePhrase(s.distance, st, r), true};
  }
  const bool side = s.action == Action::Left || s.action == Action::Right;
  switch (s.magnitude) {
    case Magnitude::Unstated: {
      if (s.action == Action::Backward && r.chance(0.3)) return Part{r.pick(Words{"back up", "reverse"}), true};
      // "go ahead" alone is permission, not a motion ("go ahead and turn left" is a turn).
      const std::string v = r.pick(kMoveVerbs), dir = directionWords(s.action, false, r);
      return Part{v + " " + (v == "go" && dir == "ahead" ? std::string("forward") : dir), true};
    }
    case Magnitude::Couple:
    case Magnitude::Few: {
      const std::string q = s.magnitude == Magnitude::Couple
                                ? r.pick(Words{"a couple of meters", "a couple meters", "a couple of metres"})
                                : r.pick(Words{"a few meters", "a few metres"});
      return axisMove(s.action, q, r);
    }
    case Magnitude::Small:
      if (!side) {  // "a little" forward or back is 0.5 m; to the side it would be a slight turn
        const std::string bit = r.pick(Words{"a little", "a bit", "a little bit"});
        const std::string v = r.pick(kMoveVerbs), dir = directionWords(s.action, false, r);
        return Part{r.chance(0.6) ? v + " " + dir + " " + bit : v + " " + bit + " " + dir, true};
      }
      break;  // said as half a metre
    default:
      break;
  }
  if (!sayable(s.distance)) return std::nullopt;
  return axisMove(s.action, distancePhrase(s.distance, st, r), r);
}

// A diagonal at an angle said in degrees from straight ahead ("3 m at 30 degrees to your left").
std::optional<Part> angledDiagonal(const Step& s, const LeaderStyle& st, Rng& r) {
  const double deg = std::abs(s.angle) * 180.0 / kPi;
  if (!near(deg, std::round(deg)) || deg >= 90.0 || !sayable(s.distance)) return std::nullopt;
  const std::string n = sayNumber(std::round(deg), st, r);
  const std::string a = n + r.pick(Words{" degrees", " degrees", " deg"});
  const std::string side = sideOf(s.angle), v = r.pick(kMoveVerbs), d = distancePhrase(s.distance, st, r);
  switch (r.below(4)) {
    case 0:
      return Part{v + " " + d + " at " + a + " " + sideWords(side, true, r), true};
    case 1:
      return Part{v + " at " + a + " " + sideWords(side, true, r) + " for " + d, true};
    case 2:
      return Part{v + " " + a + " " + side + " " + d, true};
    default:
      return Part{d + " at " + a + " to the " + side, false};
  }
}

std::optional<Part> diagonal(const Step& s, const LeaderStyle& st, Rng& r) {
  const double a = std::abs(s.angle);
  const bool front = near(a, kPi / 4);
  if (!(front || near(a, 3 * kPi / 4))) return a < kPi / 2 ? angledDiagonal(s, st, r) : std::nullopt;
  if (!sayable(s.distance)) return std::nullopt;
  const std::string side = sideOf(s.angle);
  const std::string dir = front ? r.pick(Words{"forward-" + side, "diagonally forward " + side,
                                               "diagonally forward to the " + side, "diagonally to the front " + side})
                                : r.pick(Words{"back-" + side, "diagonally back " + side,
                                               "diagonally back to the " + side, "diagonally backward to the " + side});
  const std::string v = r.pick(kMoveVerbs), d = distancePhrase(s.distance, st, r);
  return Part{r.chance(0.5) ? v + " " + dir + " " + d : v + " " + d + " " + dir, true};
}

std::optional<Part> turn(const Step& s, const LeaderStyle& st, Rng& r) {
  const std::string side = sideOf(s.angle);
  const std::string tv = r.pick(kTurnVerbs);
  if (s.magnitude == Magnitude::Unstated) {
    switch (r.below(4)) {
      case 0:
        return Part{"make a " + side + " turn", true};
      case 1:
        return Part{"take a " + side, true};
      default:
        return Part{tv + " " + sideWords(side, true, r), true};
    }
  }
  if (s.magnitude == Magnitude::Slight) {
    const std::string dir = r.pick(Words{side, "to the " + side, "to your " + side});
    // COMMANDS.md: a small amount to the side is a slight turn "whatever the verb".
    const std::string v = r.chance(0.4) ? r.pick(kMoveVerbs) : tv;
    switch (r.below(4)) {
      case 0:
        return Part{v + " slightly " + dir, true};
      case 1:
        return Part{v + " " + dir + " slightly", true};
      case 2:
        return Part{v + " " + r.pick(Words{"a little", "a bit", "a little bit"}) + " " + dir, true};
      default:
        return Part{v + " " + dir + " " + r.pick(Words{"a little", "a bit", "just a bit"}), true};
    }
  }
  const double deg = std::abs(s.angle) * 180.0 / kPi;
  if (!near(deg, std::round(deg)) || deg > 180.0 + 1e-9) return std::nullopt;
  const std::string n = sayNumber(std::round(deg), st, r);
  const std::string a = n + (n == "1" || n == "one" ? " degree" : r.pick(Words{" degrees", " degrees", " deg"}));
  const std::string clock =
      side == "right" ? "clockwise" : r.pick(Words{"counterclockwise", "anticlockwise", "counter-clockwise"});
  switch (r.below(5)) {
    case 0:
    case 1:
      return Part{tv + " " + sideWords(side, true, r) + " " + a, true};
    case 2:
      return Part{tv + " " + a + " " + sideWords(side, true, r), true};
    case 3:
      return Part{tv + " " + a + " " + clock, true};
    default:
      return Part{tv + " " + clock + " " + a, true};
  }
}

// Where a goal is, with its distance: "3 m to your left", "behind you, 4 feet away", ...
std::string place(double bearing, const std::string& d, Rng& r) {
  if (near(bearing, 0))
    return r.pick(Words{d + " ahead", d + " ahead of you", d + " in front of you", d + " straight ahead",
                        d + " straight ahead of you", "in front of you, " + d + " away", "straight ahead of you, " + d,
                        "ahead of you, " + d + " away"});
  if (near(std::abs(bearing), kPi))
    return r.pick(Words{d + " behind you", "behind you, " + d, "behind you, " + d + " away", "behind you " + d});
  const std::string s = sideOf(bearing);
  if (near(std::abs(bearing), kPi / 4))
    return r.pick(Words{d + " ahead of you and to your " + s, d + " ahead and to the " + s,
                        "in front of you to the " + s + ", " + d + " away", "ahead of you and to your " + s + ", " + d,
                        d + " away, diagonally in front of you to the " + s});
  return r.pick(Words{d + " to your " + s, "on your " + s + ", " + d + " away", "on your " + s + ", " + d,
                      d + " on your " + s, "to your " + s + ", " + d + " away", d + " away on your " + s,
                      d + " away to your " + s});
}

// A place said as a statement, sometimes with a clause that only points at it ("I'm 3 m to your
// left, come here", "the dock is 2 m ahead, go to it"), which asks for no motion of its own.
Part pointedAt(const std::string& statement, bool speaker, Rng& r) {
  if (!r.chance(0.3)) return Part{statement, false};
  const std::string go = speaker ? r.pick(Words{"come here", "come to me", "come over here", "come over to me"})
                                 : r.pick(Words{"go there", "go to it", "head there", "go over there", "drive to it"});
  return Part{statement + r.pick(Words{", ", " ", " and ", ", then "}) + go, false};
}

std::optional<Part> goal(const Step& s, bool first, const LeaderStyle& st, Rng& r) {
  const double b = s.angle;
  if (!(near(b, 0) || near(std::abs(b), kPi / 4) || near(std::abs(b), kPi / 2) || near(std::abs(b), kPi)) ||
      !sayable(s.distance))
    return std::nullopt;
  const std::string d = distancePhrase(s.distance, st, r);
  const std::string where = place(b, d, r);
  const std::string o = r.pick(kObjects);
  // A later part must start with a verb: "..., then come to me, I'm 3 m to your left".
  switch (r.below(first ? 6 : 3)) {
    case 0:
      return Part{r.pick(Words{"come to me, ", "come over to me, "}) + r.pick(Words{"I'm ", "I am "}) + where, true};
    case 1:
      return Part{r.pick(kMoveVerbs) + " to the " + o + ", " + r.pick(Words{"it's ", "it is "}) + where, true};
    case 2: {
      const std::string there = near(b, 0)               ? r.pick(Words{"ahead", "in front of you", "straight ahead"})
                                : near(std::abs(b), kPi) ? std::string("behind you")
                                : near(std::abs(b), kPi / 4) ? std::string("ahead and to your ") + sideOf(b)
                                                             : r.pick(Words{"to your ", "on your "}) + sideOf(b);
      return Part{r.pick(kMoveVerbs) + " to the " + o + " " + d + " " + there, true};
    }
    case 3:
      return pointedAt(r.pick(Words{"I'm ", "I am ", "I'm standing ", "I am standing "}) + where, true, r);
    case 4:
      return pointedAt(r.pick(Words{"my friend is ", "my friend is standing "}) + where, false, r);
    default:
      return pointedAt(r.pick(Words{"the " + o + " is ", "there's a " + o + " ", "there is a " + o + " "}) + where,
                       false, r);
  }
}

std::optional<Part> stepPart(const Step& s, bool first, const LeaderStyle& st, Rng& r) {
  switch (s.action) {
    case Action::Stop:
      return Part{r.pick(Words{"stop", "stay", "don't move", "hold your position", "stay where you are", "stop there",
                               "stop right there", "wait"}),
                  true};
    case Action::TurnAround:
      return Part{r.pick(Words{"turn around", "do a u-turn", "make a u-turn", "u-turn", "turn all the way around",
                               "turn back around"}),
                  true};
    case Action::Turn:
      return turn(s, st, r);
    case Action::Diagonal:
      return diagonal(s, st, r);
    case Action::Goal:
      return goal(s, first, st, r);
    default:
      return translation(s, st, r);
  }
}

// ---- hesitations: a filler inside a part, a repeated word ----
bool repeatable(const std::string& w) {
  // Not "back": "and back back up" reads as "and back", one segment.
  static const Words ok = {"move", "go", "drive", "head", "turn", "rotate", "the", "I'm", "come"};
  for (const auto& x : ok)
    if (w == x) return true;
  return false;
}

void hesitate(std::string& t, Rng& r) {
  const std::size_t sp = t.find(' ');
  const std::string first = t.substr(0, sp);
  const std::string um = r.pick(Words{"um", "uh", "um", "uh"});
  switch (r.below(4)) {
    case 0:
      t = um + " " + t;
      return;
    case 1:
      if (sp != std::string::npos) {
        t.insert(sp, " " + um);
        return;
      }
      t = um + " " + t;
      return;
    case 2:
      if (repeatable(first)) {
        t = first + " " + t;
        return;
      }
      t = um + " " + t;
      return;
    default:
      if (t.find("to the ") != std::string::npos) {
        t.replace(t.find("to the "), 7, "to the to the ");
        return;
      }
      if (repeatable(first)) {
        t = first + " " + t;
        return;
      }
      t.insert(sp == std::string::npos ? t.size() : sp, " " + um);
      return;
  }
}

// ---- the whole utterance ----
// The standardizer splits "and" only before a motion verb it knows ("and make a right turn"
// stays one segment), and "and finally" only before a verb ("and finally to the left" joins
// the previous part): those joins need such a verb after them.
bool splitsAfterAnd(const Part& p) {
  static const Words verbs = {"move", "go", "drive", "head", "turn", "rotate", "come", "back", "reverse", "stop"};
  const std::string first = p.text.substr(0, p.text.find(' '));
  for (const auto& v : verbs)
    if (first == v) return p.verb_first;
  return false;
}

std::string join(std::vector<Part>& parts, Rng& r) {
  const std::size_t n = parts.size();
  if (n == 1) return parts[0].text;
  // "first A, then B, and finally C"
  if (parts[0].verb_first && r.chance(0.25)) {
    std::string out = "first " + parts[0].text;
    for (std::size_t i = 1; i < n; ++i) {
      const bool last = i + 1 == n;
      const bool verb = splitsAfterAnd(parts[i]);
      out += last && n == 3 && verb
                 ? r.pick(Words{", and finally ", " and finally ", ", then finally ", ", and lastly "})
             : last && n == 3 ? r.pick(Words{", then finally ", ", then "})
                              : r.pick(Words{", then ", " then ", " and then ", ", and then "});
      out += parts[i].text;
    }
    return out;
  }
  std::string out = parts[0].text;
  for (std::size_t i = 1; i < n; ++i) {
    const bool last = i + 1 == n;
    Words options = {" then ", " and then ", ", then ", " after that ", ", after that, ", ", and then "};
    const bool verb = splitsAfterAnd(parts[i]);
    if (verb) options.push_back(" and ");
    if (verb && n == 3 && !last) options.push_back(", ");
    if (verb && last && n == 3) options.insert(options.end(), {", and finally ", " and finally "});
    const std::string g = gerundOfFirstWord(parts[i].text);
    if (!g.empty()) options.insert(options.end(), {" followed by ", ", followed by "});
    const std::string j = r.pick(options);
    out += j + (j.find("followed") != std::string::npos ? g : parts[i].text);
  }
  return out;
}

}  // namespace

std::optional<std::string> compose(const Directive& d, const LeaderStyle& st, std::uint64_t seed) {
  if (d.steps.empty() || d.steps.size() > 3) return std::nullopt;
  Rng r = makeRng(seed);
  std::vector<Part> parts;
  for (std::size_t i = 0; i < d.steps.size(); ++i) {
    auto p = stepPart(d.steps[i], i == 0, st, r);
    if (!p) return std::nullopt;
    parts.push_back(*p);
  }
  const double hes = std::max(st.filler, 0.1);
  if (r.chance(hes)) hesitate(parts[r.below(parts.size())].text, r);
  const bool imper = parts[0].verb_first;
  const bool declarative = d.steps[0].action == Action::Goal && !imper;
  const std::string first_gerund = gerundOfFirstWord(parts[0].text);
  const bool last_verbless = !parts.back().verb_first;
  std::string body = join(parts, r);

  // Politeness: what the register says around the motion.
  std::string pre, post;
  bool question = false;
  const bool polite = st.reg == Register::Polite || (st.reg == Register::Plain && r.chance(0.25)) ||
                      (st.reg == Register::Chatty && r.chance(0.2));
  if (polite) {
    if (declarative) {
      pre = r.pick(Words{"excuse me, ", "sorry, ", ""});
    } else if (imper) {
      Words options = {"please ",    "could you ",        "could you please ", "can you ",
                       "would you ", "would you please ", "please, "};
      if (!first_gerund.empty() && body.rfind(parts[0].text, 0) == 0) options.push_back("would you mind ");
      pre = r.pick(options);
      question = pre != "please " && pre != "please, ";
      if (pre == "would you mind ") body = first_gerund + body.substr(parts[0].text.size());
    } else {
      pre = "please, ";
    }
    Words tails = {"", ", thank you", ", thanks", " thanks"};
    if (pre.find("please") == std::string::npos && !last_verbless) tails.push_back(" please");
    post = r.pick(tails);
  }
  if (st.reg == Register::Chatty) {
    pre = r.pick(Words{"okay so ", "so ", "now ", "okay now ", "okay, "}) + pre;
    if (post.empty()) post = r.pick(Words{"", " okay", ", good"});
  }
  body = pre + body + post;
  if (r.chance(st.filler)) {
    const std::string f = r.pick(Words{"um", "uh", "okay", "hey robot", "so", "well", "robot", "so um"});
    body = r.chance(0.75) ? f + ", " + body : body + ", " + f;
  }
  // Transcripts: sometimes a capital and a full stop (or a question mark after "could you").
  if (st.reg != Register::Terse && r.chance(0.5)) {
    body[0] = char(std::toupper(static_cast<unsigned char>(body[0])));
    body += question && r.chance(0.7) ? "?" : r.chance(0.85) ? "." : "!";
  }
  return body;
}

}  // namespace s2t::dlm::synthetic::detail
