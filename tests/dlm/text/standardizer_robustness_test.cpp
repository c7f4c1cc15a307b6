// The standardizer against what a hostile or careless user types: filler,
// empty text, nonsense, huge and non-ASCII input, random bytes; unknown words
// kept on request.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "core/random.h"
#include "dlm/text/shared_standardizer.h"
#include "dlm/text/standardizer.h"

namespace s2t::dlm::text {
namespace {

using test_support::standardizer;

TEST(Standardizer, FillerAloneIsEmpty) {
  for (const char* text : {"um", "please", "hey robot", "okay", "um, please... okay", "thank you"}) {
    SCOPED_TRACE(text);
    const auto r = standardizer().standardize(text);
    EXPECT_EQ(r.status, StandardizeStatus::kEmpty);
    EXPECT_FALSE(r.message.empty());
  }
}

TEST(Standardizer, EmptyAndWhitespace) {
  for (const char* text : {"", " ", "\t\n  \r", "...", "?!,;"}) {
    const auto r = standardizer().standardize(text);
    EXPECT_EQ(r.status, StandardizeStatus::kEmpty);
    EXPECT_EQ(r.text, "");
    EXPECT_TRUE(r.segments.empty());
    EXPECT_NE(r.message.find("empty"), std::string::npos);
  }
}

TEST(Standardizer, NonsenseIsNotAMotion) {
  const auto r = standardizer().standardize("banana purple");
  EXPECT_EQ(r.status, StandardizeStatus::kNotAMotion);
  EXPECT_EQ(r.text, "object");  // WordNet: a banana is a physical object; still no motion
  EXPECT_EQ(r.unknown_words, (std::vector<std::string>{"purple"}));
  EXPECT_NE(r.message.find("not a motion"), std::string::npos);
  EXPECT_NE(r.message.find("purple"), std::string::npos);
  const auto gibberish = standardizer().standardize("blorp zxqv");
  EXPECT_EQ(gibberish.status, StandardizeStatus::kNotAMotion);
  EXPECT_NE(gibberish.message.find("no known word"), std::string::npos);
  EXPECT_EQ(standardizer().standardize("what is your name").status, StandardizeStatus::kNotAMotion);
  EXPECT_STREQ(toString(StandardizeStatus::kNotAMotion), "not a motion");
}

// A place named with nothing of where it is cannot be found on a map of obstacles: asked, not guessed.
TEST(Standardizer, AGoalNamedButNotPlacedAsksWhere) {
  for (const char* said : {"go to the kitchen", "come here", "follow me", "go over there", "walk toward the door",
                           "turn left and then go to the kitchen"}) {
    const auto r = standardizer().standardize(said);
    EXPECT_EQ(r.status, StandardizeStatus::kUnplacedGoal) << said << " -> " << r.text;
    EXPECT_NE(r.message.find("where is that"), std::string::npos) << said;
    EXPECT_FALSE(r.ok()) << said;
  }
  // Read as ever, only answered otherwise.
  EXPECT_EQ(standardizer().standardize("come here").text, "come here");
  EXPECT_EQ(standardizer().standardize("go next to the door").text, "move next to the door");
  EXPECT_EQ(standardizer().standardize("go towards the door").status, StandardizeStatus::kUnplacedGoal);
  EXPECT_EQ(standardizer().standardize("go towards the door").text, "move toward the door");
  for (const char* said : {"go to the door, it is 3 m ahead of you", "come to me, I'm 2 m behind you",
                           "move to the left", "move", "go forward a bit", "come here, I'm on your right",
                           "go to the kitchen, two metres to your left", "turn left to face the door"}) {
    const auto r = standardizer().standardize(said);
    EXPECT_EQ(r.status, StandardizeStatus::kOk) << said << " -> " << r.text;
  }
  EXPECT_STREQ(toString(StandardizeStatus::kUnplacedGoal), "unplaced goal");
}

TEST(Standardizer, TenThousandCharacterCommandIsCappedAndSaysSo) {
  std::string big;
  while (big.size() < 10000) big += "move forward two meters then turn left ";
  big.resize(10000);
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = standardizer().standardize(big);
  const auto ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(r.truncated);
  EXPECT_NE(r.message.find("truncated"), std::string::npos);
  EXPECT_LE(r.slots.size(), standardizer().options().max_words);
  // The cap bounds the work: a guard against readings that grow past it, loose enough for the
  // sanitizer build on a busy machine (speed is benchmarks/bench_dlm.cpp's to measure).
  EXPECT_LT(ms, 1000.0);

  const auto blob = standardizer().standardize(std::string(10000, 'x'));
  EXPECT_EQ(blob.status, StandardizeStatus::kNotAMotion);
  EXPECT_TRUE(blob.truncated);
  ASSERT_EQ(blob.unknown_words.size(), 1u);
  EXPECT_LT(blob.unknown_words[0].size(), 100u);  // reported by its start, not 2,000 bytes
}

TEST(Standardizer, WordCapIsConfigurable) {
  StandardizerOptions o;
  o.max_words = 3;
  const auto r = Standardizer(o).standardize("move forward two meters then turn left");
  EXPECT_TRUE(r.truncated);
  EXPECT_EQ(r.text, "move forward <num> m");
}

TEST(Standardizer, NonAsciiInputGetsAClearAnswer) {
  const auto accented = standardizer().standardize("move forward 2 m\xc3\xa8tres");
  EXPECT_TRUE(accented.ok());
  EXPECT_TRUE(accented.non_ascii);
  EXPECT_EQ(accented.text, "move forward <num> m");
  EXPECT_NE(accented.message.find("non-ASCII"), std::string::npos);

  const auto degree = standardizer().standardize("turn left 45\xc2\xb0");
  ASSERT_EQ(degree.slots.size(), 1u);
  EXPECT_EQ(degree.slots[0].kind, QuantityKind::kAngle);

  const auto chinese = standardizer().standardize("\xe5\x90\x91\xe5\x89\x8d\xe8\xb5\xb0");
  EXPECT_EQ(chinese.status, StandardizeStatus::kEmpty);
  EXPECT_TRUE(chinese.non_ascii);
  EXPECT_FALSE(chinese.message.empty());

  const auto invalid = standardizer().standardize("\xff\xfe move \xc3 forward \xed\xa0\x80");
  EXPECT_TRUE(invalid.ok());
  EXPECT_TRUE(invalid.invalid_utf8);
  EXPECT_EQ(invalid.text, "move forward");
  EXPECT_NE(invalid.message.find("UTF-8"), std::string::npos);

  const auto nul = standardizer().standardize(std::string("move\0forward", 12));
  EXPECT_EQ(nul.text, "move forward");
}

TEST(Standardizer, RandomBytesNeverCrash) {
  core::SplitMix64 rng(7);
  for (int i = 0; i < 300; ++i) {
    std::string s(rng.below(300), ' ');
    for (auto& c : s) c = static_cast<char>(rng.next() & 0xFF);
    StandardizedCommand r;
    EXPECT_NO_THROW(r = standardizer().standardize(s));
    EXPECT_EQ(r.slots.size(), static_cast<std::size_t>(std::count(r.text.begin(), r.text.end(), '<')));
  }
}

TEST(Standardizer, UnknownWordsCanBeKeptAndVocabularyExtended) {
  const char* text = "the blorp is three meters behind you";
  // Dropped, the unknown noun leaves its statement of place unnamed: the goal ("the target is").
  EXPECT_EQ(standardizer().standardize(text).text, "the target is <num> m behind you");
  StandardizerOptions keep;
  keep.keep_unknown_words = true;
  EXPECT_EQ(Standardizer(keep).standardize(text).text, "the blorp is <num> m behind you");
  StandardizerOptions extra;
  extra.extra_vocabulary = {"kitchen", "[PAD]", "<num>"};
  const Standardizer with_extra(extra);
  EXPECT_TRUE(with_extra.isKnown("kitchen"));
  EXPECT_FALSE(with_extra.isKnown("[PAD]"));
  EXPECT_EQ(with_extra.standardize("go to the kitchn").text, "move to the kitchen");
}

}  // namespace
}  // namespace s2t::dlm::text
