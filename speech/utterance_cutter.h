// Cutting a stream of audio into utterances: voice activity over 20 ms frames.
//
// Contract
// - push() takes any number of samples (16 kHz mono) of one stream, in order, and returns
//   the utterances that ended inside them; finish() ends the stream and returns the one still
//   open. An utterance starts at `onset_s` of frames judged speech in a row and ends after
//   `end_silence_s` of frames judged not speech; it keeps `lead_in_s` before its onset and
//   `tail_s` after its last speech frame, so a decoder hears the silence around the words.
//   Shorter than `min_speech_s` of speech: dropped (a click, a cough).
// - A frame is speech when speexdsp's speech probability (NoiseSuppressor) is at least
//   `start_probability` (`continue_probability` inside an utterance) and its level is at least
//   `min_level_db` dBFS and `min_snr_db` above the noise floor: speexdsp alone calls steady
//   noise speech while it adapts. The floor of a stream is the quietest frame of the last
//   `floor_window_s`; cut() of a whole recording uses the recording's 10th percentile of frame
//   levels instead, so speech from the first sample on is measured against a real floor.
// - The audio of an utterance is the suppressor's output (denoised unless switched off).
// - Deterministic; not thread-safe: one cutter per stream.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <utility>
#include <vector>

#include "speech/audio.h"
#include "speech/noise_suppressor.h"

namespace s2t::speech {

/// How the cutter decides where speech is.
struct CutterOptions {
  NoiseSuppression suppression;
  double start_probability = 0.5;     ///< speexdsp's probability that starts speech
  double continue_probability = 0.3;  ///< ... that keeps it going
  double min_level_db = -50.0;        ///< a quieter frame is never speech (dBFS)
  double min_snr_db = 6.0;            ///< nor one this close to the noise floor (dB)
  double onset_s = 0.06;              ///< speech frames in a row that start an utterance
  double end_silence_s = 0.6;         ///< non-speech that ends one
  double lead_in_s = 0.15;            ///< audio kept before the onset (more: noise read as a word)
  double tail_s = 0.25;               ///< audio kept after the last speech frame
  double min_speech_s = 0.2;          ///< less speech than this is dropped
  double max_utterance_s = 20.0;      ///< an utterance is closed at this length
  double floor_window_s = 3.0;        ///< how far back a stream's noise floor looks
};

/// One stretch of speech cut from a stream.
struct Utterance {
  Audio audio;           ///< the frames kept, denoised unless switched off
  double start_s = 0.0;  ///< where `audio` starts in the stream, seconds
  double end_s = 0.0;    ///< where it ends
};

class UtteranceCutter {
 public:
  explicit UtteranceCutter(CutterOptions options = {});

  /// Feeds `count` samples; returns the utterances that ended in them, in order.
  std::vector<Utterance> push(const std::int16_t* samples, std::size_t count);
  /// Ends the stream: the utterance still open, if it has enough speech.
  std::vector<Utterance> finish();

  /// Every utterance of a whole recording.
  static std::vector<Utterance> cut(const Audio& audio, CutterOptions options = {});

  /// Holds the noise floor at `db` dBFS instead of tracking it.
  void fixNoiseFloor(double db) {
    fixed_floor_db_ = db;
    floor_fixed_ = true;
  }

 private:
  void processFrame(std::int16_t* frame, std::vector<Utterance>& out);
  bool isSpeech(double probability, double level_db);
  void close(std::vector<Utterance>& out);

  CutterOptions options_;
  NoiseSuppressor suppressor_;
  std::vector<std::int16_t> pending_;            // samples short of a frame
  std::deque<std::vector<std::int16_t>> lead_;   // frames before an onset
  std::vector<std::vector<std::int16_t>> open_;  // frames of the open utterance
  std::deque<std::pair<std::size_t, double>>
      floor_queue_;  // (frame, level): increasing levels, for the window's minimum
  double fixed_floor_db_ = 0.0;
  bool floor_fixed_ = false;
  std::size_t frames_seen_ = 0;
  std::size_t open_start_frame_ = 0;
  int speech_run_ = 0;     // speech frames in a row (before an onset)
  int silence_run_ = 0;    // non-speech frames in a row (inside an utterance)
  int speech_frames_ = 0;  // speech frames in the open utterance
  bool in_speech_ = false;
};

}  // namespace s2t::speech
