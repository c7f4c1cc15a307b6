// Noise suppression and voice activity, frame by frame: speexdsp's preprocessor.
//
// Contract
// - Input: consecutive 20 ms frames (kFrameSamples samples at 16 kHz) of one stream, in order;
//   the suppressor learns the noise from the frames it has seen, so one suppressor serves one
//   stream. process() denoises the frame in place (when `denoise`) and returns speexdsp's
//   speech probability for it, in [0, 1].
// - speexdsp's own VAD decision needs its denoiser: with `denoise` off the frame is left as it
//   was and the probability still comes from the same estimator.
// - Deterministic (no random numbers); not thread-safe: one suppressor per thread and stream.
#pragma once

#include <cstdint>
#include <memory>

#include "speech/audio.h"

struct SpeexPreprocessState_;

namespace s2t::speech {

/// Samples in one frame of the front end: 20 ms at 16 kHz.
constexpr int kFrameSamples = kSampleRate / 50;

/// What the preprocessor does to the samples.
struct NoiseSuppression {
  bool denoise = true;           ///< subtract the noise estimate from the frame
  int max_attenuation_db = -30;  ///< how far noise may be pushed down (speexdsp's default is -15)
};

class NoiseSuppressor {
 public:
  explicit NoiseSuppressor(NoiseSuppression options = {});
  ~NoiseSuppressor();
  NoiseSuppressor(const NoiseSuppressor&) = delete;
  NoiseSuppressor& operator=(const NoiseSuppressor&) = delete;

  /// Denoises `frame` (kFrameSamples samples) in place; returns its speech probability in [0, 1].
  double process(std::int16_t* frame);

  /// The whole of `audio` through a fresh suppressor (a last partial frame is zero-padded).
  static Audio denoised(const Audio& audio, NoiseSuppression options = {});

 private:
  SpeexPreprocessState_* state_;
  NoiseSuppression options_;
};

}  // namespace s2t::speech
