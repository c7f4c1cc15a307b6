#include "dlm/text/src/homophones.h"

#include <fstream>
#include <sstream>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "dlm/text/spoken_numbers.h"
#include "dlm/text/src/lexicon.h"

namespace s2t::dlm::text::detail {
namespace {

// A dictionary line: "write R AY T", a variant "for(2) F ER".
bool readEntry(const std::string& line, std::string& word, std::string& sound) {
  std::istringstream in(line);
  if (!(in >> word)) return false;
  if (const auto paren = word.find('('); paren != std::string::npos) word.erase(paren);
  std::string phone;
  sound.clear();
  while (in >> phone) sound += (sound.empty() ? "" : " ") + phone;
  return !sound.empty();
}

std::unordered_set<std::string> targets() {
  std::unordered_set<std::string> t(directionList().begin(), directionList().end());
  t.insert(motionVerbList().begin(), motionVerbList().end());
  for (const auto& u : unitSpellings())
    if (u.word.size() > 1) t.insert(u.word);
  return t;
}

// word -> the target it sounds as (the first in the dictionary's order when several would).
std::unordered_map<std::string, std::string> readSoundAlikes() {
  std::unordered_map<std::string, std::string> out;
  std::ifstream file(S2T_PRONUNCIATION_DICTIONARY);
  if (!file) return out;
  const std::unordered_set<std::string> wanted = targets();
  std::vector<std::pair<std::string, std::string>> entries;
  std::unordered_map<std::string, std::string> target_of_sound;
  std::string line, word, sound;
  while (std::getline(file, line)) {
    if (!readEntry(line, word, sound)) continue;
    if (wanted.count(word)) target_of_sound.emplace(sound, word);
    entries.emplace_back(word, sound);
  }
  for (const auto& [w, s] : entries) {
    if (wanted.count(w) || w.find_first_not_of("abcdefghijklmnopqrstuvwxyz") != std::string::npos) continue;
    if (const auto t = target_of_sound.find(s); t != target_of_sound.end()) out.emplace(w, t->second);
  }
  return out;
}

}  // namespace

std::optional<std::string> soundAlikeTarget(const std::string& w) {
  static const std::unordered_map<std::string, std::string> alikes = readSoundAlikes();
  const auto it = alikes.find(w);
  if (it == alikes.end()) return std::nullopt;
  return it->second;
}

std::optional<Mapping> soundAlike(const std::string& w, const Vocabulary& vocabulary) {
  const auto target = soundAlikeTarget(w);
  if (!target) return std::nullopt;
  return vocabulary.knownWord(*target, WordChange::Method::kSound, true);
}

}  // namespace s2t::dlm::text::detail
