#pragma once
// Shared by the baseline tests: the tiny network and run of tests/dlm/tiny_training.h, for a
// baseline, and the checks every learned baseline passes.

#include <gtest/gtest.h>

#include <string>

#include "dlm/tiny_training.h"
#include "dlm/training/baseline_training.h"

namespace s2t::dlm::testing_support {

inline training::BaselineTrainingConfig tinyBaselineConfig(training::BaselineKind kind, int steps) {
  training::BaselineTrainingConfig c;
  c.kind = kind;
  c.steps = steps;
  c.batch = 32;
  c.warmup = 10;
  c.learning_rate = 2e-3;
  c.shape.width = 32;
  c.shape.heads = 2;
  c.shape.encoder_layers = 1;
  c.shape.decoder_layers = 1;
  c.shape.feedforward = 64;
  c.autoregressive.layers = 1;
  return c;
}

/// A short run lowers the loss, and the trained baseline answers K samples, the same after a
/// save and a load.
inline void expectATinyRunLearnsAndRoundTrips(training::BaselineKind kind, int steps, double factor) {
  training::BaselineTrainingReport report;
  const auto baseline = training::trainBaseline(tinyBaselineConfig(kind, steps), smallDataset(), &report);
  ASSERT_EQ(report.steps, steps);
  EXPECT_LT(report.meanLossOfLast(10), factor * report.meanLossOfFirst(10));
  EXPECT_EQ(baseline->kind(), kind);
  EXPECT_GT(baseline->parameterCount(), 0);

  model::SampleOptions o;
  o.samples = 4;
  o.seed = 7;
  const model::MotionSamples a = baseline->sample("turn left and go forward two meters", o);
  ASSERT_TRUE(a.ok()) << a.message;
  EXPECT_EQ(a.samples.size(), 4u);
  EXPECT_EQ(a.parts.size(), 2u);
  EXPECT_EQ(a.parts.back().end, a.consensus.size());
  EXPECT_FALSE(baseline->sample("banana purple", o).ok());

  const std::string path = testing::TempDir() + "tiny_" + training::baselineName(kind) + ".baseline";
  baseline->save(path);
  const auto loaded = training::loadBaseline(path);
  EXPECT_EQ(loaded->kind(), kind);
  EXPECT_EQ(loaded->parameterCount(), baseline->parameterCount());
  const model::MotionSamples b = loaded->sample("turn left and go forward two meters", o);
  ASSERT_EQ(b.samples.size(), a.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    ASSERT_EQ(a.samples[k].size(), b.samples[k].size());
    for (std::size_t i = 0; i < a.samples[k].size(); ++i) {
      EXPECT_NEAR(a.samples[k][i].x, b.samples[k][i].x, 1e-5);
      EXPECT_NEAR(a.samples[k][i].theta, b.samples[k][i].theta, 1e-5);
    }
  }
}

}  // namespace s2t::dlm::testing_support
