// A command cut into the parts of a sequence (src/segments.h): markers, "and" and commas that
// start a part, clauses that only point at a place, talk around the motion.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "dlm/text/shared_standardizer.h"
#include "dlm/text/standardizer.h"

namespace s2t::dlm::text {
namespace {

using test_support::standardizer;

TEST(Standardizer, SequencesAreSplitIntoSegments) {
  const auto r = standardizer().standardize("turn left and go forward two meters");
  ASSERT_EQ(r.segments.size(), 2u);
  EXPECT_EQ(r.segments[0], "turn left");
  EXPECT_EQ(r.segments[1], "move forward <num> m");
  ASSERT_EQ(r.slots.size(), 1u);
  EXPECT_EQ(r.slots[0].segment, 1u);

  const auto three = standardizer().standardize("go forward 2 m, then turn left after that stop");
  EXPECT_EQ(three.segments, (std::vector<std::string>{"move forward <num> m", "turn left", "stop"}));
  // A comma before a direction with its own number starts the next part, once the part has both.
  EXPECT_EQ(standardizer().standardize("forward 1, left 1, forward 1").segments,
            (std::vector<std::string>{"forward <num> m", "left <num> m", "forward <num> m"}));
  EXPECT_EQ(standardizer().standardize("I'm on your left, 3 meters away").segments.size(), 1u);
  EXPECT_EQ(standardizer().standardize("go forward 2 m, forward").segments.size(), 1u);
  // "and" inside a number or between two directions does not split.
  EXPECT_EQ(standardizer().standardize("go a hundred and twenty centimeters").segments.size(), 1u);
  EXPECT_EQ(standardizer().standardize("go forward two and a half meters").segments.size(), 1u);
}

TEST(Standardizer, AClauseThatOnlyPointsAtAPlaceIsReadWithIt) {
  EXPECT_EQ(standardizer().standardize("there's a chair 3 m behind you, go to it").segments,
            (std::vector<std::string>{"there is a object <num> m behind you move to it"}));
  EXPECT_EQ(standardizer().standardize("the dock is 2 meters ahead, then come here").segments.size(), 1u);
  EXPECT_EQ(standardizer().standardize("come here. I'm 2 m to your left").segments.size(), 1u);
  // "where" points at the place a relative clause names, as "here" does.
  EXPECT_EQ(standardizer().standardize("could you come to where I am? I'm 3 feet on your right").segments,
            (std::vector<std::string>{"come to where i am i am <num> m on your right"}));
  EXPECT_EQ(standardizer().standardize("stay where you are, then turn left").segments.size(), 2u);  // no going
  // A bare verb of going beside a part that says where the place is goes there.
  EXPECT_EQ(standardizer().standardize("I'm 3 meters to your left. Come.").segments.size(), 1u);
  EXPECT_EQ(standardizer().standardize("the elevator is 12 meters ahead, go").segments.size(), 1u);
  EXPECT_EQ(standardizer().standardize("turn left and go").segments.size(), 2u);
  // The first part too, when the next is said apart; a reason or a time beside the command is
  // a sentence of its own.
  EXPECT_EQ(standardizer().standardize("Coming through! Back up a meter!").text, "move back <num> m");
  EXPECT_EQ(standardizer().standardize("back up 2 meters because I'm trying to get past").text, "move back <num> m");
  EXPECT_EQ(standardizer().standardize("go right 7 meters while I finish this call").segments.front(),
            "move right <num> m");  // no place said
  // A pointing word with no verb of going is talk, dropped as before.
  EXPECT_EQ(standardizer().standardize("over there, turn left").text, "turn left");
  // A clause with a direction, a number or a turn is a part of its own.
  EXPECT_EQ(standardizer().standardize("go to the door, then turn left").segments.size(), 2u);
  EXPECT_EQ(standardizer().standardize("the dock is 2 m ahead, then go back there 1 m").segments.size(), 2u);
}

TEST(Standardizer, ATurnSaidAsANounAfterAndIsItsOwnPart) {
  const auto r = standardizer().standardize("turn back around and take a left after that proceed onward three metres");
  EXPECT_EQ(r.text, "turn back around then turn left then move forward <num> m");
  EXPECT_EQ(r.segments.size(), 3u);
  EXPECT_EQ(standardizer().standardize("go right 3 m and make a right turn").segments.size(), 2u);
  // "and" before anything else stays inside the part.
  EXPECT_EQ(standardizer().standardize("go back and to the left 2 m").segments.size(), 1u);
}

TEST(Standardizer, AndBeforeADirectionWithItsOwnDistanceStartsTheNextPart) {
  EXPECT_EQ(standardizer().standardize("head four and a half metres straight on and left 6.5 metres").text,
            "move <num> m forward then left <num> m");
  EXPECT_EQ(standardizer().standardize("go right a few meters and forward 3.5 meters").segments.size(), 2u);
  // A diagonal said with "and" has one distance, and stays one part.
  EXPECT_EQ(standardizer().standardize("move diagonally back and to the left 3 m").text,
            "move diagonally back left <num> m");
  EXPECT_EQ(standardizer().standardize("go back 3 m and to the left").segments.size(), 1u);
}

TEST(Standardizer, TalkAroundTheMotionIsDropped) {
  // A part with no motion meaning beside one that has it goes, with its numbers.
  const auto r = standardizer().standardize("be so nice and go forward 2 meters, and wait 5");
  EXPECT_EQ(r.text, "move forward <num> m then wait");
  ASSERT_EQ(r.slots.size(), 1u);
  EXPECT_DOUBLE_EQ(r.slots[0].value, 2.0);
  const auto talk = standardizer().standardize("what a day. turn left 3 degrees. I like 7 cats");
  EXPECT_EQ(talk.text, "turn left <num> deg");
  ASSERT_EQ(talk.slots.size(), 1u);
  EXPECT_EQ(talk.slots[0].segment, 0u);
  EXPECT_DOUBLE_EQ(talk.slots[0].spoken, 3.0);
  // A word said twice in a row is said once; numbers are never merged.
  EXPECT_EQ(standardizer().standardize("go go forward").text, "move forward");
  EXPECT_EQ(standardizer().standardize("kindly proceed onward 2m leftward").text, "move forward <num> m left");
  EXPECT_EQ(standardizer().standardize("turn 1 1").slots.size(), 2u);
}

// A clause of time runs when it says, whatever its place in the sentence, and its slot goes
// with it; "next" before a verb starts a part as "then" does.
TEST(Standardizer, AClauseOfTimeRunsInTheOrderItSays) {
  const auto after = standardizer().standardize("turn left 30 degrees after you go forward 2 meters");
  EXPECT_EQ(after.text, "move forward <num> m then turn left <num> deg");
  ASSERT_EQ(after.slots.size(), 2u);
  EXPECT_DOUBLE_EQ(after.slots[0].value, 2.0);
  EXPECT_EQ(after.slots[0].segment, 0u);
  EXPECT_EQ(after.slots[1].segment, 1u);
  EXPECT_EQ(standardizer().standardize("before you turn left, go forward 2 m").text,
            "move forward <num> m then turn left");
  EXPECT_EQ(standardizer().standardize("go forward 2 m before you turn left").text,
            "move forward <num> m then turn left");
  EXPECT_EQ(standardizer().standardize("once you've turned left, go forward 2 m").text,
            "turn left then move forward <num> m");
  EXPECT_EQ(standardizer().standardize("as soon as you back up 1 m, turn around").text,
            "move back <num> m then turn around");
  // Said without a comma, the clause ends at the verb after its own motion.
  EXPECT_EQ(standardizer().standardize("when you've gone 2 meters forward turn right").text,
            "move <num> m forward then turn right");
  EXPECT_EQ(standardizer().standardize("go left 2 m, next turn left").segments.size(), 2u);
  // The angle after "at" belongs to the motion before it, not to a next part.
  EXPECT_EQ(standardizer().standardize("go 8.5 m forward and left at forty-five degrees").text,
            "move <num> m diagonally forward left");
  // A verb after "after" or "before" is the clause's own ("after going", read "after move").
  EXPECT_EQ(standardizer().standardize("go 1 yard to the left after going ten meters straight ahead").text,
            "move <num> m straight ahead then move <num> m to the left");
  EXPECT_EQ(standardizer().standardize("do a u-turn before moving 6 yards forward").text,
            "turn around then move <num> m forward");
  // A clause that says only when is dropped with its words; the parts keep their order.
  EXPECT_EQ(standardizer().standardize("move back 11.5 m, and when you get there, go 6 m straight ahead").text,
            "move back <num> m then move <num> m straight ahead");
  EXPECT_EQ(standardizer().standardize("turn right 45 degrees when you're ready").text, "turn right <num> deg");
  // The last part said as a purpose: "to finish" is "finally", not "stop".
  EXPECT_EQ(standardizer().standardize("go back 8 m, next go straight 22 ft, and to finish, turn right").segments,
            (std::vector<std::string>{"move back <num> m", "move straight <num> m", "turn right"}));
  // "next to" is a place, not a part.
  EXPECT_EQ(standardizer().standardize("the box next to the wall is 4 m to your left").segments.size(), 1u);
}

// Said apart (after a comma or in a sentence of its own), a verb of going with nothing of where
// or how far urges or chats, and a clause with another subject is talk; "and go" still goes.
TEST(Standardizer, UrgingAndChatSaidApartAreNoMotion) {
  EXPECT_EQ(standardizer().standardize("Go left 8 meters, go go go!").text, "move left <num> m");
  EXPECT_EQ(standardizer().standardize("Back up two meters. Sorry, I'll ring you later.").text, "move back <num> m");
  EXPECT_EQ(standardizer().standardize("Back up a few meters, you're in the way.").text, "move back a few m");
  EXPECT_EQ(standardizer().standardize("turn left and go").segments.size(), 2u);
  // The first part too, when the next is said apart; a reason or a time beside the command is
  // a sentence of its own.
  EXPECT_EQ(standardizer().standardize("Coming through! Back up a meter!").text, "move back <num> m");
  EXPECT_EQ(standardizer().standardize("back up 2 meters because I'm trying to get past").text, "move back <num> m");
  EXPECT_EQ(standardizer().standardize("go right 7 meters while I finish this call").segments.front(),
            "move right <num> m");
  // A pointing clause stays, read with its place.
  EXPECT_EQ(standardizer().standardize("there is a chair 3 m behind you, go to it").text,
            "there is a object <num> m behind you move to it");
}

// A sentence that is only the amount completes the one before it when that one said none.
TEST(Standardizer, AnAmountSaidInASentenceOfItsOwnCompletesThePartBefore) {
  const auto r = standardizer().standardize("Can you go left? Like, four meters.");
  EXPECT_EQ(r.text, "move left <num> m");
  ASSERT_EQ(r.slots.size(), 1u);
  EXPECT_EQ(r.slots[0].segment, 0u);
  EXPECT_EQ(standardizer().standardize("I'm behind you! Three meters behind you!").segments.size(), 1u);
  // After "then", or after a turn, it is a part of its own.
  EXPECT_EQ(standardizer().standardize("turn right, then 3 m to the right").segments.size(), 2u);
}

// Going around with nothing to go around is the half turn; around a thing it is not.
TEST(Standardizer, GoingAroundAloneIsAHalfTurn) {
  EXPECT_EQ(standardizer().standardize("come around").text, "turn around");
  EXPECT_EQ(standardizer().standardize("move around and go 2 m").text, "turn around then move <num> m");
  EXPECT_NE(standardizer().standardize("go around the chair").text.find("move around"), std::string::npos);
}

// Steps numbered in order are the parts of a sequence; a number that only looks like one is not.
TEST(Standardizer, NumberedStepsAreTheParts) {
  const std::vector<std::string> three = {"forward <num> m", "turn right <num> deg", "forward <num> m"};
  const auto bracketed = standardizer().standardize("1) forward 3 meters 2) turn right 90 degrees 3) forward 2 meters");
  EXPECT_EQ(bracketed.segments, three);
  ASSERT_EQ(bracketed.slots.size(), 3u);
  EXPECT_DOUBLE_EQ(bracketed.slots[0].value, 3.0);
  EXPECT_EQ(standardizer().standardize("1. forward 2 m 2. turn right 30 degrees").segments,
            (std::vector<std::string>{"forward <num> m", "turn right <num> deg"}));
  EXPECT_EQ(standardizer().standardize("Step one, turn left. Step two, forward four meters.").segments,
            (std::vector<std::string>{"turn left", "forward <num> m"}));
  EXPECT_EQ(standardizer().standardize("Step 1: turn around. Step 2: move forward 4 meters.").segments,
            (std::vector<std::string>{"turn around", "move forward <num> m"}));
  // A number in brackets, a number ending a sentence, a step of a distance: no list.
  EXPECT_EQ(standardizer().standardize("go forward (about 2) meters").text, "move forward <num> m");
  const auto sentence = standardizer().standardize("move forward 2. then turn left");
  ASSERT_EQ(sentence.slots.size(), 1u);
  EXPECT_DOUBLE_EQ(sentence.slots[0].value, 2.0);
  EXPECT_EQ(standardizer().standardize("step 2 m forward").text, "step <num> m forward");
}

// What not to do, said beside a motion, is a caution; said alone it is the command.
TEST(Standardizer, WhatNotToDoBesideAMotionIsNoMotion) {
  EXPECT_EQ(standardizer().standardize("go forward 3 m, don't hit the wall").text, "move forward <num> m");
  EXPECT_EQ(standardizer().standardize("go back 2 m but careful not to bump the chair").text, "move back <num> m");
  EXPECT_EQ(standardizer().standardize("don't go left, go right 2 m").text, "move right <num> m");
  EXPECT_EQ(standardizer().standardize("don't move").text, "do not move");
}

// A part that is only a small amount is the small move, forward; after a turn it is more turn.
TEST(Standardizer, ASmallAmountAloneIsTheSmallMove) {
  EXPECT_EQ(standardizer().standardize("go forward 2 m, then a little further").segments,
            (std::vector<std::string>{"move forward <num> m", "move forward a little further"}));
  EXPECT_EQ(standardizer().standardize("um, nudge a bit").text, "move forward a little");
  EXPECT_EQ(standardizer().standardize("turn left. move a little").segments.size(), 2u);
  EXPECT_EQ(standardizer().standardize("turn left, a bit more").segments.size(), 1u);
  // Said again in a sentence of its own, the amount is the same one, not a second move; a lone
  // "slightly" ("nudge") says no amount of anything.
  EXPECT_EQ(standardizer().standardize("go forward a tiny bit more? Just a little.").segments.size(), 1u);
  EXPECT_EQ(standardizer().standardize("move forward a little, then a little more").segments.size(), 2u);
  EXPECT_EQ(standardizer().standardize("nudge, retreat 0.5 meters please").segments,
            (std::vector<std::string>{"move back <num> m"}));
  // A small amount counts as the amount after which a new direction starts a part.
  EXPECT_EQ(standardizer().standardize("turn right a bit, forward half a meter").segments,
            (std::vector<std::string>{"turn right a bit", "forward <num> m"}));
}

// The listener named before the verb, and "done" in a clause of time, are not the motion.
TEST(Standardizer, TheListenerBeforeTheVerbIsNoWord) {
  EXPECT_EQ(standardizer().standardize("you go forward 3 m").text, "move forward <num> m");
  EXPECT_EQ(standardizer().standardize("once you're done backing up 2 meters, turn left").segments,
            (std::vector<std::string>{"move back <num> m", "turn left"}));
}

// After a turn that has its side, a way ahead or back or a distance is the next part; an angle
// still completes the turn.
TEST(Standardizer, AMotionAfterASidedTurnIsTheNextPart) {
  EXPECT_EQ(standardizer().standardize("turn left, forward 1 m").segments,
            (std::vector<std::string>{"turn left", "forward <num> m"}));
  EXPECT_EQ(standardizer().standardize("turn right and 2 m ahead").segments.size(), 2u);
  EXPECT_EQ(standardizer().standardize("turn left, 30 degrees").segments,
            (std::vector<std::string>{"turn left <num> deg"}));
  EXPECT_EQ(standardizer().standardize("turn, forward 1 m").segments.size(), 1u);
}

// A clause of time that only points at the place ends there, comma or not, and says nothing the
// order of the parts does not.
TEST(Standardizer, WhenYouGetThereEndsItsClause) {
  EXPECT_EQ(standardizer().standardize("go forward 2 m and when you get there turn left").segments,
            (std::vector<std::string>{"move forward <num> m", "turn left"}));
  EXPECT_EQ(standardizer().standardize("go forward 2 m, once you're there turn right").segments,
            (std::vector<std::string>{"move forward <num> m", "turn right"}));
}

// Typed steps: arrows, bars, a slash between spaces and line breaks end a step; a count of steps
// announced before a colon is no distance.
TEST(Standardizer, TypedStepMarksAndAnnouncedCounts) {
  const std::vector<std::string> two = {"forward <num> m", "turn left"};
  EXPECT_EQ(standardizer().standardize("forward 2 m -> turn left").segments, two);
  EXPECT_EQ(standardizer().standardize("forward 2 m / turn left").segments, two);
  EXPECT_EQ(standardizer().standardize("forward 2 m | turn left").segments, two);
  EXPECT_EQ(standardizer().standardize("forward 2 m\nturn left").segments, two);
  EXPECT_EQ(standardizer().standardize("two steps: forward 2 m, turn left").segments, two);
  EXPECT_EQ(standardizer().standardize("go 1/2 m").slots.size(), 1u);
  EXPECT_EQ(standardizer().standardize("go three steps forward").text, "move <num> step forward");
}

TEST(Standardizer, AVerbAfterACompletePartStartsTheNextWithoutAMark) {
  // A speech recogniser writes no comma: "go forward two meters turn left" went 0.33 m and 34 deg.
  using V = std::vector<std::string>;
  EXPECT_EQ(standardizer().standardize("go forward two meters turn left").segments,
            (V{"move forward <num> m", "turn left"}));
  EXPECT_EQ(standardizer().standardize("turn right go forward three meters go back one meter").segments,
            (V{"turn right", "move forward <num> m", "move back <num> m"}));
  // A way said without how far and a second verb of going says that way again; a turn after it
  // is the next part.
  EXPECT_EQ(standardizer().standardize("go straight proceed for 1.5 meters").segments.size(), 1u);
  EXPECT_EQ(standardizer().standardize("go forward turn left").segments, (V{"move forward", "turn left"}));
  // A recogniser's "turn" for "through" or "-ward" (no side of its own after a way without how
  // far), or a verb with nothing after it, starts nothing.
  EXPECT_EQ(standardizer().standardize("wheel left turn forty five degrees").segments.size(), 1u);
  EXPECT_EQ(standardizer().standardize("proceed right turn five point five meters").segments.size(), 1u);
  EXPECT_EQ(standardizer().standardize("go forward 2 m turn").segments.size(), 1u);
  // A verb after an article is a noun; a part with no verb of its own yet goes on.
  EXPECT_EQ(standardizer().standardize("move toward the turn").segments.size(), 1u);
  EXPECT_EQ(standardizer().standardize("when you have gone 2 m forward turn right").segments,
            (V{"move <num> m forward", "turn right"}));
}

TEST(Standardizer, ARemarkBesideAMotionIsNoPart) {
  using V = std::vector<std::string>;
  // Said apart, saying nothing of where ("everyone is waiting" went 4.8 m and 2 m aside).
  for (const char* said : {"Please proceed forward seven metres, everyone is waiting at the next painting.",
                           "go forward 7 m, that's where the loading bay is", "go forward 7 m, across the lane",
                           "go forward 7 m so the group can gather here", "go forward 7 m because I need the aisle",
                           "everyone is waiting, go forward 7 m"})
    EXPECT_EQ(standardizer().standardize(said).segments, (V{"move forward <num> m"})) << said;
  EXPECT_EQ(standardizer().standardize("backwards three metres, keep facing me").segments, (V{"back <num> m"}));
  // A clause a marker opens is a part; a clause that points at the place stays with it.
  EXPECT_EQ(standardizer().standardize("go 3 m left, after that, 2 m forward").segments.size(), 2u);
  EXPECT_EQ(standardizer().standardize("I am on your left, 2 m away, then come here").segments,
            (V{"i am on your left <num> m away come here"}));
  // Alone, a remark is what it is.
  EXPECT_FALSE(standardizer().standardize("everyone is waiting").ok());
}

TEST(Standardizer, AfterBeforeABareVerbIsThen) {
  using V = std::vector<std::string>;
  EXPECT_EQ(standardizer().standardize("First you turn left, after go front two meter.").segments,
            (V{"turn left", "move front <num> m"}));
  // A clause of time keeps its order: the going first.
  EXPECT_EQ(standardizer().standardize("turn left, after you go forward 2 m").segments,
            (V{"move forward <num> m", "turn left"}));
}

TEST(Standardizer, AShoutedCommandIsReadWhole) {
  using V = std::vector<std::string>;
  const auto parts = [](const char* said) { return standardizer().standardize(said).segments; };
  // A way said again on its own is no second motion ("BACK A BIT! BACK!" went 1.45 m back).
  EXPECT_EQ(parts("BACK A BIT! BACK!"), (V{"back a bit"}));
  EXPECT_EQ(parts("LEFT A BIT! LEFT!"), (V{"left a bit"}));
  EXPECT_EQ(parts("Look left, robot! Turn left!"), (V{"turn left"}));
  EXPECT_EQ(parts("DIAGONAL! BACK-LEFT! TWO METRES!"), (V{"diagonally back left <num> m"}));
  // An angle said on its own completes the turn before it.
  const auto turn = standardizer().standardize("TURN LEFT! ONE THIRTY-FIVE!");
  EXPECT_EQ(turn.segments, (V{"turn left <num> deg"}));
  ASSERT_EQ(turn.slots.size(), 1u);
  EXPECT_NEAR(turn.slots[0].value, 135.0 * std::acos(-1.0) / 180.0, 1e-9);
  EXPECT_EQ(parts("Turn left! 45 degrees!"), (V{"turn left <num> deg"}));
  // A distance said on its own goes to the place, past a thing only named and a pointing.
  EXPECT_EQ(parts("BEHIND YOU! THE LADDER! FIVE METRES! GO TO IT!").size(), 1u);
  EXPECT_EQ(parts("I'm on your left! Come to me! Three metres!"), (V{"i am on your left <num> m come to me"}));
  // Still two motions: a new way, a distance after a turn, a turn again with a mark.
  EXPECT_EQ(parts("Go back. Left.").size(), 2u);
  EXPECT_EQ(parts("Turn around. 2 metres.").size(), 2u);
  EXPECT_EQ(parts("turn left, then turn left again").size(), 2u);
}

TEST(Standardizer, ATurnToFaceAThingOnASideIsTheTurnToThatSide) {
  using V = std::vector<std::string>;
  const auto parts = [](const char* said) { return standardizer().standardize(said).segments; };
  EXPECT_EQ(parts("The hay bales are on your left, turn to face them."), (V{"turn left"}));
  EXPECT_EQ(parts("Turn so you're facing the reception desk, it's directly to your right."), (V{"turn right"}));
  EXPECT_EQ(parts("reverse 2 m and then turn to face me, I'm on your right"), (V{"move back <num> m", "turn right"}));
  // With its own side, or with a distance to the place, it is not this reading.
  EXPECT_NE(parts("turn to face left, the door is on your right"), (V{"turn right"}));
  EXPECT_NE(parts("the door is 3 m on your right, turn to face it"), (V{"turn right"}));
}

TEST(Standardizer, APartSaidWithHowManyTimesIsDoneSoManyTimes) {
  using V = std::vector<std::string>;
  const auto parts = [](const char* said) { return standardizer().standardize(said).segments; };
  EXPECT_EQ(parts("turn left twice"), (V{"turn left", "turn left"}));  // the half turn (went 90 deg)
  const auto three = standardizer().standardize("go forward 1 m three times");
  EXPECT_EQ(three.segments, (V{"move forward <num> m", "move forward <num> m", "move forward <num> m"}));
  ASSERT_EQ(three.slots.size(), 3u);
  EXPECT_DOUBLE_EQ(three.slots[2].value, 1.0);
  // Not more than four times, and not of a part that does not move.
  EXPECT_EQ(parts("go forward 2 m 10 times").size(), 1u);
  EXPECT_EQ(parts("turn left, then go forward twice"), (V{"turn left", "move forward", "move forward"}));
}

TEST(Standardizer, AStatementSaidWithoutAMarkThatSaysNothingOfWhereIsARemark) {
  using V = std::vector<std::string>;
  const auto parts = [](const char* said) { return standardizer().standardize(said).segments; };
  // A recogniser writes no comma: the statement runs to the next verb or the sentence's end.
  EXPECT_EQ(parts("yo rotate 110 degrees to the right asap we're near the cinema entrance"),
            (V{"turn <num> deg right"}));  // went to -95 deg
  EXPECT_EQ(parts("hold steady we are rocking turn forty degrees clockwise"), (V{"hold", "turn <num> deg clockwise"}));
  EXPECT_EQ(parts("the deck is slippery turn to your right uh drive forward one meter"),
            (V{"turn right", "move forward <num> m"}));
  EXPECT_EQ(parts("we are near the cinema entrance um forward three quarters of a meter uh then back twelve feet"),
            (V{"forward <num> m", "back <num> m"}));
  EXPECT_EQ(parts("the door is on your left 5 m away head to it now it is loud in here"),
            (V{"the door is on your left <num> m away move to it"}));
  EXPECT_EQ(parts("rotate clockwise by 75 degrees lol keep it quiet near surgery"), (V{"turn clockwise <num> deg"}));
  // A statement that says where stays: a way after "is", after glue or a word of standing, a number.
  EXPECT_EQ(parts("the door is near the window on your left"), (V{"the door is on your left"}));
  EXPECT_EQ(parts("Grandma's at the table, two metres to your right.").size(), 1u);
  EXPECT_EQ(parts("my friend is standing behind you 3 m").size(), 1u);
  EXPECT_EQ(parts("i am behind you it is 3 m").size(), 1u);
  // Alone it is what it is.
  EXPECT_FALSE(standardizer().standardize("it is loud in here").ok());
}

TEST(Standardizer, RunOnPartsAfterADistanceOrATurnAndTheListenerBeforeTheVerb) {
  using V = std::vector<std::string>;
  const auto parts = [](const char* said) { return standardizer().standardize(said).segments; };
  EXPECT_EQ(parts("so um advance five feet uh go right five yards"), (V{"move <num> m", "move right <num> m"}));
  EXPECT_EQ(parts("rotate anticlockwise uh five meters forward"), (V{"turn left", "<num> m forward"}));
  EXPECT_EQ(parts("Turn to right side, and you move forward 5 meter."), (V{"turn right", "move forward <num> m"}));
  // A second going with no distance of its own, or an angle, is the recogniser's "over" or the
  // mapper's "bearing": one motion.
  EXPECT_EQ(parts("advanced five meters go to the left").size(), 1u);
  EXPECT_EQ(parts("Travel two meters bearing sixty degrees right.").size(), 1u);
  EXPECT_EQ(parts("turn left 3 m").size(), 1u);
}

// What is said after the motion that says nothing of it is a remark (src/end_remarks.h); the
// tails of a place as training says them, and a place or thing named after the motion, are kept.
TEST(Standardizer, ATailAfterThePartsMotionThatSaysNothingOfItIsARemark) {
  const auto same = test_support::expectSameReading;
  same("travel thirty feet to the left you cannot miss it", "travel thirty feet to the left");
  same("rotate right seventy degrees i need a nap", "rotate right seventy degrees");
  same("scoot back seven meters where were we", "scoot back seven meters");
  same("come to me you know", "come to me");
  EXPECT_EQ(standardizer().standardize("I'm 3 m behind you").text, "i am <num> m behind you");
  EXPECT_EQ(standardizer().standardize("the door is 2 m ahead of you").text, "the door is <num> m ahead of you");
  EXPECT_EQ(standardizer().standardize("stay where you are").text, "stay where you are");
  EXPECT_EQ(standardizer().standardize("go to the door").text, "move to the door");
  EXPECT_EQ(standardizer().standardize("follow me").status, StandardizeStatus::kUnplacedGoal);
  // Before the motion: things or people named with no statement or caution are a remark; a
  // statement of place, a caution and the motion's own opening words stay.
  same("mind the oil on the floor, back up 4.5 m", "back up 4.5 m");
  same("ladies and gentlemen, turn 120 degrees to your right", "turn 120 degrees to your right");
  same("look mummy go two point two meters", "go two point two meters");
  EXPECT_EQ(standardizer().standardize("the door is 2 m to your left").text, "the door is <num> m to your left");
  EXPECT_EQ(standardizer().standardize("there is a chair 2 m ahead").text, "there is a object <num> m ahead");
  EXPECT_EQ(standardizer().standardize("do not move").text, "do not move");
  // A statement of its own subject after the motion, and a question, are remarks; "there" that
  // opens a statement is the statement's.
  same("roll for four metres the fish are watching", "roll for four metres");
  same("turn left there is a good robot", "turn left");
  same("rotate 120 degrees to the left is that how it works", "rotate 120 degrees to the left");
  same("go back 2 m, is that okay", "go back 2 m");
  EXPECT_EQ(standardizer().standardize("go to the door that is open").status, StandardizeStatus::kUnplacedGoal);
  EXPECT_EQ(standardizer().standardize("turn right there").text, "turn right there");
  // Before a verb that opens the motion every lead is a remark but a caution or a statement's
  // own verb; a verb that says nothing before the next one is none; after a way or a number a
  // thing named with no preposition is a remark.
  same("so my brother was telling me all about these robots, anyway, go straight for thirty six feet",
       "go straight for thirty six feet");
  same("okay um i hope im doing this properly uh move back three and a half meters",
       "move back three and a half meters");
  same("try to be quiet for the puppies, go zero point four meters to the left", "go 0.4 meters to the left");
  same("shift point two metres to the right my sister wont believe this", "shift 0.2 metres to the right");
  EXPECT_EQ(standardizer().standardize("no no dont move stay there").text, "do not move");
  // Alone, a motion said not to be done is the hold, never that motion.
  for (const char* said : {"dont go left", "don't turn right", "do not go forward"})
    EXPECT_EQ(standardizer().standardize(said).text, "do not move") << said;
  EXPECT_EQ(standardizer().standardize("take a step forward").text, "take a step forward");
  EXPECT_EQ(standardizer().standardize("I'm parked behind you and to your left, about 4 metres").text,
            "move diagonally back left <num> m");
  // A statement said with a modal verb of its own subject; a caution said to its object ends at
  // the next verb (no comma from a recogniser); "next" before a way is the sequence's.
  same("make a right turn my late husband would have loved you", "make a right turn");
  same("dont knock the pots reverse straight back seven and a half metres", "reverse straight back 7.5 metres");
  EXPECT_EQ(standardizer().standardize("veer slightly right next go left half a meter").segments.size(), 2u);
  EXPECT_EQ(standardizer().standardize("veer slightly right next role left half a meter").segments.size(), 2u);
  EXPECT_EQ(standardizer().standardize("go next to the table").status, StandardizeStatus::kUnplacedGoal);
  // A small amount and its way with no verb are a part; a place stated with its distance is not.
  EXPECT_EQ(standardizer().standardize("a little bit back shift leftwards one point two metres").segments.size(), 2u);
  EXPECT_EQ(
      standardizer().standardize("i am on your left three quarters of a meter away come over now").segments.size(), 1u);
  // Asides that open a sentence of their own, and a question of the speaker's after the motion.
  same("before i forget your battery light is on so swivel sixty degrees to the right by the way your wheels squeak",
       "swivel sixty degrees to the right");
  same("turn left can i go home now", "turn left");
}

}  // namespace
}  // namespace s2t::dlm::text
