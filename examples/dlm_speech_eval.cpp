// dlm-speech-eval: scores the speech front end on a spoken set (dlm-speech-set makes one):
// word error rate, and the DLM's pose SR from the audio beside the same commands typed, by
// synthesizer and noise level; real-time factor of decoding. The typed and the spoken version
// of a command sample with the same seed, so the gap between them is the front end's alone.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "dlm/model/directive_model.h"
#include "dlm/model/threads.h"
#include "dlm/training/evaluation.h"
#include "speech/listener.h"
#include "speech/word_errors.h"

namespace {

using namespace s2t;

struct SpokenRow {
  std::string wav, command, said, kind, synthesizer, voice, snr;
  geometry::Pose2 expected;
  int parts = 1;
};

std::vector<SpokenRow> readSpokenSet(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the spoken set");
  const std::string dir = path.find('/') == std::string::npos ? "." : path.substr(0, path.rfind('/'));
  std::vector<SpokenRow> rows;
  std::string line;
  std::getline(in, line);  // header
  for (int number = 2; std::getline(in, line); ++number) {
    std::vector<std::string> f;
    std::istringstream fields(line);
    for (std::string x; std::getline(fields, x, '\t');) f.push_back(x);
    if (f.size() != 11) throw std::runtime_error(path + ": line " + std::to_string(number) + ": expected 11 fields");
    SpokenRow r{dir + "/" + f[0], f[1], f[2], f[7], f[8], f[9], f[10], {}, std::stoi(f[6])};
    r.expected = {std::stod(f[3]), std::stod(f[4]), std::stod(f[5]) * M_PI / 180.0};
    rows.push_back(std::move(r));
  }
  if (rows.empty()) throw std::runtime_error(path + ": no rows");
  return rows;
}

struct Heard {
  std::string text;
  double confidence = 0.0;
  double min_word_posterior = 0.0;
  bool speech = false;
  double rtf = 0.0;
};

// One measured condition: rows of one synthesizer and noise level, through one front end.
struct Condition {
  std::string synthesizer, snr, front_end;
  std::vector<std::size_t> rows;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

dlm::training::CommandSet asSet(const std::vector<SpokenRow>& rows, const std::vector<std::size_t>& picks,
                                const std::vector<std::string>& texts) {
  dlm::training::CommandSet set;
  set.source = "<spoken set>";
  for (std::size_t k = 0; k < picks.size(); ++k) {
    const SpokenRow& r = rows[picks[k]];
    set.cases.push_back({texts[k], r.expected, r.parts, r.kind, k + 2});
  }
  return set;
}

}  // namespace

int main(int argc, char** argv) {
  setenv("OPENBLAS_NUM_THREADS", "1", 0);
  CLI::App app{
      "Score the speech front end on a spoken set (dlm-speech-set writes one): per synthesizer and\n"
      "noise level, the word error rate against what was said, the DLM's pose SR (final pose within\n"
      "10 cm and 10 deg of COMMANDS.md) from the audio and from the same commands typed (same seeds),\n"
      "how many recordings gave no speech or a transcript under --min-confidence (asked to repeat;\n"
      "counted as misses), how many transcripts acted on missed the pose (wrong motions), and the\n"
      "median real-time factor of decoding. At 10 dB and below each\n"
      "recording is also decoded without noise suppression, and --generic adds Debian's generic\n"
      "language model on the clean recordings (the baseline)."};
  std::string set_path, model_path = dlm::model::kDefaultModelFile, json_out, scores_out;
  double min_confidence = speech::kRecommendedMinConfidence;
  bool generic = false;
  dlm::training::EvaluationOptions o;
  app.add_option("--set", set_path, "spoken_set.tsv of dlm-speech-set")->required();
  app.add_option("--model", model_path, "DLM model file")->capture_default_str();
  app.add_option("--min-confidence", min_confidence, "transcripts under this confidence are asked to repeat")
      ->capture_default_str();
  app.add_flag("--generic", generic, "also decode the clean recordings with the generic language model");
  speech::RecognizerConfig rc;
  int ns_db = speech::NoiseSuppression{}.max_attenuation_db;
  std::size_t stride = 1;
  app.add_option("--lm", rc.language_model, "the domain language model")->capture_default_str();
  app.add_option("--dict", rc.dictionary, "its dictionary")->capture_default_str();
  app.add_option("--lw", rc.language_weight, "PocketSphinx language weight (0: its default)")->capture_default_str();
  app.add_option("--noise-floor", rc.noise_floor, "faint noise added before decoding (sample units)")
      ->capture_default_str();
  double lead_in = speech::CutterOptions{}.lead_in_s, tail = speech::CutterOptions{}.tail_s;
  app.add_option("--lead-in", lead_in, "audio kept before the speech onset, s")->capture_default_str();
  app.add_option("--tail", tail, "audio kept after the last speech, s")->capture_default_str();
  app.add_option("--ns-db", ns_db, "noise suppression: most attenuation, dB (negative)")->capture_default_str();
  std::vector<std::string> ps_options, only;
  app.add_option("--ps", ps_options, "further PocketSphinx options, as -flag=value");
  app.add_option("--only", only, "measure only these conditions (synthesizer:snr, e.g. flite:clean)");
  app.add_option("--stride", stride, "take every n-th command of the set")->capture_default_str();
  app.add_option("--seed", o.seed, "command i samples with seed + i")->capture_default_str();
  app.add_option("--json", json_out, "write the table as JSON to this file ('-': standard output)");
  app.add_option("--scores", scores_out, "write every recording's transcript and scores (TSV) to this file");
  CLI11_PARSE(app, argc, argv);
  dlm::model::configureThreads(1);
  try {
    for (const std::string& f : ps_options) {
      const auto eq = f.find('=');
      if (eq == std::string::npos) throw std::runtime_error("--ps " + f + ": give -flag=value");
      rc.decoder_options.emplace_back(f.substr(0, eq), f.substr(eq + 1));
    }
    const std::vector<SpokenRow> rows = readSpokenSet(set_path);
    const auto model = dlm::model::DirectiveModel::load(model_path);
    std::map<std::string, std::shared_ptr<const speech::Recognizer>> recognizers;
    recognizers["domain LM"] = std::make_shared<const speech::Recognizer>(rc);
    if (generic) {
      speech::RecognizerConfig g = rc;
      g.language_model = speech::genericLanguageModel();
      g.dictionary = speech::genericDictionary();
      recognizers["generic LM"] = std::make_shared<const speech::Recognizer>(g);
    }
    // The conditions, in table order.
    std::vector<Condition> conditions;
    std::map<std::string, std::size_t> index;
    const auto add = [&](const std::string& synth, const std::string& snr, const std::string& fe, std::size_t row) {
      const std::string key = synth + "|" + snr + "|" + fe;
      if (!index.count(key)) index[key] = conditions.size(), conditions.push_back({synth, snr, fe, {}});
      conditions[index[key]].rows.push_back(row);
    };
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const SpokenRow& r = rows[i];
      if (std::stoul(r.wav.substr(r.wav.rfind('/') + 1, 5)) % stride != 0) continue;
      if (!only.empty() && std::find(only.begin(), only.end(), r.synthesizer + ":" + r.snr) == only.end()) continue;
      add(r.synthesizer, r.snr, "domain LM + NS", i);
      if (r.snr != "clean" && std::stod(r.snr) <= 10) add(r.synthesizer, r.snr, "domain LM, no NS", i);
      if (generic && r.snr == "clean") add(r.synthesizer, r.snr, "generic LM + NS", i);
    }
    std::ofstream scores;
    if (!scores_out.empty()) {
      scores.open(scores_out);
      scores << "wav\tfront_end\tsaid\theard\tconfidence\tmin_word_posterior\tword_errors\tpose_success\ttyped_pose_"
                "success\n";
    }
    nlohmann::json table = nlohmann::json::array();
    std::printf("%-10s %-6s %-17s %6s %7s %6s %7s %6s %11s %11s %6s %6s\n", "synth", "noise", "front end", "recs",
                "WER %", "none", "repeat", "wrong", "SR audio %", "SR typed %", "gap", "RTF");
    std::size_t done = 0, total = 0;
    for (const Condition& c : conditions) total += c.rows.size();
    for (const Condition& c : conditions) {
      speech::CutterOptions co;
      co.suppression.denoise = c.front_end.find("no NS") == std::string::npos;
      co.suppression.max_attenuation_db = ns_db;
      co.lead_in_s = lead_in;
      co.tail_s = tail;
      const auto& rec = recognizers[c.front_end.find("generic") == std::string::npos ? "domain LM" : "generic LM"];
      const speech::Listener listener(rec, co);
      speech::WordErrors errors;
      std::vector<std::string> heard_texts, typed_texts;
      std::vector<double> rtfs;
      std::vector<Heard> heard(c.rows.size());
      std::vector<bool> acted(c.rows.size(), false);
      std::size_t none = 0, repeat = 0;
      for (std::size_t k = 0; k < c.rows.size(); ++k) {
        const SpokenRow& r = rows[c.rows[k]];
        const speech::Audio audio = speech::readWav(r.wav);
        const auto h = listener.hearCommand(audio);
        Heard& x = heard[k];
        x.speech = h.has_value();
        if (h) {
          x.text = h->transcript.text;
          x.confidence = h->transcript.confidence;
          x.min_word_posterior = 1.0;
          for (const auto& w : h->transcript.words) x.min_word_posterior = std::min(x.min_word_posterior, w.posterior);
          x.rtf = h->transcript.decode_s / std::max(1e-6, audio.seconds());
        }
        none += !x.speech;
        const bool asked = x.speech && x.confidence < min_confidence;
        repeat += asked;
        acted[k] = x.speech && !asked && !x.text.empty();
        errors.add(speech::wordErrors(speech::splitWords(r.said), speech::splitWords(x.text)));
        heard_texts.push_back(asked ? "" : x.text);
        typed_texts.push_back(r.command);
        rtfs.push_back(x.rtf);
        std::fprintf(stderr, "\rdecoding %zu / %zu", ++done, total);
      }
      const auto audio_r = dlm::training::evaluateCommandSet(*model, asSet(rows, c.rows, heard_texts), o);
      const auto typed_r = dlm::training::evaluateCommandSet(*model, asSet(rows, c.rows, typed_texts), o);
      const double sr_audio = 100 * audio_r.pose_success_rate, sr_typed = 100 * typed_r.pose_success_rate;
      std::size_t wrong = 0;  // transcripts acted on whose motion misses the pose
      for (std::size_t k = 0; k < c.rows.size(); ++k) wrong += acted[k] && !audio_r.per_command[k].pose_success;
      std::fprintf(stderr, "\r");
      std::printf("%-10s %-6s %-17s %6zu %7.1f %6zu %7zu %6zu %11.1f %11.1f %6.1f %6.3f\n", c.synthesizer.c_str(),
                  c.snr.c_str(), c.front_end.c_str(), c.rows.size(), 100 * errors.rate(), none, repeat, wrong, sr_audio,
                  sr_typed, sr_typed - sr_audio, median(rtfs));
      std::fflush(stdout);
      table.push_back({{"synthesizer", c.synthesizer},
                       {"snr_db", c.snr},
                       {"front_end", c.front_end},
                       {"recordings", c.rows.size()},
                       {"wer", errors.rate()},
                       {"no_speech", none},
                       {"asked_to_repeat", repeat},
                       {"wrong_motions", wrong},
                       {"pose_sr_audio", audio_r.pose_success_rate},
                       {"pose_sr_typed", typed_r.pose_success_rate},
                       {"median_rtf", median(rtfs)}});
      if (scores.is_open())
        for (std::size_t k = 0; k < c.rows.size(); ++k) {
          const SpokenRow& r = rows[c.rows[k]];
          scores << r.wav << '\t' << c.front_end << '\t' << r.said << '\t' << heard[k].text << '\t'
                 << heard[k].confidence << '\t' << heard[k].min_word_posterior << '\t'
                 << speech::wordErrors(speech::splitWords(r.said), speech::splitWords(heard[k].text)).edits() << '\t'
                 << audio_r.per_command[k].pose_success << '\t' << typed_r.per_command[k].pose_success << '\n';
        }
    }
    const nlohmann::json j = {
        {"set", set_path}, {"model", model_path}, {"min_confidence", min_confidence}, {"conditions", table}};
    if (json_out == "-")
      std::cout << j.dump(2) << "\n";
    else if (!json_out.empty())
      std::ofstream(json_out) << j.dump(2) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "dlm-speech-eval: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
