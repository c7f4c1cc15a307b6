#pragma once
// Private to dlm/text: mapping an unknown word into the vocabulary through WordNet.
//
// Contract: mapByWordNet() tries, first match wins: a lemma that is a vocabulary word
// ("turning" -> "turn"); for a word WordNet's tagged corpus sees more often as a noun or
// adjective than as a verb, an adjective or noun synonym that is a spatial direction ("rear" ->
// "back"); a verb synonym or hypernym that is a motion verb or "verb direction"
// ("rotate" -> "turn", "retreat" -> "move back"; "turn" only in its rotation sense); an adverb
// synonym that is a motion adverb or "slightly" ("onward" -> "forward"). mapPairByWordNet()
// maps a two-word WordNet verb ("stay put" -> "stay"). mapByNounClass() maps a concrete noun to
// its class by its common senses only ("crate" -> "object", "friend" -> "person", "smidge" ->
// "bit", "table" -> "object"; "direction", "distance", "hand" stay unknown, and so does a word
// WordNet's tagged corpus sees more as an adjective or adverb: "closer"). Each answers
// nothing when WordNet is unavailable or has no such relation. Thread-safe (WordNet is).

#include <optional>
#include <string>

#include "dlm/text/src/vocabulary.h"

namespace s2t::dlm::text::detail {

std::optional<Mapping> mapByWordNet(const std::string& w, const Vocabulary& vocabulary);

/// `pair` is "first second", a candidate multi-word verb.
std::optional<Mapping> mapPairByWordNet(const std::string& pair, const Vocabulary& vocabulary);

std::optional<Mapping> mapByNounClass(const std::string& w);

}  // namespace s2t::dlm::text::detail
