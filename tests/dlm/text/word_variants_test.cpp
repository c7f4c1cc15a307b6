#include "dlm/text/word_variants.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace s2t::dlm::text {
namespace {

bool has(const std::map<std::string, std::vector<std::string>>& read, const std::string& key, const std::string& w) {
  const auto it = read.find(key);
  return it != read.end() && std::find(it->second.begin(), it->second.end(), w) != it->second.end();
}

TEST(WordVariants, KeepsWordsReadAsAMotionWordAndDropsTheRest) {
  StandardizerOptions o;
  o.spelling_correction = false;
  const Standardizer s(o);
  const auto read = wordsReadAs(s, {"forwards", "fives", "move", "xqzv", "pivot", "advance"});
  EXPECT_TRUE(has(read, "forward", "forwards"));  // a canonical variant
  EXPECT_TRUE(has(read, "turn", "pivot"));        // WordNet: pivot is a way to turn
  EXPECT_TRUE(has(read, "move", "advance"));
  // "fives" is only a plural (a lemma change), "move" a known word, "xqzv" nothing.
  EXPECT_EQ(read.count("five"), 0u);
  for (const auto& [word, variants] : read) {
    EXPECT_TRUE(s.standardize(word).ok()) << word << " is a key but no motion";
    for (const auto& v : variants) EXPECT_TRUE(v != "move" && v != "xqzv" && v != "fives") << v;
  }
}

TEST(WordVariants, TimesSaidCountsCommonMotionSensesOfTheWordAsWritten) {
  // "walk" is common as a verb of motion, "perambulate" rare; "walks" is only an inflected form
  // (the corpus says base forms), "grow" common only in senses of change.
  EXPECT_GT(timesSaid("walk"), 100);
  EXPECT_GT(timesSaid("walk"), 10 * std::max(1, timesSaid("perambulate")));
  EXPECT_EQ(timesSaid("walks"), 0);
  EXPECT_EQ(timesSaid("grow"), 0);
  EXPECT_GT(timesSaid("ahead"), 0);  // adverbs count
  EXPECT_EQ(timesSaid("xqzv"), 0);
}

}  // namespace
}  // namespace s2t::dlm::text
