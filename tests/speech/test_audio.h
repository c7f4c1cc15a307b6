// Audio made at test time for the speech tests: flite and sox are Debian packages that
// scripts/setup.sh installs, so a missing one fails the test rather than skipping it.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "speech/audio.h"

namespace s2t::speech::testing {

/// A scratch folder of this test binary.
inline std::string scratch() {
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("s2t_speech_" + std::to_string(::getpid()))).string();
  std::filesystem::create_directories(dir);
  return dir;
}

/// `text` said by flite's `voice`, read back as front-end audio.
inline Audio say(const std::string& text, const std::string& voice = "slt") {
  const std::string wav = scratch() + "/say.wav";
  const std::string cmd = "flite -voice " + voice + " -t '" + text + "' -o '" + wav + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd << " (flite is installed by scripts/setup.sh)";
  return readWav(wav);
}

/// `seconds` of digital silence.
inline Audio silence(double seconds) {
  Audio a;
  a.samples.assign(static_cast<std::size_t>(seconds * kSampleRate), 0);
  return a;
}

/// `seconds` of sox's pink noise at sox volume `volume`.
inline Audio pinkNoise(double seconds, double volume) {
  const std::string wav = scratch() + "/noise.wav";
  const std::string cmd = "sox -R -q -n -r 16000 -b 16 -c 1 '" + wav + "' synth " + std::to_string(seconds) +
                          " pinknoise vol " + std::to_string(volume);
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd << " (sox is installed by scripts/setup.sh)";
  return readWav(wav);
}

/// `a` then `b`.
inline Audio operator+(Audio a, const Audio& b) {
  a.samples.insert(a.samples.end(), b.samples.begin(), b.samples.end());
  return a;
}

}  // namespace s2t::speech::testing
