#include "dlm/synthetic/leader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "core/random.h"
#include "dlm/synthetic/src/composer.h"
#include "dlm/text/spoken_numbers.h"
#include "geometry/pose.h"

namespace s2t::dlm::synthetic {
namespace {

using geometry::kPi;
constexpr double kFoot = text::kMetresPerFoot, kInch = text::kMetresPerInch;

/// This file's stream: the project's SplitMix64 with its own seed offset.
core::SplitMix64 makeRng(std::uint64_t seed) {
  return core::SplitMix64(seed ^ 0x1EADE5ull);
}

using Words = std::vector<std::string>;

// ---- vocabulary: training words and the held-out words of the test leaders ----
const Words kVerbs = {"move", "go", "drive", "head"};
const Words kHeldVerbs = {"proceed", "travel", "advance", "scoot", "roll"};
const Words kTurnVerbs = {"turn", "rotate"};
const Words kHeldTurnVerbs = {"pivot", "swivel"};
const Words kObjects = {"dock", "door", "box", "chair", "charger", "table", "marker"};
const Words kHeldObjects = {"cone", "crate", "ladder"};
const Words kFillers = {"um", "uh", "okay", "hey robot", "so", "now", "well", "robot"};
const Words kHeldFillers = {"hmm", "er", "alrighty", "yo robot"};
const Words kBlindVerbs = {"shift", "glide", "cruise", "trundle"};
const Words kBlindTurnVerbs = {"twist", "swing", "wheel"};
const Words kBlindObjects = {"bin", "pallet", "bucket"};
const Words kBlindFillers = {"erm", "ah", "listen", "hey there"};

// Templates: {v} verb, {tv} turn verb, {d} distance, {a} angle, {n} bare degrees,
// {s} left/right, {clock} clockwise word, {o} object, {dir} a direction phrase.
struct Templates {
  Words forward, backward, side, diag_front, diag_back, turn, turn_angle, around, slight, small_fwd, small_back,
      small_side, vague, unstated, undirected, stop, goal_side, goal_ahead, goal_behind, diag_angle, goal_diag;
};

const Templates kTrain = {
    {"{v} forward {d}", "{v} {d} forward", "{v} straight {d}", "{v} ahead {d}", "forward {d}", "{v} forward for {d}",
     "{v} straight ahead for {d}", "{d} forward"},
    {"{v} back {d}", "{v} backward {d}", "back up {d}", "reverse {d}", "{v} {d} backwards", "back {d}",
     "{v} backwards {d}"},
    {"{v} {d} to the {s}", "{v} {s} {d}", "{v} {d} {s}", "{s} {d}", "{v} to your {s} {d}", "{v} {d} to your {s}"},
    {"{v} forward-{s} {d}", "{v} diagonally forward {s} {d}", "{v} {d} diagonally to the front {s}"},
    {"{v} back-{s} {d}", "{v} diagonally back {s} {d}", "{v} {d} diagonally back to the {s}"},
    {"turn {s}", "{tv} {s}", "make a {s} turn", "take a {s}", "turn to the {s}", "face {s}"},
    {"turn {s} {a}", "{tv} {a} to the {s}", "turn {a} {s}", "rotate {clock} {n}", "rotate {a} {clock}",
     "{tv} to the {s} {a}"},
    {"turn around", "u-turn", "do a u-turn", "turn all the way around", "make a u-turn", "turn back around"},
    {"turn slightly {s}", "a bit to the {s}", "turn a little to the {s}", "slightly {s}", "{tv} a bit {s}",
     "just a little to the {s}"},
    {"{v} forward a little", "{v} a bit forward", "a bit further ahead", "{v} forward a bit",
     "{v} a little further forward"},
    {"{v} back a little", "back up a bit", "{v} backward a bit", "reverse a little"},
    {"{v} a little to the {s}", "{v} {s} a bit", "{v} a bit to your {s}"},
    {"{v} {dir} {q}", "{v} {q} {dir}", "{q} {dir}"},
    {"{v} {dir}", "{v} {dir} please"},
    {"{v} {d}", "{v} {d} please", "just {v} {d}"},
    {"stop", "stay", "don't move", "hold your position", "stay there", "stop there", "stay where you are", "wait"},
    {"I am standing on your {s}, {d} away", "I'm on your {s}, {d}", "I'm {d} to your {s}",
     "come to me, I'm {d} to your {s}", "the {o} is {d} to your {s}", "the {o} is on your {s}, about {d}"},
    {"the {o} is {d} ahead", "there is a {o} {d} in front of you", "I'm {d} in front of you",
     "the {o} is {d} straight ahead"},
    {"I'm behind you {d}", "I am {d} behind you", "the {o} is {d} behind you", "come back to me, I'm {d} behind you"},
    {"{v} {d} at {a} to the {s}", "{v} {d} at {a} to your {s}", "{v} at {a} to the {s} for {d}", "{v} {d} {a} {s}"},
    {"I'm {d} ahead of you and to your {s}", "the {o} is {d} away, ahead and to your {s}",
     "the {o} is in front of you to the {s}, {d} away"},
};

const Templates kHeld = {
    {"{v} onward {d}", "{v} {d} straight on", "{v} onward for {d}"},
    {"{v} rearward {d}", "retreat {d}", "{v} {d} rearward"},
    {"{v} {s}ward {d}", "{v} {d} over to the {s}", "{v} {d} {s}ward"},
    {"{v} {d} at forty five degrees to the front {s}"},
    {"{v} {d} back and to the {s} diagonally"},
    {"hang a {s}", "{tv} {s}", "{tv} to your {s}"},
    {"{tv} {s} by {a}", "{tv} {a} {clock}", "{tv} {clock} by {a}"},
    {"about face", "spin around", "flip around"},
    {"veer {s} a touch", "nudge {s}", "turn {s} marginally"},
    {"{v} forward a tad", "{v} forward just a smidge"},
    {"{v} back a tad", "{v} rearward a smidge"},
    {"{v} a tad to the {s}", "{v} {s} just a smidge"},
    {"{v} {dir} {q}", "{v} {q} {dir}"},
    {"{v} {dir}"},
    {"{v} {d}", "{v} for {d}"},
    {"freeze", "halt", "stay put", "halt right now"},
    {"you'll find me {d} off to your {s}", "my position is {d} to your {s}", "the {o} sits {d} to your {s}"},
    {"the {o} sits {d} ahead", "my position is {d} in front of you"},
    {"you'll find me {d} at your back", "the {o} sits {d} behind you"},
    {"{v} {d} at an angle of {a} to the {s}", "{v} {d} bearing {a} {s}"},
    {"my position is {d} off to the front {s}", "the {o} sits {d} ahead of you, {s}ward"},
};

// The blind set's: written once, before any model or standardizer rule saw them, and never
// tuned against (see blindLeaders()).
const Templates kBlind = {
    {"{v} {d} dead ahead", "keep going forward {d}", "{v} {d} in a straight line"},
    {"{v} {d} in reverse", "{v} back by {d}", "back off {d}"},
    {"{v} {d} to the {s} side", "sidestep {d} to the {s}", "{v} {s} by {d}"},
    {"{v} {d} ahead and to the {s}", "{v} {d} toward the front {s} corner"},
    {"{v} {d} toward the back {s} corner", "{v} {d} behind and to your {s}"},
    {"face to your {s}", "{tv} toward the {s}", "{tv} round to the {s}"},
    {"{tv} {a} toward the {s}", "{tv} {clock} through {a}", "{tv} {s} through {a}"},
    {"face the other way", "turn round", "face the opposite way"},
    {"{tv} {s} just a hair", "a fraction to the {s}", "ease {s} a little"},
    {"inch forward", "{v} forward a fraction"},
    {"inch back", "{v} back a fraction"},
    {"inch to the {s}", "{v} a fraction to the {s}"},
    {"{v} {dir} {q}", "{q} {dir} please"},
    {"{v} {dir}"},
    {"{v} {d}", "cover {d}"},
    {"stop moving", "stand still", "don't go anywhere", "hold it"},
    {"the {o} is placed {d} to your {s}", "I'm over on your {s}, {d} out", "I stand {d} to your {s}"},
    {"the {o} is located {d} ahead", "I'm waiting {d} ahead of you"},
    {"the {o} is located {d} behind you", "I'm {d} to your rear"},
    {"{v} {d} angled {a} {s}ward", "{v} {d} on a course {a} to the {s}"},
    {"the {o} is placed {d} toward the front {s} corner", "I'm waiting {d} ahead and over to your {s}"},
};

const Words& blindList() {
  static const Words w = {"shift",  "glide",    "cruise", "trundle",  "twist",   "swing", "wheel",    "bin",
                          "pallet", "bucket",   "listen", "dead",     "line",    "side",  "sidestep", "corner",
                          "round",  "opposite", "hair",   "fraction", "inch",    "ease",  "still",    "anywhere",
                          "cover",  "located",  "placed", "rear",     "waiting", "out",   "through",  "keep",
                          "going",  "favour",   "angled", "course"};
  return w;
}

const Words& heldOutList() {
  static const Words w = {"proceed", "travel",     "advance",   "scoot",  "roll",     "pivot", "swivel", "cone",
                          "crate",   "ladder",     "hmm",       "er",     "alrighty", "yo",    "onward", "rearward",
                          "retreat", "leftward",   "rightward", "hang",   "spin",     "flip",  "veer",   "touch",
                          "nudge",   "marginally", "tad",       "smidge", "freeze",   "halt",  "put",    "kindly",
                          "find",    "sits",       "kind",      "angle",  "bearing"};
  return w;
}

void replaceAll(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
    s.replace(p, from.size(), to);
}

bool near(double a, double b) {
  return std::abs(a - b) < 1e-6;
}

// ---- distances and angles as spoken ----
enum Unit { kM = 0, kCm = 1, kFt = 2, kIn = 3 };

bool exactIn(double metres, Unit u) {
  switch (u) {
    case kM:
      return near(metres * 20, std::round(metres * 20));  // 0.05 m grid
    case kCm:
      return near(metres * 100, std::round(metres * 100)) && metres < 3.0;
    case kFt:
      return near(metres / kFoot * 2, std::round(metres / kFoot * 2));
    case kIn:
      return near(metres / kInch, std::round(metres / kInch)) && metres <= 1.22;
  }
  return false;
}

double inUnit(double metres, Unit u) {
  const double f[] = {1.0, 0.01, kFoot, kInch};
  const double v = metres / f[u];
  return std::round(v * 100) / 100;  // exact by exactIn(); strips float noise
}

// The leaders' own spellings (repeats weight a pick), not the paraphraser's: the words read are
// dlm/text/spoken_numbers.h's, the choice among them is each writer's.
std::string unitWord(Unit u, bool one, core::SplitMix64& r) {
  static const std::vector<Words> many = {{"meters", "metres", "m", "meters"},
                                          {"centimeters", "cm", "centimetres"},
                                          {"feet", "ft", "feet"},
                                          {"inches", "inches"}};
  static const std::vector<Words> single = {{"meter", "metre", "m"}, {"centimeter", "cm"}, {"foot", "ft"}, {"inch"}};
  return one ? r.pick(single[u]) : r.pick(many[u]);
}

std::string sayNumber(double v, bool words, core::SplitMix64& r) {
  return words ? numberInWords(v, int(r.below(3))) : numberInDigits(v);
}

std::string distancePhrase(double metres, const LeaderStyle& st, core::SplitMix64& r, bool allow_unitless) {
  std::vector<int> ok;
  double total = 0;
  for (int u = 0; u < 4; ++u)
    if (st.unit_weights[u] > 0 && exactIn(metres, Unit(u))) ok.push_back(u), total += st.unit_weights[u];
  if (ok.empty())  // the style's units cannot say it exactly: any unit that can
    for (int u = 0; u < 4; ++u)
      if (exactIn(metres, Unit(u))) ok.push_back(u), total += 1.0;
  Unit unit = kM;
  if (!ok.empty()) {
    double x = r.uniform() * total;
    for (int u : ok) {
      unit = Unit(u);
      if ((x -= (st.unit_weights[u] > 0 ? st.unit_weights[u] : 1.0)) < 0) break;
    }
  }
  const bool words = r.chance(st.word_numbers);
  if (unit == kM && near(metres, 0.5) && words && r.chance(0.6)) return r.chance(0.7) ? "half a meter" : "half a metre";
  if (unit == kM && near(metres, 1.0) && words && r.chance(0.4)) return "a meter";
  const double v = inUnit(metres, unit);
  if (unit == kM && allow_unitless && r.chance(st.unitless)) return sayNumber(v, words, r);
  const std::string num = sayNumber(v, words, r);
  const std::string uw = unitWord(unit, near(v, 1.0), r);
  // "5m" is written glued only after digits, never after words ("five m").
  const bool glue = !words && (uw == "m" || uw == "cm" || uw == "ft") && r.chance(0.5);
  return num + (glue ? "" : " ") + uw;
}

std::string angleDegrees(double rad, const LeaderStyle& st, core::SplitMix64& r) {
  const double deg = std::round(std::abs(rad) * 180.0 / kPi);
  return sayNumber(deg, r.chance(st.word_numbers), r);
}

std::string anglePhrase(double rad, const LeaderStyle& st, core::SplitMix64& r) {
  const std::string n = angleDegrees(rad, st, r);
  return n + (n == "one" || n == "1" ? " degree" : r.chance(0.85) ? " degrees" : " deg");
}

// ---- one step ----
struct Ctx {
  const LeaderStyle& st;
  core::SplitMix64& r;
  const Templates& tpl;  // the template set drawn for this step
  bool held;             // speak held-out words for verbs, objects, ...
};

std::string fill(std::string t, const Ctx& c, const Step& s, const std::string& side) {
  core::SplitMix64& r = c.r;
  const bool blind = c.held && c.st.blind;
  const auto& verbs = c.held && r.chance(0.7) ? (blind ? kBlindVerbs : kHeldVerbs) : kVerbs;
  const auto& tverbs = c.held ? (blind ? kBlindTurnVerbs : kHeldTurnVerbs) : kTurnVerbs;
  const auto& objs = c.held ? (blind ? kBlindObjects : kHeldObjects) : kObjects;
  replaceAll(t, "{v}", r.pick(verbs));
  replaceAll(t, "{tv}", r.pick(tverbs));
  replaceAll(t, "{o}", r.pick(objs));
  replaceAll(t, "{s}", side);
  if (t.find("{d}") != std::string::npos) replaceAll(t, "{d}", distancePhrase(s.distance, c.st, r, true));
  if (t.find("{a}") != std::string::npos) replaceAll(t, "{a}", anglePhrase(s.angle, c.st, r));
  if (t.find("{n}") != std::string::npos) replaceAll(t, "{n}", angleDegrees(s.angle, c.st, r));
  const Words clock =
      side == "right" ? Words{"clockwise"} : Words{"counterclockwise", "anticlockwise", "counter-clockwise"};
  replaceAll(t, "{clock}", r.pick(clock));
  return t;
}

std::string sideOf(double signed_value) {
  return signed_value >= 0 ? "left" : "right";
}

std::string directionPhrase(Action a, core::SplitMix64& r) {
  switch (a) {
    case Action::Forward:
      return r.pick(Words{"forward", "ahead", "forwards"});
    case Action::Backward:
      return r.pick(Words{"back", "backward", "backwards"});
    case Action::Left:
      return r.pick(Words{"left", "to the left", "to your left"});
    default:
      return r.pick(Words{"right", "to the right", "to your right"});
  }
}

std::string stepPhrase(const Step& s, const Ctx& c) {
  core::SplitMix64& r = c.r;
  const Templates& T = c.tpl;
  switch (s.action) {
    case Action::Stop:
      return fill(r.pick(T.stop), c, s, "");
    case Action::TurnAround:
      return fill(r.pick(T.around), c, s, "");
    case Action::Turn: {
      const std::string side = sideOf(s.angle);
      // COMMANDS.md: a small amount to the side is a slight turn "whatever the verb". Training
      // leaders only: the test and blind leaders' words stay frozen (leader_frozen_test.cpp).
      if (s.magnitude == Magnitude::Slight)
        return fill(r.pick(!c.st.held_out && r.chance(0.3) ? T.small_side : T.slight), c, s, side);
      if (s.magnitude == Magnitude::Unstated) return fill(r.pick(T.turn), c, s, side);
      return fill(r.pick(T.turn_angle), c, s, side);
    }
    case Action::Diagonal: {
      const double a = std::abs(s.angle);
      if (!near(a, kPi / 4) && !near(a, 3 * kPi / 4)) return fill(r.pick(T.diag_angle), c, s, sideOf(s.angle));
      const bool front = a < kPi / 2;
      return fill(r.pick(front ? T.diag_front : T.diag_back), c, s, sideOf(s.angle));
    }
    case Action::Goal: {
      if (std::abs(s.angle) < 1e-6) return fill(r.pick(T.goal_ahead), c, s, "");
      if (std::abs(std::abs(s.angle) - kPi) < 1e-6) return fill(r.pick(T.goal_behind), c, s, "");
      if (std::abs(std::abs(s.angle) - kPi / 4) < 1e-6) return fill(r.pick(T.goal_diag), c, s, sideOf(s.angle));
      return fill(r.pick(T.goal_side), c, s, sideOf(s.angle));
    }
    default:
      break;
  }
  // Forward, Backward, Left, Right.
  const std::string side = s.action == Action::Left ? "left" : "right";
  if (!s.direction_stated) return fill(r.pick(T.undirected), c, s, "");
  if (s.magnitude == Magnitude::Small) {
    const Words& t = s.action == Action::Forward    ? T.small_fwd
                     : s.action == Action::Backward ? T.small_back
                                                    : T.small_side;
    return fill(r.pick(t), c, s, side);
  }
  if (s.magnitude == Magnitude::Couple || s.magnitude == Magnitude::Few || s.magnitude == Magnitude::Unstated) {
    std::string t = r.pick(s.magnitude == Magnitude::Unstated ? T.unstated : T.vague);
    const std::string q = s.magnitude == Magnitude::Couple
                              ? r.pick(Words{"a couple of meters", "a couple meters", "a couple of metres"})
                              : r.pick(Words{"a few meters", "a few metres"});
    replaceAll(t, "{q}", q);
    replaceAll(t, "{dir}", directionPhrase(s.action, r));
    return fill(t, c, s, side);
  }
  const Words& t = s.action == Action::Forward ? T.forward : s.action == Action::Backward ? T.backward : T.side;
  return fill(r.pick(t), c, s, side);
}

// ---- whole utterance ----
bool imperative(const Step& s) {
  return s.action != Action::Goal;
}

// "could you ..." needs a verb after it; verbless templates ("left 3 m") get "please".
bool startsWithVerb(const std::string& body) {
  static const Words verbs = {"move",    "go",     "drive",   "head",    "turn",    "rotate", "make",   "take",
                              "do",      "face",   "back",    "reverse", "stop",    "stay",   "hold",   "wait",
                              "proceed", "travel", "advance", "scoot",   "roll",    "pivot",  "swivel", "hang",
                              "veer",    "nudge",  "spin",    "flip",    "retreat", "freeze", "halt",   "just"};
  const std::string first = body.substr(0, body.find(' '));
  return std::find(verbs.begin(), verbs.end(), first) != verbs.end();
}

std::string wrap(std::string body, bool imper, const LeaderStyle& st, core::SplitMix64& r) {
  const bool held = st.held_out && r.chance(0.5);
  switch (st.reg) {
    case Register::Terse:
      break;
    case Register::Plain:
      if (imper && r.chance(0.15)) body = r.chance(0.5) ? "please " + body : body + " please";
      break;
    case Register::Polite:
      if (!imper)
        body = r.pick(Words{"excuse me, ", "sorry, ", ""}) + body;
      else if (held)
        body = r.pick(st.blind ? Words{"if you would, ", "do me a favour and "} : Words{"kindly ", "be so kind and "}) +
               body;
      else if (startsWithVerb(body))
        body = r.pick(Words{"please ", "could you ", "can you ", "would you please "}) + body +
               r.pick(Words{"", " please", ", thank you", ", thanks"});
      else
        body = "please, " + body;
      break;
    case Register::Chatty:
      body = r.pick(Words{"okay so ", "okay then, ", "now ", "okay now ", "so ", "and now "}) + body +
             r.pick(Words{"", " okay", ", that's it", ", good", " for me"});
      break;
  }
  if (r.chance(st.filler)) {
    const bool other = held || (st.held_out && r.chance(0.5));
    const std::string f = r.pick(other ? (st.blind ? kBlindFillers : kHeldFillers) : kFillers);
    body = r.chance(0.7) ? f + ", " + body : body + ", " + f;
  }
  return body;
}

std::string polish(std::string s, const LeaderStyle& st, core::SplitMix64& r) {
  // Whisper-like transcripts: sometimes a capital and a full stop.
  if (st.reg != Register::Terse && r.chance(0.5) && !s.empty()) {
    s[0] = char(std::toupper(static_cast<unsigned char>(s[0])));
    s += r.chance(0.8) ? "." : "!";
  }
  return s;
}

LeaderStyle make(const char* name, Register reg, double words, double filler, std::vector<double> units,
                 double unitless, double implicit, double vague, double sequence, bool held) {
  LeaderStyle s;
  s.name = name;
  s.reg = reg;
  s.word_numbers = words;
  s.filler = filler;
  for (int i = 0; i < 4; ++i) s.unit_weights[i] = units[std::size_t(i)];
  s.unitless = unitless;
  s.implicit = implicit;
  s.vague = vague;
  s.sequence = sequence;
  s.held_out = held;
  s.compositional = held ? 0.0 : 0.6;
  return s;
}

}  // namespace

std::vector<LeaderStyle> trainingLeaders() {
  using R = Register;
  return {
      make("train-leader-00-terse-digits", R::Terse, 0.05, 0.0, {1, 0, 0, 0}, 0.3, 0.02, 0.05, 0.05, false),
      make("train-leader-01-terse-words", R::Terse, 0.8, 0.0, {1, 0.2, 0, 0}, 0.2, 0.02, 0.1, 0.05, false),
      make("train-leader-02-plain", R::Plain, 0.3, 0.05, {1, 0.1, 0, 0}, 0.05, 0.05, 0.1, 0.1, false),
      make("train-leader-03-plain-feet", R::Plain, 0.5, 0.05, {0.3, 0, 1, 0.2}, 0.0, 0.05, 0.1, 0.1, false),
      make("train-leader-04-polite", R::Polite, 0.3, 0.05, {1, 0.2, 0, 0}, 0.0, 0.05, 0.1, 0.1, false),
      make("train-leader-05-polite-words-cm", R::Polite, 0.7, 0.1, {0.5, 1, 0, 0}, 0.0, 0.05, 0.1, 0.1, false),
      make("train-leader-06-chatty", R::Chatty, 0.4, 0.4, {1, 0.1, 0.1, 0}, 0.0, 0.1, 0.15, 0.15, false),
      make("train-leader-07-chatty-imperial", R::Chatty, 0.5, 0.3, {0.2, 0, 1, 0.4}, 0.0, 0.1, 0.15, 0.1, false),
      make("train-leader-08-implicit", R::Plain, 0.4, 0.1, {1, 0.1, 0, 0}, 0.0, 0.5, 0.05, 0.05, false),
      make("train-leader-09-implicit-chatty", R::Chatty, 0.6, 0.3, {1, 0, 0.3, 0}, 0.0, 0.4, 0.1, 0.1, false),
      make("train-leader-10-mixed-units", R::Plain, 0.3, 0.1, {1, 1, 1, 1}, 0.1, 0.05, 0.1, 0.1, false),
      make("train-leader-11-sequences", R::Plain, 0.3, 0.05, {1, 0.2, 0, 0}, 0.0, 0.05, 0.1, 0.4, false),
      make("train-leader-12-vague", R::Chatty, 0.5, 0.2, {1, 0, 0, 0}, 0.0, 0.05, 0.4, 0.1, false),
      make("train-leader-13-hesitant", R::Plain, 0.4, 0.6, {1, 0.3, 0.2, 0}, 0.05, 0.1, 0.15, 0.1, false),
  };
}

std::vector<LeaderStyle> testLeaders() {
  using R = Register;
  return {
      make("test-leader-00-terse", R::Terse, 0.2, 0.0, {1, 0.3, 0, 0}, 0.2, 0.05, 0.1, 0.05, true),
      make("test-leader-01-plain-words", R::Plain, 0.9, 0.1, {1, 0, 0, 0}, 0.0, 0.05, 0.1, 0.1, true),
      make("test-leader-02-polite-feet", R::Polite, 0.4, 0.1, {0.2, 0, 1, 0.3}, 0.0, 0.05, 0.1, 0.1, true),
      make("test-leader-03-chatty", R::Chatty, 0.5, 0.5, {1, 0.2, 0, 0}, 0.0, 0.1, 0.15, 0.15, true),
      make("test-leader-04-implicit", R::Plain, 0.3, 0.1, {1, 0, 0.2, 0}, 0.0, 0.5, 0.05, 0.05, true),
      make("test-leader-05-cm", R::Plain, 0.4, 0.1, {0.3, 1, 0, 0.2}, 0.0, 0.05, 0.1, 0.1, true),
      make("test-leader-06-sequences", R::Polite, 0.3, 0.1, {1, 0, 0, 0}, 0.0, 0.05, 0.1, 0.4, true),
      make("test-leader-07-vague", R::Chatty, 0.6, 0.3, {1, 0.1, 0.1, 0}, 0.0, 0.1, 0.4, 0.1, true),
      make("test-leader-08-mixed", R::Plain, 0.5, 0.2, {1, 1, 1, 1}, 0.1, 0.1, 0.1, 0.1, true),
      make("test-leader-09-hesitant", R::Chatty, 0.3, 0.7, {1, 0, 0, 0}, 0.0, 0.1, 0.1, 0.1, true),
  };
}

std::vector<LeaderStyle> blindLeaders() {
  std::vector<LeaderStyle> leaders = testLeaders();
  for (auto& l : leaders) {
    l.name.replace(0, 4, "blind");  // "test-leader-03-chatty" -> "blind-leader-03-chatty"
    l.blind = true;
  }
  return leaders;
}

const std::vector<std::string>& heldOutWords() {
  return heldOutList();
}

const std::vector<std::string>& blindWords() {
  return blindList();
}

std::string numberInDigits(double v) {
  return text::numberInDigits(v, 2);
}

std::string numberInWords(double v, int variant) {
  if (!(v >= 0) || v >= 1000) throw std::invalid_argument("dlm::synthetic::numberInWords: needs 0 <= value < 1000");
  text::NumberWording wording;
  wording.a_hundred = variant % 2 == 0;
  wording.with_and = variant % 3 != 2;
  wording.and_a_half = variant % 2 == 0;
  return text::numberInWords(v, wording);
}

std::string speak(const Directive& d, const LeaderStyle& st, std::uint64_t seed) {
  if (d.steps.empty()) throw std::invalid_argument("dlm::synthetic::speak: empty directive");
  // Test and blind styles never reach the composer (nor draw for it): their bytes are frozen.
  if (!st.held_out && st.compositional > 0) {
    core::SplitMix64 choose(seed ^ 0xC0B0C0B0ull);
    if (choose.chance(st.compositional))
      if (auto said = detail::compose(d, st, seed)) return *said;
  }
  core::SplitMix64 r = makeRng(seed);
  std::string body;
  for (std::size_t i = 0; i < d.steps.size(); ++i) {
    const bool held = st.held_out && r.chance(0.6);
    const Ctx c{st, r, held ? (st.blind ? kBlind : kHeld) : kTrain, held};
    if (i > 0) body += r.pick(Words{" then ", " and then ", ", then ", " after that ", ", after that, ", " and "});
    body += stepPhrase(d.steps[i], c);
  }
  return polish(wrap(body, imperative(d.steps.front()), st, r), st, r);
}

double chooseDistance(double rough, const LeaderStyle& st, std::uint64_t seed) {
  core::SplitMix64 r = makeRng(seed);
  double total = 0;
  for (double w : st.unit_weights) total += w;
  double x = r.uniform() * total;
  int unit = 0;
  for (; unit < 3; ++unit)
    if ((x -= st.unit_weights[unit]) < 0) break;
  double d;
  switch (unit) {
    case kCm:
      d = rough < 2.5 ? std::round(rough * 10) / 10 : std::round(rough * 2) / 2;
      break;
    case kFt:
      d = std::max(1.0, std::round(rough / kFoot)) * kFoot;
      break;
    case kIn:
      d = rough < 1.0 ? std::max(10.0, std::round(rough / kInch)) * kInch : std::round(rough / kFoot) * kFoot;
      break;
    default:
      d = rough < 1.0 && r.chance(0.3) ? std::round(rough * 4) / 4 : std::round(rough * 2) / 2;
      break;
  }
  return std::max(d, 0.1);
}

double chooseAngle(double rough, const LeaderStyle&, std::uint64_t seed) {
  core::SplitMix64 r = makeRng(seed);
  const double deg = std::abs(rough) * 180.0 / kPi;
  double q = deg < 30 && r.chance(0.5) ? std::round(deg / 5) * 5 : std::round(deg / 15) * 15;
  q = std::clamp(q, 10.0, 180.0);
  return q * kPi / 180.0;
}

}  // namespace s2t::dlm::synthetic
