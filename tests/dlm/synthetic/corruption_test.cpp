#include "dlm/synthetic/corruption.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace s2t::dlm::synthetic {
namespace {

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}

const std::string kCommand = "please move forward five meters then turn left";

TEST(Corruption, SameSeedSameOutputDifferentSeedsVary) {
  for (auto kind : {CorruptionKind::kWordDropout, CorruptionKind::kTruncation, CorruptionKind::kMixedSpeaker}) {
    SCOPED_TRACE(toString(kind));
    std::set<std::string> outputs;
    for (std::uint64_t seed = 0; seed < 50; ++seed) {
      const auto a = corrupt(kCommand, kind, seed);
      const auto b = corrupt(kCommand, kind, seed);
      EXPECT_EQ(a.text, b.text);
      EXPECT_EQ(a.kind, kind);
      EXPECT_TRUE(a.changed);
      outputs.insert(a.text);
    }
    EXPECT_GT(outputs.size(), 3u);
  }
}

TEST(Corruption, WordDropoutRemovesExactlyOneKeyword) {
  std::set<std::string> dropped;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const auto c = dropWord(kCommand, seed);
    const auto before = words(kCommand), after = words(c.text);
    ASSERT_EQ(after.size() + 1, before.size());
    ASSERT_EQ(c.removed.size(), 1u);
    EXPECT_NE(c.removed[0], "please");  // filler and function words are not keywords
    EXPECT_NE(c.removed[0], "then");
    // The rest is untouched and in order.
    auto it = std::find(before.begin(), before.end(), c.removed[0]);
    std::vector<std::string> expected = before;
    expected.erase(expected.begin() + (it - before.begin()));
    EXPECT_EQ(after, expected);
    dropped.insert(c.removed[0]);
  }
  EXPECT_EQ(dropped, (std::set<std::string>{"move", "forward", "five", "meters", "turn", "left"}));
  // With no keyword at all, any word may go.
  EXPECT_EQ(words(dropWord("please the", 3).text).size(), 1u);
}

TEST(Corruption, TruncationKeepsAPrefix) {
  const auto before = words(kCommand);
  std::set<std::size_t> lengths;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const auto c = truncateSentence(kCommand, seed);
    const auto after = words(c.text);
    ASSERT_GE(after.size(), 1u);
    ASSERT_LT(after.size(), before.size());
    EXPECT_TRUE(std::equal(after.begin(), after.end(), before.begin()));
    EXPECT_EQ(after.size() + c.removed.size(), before.size());
    lengths.insert(after.size());
  }
  EXPECT_GE(lengths.size(), 3u);
  CorruptionOptions o;
  o.keep_min_fraction = o.keep_max_fraction = 0.5;
  EXPECT_EQ(truncateSentence("a b c d e f", 1, o).text, "a b c");
}

TEST(Corruption, MixedSpeakerInsertsIrrelevantWords) {
  const auto before = words(kCommand);
  const auto& pool = defaultIrrelevantWords();
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const auto c = mixSpeaker(kCommand, seed);
    const auto after = words(c.text);
    ASSERT_GE(c.inserted.size(), 1u);
    ASSERT_LE(c.inserted.size(), 3u);
    EXPECT_EQ(after.size(), before.size() + c.inserted.size());
    for (const auto& w : c.inserted) EXPECT_NE(std::find(pool.begin(), pool.end(), w), pool.end());
    // Removing the inserted words gives the original back, in order.
    std::vector<std::string> rest = after;
    for (const auto& w : c.inserted) rest.erase(std::find(rest.begin(), rest.end(), w));
    EXPECT_EQ(rest, before);
  }
  CorruptionOptions o;
  o.motion_word_probability = 1.0;
  o.insert_min_words = o.insert_max_words = 2;
  const auto m = mixSpeaker("go forward", 5, o);
  ASSERT_EQ(m.inserted.size(), 2u);
  const auto& motion = defaultMotionWords();
  for (const auto& w : m.inserted) EXPECT_NE(std::find(motion.begin(), motion.end(), w), motion.end());
}

TEST(Corruption, DegenerateInputIsLeftAlone) {
  for (auto kind : {CorruptionKind::kWordDropout, CorruptionKind::kTruncation, CorruptionKind::kMixedSpeaker}) {
    const auto c = corrupt("   ", kind, 1);
    EXPECT_FALSE(c.changed);
    EXPECT_EQ(c.text, "");
  }
  EXPECT_FALSE(truncateSentence("stop", 1).changed);
  EXPECT_EQ(truncateSentence("stop", 1).text, "stop");
  EXPECT_TRUE(dropWord("stop", 1).changed);
  EXPECT_EQ(dropWord("stop", 1).text, "");
}

TEST(Corruption, KindsUseIndependentStreams) {
  // The same seed must not make e.g. dropout and truncation always pick the same position.
  int same = 0;
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    const auto d = dropWord("a1 a2 a3 a4 a5 a6 a7 a8 a9 a10", seed);
    const auto t = truncateSentence("a1 a2 a3 a4 a5 a6 a7 a8 a9 a10", seed);
    if (d.removed[0] == t.removed[0]) ++same;
  }
  EXPECT_LT(same, 50);
}

TEST(Corruption, OurKindsKeepTheirBytesBesideThePaperKinds) {
  // Outputs of the three original kinds before the paper's kinds were added: appending kinds
  // must not move their random streams (datasets and reported robustness numbers depend on it).
  EXPECT_EQ(dropWord(kCommand, 1).text, "please move five meters then turn left");
  EXPECT_EQ(dropWord(kCommand, 2).text, "please move forward five then turn left");
  EXPECT_EQ(truncateSentence(kCommand, 1).text, "please move forward");
  EXPECT_EQ(truncateSentence(kCommand, 2).text, "please move forward five meters");
  EXPECT_EQ(mixSpeaker(kCommand, 1).text, "please move lunch forward five printer meters then turn left");
  EXPECT_EQ(mixSpeaker(kCommand, 7).text, "please maybe move forward five meters then turn left");
}

CorruptionOptions otherSpeakers() {
  CorruptionOptions o;
  o.other_commands = {"go right two meters", "turn around", kCommand};
  return o;
}

TEST(PaperCorruption, SameSeedSameOutputDifferentSeedsVary) {
  for (auto kind :
       {CorruptionKind::kPaperDropout, CorruptionKind::kPaperTruncation, CorruptionKind::kPaperMixedSpeaker}) {
    SCOPED_TRACE(toString(kind));
    std::set<std::string> outputs;
    for (std::uint64_t seed = 0; seed < 50; ++seed) {
      const auto a = corrupt(kCommand, kind, seed, otherSpeakers());
      const auto b = corrupt(kCommand, kind, seed, otherSpeakers());
      EXPECT_EQ(a.text, b.text);
      EXPECT_EQ(a.kind, kind);
      EXPECT_TRUE(a.changed);
      outputs.insert(a.text);
    }
    EXPECT_GT(outputs.size(), 3u);
  }
}

TEST(PaperCorruption, SingleWordDropoutMayDropAnyWordFunctionWordsIncluded) {
  const auto before = words(kCommand);
  std::set<std::string> dropped;
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    const auto c = dropAnyWord(kCommand, seed);
    ASSERT_EQ(c.removed.size(), 1u);
    auto expected = before;
    expected.erase(std::find(expected.begin(), expected.end(), c.removed[0]));
    EXPECT_EQ(words(c.text), expected);
    dropped.insert(c.removed[0]);
  }
  // Unlike dropWord, "please" and "then" go too: every word of the command is reachable.
  EXPECT_EQ(dropped, std::set<std::string>(before.begin(), before.end()));
  EXPECT_EQ(dropAnyWord("stop", 3).text, "");
  EXPECT_TRUE(dropAnyWord("stop", 3).changed);
}

TEST(PaperCorruption, TruncationKeepsAPrefixOfAnyLengthButTheWhole) {
  const auto before = words(kCommand);
  std::set<std::size_t> lengths;
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    const auto c = truncatePaper(kCommand, seed);
    const auto after = words(c.text);
    ASSERT_GE(after.size(), 1u);
    ASSERT_LT(after.size(), before.size());
    EXPECT_TRUE(std::equal(after.begin(), after.end(), before.begin()));
    EXPECT_EQ(std::vector<std::string>(before.begin() + after.size(), before.end()), c.removed);
    lengths.insert(after.size());
  }
  // Every length from one word to all but the last (no fraction window, unlike ours).
  EXPECT_EQ(lengths.size(), before.size() - 1);
  // Two words: the only partial command is the first word.
  EXPECT_EQ(truncatePaper("go left", 9).text, "go");
}

TEST(PaperCorruption, MixedSpeakerInsertsARunOfAnotherCommandsWords) {
  const auto before = words(kCommand);
  std::set<std::string> sources;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    const auto c = mixOtherSpeaker(kCommand, seed, otherSpeakers());
    ASSERT_GE(c.inserted.size(), 1u);
    ASSERT_LE(c.inserted.size(), 3u);
    const auto after = words(c.text);
    ASSERT_EQ(after.size(), before.size() + c.inserted.size());
    // The run is contiguous in the text and in one of the other commands (never the text itself).
    const auto at = std::search(after.begin(), after.end(), c.inserted.begin(), c.inserted.end());
    ASSERT_NE(at, after.end());
    std::string source;
    for (const std::string other : {"go right two meters", "turn around"}) {
      const auto ow = words(other);
      if (std::search(ow.begin(), ow.end(), c.inserted.begin(), c.inserted.end()) != ow.end()) source = other;
    }
    ASSERT_FALSE(source.empty()) << c.text;
    sources.insert(source);
    // Taking the run out gives the command back.
    bool restores = false;
    for (auto it = after.begin(); it + c.inserted.size() <= after.end(); ++it) {
      if (!std::equal(c.inserted.begin(), c.inserted.end(), it)) continue;
      std::vector<std::string> rest(after.begin(), it);
      rest.insert(rest.end(), it + c.inserted.size(), after.end());
      restores = restores || rest == before;
    }
    EXPECT_TRUE(restores) << c.text;
  }
  EXPECT_EQ(sources.size(), 2u);
  CorruptionOptions one = otherSpeakers();
  one.insert_min_words = one.insert_max_words = 5;  // longer than "turn around": capped at it
  one.other_commands = {"turn around"};
  EXPECT_EQ(mixOtherSpeaker("stop", 4, one).inserted, (std::vector<std::string>{"turn", "around"}));
}

TEST(PaperCorruption, DegenerateInputIsLeftAloneAndNoOtherSpeakerIsAnError) {
  for (auto kind :
       {CorruptionKind::kPaperDropout, CorruptionKind::kPaperTruncation, CorruptionKind::kPaperMixedSpeaker}) {
    const auto c = corrupt(" \t ", kind, 1, otherSpeakers());
    EXPECT_FALSE(c.changed);
    EXPECT_EQ(c.text, "");
  }
  EXPECT_FALSE(truncatePaper("stop", 1).changed);
  EXPECT_EQ(truncatePaper("stop", 1).text, "stop");
  EXPECT_THROW(mixOtherSpeaker("go left", 1, {}), std::invalid_argument);
  CorruptionOptions self;
  self.other_commands = {"go  left", "   "};  // the text itself, respaced, and nothing
  EXPECT_THROW(mixOtherSpeaker("go left", 1, self), std::invalid_argument);
}

TEST(PaperCorruption, EveryKindHasADistinctName) {
  std::set<std::string> names;
  for (auto kind : allCorruptionKinds()) names.insert(toString(kind));
  EXPECT_EQ(names.size(), 6u);
  EXPECT_EQ(names.count("unknown"), 0u);
}

}  // namespace
}  // namespace s2t::dlm::synthetic
