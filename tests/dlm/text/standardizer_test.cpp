#include "dlm/text/standardizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "dlm/text/shared_standardizer.h"
#include "geometry/pose.h"

namespace s2t::dlm::text {
namespace {

using geometry::kPi;

struct ExpectedSlot {
  double spoken;
  const char* unit;  // canonical spoken unit, "" for a bare count
};

struct Phrasing {
  const char* input;
  const char* canonical;
  std::vector<ExpectedSlot> slots;
};

// Independent of the implementation's table: what one spoken unit is in metres or radians.
double factorOf(const std::string& unit, QuantityKind& kind) {
  kind = QuantityKind::kDistance;
  if (unit == "m") return 1.0;
  if (unit == "cm") return 0.01;
  if (unit == "mm") return 0.001;
  if (unit == "km") return 1000.0;
  if (unit == "ft") return 0.3048;
  if (unit == "inch") return 0.0254;
  if (unit == "yd") return 0.9144;
  kind = QuantityKind::kAngle;
  if (unit == "deg") return kPi / 180.0;
  if (unit == "rad") return 1.0;
  kind = QuantityKind::kCount;
  return 1.0;
}

// Phrasings with a motion meaning: input -> canonical text and slots (spoken value and unit).
// Groups: every example of COMMANDS.md; misspellings; held-out synonyms that only WordNet maps
// (none of these verbs is in the built-in vocabulary); numbers, units, filler, sequences,
// implicit goals and the rest.
const std::vector<Phrasing>& phrasings() {
  static const std::vector<Phrasing> p = {
      // --- commands_md ---
      {"4 meters to the left", "<num> m to the left", {{4, "m"}}},
      {"I am standing on your left, three meters away", "i am standing on your left <num> m away", {{3, "m"}}},
      {"I'm behind you 3 meters", "i am behind you <num> m", {{3, "m"}}},
      {"a bit further ahead", "a bit further ahead", {}},
      {"a bit to the left", "a bit to the left", {}},
      {"a couple of meters", "a couple of m", {}},
      {"a few meters", "a few m", {}},
      {"don't move", "do not move", {}},
      {"forward 2 m then left 2 m", "forward <num> m then left <num> m", {{2, "m"}, {2, "m"}}},
      {"forwrd", "forward", {}},
      {"go back three meters", "move back <num> m", {{3, "m"}}},
      {"go forward-left 2 m", "move diagonally forward left <num> m", {{2, "m"}}},
      {"go left", "move left", {}},
      {"go right five meters", "move right <num> m", {{5, "m"}}},
      {"hold your position", "hold your position", {}},
      {"move 2 meters", "move <num> m", {{2, "m"}}},
      {"move 4 meters to the left", "move <num> m to the left", {{4, "m"}}},
      {"move forward", "move forward", {}},
      {"move forward 5 meters", "move forward <num> m", {{5, "m"}}},
      {"move forward a little", "move forward a little", {}},
      {"move forward five", "move forward <num> m", {{5, "m"}}},
      {"rigth", "right", {}},
      {"rotate clockwise 90", "turn clockwise <num> deg", {{90, "deg"}}},
      {"stay", "stay", {}},
      {"stop", "stop", {}},
      {"the dock is 2 m ahead", "the dock is <num> m ahead", {{2, "m"}}},
      {"turn around", "turn around", {}},
      {"turn left", "turn left", {}},
      {"turn left 30 degrees", "turn left <num> deg", {{30, "deg"}}},
      {"turn left and go forward two meters", "turn left then move forward <num> m", {{2, "m"}}},
      {"turn right", "turn right", {}},
      {"turn slightly right", "turn slightly right", {}},
      {"u-turn", "turn around", {}},
      // --- misspelling ---
      {"backwrds", "back", {}},
      {"clockwize", "turn right", {}},
      {"degres", "deg", {}},
      {"five metres forwrd", "<num> m forward", {{5, "m"}}},
      {"fowrad 2 metres", "forward <num> m", {{2, "m"}}},
      {"lef", "left", {}},
      {"stpo", "stop", {}},
      {"trun lfet", "turn left", {}},
      {"turnn rihgt", "turn right", {}},
      // --- wordnet ---
      {"advance two meters", "move <num> m", {{2, "m"}}},
      {"budge", "move", {}},
      {"cease", "stop", {}},
      {"crawl forward", "move forward", {}},
      {"creep forward", "move forward", {}},
      {"halt", "stop", {}},
      {"hurry forward", "move forward", {}},
      {"kindly rotate 90 degrees", "turn <num> deg", {{90, "deg"}}},
      {"locomote forward", "move forward", {}},
      {"march forward", "move forward", {}},
      {"onward", "forward", {}},
      {"onwards two meters", "ahead <num> m", {{2, "m"}}},
      {"pause", "stop", {}},
      {"pivot left", "turn left", {}},
      {"proceed 3 meters", "move <num> m", {{3, "m"}}},
      {"progress forward", "move forward", {}},
      {"quit", "stop", {}},
      {"rearward", "back", {}},
      {"recede", "move back", {}},
      {"remain here", "stay here", {}},
      {"retreat one meter", "move back <num> m", {{1, "m"}}},
      {"revolve", "turn", {}},
      {"rotate 3.14 radians", "turn <num> deg", {{3.14, "rad"}}},
      {"rotate anti-clockwise 30 degrees", "turn counterclockwise <num> deg", {{30, "deg"}}},
      {"scoot forward", "move forward", {}},
      {"shift left", "move left", {}},
      {"spin around", "turn around", {}},
      {"stroll forward", "move forward", {}},
      {"swerve right", "turn right", {}},
      {"swivel left", "turn left", {}},
      {"twirl", "turn", {}},
      {"veer left", "turn left", {}},
      {"whirl around", "turn around", {}},
      {"withdraw", "move back", {}},
      // --- general ---
      {"\"move forward\" 5 meters", "move forward <num> m", {{5, "m"}}},
      {"(move) forward, 5 meters", "move forward <num> m", {{5, "m"}}},
      {"2 and a half meters forward", "<num> m forward", {{2.5, "m"}}},
      {"2 point 5 meters forward", "<num> m forward", {{2.5, "m"}}},
      {"6 inches forward", "<num> m forward", {{6, "inch"}}},
      {"Hey robot, could you please move forward two and a half meters?", "move forward <num> m", {{2.5, "m"}}},
      {"I am behind you", "i am behind you", {}},
      {"I need you to stop", "stop", {}},
      {"I want you to drive two metres ahead please", "move <num> m ahead", {{2, "m"}}},
      {"I want you to go forward 3 meters", "move forward <num> m", {{3, "m"}}},
      {"I'd like you to go forward", "move forward", {}},
      {"I'm on your right, two meters away", "i am on your right <num> m away", {{2, "m"}}},
      {"I'm two meters in front of you", "i am <num> m in front of you", {{2, "m"}}},
      {"MOVE FORWARD 5 METERS", "move forward <num> m", {{5, "m"}}},
      {"Move Forward Five Meters.", "move forward <num> m", {{5, "m"}}},
      {"Turn LEFT!!!", "turn left", {}},
      {"about face", "turn around", {}},
      {"alright move left", "move left", {}},
      {"back up", "move back", {}},
      {"back up 2 feet", "move back <num> m", {{2, "ft"}}},
      {"back up three feet", "move back <num> m", {{3, "ft"}}},
      {"can you move back 2 meters", "move back <num> m", {{2, "m"}}},
      {"come back", "come back", {}},
      {"continue forward 2 meters", "continue forward <num> m", {{2, "m"}}},
      {"could you turn right", "turn right", {}},
      {"do a u-turn", "turn around", {}},
      {"do not turn", "do not move", {}},  // the hold in its trained words
      {"don't go", "do not move", {}},
      {"drive forward", "move forward", {}},
      {"erm, hmm, go back", "move back", {}},
      {"face left", "face left", {}},
      {"first turn left then go forward", "turn left then move forward", {}},
      {"go 2.5m forward", "move <num> m forward", {{2.5, "m"}}},
      {"go a couple of meters forward", "move a couple of m forward", {}},
      {"go a few feet forward", "move <num> m forward", {{3, "ft"}}},  // COMMANDS.md: a few = 3
      {"go a hundred and twenty centimeters forward", "move <num> m forward", {{120, "cm"}}},
      {"go ahead 2 meters", "move ahead <num> m", {{2, "m"}}},
      {"go ahead and move forward 2 meters", "move forward <num> m", {{2, "m"}}},
      {"go ahead and turn left", "turn left", {}},
      {"go back", "move back", {}},
      {"go backward", "move back", {}},
      {"go backwards", "move back", {}},
      {"go farther", "move further", {}},
      {"go forward .5 meters", "move forward <num> m", {{0.5, "m"}}},
      {"go forward 0.75 meters", "move forward <num> m", {{0.75, "m"}}},
      {"go forward 1 inch", "move forward <num> m", {{1, "inch"}}},
      {"go forward 1 km", "move forward <num> m", {{1, "km"}}},
      {"go forward 1 point 5 meters", "move forward <num> m", {{1.5, "m"}}},
      {"go forward 1/2 meter", "move forward <num> m", {{0.5, "m"}}},
      {"go forward 12 inches", "move forward <num> m", {{12, "inch"}}},
      {"go forward 2 m after that turn right", "move forward <num> m then turn right", {{2, "m"}}},
      {"go forward 2 m and after that turn right", "move forward <num> m then turn right", {{2, "m"}}},
      {"go forward 2 meters and a half", "move forward <num> m", {{2.5, "m"}}},
      {"go forward 2 meters and turn left 90 degrees",
       "move forward <num> m then turn left <num> deg",
       {{2, "m"}, {90, "deg"}}},
      {"go forward 2 yards", "move forward <num> m", {{2, "yd"}}},
      {"go forward 2.5", "move forward <num> m", {{2.5, "m"}}},
      {"go forward 2m", "move forward <num> m", {{2, "m"}}},
      {"go forward 2m, turn left, then go 1m",
       "move forward <num> m then turn left then move <num> m",
       {{2, "m"}, {1, "m"}}},
      {"go forward 3 and a half feet", "move forward <num> m", {{3.5, "ft"}}},
      {"go forward 3 foot", "move forward <num> m", {{3, "ft"}}},
      {"go forward 3 ft", "move forward <num> m", {{3, "ft"}}},
      {"go forward 3 metres", "move forward <num> m", {{3, "m"}}},
      {"go forward 3/4 meter", "move forward <num> m", {{0.75, "m"}}},
      {"go forward 30cm", "move forward <num> m", {{30, "cm"}}},
      {"go forward 5in", "move forward <num> m", {{5, "inch"}}},
      {"go forward 6ft", "move forward <num> m", {{6, "ft"}}},
      {"go forward a half meter", "move forward <num> m", {{0.5, "m"}}},
      {"go forward a yard", "move forward <num> m", {{1, "yd"}}},
      {"go forward an inch", "move forward <num> m", {{1, "inch"}}},
      {"go forward eleven meters", "move forward <num> m", {{11, "m"}}},
      {"go forward forty five centimeters", "move forward <num> m", {{45, "cm"}}},
      {"go forward four and a quarter meters", "move forward <num> m", {{4.25, "m"}}},
      {"go forward half a metre", "move forward <num> m", {{0.5, "m"}}},
      {"go forward half meter", "move forward <num> m", {{0.5, "m"}}},
      {"go forward nineteen feet", "move forward <num> m", {{19, "ft"}}},
      {"go forward ninety nine centimeters", "move forward <num> m", {{99, "cm"}}},
      {"go forward one thousand millimeters", "move forward <num> m", {{1000, "mm"}}},
      {"go forward right 3 m", "move diagonally forward right <num> m", {{3, "m"}}},
      {"go forward then turn right after that stop", "move forward then turn right then stop", {}},
      {"go forward thirty centimeters", "move forward <num> m", {{30, "cm"}}},
      {"go forward three point five meters", "move forward <num> m", {{3.5, "m"}}},
      {"go forward two meters", "move forward <num> m", {{2, "m"}}},
      {"go forward two point two five meters", "move forward <num> m", {{2.25, "m"}}},
      {"go forward. turn left. stop.", "move forward then turn left then stop", {}},
      {"go further ahead", "move further ahead", {}},
      {"go left 2 meters and then go right 3 meters",
       "move left <num> m then move right <num> m",
       {{2, "m"}, {3, "m"}}},
      {"go straight", "move straight", {}},
      {"go straight ahead 10 meters", "move straight ahead <num> m", {{10, "m"}}},
      {"go ‘forward’ 2 m", "move forward <num> m", {{2, "m"}}},
      {"head forward", "move forward", {}},
      {"head left 3 ft", "move left <num> m", {{3, "ft"}}},
      {"hello robot, go forward", "move forward", {}},
      {"hey robot turn left", "turn left", {}},
      {"hold on", "hold on", {}},
      {"keep going forward", "move forward", {}},  // WordNet verb "keep going"
      {"make a U-turn", "turn around", {}},
      {"make a u-turn", "turn around", {}},
      {"meteres", "m", {}},
      {"move 1 foot", "move <num> m", {{1, "ft"}}},
      {"move a foot", "move <num> m", {{1, "ft"}}},
      {"move a little bit forward", "move a little forward", {}},
      {"move a meter forward", "move <num> m forward", {{1, "m"}}},
      {"move a tad forward", "move a bit forward", {}},
      {"move back 150 centimeters", "move back <num> m", {{150, "cm"}}},
      {"move back 150 centimetres", "move back <num> m", {{150, "cm"}}},
      {"move back 150 cm", "move back <num> m", {{150, "cm"}}},
      {"move backwards 50 cm", "move back <num> m", {{50, "cm"}}},
      {"move diagonally forward left 2 meters", "move diagonally forward left <num> m", {{2, "m"}}},
      {"move forward 1 m and then turn left 90 degrees",
       "move forward <num> m then turn left <num> deg",
       {{1, "m"}, {90, "deg"}}},
      {"move forward 1 m, then turn left", "move forward <num> m then turn left", {{1, "m"}}},
      {"move forward 1,000 mm", "move forward <num> m", {{1000, "mm"}}},
      {"move forward 2,5 m", "move forward <num> m", {{2.5, "m"}}},  // a decimal comma
      {"move 1,25 metres to the left", "move <num> m to the left", {{1.25, "m"}}},
      {"move forward 2 m", "move forward <num> m", {{2, "m"}}},
      {"move forward 2 meter", "move forward <num> m", {{2, "m"}}},
      {"move forward 2 meters, turn right 90 degrees, then move forward 1 meter",
       "move forward <num> m then turn right <num> deg then move forward <num> m",
       {{2, "m"}, {90, "deg"}, {1, "m"}}},
      {"move forward 2 metre", "move forward <num> m", {{2, "m"}}},
      {"move forward 2 mètres", "move forward <num> m", {{2, "m"}}},
      {"move forward 5 meters!!!", "move forward <num> m", {{5, "m"}}},
      {"move forwards", "move forward", {}},
      {"move half a foot", "move <num> m", {{0.5, "ft"}}},
      {"move half a meter back", "move <num> m back", {{0.5, "m"}}},
      {"move one and a half feet", "move <num> m", {{1.5, "ft"}}},
      {"move one point five meters", "move <num> m", {{1.5, "m"}}},
      {"move several meters ahead", "move several m ahead", {}},
      {"move two meters forward then turn right", "move <num> m forward then turn right", {{2, "m"}}},
      {"moving forward", "move forward", {}},
      {"okay so like move forward", "move forward", {}},
      {"okay turn around", "turn around", {}},
      {"please stop", "stop", {}},
      {"point five meters forward", "<num> m forward", {{0.5, "m"}}},
      {"return", "return", {}},
      {"reverse 2 meters", "move back <num> m", {{2, "m"}}},
      {"roll forward", "move forward", {}},
      {"so, well, just move forward", "move forward", {}},
      {"stay where you are", "stay where you are", {}},
      {"step back", "step back", {}},
      {"stop please", "stop", {}},
      {"stopped", "stop", {}},
      {"take a step forward", "take a step forward", {}},
      {"take two steps forward", "take <num> step forward", {{2, ""}}},
      {"thanks, turn left", "turn left", {}},
      {"the charger is 4 meters to your right", "the charger is <num> m to your right", {{4, "m"}}},
      {"the door is three meters ahead of you", "the door is <num> m ahead of you", {{3, "m"}}},
      {"the kitchen is three meters behind you", "the object is <num> m behind you", {{3, "m"}}},
      {"then turn left", "turn left", {}},
      {"travel forward", "move forward", {}},
      {"turn -30 degrees", "turn <num> deg", {{-30, "deg"}}},
      {"turn 90° left", "turn <num> deg left", {{90, "deg"}}},
      {"turn a little to the left", "turn a little left", {}},
      {"turn a tiny bit right", "turn a bit right", {}},
      {"turn anticlockwise 45 degrees", "turn counterclockwise <num> deg", {{45, "deg"}}},
      {"turn around and come back", "turn around then come back", {}},
      {"turn clockwise", "turn right", {}},
      {"turn counter clockwise", "turn left", {}},
      {"turn counter-clockwise 45 deg", "turn counterclockwise <num> deg", {{45, "deg"}}},
      {"turn counterclockwise 45 degrees", "turn counterclockwise <num> deg", {{45, "deg"}}},
      {"turn left 30deg", "turn left <num> deg", {{30, "deg"}}},
      {"turn left 45 deg", "turn left <num> deg", {{45, "deg"}}},
      {"turn left 45 degree", "turn left <num> deg", {{45, "deg"}}},
      {"turn left a hundred and eighty degrees", "turn left <num> deg", {{180, "deg"}}},
      {"turn left followed by go forward", "turn left then move forward", {}},
      {"turn left one hundred degrees", "turn left <num> deg", {{100, "deg"}}},
      {"turn left, go forward", "turn left then move forward", {}},
      {"turn right 1.57 rad", "turn right <num> deg", {{1.57, "rad"}}},
      {"turn right 180 degrees", "turn right <num> deg", {{180, "deg"}}},
      {"turn right 90°", "turn right <num> deg", {{90, "deg"}}},
      {"turn right now", "turn right", {}},
      {"turn right then move forward 1 meter", "turn right then move forward <num> m", {{1, "m"}}},
      {"turn right two hundred seventy degrees", "turn right <num> deg", {{270, "deg"}}},
      {"turning left", "turn left", {}},
      {"twenty five centimeters forward", "<num> m forward", {{25, "cm"}}},
      {"two thousand three hundred mm forward", "<num> m forward", {{2300, "mm"}}},
      {"uh turn left", "turn left", {}},
      {"um go forward", "move forward", {}},
      {"um, uh, turn... left", "turn left", {}},
      {"uturn", "turn around", {}},
      {"wait", "wait", {}},
      {"walk 10 feet ahead", "move <num> m ahead", {{10, "ft"}}},
      {"walk forward", "move forward", {}},
      {"went back", "move back", {}},
      {"would you mind moving forward", "move forward", {}},
      {"would you mind turning left", "turn left", {}},
      {"would you please go left", "move left", {}},
      {"yeah go right", "move right", {}},
      {"zero point five meters forward", "<num> m forward", {{0.5, "m"}}},
  };
  return p;
}

using test_support::standardizer;

TEST(Standardizer, TableHasAtLeast150Phrasings) {
  EXPECT_GE(phrasings().size(), 150u);
}

TEST(Standardizer, EveryPhrasingGivesItsCanonicalTextAndSlots) {
  for (const auto& p : phrasings()) {
    SCOPED_TRACE(p.input);
    const auto r = standardizer().standardize(p.input);
    EXPECT_EQ(r.status, StandardizeStatus::kOk) << r.message;
    EXPECT_EQ(r.text, p.canonical);
    ASSERT_EQ(r.slots.size(), p.slots.size());
    for (std::size_t i = 0; i < p.slots.size(); ++i) {
      QuantityKind kind;
      const double factor = factorOf(p.slots[i].unit, kind);
      EXPECT_EQ(r.slots[i].spoken_unit, p.slots[i].unit);
      EXPECT_EQ(r.slots[i].kind, kind);
      EXPECT_NEAR(r.slots[i].spoken, p.slots[i].spoken, 1e-9);
      EXPECT_NEAR(r.slots[i].value, p.slots[i].spoken * factor, 1e-9);
    }
  }
}

TEST(Standardizer, CoversEveryExampleOfCommandsMd) {
  const std::vector<std::string> examples = {"move forward 5 meters",
                                             "go back three meters",
                                             "move 4 meters to the left",
                                             "go right five meters",
                                             "go forward-left 2 m",
                                             "turn left",
                                             "turn right",
                                             "turn left 30 degrees",
                                             "rotate clockwise 90",
                                             "turn around",
                                             "u-turn",
                                             "turn slightly right",
                                             "a bit to the left",
                                             "move forward a little",
                                             "a bit further ahead",
                                             "a couple of meters",
                                             "a few meters",
                                             "move forward",
                                             "go left",
                                             "move 2 meters",
                                             "stop",
                                             "stay",
                                             "don't move",
                                             "hold your position",
                                             "I am standing on your left, three meters away",
                                             "the dock is 2 m ahead",
                                             "I'm behind you 3 meters",
                                             "turn left and go forward two meters",
                                             "forward 2 m then left 2 m",
                                             "move forward five",
                                             "4 meters to the left",
                                             "forwrd",
                                             "rigth"};
  std::set<std::string> inputs;
  for (const auto& p : phrasings()) inputs.insert(p.input);
  for (const auto& e : examples) EXPECT_TRUE(inputs.count(e)) << "missing from the table: " << e;
}

TEST(Standardizer, NumberExamplesOfCommandsMd) {
  struct Case {
    const char* text;
    double value;
    QuantityKind kind;
  };
  const std::vector<Case> cases = {{"two and a half", 2.5, QuantityKind::kDistance},
                                   {"one point five", 1.5, QuantityKind::kDistance},
                                   {"a hundred and twenty", 120.0, QuantityKind::kDistance},
                                   {"half a meter", 0.5, QuantityKind::kDistance},
                                   {"a meter", 1.0, QuantityKind::kDistance},
                                   {"2.5", 2.5, QuantityKind::kDistance},
                                   {"2 point 5", 2.5, QuantityKind::kDistance},
                                   {"2 1/2", 2.5, QuantityKind::kDistance},
                                   {"twenty one", 21.0, QuantityKind::kDistance},
                                   {"one hundred twenty", 120.0, QuantityKind::kDistance},
                                   {"zero point two five", 0.25, QuantityKind::kDistance},
                                   {"1,500", 1500.0, QuantityKind::kDistance}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.text);
    const auto r = standardizer().standardize(c.text);
    ASSERT_EQ(r.slots.size(), 1u);
    EXPECT_EQ(r.slots[0].kind, c.kind);
    EXPECT_DOUBLE_EQ(r.slots[0].value, c.value);
  }
}

TEST(Standardizer, FeetAndInchesUseExactFactors) {
  const auto r = standardizer().standardize("go 10 feet then 4 inches then 90 degrees");
  ASSERT_EQ(r.slots.size(), 3u);
  EXPECT_DOUBLE_EQ(r.slots[0].value, 3.048);
  EXPECT_DOUBLE_EQ(r.slots[1].value, 4 * 0.0254);
  EXPECT_DOUBLE_EQ(r.slots[2].value, kPi / 2);
  EXPECT_EQ(r.slots[2].kind, QuantityKind::kAngle);
}

// A hedge before a number leaves the number; "about face" and "turn around" keep their words.
TEST(Standardizer, AHedgeBeforeANumberIsDropped) {
  EXPECT_EQ(standardizer().standardize("could you back up about zero point eight meters").text, "move back <num> m");
  EXPECT_EQ(standardizer().standardize("the door is on your left, roughly 3 m").text,
            "the door is on your left <num> m");
  EXPECT_EQ(standardizer().standardize("rotate approximately 170 degrees to the right").text, "turn <num> deg right");
  EXPECT_EQ(standardizer().standardize("about face").text, "turn around");
  EXPECT_EQ(standardizer().standardize("turn around 180 degrees").text, "turn around <num> deg");
}

TEST(Standardizer, VagueQuantitiesStayWords) {
  for (const char* text : {"go a couple of meters forward", "move a few meters", "move forward a little",
                           "turn slightly left", "a bit further ahead", "move several meters"}) {
    SCOPED_TRACE(text);
    const auto r = standardizer().standardize(text);
    EXPECT_TRUE(r.ok());
    EXPECT_TRUE(r.slots.empty()) << r.text;
  }
}

// The paraphraser's synonyms of "slightly" and "just" ("somewhat", "only") keep their meaning.
TEST(Standardizer, ParaphrasesOfSlightlyAndJustAreNotDropped) {
  EXPECT_EQ(standardizer().standardize("turn left somewhat").text,
            standardizer().standardize("turn left slightly").text);
  EXPECT_EQ(standardizer().standardize("move only 2 m forward").text,
            standardizer().standardize("move 2 m forward").text);
  EXPECT_TRUE(standardizer().standardize("move only 2 m forward").unknown_words.empty());
}

TEST(Standardizer, LemmasAndMisspellings) {
  const auto moving = standardizer().standardize("moving forward");
  ASSERT_FALSE(moving.changes.empty());
  EXPECT_EQ(moving.changes[0].method, WordChange::Method::kLemma);
  EXPECT_EQ(moving.text, "move forward");
  for (const char* typo : {"forwrd", "rigth", "lfet", "trun", "stpo", "clockwize", "metrs"}) {
    SCOPED_TRACE(typo);
    const auto r = standardizer().standardize(typo);
    ASSERT_EQ(r.changes.size(), 1u);
    EXPECT_EQ(r.changes[0].method, WordChange::Method::kSpelling);
  }
  // A real (common) English word is not "corrected" into a vocabulary word.
  EXPECT_EQ(standardizer().standardize("tight").text, "");  // one edit from "right"
  StandardizerOptions no_spelling;
  no_spelling.spelling_correction = false;
  EXPECT_FALSE(Standardizer(no_spelling).standardize("forwrd").ok());
}

TEST(Standardizer, ThreadsGetIdenticalResults) {
  auto work = [](std::vector<std::string>* out) {
    const Standardizer s;  // a fresh cache per run, WordNet shared
    for (int round = 0; round < 20; ++round) {
      for (const auto& p : phrasings()) out->push_back(s.standardize(p.input).text);
    }
  };
  std::vector<std::string> a, b;
  std::thread ta(work, &a), tb(work, &b);
  ta.join();
  tb.join();
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.size(), phrasings().size() * 20);
}

TEST(Standardizer, IsFastOnceWarm) {
  for (const auto& p : phrasings()) standardizer().standardize(p.input);
  const int rounds = 10;
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t chars = 0;
  for (int r = 0; r < rounds; ++r) {
    for (const auto& p : phrasings()) chars += standardizer().standardize(p.input).text.size();
  }
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() /
                    (rounds * phrasings().size());
  EXPECT_GT(chars, 0u);
  // A guard against work per call that should be once per process (reading the pronouncing
  // dictionary takes some 300 ms), loose enough for the sanitizer build on a busy machine; the
  // speed itself is measured side by side in benchmarks/bench_dlm.cpp.
  EXPECT_LT(us, 10000.0) << "mean " << us << " us per command";
  RecordProperty("mean_us_per_command", std::to_string(us));
}

}  // namespace
}  // namespace s2t::dlm::text
