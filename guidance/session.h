#pragma once
// One guided session: a person gives one command after another, the planner
// (planning/planner.h, configured once per session) plans each from where the robot ended,
// the robot drives the path, and the executed path is checked by FCL.
//
// Contract: GuidedSession::command() takes the text a person said, plans it
// from the robot's current pose (its estimate of it, when it drives as a
// robot) on the map the robot has (no model: the leg's status is kBadModel and
// nothing moves), then drives the plan as ExecutionOptions say (execution.h):
// as planned (exactly by default; with `tracking_noise` > 0 the robot drifts
// away from it, seeded), or as a robot with tracking, noise, a range sensor and
// re-planning. The executed path is checked against the world (the truth, with
// every obstacle) with FCL at `check_step` (1 cm), and the robot moves to the
// executed path's end. The map the robot plans on is the world unless the
// session is given a map of its own (obstacles it has not seen yet are missing
// from it; its range sensor adds them as it drives). A
// command the planner cannot answer moves nothing. A collision ends the
// session: later commands are refused (they return a leg with status of the
// collision and no motion). runGuidedSession() is the same loop with a
// SimulatedLeader (simulated_leader.h) speaking, one target after another.
//
// Units and frames: world frame of the map, metres, radians, seconds; the
// planning time is wall-clock compute, the driving time is simulated at the
// robot's speed and turn rate. Ownership: the world and the model are shared,
// never copied. Thread-safety: one GuidedSession per thread; sessions may run
// in parallel over shared worlds and models. Determinism: the same seed and
// inputs give the same legs (plans run without a binding deadline by default).

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "guidance/execution.h"
#include "guidance/simulated_leader.h"
#include "planning/plan_result.h"
#include "planning/planner.h"
#include "planning/world.h"

namespace s2t::dlm::model {
class DirectiveModel;
}

namespace s2t::guidance {

/// How the robot plans and drives.
struct SessionOptions {
  double speed = 0.8;             ///< m/s, the robot's cruising speed
  double turn_rate = 1.0;         ///< rad/s, its turning speed in place
  double tracking_noise = 0.0;    ///< drift per metre travelled, 1 sigma (m/m and rad/m); 0: perfect tracking
  double check_step = 0.01;       ///< m, FCL check resolution of the executed path
  int samples = 16;               ///< K, DLM samples per plan
  double plan_timeout_s = 60.0;   ///< generous, so that timing never changes a plan
  planning::PlannerOptions plan;  ///< the planner's stage options
  ExecutionOptions execution;     ///< as planned (default) or as a robot drives
  std::uint64_t seed = 0;         ///< plans and tracking noise
};

/// One re-plan while driving a leg.
struct Replan {
  double time_s = 0;  ///< s of driving into the leg when it was made
  /// "strayed", "clearance" (the robot nearer an obstacle than planned), "obstacle ahead", "stopped"
  /// (the collision monitor braked the robot)
  std::string reason;
  geometry::Pose2 at;  ///< the estimated pose it was planned from
  planning::PlanStatus status = planning::PlanStatus::kNoPath;
  double latency_ms = 0;  ///< wall-clock of the re-plan call
  geometry::Path2 path;   ///< the new path (empty when it failed)
};

/// One command and what came of it.
struct Leg {
  std::string command;                          ///< as said (for a spoken command, the transcript)
  std::optional<double> transcript_confidence;  ///< set for a spoken command: the recognizer's confidence
  std::string standardized;                     ///< as the model read it
  std::vector<std::string> ignored_words;       ///< words of the command the model did not understand
  planning::PlanStatus status = planning::PlanStatus::kNoPath;
  std::size_t target = 0;       ///< which target the person was guiding to
  geometry::Pose2 start, end;   ///< the robot before and after
  geometry::Path2 planned;      ///< the planner's path (empty when it had none)
  geometry::Path2 executed;     ///< what the robot drove (empty when it did not move)
  bool collision = false;       ///< the executed path hit an obstacle (FCL)
  double planning_s = 0;        ///< wall-clock compute of the plan call (re-plans included)
  double driving_s = 0;         ///< simulated time to drive `executed`
  std::vector<Replan> replans;  ///< re-plans while driving (a robot's execution only)
  int stops = 0;                ///< times the collision monitor braked the robot (a robot's execution only)
  /// Least footprint clearance of the executed path in the world (the truth's distance field), m;
  /// +infinity when it did not move.
  double min_clearance = 0;
  double safety_margin = 0;  ///< m, the margin the plan was asked to keep
};

/// A finished session.
struct SessionResult {
  std::vector<Leg> legs;
  std::vector<double> target_errors;  ///< m, robot centre to each target when guidance to it ended
  std::vector<bool> reached;          ///< per target: within the success radius
  bool collision = false;             ///< some leg collided
  bool success = false;               ///< every target reached and no collision
  geometry::Pose2 final_pose;
  int replans = 0;           ///< over every leg
  int stops = 0;             ///< collision-monitor stops, over every leg
  double min_clearance = 0;  ///< m, least clearance of every executed path (+inf: none moved)

  int directives() const { return static_cast<int>(legs.size()); }  ///< commands said
  double meanError() const;                                         ///< m, mean of target_errors
  double planningSeconds() const;                                   ///< s, sum over legs
  double drivingSeconds() const;                                    ///< s, sum over legs
};

/// A session driven by commands given one at a time (a person at a prompt, or the loop below).
class GuidedSession {
 public:
  /// `world`: the truth every executed path is checked against. `map`: the OcTree the robot knows
  /// at the start (null: it knows the world's); it is copied, and grows with the range sensor's
  /// scans when the robot drives as a robot. Throws std::invalid_argument for a null world. A
  /// null model answers every command with kBadModel.
  GuidedSession(std::shared_ptr<const planning::World> world, std::shared_ptr<const dlm::model::DirectiveModel> model,
                const geometry::Pose2& start, SessionOptions options = {},
                std::shared_ptr<const octomap::OcTree> map = nullptr);
  ~GuidedSession();

  /// Plans, drives and checks one command (see the contract above). `heard`: the command was
  /// spoken (planning::PlanQuery::heard); a transcript too unsure is answered kAskToRepeat and
  /// the robot stays.
  const Leg& command(const std::string& text, std::size_t target = 0,
                     std::optional<planning::HeardCommand> heard = std::nullopt);

  /// Drives and checks a path planned elsewhere (a replay, another planner),
  /// starting wherever it starts; `label` is recorded as the leg's command.
  const Leg& follow(const geometry::Path2& planned, const std::string& label, std::size_t target = 0);

  /// The session so far, scored against `targets`: each target's error is the
  /// robot's distance to it when the first leg for a later target began, or now.
  SessionResult result(const std::vector<Eigen::Vector2d>& targets, double success_radius) const;

  const geometry::Pose2& pose() const { return pose_; }   ///< where the robot is now (the truth)
  bool collided() const { return collided_; }             ///< a leg hit an obstacle: the session is over
  const std::vector<Leg>& legs() const { return legs_; }  ///< every command so far
  const planning::World& world() const { return *world_; }
  /// The map the robot plans on now (the world's, or its own map grown by its scans).
  const planning::World& knownWorld() const;

 private:
  class Robot;  // the base, its estimate, its map and sensor (execution.h's kRobot)
  const Leg& record(Leg leg, const geometry::Path2& planned);
  const Leg& recordDriven(Leg leg, const planning::PlanResult& plan);
  geometry::Path2 drive(const geometry::Path2& planned, std::uint64_t seed) const;
  double drivingTime(const geometry::Path2& path) const;
  double clearanceOf(const geometry::Path2& executed) const;

  std::shared_ptr<const planning::World> world_;
  std::shared_ptr<const dlm::model::DirectiveModel> model_;
  SessionOptions options_;
  planning::Planner planner_;     ///< configured with the world, the model and options_.plan (as planned)
  std::unique_ptr<Robot> robot_;  ///< set when the robot drives as a robot
  geometry::Pose2 pose_;
  bool collided_ = false;
  std::vector<Leg> legs_;
};

/// The closed loop: a simulated leader (its options, the seed mixed per
/// target) guides the robot from `start` to each target in turn, with its
/// own directive budget per target; a collision ends the session. `map`: as
/// GuidedSession's.
SessionResult runGuidedSession(std::shared_ptr<const planning::World> world,
                               std::shared_ptr<const dlm::model::DirectiveModel> model, const geometry::Pose2& start,
                               const std::vector<Eigen::Vector2d>& targets, const LeaderOptions& leader,
                               const SessionOptions& options = {},
                               std::shared_ptr<const octomap::OcTree> map = nullptr);

}  // namespace s2t::guidance
