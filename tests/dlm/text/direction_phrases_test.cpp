// The standardizer's direction grammar (src/direction_phrases.h): every way of
// saying a diagonal, a turn or a hold comes out in one canonical wording.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dlm/text/shared_standardizer.h"
#include "dlm/text/standardizer.h"

namespace s2t::dlm::text {
namespace {

using test_support::standardizer;

TEST(Standardizer, DiagonalsHaveOneWording) {
  for (const char* said : {"go 2 m back and to the left diagonally", "go 2 m diagonally back to the left",
                           "go back-left 2 m", "go 2 m to the back left", "go diagonally back left 2 m",
                           "go 2 m back and left", "go diagonally 2 m back left"}) {
    const auto r = standardizer().standardize(said);
    EXPECT_TRUE(r.text == "move <num> m diagonally back left" || r.text == "move diagonally back left <num> m")
        << said << " -> " << r.text;
    ASSERT_EQ(r.slots.size(), 1u) << said;
    EXPECT_DOUBLE_EQ(r.slots[0].value, 2.0);
  }
  // 45 degrees to the front restates the diagonal: its number goes, the distance stays.
  const auto at = standardizer().standardize("roll 75 cm at forty five degrees to the front right");
  EXPECT_EQ(at.text, "move <num> m diagonally forward right");
  ASSERT_EQ(at.slots.size(), 1u);
  EXPECT_NEAR(at.slots[0].value, 0.75, 1e-12);
  // Another angle is not a diagonal: it stays said.
  const auto thirty = standardizer().standardize("go 1 m at 30 degrees to the front right");
  EXPECT_EQ(thirty.slots.size(), 2u) << thirty.text;
  // "in front of you" is a place, not a diagonal; a sequence keeps its parts.
  EXPECT_EQ(standardizer().standardize("I'm 2 m in front of you").text, "i am <num> m in front of you");
  // A diagonal with neither front nor back goes forward (COMMANDS.md's "forward-left").
  EXPECT_EQ(standardizer().standardize("move diagonally left 2 m").text, "move diagonally forward left <num> m");
  EXPECT_EQ(standardizer().standardize("go diagonally to the right").text, "move diagonally forward right");
  EXPECT_EQ(standardizer().standardize("go diagonally back left").text, "move diagonally back left");
  // A spin with no angle is a quarter turn to its side; clockwise is the right.
  EXPECT_EQ(standardizer().standardize("turn counter clockwise").text, "turn left");
  EXPECT_EQ(standardizer().standardize("rotate clockwise").text, "turn right");
  // A turn's number without a unit is degrees.
  const auto bare = standardizer().standardize("rotate clockwise 90");
  EXPECT_EQ(bare.text, "turn clockwise <num> deg");
  ASSERT_EQ(bare.slots.size(), 1u);
  EXPECT_EQ(bare.slots[0].kind, QuantityKind::kAngle);
  EXPECT_NEAR(bare.slots[0].value, std::acos(0.0), 1e-12);
  EXPECT_EQ(standardizer().standardize("turn right 60 and go forward 5").text,
            "turn right <num> deg then move forward <num> m");
  // A motion whose only number is an angle turns in place.
  EXPECT_EQ(standardizer().standardize("move left 75 degrees").text, "turn left <num> deg");
  EXPECT_EQ(standardizer().standardize("left 30 degrees").text, "turn left <num> deg");
  EXPECT_EQ(standardizer().standardize("move 2 m at 30 degrees to the left").text,
            "move <num> m at <num> deg to the left");
  // An angle said is the motion's: the forward diagonal only names the side.
  EXPECT_EQ(standardizer().standardize("head forward and to the right at forty degrees for 5 metres").text,
            "move <num> m at <num> deg to the right");
  EXPECT_EQ(standardizer().standardize("go 2 meters at a 60 degree angle to your right").text,
            "move <num> m at <num> deg to the right");
  EXPECT_EQ(standardizer().standardize("go 2 m at an angle of 30 degrees to the left").text,
            "move <num> m at <num> deg to the left");
  EXPECT_EQ(standardizer().standardize("go back 1 m then left 2 m").text, "move back <num> m then left <num> m");
}

TEST(Standardizer, TurnsAndHoldsHaveOneWording) {
  EXPECT_EQ(standardizer().standardize("pivot to your left").text, "turn left");
  EXPECT_EQ(standardizer().standardize("turn to the right").text, "turn right");
  EXPECT_EQ(standardizer().standardize("hang a left").text, "turn left");
  EXPECT_EQ(standardizer().standardize("take a right").text, "turn right");
  EXPECT_EQ(standardizer().standardize("make a left turn").text, "turn left");
  EXPECT_EQ(standardizer().standardize("swivel counterclockwise by 30 degrees").text,
            "turn counterclockwise <num> deg");
  EXPECT_EQ(standardizer().standardize("halt right now").text, "stop");
  EXPECT_EQ(standardizer().standardize("stop right there").text, "stop there");
  // "right" of a turn is a side, never the intensifier.
  EXPECT_EQ(standardizer().standardize("turn right now").text, "turn right");
  // Lateral moves and goal phrases.
  EXPECT_EQ(standardizer().standardize("scoot 1.5 m over to the right").text, "move <num> m to the right");
  EXPECT_EQ(standardizer().standardize("advance three meters straight on").text, "move <num> m forward");
  EXPECT_EQ(standardizer().standardize("my position is 2 m to your right").text, "i am <num> m to your right");
  EXPECT_EQ(standardizer().standardize("you'll find me 3 m at your back").text, "i am <num> m behind you");
  EXPECT_EQ(standardizer().standardize("nudge left").text, "slightly left");
}

// A distance with no unit is metres (COMMANDS.md); a bare number after the distance or after
// "at" is the angle said; a number that counts a noun is neither.
TEST(Standardizer, BareNumbersOfATranslationGetTheirUnits) {
  const auto right = standardizer().standardize("go right 9");
  EXPECT_EQ(right.text, "move right <num> m");
  ASSERT_EQ(right.slots.size(), 1u);
  EXPECT_EQ(right.slots[0].kind, QuantityKind::kDistance);
  EXPECT_DOUBLE_EQ(right.slots[0].value, 9.0);
  EXPECT_EQ(standardizer().standardize("the crate is 4 behind you").text, "the object is <num> m behind you");
  const auto angled = standardizer().standardize("roll 2 m at forty five to the front right");
  EXPECT_EQ(angled.text, "move <num> m diagonally forward right");
  const auto second = standardizer().standardize("go 1.2 m 25 right");
  EXPECT_EQ(second.text, "move <num> m at <num> deg to the right");
  ASSERT_EQ(second.slots.size(), 2u);
  EXPECT_EQ(second.slots[1].kind, QuantityKind::kAngle);
  EXPECT_NEAR(second.slots[1].value, 25.0 * std::acos(0.0) / 90.0, 1e-12);
  EXPECT_EQ(standardizer().standardize("take two steps forward").text, "take <num> step forward");
  // Over the 12 m a command may ask it stays a distance, refused downstream with its number.
  const auto far = standardizer().standardize("drive leftward 200");
  ASSERT_EQ(far.slots.size(), 1u);
  EXPECT_EQ(far.slots[0].kind, QuantityKind::kDistance);
  EXPECT_DOUBLE_EQ(far.slots[0].value, 200.0);
}

// One distance, one angle and one side say a translation at that angle in any order of words.
TEST(Standardizer, AngledTranslationsHaveOneWording) {
  for (const char* said : {"go 75 degrees to the right for 2 m", "move 2 m 75 deg right",
                           "go 2 m at 75 degrees to the right", "travel 2 m in a direction 75 degrees to the right",
                           "head off at 75 degrees right for 2 meters", "2 m at 75 degrees to your right"}) {
    const auto r = standardizer().standardize(said);
    EXPECT_EQ(r.text, "move <num> m at <num> deg to the right") << said;
    ASSERT_EQ(r.slots.size(), 2u) << said;
    EXPECT_DOUBLE_EQ(r.slots[0].value, 2.0) << said;
    EXPECT_NEAR(r.slots[1].value, 75.0 * std::acos(0.0) / 90.0, 1e-12) << said;
  }
  // At 45 degrees it is the diagonal.
  const auto diagonal = standardizer().standardize("head off at 45 degrees to the left for 8 meters");
  EXPECT_EQ(diagonal.text, "move <num> m diagonally forward left");
  ASSERT_EQ(diagonal.slots.size(), 1u);
  EXPECT_DOUBLE_EQ(diagonal.slots[0].value, 8.0);
  // A place, a rear and an angle past the side are not this: they keep their words.
  EXPECT_NE(standardizer().standardize("the door is 3 m away at 30 degrees to your left").text,
            "move <num> m at <num> deg to the left");
  EXPECT_NE(standardizer().standardize("go back 2 m at 30 degrees to the left").text,
            "move <num> m at <num> deg to the left");
  EXPECT_EQ(standardizer().standardize("go 2 m 120 degrees left").text, "move <num> m <num> deg left");
}

// "clockwise" has no sense but rotation: a command with one and no distance turns in place.
TEST(Standardizer, SpinWordsTurnWhateverTheVerb) {
  const auto bare = standardizer().standardize("clockwise a hundred twenty");
  EXPECT_EQ(bare.text, "turn clockwise <num> deg");
  ASSERT_EQ(bare.slots.size(), 1u);
  EXPECT_EQ(bare.slots[0].kind, QuantityKind::kAngle);
  EXPECT_EQ(standardizer().standardize("anticlockwise 45").text, "turn counterclockwise <num> deg");
  EXPECT_EQ(standardizer().standardize("go clockwise").text, "turn right");
  EXPECT_EQ(standardizer().standardize("move clockwise 2 meters").text, "move clockwise <num> m");
}

// The place at the listener's side is said as trained; "in place" adds nothing to a turn.
TEST(Standardizer, PlacesAtYourSideAndTurnsInPlaceHaveOneWording) {
  EXPECT_EQ(standardizer().standardize("left of you, nine metres").text, "on your left <num> m");
  EXPECT_EQ(standardizer().standardize("I'm to the right of you, 3 meters").text, "i am to your right <num> m");
  EXPECT_EQ(standardizer().standardize("the door is on the left of you 2 m").text, "the door is on your left <num> m");
  EXPECT_EQ(standardizer().standardize("I'm 2 m in front of you").text, "i am <num> m in front of you");
  EXPECT_EQ(standardizer().standardize("rotate in place 60 degrees counterclockwise").text,
            "turn <num> deg counterclockwise");
  EXPECT_EQ(standardizer().standardize("spin in place").text, "turn in place");  // nothing else said
}

// A diagonal said as a noun, or restated at 45 degrees after it, and a half turn said as a
// fraction or with the side it swings to, have the trained wordings.
TEST(Standardizer, DiagonalNounsAndHalfTurnsHaveOneWording) {
  EXPECT_EQ(standardizer().standardize("go 2 m on a diagonal to the right").text,
            "move <num> m diagonally forward right");
  EXPECT_EQ(standardizer().standardize("take the diagonal to the left for 4 meters").text,
            "move diagonally forward left for <num> m");
  const auto restated = standardizer().standardize("travel 6 m forward and to the left at a 45 degree angle");
  EXPECT_EQ(restated.text, "move <num> m diagonally forward left");
  ASSERT_EQ(restated.slots.size(), 1u);
  EXPECT_DOUBLE_EQ(restated.slots[0].value, 6.0);
  for (const char* said :
       {"rotate half a turn", "do a half turn", "make half a turn to the left", "turn around to the right",
        "spin around clockwise", "turn half a circle", "do a half rotation"})
    EXPECT_EQ(standardizer().standardize(said).text, "turn around") << said;
  // The adjective is the adverb too, with the article "the" as with "a".
  EXPECT_EQ(standardizer().standardize("go diagonal left 2 m").text, "move diagonally forward left <num> m");
  EXPECT_EQ(standardizer().standardize("drive two meters on the diagonal to your right").text,
            "move <num> m diagonally forward right");
}

// An angle from straight ahead is the angle of every translation: the reference adds nothing.
TEST(Standardizer, AnAngleFromStraightAheadIsTheAngleSaid) {
  EXPECT_EQ(standardizer().standardize("head 55 degrees right of straight ahead for 1.2 metres").text,
            "move <num> m at <num> deg to the right");
  EXPECT_EQ(standardizer().standardize("travel 5.5 m in a direction 15 degrees to the left of forward").text,
            "move <num> m at <num> deg to the left");
  // Beside an angle, a vague count of metres is the distance, with its slot.
  const auto vague = standardizer().standardize("go a couple metres at an angle of 40 degrees to your left");
  EXPECT_EQ(vague.text, "move <num> m at <num> deg to the left");
  ASSERT_EQ(vague.slots.size(), 2u);
  EXPECT_DOUBLE_EQ(vague.slots[0].value, 2.0);
}

// A turn to one side with only a distance ends where going that way ends; a small move with no
// direction goes forward; a said 45 deg restates a diagonal even without "at".
TEST(Standardizer, TurnsWithADistanceAndSmallMovesWithoutADirection) {
  EXPECT_EQ(standardizer().standardize("cut left, eight yards").text, "move left <num> m");
  EXPECT_EQ(standardizer().standardize("turn left 90 degrees").text, "turn left <num> deg");
  EXPECT_EQ(standardizer().standardize("advance slightly").text, "move forward a little");
  EXPECT_EQ(standardizer().standardize("move straight a bit").text, "move straight a bit");
  EXPECT_EQ(standardizer().standardize("forward-left diagonal, 45 degrees, 9.5 m").text,
            "diagonally forward left <num> m");
  EXPECT_EQ(standardizer().standardize("move forward and to the left, thirty degrees off straight ahead, 5 m").text,
            "move <num> m at <num> deg to the left");
  EXPECT_EQ(standardizer().standardize("turn right a quarter turn").text, "turn right <num> deg");
}

// Up is ahead for a robot on the floor, once "back up" is read as backing.
TEST(Standardizer, UpIsForwardWhenMoving) {
  EXPECT_EQ(standardizer().standardize("move up a bit").text, "move forward a bit");
  EXPECT_EQ(standardizer().standardize("go up and to the left diagonally 3 m").text,
            "move diagonally forward left <num> m");
  EXPECT_EQ(standardizer().standardize("back up 2 m").text, "move back <num> m");
}

// What a statement of place names is the goal: words describing it say nothing of where.
TEST(Standardizer, ThePlaceStatedHasATwoWordSubject) {
  EXPECT_EQ(standardizer().standardize("the person waiting for you is 2 m to your right").text,
            "the person is <num> m to your right");
  EXPECT_EQ(standardizer().standardize("the chair with the red cushion is 2 meters behind you").text,
            "the object is <num> m behind you");
  EXPECT_EQ(standardizer().standardize("your target is 6 m ahead").text, "the target is <num> m ahead");
  EXPECT_EQ(standardizer().standardize("my colleague sitting over there is 3 m to your right").text,
            "my person is <num> m to your right");
  // The speaker in the subject describes the place too; "where I want you" names a spot.
  EXPECT_EQ(standardizer().standardize("the spot I want you at is 4 m ahead").text, "the spot is <num> m ahead");
  EXPECT_EQ(standardizer().standardize("where I want you is 2 m to the left").text, "the spot is <num> m to the left");
  // A number or a direction in the subject keeps its words.
  EXPECT_EQ(standardizer().standardize("the door on the left is 2 m ahead").text.find("the door is"),
            std::string::npos);
}

// A number with a verb of holding and nothing of distance or angle is a time: the hold is the
// empty motion.
TEST(Standardizer, ANumberOfHoldingIsATime) {
  const auto r = standardizer().standardize("go forward 2 m, wait 5 seconds, then turn left");
  EXPECT_EQ(r.text, "move forward <num> m then wait then turn left");
  ASSERT_EQ(r.slots.size(), 1u);
  EXPECT_DOUBLE_EQ(r.slots[0].value, 2.0);
  EXPECT_EQ(standardizer().standardize("wait 5").text, "wait");
}

// A turn said as a noun, with or without a verb of doing, is the turn; "more" beside a distance
// adds nothing a part does not.
TEST(Standardizer, TurnNounsAndMoreOfADistance) {
  EXPECT_EQ(standardizer().standardize("make a turn to the left").text, "turn left");
  EXPECT_EQ(standardizer().standardize("make turn to left").text, "turn left");
  EXPECT_EQ(standardizer().standardize("go right 3 meters followed by a left turn").segments,
            (std::vector<std::string>{"move right <num> m", "turn left"}));
  EXPECT_EQ(standardizer().standardize("move to the left 3 meters followed by a u-turn").segments.back(),
            "turn around");
  EXPECT_EQ(standardizer().standardize("make a turn to the left side of seventy five degree").text,
            "turn left <num> deg");
  EXPECT_EQ(standardizer().standardize("turn right, then 3 m more").segments.back(), "<num> m");
  EXPECT_EQ(standardizer().standardize("go 2 more meters").text, "move <num> m");
}

// In a statement of place the rear is behind the listener, as the trained statements say; a
// motion "back" stays the reversing it is.
TEST(Standardizer, TheRearOfAPlaceIsBehindYou) {
  EXPECT_EQ(standardizer().standardize("the door is 3 meters back").text, "the door is <num> m behind you");
  EXPECT_EQ(standardizer().standardize("the door is 3 meters behind").text, "the door is <num> m behind you");
  EXPECT_EQ(standardizer().standardize("I'm 2 m back from you").text, "i am <num> m behind you");
  EXPECT_EQ(standardizer().standardize("the door is 4 m to the back").text, "the door is <num> m behind you");
  EXPECT_EQ(standardizer().standardize("I am behind you 3 m").text, "i am behind you <num> m");
  EXPECT_EQ(standardizer().standardize("go back 3 m").text, "move back <num> m");
}

TEST(Standardizer, AStatementOfPlaceSaysOnlyWhere) {
  const auto text = [](const char* said) { return standardizer().standardize(said).text; };
  // A "'s" before a place is "is"; a thing the goal stands at only names it.
  EXPECT_EQ(text("Grandma's at the table, two metres to your right."), "the person is <num> m to your right");
  EXPECT_EQ(text("the cart's 3 m behind you"), "the object is <num> m behind you");
  EXPECT_EQ(text("the robot's wheel is stuck"), text("the robot wheel is stuck"));
  // A direction before the thing's noun names it ("the back door ... ahead" went 6.2 m back).
  EXPECT_EQ(text("The back door is seven metres ahead of you."), "the door is <num> m ahead of you");
  EXPECT_EQ(text("the door on the left is 3 m ahead"), "the door on the left is <num> m ahead");
  // How the goal stands there, a determiner left out, a noun nobody knows.
  EXPECT_EQ(text("I am parked 2 m to your left"), "i am <num> m to your left");
  EXPECT_EQ(text("my friend is waiting 3 m to your left"), text("my friend is 3 m to your left"));
  EXPECT_EQ(text("Toilet is at your left, 5 meter."), "the object is on your left <num> m");
  EXPECT_EQ(text("Our group is waiting eight meters behind you."), "the target is <num> m behind you");
}

TEST(Standardizer, APlaceBehindAndToASideIsTheRearDiagonal) {
  for (const char* said : {"I'm behind you and to your left, about 4 metres", "my cart is behind you on the left, 4 m",
                           "come to me, I am behind you to the left, 4 m"})
    EXPECT_EQ(standardizer().standardize(said).text, "move diagonally back left <num> m") << said;
  EXPECT_EQ(standardizer().standardize("I am behind you, 4 m").text, "i am behind you <num> m");
  EXPECT_EQ(standardizer().standardize("I am in front of you and to your left, 4 m").text,
            "i am in front of you and to your left <num> m");
  // A motion said before it is no statement of place.
  EXPECT_NE(standardizer().standardize("go left 2 m, I am behind you").text, "move diagonally back left <num> m");
}

TEST(Standardizer, APlaceByTwoOffsetsIsTheTurnToFaceItAndTheDriveAhead) {
  // "2 m ahead and 1 to your left": 2.24 m at 26.6 deg to the left (the model went to 0.1 m as
  // said, up to 0.55 m off as the angled translation; the turn and the drive end within 5 cm).
  const auto r = standardizer().standardize("my desk is two meters ahead and one to your left");
  EXPECT_EQ(r.segments, (std::vector<std::string>{"turn left <num> deg", "move forward <num> m"}));
  ASSERT_EQ(r.slots.size(), 2u);
  EXPECT_NEAR(r.slots[0].value, std::atan2(1.0, 2.0), 1e-9);
  EXPECT_NEAR(r.slots[1].value, std::hypot(2.0, 1.0), 1e-9);
  EXPECT_EQ(standardizer().standardize("I'm 1 m to your right and 4 m ahead").segments.front(), "turn right <num> deg");
  EXPECT_EQ(standardizer().standardize("the door is 2 m ahead and 2 m to your left").text,
            "move <num> m diagonally forward left");
  // One offset, or a rear, or a motion said first: not this reading.
  EXPECT_EQ(standardizer().standardize("the door is 2 m ahead").text, "the door is <num> m ahead");
  EXPECT_EQ(standardizer().standardize("I'm up ahead of you four metres, and one metre over to your left.").text,
            "turn left <num> deg then move forward <num> m");  // each way before or after its number
  EXPECT_EQ(standardizer().standardize("go forward 2 m and left 1 m").segments.size(), 2u);
  // An offset said as a vague count of metres, "straight ahead", "off to your right".
  const auto vague = standardizer().standardize("I'm a couple of meters to your right and one yard behind you");
  ASSERT_EQ(vague.slots.size(), 2u);
  EXPECT_NEAR(vague.slots[0].value, std::atan2(2.0, -0.9144), 1e-9);
  EXPECT_NEAR(vague.slots[1].value, std::hypot(2.0, 0.9144), 1e-9);
  EXPECT_EQ(
      standardizer().standardize("The rack is three metres off to your right and three meters straight ahead").text,
      "move <num> m diagonally forward right");
  // Two offsets with no "and" between, and a way said before them that restates one.
  for (const char* said : {"I'm sitting 0.8m ahead of you, 1.2 meters to your left",
                           "im sitting zero point eight meters ahead of you one point two meters to your left"}) {
    const auto r = standardizer().standardize(said);
    ASSERT_EQ(r.slots.size(), 2u) << said;
    EXPECT_NEAR(r.slots[0].value, std::atan2(1.2, 0.8), 1e-9) << said;
  }
  const auto restated =
      standardizer().standardize("I'm behind you on the left: 0.5 m back, 1 and a half meters to the left");
  ASSERT_EQ(restated.slots.size(), 2u);
  EXPECT_NEAR(restated.slots[0].value, std::atan2(1.5, -0.5), 1e-9);
  EXPECT_EQ(standardizer().standardize("I'm behind you: 2 m ahead, 1 m to your left").segments.size(),
            1u);  // disagrees
  // A number said "by" its way or "away" from it is the way's said before it; "meet me" and a
  // place found in a sentence after talk.
  const auto by = standardizer().standardize("I'm in front of you by 0.8 meters and to your right by four meters.");
  ASSERT_EQ(by.slots.size(), 2u);
  EXPECT_NEAR(by.slots[0].value, std::atan2(4.0, 0.8), 1e-9);
  const auto away =
      standardizer().standardize("the wax pot is 3.5 meters ahead of you and on your left, 1/2 meters away");
  ASSERT_EQ(away.slots.size(), 2u);
  EXPECT_NEAR(away.slots[0].value, std::atan2(0.5, 3.5), 1e-9);
  const auto meet =
      standardizer().standardize("Meet me roughly 150 centimetres behind your back and 0.4 metres on your left");
  ASSERT_EQ(meet.slots.size(), 2u);
  EXPECT_NEAR(meet.slots[0].value, std::atan2(0.4, -1.5), 1e-9);
  EXPECT_EQ(standardizer()
                .standardize("i was just saying that these things are everywhere now anyway youll find the scale five "
                             "metres ahead of you and three meters to the write")
                .segments.front(),
            "turn right <num> deg");
}

TEST(Standardizer, ATranslationWiderOrFartherThanThePreciseOnesIsTheTurnToFaceItAndTheDrive) {
  // Trained angled translations lie 10-80 deg off straight ahead; 8 m at 84 deg ended 0.55 m off.
  const auto r = standardizer().standardize("I'm eight metres over to your right and 80 centimetres ahead");
  EXPECT_EQ(r.segments, (std::vector<std::string>{"turn right <num> deg", "move forward <num> m"}));
  ASSERT_EQ(r.slots.size(), 2u);
  EXPECT_NEAR(r.slots[0].value, std::atan2(8.0, 0.8), 1e-9);
  EXPECT_NEAR(r.slots[1].value, std::hypot(8.0, 0.8), 1e-9);
  EXPECT_EQ(standardizer().standardize("move 5 m at 85 degrees to the left").segments.size(), 2u);
  EXPECT_EQ(standardizer().standardize("move 5 m at 80 degrees to the left").text,
            "move <num> m at <num> deg to the left");
  // From 6 m the angled translation spreads (0.2 m at 8-11 m): the turn and the drive.
  const auto far = standardizer().standardize("head forward and to the right at forty degrees for 9 metres");
  EXPECT_EQ(far.segments, (std::vector<std::string>{"turn right <num> deg", "move forward <num> m"}));
  ASSERT_EQ(far.slots.size(), 2u);
  EXPECT_NEAR(far.slots[0].value, 40.0 * M_PI / 180.0, 1e-9);
  EXPECT_NEAR(far.slots[1].value, 9.0, 1e-9);
}

TEST(Standardizer, ATurnSaidAsANounWithItsAngleIsTheTurn) {
  const auto same = test_support::expectSameReading;
  same("make a 90 degree turn to the left", "turn left 90 degrees");  // it turned 82
  same("Do a 170-degree turn left", "turn left 170 degrees");         // 154
}

TEST(Standardizer, AnAngleSaidBeforeItsDistanceIsTheAngledTranslation) {
  const auto same = test_support::expectSameReading;
  same("Head forward at an angle of sixty degrees to the left, a metre and a half",
       "move 1.5 m at 60 degrees to the left");
  same("go forward at an angle of twenty five degrees to the right, five feet",
       "move 5 feet at 25 degrees to the right");
}

TEST(Standardizer, APlaceBehindByTwoOffsetsIsTheTurnToFaceItAndTheDrive) {
  // Past 90 deg no trained translation goes: the turn to face the place, then the drive there,
  // end in its pose (the model went 1 m wide).
  const auto r = standardizer().standardize("The tractor is two metres behind you and one metre to your right.");
  EXPECT_EQ(r.segments, (std::vector<std::string>{"turn right <num> deg", "move forward <num> m"}));
  ASSERT_EQ(r.slots.size(), 2u);
  EXPECT_NEAR(r.slots[0].value, std::atan2(1.0, -2.0), 1e-9);
  EXPECT_EQ(r.slots[0].kind, QuantityKind::kAngle);
  EXPECT_NEAR(r.slots[1].value, std::hypot(2.0, 1.0), 1e-9);
  EXPECT_EQ(standardizer().standardize("I'm six feet behind you and four feet to your left.").segments.front(),
            "turn left <num> deg");
  // Shouted without a subject, a place behind and to a side with one distance is the rear diagonal.
  EXPECT_EQ(standardizer().standardize("BEHIND YOU ON THE RIGHT! TWO METRES! THE PALLET! GET TO IT!").text,
            "move diagonally back right <num> m");
}

TEST(Standardizer, AMotionAlongAPathGoesAhead) {
  const auto text = [](const char* said) { return standardizer().standardize(said).text; };
  EXPECT_EQ(text("walk down the corridor 8 m"), "move forward <num> m");  // went 3.4 m
  EXPECT_EQ(text("Walk on down the platform, eight metres or so."), "move forward <num> m");
  EXPECT_EQ(text("go back down the hall 2 m"), "move back <num> m");
  // The side said first of a diagonal, and things said as one thing is.
  EXPECT_EQ(text("to the right diagonally 2 m"), "diagonally forward right <num> m");
  EXPECT_EQ(text("the chairs are on your right 3 m"), "the object is on your right <num> m");
}

TEST(Standardizer, APlaceAMotionLeadsToOnlyNamesIt) {
  const auto text = [](const char* said) { return standardizer().standardize(said).text; };
  EXPECT_EQ(text("Please move diagonally ahead-left ten metres toward the far corner."),
            "move diagonally forward left <num> m");
  EXPECT_EQ(text("go back 3 m to the door"), "move back <num> m");
  EXPECT_EQ(text("You go to back, four meter, please."), "move back <num> m");
  EXPECT_EQ(text("go forward 2 m to the left"), "move forward <num> m to the left");  // a direction: kept
  EXPECT_EQ(text("move to the door"), "move to the door");                            // no motion said before
  EXPECT_EQ(text("Cut diagonally ahead to the right, 8 metres."), "move diagonally forward right <num> m");
  EXPECT_EQ(text("Go forward and to the left at an angle, about two metres"), "move diagonally forward left <num> m");
}

}  // namespace
}  // namespace s2t::dlm::text
