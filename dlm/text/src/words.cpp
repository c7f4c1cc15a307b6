#include "dlm/text/src/words.h"

namespace s2t::dlm::text::detail {

bool matchesAt(const Words& words, std::size_t i, const Words& pattern) {
  if (i + pattern.size() > words.size()) return false;
  for (std::size_t k = 0; k < pattern.size(); ++k) {
    if (words[i + k] != pattern[k]) return false;
  }
  return true;
}

bool isOneOf(const std::string& word, std::initializer_list<const char*> words) {
  for (const char* w : words)
    if (word == w) return true;
  return false;
}

std::string join(const Words& words) {
  std::string s;
  for (const auto& x : words) s += (s.empty() ? "" : " ") + x;
  return s;
}

Words splitWords(const std::string& phrase) {
  Words out;
  std::size_t start = 0;
  while (start <= phrase.size()) {
    std::size_t sp = phrase.find(' ', start);
    if (sp == std::string::npos) sp = phrase.size();
    if (sp > start) out.push_back(phrase.substr(start, sp - start));
    start = sp + 1;
  }
  return out;
}

}  // namespace s2t::dlm::text::detail
