// dlm-vocab-report: what the standardizer's word mappings do to a corpus, before a rule ships.
//
// Reads a text file with one command per line and prints, per mapping method and per mapped
// word pair, how many lines it changes, how many lines keep unknown words (and which words),
// and how many canonical texts differ when the meaning reader is switched off. A rule that
// changes training texts changes what the model was taught: each such line must be a correct
// reading, so the counts come first. --dump writes "text<TAB>unknown words" per line, for a
// diff between two builds.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "dlm/text/standardizer.h"

namespace {

using s2t::dlm::text::Standardizer;
using s2t::dlm::text::StandardizerOptions;
using Method = s2t::dlm::text::WordChange::Method;

const char* methodName(Method m) {
  switch (m) {
    case Method::kCanonical:
      return "canonical";
    case Method::kLemma:
      return "lemma";
    case Method::kSynonym:
      return "synonym";
    case Method::kHypernym:
      return "hypernym";
    case Method::kSpelling:
      return "spelling";
    case Method::kMeaning:
      return "meaning";
    case Method::kSound:
      return "sound";
  }
  return "?";
}

template <typename Map>
void printTop(const char* title, const Map& counts, std::size_t top) {
  std::vector<std::pair<std::size_t, std::string>> rows;
  for (const auto& [key, n] : counts) rows.push_back({n, key});
  std::sort(rows.begin(), rows.end(),
            [](const auto& a, const auto& b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
  std::cout << title << " (" << rows.size() << " distinct)\n";
  for (std::size_t i = 0; i < rows.size() && i < top; ++i)
    std::cout << "  " << rows[i].first << "  " << rows[i].second << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Per mapping method, how many lines of a corpus the standardizer changes"};
  std::string input, dump;
  std::size_t top = 30;
  app.add_option("input", input, "text file, one command per line")->required();
  app.add_option("--dump", dump, "write canonical text and unknown words per line to this file");
  app.add_option("--top", top, "word pairs and unknown words listed per table")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::ifstream in(input);
  if (!in) {
    std::cerr << "dlm-vocab-report: " << input << ": cannot open\n";
    return 1;
  }
  std::ofstream out;
  if (!dump.empty()) {
    out.open(dump);
    if (!out) {
      std::cerr << "dlm-vocab-report: " << dump << ": cannot write\n";
      return 1;
    }
  }
  const Standardizer standardizer;
  StandardizerOptions without_reader;
  without_reader.read_meanings = false;
  const Standardizer baseline(without_reader);

  std::size_t lines = 0, with_unknown = 0, reader_changes_text = 0, not_ok = 0;
  std::map<std::string, std::size_t> lines_per_method, lines_per_pair, lines_per_unknown;
  std::string line;
  while (std::getline(in, line)) {
    ++lines;
    const auto r = standardizer.standardize(line);
    if (!r.ok()) ++not_ok;
    std::set<std::string> methods, pairs, unknown(r.unknown_words.begin(), r.unknown_words.end());
    for (const auto& c : r.changes) {
      methods.insert(methodName(c.method));
      pairs.insert(std::string(methodName(c.method)) + "  " + c.from + " -> " + c.to);
    }
    for (const auto& m : methods) ++lines_per_method[m];
    for (const auto& p : pairs) ++lines_per_pair[p];
    for (const auto& u : unknown) ++lines_per_unknown[u];
    if (!unknown.empty()) ++with_unknown;
    if (baseline.standardize(line).text != r.text) ++reader_changes_text;
    if (out) {
      out << r.text << '\t';
      for (std::size_t i = 0; i < r.unknown_words.size(); ++i) out << (i ? " " : "") << r.unknown_words[i];
      out << '\n';
    }
  }
  std::cout << "lines: " << lines << "\nlines not a motion or empty: " << not_ok
            << "\nlines with unknown words: " << with_unknown
            << "\nlines whose text the meaning reader changes: " << reader_changes_text << "\n";
  printTop("lines changed per method", lines_per_method, lines_per_method.size());
  printTop("lines changed per word pair", lines_per_pair, top);
  printTop("lines per unknown word", lines_per_unknown, top);
  return 0;
}
