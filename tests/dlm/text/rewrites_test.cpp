// Idioms and phrasings rewritten to the words training says (src/rewrites.h, the lexicon's
// phrase tables): half turns, words that mean "directly", small moves, gears and facings.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "dlm/text/shared_standardizer.h"
#include "dlm/text/standardizer.h"

namespace s2t::dlm::text {
namespace {

using test_support::standardizer;

TEST(Standardizer, HalfTurnIdiomsAreTurnsAround) {
  for (const char* said : {"do a 180", "pull a one eighty", "make a one hundred and eighty", "face the other way",
                           "turn to face the opposite direction", "back it up"}) {
    const auto r = standardizer().standardize(said);
    EXPECT_EQ(r.segments.size(), 1u) << said << " -> " << r.text;
    EXPECT_EQ(r.slots.size(), 0u) << said << " -> " << r.text;
  }
  EXPECT_EQ(standardizer().standardize("do a 180").text, "turn around");
  EXPECT_EQ(standardizer().standardize("back it up 2 m").text, "move back <num> m");
  // With a unit after it, 180 is the turn's angle, read as any other.
  EXPECT_EQ(standardizer().standardize("make a 180 degree turn").slots.size(), 1u);
  // Facing the other way right after a half turn says that half turn again; said as two
  // actions, two half turns stay two.
  EXPECT_EQ(standardizer().standardize("spin around and face the other way").text, "turn around");
  EXPECT_EQ(standardizer().standardize("go forward 2 m and face the other way").text,
            "move forward <num> m then turn around");
  EXPECT_EQ(standardizer().standardize("u-turn then make a u-turn").segments.size(), 2u);
}

TEST(Standardizer, AFractionOfAWholeTurnIsItsAngle) {
  // A quarter after a verb of turning is COMMANDS.md's 90 degrees, its side where it was said
  // ("rotate a quarter to the right" turned 15 degrees, read as a slight amount).
  for (const char* said : {"rotate a quarter to the right", "turn right a quarter", "spin a quarter of a turn right"}) {
    const auto r = standardizer().standardize(said);
    ASSERT_EQ(r.slots.size(), 1u) << said << " -> " << r.text;
    EXPECT_EQ(r.slots[0].kind, QuantityKind::kAngle) << said;
    EXPECT_NEAR(r.slots[0].value, M_PI / 2, 1e-9) << said;
    EXPECT_NE(r.text.find("right"), std::string::npos) << said << " -> " << r.text;
  }
  // A half is the half turn, whatever its side ("turn half way round" went 23 cm back).
  for (const char* said :
       {"turn half way round", "rotate halfway", "turn left halfway around", "spin a half of a circle"})
    EXPECT_EQ(standardizer().standardize(said).text, "turn around") << said;
  // Not after a verb of turning, or of a length, a fraction stays what it was.
  EXPECT_EQ(standardizer().standardize("go halfway").text, standardizer().standardize("go").text);
  EXPECT_EQ(standardizer().standardize("turn left and go a quarter of a meter").slots.size(), 1u);
  EXPECT_NEAR(standardizer().standardize("turn left and go a quarter of a meter").slots[0].value, 0.25, 1e-9);
}

TEST(Standardizer, WordsThatMeanDirectlyAreNoDirection) {
  EXPECT_EQ(standardizer().standardize("I'm right behind you, 3 meters").text, "i am behind you <num> m");
  EXPECT_EQ(standardizer().standardize("the door is right in front of you, 2 m").text,
            "the door is in front of you <num> m");
  EXPECT_EQ(standardizer().standardize("the door is right there, 2 meters to your left").text,
            "the door is there <num> m to your left");
  // "straight" of any direction but forward means directly; of forward it stays, as trained.
  EXPECT_EQ(standardizer().standardize("move straight back 4 meters").text, "move back <num> m");
  EXPECT_EQ(standardizer().standardize("go straight ahead 3 m").text, "move straight ahead <num> m");
  // The side itself stays: after a verb, or before a word that is no place.
  EXPECT_EQ(standardizer().standardize("turn right here").text, "turn right here");
  EXPECT_EQ(standardizer().standardize("go right 2 meters").text, "move right <num> m");
  EXPECT_NE(standardizer().standardize("the door is right, 2 m away").text.find("right"), std::string::npos);
}

TEST(Standardizer, SmallMovesForwardAndBackAreSaidAsTrainingSaysThem) {
  EXPECT_EQ(standardizer().standardize("move back slightly").text, "move back a little");
  EXPECT_EQ(standardizer().standardize("slightly forward please").text, "a little forward");
  EXPECT_EQ(standardizer().standardize("inch forward").text, "move a little forward");
  // A slight turn keeps "slightly"; an inch counted is a length.
  EXPECT_EQ(standardizer().standardize("turn slightly left").text, "turn slightly left");
  EXPECT_EQ(standardizer().standardize("move 1 inch forward").text, "move <num> m forward");
  EXPECT_EQ(standardizer().standardize("drive an inch back").slots.size(), 1u);
}

// Idioms of backing, of the half turn and of a small amount, read as the motion they say.
TEST(Standardizer, IdiomsOfBackingTurningRoundAndSmallAmounts) {
  for (const char* said : {"back straight up 6 m", "back away 6 m", "back off 6 m", "back out 6 m", "back on up 6 m",
                           "kindly reverse 6 m, if you please"})
    EXPECT_EQ(standardizer().standardize(said).text, "move back <num> m") << said;
  for (const char* said : {"turn round", "could you spin round please", "about-turn", "spin one-eighty",
                           "turn yourself round", "do turn around"})
    EXPECT_EQ(standardizer().standardize(said).text, "turn around") << said;
  EXPECT_EQ(standardizer().standardize("a hair to the left").text, "a bit to the left");
  EXPECT_EQ(standardizer().standardize("nudge forward a little").text, "a little forward");
  // A corner named by its sides is the diagonal; a place found is a place that is.
  EXPECT_EQ(standardizer().standardize("go 4 m toward the back right corner").text,
            "move <num> m toward diagonally back right");
  EXPECT_EQ(standardizer().standardize("you'll find the crate 9 m to your right").text,
            "there is the object <num> m to your right");
  EXPECT_EQ(standardizer().standardize("I'm over here on your right, 30 inches from you").text,
            "i am on your right <num> m away");
}

// COMMANDS.md's vague counts of feet or inches are that many feet or inches; of metres they keep
// the trained words.
TEST(Standardizer, VagueCountsOfOtherUnitsAreTheirNumber) {
  const auto few = standardizer().standardize("move a few inches forward");
  EXPECT_EQ(few.text, "move <num> m forward");
  ASSERT_EQ(few.slots.size(), 1u);
  EXPECT_NEAR(few.slots[0].value, 3 * 0.0254, 1e-12);
  const auto couple = standardizer().standardize("back up a couple of feet");
  ASSERT_EQ(couple.slots.size(), 1u);
  EXPECT_NEAR(couple.slots[0].value, 2 * 0.3048, 1e-12);
  EXPECT_EQ(standardizer().standardize("go a few meters").text, "move a few m");
}

TEST(Standardizer, GearsFacingsAndDistanceNounsReadAsTheMotion) {
  EXPECT_EQ(standardizer().standardize("go in reverse for 9 feet").text, "move back for <num> m");
  EXPECT_EQ(standardizer().standardize("turn to face behind you").text, "turn around");
  EXPECT_EQ(standardizer().standardize("face backwards").text, "turn around");
  EXPECT_EQ(standardizer().standardize("I am behind you at a distance of seven meters").text,
            "i am behind you <num> m");
  EXPECT_EQ(standardizer().standardize("move a distance of 3 m").text, "move <num> m");
}

TEST(Standardizer, ClockwiseAbbreviationsAreTheirWords) {
  EXPECT_EQ(standardizer().standardize("rotate cw 10 deg").text, "turn clockwise <num> deg");
  EXPECT_EQ(standardizer().standardize("turn ccw 45 degrees").text, "turn counterclockwise <num> deg");
}

// "small" said of how far, a small step and "barely" are the small amount; a small thing is not.
TEST(Standardizer, SmallSaidOfHowFarIsTheSmallAmount) {
  EXPECT_EQ(standardizer().standardize("you go forward, only small").text, "move forward a little");
  EXPECT_EQ(standardizer().standardize("take a small step forward").text, "move a little forward");
  EXPECT_EQ(standardizer().standardize("turn left but just barely").text, "turn left slightly");
  EXPECT_EQ(standardizer().standardize("you turn small to left side").text, "turn a little left");
  EXPECT_EQ(standardizer().standardize("move the small box").text, "move the small object");
}

TEST(Standardizer, ACorrectionIsWhatThePersonFinallyMeant) {
  const auto same = test_support::expectSameReading;
  same("go left, no, right, 2 m", "go right 2 m");         // a side for a side
  same("go forward 3 m, no wait, 4 m", "go forward 4 m");  // a number with its unit
  same("turn left thirty degrees uh i mean sixty", "turn left 60 degrees");
  same("turn right 45, no, make it 30 degrees", "turn right 30 degrees");
  same("forward five meters then left no then right two meters", "forward 5 meters then right 2 meters");
  same("turn around, then go forward, sorry, go right, one metre", "turn around, then go right one metre");
  same("go forward 2 m, no, right 3 m", "right 3 m");  // a direction with its own number says the part again
  same("move back 2 m, actually 3 m", "move back 3 m");
  // Marks of a mind changed, said in a sentence of its own or beside the part.
  same("roll a couple of meters to your left. actually, i've changed my mind: go 2 yd to your left",
       "go 2 yd to your left");
  same("take yourself two yards to the right no silly me travel half a meter to the rite",
       "travel half a meter to the right");
  same("I was going to say do a 135 degree turn anti-clockwise, but actually spin forty degrees left!",
       "spin forty degrees left");
  same("Cross 250 centimetres to the right. Hmm, no, better idea: move right 200 cm.", "move right 200 cm");
  same("do a hundred and sixty degree turn counter clockwise hmm on reflection turn to your left by twenty degrees",
       "turn to your left by twenty degrees");
  same("keep going forward for 6 ft... no, hold on, I mean 3.5 metres straight ahead instead",
       "keep going forward for 3.5 metres straight ahead");
  // A mark with nothing before it, or before anything but a direction, a number or a verb, is talk.
  same("no, go left", "go left");
  same("sorry, could you go left 2 m", "could you go left 2 m");
  same("go forward, i mean, slowly", "go forward slowly");
  // "make that" marks one too; a sentence that opens with a mark and a verb says the one before again.
  same("back up two meters no make that one", "back up one meter");
  same("go left 2 m. actually no, go forward 2 m", "go forward 2 m");
  same("turn left. go left 2 m. no, go forward 2 m", "turn left. go forward 2 m");
  same("go left 2 m. no worries, i can wait", "go left 2 m. no worries, i can wait");
  ASSERT_EQ(standardizer().standardize("turn left 30 degrees, sorry, 60").slots.size(), 1u);
  EXPECT_NEAR(standardizer().standardize("turn left 30 degrees, sorry, 60").slots[0].value, M_PI / 3, 1e-9);
  // A sentence that opens with a mark and a way says that way of the sentence before; a way
  // with its preposition; "wait" as the pause before a mark.
  same("go back 2 m. No, forward.", "go forward 2 m");
  same("move 3 m to the left, or rather to the right", "move 3 m to the right");
  same("go forward five meters, wait, make that three", "go forward 3 meters");
  same("wait, then go forward", "wait, then go forward");  // a hold, not a pause
  // A way said with "not" beside another of its kind is not meant.
  same("not left, right, 2 metres", "right 2 metres");
  same("not left but right 2 m", "right 2 m");
  same("go right, not left, 2 m", "go right 2 m");
  same("do not go left, go right 2 m", "do not go left, go right 2 m");  // a caution
  // "the other way" after a mark is the other side; "hang on", "forget that" are marks; "not your left".
  same("go left 2 m, no, the other way", "go right 2 m");
  same("uh move two feet to the left no the other way right uh thanks", "move two feet to the right");
  same("turn right, the other way is blocked", "turn right");
  same("Unit, 8 ft to the right, hang on, left, not right.", "8 ft to the left");
  same("Drive four and a half meters straight on, no wait, forget that, turn around instead!", "turn around");
  same("i am on your left two feet from you come here oops to your right not your left",
       "i am on your right two feet from you come here");
  // "a metre" is a number; a verb that says its way is the way corrected; a word a way follows
  // is a verb ("cut diagonally"); the number of a place said over a comma; the side of the
  // sentence before when the corrected part says none.
  same("move backward a metre, no, sorry, one foot", "move backward one foot");
  same("reverse twelve inches sorry i mean forwards", "go forward twelve inches");
  same("Turn around. No wait, forget that, cut diagonally forward-left 2 m", "cut diagonally forward-left 2 m");
  same("300 cm, on your right-hand side, I mean 250 centimetres", "250 centimetres, on your right-hand side");
  same("The tractor is five yards on your left; go to it, no wait, make that to your right.",
       "The tractor is five yards on your right; go to it.");
  // A vague count is a number a correction replaces, and "half a metre" one that replaces it; a
  // part of only a number goes with the verb before it; a way with an amount of its own, or
  // "back up", says the part again; a word a recogniser writes for a side is the side corrected.
  same("back up by a few metres, er, correction: four metres instead", "back up by four metres instead");
  same("drive at 25 degrees to your left for a few feet actually make that half a meter",
       "drive at 25 degrees to your left for half a meter");
  same("back up 3 metres, no, half a metre", "back up half a metre");
  same("drive over to the left, five meters, no, sorry, go ahead just a little", "go ahead just a little");
  same("go two and a half metres to the right, oops, I meant back up a little", "back up a little");
  same("go forward 2 m, no, back a little", "back a little");
  same("rotate a hundred and twenty degrees to the write sorry i mean left", "rotate 120 degrees to the left");
  same("Okay, turn right. No, let me rephrase: rotate left.", "rotate left");
  same("Edge forward slightly, nope, move 300 centimetres ahead", "move 300 centimetres ahead");
  same("Turn right. Actually no, you go right two point five metres.", "go right 2.5 metres");
  same("Turn a little to your left, actually, swivel 45 degrees to the left", "swivel 45 degrees to the left");
  // A mark said as a sentence of its own corrects the sentence before with the next one.
  same("Turn 110 degrees to the left. Wait, no. Make a turn of 110 degrees to the right.",
       "make a turn of 110 degrees to the right");
  same("scoot 2 m backwards. Correction: retreat point eight metres.", "retreat 0.8 metres");
  same("Swivel right, no, forget that, make a left turn.", "make a left turn");
  same("right four feet i mean take yourself four feet to the left", "move four feet to the left");
  // A verb between: the number is not that of the place before ("3 m" stays).
  EXPECT_EQ(standardizer().standardize("go 3 m, turn left, no, 4").slots.size(), 2u);
}

TEST(Standardizer, ANumberSaidAsItSoundsBeforeAUnitAndARequestWithAModal) {
  const auto same = test_support::expectSameReading;
  same("go forward about ate meters", "go forward about eight meters");
  same("turn left for degrees", "turn left four degrees");
  same("move back to feet", "move back two feet");
  same("go from five to ten metres", "go from five to ten metres");  // a number before: a range's "to"
  same("go for a walk", "go for a walk");
  same("you can rotate right seventy five degrees", "rotate right seventy five degrees");
  same("you should back up two metres", "back up two metres");
  same("go as far as you can", "go as far as you can");
  // A way written as two or three words; a slight turn said as a noun; contractions written
  // without their apostrophe.
  same("turn a round", "turn around");
  same("turn eighty degrees anti clock wise", "turn eighty degrees anticlockwise");
  same("move side ways to the left", "move sideways to the left");
  same("make a small turn to the right", "turn a little to the right");
  same("small turn to right", "turn a little to the right");
  same("dont go left", "do not go left");
  same("find a way forward", "find a way forward");
  same("reverse for four point five meters without changing your heading", "reverse for 4.5 meters");
  same("go a few feet in the direction you're facing", "go a few feet forward");
  same("Now, dear, my grandson installed you, so listen carefully. Stand still.", "stop");
  same("make your way a dozen yards right", "make your way 12 yards right");
  same("travel left by free yard", "travel left by three yard");
  same("go two yards to your left once youve done that pivot to the right",
       "go two yards to your left then pivot to the right");
  same("can you hear me not you the robot robot make a left turn", "make a left turn");
  // Two words that sound as a way together; a hesitation before a verb is no part of one.
  same("a little more for word", "a little more forward");
  same("move for word two meters", "move forward two meters");
  same("uh head four feet to the left", "head four feet to the left");
  same("take a step forward", "take a step forward");
  // A recogniser's near miss of a unit after a number, and three quarters after a whole.
  same("seventy five decrees to the left turning on the spot", "seventy five degrees to the left turning on the spot");
  same("drive one and three quarters metres to your left", "drive 1.75 metres to your left");
  same("roll one and three quarters meters in reverse", "roll 1.75 meters in reverse");
  same("Mvoe 5.5 meters towards the front.", "move 5.5 meters forward");
}

TEST(Standardizer, UrgingPraiseAndRequestsSayNothingOfTheMotion) {
  const auto same = test_support::expectSameReading;
  same("turn left. Oh, and nice work yesterday.", "turn left");
  same("Hurry up! Ease a little to the left!", "ease a little to the left");
  same("The apples are nearly ripe. Hold your position.", "hold your position");  // "ripe" is no "right"
  EXPECT_EQ(standardizer().standardize("drive two metres to the rear").text, "move <num> m to the back");
  same("you should give me a thirty degree turn to the left", "make a thirty degree turn to the left");
  same("If you would be so good, try and back off a smidge.", "back off a smidge");
  same("i do apologise for the bother could you head right for a metre and a half", "head right for 1.5 metres");
  same("robot acknowledge and execute pivot left eighty degrees", "pivot left eighty degrees");
  // A length or an angle done or covered is the going or the turn; zero said as "nought".
  same("Finally, do five metres.", "move five metres");
  same("cover nought point six metres", "move 0.6 metres");
  same("do ninety degrees to the left", "turn ninety degrees to the left");
  // A chatted "u" before a turn to a side, a recogniser's u-turn, a reverse gear mapped.
  same("can u turn left", "turn left");
  same("next do a u tern", "turn around");
  same("Drive ten meters in revrse.", "drive ten meters back");
  same("sorry robot youll find me zero point four metres back from you", "i am 0.4 metres behind you");
}

TEST(Standardizer, WaysSaidAsADirectionOrABearingAndHeadingsKept) {
  const auto same = test_support::expectSameReading;
  same("You move two point four metres in left direction.", "move 2.4 m to the left");
  same("go four meters in direction thirty degrees to the left", "go 4 m at 30 degrees to the left");
  same("proceed 2.5 feet on a bearing sixty degrees right of your heading",
       "proceed 2.5 feet at 60 degrees to the right");
  same("back up 2.25 m without turning", "back up 2.25 m");
  same("Robot, I ask you: go left 2 m", "go left 2 m");
  same("make rotation of twenty degrees to the left", "make a turn of 20 degrees to the left");
  same("swing to the left", "turn to the left");
  same("trun round", "turn around");
  same("backpedal 40 cm", "move back 40 cm");
  same("roll a head six meters", "roll ahead six meters");
  same("Reverse a small increment.", "move back a little");
  same("Make small move to front.", "move a little to front");
  same("Mm-hmm, totally. go left", "go left");  // a hum, not millimetres
  same("go 4 m forward and make the turn to the left", "go 4 m forward, then turn left");
  same("come find me, I'm 9 m behind your back", "come to me, I'm 9 m behind you");
  same("pull a u-turn", "turn around");
  same("cut diagonally forward to the right 3 m", "move diagonally forward to the right 3 m");
}

TEST(Standardizer, FractionsAndRightAnglesOfATurn) {
  const auto same = test_support::expectSameReading;
  same("turn left a right angle", "turn left 90 degrees");
  same("make a right angle turn to the right", "turn 90 degrees to the right");
  same("turn an eighth of a turn left", "turn 45 degrees left");
  same("rotate to the right by a quarter", "rotate to the right 90 degrees");
  same("go back a fraction of a meter", "go back a bit");  // went 0.75 m
  same("go forward like 3 meters or something", "go forward 3 meters");
  const auto r = standardizer().standardize("turn an eighth of a turn left");
  ASSERT_EQ(r.slots.size(), 1u);
  EXPECT_NEAR(r.slots[0].value, M_PI / 4, 1e-9);
}

TEST(Standardizer, ChattedSpellingsAndARefusedMotion) {
  EXPECT_EQ(standardizer().standardize("scoot forward a lil").text, "move forward a little");
  EXPECT_EQ(standardizer().standardize("move a fraction forward").text, "move a bit forward");
  EXPECT_EQ(standardizer().standardize("fwd 2m, turn l, fwd 1m").text,
            standardizer().standardize("forward 2 m, turn left, forward 1 m").text);
  EXPECT_EQ(standardizer().standardize("im behind u 4m").text, "i am behind you <num> m");  // "u" dropped
  EXPECT_EQ(standardizer().standardize("rotate cw 90").text, standardizer().standardize("rotate clockwise 90").text);
  EXPECT_EQ(standardizer().standardize("u turn").text, "turn around");
  // One more of the unit: "another metre" is a metre.
  EXPECT_EQ(standardizer().standardize("then go forward another metre").slots.size(), 1u);
  // "Right then," opening a sentence is no side (it went 10 m to the right); after a turn it is.
  EXPECT_EQ(standardizer().standardize("Right then, go forward ten metres.").text, "move forward <num> m");
  EXPECT_EQ(standardizer().standardize("turn right then, go forward").segments.size(), 2u);
  EXPECT_EQ(standardizer().standardize("the station is 12 m on ur right").text,
            standardizer().standardize("the station is 12 m on your right").text);
  EXPECT_EQ(standardizer().standardize("ur in the way, back up 1 m").text, "move back <num> m");
  for (const char* said : {"No move, please.", "no moving", "no movement please"})
    EXPECT_EQ(standardizer().standardize(said).text, "stop") << said;
}

TEST(Standardizer, ALengthInTwoUnitsIsTheirSum) {
  const auto metres = [](const char* said) {
    const auto r = standardizer().standardize(said);
    return r.slots.size() == 1 ? r.slots[0].value : -1.0;
  };
  // "five feet six inches" went 0.37 m (read as two lengths).
  EXPECT_NEAR(metres("Go forward five feet six inches."), 5 * 0.3048 + 6 * 0.0254, 1e-9);
  EXPECT_NEAR(metres("move forward two metres and fifty centimetres"), 2.5, 1e-9);
  EXPECT_NEAR(metres("go forward one metre twenty"), 1.2, 1e-9);
  EXPECT_NEAR(metres("walk five foot six forward"), -1.0, 1e-9);  // the bare number does not end its clause
  EXPECT_NEAR(metres("back up five foot six"), 5 * 0.3048 + 6 * 0.0254, 1e-9);
  // A second unit no smaller, or of an angle, is a second amount.
  EXPECT_EQ(standardizer().standardize("forward 2 m and 30 degrees left").slots.size(), 2u);
  EXPECT_EQ(standardizer().standardize("go forward 1 m and 1 m left").slots.size(), 2u);
  EXPECT_EQ(standardizer().standardize("go 20 cm 2 m").slots.size(), 2u);
  EXPECT_EQ(standardizer().standardize("go forward 6 feet and 200 cm forward").slots.size(), 2u);
}

TEST(Standardizer, HedgesEmphasisAndLeadsSayNothingOfTheMotion) {
  const auto text = [](const char* said) { return standardizer().standardize(said).text; };
  EXPECT_EQ(text("Could you please make your way eight point five metres to the left?"), "move <num> m to the left");
  EXPECT_EQ(text("Go 3 meters forward, angled 45 deg to your left."), "move <num> m diagonally forward left");
  EXPECT_EQ(text("If it's no trouble, could you angle a bit to the left"), text("turn a bit to the left"));
  EXPECT_EQ(text("Angle forward-left about 3 yards."), "move diagonally forward left <num> m");
  EXPECT_EQ(text("rotate left 160 degrees on the spot"), text("rotate left 160 degrees"));
  EXPECT_EQ(text("Sorry, in a rush: straight 10 yd."), "straight <num> m");
  EXPECT_EQ(text("What do I want here... okay, there's the desk 2.75 meters to the right of you, go to it, I think."),
            text("there is the desk 2.75 meters to the right of you, go to it"));
  EXPECT_EQ(text("the sterilisation cart is dead ahead 4 m away"), "the object is ahead <num> m away");  // no going
  EXPECT_EQ(text("go forward 8 metres or so"), "move forward <num> m");
  EXPECT_EQ(text("Reverse all the way back, seven metres"), "move back <num> m");
  EXPECT_EQ(text("turn all the way around"), "turn all the way around");  // the trained half turn
  EXPECT_EQ(text("Go forward and left at the same time, two metres!"), "move diagonally forward left <num> m");
  EXPECT_EQ(text("Give me a quarter turn to the left."), text("turn 90 degrees to the left"));
  EXPECT_EQ(text("Half turn, please."), "turn around");
  EXPECT_EQ(text("Half turn, please, face the other way."), "turn around");
  // Filler between commas keeps no comma between the words a phrase reads together.
  EXPECT_EQ(text("Maybe back up, um, just slightly?"), "move back a little");
  // "go off" is a going when the sentence says where (WordNet's pair read "stop").
  EXPECT_EQ(text("go off to the left 2 m").rfind("stop", 0), std::string::npos);
  EXPECT_EQ(text("Go off at an angle, forward and to your right, 2 metres."), "move diagonally forward right <num> m");
}

// How fast and for how long is no distance (src/speeds.h): together they make one; apart, each
// is dropped and the part says no distance (COMMANDS.md's 1 m).
TEST(Standardizer, ASpeedAndADurationMakeADistanceAndNeitherIsOneAlone) {
  const auto r = standardizer().standardize("go forward at 2 m per second for 3 seconds");
  EXPECT_EQ(r.text, "move forward <num> m");
  ASSERT_EQ(r.slots.size(), 1u);
  EXPECT_NEAR(r.slots[0].value, 6.0, 1e-9);
  const auto turn = standardizer().standardize("turn left 30 degrees per second for 3 seconds");
  ASSERT_EQ(turn.slots.size(), 1u);
  EXPECT_NEAR(turn.slots[0].value, M_PI / 2, 1e-9);
  const auto half = standardizer().standardize("for 4 seconds go back at half a meter a second");
  ASSERT_EQ(half.slots.size(), 1u);
  EXPECT_NEAR(half.slots[0].value, 2.0, 1e-9);
  EXPECT_EQ(standardizer().standardize("go forward for 3 seconds").text, "move forward");
  EXPECT_EQ(standardizer().standardize("go forward at 2 m per second").text, "move forward");
  EXPECT_EQ(standardizer().standardize("wait 5 seconds then go forward 2 m").slots.size(), 1u);
}

}  // namespace
}  // namespace s2t::dlm::text
