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

// The dictionary read once: each target's sounds, and each other word's.
struct SoundTable {
  std::unordered_map<std::string, std::string> target_of_sound;
  std::unordered_map<std::string, std::string> alikes;  // word -> the target it sounds as
  std::unordered_multimap<std::string, std::string> sounds_of_word;
};

SoundTable readSoundTable() {
  SoundTable table;
  std::ifstream file(S2T_PRONUNCIATION_DICTIONARY);
  if (!file) return table;
  const std::unordered_set<std::string> wanted = targets();
  std::vector<std::pair<std::string, std::string>> entries;
  std::string line, word, sound;
  while (std::getline(file, line)) {
    if (!readEntry(line, word, sound)) continue;
    if (wanted.count(word)) table.target_of_sound.emplace(sound, word);
    entries.emplace_back(word, sound);
  }
  // The first target in the dictionary's order wins when several would.
  for (const auto& [w, s] : entries) {
    if (w.find_first_not_of("abcdefghijklmnopqrstuvwxyz") != std::string::npos) continue;
    table.sounds_of_word.emplace(w, s);
    if (wanted.count(w)) continue;
    if (const auto t = table.target_of_sound.find(s); t != table.target_of_sound.end())
      table.alikes.emplace(w, t->second);
  }
  return table;
}

const SoundTable& soundTable() {
  static const SoundTable table = readSoundTable();
  return table;
}

}  // namespace

std::optional<std::string> soundAlikeTarget(const std::string& w) {
  const auto& alikes = soundTable().alikes;
  const auto it = alikes.find(w);
  if (it == alikes.end()) return std::nullopt;
  return it->second;
}

std::optional<std::string> soundAlikeOfPair(const std::string& first, const std::string& second) {
  const SoundTable& table = soundTable();
  const auto [a_begin, a_end] = table.sounds_of_word.equal_range(first);
  const auto [b_begin, b_end] = table.sounds_of_word.equal_range(second);
  for (auto a = a_begin; a != a_end; ++a) {
    for (auto b = b_begin; b != b_end; ++b) {
      if (const auto t = table.target_of_sound.find(a->second + " " + b->second); t != table.target_of_sound.end())
        return t->second;
    }
  }
  return std::nullopt;
}

std::optional<Mapping> soundAlike(const std::string& w, const Vocabulary& vocabulary) {
  const auto target = soundAlikeTarget(w);
  if (!target) return std::nullopt;
  return vocabulary.knownWord(*target, WordChange::Method::kSound, true);
}

}  // namespace s2t::dlm::text::detail
