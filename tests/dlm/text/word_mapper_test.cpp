// Words outside the vocabulary (src/word_mapper.h, src/wordnet_mapping.h):
// held-out synonyms reach their motion word through WordNet, unrelated words
// are not forced onto a motion, WordNet's classes and idioms.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "dlm/text/shared_standardizer.h"
#include "dlm/text/standardizer.h"

namespace s2t::dlm::text {
namespace {

using test_support::standardizer;

TEST(Standardizer, HeldOutSynonymsAreMappedThroughWordNet) {
  struct Case {
    const char* word;
    const char* command;
    const char* canonical;
  };
  const std::vector<Case> cases = {
      {"proceed", "proceed 3 meters", "move <num> m"},
      {"advance", "advance two meters", "move <num> m"},
      {"retreat", "retreat one meter", "move back <num> m"},
      {"withdraw", "withdraw", "move back"},
      {"spin", "spin around", "turn around"},
      {"pivot", "pivot left", "turn left"},
      {"swivel", "swivel left", "turn left"},
      {"veer", "veer left", "turn left"},
      {"rotate", "rotate clockwise 90", "turn clockwise <num> deg"},
      {"halt", "halt", "stop"},
      {"freeze", "freeze", "stop"},  // via WordNet's "stop dead", not its "change state, turn"
      {"travel", "travel forward", "move forward"},
      {"scoot", "scoot forward", "move forward"},
      {"cease", "cease", "stop"},
      {"stroll", "stroll forward", "move forward"},
      {"creep", "creep forward", "move forward"},
      {"remain", "remain here", "stay here"},
      {"onward", "onward", "forward"},
      {"rearward", "rearward", "back"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.command);
    EXPECT_FALSE(standardizer().isKnown(c.word)) << "not held out: in the built-in vocabulary";
    const auto r = standardizer().standardize(c.command);
    EXPECT_EQ(r.text, c.canonical);
    ASSERT_FALSE(r.changes.empty());
    EXPECT_EQ(r.changes[0].from, c.word);
    EXPECT_TRUE(r.changes[0].method == WordChange::Method::kSynonym ||
                r.changes[0].method == WordChange::Method::kHypernym);
  }
  // Without WordNet the same words are unknown: the mapping above really is WordNet's.
  StandardizerOptions no_wordnet;
  no_wordnet.use_wordnet = false;
  const auto r = Standardizer(no_wordnet).standardize("pivot");
  EXPECT_EQ(r.status, StandardizeStatus::kNotAMotion);
  EXPECT_EQ(r.unknown_words, std::vector<std::string>{"pivot"});
}

TEST(Standardizer, UnrelatedWordsAreNotForcedOntoMotions) {
  // "correct" is a synonym of the adjective "right" and its verb's hypernym is "change by
  // reversal, turn": it must become neither a direction nor a turn.
  for (const char* text : {"correct", "banana", "coffee", "kitchen", "yesterday", "purple"}) {
    SCOPED_TRACE(text);
    EXPECT_FALSE(standardizer().standardize(text).ok());
  }
}

TEST(Standardizer, WordNetClassesAndIdioms) {
  // Held-out nouns keep the shape of an implicit goal through their hypernyms.
  EXPECT_EQ(standardizer().standardize("the crate sits 3 m to your left").text, "the object is <num> m to your left");
  EXPECT_EQ(standardizer().standardize("my friend is 2 m ahead").text, "my person is <num> m ahead");
  EXPECT_EQ(standardizer().standardize("move a smidge to the left").text, "move a bit to the left");
  // A two-word WordNet verb with an unknown second word.
  EXPECT_EQ(standardizer().standardize("stay put").text, "stay");
  // "-ward" directions.
  EXPECT_EQ(standardizer().standardize("go leftward 2 m").text, "move left <num> m");
  EXPECT_EQ(standardizer().standardize("rightwards").text, "right");
  // The second word of a pair is known: no pair mapping ("spin around" keeps "around").
  EXPECT_EQ(standardizer().standardize("spin around").text, "turn around");
  // A word said as an adjective or adverb is no thing named: "closer" (WordNet's rare noun, a
  // person who closes) stays unknown, as the other words of the command say the move (a small
  // one, which with no direction said goes forward).
  const auto closer = standardizer().standardize("move a little closer");
  EXPECT_EQ(closer.text, "move forward a little");
  EXPECT_EQ(closer.unknown_words, (std::vector<std::string>{"closer"}));
}

// "rear" is in no training text and no rule: WordNet says it is said mostly as a noun, one of
// whose senses is "back", so it reads as that direction and not through its verb sense ("rise",
// a motion). A word said mostly as a verb keeps its verb reading ("crawl 2 m": a move).
TEST(Standardizer, AWordSaidMostlyAsANounReadsAsTheDirectionItsSynonymIs) {
  const auto r = standardizer().standardize("drive rear-right 4 meters");
  EXPECT_EQ(r.text, "move diagonally back right <num> m");
  EXPECT_EQ(standardizer().standardize("drive rear 2 m").text, "move back <num> m");
  EXPECT_EQ(standardizer().standardize("crawl 2 m").text, "move <num> m");
}

// One wording per direction: the network sees each meaning in one form.

TEST(Standardizer, AWordAfterADeterminerIsNotReadAsAMotionVerb) {
  // "exit" and "charging" have motion verbs among their WordNet senses; after "the" they are nouns.
  for (const char* said : {"there is the exit 3 m to your left", "the charging station is 2 m ahead"}) {
    const auto r = standardizer().standardize(said);
    EXPECT_EQ(r.text.find("move"), std::string::npos) << said << " -> " << r.text;
  }
  EXPECT_EQ(standardizer().standardize("take a step back").text.find("step"), 7u);  // a known word stays
}

TEST(Standardizer, AnIngWordAfterTheClausesVerbAndNumberIsNoSecondVerb) {
  // WordNet's "bear" is a verb of carrying: "bearing 65 degrees" says the direction of the move.
  const auto r = standardizer().standardize("travel 8 feet bearing 65 degrees right");
  EXPECT_EQ(r.text, "move <num> m at <num> deg to the right");
  EXPECT_EQ(r.unknown_words, (std::vector<std::string>{"bearing"}));
  // The clause's only verb, and a verb after a sequence marker, stay verbs.
  EXPECT_EQ(standardizer().standardize("would you mind moving 3 meters to the left").text, "move <num> m to the left");
  EXPECT_EQ(standardizer().standardize("move forwards 4 meters followed by rotating right").text,
            "move forward <num> m then turn right");
}

// A recogniser writes what it heard: a word pronounced as a direction, a unit or a motion verb
// (Debian's CMU dictionary) is that word. "wright" and "strait" are in no rule or table.
TEST(Standardizer, AWordThatSoundsAsAVocabularyWordIsThatWord) {
  const auto same = test_support::expectSameReading;
  same("scoot write six yards", "scoot right six yards");
  same("go wright two meters", "go right two meters");
  same("i am eight feat behind you", "i am eight feet behind you");
  same("go strait ahead 3 m", "go straight ahead 3 m");
  const auto r = standardizer().standardize("move write");
  ASSERT_FALSE(r.changes.empty());
  EXPECT_EQ(r.changes.back().from, "write");
  EXPECT_EQ(r.changes.back().to, "right");
  EXPECT_EQ(r.changes.back().method, WordChange::Method::kSound);
  // Numbers sound as ordinary words of a command ("to", "for"): no number is read by its sound.
  EXPECT_EQ(standardizer().standardize("go forward for 2 m").slots.size(), 1u);
  EXPECT_EQ(standardizer().standardize("move to the left").text, "move to the left");
}

TEST(Standardizer, AVerbAfterTheMarkerAfterThatIsAVerb) {
  // "that" of "after that" is no determiner: the verb after it keeps its motion sense.
  EXPECT_EQ(standardizer().standardize("swivel right by 150 deg after that swivel to your left").text,
            "turn right <num> deg then turn left");
  EXPECT_EQ(standardizer().standardize("move forward-left thirty ft after that pivot left").text,
            "move diagonally forward left <num> m then turn left");
  EXPECT_EQ(standardizer().standardize("walk to that door").text, "move to that door");
}

}  // namespace
}  // namespace s2t::dlm::text
