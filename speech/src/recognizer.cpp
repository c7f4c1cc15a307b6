#include "speech/recognizer.h"

#include <pocketsphinx.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/random.h"

namespace s2t::speech {
namespace {

// The decoder hears silence before and after the words: without it a recording that starts
// with speech loses its first word (the search starts inside it).
constexpr double kPadSeconds = 0.25;
// The padding is faint noise rather than digital zeros, whose log energy the front end cannot take.
constexpr double kPadAmplitude = 4.0;

// Search beams wider than PocketSphinx's own (-beam 1e-48, -wbeam 7e-29, -pbeam 1e-48, -lpbeam
// 1e-40, -lponlybeam 7e-29): with those, pruning lost the right words of a third to a half of the tuning
// voices' errors (flite clean WER 5.9 -> 3.7 %, espeak-ng 20 dB 12.0 -> 6.3 % on training
// commands), at 1.5-2x the decoding time, still a real-time factor near 0.1 (docs/RESULTS.md).
// Wider still (1e-80 and beyond) gained nothing more.
const std::vector<std::pair<std::string, std::string>> kSearchBeams = {
    {"-beam", "1e-70"}, {"-wbeam", "1e-50"}, {"-pbeam", "1e-70"}, {"-lpbeam", "1e-60"}, {"-lponlybeam", "1e-50"}};

// Sets a flag's value in a PocketSphinx argument list, replacing an earlier value: the parser
// refuses a flag given twice.
void setOption(std::vector<std::string>& argv, const std::string& flag, const std::string& value) {
  for (std::size_t i = 0; i + 1 < argv.size(); i += 2)
    if (argv[i] == flag) {
      argv[i + 1] = value;
      return;
    }
  argv.insert(argv.end(), {flag, value});
}

void requireFile(const std::string& path, const char* what) {
  std::error_code ec;
  if (path.empty() || !std::filesystem::exists(path, ec))
    throw RecognizerError(path.empty() ? std::string("<") + what + ">" : path, std::string("no such ") + what);
}

Audio padded(const Audio& audio, double floor) {
  core::SplitMix64 rng(0x5eec4);
  const std::size_t pad = static_cast<std::size_t>(kPadSeconds * kSampleRate);
  Audio out;
  out.samples.reserve(audio.samples.size() + 2 * pad);
  const double pad_amplitude = std::max(kPadAmplitude, floor);
  const auto noise = [&] { return static_cast<std::int16_t>(std::lround(rng.uniform(-pad_amplitude, pad_amplitude))); };
  for (std::size_t i = 0; i < pad; ++i) out.samples.push_back(noise());
  for (std::int16_t v : audio.samples)
    out.samples.push_back(
        static_cast<std::int16_t>(std::clamp<double>(v + std::lround(rng.uniform(-floor, floor)), -32767, 32767)));
  for (std::size_t i = 0; i < pad; ++i) out.samples.push_back(noise());
  return out;
}

bool isFiller(const std::string& w) {
  return w.empty() || w[0] == '<' || w[0] == '[' || w[0] == '+' || w == "sil";
}

// "forward(2)" (an alternative pronunciation) -> "forward".
std::string baseWord(std::string w) {
  const auto paren = w.find('(');
  if (paren != std::string::npos) w.erase(paren);
  return w;
}

}  // namespace

std::string defaultAcousticModel() {
  return std::string(S2T_POCKETSPHINX_MODELDIR) + "/en-us/en-us";
}
std::string genericLanguageModel() {
  return std::string(S2T_POCKETSPHINX_MODELDIR) + "/en-us/en-us.lm.bin";
}
std::string genericDictionary() {
  return std::string(S2T_POCKETSPHINX_MODELDIR) + "/en-us/cmudict-en-us.dict";
}

Recognizer::Recognizer(RecognizerConfig config) : config_(std::move(config)) {
  requireFile(config_.acoustic_model + "/mdef", "acoustic model");
  requireFile(config_.language_model, "language model");
  requireFile(config_.dictionary, "dictionary");
  std::vector<std::string> argv = {
      "-hmm",      config_.acoustic_model, "-lm", config_.language_model, "-dict", config_.dictionary, "-logfn",
      "/dev/null", "-remove_noise",        "no",  "-remove_silence",      "no"};
  for (const auto& [flag, value] : kSearchBeams) setOption(argv, flag, value);
  if (config_.language_weight > 0) setOption(argv, "-lw", std::to_string(config_.language_weight));
  for (const auto& [flag, value] : config_.decoder_options) setOption(argv, flag, value);
  std::vector<char*> c_argv;
  for (std::string& a : argv) c_argv.push_back(a.data());
  cmd_ln_t* args = cmd_ln_parse_r(nullptr, ps_args(), static_cast<int>(c_argv.size()), c_argv.data(), TRUE);
  if (!args)
    throw RecognizerError(config_.language_model, "PocketSphinx refused the configuration (an unknown option?)");
  decoder_ = ps_init(args);
  cmd_ln_free_r(args);  // the decoder keeps its own reference
  if (!decoder_)
    throw RecognizerError(config_.language_model + " / " + config_.dictionary,
                          "PocketSphinx cannot load the language model or the dictionary (corrupt, or a word of the "
                          "model has no pronunciation)");
}

Recognizer::~Recognizer() {
  if (decoder_) ps_free(decoder_);
}

Transcript Recognizer::transcribe(const Audio& audio) const {
  const auto t0 = std::chrono::steady_clock::now();
  const Audio input = padded(audio, config_.noise_floor);
  Transcript t;
  t.audio_s = audio.seconds();
  std::lock_guard<std::mutex> lock(mutex_);
  // Each utterance on its own: a new stream resets the front end's noise and silence
  // statistics, which would otherwise carry one utterance's audio into the next one's result.
  ps_start_stream(decoder_);
  if (ps_start_utt(decoder_) < 0) throw RecognizerError("<decoder>", "cannot start an utterance");
  ps_process_raw(decoder_, input.samples.data(), input.samples.size(), FALSE, TRUE);
  ps_end_utt(decoder_);
  std::int32_t score = 0;
  const char* hyp = ps_get_hyp(decoder_, &score);
  logmath_t* lmath = ps_get_logmath(decoder_);
  t.confidence = hyp && *hyp ? std::clamp(logmath_exp(lmath, ps_get_prob(decoder_)), 0.0, 1.0) : 0.0;
  const double frame_s = 0.01;  // the acoustic model's 100 frames a second
  for (ps_seg_t* seg = ps_seg_iter(decoder_); seg; seg = ps_seg_next(seg)) {
    const std::string word = baseWord(ps_seg_word(seg));
    if (isFiller(word)) continue;
    int sf = 0, ef = 0;
    ps_seg_frames(seg, &sf, &ef);
    std::int32_t ascr = 0, lscr = 0, lback = 0;
    const std::int32_t post = ps_seg_prob(seg, &ascr, &lscr, &lback);
    HeardWord w{word, std::max(0.0, sf * frame_s - kPadSeconds), std::max(0.0, ef * frame_s - kPadSeconds),
                std::clamp(logmath_exp(lmath, post), 0.0, 1.0)};
    t.text += (t.text.empty() ? "" : " ") + w.word;
    if (!config_.known_words.empty() && !config_.known_words.count(w.word)) t.out_of_vocabulary.push_back(w.word);
    t.words.push_back(std::move(w));
  }
  t.decode_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return t;
}

}  // namespace s2t::speech
