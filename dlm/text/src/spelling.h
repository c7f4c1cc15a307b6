#pragma once
// Private to dlm/text: spelling correction against the vocabulary ("forwrd" -> "forward").
//
// Contract: correctSpelling() maps an unknown word to the first spelling target (in priority
// order) within the word's edit limit: none below 3 letters, 1 below 6, else 2; transpositions
// cost 1 ("rigth" -> "right"). With WordNet on, a common English word (tagged in WordNet's
// corpus) is never corrected, and a rare one ("tern", "smidge") only one edit away. Pure apart
// from WordNet's own thread-safe look-ups: thread-safe.

#include <cstddef>
#include <optional>
#include <string>

#include "dlm/text/src/vocabulary.h"

namespace s2t::dlm::text::detail {

/// Optimal string alignment distance, or limit + 1 as soon as it must exceed `limit`.
std::size_t editDistance(const std::string& a, const std::string& b, std::size_t limit);

/// The correction of `w` (method kSpelling), or nothing.
std::optional<Mapping> correctSpelling(const std::string& w, const Vocabulary& vocabulary, bool use_wordnet);

}  // namespace s2t::dlm::text::detail
