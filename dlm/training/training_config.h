#pragma once
// What a training run depends on (TrainingConfig), read from and written to the JSON config file
// that dlm-train takes and every checkpoint keeps; and the error a config or checkpoint that
// cannot be used raises. Plain data: copies are independent, nothing here is shared.

#include <cstdint>
#include <string>

#include "core/error.h"
#include "dlm/model/network.h"

namespace s2t::dlm::training {

/// A training config or checkpoint that cannot be used: `source` is the file.
class TrainingError : public core::Error {
 public:
  using core::Error::Error;
};

/// Everything a training run depends on; read from a JSON config file.
struct TrainingConfig {
  std::uint64_t seed = 1;          ///< weights, batches and noise
  std::uint64_t dataset_seed = 1;  ///< DatasetConfig::training(dataset_seed)
  int steps = 20000;
  int batch = 128;
  double learning_rate = 1e-3;  ///< peak, after warm-up
  int warmup = 500;
  double weight_decay = 1.25e-6;  ///< the paper's
  double ema = 0.999;
  int checkpoint_every = 1000;  ///< steps
  double max_minutes = 0;       ///< stop (with a checkpoint) after this wall time; 0 = no limit
  bool standardize = true;      ///< false: the "without standardization" ablation
  bool augmentation = true;     ///< false: train on the leaders' own words only
  model::NetworkShape shape;    ///< vocabulary and max_tokens come from the tokenizer
  std::size_t max_tokens = 32;
  double position_scale = 6.0;
  /// Masked-language-model pretraining of the encoder on the training commands before the
  /// diffusion steps (BERT's recipe: mask_fraction of the words to [MASK], predict them);
  /// 0 = none. Written to the config JSON only when used.
  int mlm_steps = 0;
  double mlm_mask_fraction = 0.15;
  /// The part-by-part, magnitude-relative representation (model::ModelConfig::part_by_part).
  /// Written to the config JSON only when used, like the rest below.
  bool part_by_part = false;
  double magnitude_floor = 2.0;  ///< m
  bool bare_metres = false;      ///< model::ModelConfig::bare_metres (part_by_part only)
  bool v_prediction = false;     ///< model::ModelConfig::v_prediction: the network learns v, not the noise
  /// Robustness to what the standardizer could not read: per word token, the probability it
  /// becomes [UNK]; per command, the probability an [UNK] is inserted at a random place.
  double unknown_replace = 0.0;
  double unknown_insert = 0.0;
  /// Robustness to a word lost (a speech front end's deletion, a terse speaker): per command,
  /// the probability that one of its word tokens, chosen uniformly, is removed. The target
  /// stays the whole command's, so the network learns what the rest of the words imply.
  double word_dropout = 0.0;

  /// Parses the config JSON; unknown keys and wrong types are refused
  /// (std::runtime_error naming `source` and the key).
  static TrainingConfig fromJson(const std::string& text, const std::string& source);
  static TrainingConfig load(const std::string& path);
  std::string toJson() const;
};

}  // namespace s2t::dlm::training
