#include "dlm/text/src/vocabulary.h"

#include "dlm/text/spoken_numbers.h"
#include "dlm/text/src/lexicon.h"
#include "dlm/text/wordnet.h"

namespace s2t::dlm::text::detail {

Vocabulary::Vocabulary(const std::vector<std::string>& extra_words) {
  for (const auto& [from, to] : canonicalTable()) canonical_.emplace(from, to);
  for (const auto& w : builtinVocabulary()) known_.insert(w);
  Words others;
  for (const auto& w : extra_words) {
    if (w.empty() || w[0] == '<' || w[0] == '[' || w.size() > WordNet::kMaxWordLength) continue;
    if (known_.insert(w).second) others.push_back(w);
  }
  // Filler and short function words are no targets: "caf" must not become "can".
  Words motion, rest;
  for (const auto& w : builtinVocabulary()) {
    if (w.size() < 3 || w.find('\'') != std::string::npos || isFiller(w)) continue;
    if (isMotionWord(canonicalOf(w))) {
      motion.push_back(w);
    } else if (w.size() >= 4 || readUnit(w).has_value() || numberWord(w) != nullptr) {
      rest.push_back(w);
    }
  }
  spelling_targets_ = motion;
  spelling_targets_.insert(spelling_targets_.end(), rest.begin(), rest.end());
  for (const auto& w : others) {
    if (w.size() >= 3) spelling_targets_.push_back(w);
  }
}

std::string Vocabulary::canonicalOf(const std::string& w) const {
  auto it = canonical_.find(w);
  return it == canonical_.end() ? w : it->second;
}

Mapping Vocabulary::knownWord(const std::string& w, WordChange::Method method, bool changed) const {
  const std::string c = canonicalOf(w);
  return Mapping{splitWords(c), changed || c != w, method};
}

}  // namespace s2t::dlm::text::detail
