#pragma once
// A simulated person guiding the robot to a target the robot does not know.
//
// Contract: next() sees the robot's pose and the undisclosed target (world
// frame, metres, radians) and returns the one directive this person would say
// now, as text and as the Directive it means (dlm/directive.h), or nothing
// when the robot is within the success radius or the directive budget is
// spent. The person rounds like a person (dlm::synthetic::chooseDistance /
// chooseAngle), turns the robot first when the bearing is off by more than a
// miss they would accept, moves sideways or back for small corrections, never
// asks the robot to stop on or beside an obstacle they can see, and in
// the implicit mode says where they stand ("I'm on your left, three meters")
// instead of what to do. Words come from a leader style, by default one of the
// test leaders held out of training (dlm::synthetic::testLeaders()).
//
// Determinism: the words depend only on (style, seed, pose, target, number of
// directives said so far). Plain value; next() is const and thread-safe.
// Far targets are approached in stages (a long move stopping short, then an
// aimed short one), as the paper's participants did (3 to 4 directives).

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dlm/synthetic/directive.h"
#include "dlm/synthetic/leader.h"
#include "geometry/pose.h"
#include "maps/scenario.h"

namespace s2t::guidance {

/// How the person speaks: commands ("turn left 30 degrees") or, in the
/// implicit scenario, where they stand ("I'm behind you, 3 m").
enum class LeaderMode { kExplicit, kImplicit };

/// The person's habits.
struct LeaderOptions {
  dlm::synthetic::LeaderStyle style = dlm::synthetic::testLeaders().front();  ///< phrasing and rounding
  LeaderMode mode = LeaderMode::kExplicit;
  double success_radius = 0.5;  ///< m: the person is satisfied within this distance of the target
  int max_directives = 15;      ///< the person gives up after this many directives
  double max_step = 5.0;        ///< m: the longest single move the person asks for
  /// m: a lateral miss the person accepts rather than turning the robot first.
  double lateral_tolerance = 0.2;
  /// rad: below this bearing the person does not bother with a turn (small turns overshoot).
  double min_turn = 0.21;
  /// m: a target farther than this is approached in stages: the move stops `stage_short` m short,
  /// so that the last, aimed move is short and its angle error small.
  double stage_distance = 3.0;
  double stage_short = 1.0;  ///< m
  /// What the person sees of the room: they never ask the robot to stop within `keep_clear` m of
  /// an obstacle (they go all the way, or stop shorter, instead).
  std::vector<maps::Obstacle> obstacles;
  double keep_clear = 0.6;  ///< m, from the robot's centre to an obstacle's outline
  /// Relative 1-sigma error of the person's distance and bearing estimates (0: a perfect eye).
  double perception_noise = 0.0;
  /// Allow two-part commands ("turn left 45 degrees and go forward 3 m") with the style's probability.
  bool sequences = false;
  std::uint64_t seed = 0;  ///< same seed, same words
};

/// One thing the person says.
struct Utterance {
  std::string text;                     ///< what the robot hears
  dlm::synthetic::Directive directive;  ///< what the person means (ground truth, never shown to the planner)
};

class SimulatedLeader {
 public:
  explicit SimulatedLeader(LeaderOptions options = {});

  /// The next directive for a robot at `robot` seeking `target`, after
  /// `said_so_far` directives; nothing when satisfied or out of budget.
  std::optional<Utterance> next(const geometry::Pose2& robot, const Eigen::Vector2d& target, int said_so_far) const;

  /// True when the robot is within the success radius of the target.
  bool satisfied(const geometry::Pose2& robot, const Eigen::Vector2d& target) const;

  /// The directive alone (no words), for tests and tools.
  std::optional<dlm::synthetic::Directive> decide(const geometry::Pose2& robot, const Eigen::Vector2d& target,
                                                  int said_so_far) const;

  const LeaderOptions& options() const { return options_; }

 private:
  LeaderOptions options_;
};

}  // namespace s2t::guidance
