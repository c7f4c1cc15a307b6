#pragma once
// Behaviour cloning of the DLM: DDPM training of the diffusion policy on
// (utterance, demonstration) pairs, with the recipe that works on a small CPU
// (DESIGN.md): AdamW, linear warm-up then cosine decay, an exponential moving
// average (EMA) of the weights, OpenBLAS at one thread.
//
// Deterministic from TrainingConfig::seed: the same config and dataset give
// the same weights (at the same thread count and batch threads, setBatchThreads). Checkpoints hold the weights,
// the EMA, the optimiser, the step and every random state, so a resumed run
// continues exactly where it stopped. The shipped model is the EMA.
// Not thread-safe; one Trainer per process.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "core/error.h"
#include "dlm/model/directive_model.h"
#include "dlm/synthetic/dataset.h"

namespace s2t::dlm::training {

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

/// Progress of a run, reported after every step.
struct TrainingProgress {
  int step = 0;
  int total = 0;
  double loss = 0;  ///< running mean of the last steps
  double learning_rate = 0;
  double steps_per_second = 0;
  double elapsed_s = 0;
  bool pretraining = false;  ///< a masked-LM step (loss: cross-entropy) rather than a diffusion step
};

/// A training config or checkpoint that cannot be used: `source` is the file.
class TrainingError : public core::Error {
 public:
  using core::Error::Error;
};

class Trainer {
 public:
  /// Prepares the data (standardization, tokenizer, tensors) and the network.
  /// `log` receives one line per stage.
  Trainer(TrainingConfig config, const synthetic::Dataset& train,
          const std::function<void(const std::string&)>& log = {});
  ~Trainer();

  /// Splits each diffusion batch over `threads` threads (1 by default), each with its own copy
  /// of the network, the gradients summed in a fixed order (masked-LM steps stay on one). About
  /// `threads` times faster where the cores are free. The weights then differ from a one-thread
  /// run by float rounding only, and are the same on every run with the same count: the shipped
  /// model is reproduced with 1. Throws std::invalid_argument outside [1, batch].
  void setBatchThreads(int threads);

  /// Continues from `checkpoint` when the file exists (same config required),
  /// then trains to mlm_steps + steps (or the time limit), writing the checkpoint
  /// every checkpoint_every steps and at the end. Returns the final step.
  int run(const std::string& checkpoint, const std::function<void(const TrainingProgress&)>& progress = {});

  /// The model with the EMA weights, ready to save or sample.
  std::shared_ptr<model::DirectiveModel> emaModel() const;
  /// Mean training loss over the first `n` steps of this run (for tests).
  double meanLossOfFirst(int n) const;
  double meanLossOfLast(int n) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace s2t::dlm::training
