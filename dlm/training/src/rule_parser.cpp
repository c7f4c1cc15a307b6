#include "dlm/training/rule_parser.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "dlm/model/command_parts.h"
#include "dlm/model/consensus.h"
#include "dlm/synthetic/demonstrator.h"
#include "dlm/training/src/baseline_file.h"

namespace s2t::dlm::training {
namespace {

using synthetic::Magnitude;
using synthetic::Step;
using text::QuantityKind;

constexpr double kPi = 3.14159265358979323846;

std::vector<std::string> wordsOf(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

/// The words of one part and what they contain: the rules ask "is there a ..." far more
/// often than "where", because word order varies with every leader.
struct PartWords {
  std::vector<std::string> words;
  bool has(const char* w) const { return std::find(words.begin(), words.end(), w) != words.end(); }
  bool hasAny(std::initializer_list<const char*> ws) const {
    return std::any_of(ws.begin(), ws.end(), [&](const char* w) { return has(w); });
  }
  bool front() const { return hasAny({"forward", "ahead", "straight", "front"}); }
  bool rear() const { return hasAny({"back", "behind", "backward"}); }
  /// +1 left, -1 right, 0 neither (the first said wins).
  int side() const {
    for (const std::string& w : words) {
      if (w == "left" || w == "counterclockwise") return 1;
      if (w == "right" || w == "clockwise") return -1;
    }
    return 0;
  }
  bool slight() const { return hasAny({"slightly", "bit", "little", "tad", "tiny", "small"}); }
};

/// The first slot of one of `kinds`.
const text::NumericSlot* firstSlot(const text::StandardizedCommand& part, std::initializer_list<QuantityKind> kinds) {
  for (const text::NumericSlot& s : part.slots)
    if (std::find(kinds.begin(), kinds.end(), s.kind) != kinds.end()) return &s;
  return nullptr;
}

/// A translation's magnitude: the distance said (a bare count is metres), else the vague words.
std::pair<double, Magnitude> distanceOf(const text::StandardizedCommand& part, const PartWords& w) {
  if (const text::NumericSlot* s = firstSlot(part, {QuantityKind::kDistance, QuantityKind::kCount}))
    return {s->value, Magnitude::Stated};
  if (w.slight()) return {synthetic::vagueDistance(Magnitude::Small), Magnitude::Small};
  if (w.has("couple")) return {synthetic::vagueDistance(Magnitude::Couple), Magnitude::Couple};
  if (w.hasAny({"few", "several"})) return {synthetic::vagueDistance(Magnitude::Few), Magnitude::Few};
  return {synthetic::vagueDistance(Magnitude::Unstated), Magnitude::Unstated};
}

/// The bearing of a place or a travel said with directions (+ left), 0 when none is said.
double bearingOf(const PartWords& w) {
  const int side = w.side();
  if (w.front() && side != 0) return side * kPi / 4;
  if (w.rear() && side != 0) return side * 3 * kPi / 4;
  if (side != 0) return side * kPi / 2;
  if (w.rear()) return kPi;
  return 0.0;
}

std::optional<Step> turnOf(const text::StandardizedCommand& part, const PartWords& w) {
  const int sign = w.side() == 0 ? 1 : w.side();
  if (const text::NumericSlot* a = firstSlot(part, {QuantityKind::kAngle})) return Step::turn(sign * a->value);
  if (const text::NumericSlot* n = firstSlot(part, {QuantityKind::kCount}))  // "rotate clockwise 90"
    return Step::turn(sign * n->value * kPi / 180);
  if (w.slight()) return Step::turn(sign * synthetic::slightTurnAngle(), Magnitude::Slight);
  return Step::turn(sign * synthetic::defaultTurnAngle(), Magnitude::Unstated);
}

bool isGoal(const PartWords& w) {
  return w.has("am") || w.has("is") || w.has("are") || (w.has("i") && !w.has("move"));
}

}  // namespace

std::optional<Step> parseRulePart(const text::StandardizedCommand& part) {
  const PartWords w{wordsOf(part.text)};
  if (w.words.empty()) return std::nullopt;
  const bool distance_said = firstSlot(part, {QuantityKind::kDistance}) != nullptr;
  if (w.hasAny({"stop", "stay", "wait", "hold"}) || (w.has("not") && w.has("move"))) return Step::stop();
  if (w.has("around") && !isGoal(w)) return Step::turnAround();
  if (isGoal(w)) {
    if (!distance_said && !firstSlot(part, {QuantityKind::kCount})) return std::nullopt;  // a place needs a distance
    return Step::goal(distanceOf(part, w).first, bearingOf(w));
  }
  if (w.words.front() == "turn" || w.words.front() == "face" || firstSlot(part, {QuantityKind::kAngle}))
    return turnOf(part, w);
  // "a bit to the left", "move a little to the right": a small amount to the side is a slight turn.
  if (w.side() != 0 && w.slight() && !distance_said && !w.front() && !w.rear())
    return Step::turn(w.side() * synthetic::slightTurnAngle(), Magnitude::Slight);
  if (!w.hasAny({"move", "come", "step", "return", "keep", "continue", "forward", "back", "left", "right", "straight",
                 "ahead", "diagonally", "behind"}) &&
      !distance_said)
    return std::nullopt;
  const auto [d, magnitude] = distanceOf(part, w);
  const int side = w.side();
  if (side != 0 && (w.front() || w.rear() || w.has("diagonally")))
    return Step::diagonal(d, w.rear() ? side * 3 * kPi / 4 : side * kPi / 4, magnitude);
  if (side > 0) return Step::left(d, magnitude);
  if (side < 0) return Step::right(d, magnitude);
  if (w.rear()) return Step::backward(d, magnitude);
  if (w.front()) return Step::forward(d, magnitude);
  return magnitude == Magnitude::Stated ? Step::undirected(d) : Step::forward(d, magnitude);
}

std::optional<synthetic::Directive> parseRuleCommand(std::string_view command, const text::Standardizer& standardizer) {
  const text::StandardizedCommand s = standardizer.standardize(command);
  if (!s.ok()) return std::nullopt;
  synthetic::Directive d;
  for (const text::StandardizedCommand& part : model::splitParts(s)) {
    const std::optional<Step> step = parseRulePart(part);
    if (!step) return std::nullopt;
    d.steps.push_back(*step);
  }
  if (d.steps.empty()) return std::nullopt;
  return d;
}

synthetic::DriverStyle ruleDriver() {
  synthetic::DriverStyle d;
  d.name = "rule-driver";
  d.top_speed = 0.85;  // the middle of every range of driver.cpp
  d.acceleration = 0.625;
  d.turn_rate = 1.15;
  d.turn_acceleration = 2.0;
  d.arc_threshold = 0.0;  // always turn in place, then go
  d.reaction_delay = 0.6;
  d.distance_spread = 0.0;  // no subjective error: exactly the convention's pose
  d.angle_spread = 0.0;
  return d;
}

RuleParserBaseline::RuleParserBaseline(int horizon, double time_step) : horizon_(horizon), time_step_(time_step) {
  if (horizon < 1 || !(time_step > 0)) throw std::invalid_argument("rule parser: horizon >= 1 and time_step > 0");
}

model::MotionSamples RuleParserBaseline::sample(std::string_view command, const model::SampleOptions& options) const {
  model::MotionSamples out;
  const text::StandardizedCommand s = standardizer_.standardize(command);
  out.standardized = s.text;
  out.ignored_words = s.unknown_words;
  const std::optional<synthetic::Directive> directive = parseRuleCommand(command, standardizer_);
  if (!directive) {
    out.status = s.status == text::StandardizeStatus::kEmpty ? model::MotionSamples::Status::kEmpty
                                                             : model::MotionSamples::Status::kNotAMotion;
    out.message = "no rule reads this command";
    return out;
  }
  synthetic::DemoConfig base;
  base.horizon = horizon_;
  base.time_step = time_step_;
  const synthetic::Demonstration demo =
      synthetic::demonstrate(*directive, ruleDriver(), 0, synthetic::demoConfigFor(*directive, base));
  out.status = model::MotionSamples::Status::kOk;
  out.consensus = demo.poses;
  out.spread.assign(demo.poses.size(), 0.0);
  out.samples.assign(static_cast<std::size_t>(std::max(1, options.samples)), demo.poses);
  out.parts.push_back({s.text, demo.poses.back(), demo.poses.size()});
  return out;
}

std::string RuleParserBaseline::describe() const {
  return "rule parser (no learning; canonical text -> COMMANDS.md directive, driven turn-then-go, H = " +
         std::to_string(horizon_) + ")";
}

void RuleParserBaseline::save(const std::string& path) const {
  BaselineFileWriter file(kind());
  file.header["horizon"] = horizon_;
  file.header["time_step"] = time_step_;
  file.write(path);
}

}  // namespace s2t::dlm::training
