#pragma once
// Training the learned baselines on the DLM's training set, with the DLM trainer's recipe.
//
// Contract
// - Data: the trainer's rows (src/training_examples.h, part by part, magnitude floor 2 m):
//   every utterance of the training set (paraphrases included) standardized, cut into parts,
//   each part on its demonstration; the tokenizer is built from those rows as the trainer
//   builds the DLM's. Targets are the demonstrations in part units (x / scale, y / scale,
//   theta), learned_baseline.h.
// - Recipe (trainer.h): AdamW (weight decay 1.25e-6), linear warm-up then cosine decay to 5 %
//   of the peak, gradients clipped at norm 1, an exponential moving average of the weights
//   (decay warmed up as the trainer's), OpenBLAS at one thread (the caller's
//   model::configureThreads). The returned baseline carries the EMA weights.
// - Budget: `steps`, or fewer when `max_minutes` of wall time run out first (the schedule is
//   the one of `steps`; the report says how many were made). No checkpoints: a baseline run is
//   short and is started again rather than resumed.
// - Deterministic from `seed` (weights, batches) at a fixed thread count. The rule parser
//   learns nothing: trainBaseline() returns it at once (report: 0 steps).
// Not thread-safe; one run per process at a time.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dlm/synthetic/dataset.h"
#include "dlm/training/action_policy_baseline.h"
#include "dlm/training/autoregressive_baseline.h"
#include "dlm/training/baseline.h"

namespace s2t::dlm::training {

/// Everything a baseline run depends on.
struct BaselineTrainingConfig {
  BaselineKind kind = BaselineKind::kRegression;
  std::uint64_t seed = 1;
  int steps = 3000;
  int batch = 128;
  double learning_rate = 1e-3;
  int warmup = 500;
  double weight_decay = 1.25e-6;
  double ema = 0.999;
  double max_minutes = 0;  ///< 0: no limit
  /// The encoder's (and the regression's decoder's) shape: the shipped DLM's by default.
  /// vocabulary and max_tokens come from the tokenizer; horizon from the dataset.
  model::NetworkShape shape = [] {
    model::NetworkShape s;
    s.width = 64, s.heads = 4, s.encoder_layers = 2, s.decoder_layers = 2, s.feedforward = 128;
    return s;
  }();
  std::size_t max_tokens = 32;
  double magnitude_floor = 2.0;  ///< m
  AutoregressiveSettings autoregressive;
  ActionSettings action;
};

/// Progress after every step.
struct BaselineProgress {
  int step = 0;
  int total = 0;
  double loss = 0;  ///< mean of the last 200 steps
  double learning_rate = 0;
  double elapsed_s = 0;
};

/// What a run did.
struct BaselineTrainingReport {
  int steps = 0;
  double seconds = 0;
  std::vector<float> losses;  ///< per step
  double meanLossOfFirst(int n) const;
  double meanLossOfLast(int n) const;
};

/// Trains `config.kind` on `train` (a training set) and returns it with its EMA weights.
/// Throws std::invalid_argument for a config or dataset it cannot use.
std::shared_ptr<Baseline> trainBaseline(const BaselineTrainingConfig& config, const synthetic::Dataset& train,
                                        BaselineTrainingReport* report = nullptr,
                                        const std::function<void(const std::string&)>& log = {},
                                        const std::function<void(const BaselineProgress&)>& progress = {});

}  // namespace s2t::dlm::training
