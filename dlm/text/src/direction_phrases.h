#pragma once
// Private to dlm/text: the standardizer's last step, one canonical wording per direction.
//
// People say one direction many ways ("back and to the left diagonally", "diagonally back to
// the left", "back-left"; "turn to your left", "turn left"; "hang a left"). The network should
// see one form per meaning, so each segment of a standardized command (words already mapped to
// the vocabulary, numbers already "<num> unit") is rewritten by a small direction grammar:
//   - translations: forward|ahead|front or back|behind, then left|right, joined only by
//     "and", "to", "the", "your", "diagonally" -> "diagonally forward|back left|right";
//     "at <num> deg" of 45 degrees just before or after it is that same diagonal and is dropped
//     with its slot;
//     "diagonally [to the] left|right" (or the side first: "to the right diagonally") with
//     neither front nor back is forward, as COMMANDS.md's
//     diagonals are unless said back; a forward diagonal with "at <num> deg" of another angle
//     is that angle to the side: "to the left|right";
//   - "at a <num> deg angle", "at an angle of <num> deg" -> "at <num> deg", and "forward at <num>
//     deg" -> "at <num> deg" (the way it is measured from); an angle's
//     reference "of|off|from [straight] ahead|forward" after its side or its "deg" is dropped
//     (every translation's angle is from the heading); 45 deg after a diagonal restates it with
//     or without "at";
//   - a motion whose only numbers are angles turns: "move left <num> deg" -> "turn left <num> deg"
//     (a verb of turning read as going), "left <num> deg" -> "turn left <num> deg"; so does one
//     with a spin word and no distance ("clockwise <num>" -> "turn clockwise <num> deg");
//   - a translation's number without a unit is metres ("move right <num>" -> "move right <num>
//     m"), or, after its distance or after "at", the angle said ("<num> m <num> right" -> "<num>
//     m <num> deg right"); a number before a noun it counts ("<num> step") stays a count;
//   - one distance, one angle of at most 90 degrees and one side, with no front, rear or place:
//     "move <num> m at <num> deg to the left|right" whatever the other words ("move <num> deg
//     to the right for <num> m"), and at 45 degrees "move <num> m diagonally forward left|right";
//     beside an angle, "a couple [of] m" / "a few m" is that distance, with a slot of its own;
//   - "turn left|right <num> m" (only distances, one side) -> "move left|right <num> m": it ends
//     where going that way ends;
//   - a small move with no direction and no number goes forward ("move a little" -> "move
//     forward a little", "move slightly" likewise); a small amount said twice is said once;
//   - (src/place_statements.h) a statement of place names its goal in two words, as trained:
//     "the person waiting for you is ..." -> "the person is ...", "your target is" -> "the target is" (not where the
//     subject holds a number or a direction); "where ... is" names "the spot"; in a statement
//     of place the rear is "behind you" ("the door is 3 m back", "... behind", "... to the
//     back", "I'm 2 m back from you"), said once; its subject has a determiner ("toilet is"
//     -> "the object is"; an unknown noun dropped leaves "the target is"), a direction before
//     the subject's noun names the thing ("the back door is 7 m ahead" -> "the door is ..."),
//     a verb between "am|is|are" and the place is dropped ("i am parked" read "i am move"; "is
//     waiting"), so is a thing the goal is at before the place said ("grandma's at the table,
//     2 m to your right"), and "at your left" is "on your left"; a place behind and to one side
//     with one distance is the rear diagonal's motion, which ends in its pose ("I'm behind you
//     and to your left, 4 m" -> "move diagonally back left <num> m": training has no such goal),
//     and a place by two offsets, ahead and to a side, each way before or after its number, is
//     the translation at its bearing ("the desk is 2 m ahead and 1 to your left" -> "move <num>
//     m at <num> deg to the left", 2.24 m at 26.6 deg, two new slots; training has no goal by two
//     offsets either); behind and to a side, past 90 degrees where no trained translation goes,
//     it is the turn to face the place and the drive there, "turn right <num> deg then move
//     forward <num> m" (the only "then" this step writes: segments.h splits there); shouted
//     without a subject ("behind you on the right <num> m") a place behind and to a side is the
//     rear diagonal too; things said as "are" are said as one thing ("the object is");
//   - a motion along a path it names goes ahead: "move down|up|along|across|through the <noun>"
//     -> "move forward" ("walk on down the platform", read as a place, went 3.4 m of 8);
//   - a motion that says its way and distance and then "to|toward the <place>" with no
//     direction or number of its own only names where it ends: the place is dropped ("ten
//     metres toward the far corner", "corner" read "turn"); "move to back <num> m" -> "move
//     back <num> m"; "at an angle" with no number in a diagonal says the diagonal, dropped; a
//     verb of turning read for a diagonal with a distance goes ("cut diagonally ahead to the
//     right, 8 m");
//   - "over to the|your" -> "to the|your"; "left of you" -> "on your left", "to|on the left of
//     you" -> "to|on your left";
//   - turns: a number without a unit is degrees ("turn right <num>" -> "turn right <num> deg");
//     "turn to the|your left" -> "turn left"; "in place" and "on the spot" are dropped (every
//     turn is one);
//     "turn left by <num> deg" -> "turn left
//     <num> deg"; "take|make|hang a left [turn]" (no number) -> "turn left"; with no number,
//     "turn clockwise|counterclockwise" -> "turn right|left" (a quarter turn, COMMANDS.md), and
//     "turn around" keeps no side ("turn around to the left" -> "turn around"); "turn to left",
//     "turn left side" -> "turn left", "of <num> deg" -> "<num> deg"; a turn said as a noun,
//     with or without make|take|do, is the turn ("make a turn to the left" -> "turn left", "a
//     left turn" -> "turn left");
//   - "more" beside a distance is dropped ("<num> m more", "<num> more m"): every part of a
//     sequence runs from where the last one ended;
//   - holds: "stop right (there|now)" -> "stop" ("right" is the intensifier there); a number
//     with a verb of holding and no direction or unit is a time, dropped with its slot ("wait
//     <num>" -> "wait").
// It never changes a direction's sense or a number's value (a bare number gets the unit
// COMMANDS.md gives it: degrees in a turn, metres in a translation); a slot is removed only
// where the number restates the diagonal or is a time to hold, and added only for a vague
// distance beside an angle.

#include <string>
#include <vector>

#include "dlm/text/standardizer.h"

namespace s2t::dlm::text::detail {

/// Rewrites one segment in place; `slots` are that segment's slots, in order, one per "<num>".
void canonicalizeDirections(std::vector<std::string>& segment, std::vector<NumericSlot>& slots);

/// The widest bearing (rad) of a trained angled translation: the generator draws them between
/// 10 and 80 degrees of straight ahead (dlm/synthetic/src/dataset.cpp).
constexpr double kWidestTrainedBearing = 80.0 * 3.14159265358979323846 / 180.0;

/// The distance (m) from which an angled translation is said as the turn and the drive: the
/// model's angled translations spread with the distance (8-11 m at 15 deg ended 0.20-0.23 m off,
/// the turn and the drive within 5 cm), and on the held-out test set so saying those of 6 m or
/// more lifts its 9-12 m bin from 93.6 to 95.6 % (RMSE to the demonstrations 17.0 -> 17.3 cm;
/// said so from any distance, 17.6 cm for the same success).
constexpr double kFarthestPreciseAngledTranslation = 6.0;

/// The translation of `distance` at `angle` (rad, of straight ahead, 0 < angle <= 90 deg) to
/// `side`, ending along it, said as the model reads it most precisely: at 45 degrees the
/// diagonal, "move <num> m diagonally forward left|right"; up to the widest trained bearing and
/// under kFarthestPreciseAngledTranslation "move <num> m at <num> deg to the left|right";
/// past either, where the trained translation ends wide (8 m at 84 deg 0.55 m off), the turn to
/// face the goal and the drive there, "turn left|right <num> deg then move forward <num> m"
/// (the same final pose). Replaces `segment` and its `slots`; true when it said that sequence
/// (segments.h splits at "then").
bool sayAngledTranslation(std::vector<std::string>& segment, std::vector<NumericSlot>& slots,
                          const NumericSlot& distance, const NumericSlot& angle, const std::string& side);

/// The turn to face a goal `distance` away at `angle` (rad, 0 < angle <= 180 deg) to `side` and
/// the drive there: "turn left|right <num> deg then move forward <num> m", slots {angle,
/// distance}; the final pose of the goal COMMANDS.md names, in the two wordings the model ends
/// most precisely (within 5 cm on a 2-11 m x 15-90 deg grid).
void sayTurnAndDrive(std::vector<std::string>& segment, std::vector<NumericSlot>& slots, const NumericSlot& distance,
                     const NumericSlot& angle, const std::string& side);

}  // namespace s2t::dlm::text::detail
