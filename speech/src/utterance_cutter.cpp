#include "speech/utterance_cutter.h"

#include <algorithm>
#include <cmath>

namespace s2t::speech {
namespace {

constexpr double kFrameSeconds = double(kFrameSamples) / kSampleRate;

int framesOf(double seconds) {
  return std::max(1, static_cast<int>(std::lround(seconds / kFrameSeconds)));
}

double levelDb(const std::int16_t* frame) {
  double sum = 0.0;
  for (int i = 0; i < kFrameSamples; ++i) sum += double(frame[i]) * frame[i];
  const double rms = std::sqrt(sum / kFrameSamples) / 32768.0;
  return rms > 1e-5 ? 20.0 * std::log10(rms) : -100.0;
}

}  // namespace

UtteranceCutter::UtteranceCutter(CutterOptions options) : options_(options), suppressor_(options.suppression) {}

bool UtteranceCutter::isSpeech(double probability, double level_db) {
  const double threshold = in_speech_ ? options_.continue_probability : options_.start_probability;
  const double floor = floor_fixed_ ? fixed_floor_db_ : floor_queue_.front().second;
  return probability >= threshold && level_db >= options_.min_level_db && level_db >= floor + options_.min_snr_db;
}

void UtteranceCutter::processFrame(std::int16_t* frame, std::vector<Utterance>& out) {
  const double level = levelDb(frame);  // before denoising: the floor is the room's, not the denoiser's
  while (!floor_queue_.empty() && floor_queue_.back().second >= level) floor_queue_.pop_back();
  floor_queue_.emplace_back(frames_seen_, level);
  const std::size_t window = static_cast<std::size_t>(framesOf(options_.floor_window_s));
  while (floor_queue_.front().first + window <= frames_seen_) floor_queue_.pop_front();

  const double probability = suppressor_.process(frame);
  const bool speech = isSpeech(probability, level);
  std::vector<std::int16_t> kept(frame, frame + kFrameSamples);
  ++frames_seen_;

  if (!in_speech_) {
    lead_.push_back(std::move(kept));
    speech_run_ = speech ? speech_run_ + 1 : 0;
    if (speech_run_ >= framesOf(options_.onset_s)) {
      // The onset frames and the lead-in before them open the utterance.
      const std::size_t keep = static_cast<std::size_t>(speech_run_ + framesOf(options_.lead_in_s));
      while (lead_.size() > keep) lead_.pop_front();
      open_.assign(lead_.begin(), lead_.end());
      open_start_frame_ = frames_seen_ - lead_.size();
      lead_.clear();
      in_speech_ = true;
      speech_frames_ = speech_run_;
      silence_run_ = 0;
      speech_run_ = 0;
    } else {
      const std::size_t keep = static_cast<std::size_t>(framesOf(options_.lead_in_s) + framesOf(options_.onset_s));
      while (lead_.size() > keep) lead_.pop_front();
    }
    return;
  }
  open_.push_back(std::move(kept));
  if (speech) {
    ++speech_frames_;
    silence_run_ = 0;
  } else {
    ++silence_run_;
  }
  if (silence_run_ >= framesOf(options_.end_silence_s) ||
      open_.size() >= static_cast<std::size_t>(framesOf(options_.max_utterance_s)))
    close(out);
}

void UtteranceCutter::close(std::vector<Utterance>& out) {
  // Keep `tail_s` after the last speech frame; the rest of the silence run goes back to the lead-in.
  const std::size_t tail = static_cast<std::size_t>(framesOf(options_.tail_s));
  const std::size_t drop = static_cast<std::size_t>(silence_run_) > tail ? silence_run_ - tail : 0;
  const std::size_t kept_frames = open_.size() - drop;
  if (speech_frames_ >= framesOf(options_.min_speech_s)) {
    Utterance u;
    u.audio.samples.reserve(kept_frames * kFrameSamples);
    for (std::size_t i = 0; i < kept_frames; ++i)
      u.audio.samples.insert(u.audio.samples.end(), open_[i].begin(), open_[i].end());
    u.start_s = open_start_frame_ * kFrameSeconds;
    u.end_s = (open_start_frame_ + kept_frames) * kFrameSeconds;
    out.push_back(std::move(u));
  }
  lead_.assign(open_.begin() + static_cast<std::ptrdiff_t>(kept_frames), open_.end());
  open_.clear();
  in_speech_ = false;
  speech_frames_ = silence_run_ = speech_run_ = 0;
}

std::vector<Utterance> UtteranceCutter::push(const std::int16_t* samples, std::size_t count) {
  std::vector<Utterance> out;
  pending_.insert(pending_.end(), samples, samples + count);
  std::size_t at = 0;
  for (; at + kFrameSamples <= pending_.size(); at += kFrameSamples) processFrame(pending_.data() + at, out);
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(at));
  return out;
}

std::vector<Utterance> UtteranceCutter::finish() {
  std::vector<Utterance> out;
  if (!pending_.empty()) {
    pending_.resize(kFrameSamples, 0);
    processFrame(pending_.data(), out);
    pending_.clear();
  }
  if (in_speech_) close(out);
  return out;
}

std::vector<Utterance> UtteranceCutter::cut(const Audio& audio, CutterOptions options) {
  UtteranceCutter cutter(options);
  std::vector<double> levels;
  for (std::size_t i = 0; i + kFrameSamples <= audio.samples.size(); i += kFrameSamples)
    levels.push_back(levelDb(audio.samples.data() + i));
  if (!levels.empty()) {
    const auto tenth = levels.begin() + static_cast<std::ptrdiff_t>(levels.size() / 10);
    std::nth_element(levels.begin(), tenth, levels.end());
    cutter.fixNoiseFloor(*tenth);
  }
  std::vector<Utterance> out = cutter.push(audio.samples.data(), audio.samples.size());
  for (Utterance& u : cutter.finish()) out.push_back(std::move(u));
  return out;
}

}  // namespace s2t::speech
