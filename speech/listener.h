// The speech front end as a whole: audio in, what was said out.
//
// Contract
// - A Listener shares one Recognizer (decoding is serialised inside it) and owns the state of
//   one stream: feed() takes samples as they come (any block size; 16 kHz mono) and returns a
//   HeardUtterance for each utterance the voice activity cut ended in them, finish() the last.
// - hearCommand() treats a whole recording as one command: everything from its first speech to
//   its last is decoded as one utterance (a pause inside a command does not split it), after
//   the same noise suppression. Nothing: the recording holds no speech.
// - Times are seconds from the start of the stream or recording. Deterministic.
// - Not thread-safe per Listener (one stream); several Listeners may share a Recognizer.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "speech/recognizer.h"
#include "speech/utterance_cutter.h"

namespace s2t::speech {

/// One utterance and what the recognizer made of it.
struct HeardUtterance {
  Transcript transcript;
  double start_s = 0.0;  ///< where the utterance starts in the stream
  double end_s = 0.0;
};

class Listener {
 public:
  Listener(std::shared_ptr<const Recognizer> recognizer, CutterOptions options = {});

  /// A whole recording as one command; nothing when it holds no speech.
  std::optional<HeardUtterance> hearCommand(const Audio& audio) const;

  /// The utterances that ended in these samples of the stream.
  std::vector<HeardUtterance> feed(const std::int16_t* samples, std::size_t count);
  /// Ends the stream.
  std::vector<HeardUtterance> finish();

 private:
  std::vector<HeardUtterance> decodeAll(std::vector<Utterance> utterances) const;

  std::shared_ptr<const Recognizer> recognizer_;
  CutterOptions options_;
  UtteranceCutter cutter_;
};

}  // namespace s2t::speech
