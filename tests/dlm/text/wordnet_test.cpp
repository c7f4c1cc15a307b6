#include "dlm/text/wordnet.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <thread>
#include <vector>

namespace s2t::dlm::text {
namespace {

bool has(const std::vector<std::string>& words, const std::string& w) {
  return std::find(words.begin(), words.end(), w) != words.end();
}

const WordNet& wn() {
  const WordNet& w = WordNet::instance();
  if (!w.available()) ADD_FAILURE() << w.describe();
  return w;
}

TEST(WordNet, IsAvailable) {
  EXPECT_TRUE(wn().available()) << wn().describe();
}

TEST(WordNet, LemmaOfInflectedForms) {
  EXPECT_EQ(wn().lemma("moving", PartOfSpeech::kVerb), "move");
  EXPECT_EQ(wn().lemma("went", PartOfSpeech::kVerb), "go");
  EXPECT_EQ(wn().lemma("turned", PartOfSpeech::kVerb), "turn");
  EXPECT_EQ(wn().lemma("feet", PartOfSpeech::kNoun), "foot");
  EXPECT_EQ(wn().lemma("Meters", PartOfSpeech::kNoun), "meter");
  // Already a base form: returned as is; unknown: returned unchanged.
  EXPECT_EQ(wn().lemma("move", PartOfSpeech::kVerb), "move");
  EXPECT_EQ(wn().lemma("qzxv", PartOfSpeech::kVerb), "qzxv");
}

TEST(WordNet, ContainsAndKnows) {
  EXPECT_TRUE(wn().contains("rotate", PartOfSpeech::kVerb));
  EXPECT_FALSE(wn().contains("rotate", PartOfSpeech::kAdverb));
  EXPECT_TRUE(wn().knows("retreating"));
  EXPECT_FALSE(wn().knows("forwrd"));
  EXPECT_FALSE(wn().knows(""));
}

TEST(WordNet, SynonymsAndHypernyms) {
  const auto halt = wn().synonyms("halt", PartOfSpeech::kVerb);
  EXPECT_TRUE(has(halt, "stop"));
  EXPECT_FALSE(has(halt, "halt"));  // the word itself is not its own synonym
  const auto proceed = wn().synonyms("proceed", PartOfSpeech::kVerb, 2);
  EXPECT_TRUE(has(proceed, "go forward"));  // multi-word expressions use spaces
  EXPECT_TRUE(has(wn().hypernyms("pivot", PartOfSpeech::kVerb), "turn"));
  EXPECT_TRUE(has(wn().hypernyms("spin", PartOfSpeech::kVerb, 2), "turn"));
  EXPECT_FALSE(has(wn().hypernyms("spin", PartOfSpeech::kVerb, 1), "turn"));
  EXPECT_FALSE(wn().senses("rotate", PartOfSpeech::kVerb).empty());
  EXPECT_EQ(wn().senses("rotate", PartOfSpeech::kVerb, 1).size(), 1u);
}

TEST(WordNet, RelateFindsKnownWords) {
  auto known = [](const std::string& w) { return w == "turn" || w == "move back" || w == "stop"; };
  auto spin = wn().relate("spin", known);
  ASSERT_TRUE(spin.has_value());
  EXPECT_EQ(spin->known, "turn");
  EXPECT_EQ(spin->kind, WordRelation::Kind::kHypernym);
  EXPECT_EQ(spin->depth, 2u);
  auto retreat = wn().relate("retreating", known);
  ASSERT_TRUE(retreat.has_value());
  EXPECT_EQ(retreat->known, "move back");
  EXPECT_EQ(retreat->kind, WordRelation::Kind::kSynonym);
  EXPECT_FALSE(wn().relate("banana", known).has_value());
}

TEST(WordNet, FrequencyProxy) {
  EXPECT_GT(wn().taggedCount("rite", PartOfSpeech::kNoun), 0);
  EXPECT_EQ(wn().taggedCount("tern", PartOfSpeech::kNoun), 0);
}

TEST(WordNet, SensesNameTheirLexicographerFile) {
  // lexnames: 38 verb.motion, 30 verb.change; walk's first verb sense is a motion, grow's a change.
  const auto walk = wn().senses("walk", PartOfSpeech::kVerb, 1);
  ASSERT_EQ(walk.size(), 1u);
  EXPECT_EQ(walk[0].lexicographer_file, 38);
  const auto grow = wn().senses("grow", PartOfSpeech::kVerb, 1);
  ASSERT_EQ(grow.size(), 1u);
  EXPECT_EQ(grow[0].lexicographer_file, 30);
}

TEST(WordNet, BadInputIsUnknownNotACrash) {
  const std::string long_word(10000, 'a');
  EXPECT_TRUE(wn().baseForms(long_word, PartOfSpeech::kNoun).empty());
  EXPECT_TRUE(wn().senses("caf\xc3\xa9", PartOfSpeech::kNoun).empty());
  EXPECT_TRUE(wn().synonyms("%s%s%n", PartOfSpeech::kVerb).empty());
  EXPECT_FALSE(wn().contains(std::string("mo\0ve", 5), PartOfSpeech::kVerb));
}

TEST(WordNet, TwoThreadsGetTheSameAnswers) {
  const std::vector<std::string> words = {"moving",   "rotating", "halted",   "spins",  "proceeding",
                                          "advanced", "retreats", "pivoting", "walked", "ran"};
  auto work = [&](std::vector<std::string>* out) {
    for (int round = 0; round < 50; ++round) {
      for (const auto& w : words) {
        out->push_back(WordNet::instance().lemma(w, PartOfSpeech::kVerb));
        out->push_back(std::to_string(WordNet::instance().synonyms(w, PartOfSpeech::kVerb).size()));
      }
    }
  };
  std::vector<std::string> a, b;
  std::thread ta(work, &a), tb(work, &b);
  ta.join();
  tb.join();
  ASSERT_EQ(a.size(), words.size() * 2 * 50);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a[0], "move");
}

}  // namespace
}  // namespace s2t::dlm::text
