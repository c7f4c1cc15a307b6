#pragma once
// Private to dlm/text: the word sequence every standardizer step reads and writes.
//
// Contract: Words is lower-case ASCII words in input order, kBoundary standing for a sentence
// end. matchesAt() compares a pattern at a
// position, join() / splitWords() convert to and from single-space text. Pure, thread-safe.

#include <cstddef>
#include <initializer_list>
#include <string>
#include <vector>

namespace s2t::dlm::text::detail {

using Words = std::vector<std::string>;

/// A sentence end ('.', '!', '?', ';') inside the pipeline: it ends a sequence segment.
constexpr const char* kBoundary = "<b>";

/// True when `pattern` occurs in `words` starting at `i` (an empty pattern always does).
bool matchesAt(const Words& words, std::size_t i, const Words& pattern);

/// True when `word` is one of `words`: the small closed lists the reading rules test against.
bool isOneOf(const std::string& word, std::initializer_list<const char*> words);

/// The words joined by single spaces.
std::string join(const Words& words);

/// A phrase split on spaces, empty parts dropped ("move back" -> "move", "back").
Words splitWords(const std::string& phrase);

}  // namespace s2t::dlm::text::detail
