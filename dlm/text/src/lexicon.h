#pragma once
// Private to dlm/text: the standardizer's word lists, the vocabulary it maps into.
//
// Contract: fixed tables, built once on first use, never changed: canonical variants ("go" ->
// "move"), motion verbs and directions (in spelling-correction priority order), other known
// words, filler and phrase rewrites, sequence markers. builtinVocabulary() is their union in a
// fixed order (it must not depend on hashing: the tokenizer and spelling use it). Number words
// and unit words come from dlm/text/spoken_numbers.h. Thread-safe (read-only after first use).

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dlm/text/src/words.h"

namespace s2t::dlm::text::detail {

/// Variants mapped onto canonical words, in vocabulary order; a target may be two words.
const std::vector<std::pair<std::string, std::string>>& canonicalTable();

/// Canonical motion verbs, then directions; vectors because order is spelling priority.
const Words& motionVerbList();
const Words& directionList();

bool isMotionVerb(const std::string& word);
bool isDirection(const std::string& word);
/// A motion verb or a direction.
bool isMotionWord(const std::string& word);
/// Words as said, before mapping (the passes of rewrites.h and corrections.h read them): a
/// direction in its common spellings ("forwards", "anticlockwise"), a side of it, a verb of
/// motion (canonical or a common one: "go", "drive", "rotate").
bool isSaidDirection(const std::string& word);
bool isSideWord(const std::string& word);
bool isSaidVerb(const std::string& word);

/// A multi-word rewrite; an empty `to` deletes the match.
struct Rewrite {
  Words from;
  Words to;
};

/// Filler and politeness ("um", "could you", "hey robot"): deleted.
const std::vector<Rewrite>& fillerRewrites();
/// Idioms with one canonical wording ("do a u turn" -> "turn around", "a tad" -> "a bit").
const std::vector<Rewrite>& phraseRewrites();
/// Markers that end a sequence segment ("and then", "after that", kBoundary), consumed.
const std::vector<Words>& sequenceMarkers();

/// A filler word: known (never spelling-corrected into something else) but not a target.
bool isFiller(const std::string& word);

/// COMMANDS.md's vague counts said as words: "a few" is 3, "a couple [of]" is 2.
struct VagueCount {
  int count = 0;
  std::size_t words = 0;  ///< how many words say it
};

/// The vague count said at `i`, if one is.
std::optional<VagueCount> vagueCountAt(const Words& words, std::size_t i);

/// Every built-in word, canonical words and variants, without duplicates, in fixed order.
const Words& builtinVocabulary();

}  // namespace s2t::dlm::text::detail
