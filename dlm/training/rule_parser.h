#pragma once
// The rule-parser baseline: what understanding alone gives. No learning.
//
// Contract
// - parseRulePart(): one part of a standardized command (model::splitParts(): canonical words
//   and its numeric slots, metres and radians) -> the COMMANDS.md step it names, or nothing
//   when its words fit no rule. The rules are COMMANDS.md's table read literally: hold words
//   ("stop", "stay", "wait", "hold", "not move") stop; "turn around" turns 180 deg; a turn
//   ("turn", "face", a side with "slightly"/"bit"/"little" and no distance) turns by its angle,
//   15 deg when slight, 90 deg otherwise, clockwise = right = negative; a goal ("i am", "the
//   object is", "... is": a place said, not a motion) goes there and faces the travel; the rest
//   translates: "diagonally forward/back left/right" along +-45 / +-135 deg, forward/back/left/
//   right, the first distance slot (a bare count is metres), "a little"/"a bit" 0.5 m,
//   "a couple" 2 m, "a few" 3 m, nothing said 1 m, no direction forward. A small amount to the
//   side with no distance is the slight turn (COMMANDS.md, "small amount to the side").
// - parseRuleCommand(): the whole text through the standardizer (the DLM's, default options)
//   and parseRulePart() on each part; nothing when the standardizer finds no motion or any
//   part fits no rule.
// - RuleParserBaseline::sample(): the parsed directive driven by one fixed driver who always
//   turns in place first and then goes (no arcs, no subjective error, the middle of the
//   drivers' speed ranges), sampled as the data are (synthetic::demonstrate, H poses at the
//   data's time step, stretched for long motions by demoConfigFor()); K copies of that one
//   path, its consensus the path itself. A command it cannot parse is refused (kNotAMotion).
// Pure functions; the baseline is immutable and thread-safe.

#include <optional>
#include <string_view>

#include "dlm/synthetic/directive.h"
#include "dlm/synthetic/driver.h"
#include "dlm/text/standardizer.h"
#include "dlm/training/baseline.h"

namespace s2t::dlm::training {

/// The step one part names (see the contract), or nothing.
std::optional<synthetic::Step> parseRulePart(const text::StandardizedCommand& part);

/// The directive a whole command names, or nothing.
std::optional<synthetic::Directive> parseRuleCommand(std::string_view command, const text::Standardizer& standardizer);

/// The fixed turn-then-go driver of the rule parser.
synthetic::DriverStyle ruleDriver();

class RuleParserBaseline : public Baseline {
 public:
  /// Trajectories of `horizon` poses at `time_step` seconds (the data's: 22 and 1).
  explicit RuleParserBaseline(int horizon = 22, double time_step = 1.0);

  BaselineKind kind() const override { return BaselineKind::kRuleParser; }
  model::MotionSamples sample(std::string_view command, const model::SampleOptions& options) const override;
  std::int64_t parameterCount() const override { return 0; }
  std::string describe() const override;
  void save(const std::string& path) const override;

  int horizon() const { return horizon_; }
  double timeStep() const { return time_step_; }

 private:
  int horizon_;
  double time_step_;
  text::Standardizer standardizer_;
};

}  // namespace s2t::dlm::training
