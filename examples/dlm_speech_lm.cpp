// dlm-speech-lm: builds the speech front end's domain language model and dictionary from a
// command corpus (the training set's leader commands, as `dlm-dataset commands` writes them).
// Every command is written as it is said (dlm/text/spoken_form.h: numbers in words, unit
// names), IRSTLM's tlm estimates an n-gram model from those sentences (ARPA), and the
// dictionary is the subset of Debian's CMU dictionary for the model's words (compounds composed,
// words without a pronunciation listed). scripts/build_speech_lm.sh runs it on the shipped data.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include "core/random.h"
#include "dlm/text/spoken_form.h"
#include "dlm/text/word_variants.h"
#include "speech/pronunciation_dictionary.h"
#include "speech/recognizer.h"

namespace {

using namespace s2t;

// The ways of saying a number a corpus line gets, in turn: a recognizer should know "a hundred
// and five" and "one hundred five" alike.
dlm::text::NumberWording wordingFor(std::size_t line) {
  dlm::text::NumberWording w;
  w.a_hundred = line % 2 == 0;
  w.with_and = line % 3 != 2;
  w.and_a_half = line % 4 != 3;
  return w;
}

std::vector<std::string> readCommands(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the command file");
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    const std::string command = line.substr(0, line.find('\t'));
    if (command.empty() || command == "command") continue;  // the header
    out.push_back(command);
  }
  if (out.empty()) throw std::runtime_error(path + ": no commands");
  return out;
}

std::string tlmPath() {
  for (const char* p : {"/usr/lib/irstlm/bin/tlm", "/usr/bin/tlm"})
    if (std::filesystem::exists(p)) return p;
  throw std::runtime_error("IRSTLM's tlm is not installed (bash scripts/setup.sh installs the irstlm package)");
}

// The words a corpus word may be said as, and how likely each is.
struct SaidAs {
  std::vector<std::string> words;
  std::vector<double> weights;  ///< relative, one per word; empty: uniform
};

// Corpus word -> the dictionary's words the standardizer reads as the same word (plain words of
// 3 to 14 letters; the rest are names, abbreviations and compounds nobody says to a robot).
// Uniform weights draw among hundreds of WordNet's rare verbs ("move" has over 300, so "walk" was
// said about once in the corpus); "semcor" weights draw by how common a word is and leaves out
// the words SemCor never saw, and it varies every word the standardizer reads as a key ("go" as
// well as "move", since "go" is read as "move").
std::map<std::string, SaidAs> saidAsOf(const speech::PronunciationDictionary& dictionary, bool semcor,
                                       const std::set<std::string>& corpus_words) {
  std::vector<std::string> candidates;
  for (const std::string& w : dictionary.words())
    if (w.size() >= 3 && w.size() <= 14 && std::all_of(w.begin(), w.end(), [](char c) { return c >= 'a' && c <= 'z'; }))
      candidates.push_back(w);
  std::cerr << "dlm-speech-lm: reading " << candidates.size() << " dictionary words with the standardizer\n";
  dlm::text::StandardizerOptions options;
  options.spelling_correction = false;
  const dlm::text::Standardizer standardizer(options);
  const auto readAs = dlm::text::wordsReadAs(standardizer, candidates);
  std::map<std::string, SaidAs> out;
  for (const auto& [key, words] : readAs) {
    SaidAs& s = out[key];
    for (const std::string& w : words) {
      if (!semcor) {
        s.words.push_back(w);
      } else if (const int n = dlm::text::timesSaid(w); n > 0) {
        s.words.push_back(w), s.weights.push_back(n);
      }
    }
    if (semcor && !s.words.empty()) s.words.push_back(key), s.weights.push_back(std::max(1, dlm::text::timesSaid(key)));
  }
  if (semcor)  // the corpus's own synonyms of a key share its variants
    for (const auto& [key, s] : std::map<std::string, SaidAs>(out))
      for (const std::string& w : s.words)
        if (corpus_words.count(w) && !out.count(w)) out[w] = s;
  for (auto it = out.begin(); it != out.end();) it = it->second.words.empty() ? out.erase(it) : std::next(it);
  return out;
}

// The stream of the corpus's variant draws (core::mixSeed's stream constant, this tool's own).
constexpr std::uint64_t kVariantStream = 0x5be3c4a1d2f09e87ull;

// One of the words, by weight (uniformly when there are no weights).
const std::string& draw(const SaidAs& s, core::SplitMix64& rng) {
  if (s.weights.empty()) return s.words[rng.next() % s.words.size()];
  double pick = rng.uniform(0.0, std::accumulate(s.weights.begin(), s.weights.end(), 0.0));
  std::size_t i = 0;
  while (i + 1 < s.words.size() && (pick -= s.weights[i]) >= 0) ++i;
  return s.words[i];
}

// `said` with each word that has variants replaced, half the time, by one of them.
std::string withOtherWords(const std::string& said, const std::map<std::string, SaidAs>& saidAs,
                           core::SplitMix64& rng) {
  std::istringstream in(said);
  std::string out;
  for (std::string w; in >> w;) {
    const auto it = saidAs.find(w);
    if (it != saidAs.end() && rng.chance(0.5)) w = draw(it->second, rng);
    out += (out.empty() ? "" : " ") + w;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Build the speech front end's domain language model and dictionary from a command corpus.\n"
      "The corpus is a command file (first column; `dlm-dataset commands data/train.s2td --out\n"
      "FILE.tsv` writes one). Writes OUT/commands.lm (ARPA, IRSTLM's tlm) and OUT/commands.dic\n"
      "(CMU format); the sentences as said go to --corpus. Deterministic: the same command file\n"
      "gives the same bytes (scripts/build_speech_lm.sh rebuilds the shipped pair)."};
  std::string commands_path, out_dir = "models/speech", cmudict = speech::genericDictionary(), smoothing = "wb",
                             corpus_path = "build/speech_corpus.txt";
  int order = 3, variants = 2, word_variants = 1;
  std::string variant_weights = "semcor";
  app.add_option("--commands", commands_path, "command file (TSV, the command in the first column)")->required();
  app.add_option("--out", out_dir, "output folder")->capture_default_str();
  app.add_option("--cmudict", cmudict, "the general pronunciation dictionary")->capture_default_str();
  app.add_option("--order", order, "n-gram order")->check(CLI::Range(2, 5))->capture_default_str();
  app.add_option("--number-variants", variants,
                 "sentences added per command with its numbers replaced by others (dlm/text/spoken_form.h)")
      ->check(CLI::Range(0, 20))
      ->capture_default_str();
  app.add_option("--word-variants", word_variants,
                 "sentences added per command with words replaced by others the standardizer reads\n"
                 "the same way (dlm/text/word_variants.h; candidates: the CMU dictionary's words)")
      ->check(CLI::Range(0, 20))
      ->capture_default_str();
  app.add_option("--variant-weights", variant_weights,
                 "how word variants are drawn: semcor (by WordNet's sense-tagged counts, words it\n"
                 "never saw left out) or uniform")
      ->check(CLI::IsMember({"semcor", "uniform"}))
      ->capture_default_str();
  app.add_option("--corpus", corpus_path, "where the sentences as said are written")->capture_default_str();
  app.add_option("--smoothing", smoothing,
                 "tlm's -lm: wb (Witten-Bell; shift-beta and Kneser-Ney cannot estimate their\n"
                 "count-of-counts on a corpus this regular)")
      ->check(CLI::IsMember({"msb", "kn", "wb", "sb"}))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    const std::vector<std::string> commands = readCommands(commands_path);
    const speech::PronunciationDictionary dictionary = speech::PronunciationDictionary::load(cmudict);
    std::filesystem::create_directories(out_dir);
    if (std::filesystem::path(corpus_path).has_parent_path())
      std::filesystem::create_directories(std::filesystem::path(corpus_path).parent_path());
    std::set<std::string> words;
    {
      std::ofstream corpus(corpus_path);
      const auto write = [&](const std::string& sentence) {
        std::istringstream in(sentence);
        corpus << "<s>";
        for (std::string w; in >> w;) corpus << " " << w, words.insert(w);
        corpus << " </s>\n";
      };
      std::vector<std::string> said_commands;
      std::set<std::string> corpus_words;
      for (std::size_t i = 0; i < commands.size(); ++i) {
        said_commands.push_back(dlm::text::spokenForm(commands[i], wordingFor(i)));
        std::istringstream in(said_commands.back());
        for (std::string w; in >> w;) corpus_words.insert(w);
      }
      const auto saidAs = word_variants > 0 ? saidAsOf(dictionary, variant_weights == "semcor", corpus_words)
                                            : std::map<std::string, SaidAs>{};
      for (std::size_t i = 0; i < said_commands.size(); ++i) {
        const std::string& said = said_commands[i];
        if (said.empty()) continue;
        // Each command draws its variants from a stream of its own, so that a word read another
        // way changes the sentences of the commands that say it and no others.
        core::SplitMix64 rng(core::mixSeed(1, i, kVariantStream));
        write(said);
        for (int v = 0; v < variants; ++v) {
          const std::string other = dlm::text::withOtherNumbers(said, rng);
          if (other != said) write(other);
        }
        for (int v = 0; v < word_variants; ++v) {
          const std::string other = withOtherWords(said, saidAs, rng);
          if (other != said) write(other);
        }
      }
      if (!corpus) throw std::runtime_error(corpus_path + ": write failed");
    }
    const std::vector<std::string> missing = dictionary.writeSubset(out_dir + "/commands.dic", words);
    if (!missing.empty()) {
      std::cerr << "dlm-speech-lm: no pronunciation for " << missing.size() << " word(s):";
      for (const auto& w : missing) std::cerr << " " << w;
      std::cerr << "\n  (add them to the corpus's spelling in dlm/text/spoken_form.cpp, or to the dictionary)\n";
      return 1;
    }
    const std::string lm_path = out_dir + "/commands.lm";
    const std::string cmd = tlmPath() + " -tr=\"" + corpus_path + "\" -n=" + std::to_string(order) +
                            " -lm=" + smoothing + " -o=\"" + lm_path + "\" > \"" + out_dir + "/tlm.log\" 2>&1";
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error("tlm failed; its output is in " + out_dir + "/tlm.log");
    std::filesystem::remove(out_dir + "/tlm.log");
    std::size_t composed = 0;
    for (const auto& w : words) composed += !dictionary.contains(w);
    std::cout << "wrote " << lm_path << " (" << order << "-gram, " << smoothing << ") and " << out_dir
              << "/commands.dic: " << commands.size() << " commands, " << words.size() << " words (" << composed
              << " composed from two dictionary words)\n";
  } catch (const std::exception& e) {
    std::cerr << "dlm-speech-lm: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
