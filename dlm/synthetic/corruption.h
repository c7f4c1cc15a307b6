// Corruptions of command text for the robustness study of the paper: single word dropout (a
// keyword is omitted), sentence truncation (only a prefix survives) and mixed-speaker input
// (irrelevant words from another speaker are inserted).
//
// Contract
// - Input: raw command text (before standardization); words are split on ASCII whitespace and
//   the result joins them with single spaces. Output: a Corrupted record saying what changed.
// - Determinism: the output depends only on (text, kind, seed, options). Randomness comes from
//   SplitMix64 (dlm/random.h), never from <random>'s distributions, so results are identical on
//   every standard library and platform.
// - Degenerate input is returned unchanged with `changed` false: empty text for every kind, a
//   single word for truncation.
// - Thread-safety: free functions without shared state; safe from any thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/random.h"

namespace s2t::dlm::synthetic {

/// The three corruption scenarios of the paper.
enum class CorruptionKind { kWordDropout, kTruncation, kMixedSpeaker };

/// Human-readable name ("word dropout", "truncation", "mixed speaker").
const char* toString(CorruptionKind kind);

/// Knobs of the corruptions; the defaults follow the paper's descriptions.
struct CorruptionOptions {
  double keep_min_fraction = 0.3;    ///< truncation keeps between these fractions of the words,
  double keep_max_fraction = 0.8;    ///< always at least one word and at least one word less
  std::size_t insert_min_words = 1;  ///< mixed speaker inserts this many words ...
  std::size_t insert_max_words = 3;  ///< ... up to this many
  /// Probability that an inserted word is a motion word ("right" said in the background, the
  /// paper's hardest example) rather than an irrelevant one.
  double motion_word_probability = 0.0;
  std::vector<std::string> irrelevant_words;  ///< empty: defaultIrrelevantWords()
  std::vector<std::string> motion_words;      ///< empty: defaultMotionWords()
};

/// What a corruption did.
struct Corrupted {
  std::string text;  ///< the corrupted command
  CorruptionKind kind = CorruptionKind::kWordDropout;
  std::vector<std::string> removed;   ///< words dropped (dropout, truncation), in order
  std::vector<std::string> inserted;  ///< words inserted (mixed speaker), in order
  bool changed = false;               ///< false when the input was left as is
};

/// Drops one keyword chosen at random (function words and filler are kept when there is a
/// keyword; with none, any word may go).
Corrupted dropWord(const std::string& text, std::uint64_t seed, const CorruptionOptions& options = {});
/// Keeps only a random prefix of the words.
Corrupted truncateSentence(const std::string& text, std::uint64_t seed, const CorruptionOptions& options = {});
/// Inserts words of another speaker at random positions.
Corrupted mixSpeaker(const std::string& text, std::uint64_t seed, const CorruptionOptions& options = {});
/// Dispatches on `kind`.
Corrupted corrupt(const std::string& text, CorruptionKind kind, std::uint64_t seed,
                  const CorruptionOptions& options = {});

/// Background words with no motion meaning ("coffee", "meeting", ...).
const std::vector<std::string>& defaultIrrelevantWords();
/// Background words with a motion meaning ("right", "stop", ...).
const std::vector<std::string>& defaultMotionWords();

}  // namespace s2t::dlm::synthetic
