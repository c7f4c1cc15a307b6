#pragma once
// Shared by the model and trainer tests: a few sessions of synthetic data and
// a network small enough to train for a few dozen steps inside a unit test.

#include "dlm/synthetic/dataset.h"
#include "dlm/training/trainer.h"

namespace s2t::dlm::testing_support {

/// A small training set: a few sessions with two paraphrases each.
inline const synthetic::Dataset& smallDataset() {
  static const synthetic::Dataset d = [] {
    synthetic::DatasetConfig c = synthetic::DatasetConfig::training(3);
    c.sessions = 12;
    c.paraphrases = 2;
    return synthetic::generate(c);
  }();
  return d;
}

inline training::TrainingConfig tinyConfig(int steps) {
  training::TrainingConfig c;
  c.steps = steps;
  c.batch = 32;
  c.warmup = 10;
  c.learning_rate = 2e-3;
  c.checkpoint_every = 10;
  c.shape.width = 32;
  c.shape.heads = 2;
  c.shape.encoder_layers = 1;
  c.shape.decoder_layers = 1;
  c.shape.feedforward = 64;
  return c;
}

}  // namespace s2t::dlm::testing_support
