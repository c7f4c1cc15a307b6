// dlm-speech-set: makes a spoken test set from command sets. Every chosen command is said as a
// person says it (dlm/text/spoken_form.h) by a flite voice and by an espeak-ng voice, clean and
// with sox's pink noise mixed in at each SNR asked for; the audio goes to OUT/wav/ and the list
// to OUT/spoken_set.tsv, which dlm-speech-eval scores. Synthetic voices are not people: see
// docs/RESULTS.md for what this leaves unmeasured. The audio is made here, never committed.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "core/random.h"
#include "dlm/text/spoken_form.h"
#include "dlm/training/command_set.h"
#include "speech/audio.h"
#include "speech/pronunciation_dictionary.h"
#include "speech/recognizer.h"

namespace {

using namespace s2t;
namespace fs = std::filesystem;

// The voices of each role. Test voices are never used to tune the front end (its confidence
// threshold, the cutter's settings); tuning voices never appear in a test set. kal16 is kal's
// speaker at 16 kHz, so both are tuning voices.
struct Voices {
  std::vector<std::string> flite;
  std::vector<std::string> espeak;  // "voice speed"
};

Voices voicesFor(const std::string& role) {
  if (role == "tuning") return {{"kal", "kal16"}, {"en-gb-x-rp 170", "en-us+m7 150"}};
  return {{"awb", "rms", "slt"}, {"en-us 150", "en-us+f3 170", "en-gb-scotland 140", "en-029 160", "en-us+m3 180"}};
}

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}  // paths made here have no quote

void run(const std::string& command) {
  if (std::system(command.c_str()) != 0) throw std::runtime_error("failed: " + command);
}

std::string pick(const std::vector<std::string>& list, std::size_t i) {
  return list[i % list.size()];
}

// `speech` with `noise` (from `offset`) at `snr_db`, and half a second of the noise alone on
// each side; clean (snr_db infinite): the same layout with silence.
speech::Audio mixed(const speech::Audio& speech, const speech::Audio& noise, std::size_t offset, double snr_db) {
  const std::size_t pad = speech::kSampleRate / 2;
  speech::Audio out;
  out.samples.assign(speech.samples.size() + 2 * pad, 0);
  const double gain = std::isfinite(snr_db) ? speech::rmsLevel(speech) / std::max(1.0, speech::rmsLevel(noise)) /
                                                  std::pow(10.0, snr_db / 20)
                                            : 0.0;
  for (std::size_t i = 0; i < out.samples.size(); ++i) {
    double v = i >= pad && i - pad < speech.samples.size() ? speech.samples[i - pad] : 0.0;
    v += gain * noise.samples[(offset + i) % noise.samples.size()];
    out.samples[i] = static_cast<std::int16_t>(std::lround(std::clamp(v, -32767.0, 32767.0)));
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Make a spoken test set: each chosen command of the command files is said by a flite voice and\n"
      "an espeak-ng voice (numbers in words, units by name, a typo the pronunciation dictionary lacks\n"
      "said as the standardizer corrects it), clean and with pink noise (sox) at each\n"
      "--snr. Writes OUT/wav/*.wav and OUT/spoken_set.tsv (wav, command, said, x_m, y_m, theta_deg,\n"
      "parts, kind, synthesizer, voice, snr_db; clean rows say \"clean\"), which dlm-speech-eval\n"
      "scores. Deterministic: the same arguments give the same audio."};
  std::vector<std::string> command_files;
  std::vector<std::size_t> counts;
  std::vector<double> snrs = {20, 10};
  std::string out_dir, role = "test";
  std::uint64_t seed = 1;
  app.add_option("--commands", command_files, "command set files (dlm-eval --commands format)")->required();
  app.add_option("--count", counts, "commands taken from each file, spread evenly (default: all)");
  app.add_option("--snr", snrs, "noise levels, dB SNR")->capture_default_str();
  app.add_option("--voices", role, "test or tuning voices (never both in one measurement)")
      ->check(CLI::IsMember({"test", "tuning"}))
      ->capture_default_str();
  app.add_option("--seed", seed, "chooses the noise segments and the number wordings")->capture_default_str();
  app.add_option("--out", out_dir, "output folder")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    const Voices voices = voicesFor(role);
    fs::create_directories(out_dir + "/wav");
    const std::string noise_path = out_dir + "/pink_noise.wav";
    // sox -R: repeatable noise; 60 s, each utterance takes its own stretch of it.
    run("sox -R -q -n -r 16000 -b 16 -c 1 " + quoted(noise_path) + " synth 60 pinknoise vol 0.3");
    const speech::Audio noise = speech::readWav(noise_path);
    std::ofstream index(out_dir + "/spoken_set.tsv");
    index << "wav\tcommand\tsaid\tx_m\ty_m\ttheta_deg\tparts\tkind\tsynthesizer\tvoice\tsnr_db\n";
    core::SplitMix64 rng(seed);
    // A typed typo ("rigth") is said as the word it was meant to be: nobody speaks a typo.
    const speech::PronunciationDictionary dictionary =
        speech::PronunciationDictionary::load(speech::genericDictionary());
    const dlm::text::Standardizer standardizer;
    const auto pronounceable = [&](const std::string& w) { return dictionary.contains(w); };
    std::size_t row = 0, files = 0;
    for (std::size_t f = 0; f < command_files.size(); ++f) {
      const dlm::training::CommandSet set = dlm::training::readCommandSet(command_files[f]);
      const std::size_t want = f < counts.size() ? std::min(counts[f], set.cases.size()) : set.cases.size();
      for (std::size_t k = 0; k < want; ++k, ++row) {
        const dlm::training::CommandCase& c = set.cases[k * set.cases.size() / want];
        dlm::text::NumberWording wording;
        wording.a_hundred = rng.chance(0.5);
        wording.with_and = rng.chance(0.7);
        wording.and_a_half = rng.chance(0.5);
        const std::string said = dlm::text::spokenFormAsMeant(c.command, standardizer, pronounceable, wording);
        const std::string text_path = out_dir + "/said.txt";
        std::ofstream(text_path) << said << "\n";
        for (const std::string synth : {"flite", "espeak-ng"}) {
          const std::string voice = synth == std::string("flite") ? pick(voices.flite, row) : pick(voices.espeak, row);
          const std::string raw = out_dir + "/raw.wav";
          if (synth == std::string("flite")) {
            run("flite -voice " + voice + " -f " + quoted(text_path) + " -o " + quoted(raw));
          } else {
            const auto space = voice.find(' ');
            run("espeak-ng -v " + voice.substr(0, space) + " -s " + voice.substr(space + 1) + " -f " +
                quoted(text_path) + " -w " + quoted(raw));
          }
          const speech::Audio clean = speech::readWav(raw);
          std::vector<double> levels = {INFINITY};
          levels.insert(levels.end(), snrs.begin(), snrs.end());
          for (double snr : levels) {
            const std::size_t offset = static_cast<std::size_t>(rng.next() % noise.samples.size());
            char name[128];
            std::snprintf(name, sizeof name, "wav/%05zu_%s_%s.wav", row, synth.c_str(),
                          std::isfinite(snr) ? (std::to_string(int(snr)) + "dB").c_str() : "clean");
            speech::writeWav(out_dir + "/" + name, mixed(clean, noise, offset, snr));
            index << name << '\t' << c.command << '\t' << said << '\t' << c.expected.x << '\t' << c.expected.y << '\t'
                  << c.expected.theta * 180.0 / M_PI << '\t' << c.parts << '\t' << c.kind << '\t' << synth << '\t'
                  << voice << '\t' << (std::isfinite(snr) ? std::to_string(int(snr)) : "clean") << '\n';
            ++files;
          }
        }
        if (row % 20 == 0) std::fprintf(stderr, "\rsaid %zu commands", row + 1);
      }
    }
    fs::remove(out_dir + "/said.txt");
    fs::remove(out_dir + "/raw.wav");
    std::fprintf(stderr, "\n");
    std::printf("wrote %s/spoken_set.tsv: %zu commands, %zu recordings (%s voices)\n", out_dir.c_str(), row, files,
                role.c_str());
  } catch (const std::exception& e) {
    std::cerr << "dlm-speech-set: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
