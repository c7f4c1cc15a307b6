#include "dlm/synthetic/corruption.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <unordered_set>

namespace s2t::dlm::synthetic {
namespace {

std::vector<std::string> splitWords(const std::string& text) {
  std::vector<std::string> words;
  std::string w;
  for (char c : text) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
      if (!w.empty()) words.push_back(std::move(w));
      w.clear();
    } else {
      w.push_back(c);
    }
  }
  if (!w.empty()) words.push_back(std::move(w));
  return words;
}

std::string joinWords(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : " ") + w;
  return s;
}

// Words whose loss the paper would not call "a keyword dropped".
bool isFunctionWord(const std::string& raw) {
  static const std::unordered_set<std::string> words = {
      "a",  "an",    "the",   "to",  "of", "on",   "in",     "at",  "is", "am",   "are",   "and",
      "i",  "you",   "your",  "me",  "my", "it",   "please", "um",  "uh", "hey",  "robot", "okay",
      "ok", "could", "would", "can", "so", "just", "now",    "for", "by", "with", "then"};
  std::string w;
  for (char c : raw) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '\'') {
      w.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    }
  }
  return words.count(w) > 0;
}

// Each kind draws from its own stream so that one seed gives unrelated choices per kind.
core::SplitMix64 streamFor(std::uint64_t seed, CorruptionKind kind) {
  return core::SplitMix64(seed ^ (0xD1B54A32D192ED03ULL * (static_cast<std::uint64_t>(kind) + 1)));
}

Corrupted unchanged(CorruptionKind kind, const std::vector<std::string>& words) {
  Corrupted c;
  c.text = joinWords(words);
  c.kind = kind;
  return c;
}

}  // namespace

const char* toString(CorruptionKind kind) {
  switch (kind) {
    case CorruptionKind::kWordDropout:
      return "word dropout";
    case CorruptionKind::kTruncation:
      return "truncation";
    case CorruptionKind::kMixedSpeaker:
      return "mixed speaker";
    case CorruptionKind::kPaperDropout:
      return "paper single word dropout";
    case CorruptionKind::kPaperTruncation:
      return "paper truncation";
    case CorruptionKind::kPaperMixedSpeaker:
      return "paper mixed speaker";
  }
  return "unknown";
}

const std::vector<CorruptionKind>& allCorruptionKinds() {
  static const std::vector<CorruptionKind> kinds = {
      CorruptionKind::kWordDropout,  CorruptionKind::kTruncation,      CorruptionKind::kMixedSpeaker,
      CorruptionKind::kPaperDropout, CorruptionKind::kPaperTruncation, CorruptionKind::kPaperMixedSpeaker};
  return kinds;
}

const std::vector<std::string>& defaultIrrelevantWords() {
  static const std::vector<std::string> w = {"coffee",  "meeting", "lunch",  "tomorrow", "really", "yesterday",
                                             "email",   "phone",   "blue",   "dinner",   "maybe",  "printer",
                                             "weekend", "kitchen", "laptop", "what",     "sorry",  "music",
                                             "coming",  "later",   "train",  "window",   "paper",  "nice"};
  return w;
}

const std::vector<std::string>& defaultMotionWords() {
  static const std::vector<std::string> w = {"right", "left", "stop", "back", "forward", "turn", "two", "three", "go"};
  return w;
}

Corrupted dropWord(const std::string& text, std::uint64_t seed, const CorruptionOptions&) {
  auto words = splitWords(text);
  if (words.empty()) return unchanged(CorruptionKind::kWordDropout, words);
  std::vector<std::size_t> keywords;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (!isFunctionWord(words[i])) keywords.push_back(i);
  }
  if (keywords.empty()) {
    for (std::size_t i = 0; i < words.size(); ++i) keywords.push_back(i);
  }
  core::SplitMix64 rng = streamFor(seed, CorruptionKind::kWordDropout);
  const std::size_t victim = keywords[rng.below(keywords.size())];
  Corrupted c;
  c.kind = CorruptionKind::kWordDropout;
  c.removed.push_back(words[victim]);
  words.erase(words.begin() + static_cast<std::ptrdiff_t>(victim));
  c.text = joinWords(words);
  c.changed = true;
  return c;
}

Corrupted truncateSentence(const std::string& text, std::uint64_t seed, const CorruptionOptions& options) {
  auto words = splitWords(text);
  if (words.size() < 2) return unchanged(CorruptionKind::kTruncation, words);
  core::SplitMix64 rng = streamFor(seed, CorruptionKind::kTruncation);
  const double lo = std::clamp(std::min(options.keep_min_fraction, options.keep_max_fraction), 0.0, 1.0);
  const double hi = std::clamp(std::max(options.keep_min_fraction, options.keep_max_fraction), 0.0, 1.0);
  const double fraction = lo + (hi - lo) * rng.uniform();
  const auto n = words.size();
  const std::size_t keep =
      std::clamp<std::size_t>(static_cast<std::size_t>(std::lround(fraction * static_cast<double>(n))), 1, n - 1);
  Corrupted c;
  c.kind = CorruptionKind::kTruncation;
  c.removed.assign(words.begin() + static_cast<std::ptrdiff_t>(keep), words.end());
  words.resize(keep);
  c.text = joinWords(words);
  c.changed = true;
  return c;
}

Corrupted mixSpeaker(const std::string& text, std::uint64_t seed, const CorruptionOptions& options) {
  auto words = splitWords(text);
  if (words.empty()) return unchanged(CorruptionKind::kMixedSpeaker, words);
  const auto& irrelevant = options.irrelevant_words.empty() ? defaultIrrelevantWords() : options.irrelevant_words;
  const auto& motion = options.motion_words.empty() ? defaultMotionWords() : options.motion_words;
  core::SplitMix64 rng = streamFor(seed, CorruptionKind::kMixedSpeaker);
  const std::size_t lo = std::min(options.insert_min_words, options.insert_max_words);
  const std::size_t hi = std::max(options.insert_min_words, options.insert_max_words);
  const std::size_t count = std::max<std::size_t>(1, lo + rng.below(hi - lo + 1));
  Corrupted c;
  c.kind = CorruptionKind::kMixedSpeaker;
  for (std::size_t k = 0; k < count; ++k) {
    const bool motion_word = rng.uniform() < options.motion_word_probability;
    const auto& pool = motion_word ? motion : irrelevant;
    const std::string& w = pool[rng.below(pool.size())];
    const std::size_t at = rng.below(words.size() + 1);
    words.insert(words.begin() + static_cast<std::ptrdiff_t>(at), w);
    c.inserted.push_back(w);
  }
  c.text = joinWords(words);
  c.changed = true;
  return c;
}

Corrupted dropAnyWord(const std::string& text, std::uint64_t seed, const CorruptionOptions&) {
  auto words = splitWords(text);
  if (words.empty()) return unchanged(CorruptionKind::kPaperDropout, words);
  core::SplitMix64 rng = streamFor(seed, CorruptionKind::kPaperDropout);
  const std::size_t victim = rng.below(words.size());
  Corrupted c;
  c.kind = CorruptionKind::kPaperDropout;
  c.removed.push_back(words[victim]);
  words.erase(words.begin() + static_cast<std::ptrdiff_t>(victim));
  c.text = joinWords(words);
  c.changed = true;
  return c;
}

Corrupted truncatePaper(const std::string& text, std::uint64_t seed, const CorruptionOptions&) {
  auto words = splitWords(text);
  if (words.size() < 2) return unchanged(CorruptionKind::kPaperTruncation, words);
  core::SplitMix64 rng = streamFor(seed, CorruptionKind::kPaperTruncation);
  const std::size_t keep = 1 + rng.below(words.size() - 1);
  Corrupted c;
  c.kind = CorruptionKind::kPaperTruncation;
  c.removed.assign(words.begin() + static_cast<std::ptrdiff_t>(keep), words.end());
  words.resize(keep);
  c.text = joinWords(words);
  c.changed = true;
  return c;
}

Corrupted mixOtherSpeaker(const std::string& text, std::uint64_t seed, const CorruptionOptions& options) {
  auto words = splitWords(text);
  if (words.empty()) return unchanged(CorruptionKind::kPaperMixedSpeaker, words);
  // Compared as word lists so that "turn  left" is not "another speaker" of "turn left".
  std::vector<std::vector<std::string>> others;
  for (const auto& o : options.other_commands) {
    auto w = splitWords(o);
    if (!w.empty() && w != words) others.push_back(std::move(w));
  }
  if (others.empty())
    throw std::invalid_argument("mixOtherSpeaker: no other command to take words from (other_commands)");
  core::SplitMix64 rng = streamFor(seed, CorruptionKind::kPaperMixedSpeaker);
  const auto& other = others[rng.below(others.size())];
  const std::size_t lo = std::max<std::size_t>(1, std::min(options.insert_min_words, options.insert_max_words));
  const std::size_t hi = std::max(lo, std::max(options.insert_min_words, options.insert_max_words));
  const std::size_t count = std::min(other.size(), lo + rng.below(hi - lo + 1));
  const std::size_t from = rng.below(other.size() - count + 1);
  const std::size_t at = rng.below(words.size() + 1);
  Corrupted c;
  c.kind = CorruptionKind::kPaperMixedSpeaker;
  c.inserted.assign(other.begin() + static_cast<std::ptrdiff_t>(from),
                    other.begin() + static_cast<std::ptrdiff_t>(from + count));
  words.insert(words.begin() + static_cast<std::ptrdiff_t>(at), c.inserted.begin(), c.inserted.end());
  c.text = joinWords(words);
  c.changed = true;
  return c;
}

Corrupted corrupt(const std::string& text, CorruptionKind kind, std::uint64_t seed, const CorruptionOptions& options) {
  switch (kind) {
    case CorruptionKind::kWordDropout:
      return dropWord(text, seed, options);
    case CorruptionKind::kTruncation:
      return truncateSentence(text, seed, options);
    case CorruptionKind::kMixedSpeaker:
      return mixSpeaker(text, seed, options);
    case CorruptionKind::kPaperDropout:
      return dropAnyWord(text, seed, options);
    case CorruptionKind::kPaperTruncation:
      return truncatePaper(text, seed, options);
    case CorruptionKind::kPaperMixedSpeaker:
      return mixOtherSpeaker(text, seed, options);
  }
  return unchanged(kind, splitWords(text));
}

}  // namespace s2t::dlm::synthetic
