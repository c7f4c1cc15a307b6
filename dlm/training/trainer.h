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

#include "dlm/model/directive_model.h"
#include "dlm/synthetic/dataset.h"
#include "dlm/training/training_config.h"

namespace s2t::dlm::training {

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
