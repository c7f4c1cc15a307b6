#include "dlm/text/tokenizer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "dlm/text/standardizer.h"

namespace s2t::dlm::text {
namespace {

std::vector<StandardizedCommand> corpus() {
  const Standardizer s;
  std::vector<StandardizedCommand> out;
  for (const char* t :
       {"move forward 5 meters", "go back three meters", "turn left 30 degrees", "turn left and go forward two meters",
        "move forward a little", "stop", "turn right", "move forward 2 m then turn right 90 degrees"}) {
    out.push_back(s.standardize(t));
  }
  return out;
}

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "s2t_tokenizer_" + name;
}

TEST(Tokenizer, SpecialTokensComeFirst) {
  const auto tok = Tokenizer::build(corpus());
  ASSERT_GT(tok.size(), 6u);
  EXPECT_EQ(tok.token(Tokenizer::kPad), "[PAD]");
  EXPECT_EQ(tok.token(Tokenizer::kUnk), "[UNK]");
  EXPECT_EQ(tok.token(Tokenizer::kCls), "[CLS]");
  EXPECT_EQ(tok.token(Tokenizer::kSep), "[SEP]");
  EXPECT_EQ(tok.token(Tokenizer::kMask), "[MASK]");
  EXPECT_EQ(tok.token(Tokenizer::kNum), "[NUM]");
  // "<num>" and the segment word are not vocabulary words; the commonest word comes first.
  EXPECT_EQ(tok.id("<num>"), Tokenizer::kUnk);
  EXPECT_EQ(tok.id("then"), Tokenizer::kUnk);
  EXPECT_EQ(tok.words().front(), "move");
  EXPECT_THROW(tok.token(999), std::out_of_range);
}

TEST(Tokenizer, BuildIsDeterministic) {
  EXPECT_EQ(Tokenizer::build(corpus()).serialize(), Tokenizer::build(corpus()).serialize());
}

TEST(Tokenizer, EncodeRoundTripWithSegmentsAndPadding) {
  const Standardizer s;
  const auto tok = Tokenizer::build(corpus());
  const auto cmd = s.standardize("turn left then move forward 2 meters");
  const Encoding e = tok.encode(cmd);
  ASSERT_EQ(e.ids.size(), tok.options().max_length);
  ASSERT_EQ(e.numeric.size(), e.ids.size());
  ASSERT_EQ(e.attention.size(), e.ids.size());
  EXPECT_EQ(tok.decode(e.ids),
            (std::vector<std::string>{"[CLS]", "turn", "left", "[SEP]", "move", "forward", "[NUM]", "m", "[SEP]"}));
  EXPECT_EQ(e.length, 9u);
  EXPECT_FALSE(e.truncated);
  for (std::size_t i = 0; i < e.ids.size(); ++i) {
    EXPECT_EQ(e.attention[i], i < e.length ? 1 : 0);
    if (i >= e.length) {
      EXPECT_EQ(e.ids[i], Tokenizer::kPad);
    }
  }
  // The text form gives the same ids.
  EXPECT_EQ(tok.encode(cmd.text, cmd.slots).ids, e.ids);
}

TEST(Tokenizer, UnknownWordsBecomeUnk) {
  const auto tok = Tokenizer::build(corpus());
  const Encoding e = tok.encode("move sideways zigzag");
  EXPECT_EQ(e.ids[1], tok.id("move"));
  EXPECT_EQ(e.ids[2], Tokenizer::kUnk);
  EXPECT_EQ(e.ids[3], Tokenizer::kUnk);
}

TEST(Tokenizer, MinCountDropsRareWords) {
  TokenizerOptions o;
  o.min_count = 2;
  const auto tok = Tokenizer::build(std::vector<std::string>{"move forward", "move back", "move forward"}, o);
  EXPECT_NE(tok.id("forward"), Tokenizer::kUnk);
  EXPECT_EQ(tok.id("back"), Tokenizer::kUnk);
}

TEST(Tokenizer, NumericChannelCarriesUnseenValues) {
  const Standardizer s;
  const auto tok = Tokenizer::build(corpus());
  // 7.3 m and 137 degrees never occur in the corpus; their values still reach the model.
  const auto e = tok.encode(s.standardize("move forward 7.3 meters then turn left 137 degrees then take 4 steps"));
  std::vector<float> values;
  for (std::size_t i = 0; i < e.length; ++i) {
    if (e.ids[i] == Tokenizer::kNum) {
      values.push_back(e.numeric[i]);
    } else {
      EXPECT_EQ(e.numeric[i], 0.0f);
    }
  }
  ASSERT_EQ(values.size(), 3u);
  EXPECT_NEAR(values[0], 7.3 / 10.0, 1e-6);                                           // metres / distance_scale
  EXPECT_NEAR(values[1], 137.0 * 3.14159265358979 / 180.0 / 3.14159265358979, 1e-6);  // rad / pi
  EXPECT_NEAR(values[2], 4.0 / 10.0, 1e-6);                                           // count / count_scale
  // Different distances give different channels but the same ids.
  const auto a = tok.encode(s.standardize("move forward 1 meter"));
  const auto b = tok.encode(s.standardize("move forward 3 feet"));
  EXPECT_EQ(a.ids, b.ids);
  EXPECT_NE(a.numeric, b.numeric);
}

TEST(Tokenizer, LongCommandsAreCutAndClosed) {
  TokenizerOptions o;
  o.max_length = 6;
  const auto tok = Tokenizer::build(corpus(), o);
  const auto e = tok.encode("move forward <num> m then turn left then stop", {});
  EXPECT_TRUE(e.truncated);
  EXPECT_EQ(e.length, 6u);
  EXPECT_EQ(e.ids.back(), Tokenizer::kSep);
  EXPECT_EQ(e.numeric[3], 0.0f);  // a missing slot reads as 0, not garbage
}

TEST(Tokenizer, SaveLoadRoundTrip) {
  TokenizerOptions o;
  o.max_length = 20;
  o.distance_scale = 5.0;
  const auto tok = Tokenizer::build(corpus(), o);
  const std::string path = tempPath("ok.json");
  tok.save(path);
  const auto back = Tokenizer::load(path);
  EXPECT_EQ(back.serialize(), tok.serialize());
  EXPECT_EQ(back.size(), tok.size());
  EXPECT_EQ(back.options().max_length, 20u);
  EXPECT_DOUBLE_EQ(back.options().distance_scale, 5.0);
  EXPECT_EQ(back.id("turn"), tok.id("turn"));
  std::remove(path.c_str());
}

void expectRefused(const std::string& content, const std::string& needle) {
  const std::string path = tempPath("bad.json");
  {
    std::ofstream out(path);
    out << content;
  }
  try {
    Tokenizer::load(path);
    ADD_FAILURE() << "accepted: " << content.substr(0, 80);
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
  }
  std::remove(path.c_str());
}

TEST(Tokenizer, CorruptOrWrongFilesAreRefusedClearly) {
  std::string good = Tokenizer::build(corpus()).serialize();
  expectRefused("", "not valid JSON");
  expectRefused(good.substr(0, good.size() / 2), "not valid JSON");
  expectRefused("{\"format\": \"something-else\", \"version\": 1}", "not a vocabulary file");
  std::string v2 = good;
  v2.replace(v2.find("\"version\": 1"), 12, "\"version\": 2");
  expectRefused(v2, "unsupported version 2");
  std::string no_tokens = good;
  no_tokens.replace(no_tokens.find("\"tokens\""), 8, "\"tokenz\"");
  expectRefused(no_tokens, "missing or mistyped");
  std::string swapped = good;
  swapped.replace(swapped.find("[PAD]"), 5, "[UNK]");
  expectRefused(swapped, "special tokens");
  std::string dup = good;
  dup.replace(dup.find("\"turn\""), 6, "\"move\"");
  expectRefused(dup, "duplicate");
  EXPECT_THROW(Tokenizer::load(tempPath("does-not-exist.json")), std::runtime_error);
}

}  // namespace
}  // namespace s2t::dlm::text
