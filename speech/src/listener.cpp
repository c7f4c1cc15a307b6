#include "speech/listener.h"

#include <algorithm>
#include <cmath>

namespace s2t::speech {

Listener::Listener(std::shared_ptr<const Recognizer> recognizer, CutterOptions options)
    : recognizer_(std::move(recognizer)), options_(options), cutter_(options) {}

std::optional<HeardUtterance> Listener::hearCommand(const Audio& audio) const {
  const std::vector<Utterance> cuts = UtteranceCutter::cut(audio, options_);
  if (cuts.empty()) return std::nullopt;
  // The cutter's audio is the suppressor's output for the stream; the span between the first
  // and the last utterance comes from the same suppressor run over the whole recording.
  const Audio clean = NoiseSuppressor::denoised(audio, options_.suppression);
  const auto at = [&](double s) {
    return std::min(clean.samples.size(), static_cast<std::size_t>(std::lround(s * kSampleRate)));
  };
  Audio span;
  span.samples.assign(clean.samples.begin() + static_cast<std::ptrdiff_t>(at(cuts.front().start_s)),
                      clean.samples.begin() + static_cast<std::ptrdiff_t>(at(cuts.back().end_s)));
  HeardUtterance heard{recognizer_->transcribe(span), cuts.front().start_s, cuts.back().end_s};
  return heard;
}

std::vector<HeardUtterance> Listener::decodeAll(std::vector<Utterance> utterances) const {
  std::vector<HeardUtterance> out;
  for (Utterance& u : utterances) out.push_back({recognizer_->transcribe(u.audio), u.start_s, u.end_s});
  return out;
}

std::vector<HeardUtterance> Listener::feed(const std::int16_t* samples, std::size_t count) {
  return decodeAll(cutter_.push(samples, count));
}

std::vector<HeardUtterance> Listener::finish() {
  return decodeAll(cutter_.finish());
}

}  // namespace s2t::speech
