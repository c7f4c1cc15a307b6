#include "speech/noise_suppressor.h"

#include <speex/speex_preprocess.h>

#include <algorithm>
#include <vector>

namespace s2t::speech {

NoiseSuppressor::NoiseSuppressor(NoiseSuppression options)
    : state_(speex_preprocess_state_init(kFrameSamples, kSampleRate)), options_(options) {
  int on = options_.denoise ? 1 : 0;
  speex_preprocess_ctl(state_, SPEEX_PREPROCESS_SET_DENOISE, &on);
  int attenuation = options_.max_attenuation_db;
  speex_preprocess_ctl(state_, SPEEX_PREPROCESS_SET_NOISE_SUPPRESS, &attenuation);
  int off = 0;
  speex_preprocess_ctl(state_, SPEEX_PREPROCESS_SET_AGC, &off);
  speex_preprocess_ctl(state_, SPEEX_PREPROCESS_SET_DEREVERB, &off);
}

NoiseSuppressor::~NoiseSuppressor() {
  speex_preprocess_state_destroy(state_);
}

double NoiseSuppressor::process(std::int16_t* frame) {
  // speexdsp computes the speech probability only in its full run; with denoise off the
  // frame is restored afterwards, so the probability comes from the same estimator.
  std::int16_t original[kFrameSamples];
  if (!options_.denoise) std::copy(frame, frame + kFrameSamples, original);
  speex_preprocess_run(state_, frame);
  if (!options_.denoise) std::copy(original, original + kFrameSamples, frame);
  int prob = 0;
  speex_preprocess_ctl(state_, SPEEX_PREPROCESS_GET_PROB, &prob);
  return std::clamp(prob / 100.0, 0.0, 1.0);
}

Audio NoiseSuppressor::denoised(const Audio& audio, NoiseSuppression options) {
  NoiseSuppressor ns(options);
  Audio out = audio;
  const std::size_t n = out.samples.size();
  out.samples.resize((n + kFrameSamples - 1) / kFrameSamples * kFrameSamples, 0);
  for (std::size_t i = 0; i < out.samples.size(); i += kFrameSamples) ns.process(out.samples.data() + i);
  out.samples.resize(n);
  return out;
}

}  // namespace s2t::speech
