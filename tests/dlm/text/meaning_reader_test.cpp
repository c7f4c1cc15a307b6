// The reader of words nobody taught (src/meaning_reader.h) and the noun classes it sits beside
// (src/wordnet_mapping.h): a word no table names is read by its WordNet meaning, an unrelated
// word stays unknown, and ordinary nouns are not rewritten by their rare senses.
//
// Why these words qualify: none of "contraclockwise", "slight", "amble", "saunter", "toddle"
// or "trudge" appears in the standardizer's lexicon or rules (grep over dlm/ finds "slight"
// in comments and identifiers only) nor in any text of `dlm-dataset generate --seed 1` (train,
// test and blind sets), so nothing but the reader can have taught them. "marginally",
// "fractionally" and "anticlockwise" do not qualify: "anticlockwise" is in the canonical
// table, "marginally" is a held-out word of the test set, and WordNet has no small-degree
// sense for either "marginally" or "fractionally".

#include "dlm/text/src/meaning_reader.h"

#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "dlm/text/shared_standardizer.h"
#include "dlm/text/src/vocabulary.h"
#include "dlm/text/standardizer.h"
#include "dlm/text/wordnet.h"

namespace s2t::dlm::text {
namespace {

using test_support::standardizer;

bool hasChangeTo(const StandardizedCommand& r, const std::string& to) {
  for (const auto& c : r.changes) {
    if (c.to == to) return true;
  }
  return false;
}

TEST(MeaningReader, ReadsAWordNoRuleNames) {
  ASSERT_TRUE(WordNet::instance().available()) << WordNet::instance().describe();
  struct Case {
    const char* word;
    const char* command;
    const char* same_as;  // the command in words the standardizer was taught
    const char* to;
  };
  const std::vector<Case> cases = {
      {"contraclockwise", "turn contraclockwise 30 degrees", "turn counterclockwise 30 degrees", "counterclockwise"},
      {"slight", "turn slight left", "turn slightly left", "slightly"},
  };
  StandardizerOptions no_reader;
  no_reader.read_meanings = false;
  const Standardizer without(no_reader);
  for (const auto& c : cases) {
    SCOPED_TRACE(c.command);
    EXPECT_FALSE(standardizer().isKnown(c.word)) << "not untaught: in the built-in vocabulary";
    const auto r = standardizer().standardize(c.command);
    EXPECT_EQ(r.text, standardizer().standardize(c.same_as).text);
    EXPECT_TRUE(r.unknown_words.empty());
    bool read = false;
    for (const auto& change : r.changes) {
      if (change.from == c.word) {
        EXPECT_EQ(change.to, c.to);
        EXPECT_EQ(change.method, WordChange::Method::kMeaning);
        read = true;
      }
    }
    EXPECT_TRUE(read) << "no change lists the word";
    // Without the reader the word is dropped: the mapping above is the reader's alone.
    EXPECT_EQ(without.standardize(c.command).unknown_words, std::vector<std::string>{c.word});
  }
}

TEST(MeaningReader, ReadsMotionVerbsByTheirDefinitions) {
  // The standardizer's WordNet hypernym rule also knows these; here the reader alone reads
  // them, from "walk leisurely" (the definition's head) and the hypernym walk -> travel.
  ASSERT_TRUE(WordNet::instance().available());
  const detail::Vocabulary vocabulary({});
  for (const char* word : {"amble", "saunter", "toddle", "trudge"}) {
    SCOPED_TRACE(word);
    EXPECT_FALSE(vocabulary.isKnown(word));
    const auto m = detail::readMeaning(word, vocabulary);
    ASSERT_TRUE(m.has_value());
    EXPECT_EQ(m->to, detail::Words{"move"});
    EXPECT_EQ(m->method, WordChange::Method::kMeaning);
  }
}

TEST(MeaningReader, UnrelatedWordsStayUnknown) {
  ASSERT_TRUE(WordNet::instance().available());
  const detail::Vocabulary vocabulary({});
  // "acidify" is defined as "turn into acid" and "biggish" as "somewhat big": one piece of
  // evidence each (the definition's head), below the threshold, so neither becomes a turn or
  // a small degree.
  for (const char* word : {"banana", "purple", "democracy", "acidify", "biggish"}) {
    SCOPED_TRACE(word);
    EXPECT_FALSE(detail::readMeaning(word, vocabulary).has_value());
    const auto r = standardizer().standardize(word);
    EXPECT_FALSE(r.ok());
    if (std::string(word) == "banana") {
      // A fruit is a natural object, and a noun class is no motion: "banana" is "object".
      EXPECT_EQ(r.text, "object");
      continue;
    }
    EXPECT_EQ(r.unknown_words, std::vector<std::string>{word});
    EXPECT_TRUE(r.changes.empty());
  }
  const auto weak = detail::weighMeaning("acidify");
  ASSERT_TRUE(weak.has_value());
  EXPECT_LT(weak->score, detail::kThreshold);
}

TEST(MeaningReader, OrdinaryNounsKeepTheirCommonSense) {
  // "direction" is first a path (a location: a physical object, not a thing), "distance" first
  // a property, "hand" first the limb; their object and person senses are rare.
  for (const char* word : {"direction", "distance", "hand"}) {
    SCOPED_TRACE(word);
    const auto r = standardizer().standardize(std::string("the ") + word + " is 2 m ahead");
    EXPECT_FALSE(hasChangeTo(r, "object"));
    EXPECT_FALSE(hasChangeTo(r, "person"));
    EXPECT_EQ(r.unknown_words, std::vector<std::string>{word});
  }
  // Common senses still make classes: a crate is an artifact, a friend a person, and a table
  // is furniture in a second sense seen half as often as the first (a tabular array).
  EXPECT_EQ(standardizer().standardize("the crate is 2 m ahead").text, "the object is <num> m ahead");
  EXPECT_EQ(standardizer().standardize("my friend is 2 m ahead").text, "my person is <num> m ahead");
  EXPECT_EQ(standardizer().standardize("the table is 2 m ahead").text, "the object is <num> m ahead");
  // A noun no sense of which was ever tagged has no common sense to prefer: "pallet" is first a
  // palette, then the platform goods stand on.
  EXPECT_EQ(standardizer().standardize("the pallet is 2 m ahead").text, "the object is <num> m ahead");
}

TEST(MeaningReader, SameWordSameReadingOnEveryThread) {
  const std::vector<std::string> words = {"contraclockwise", "slight", "amble", "banana", "hand"};
  std::vector<std::string> expected;
  for (const auto& w : words) expected.push_back(Standardizer().standardize("move " + w).text);
  std::vector<std::vector<std::string>> got(4);
  std::vector<std::thread> threads;
  const Standardizer shared;
  for (std::size_t t = 0; t < got.size(); ++t) {
    threads.emplace_back([&, t] {
      for (const auto& w : words) got[t].push_back(shared.standardize("move " + w).text);
    });
  }
  for (auto& th : threads) th.join();
  for (const auto& g : got) EXPECT_EQ(g, expected);
}

}  // namespace
}  // namespace s2t::dlm::text
