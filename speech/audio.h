// Audio as the speech front end reads it: 16 kHz, mono, signed 16-bit samples.
//
// Contract
// - `Audio` is plain data: `samples` at `kSampleRate` Hz, one channel, full scale +-32767.
// - readWav() reads a RIFF/WAVE file of PCM (8, 16, 24 or 32-bit integers) or IEEE float
//   (32 or 64-bit) samples, any channel count and any rate from 4 kHz to 192 kHz. It mixes the
//   channels down to mono and resamples to 16 kHz with speexdsp's resampler (quality 8), so a
//   44.1 kHz stereo recording is heard like a 16 kHz mono one. Anything else (a compressed
//   format, a truncated or non-RIFF file, a header that contradicts itself) is an AudioError
//   naming the file and the problem; nothing is guessed.
// - readRawPcm() reads headerless 16 kHz mono S16_LE bytes (what `arecord -f S16_LE -r 16000
//   -c 1` writes); an odd trailing byte is dropped and reported as an error at end of stream.
// - writeWav() writes 16 kHz mono 16-bit PCM, the format every tool reads.
// - Pure functions over their arguments: thread-safe.
#pragma once

#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "core/error.h"

namespace s2t::speech {

/// The one sample rate the front end works at, in Hz.
constexpr int kSampleRate = 16000;

/// An audio file or stream the front end cannot use: what() is "<file>: <problem>".
class AudioError : public core::Error {
 public:
  using core::Error::Error;
};

/// Mono 16-bit audio at kSampleRate.
struct Audio {
  std::vector<std::int16_t> samples;

  /// Duration in seconds.
  double seconds() const { return static_cast<double>(samples.size()) / kSampleRate; }
};

/// The WAV file at `path`, converted to 16 kHz mono 16-bit (see the contract).
Audio readWav(const std::string& path);

/// A WAV file's bytes; `source` names them in errors.
Audio parseWav(const std::string& bytes, const std::string& source);

/// Headerless 16 kHz mono S16_LE bytes.
Audio parseRawPcm(const std::string& bytes);

/// Writes `audio` to `path` as 16 kHz mono 16-bit PCM WAV; an AudioError when it cannot.
void writeWav(const std::string& path, const Audio& audio);

/// `samples` (interleaved, `channels` of them, at `rate` Hz, as floats in [-1, 1]) mixed to
/// mono and resampled to kSampleRate.
Audio toFrontEndAudio(const std::vector<float>& samples, int channels, int rate);

/// Root-mean-square level of `audio`, in sample units (0 for empty audio).
double rmsLevel(const Audio& audio);

}  // namespace s2t::speech
