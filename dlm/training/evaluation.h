#pragma once
// The paper's accuracy metrics for the DLM on a held-out test set, measured
// against ../shared/COMMANDS.md and the test pair's demonstration:
//   SR    success rate: the consensus trajectory's final position within
//         `success_radius` (10 cm) of the COMMANDS.md final pose;
//   RMSE  root mean squared position error (cm) of the consensus against the
//         demonstration, pose by pose over the horizon (a trajectory cut by
//         ATLD holds its final pose for the rest of the horizon);
//   MAOE  mean absolute orientation error (deg), pose by pose, likewise;
//   time  median wall time of one sample() call (ms), K samples.
// Beside the paper's SR, a pose success rate: the final position within the
// radius *and* the final heading within `heading_tolerance` of the COMMANDS.md
// pose. SR alone cannot see a turn's angle (a turn in place always ends where
// it started), so a 15-degree turn made as 90 counts as a success there.
// A command the model refuses counts as a failure that never moved.
// Breakdowns: on a dataset, the pose SR by the directive's largest translation
// and by its number of steps; on a command set (command_set.h, no
// demonstration, so no RMSE or MAOE), the SRs by the rows' kind and parts.
// Corruptions are seeded by the command's index, so the same options corrupt
// the same command the same way in every run; kPaperMixedSpeaker takes its
// other speaker's words from the rest of the set being evaluated.
// With EvaluationOptions::motion_measures, the measures of motion_measures.h beside them, for
// every command answered (refusals are left out there: the SRs count them): the consensus's
// shape distance to the nearest of the held-out drivers' demonstrations of the true directive,
// and on the style directives the share of arcing samples against the demonstrations' share.
// evaluateSampler() scores any answerer (a baseline, baseline.h) the same way as the model.
// Pure reporting; the model is only read.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dlm/model/directive_model.h"
#include "dlm/synthetic/corruption.h"
#include "dlm/synthetic/dataset.h"
#include "dlm/training/command_set.h"

namespace s2t::dlm::training {

struct EvaluationOptions {
  model::SampleOptions sampling;  ///< K, DDIM steps, eta, ATLD; the seed is per command
  std::uint64_t seed = 1;         ///< command i samples with seed + i
  std::size_t limit = 0;          ///< first N utterances (0: all)
  std::size_t stride = 1;         ///< every n-th utterance, for spread-out slices
  double success_radius = 0.10;   ///< m
  double heading_tolerance = 10.0 * 3.14159265358979323846 / 180.0;  ///< rad, for the pose success rate only
  std::optional<synthetic::CorruptionKind> corruption;  ///< corrupt each command first (seeded by its index)
  bool motion_measures = false;                         ///< also the shape and style measures (motion_measures.h)
};

/// One evaluated command.
struct CommandResult {
  std::size_t utterance = 0;       ///< index in the test set
  std::string text;                ///< as given to the model (after corruption, if any)
  std::string standardized;        ///< what the model saw ("" when refused)
  geometry::Pose2 expected;        ///< COMMANDS.md final pose
  geometry::Pose2 reached;         ///< final pose of the consensus
  double final_error = 0;          ///< m
  bool success = false;            ///< final_error within the success radius
  double final_heading_error = 0;  ///< rad, |wrapped| difference of the final headings
  bool pose_success = false;       ///< success, and the final heading within the tolerance
  double rmse_cm = 0;
  double maoe_deg = 0;
  double shape_cm = -1;        ///< motion measures: to the nearest held-out demonstration; -1 when not measured
  double arc_share = -1;       ///< motion measures on a style directive: share of arcing samples; -1 otherwise
  double demo_arc_share = -1;  ///< the same for the held-out demonstrations
};

/// One row of a breakdown: the commands whose directive (or row) falls in `bin`.
struct BinResult {
  std::string bin;  ///< "0-2" (m), "turn/stop", "2" (steps), a command set's kind, ...
  std::size_t commands = 0;
  std::size_t refused = 0;
  std::size_t successes = 0;       ///< position within the radius
  std::size_t pose_successes = 0;  ///< and heading within the tolerance
  double success_rate = 0;         ///< fraction; 0 for an empty bin
  double pose_success_rate = 0;    ///< fraction; 0 for an empty bin
  /// Mean per-trajectory RMSE (cm) and MAOE (deg) of the bin's commands against their
  /// demonstrations, as EvaluationResult's; -1 where none is scored (a command set has no
  /// demonstration) or the bin is empty.
  double rmse_cm = -1;
  double maoe_deg = -1;
};

/// The magnitude bin of a directive: its largest translation in (0, 2], (2, 4], (4, 6], (6, 9]
/// or above 9 m ("0-2" ... "9-12"; the conventions stop at 12 m, so a larger one is counted in
/// "9-12"), or "turn/stop" when no step translates.
std::string magnitudeBin(const synthetic::Directive& directive);
/// The bins of magnitudeBin(), in table order.
const std::vector<std::string>& magnitudeBins();
/// The step-count bin of a directive: "1", "2" or "3+".
std::string stepsBin(const synthetic::Directive& directive);
/// The bins of stepsBin(), in table order.
const std::vector<std::string>& stepsBins();

/// The motion measures over a set (EvaluationOptions::motion_measures).
struct MotionMeasures {
  std::size_t commands = 0;        ///< answered commands measured for shape
  double shape_cm = 0;             ///< mean shape distance of the consensus to the nearest held-out demonstration
  std::size_t style_commands = 0;  ///< of them, style directives (motion_measures.h)
  double arc_share = 0;            ///< mean share of arcing samples among those with a style
  double demo_arc_share = 0;       ///< the same for the held-out demonstrations
  double style_gap = 0;            ///< mean |arc_share - demo_arc_share| per command (0: the demonstrations' mix)
  double both_styles = 0;          ///< fraction of style commands whose K samples hold both styles
};

struct EvaluationResult {
  std::size_t commands = 0;
  std::size_t refused = 0;       ///< not a motion, or empty, by the model's standardization
  double success_rate = 0;       ///< fraction in [0, 1]
  double pose_success_rate = 0;  ///< fraction in [0, 1]: position and heading
  double rmse_cm = 0;            ///< mean over commands of the per-trajectory RMSE
  double maoe_deg = 0;           ///< mean over commands of the per-trajectory MAOE
  double median_final_error_cm = 0;
  double median_inference_ms = 0;
  double p95_inference_ms = 0;
  std::vector<CommandResult> per_command;  ///< every command, in test order
  std::vector<BinResult> by_magnitude;     ///< every magnitudeBins() entry, empty ones too
  std::vector<BinResult> by_steps;         ///< every stepsBins() entry, empty ones too
  MotionMeasures motion;                   ///< when asked for
};

/// One evaluated row of a command set.
struct CommandSetEntry {
  std::size_t row = 0;       ///< index in CommandSet::cases
  std::size_t line = 0;      ///< its line in the file
  std::string text;          ///< as given to the model (after corruption, if any)
  std::string standardized;  ///< what the model saw ("" when refused)
  std::string kind;
  int parts = 1;
  bool refused = false;
  geometry::Pose2 expected;  ///< the row's pose
  geometry::Pose2 reached;   ///< final pose of the consensus (the origin when refused)
  double final_error = 0;    ///< m
  bool success = false;
  double final_heading_error = 0;  ///< rad, wrapped
  bool pose_success = false;
};

struct CommandSetResult {
  std::size_t commands = 0;
  std::size_t refused = 0;
  double success_rate = 0;
  double pose_success_rate = 0;
  double median_final_error_cm = 0;
  double median_inference_ms = 0;
  double p95_inference_ms = 0;
  std::vector<CommandSetEntry> per_command;  ///< in file order
  std::vector<BinResult> by_kind;            ///< kinds in order of first appearance
  std::vector<BinResult> by_parts;           ///< parts ascending ("1", "2", ...)
};

/// Scores the model's consensus final pose on each row of `set`: row i samples with
/// options.seed + i (K = options.sampling.samples); limit, stride, radius, tolerance and
/// corruption as for evaluate().
CommandSetResult evaluateCommandSet(const model::DirectiveModel& model, const CommandSet& set,
                                    const EvaluationOptions& options = {},
                                    const std::function<void(double)>& progress = {});

/// Evaluates the model on utterances of `test`. `progress` gets the fraction done.
EvaluationResult evaluate(const model::DirectiveModel& model, const synthetic::Dataset& test,
                          const EvaluationOptions& options = {}, const std::function<void(double)>& progress = {});

/// What answers a command: K samples (options.samples) from options.seed, as DirectiveModel::sample().
using Sampler = std::function<model::MotionSamples(const std::string& text, const model::SampleOptions& options)>;

/// evaluate() for any answerer: command i answers with options.sampling and seed options.seed + i.
EvaluationResult evaluateSampler(const Sampler& sampler, const synthetic::Dataset& test,
                                 const EvaluationOptions& options = {},
                                 const std::function<void(double)>& progress = {});

/// The same metrics for a "model" that reads every command perfectly and knows the training
/// drivers: its consensus is that of `demos_per_driver` demonstrations of the test pair's true
/// directive by each training driver (dlm/driver.h), each with its own noise. Against unseen
/// drivers, its RMSE and MAOE are the floor of a model trained on these drivers: what is left is
/// the drivers' own timing and subjective error, which no text tells. The time is zero.
/// Throws std::invalid_argument for demos_per_driver < 1.
EvaluationResult evaluateDriverFloor(const synthetic::Dataset& test, const EvaluationOptions& options = {},
                                     int demos_per_driver = 3, const std::function<void(double)>& progress = {});

/// The consensus trajectory padded (or cut) to `horizon` poses by holding its final pose.
geometry::Path2 holdToHorizon(const geometry::Path2& trajectory, std::size_t horizon);

}  // namespace s2t::dlm::training
