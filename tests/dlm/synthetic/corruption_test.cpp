#include "dlm/synthetic/corruption.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>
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

}  // namespace
}  // namespace s2t::dlm::synthetic
