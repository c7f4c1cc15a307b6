// Corruptions of command text for the robustness study of the paper (Sec. "Robustness to Noisy
// and Incomplete Commands"), in two families:
// - ours (kWordDropout, kTruncation, kMixedSpeaker): a keyword is omitted; a 30-80 % prefix
//   survives; 1-3 background words ("coffee", ...) are inserted.
// - the paper's wordings, read literally (kPaper*): the table's "Single word dropout" drops any
//   one word; "only partial commands are received" keeps a prefix of uniformly random length
//   (the paper gives no fraction; its one example, "Move forward five" for "Move forward five
//   meters", loses the last word); "mixed-speaker input" inserts a contiguous run of 1-3 words
//   of another command (another speaker, as in its example of "right" said in the background).
// Appending the paper's kinds left ours byte for byte as they were for every seed.
//
// Contract
// - Input: raw command text (before standardization); words are split on ASCII whitespace and
//   the result joins them with single spaces. Output: a Corrupted record saying what changed.
// - Determinism: the output depends only on (text, kind, seed, options). Randomness comes from
//   SplitMix64 (core/random.h), never from <random>'s distributions, so results are identical on
//   every standard library and platform.
// - Degenerate input is returned unchanged with `changed` false: empty text for every kind, a
//   single word for truncation. A dropout of the only word leaves "" with `changed` true.
// - kPaperMixedSpeaker needs CorruptionOptions::other_commands; with none that differs from the
//   text (after splitting into words) it throws std::invalid_argument, since a silently
//   uncorrupted robustness run would report a wrong number.
// - Thread-safety: free functions without shared state; safe from any thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/random.h"

namespace s2t::dlm::synthetic {

/// The paper's three corruption scenarios, in our reading and in the paper's literal one. New
/// kinds go at the end: the value seeds each kind's random stream.
enum class CorruptionKind {
  kWordDropout,
  kTruncation,
  kMixedSpeaker,
  kPaperDropout,
  kPaperTruncation,
  kPaperMixedSpeaker
};

/// Every kind, in declaration order.
const std::vector<CorruptionKind>& allCorruptionKinds();

/// Human-readable name ("word dropout", "truncation", "mixed speaker", "paper single word
/// dropout", "paper truncation", "paper mixed speaker").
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
  /// The other speakers' commands kPaperMixedSpeaker takes its words from (e.g. the rest of the
  /// test set); one is picked per call, never one equal to the text itself. The run inserted
  /// is insert_min_words..insert_max_words long, at most the other command's length.
  std::vector<std::string> other_commands;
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
/// The paper's "Single word dropout": any one word, chosen uniformly, function words included.
Corrupted dropAnyWord(const std::string& text, std::uint64_t seed, const CorruptionOptions& options = {});
/// The paper's "only partial commands are received": a prefix of k words, k uniform in
/// [1, n - 1] (so at least the last word is lost, as in the paper's example).
Corrupted truncatePaper(const std::string& text, std::uint64_t seed, const CorruptionOptions& options = {});
/// The paper's mixed-speaker input: a contiguous run of another command's words inserted at one
/// random position, as overlapping speech is heard.
Corrupted mixOtherSpeaker(const std::string& text, std::uint64_t seed, const CorruptionOptions& options);
/// Dispatches on `kind`.
Corrupted corrupt(const std::string& text, CorruptionKind kind, std::uint64_t seed,
                  const CorruptionOptions& options = {});

/// Background words with no motion meaning ("coffee", "meeting", ...).
const std::vector<std::string>& defaultIrrelevantWords();
/// Background words with a motion meaning ("right", "stop", ...).
const std::vector<std::string>& defaultMotionWords();

}  // namespace s2t::dlm::synthetic
