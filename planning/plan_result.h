#pragma once
// What a plan call answers: a status a caller can branch on, the path, and
// everything that explains it (the DLM's prior and samples, the goal and
// whether it moved, the clearance, the timings).
//
// Frames and units: world frame of the map, metres and radians; headings are
// continuous along a path (not wrapped). Plain data.

#include <optional>
#include <string>
#include <vector>

#include "constraints/trajectory_projection.h"
#include "geometry/pose.h"

namespace s2t::planning {

/// How a plan ended. Only kOk, kGoalAdjusted and kDeadlineCut carry a path (hasPath()).
enum class PlanStatus {
  kOk,            ///< a verified collision-free path to the command's goal
  kGoalAdjusted,  ///< a verified path to the nearest free pose: the goal was not free (an obstacle, the area's edge)
  kNotAMotion,    ///< the command has no motion meaning (or is empty): nothing moves
  kStartInCollision,  ///< the robot's body at the start overlaps an obstacle
  kNoPath,            ///< no collision-free path to the goal (unreachable, or no free pose near it)
  kTimedOut,          ///< the deadline passed before a verified path was found
  kCancelled,         ///< the query's cancel flag (its StopCondition) was raised
  kBadMap,            ///< the map cannot be used (a program reports a map file's maps::MapError as this)
  kBadModel,          ///< no model, or it failed (a program reports a model file's ModelError as this)
  kBadRequest,        ///< a non-finite start, a start outside the map, a sample count outside [1, the model's limit]
  kBadAudio,          ///< the audio cannot be used (a program reports an audio file's speech::AudioError as this)
  kNoSpeech,          ///< a spoken query in which the recognizer found no words: nothing moves
  kAskToRepeat,       ///< a spoken query whose transcript is less sure than PlannerOptions::min_transcript_confidence
  /// The command goes to a place it names but does not place ("go to the kitchen", "come here"):
  /// the map has no names, so nothing moves and the error asks how far and which way.
  kAskWhere,
  /// A verified collision-free path, but the deadline stopped the projection before it
  /// converged: not the answer the same query (and seed) gets with time to finish. Not ok().
  kDeadlineCut,
};

/// Wall-clock milliseconds of each stage of one plan.
struct PlanTimings {
  double dlm_ms = 0;           ///< sampling the DLM (0 when the prior was given)
  double planning_ms = 0;      ///< OMPL (0 when the prior was free as it was)
  double optimization_ms = 0;  ///< Ipopt
  double verification_ms = 0;  ///< dense FCL checks
  double total_ms = 0;         ///< the whole call (not the map's building: a program reports that apart)
};

/// One part of a command as the DLM read it (a sequence has several, any other command one).
struct PlanPart {
  std::string standardized;  ///< the part's canonical text
  geometry::Pose2 goal;      ///< where the part's consensus ends (world frame in a PlanResult)
};

/// The answer of plan().
struct PlanResult {
  PlanStatus status = PlanStatus::kNoPath;
  std::string error;    ///< why, when not ok (empty when ok)
  std::string command;  ///< the text asked (for a spoken query, the transcript)
  /// For a spoken query (PlanQuery::heard): the recognizer's transcript and its confidence.
  std::optional<std::string> transcript;
  std::optional<double> transcript_confidence;
  std::string standardized;                ///< the canonical text the model saw
  std::vector<std::string> ignored_words;  ///< words of the command the model did not understand (dropped)
  std::vector<std::string> mapped_words;   ///< unknown words the model read by meaning ("amble -> move")
  std::vector<PlanPart> parts;             ///< the command's parts in order, each sampled on its own words
  geometry::Pose2 start;
  geometry::Pose2 goal;                  ///< where the path ends (the adjusted goal when goal_adjusted)
  geometry::Pose2 command_goal;          ///< where the DLM's consensus ends
  bool goal_adjusted = false;            ///< true when goal != command_goal because of an obstacle
  geometry::Path2 path;                  ///< the answer, start first; empty unless ok()
  geometry::Path2 prior;                 ///< the DLM's consensus in the world frame, start first
  std::vector<geometry::Path2> samples;  ///< the DLM's samples in the world frame, start first
  /// Least footprint clearance along the path (distance field), m: the distance to the nearest
  /// obstacle or the area's edge (a wall), so never more than the area allows.
  double min_clearance = 0;
  double safety_margin = 0;  ///< m, the margin asked for (PlannerOptions::safety_margin)
  /// True when every pose of the path densified at verify_step keeps the margin as ramped
  /// near the ends (safety_margin.h) within 1 mm; false when only a smaller one could be kept,
  /// and when there is no path.
  bool margin_met = false;
  bool prior_was_free = false;  ///< the consensus itself was the answer (no OMPL, no Ipopt)
  bool seeded = false;          ///< Ipopt started from the prior's seed (RobotFramePrior::seed); OMPL did not run
  /// The path is Ipopt's projection of the prior; false when it is the prior itself, or OMPL's
  /// path (or the seed) because no projection passed the dense check (a path the learnt motion
  /// did not shape).
  bool projected = false;
  constraints::ProjectionStatus projection = constraints::ProjectionStatus::kSolved;  ///< when Ipopt ran
  int optimizer_iterations = 0;  ///< Ipopt iterations (0 when it did not run)
  PlanTimings timings;
  /// What a caller should know about how the command was read, whatever the status: bytes
  /// that were not UTF-8 (replaced by U+FFFD in `command`), a command cut at the standardizer's
  /// or the tokenizer's limit. Empty when there is nothing to say.
  std::vector<std::string> warnings;

  /// True for kOk and kGoalAdjusted: `path` is verified collision-free.
  bool ok() const { return status == PlanStatus::kOk || status == PlanStatus::kGoalAdjusted; }
  /// True when `path` holds a verified collision-free path: ok(), or kDeadlineCut.
  bool hasPath() const { return ok() || status == PlanStatus::kDeadlineCut; }
};

/// "ok", "goal adjusted", "not a motion", "start in collision", "no path",
/// "timed out", "cancelled", "bad map", "bad model", "bad request", "bad audio", "no speech",
/// "ask to repeat", "ask where", "deadline cut".
std::string toString(PlanStatus status);

}  // namespace s2t::planning
