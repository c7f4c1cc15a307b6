#include "speech/utterance_cutter.h"

#include <gtest/gtest.h>

#include "test_audio.h"

namespace s2t::speech {
namespace {

using testing::operator+;

TEST(UtteranceCutter, FindsTheSpeechAndKeepsSilenceAroundIt) {
  const Audio speech = testing::say("move forward three meters");
  const Audio a = testing::silence(1.0) + speech + testing::silence(1.0);
  const auto cuts = UtteranceCutter::cut(a);
  ASSERT_EQ(cuts.size(), 1u);
  EXPECT_GT(cuts[0].start_s, 0.5);  // not the leading silence...
  EXPECT_LT(cuts[0].start_s, 1.2);  // ...but the lead-in before the words
  EXPECT_GT(cuts[0].end_s, 1.0 + speech.seconds() - 0.3);
  EXPECT_LT(cuts[0].end_s, 1.0 + speech.seconds() + 0.6);
}

TEST(UtteranceCutter, SteadyNoiseIsNotSpeech) {
  EXPECT_TRUE(UtteranceCutter::cut(testing::pinkNoise(4.0, 0.5)).empty());
  EXPECT_TRUE(UtteranceCutter::cut(testing::silence(3.0)).empty());
  // A stream sees the noise from its first frame, before any floor is known.
  UtteranceCutter stream;
  const Audio noise = testing::pinkNoise(4.0, 0.5);
  EXPECT_TRUE(stream.push(noise.samples.data(), noise.samples.size()).empty());
  EXPECT_TRUE(stream.finish().empty());
}

TEST(UtteranceCutter, AClickIsTooShortToBeAnUtterance) {
  Audio a = testing::silence(2.0);
  for (int i = 0; i < 160; ++i) a.samples[16000 + i] = static_cast<std::int16_t>(i % 2 ? 20000 : -20000);
  EXPECT_TRUE(UtteranceCutter::cut(a).empty());
}

}  // namespace
}  // namespace s2t::speech
