// The speech front end end to end: flite speaks at test time, the Listener hears.
#include "speech/listener.h"

#include <gtest/gtest.h>

#include <fstream>

#include "test_audio.h"

namespace s2t::speech {
namespace {

using testing::operator+;

std::shared_ptr<const Recognizer> domainRecognizer() {
  static const auto r = [] {
    RecognizerConfig c;
    c.language_model = std::string(S2T_SOURCE_DIR) + "/" + kDefaultLanguageModel;
    c.dictionary = std::string(S2T_SOURCE_DIR) + "/" + kDefaultDictionary;
    return std::make_shared<const Recognizer>(c);
  }();
  return r;
}

TEST(Listener, HearsACommandWithTheDomainLanguageModel) {
  const auto heard = Listener(domainRecognizer()).hearCommand(testing::say("move forward three meters"));
  ASSERT_TRUE(heard.has_value());
  EXPECT_EQ(heard->transcript.text, "move forward three meters");
  EXPECT_GT(heard->transcript.confidence, 0.0);
  EXPECT_LE(heard->transcript.confidence, 1.0);
  ASSERT_EQ(heard->transcript.words.size(), 4u);
  EXPECT_LT(heard->transcript.words[0].end_s, heard->transcript.words[3].start_s);
}

TEST(Listener, SilenceAndNoiseAloneAreNoSpeech) {
  const Listener listener(domainRecognizer());
  EXPECT_FALSE(listener.hearCommand(testing::silence(2.0)).has_value());
  EXPECT_FALSE(listener.hearCommand(testing::pinkNoise(3.0, 0.3)).has_value());
  EXPECT_FALSE(listener.hearCommand(Audio{}).has_value());
}

TEST(Listener, AStreamOfThreeUtterancesGivesThreeTranscriptsInOrder) {
  const Audio stream = testing::silence(0.8) + testing::say("turn left") + testing::silence(1.5) +
                       testing::say("go forward two meters", "awb") + testing::silence(1.5) + testing::say("stop") +
                       testing::silence(1.0);
  Listener listener(domainRecognizer());
  std::vector<HeardUtterance> heard;
  // 100 ms blocks, as a microphone delivers them.
  for (std::size_t at = 0; at < stream.samples.size(); at += 1600) {
    const std::size_t n = std::min<std::size_t>(1600, stream.samples.size() - at);
    for (auto& h : listener.feed(stream.samples.data() + at, n)) heard.push_back(std::move(h));
  }
  for (auto& h : listener.finish()) heard.push_back(std::move(h));
  ASSERT_EQ(heard.size(), 3u);
  EXPECT_EQ(heard[0].transcript.text, "turn left");
  EXPECT_EQ(heard[1].transcript.text, "go forward two meters");
  EXPECT_EQ(heard[2].transcript.text, "stop");
  EXPECT_LT(heard[0].end_s, heard[1].start_s);
  EXPECT_LT(heard[1].end_s, heard[2].start_s);
}

TEST(Listener, TheSameAudioGivesTheSameTranscript) {
  const Audio a = testing::say("rotate ninety degrees to the right", "rms");
  const Listener listener(domainRecognizer());
  const auto first = listener.hearCommand(a), second = listener.hearCommand(a);
  ASSERT_TRUE(first && second);
  EXPECT_EQ(first->transcript.text, second->transcript.text);
  EXPECT_DOUBLE_EQ(first->transcript.confidence, second->transcript.confidence);
}

TEST(Recognizer, ACallersDecoderOptionReplacesTheRecognizersOwn) {
  // The recognizer sets its own search beams; PocketSphinx refuses a flag given twice, so a
  // caller's "-beam" must replace the recognizer's, not follow it.
  RecognizerConfig c;
  c.language_model = std::string(S2T_SOURCE_DIR) + "/" + kDefaultLanguageModel;
  c.dictionary = std::string(S2T_SOURCE_DIR) + "/" + kDefaultDictionary;
  c.decoder_options = {{"-beam", "1e-48"}, {"-wbeam", "7e-29"}, {"-lw", "6.5"}};
  c.language_weight = 7.0;
  const auto recognizer = std::make_shared<const Recognizer>(c);
  const auto heard = Listener(recognizer).hearCommand(testing::say("turn left"));
  ASSERT_TRUE(heard.has_value());
  EXPECT_EQ(heard->transcript.text, "turn left");
}

TEST(Recognizer, AMissingModelFileIsAnErrorNamingIt) {
  RecognizerConfig c;
  c.language_model = "/nonexistent/commands.lm";
  try {
    Recognizer r(c);
    FAIL() << "a recognizer was made without its language model";
  } catch (const RecognizerError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/commands.lm"), std::string::npos) << e.what();
  }
}

TEST(Recognizer, ACorruptLanguageModelIsAnError) {
  const std::string bad = testing::scratch() + "/corrupt.lm";
  std::ofstream(bad) << "\\data\\\nngram 1=zz\nthis is not a language model\n";
  RecognizerConfig c;
  c.language_model = bad;
  c.dictionary = std::string(S2T_SOURCE_DIR) + "/" + kDefaultDictionary;
  EXPECT_THROW(Recognizer{c}, RecognizerError);
}

}  // namespace
}  // namespace s2t::speech
