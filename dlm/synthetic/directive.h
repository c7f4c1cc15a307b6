#pragma once
// The structured intent of a spoken command: the label side of the data
// generator and the ground truth of evaluation (the model never sees it).
//
// Contract: a Directive is a non-empty list of Steps executed in order, each
// relative to the pose the previous one ended in (../shared/COMMANDS.md,
// "sequence"). Every Step stores its *resolved* magnitude in SI units
// (metres, radians), so "a couple of meters" is distance = 2 with
// Magnitude::Couple; the Magnitude only records how it was (or may be) said.
// Frames: REP-103 robot frame at the pose the command was given, x forward,
// y left, theta counter-clockwise. Plain values; all functions are pure and
// thread-safe.

#include <string>
#include <vector>

#include "geometry/pose.h"

namespace s2t::dlm::synthetic {

/// What kind of motion one step asks for (one row of COMMANDS.md each).
enum class Action {
  Stop,        ///< (0, 0, 0): an empty motion
  Forward,     ///< (D, 0, 0)
  Backward,    ///< (-D, 0, 0): reverse, heading unchanged
  Left,        ///< (0, D, +90 deg): turn to face left and go
  Right,       ///< (0, -D, -90 deg)
  Diagonal,    ///< D along `bearing`, heading along the motion
  Turn,        ///< (0, 0, angle) in place; + is left / counter-clockwise
  TurnAround,  ///< (0, 0, 180 deg)
  Goal,        ///< implicit goal: a place at `bearing`, `distance` away; go there, face the travel
};

/// How the magnitude of a step is (to be) expressed; the value is already resolved.
enum class Magnitude {
  Stated,    ///< a number with or without a unit ("3 meters", "turn left 30 degrees")
  Unstated,  ///< no magnitude: 1 m for translations, 90 deg for turns
  Small,     ///< "a little", "a bit": 0.5 m
  Slight,    ///< "slightly": a 15 deg turn
  Couple,    ///< "a couple of meters": 2 m
  Few,       ///< "a few meters": 3 m
};

/// One motion of a directive. Use the factory functions; they resolve values.
struct Step {
  Action action = Action::Stop;
  Magnitude magnitude = Magnitude::Stated;
  double distance = 0.0;         ///< metres, >= 0 (translations, diagonals, goals)
  double angle = 0.0;            ///< radians: Turn: signed rotation; Diagonal/Goal: bearing of the target (+ left)
  bool direction_stated = true;  ///< false for "move 2 meters" (no direction: forward)

  /// Translations along the four axes; `d` in metres.
  static Step forward(double d, Magnitude m = Magnitude::Stated);
  static Step backward(double d, Magnitude m = Magnitude::Stated);
  static Step left(double d, Magnitude m = Magnitude::Stated);
  static Step right(double d, Magnitude m = Magnitude::Stated);
  /// "Move 2 meters": a forward translation whose direction was not said.
  static Step undirected(double d);
  /// A translation whose magnitude is unsaid (1 m), small (0.5 m), a couple (2 m) or a few (3 m).
  static Step vague(Action translation, Magnitude m);
  /// Diagonal along `bearing` (rad, e.g. +pi/4 forward-left, -3pi/4 back-right).
  static Step diagonal(double d, double bearing, Magnitude m = Magnitude::Stated);
  /// Turn in place by `signed_angle` (rad, + = left). Unstated -> +-90 deg, Slight -> +-15 deg.
  static Step turn(double signed_angle, Magnitude m = Magnitude::Stated);
  static Step turnAround();
  static Step stop();
  /// An implicit goal: "I'm on your left, three meters" = goal(3, +pi/2).
  static Step goal(double d, double bearing);
};

/// A spoken command's intent: one step, or a sequence of steps.
struct Directive {
  std::vector<Step> steps;  ///< never empty for a valid directive

  Directive() = default;
  explicit Directive(Step s) : steps{s} {}
  explicit Directive(std::vector<Step> s) : steps(std::move(s)) {}
  bool isSequence() const { return steps.size() > 1; }
};

/// The resolved magnitude of a vague amount: 1, 0.5, 2, 3 m (Unstated, Small, Couple, Few).
double vagueDistance(Magnitude m);
/// The slight-turn angle (15 deg) and the unstated-turn angle (90 deg), radians.
double slightTurnAngle();
double defaultTurnAngle();

/// True for the actions that translate (Forward, Backward, Left, Right, Diagonal, Goal).
bool isTranslation(Action a);

/// The bearing (rad, + left) a step travels along, relative to its start
/// heading: 0 forward, +-pi/2 left/right, the step's angle for diagonals and
/// goals. Backward reverses along 0 and is not a bearing of travel.
double travelBearing(const Step& step);

/// The final pose of one step in the frame of its start (COMMANDS.md table).
geometry::Pose2 finalPose(const Step& step);

/// The end pose of each step of the directive, each composed on the previous
/// end (size == steps.size()); back() is the directive's final pose.
geometry::Path2 poseChain(const Directive& directive);

/// The final pose of the whole directive (origin for an empty directive).
geometry::Pose2 finalPose(const Directive& directive);

/// A short canonical description for logs and `dlm-dataset show`, e.g.
/// "left 3.00 m; turn -15.0 deg (slight)". Not for the model.
std::string describe(const Directive& directive);

/// A directive from a compact label spec, for tools and tests (not for
/// people's text): steps separated by ';', each "forward D", "backward D",
/// "left D", "right D", "diagonal D BEARING_DEG", "goal D BEARING_DEG",
/// "turn ANGLE_DEG" (+ left), "around", "stop"; D in metres. Throws
/// std::invalid_argument naming the part it cannot read.
Directive directiveFromSpec(const std::string& spec);

/// Names for logs and the binary format ("forward", "turn_around", ...).
const char* actionName(Action a);
const char* magnitudeName(Magnitude m);

}  // namespace s2t::dlm::synthetic
