#pragma once
// Private to dlm/text: the words a Standardizer knows, and what a known word maps to.
//
// Contract: built once from the built-in lexicon plus StandardizerOptions::extra_vocabulary
// (special tokens such as "[PAD]" or "<num>" and over-long words skipped). Answers whether a
// word is known, its canonical form ("go" -> "move", "reverse" -> "move back"), and the ordered
// spelling-correction targets. Immutable after construction: thread-safe.

#include <string>
#include <unordered_map>
#include <unordered_set>

#include "dlm/text/src/words.h"
#include "dlm/text/standardizer.h"

namespace s2t::dlm::text::detail {

/// What one input word (or pair) maps to; an empty `to` means unknown.
struct Mapping {
  Words to;
  bool changed = false;
  WordChange::Method method = WordChange::Method::kCanonical;
};

class Vocabulary {
 public:
  explicit Vocabulary(const std::vector<std::string>& extra_words);

  /// A listed word (built-in or extra), before any mapping.
  bool listed(const std::string& w) const { return known_.count(w) > 0; }
  /// Listed, or a variant with a canonical form.
  bool isKnown(const std::string& w) const { return listed(w) || canonical_.count(w) > 0; }
  /// The canonical form of `w` (itself when it has none); may be two words.
  std::string canonicalOf(const std::string& w) const;
  /// The mapping of a word known to be in the vocabulary: its canonical form, split.
  Mapping knownWord(const std::string& w, WordChange::Method method, bool changed) const;
  /// Spelling targets: motion words first (they win ties), then units, numbers and content
  /// words, then the extra words.
  const Words& spellingTargets() const { return spelling_targets_; }

 private:
  std::unordered_map<std::string, std::string> canonical_;
  std::unordered_set<std::string> known_;
  Words spelling_targets_;
};

}  // namespace s2t::dlm::text::detail
