// Speech to words: PocketSphinx (Debian 12's 5prealpha) with the project's domain language model.
//
// Contract
// - Configured once with an acoustic model (default: Debian's US-English model under
//   `pkg-config --variable=modeldir pocketsphinx`), a language model (ARPA or binary) and a
//   pronunciation dictionary; by default the domain model and dictionary that ship in
//   models/speech/ (built from the training corpus by scripts/build_speech_lm.sh). A missing or
//   unreadable file is a RecognizerError naming it, raised by the constructor.
// - transcribe() decodes one utterance as a whole (batch cepstral mean normalisation, as the
//   acoustic model's feat.params asks) and returns its words, lower case, fillers and silences
//   removed; `confidence` is the decoder's posterior probability of the whole hypothesis, in
//   [0, 1]; each word carries its own posterior and its time in the utterance.
// - `out_of_vocabulary`: the recognised words that `known_words` (when set, e.g. the DLM's
//   vocabulary) does not hold. With the domain model the decoder only says words of its
//   dictionary, so these appear with another language model, such as the generic one.
// - Deterministic: the same audio gives the same transcript. Not thread-safe (one decoder):
//   transcribe() takes a lock, so one Recognizer may be shared but decodes one at a time.
#pragma once

#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "speech/audio.h"

struct ps_decoder_s;

namespace s2t::speech {

/// A recognizer model file that is missing or that PocketSphinx cannot read.
class RecognizerError : public core::Error {
 public:
  using core::Error::Error;
};

/// Where the domain language model ships, relative to the source tree.
inline constexpr const char* kDefaultLanguageModel = "models/speech/commands.lm";
/// Where its dictionary ships.
inline constexpr const char* kDefaultDictionary = "models/speech/commands.dic";

/// The transcript confidence under which a caller should ask to repeat rather than act: chosen
/// on the tuning voices of the spoken set (never the test voices), where it refuses more wrong
/// transcripts than right ones (docs/RESULTS.md, speech).
inline constexpr double kRecommendedMinConfidence = 1e-5;

/// Debian's US-English acoustic model directory.
std::string defaultAcousticModel();
/// Debian's generic US-English language model and dictionary (the baseline).
std::string genericLanguageModel();
std::string genericDictionary();

struct RecognizerConfig {
  std::string acoustic_model = defaultAcousticModel();
  std::string language_model = kDefaultLanguageModel;
  std::string dictionary = kDefaultDictionary;
  double language_weight = 0.0;  ///< PocketSphinx -lw; 0: the decoder's default (6.5)
  /// Amplitude (sample units) of the faint deterministic noise added to every utterance and
  /// its padding: digital silence between synthetic words has no spectrum for the front end.
  double noise_floor = 64.0;
  /// Further PocketSphinx options as flag and value ("-lw", "8"), applied last (so they override
  /// the search beams the recognizer widens from PocketSphinx's defaults, see recognizer.cpp). PocketSphinx's
  /// own spectral noise subtraction and silence removal are off (-remove_noise no,
  /// -remove_silence no): speexdsp and the cutter do both before it, and PocketSphinx's
  /// estimates start from nothing in every utterance (measured: docs/RESULTS.md, speech).
  std::vector<std::pair<std::string, std::string>> decoder_options;
  std::set<std::string> known_words;  ///< for Transcript::out_of_vocabulary; empty: not checked
};

/// One recognised word.
struct HeardWord {
  std::string word;
  double start_s = 0.0, end_s = 0.0;  ///< within the utterance
  double posterior = 0.0;             ///< in [0, 1]
};

/// What was heard in one utterance.
struct Transcript {
  std::string text;         ///< the words, space-separated; empty: nothing recognised
  double confidence = 0.0;  ///< posterior of the whole hypothesis, [0, 1]
  std::vector<HeardWord> words;
  std::vector<std::string> out_of_vocabulary;  ///< recognised words outside RecognizerConfig::known_words
  double audio_s = 0.0;                        ///< the utterance's length
  double decode_s = 0.0;                       ///< wall-clock decoding time
};

class Recognizer {
 public:
  explicit Recognizer(RecognizerConfig config = {});
  ~Recognizer();
  Recognizer(const Recognizer&) = delete;
  Recognizer& operator=(const Recognizer&) = delete;

  /// Decodes `audio` as one utterance.
  Transcript transcribe(const Audio& audio) const;

  const RecognizerConfig& config() const { return config_; }

 private:
  RecognizerConfig config_;
  ps_decoder_s* decoder_ = nullptr;
  mutable std::mutex mutex_;
};

}  // namespace s2t::speech
