// dlm-transcribe: a WAV file in, what was said out (the speech front end alone: noise
// suppression, voice activity, PocketSphinx with the domain language model).

#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>

#include "speech/listener.h"
#include "speech/pronunciation_dictionary.h"

int main(int argc, char** argv) {
  using namespace s2t::speech;
  CLI::App app{
      "Print what was said in a WAV file (any PCM or float WAV; converted to 16 kHz mono).\n"
      "The recording is one command: from its first speech to its last, decoded as one\n"
      "utterance. Prints the transcript alone, or with --json an object {transcript,\n"
      "transcript_confidence, words [{word, start_s, end_s, posterior}], out_of_vocabulary (heard\n"
      "words the domain dictionary lacks: with --generic or another --lm), start_s, end_s,\n"
      "audio_s, decode_s, real_time_factor}; \"no speech\" (exit code 3) when there is none.\n\n"
      "Exit codes: 0 a transcript, 1 bad input (the audio or a model file; the message says\n"
      "which), 2 usage, 3 no speech."};
  std::string wav, lm = kDefaultLanguageModel, dict = kDefaultDictionary, hmm = defaultAcousticModel();
  bool json_out = false, no_denoise = false, generic = false;
  app.add_option("wav", wav, "the WAV file")->required();
  app.add_option("--lm", lm, "language model (ARPA or binary)")->capture_default_str();
  app.add_option("--dict", dict, "pronunciation dictionary")->capture_default_str();
  app.add_option("--hmm", hmm, "acoustic model folder")->capture_default_str();
  app.add_flag("--generic", generic, "Debian's generic US-English language model and dictionary (the baseline)");
  app.add_flag("--no-denoise", no_denoise, "skip speexdsp's noise suppression");
  app.add_flag("--json", json_out, "print a JSON object instead of the transcript alone");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    RecognizerConfig rc;
    rc.acoustic_model = hmm;
    rc.language_model = generic ? genericLanguageModel() : lm;
    rc.dictionary = generic ? genericDictionary() : dict;
    if (rc.dictionary != kDefaultDictionary) rc.known_words = PronunciationDictionary::load(kDefaultDictionary).words();
    CutterOptions co;
    co.suppression.denoise = !no_denoise;
    const Audio audio = readWav(wav);
    const Listener listener(std::make_shared<const Recognizer>(rc), co);
    const auto heard = listener.hearCommand(audio);
    if (json_out) {
      nlohmann::json j;
      j["audio_s"] = audio.seconds();
      if (!heard) {
        j["status"] = "no speech";
      } else {
        const Transcript& t = heard->transcript;
        j["status"] = "ok";
        j["transcript"] = t.text;
        j["transcript_confidence"] = t.confidence;
        j["words"] = nlohmann::json::array();
        for (const HeardWord& w : t.words)
          j["words"].push_back({{"word", w.word},
                                {"start_s", w.start_s + heard->start_s},
                                {"end_s", w.end_s + heard->start_s},
                                {"posterior", w.posterior}});
        j["out_of_vocabulary"] = t.out_of_vocabulary;
        j["start_s"] = heard->start_s;
        j["end_s"] = heard->end_s;
        j["decode_s"] = t.decode_s;
        j["real_time_factor"] = audio.seconds() > 0 ? t.decode_s / audio.seconds() : 0.0;
      }
      std::cout << j.dump() << "\n";
    } else if (heard) {
      std::cout << heard->transcript.text << "\n";
    } else {
      std::cerr << "dlm-transcribe: no speech in " << wav << "\n";
    }
    return heard ? 0 : 3;
  } catch (const std::exception& e) {
    std::cerr << "dlm-transcribe: " << e.what() << "\n";
    return 1;
  }
}
