#include "speech/audio.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "test_audio.h"

namespace s2t::speech {
namespace {

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A WAV header for `data_bytes` of samples in the given format.
std::string header(std::uint16_t tag, int channels, int rate, int bits, std::uint32_t data_bytes) {
  std::string h;
  const auto put32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) h += static_cast<char>(v >> (8 * i) & 0xFF);
  };
  const auto put16 = [&](std::uint16_t v) { h += static_cast<char>(v & 0xFF), h += static_cast<char>(v >> 8); };
  h += "RIFF";
  put32(36 + data_bytes);
  h += "WAVEfmt ";
  put32(16);
  put16(tag);
  put16(static_cast<std::uint16_t>(channels));
  put32(static_cast<std::uint32_t>(rate));
  put32(static_cast<std::uint32_t>(rate * channels * bits / 8));
  put16(static_cast<std::uint16_t>(channels * bits / 8));
  put16(static_cast<std::uint16_t>(bits));
  h += "data";
  put32(data_bytes);
  return h;
}

TEST(Audio, WriteThenReadGivesTheSameSamples) {
  Audio a;
  for (int i = 0; i < 1600; ++i) a.samples.push_back(static_cast<std::int16_t>(1000 * std::sin(i * 0.1)));
  const std::string path = testing::scratch() + "/round.wav";
  writeWav(path, a);
  EXPECT_EQ(readWav(path).samples, a.samples);
}

TEST(Audio, StereoAt44kIsMixedAndResampledTo16kMono) {
  // One second of a 440 Hz tone in the left channel and its opposite in the right one
  // would cancel; the same tone in both stays.
  const int rate = 44100;
  std::string data;
  for (int i = 0; i < rate; ++i) {
    const auto v = static_cast<std::int16_t>(8000 * std::sin(2 * M_PI * 440 * i / rate));
    for (int c = 0; c < 2; ++c) data += static_cast<char>(v & 0xFF), data += static_cast<char>((v >> 8) & 0xFF);
  }
  const Audio a = parseWav(header(1, 2, rate, 16, static_cast<std::uint32_t>(data.size())) + data, "<tone>");
  EXPECT_NEAR(static_cast<double>(a.samples.size()), kSampleRate, 2.0);
  EXPECT_NEAR(rmsLevel(a), 8000 / std::sqrt(2.0), 200.0);
}

TEST(Audio, ATruncatedFileIsAnErrorNamingIt) {
  const std::string good = header(1, 1, 16000, 16, 3200) + std::string(3200, '\0');
  try {
    parseWav(good.substr(0, 100), "cut.wav");
    FAIL() << "a truncated file was read";
  } catch (const AudioError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.wav: truncated"), std::string::npos) << e.what();
  }
}

TEST(Audio, ANonWavFileIsAnError) {
  EXPECT_THROW(parseWav("this is a text file, not audio at all", "notes.txt"), AudioError);
  EXPECT_THROW(parseWav("RIFF", "short.wav"), AudioError);
  EXPECT_THROW(readWav(testing::scratch() + "/does_not_exist.wav"), AudioError);
}

TEST(Audio, CompressedAudioIsRefusedWithAHint) {
  const std::string mulaw = header(7, 1, 8000, 8, 800) + std::string(800, '\x7f');
  try {
    parseWav(mulaw, "phone.wav");
    FAIL() << "mu-law audio was read as PCM";
  } catch (const AudioError& e) {
    EXPECT_NE(std::string(e.what()).find("compressed"), std::string::npos) << e.what();
  }
}

TEST(Audio, RawPcmIsLittleEndianSigned16Bit) {
  const Audio a = parseRawPcm(std::string("\x01\x00\xff\xff\x00\x80", 6));
  ASSERT_EQ(a.samples.size(), 3u);
  EXPECT_EQ(a.samples[0], 1);
  EXPECT_EQ(a.samples[1], -1);
  EXPECT_EQ(a.samples[2], -32768);
}

}  // namespace
}  // namespace s2t::speech
