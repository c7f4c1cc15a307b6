#pragma once
// Private to dlm/text: words said as a vocabulary word sounds ("write" for right, "feat" for
// feet, "strait" for straight), as a speech recogniser writes what it heard. The reading is by
// pronunciation, from Debian's CMU pronouncing dictionary (pocketsphinx-en-us), not a list of
// the misspellings seen: a word is read as a direction, a unit or a motion verb when one of its
// pronunciations is one of that word's.
//
// Contract: soundAlike() answers the mapping (method kSound) of a word the vocabulary does not
// know whose pronunciation is a target's; targets are the directions, the motion verbs and the
// units' spellings of two letters or more ("m" and "em" would collide). Numbers are no targets:
// "to", "too" and "for" sound as two and four and are ordinary words of a command. The
// dictionary is read once per process (S2T_PRONUNCIATION_DICTIONARY, set by the build); when it
// cannot be read, nothing sounds alike. Thread-safe (read-only after the first call).

#include <optional>
#include <string>

#include "dlm/text/src/vocabulary.h"

namespace s2t::dlm::text::detail {

std::optional<Mapping> soundAlike(const std::string& w, const Vocabulary& vocabulary);

/// The target `w` sounds as, known or not ("write" -> "right"), for the readings that run
/// before words are mapped (corrections.h); nothing when none.
std::optional<std::string> soundAlikeTarget(const std::string& w);

/// The target two words sound as when said together ("for word" -> "forward", "back words" ->
/// "backwards"), as a recogniser splits one word it heard; nothing when none.
std::optional<std::string> soundAlikeOfPair(const std::string& first, const std::string& second);

}  // namespace s2t::dlm::text::detail
