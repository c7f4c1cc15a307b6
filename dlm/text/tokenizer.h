// Tokenizer: standardized command -> fixed-length token ids plus a numeric channel.
//
// Contract
// - The vocabulary is built from a training corpus of *standardized* texts (words separated by
//   spaces, numbers written as Standardizer::kNumberToken). Ids 0..5 are the special tokens
//   [PAD] [UNK] [CLS] [SEP] [MASK] [NUM], in that order; words follow by decreasing corpus count
//   (ties alphabetical), so the same corpus always gives the same ids.
// - encode() writes [CLS] segment [SEP] segment [SEP] ..., padded with [PAD] (or cut, with
//   `truncated` set) to max_length. Every number becomes [NUM] and its value goes into the
//   parallel numeric channel, so a distance never seen in training still reaches the model:
//     distance: metres / distance_scale, angle: radians / angle_scale, count: value / count_scale;
//   the channel is 0 at every other position. Unknown words become [UNK].
// - Files: save() writes a small JSON document {"format": "s2t-dlm-vocabulary", "version": 1,
//   ...}; load() refuses another format, another version, or a corrupt file by throwing
//   TokenizerError (a core::Error) naming the file and the problem.
// - Thread-safety: a Tokenizer is immutable after construction; const members may be called
//   from any number of threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/error.h"
#include "dlm/text/standardizer.h"

namespace s2t::dlm::text {

/// Settings fixed at build time and stored with the vocabulary.
struct TokenizerOptions {
  std::size_t max_length = 32;                  ///< tokens per encoding, [CLS] and [SEP]s included
  std::size_t min_count = 1;                    ///< corpus words seen fewer times become [UNK]
  std::size_t max_words = 0;                    ///< cap on non-special tokens (0 = no cap)
  double distance_scale = 10.0;                 ///< metres giving numeric value 1
  double angle_scale = 3.14159265358979323846;  ///< radians giving numeric value 1
  double count_scale = 10.0;                    ///< bare numbers giving numeric value 1
};

/// One encoded command; all vectors have max_length entries.
struct Encoding {
  std::vector<std::int64_t> ids;        ///< token ids
  std::vector<float> numeric;           ///< normalised slot value at [NUM], 0 elsewhere
  std::vector<std::uint8_t> attention;  ///< 1 for real tokens, 0 for [PAD]
  std::size_t length = 0;               ///< number of real tokens
  bool truncated = false;               ///< the command did not fit in max_length
};

/// A vocabulary file (or text) that cannot be used: `source` names it.
class TokenizerError : public core::Error {
 public:
  using core::Error::Error;
};

/// Word vocabulary and encoder (see the contract above).
class Tokenizer {
 public:
  static constexpr std::int64_t kPad = 0, kUnk = 1, kCls = 2, kSep = 3, kMask = 4, kNum = 5;
  /// Names of the special tokens, indexed by id.
  static const std::vector<std::string>& specialTokens();
  /// Version written by save() and the only one load() accepts.
  static constexpr int kFormatVersion = 1;

  /// Builds the vocabulary from standardized texts (" then " between segments is fine).
  static Tokenizer build(const std::vector<std::string>& corpus, const TokenizerOptions& options = {});
  /// Same, from standardizer results (their segments are used).
  static Tokenizer build(const std::vector<StandardizedCommand>& corpus, const TokenizerOptions& options = {});

  /// Encodes a standardizer result: segments separated by [SEP], numbers from its slots.
  Encoding encode(const StandardizedCommand& command) const;
  /// Encodes canonical text; `slots` supplies the value of each kNumberToken in order
  /// (missing slots give 0). The word "then" separates segments like [SEP].
  Encoding encode(const std::string& canonical_text, const std::vector<NumericSlot>& slots = {}) const;
  /// The tokens of ids, without [PAD] (for inspection and tests).
  std::vector<std::string> decode(const std::vector<std::int64_t>& ids) const;
  /// The normalised value the numeric channel carries for a slot.
  float normalise(const NumericSlot& slot) const;

  /// Id of a token, kUnk when absent.
  std::int64_t id(const std::string& token) const;
  /// Token of an id; throws std::out_of_range for an id outside the vocabulary.
  const std::string& token(std::int64_t id) const;
  /// Number of tokens, special tokens included.
  std::size_t size() const { return tokens_.size(); }
  /// The non-special words, in id order: pass them to StandardizerOptions::extra_vocabulary.
  std::vector<std::string> words() const;
  const TokenizerOptions& options() const { return options_; }

  /// The vocabulary file as a JSON string / written to `path` (throws on an I/O error).
  std::string serialize() const;
  void save(const std::string& path) const;
  /// Parses what serialize() wrote; throws TokenizerError on any problem.
  static Tokenizer deserialize(const std::string& json, const std::string& origin = "<string>");
  static Tokenizer load(const std::string& path);

 private:
  Tokenizer(std::vector<std::string> tokens, TokenizerOptions options);
  void appendWords(const std::string& text, std::vector<std::int64_t>& ids, std::vector<float>& numeric,
                   const std::vector<NumericSlot>& slots, std::size_t& next_slot) const;
  Encoding finish(std::vector<std::int64_t> ids, std::vector<float> numeric) const;

  std::vector<std::string> tokens_;
  std::unordered_map<std::string, std::int64_t> ids_;
  TokenizerOptions options_;
};

}  // namespace s2t::dlm::text
