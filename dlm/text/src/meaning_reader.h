#pragma once
// Private to dlm/text: reading a word nobody taught the standardizer by what WordNet says it
// means, rather than by how it is spelled or by a list of words seen failing.
//
// Contract: readMeaning() answers a vocabulary word only when the evidence says the unknown
// word means one of a few target meanings of the standardizer (moving, turning, stopping; the
// directions forward, back, left, right, clockwise, counterclockwise; the small degree of
// "slightly" and "little"). A target is a WordNet sense (an anchor synset, e.g. "travel" sense 1
// for "move"), never a word: words are shared by unrelated senses, synsets are not.
// - Candidates: the first kMaxSenses senses of the word as a verb, an adverb and an adjective
//   (the frequent senses; rare ones mislead). Nouns are never read: a noun is not a motion.
// - Evidence, per candidate sense and target, summed within that sense: the sense is the
//   anchor (kSynonymScore); the anchor is its hypernym (kHypernymScore at depth 1, 1 at
//   depth 2); WordNet lists the anchor as similar, see-also or the adjective it derives from
//   (kRelatedScore); the head of its definition ("walk leisurely" -> walk, "to a small degree"
//   -> small) is, in its first sense, the anchor, its hyponym or similar to it (kGlossScore).
// - Decision: the best target over all candidates, only when its score is at least kThreshold
//   (one piece of evidence is not enough unless the word is in the anchor synset itself) and
//   above every other target's: an unclear word stays unknown, never a wrong motion.
// - Pure function of the word and WordNet: deterministic and thread-safe (WordNet is).

#include <optional>
#include <string>

#include "dlm/text/src/vocabulary.h"

namespace s2t::dlm::text::detail {

struct MeaningReading {
  std::string target;  ///< the vocabulary word read ("move", "slightly")
  int score = 0;       ///< its evidence (see the contract)
  int runner_up = 0;   ///< the best score of any other target
};

constexpr std::size_t kMaxSenses = 2;
constexpr int kSynonymScore = 3, kHypernymScore = 2, kRelatedScore = 2, kGlossScore = 2, kThreshold = 3;

/// The reading with its evidence, whether or not it passes the threshold (for reports and
/// tests); nullopt when no target has any evidence.
std::optional<MeaningReading> weighMeaning(const std::string& w);

/// The mapping of an unknown word by meaning (WordChange::Method::kMeaning), or nullopt.
std::optional<Mapping> readMeaning(const std::string& w, const Vocabulary& vocabulary);

}  // namespace s2t::dlm::text::detail
