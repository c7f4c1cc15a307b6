#include "dlm/text/word_variants.h"

#include <algorithm>

#include "dlm/text/wordnet.h"

namespace s2t::dlm::text {

std::map<std::string, std::vector<std::string>> wordsReadAs(const Standardizer& standardizer,
                                                            const std::vector<std::string>& candidates) {
  std::map<std::string, std::vector<std::string>> out;
  for (const std::string& word : candidates) {
    const StandardizedCommand s = standardizer.standardize(word);
    for (const WordChange& c : s.changes) {
      // Spelling corrections, lemmas and words that only sound alike say nothing of meaning
      // ("fives" is not another "five", "write" not another "right").
      if (c.from != word || c.method == WordChange::Method::kSpelling || c.method == WordChange::Method::kLemma ||
          c.method == WordChange::Method::kSound)
        continue;
      if (c.to.empty() || c.to == word || c.to.find(' ') != std::string::npos) continue;
      out[c.to].push_back(word);
    }
  }
  // Only words that mean a motion by themselves ("move", "left"), not the noun classes of
  // implicit goals, which WordNet's hypernyms reach from almost any noun.
  for (auto it = out.begin(); it != out.end();) {
    if (!standardizer.standardize(it->first).ok()) {
      it = out.erase(it);
      continue;
    }
    std::sort(it->second.begin(), it->second.end());
    it->second.erase(std::unique(it->second.begin(), it->second.end()), it->second.end());
    ++it;
  }
  return out;
}

int timesSaid(const std::string& word) {
  constexpr int kVerbOfMotion = 38;  // WordNet's lexnames: verb.motion
  const WordNet& wordnet = WordNet::instance();
  int n = 0;
  for (PartOfSpeech pos : {PartOfSpeech::kVerb, PartOfSpeech::kAdjective, PartOfSpeech::kAdverb}) {
    if (!wordnet.contains(word, pos)) continue;  // an inflected form: the corpus says the base form
    for (const WordSense& sense : wordnet.senses(word, pos))
      if (pos != PartOfSpeech::kVerb || sense.lexicographer_file == kVerbOfMotion) n += sense.tagged;
  }
  return n;
}

}  // namespace s2t::dlm::text
