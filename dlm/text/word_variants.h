// The words the standardizer reads as each word of its vocabulary: what a speech recognizer
// should be ready to hear where the training corpus has one word.
//
// Contract
// - wordsReadAs() standardizes each candidate word alone and keeps it when the standardizer
//   maps it (canonical variant, WordNet synonym or hypernym, the meaning reader; never a
//   spelling correction or a bare lemma) onto one word: the result maps that word to the candidates read as it,
//   each list sorted. Only words that have a motion meaning alone are kept as keys ("move",
//   "left"; not the noun classes of implicit goals). Candidates that are known words themselves, or that read as
//   nothing or as several words, are left out. Candidates are typically a pronunciation dictionary's words: what can be
//   said and heard.
// - Deterministic (the standardizer is); cost: one standardize() call per candidate (give a
//   standardizer without spelling correction: it is what makes an unknown word slow, and a
//   corrected spelling is never kept).
// - timesSaid() says how common a variant is, to draw variants as people would say them rather
//   than uniformly (WordNet reads hundreds of rare verbs as "move"): the counts of WordNet's
//   sense-tagged corpus (SemCor), for the word as written (an inflected form counts 0), over its
//   adverb, adjective and verb-of-motion senses only (lexicographer file verb.motion): "grow",
//   "cut" or "school" are common in senses nobody means guiding a robot. 0 when WordNet is absent.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "dlm/text/standardizer.h"

namespace s2t::dlm::text {

/// Canonical word -> the candidates the standardizer reads as it.
std::map<std::string, std::vector<std::string>> wordsReadAs(const Standardizer& standardizer,
                                                            const std::vector<std::string>& candidates);

/// How often people say `word` in a sense a motion word can have (see the contract); 0: never seen.
int timesSaid(const std::string& word);

}  // namespace s2t::dlm::text
