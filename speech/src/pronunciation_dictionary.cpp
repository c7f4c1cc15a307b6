#include "speech/pronunciation_dictionary.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "speech/recognizer.h"  // RecognizerError

namespace s2t::speech {
namespace {

constexpr std::size_t kMinPart = 3;  // shorter pieces ("a", "an", "ti") make nonsense compounds

}  // namespace

PronunciationDictionary PronunciationDictionary::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw RecognizerError(path, "cannot open the dictionary");
  PronunciationDictionary d;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream fields(line);
    std::string word, phone, phones;
    if (!(fields >> word)) continue;
    while (fields >> phone) phones += (phones.empty() ? "" : " ") + phone;
    if (phones.empty()) throw RecognizerError(path, "\"" + word + "\" has no phones", "line " + std::to_string(number));
    const auto paren = word.find('(');
    if (paren != std::string::npos) word.erase(paren);
    std::transform(word.begin(), word.end(), word.begin(), [](unsigned char c) { return std::tolower(c); });
    d.entries_[word].push_back(phones);
  }
  return d;
}

const std::vector<std::string>& PronunciationDictionary::pronunciations(const std::string& word) const {
  static const std::vector<std::string> none;
  const auto it = entries_.find(word);
  return it == entries_.end() ? none : it->second;
}

std::set<std::string> PronunciationDictionary::words() const {
  std::set<std::string> out;
  for (const auto& [word, phones] : entries_) out.insert(word);
  return out;
}

std::string PronunciationDictionary::composed(const std::string& word) const {
  std::size_t best_split = 0, best_shorter = 0;
  for (std::size_t i = kMinPart; i + kMinPart <= word.size(); ++i) {
    if (!contains(word.substr(0, i)) || !contains(word.substr(i))) continue;
    const std::size_t shorter = std::min(i, word.size() - i);
    if (shorter > best_shorter) best_shorter = shorter, best_split = i;
  }
  if (best_split == 0) return "";
  return pronunciations(word.substr(0, best_split)).front() + " " + pronunciations(word.substr(best_split)).front();
}

std::vector<std::string> PronunciationDictionary::writeSubset(const std::string& path,
                                                              const std::set<std::string>& words) const {
  std::ofstream out(path);
  if (!out) throw RecognizerError(path, "cannot write the dictionary");
  std::vector<std::string> missing;
  for (const std::string& w : words) {
    std::vector<std::string> phones = pronunciations(w);
    if (phones.empty() && !composed(w).empty()) phones.push_back(composed(w));
    if (phones.empty()) {
      missing.push_back(w);
      continue;
    }
    for (std::size_t i = 0; i < phones.size(); ++i)
      out << w << (i ? "(" + std::to_string(i + 1) + ")" : "") << " " << phones[i] << "\n";
  }
  if (!out) throw RecognizerError(path, "write failed");
  return missing;
}

}  // namespace s2t::speech
