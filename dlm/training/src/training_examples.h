#pragma once
// The rows the trainer learns from: (standardized words, demonstration, scale), built from a
// dataset's utterances.
//
// Contract
// - Whole commands (a model of the fixed-scale representation): one row per kept utterance,
//   its trajectory the dataset's, its scale `position_scale`.
// - Part by part (ModelConfig::part_by_part): a one-part utterance of a one-step directive is
//   one row on the dataset's trajectory. A sequence whose standardized segments match its
//   steps one to one gives one row per part, each on a demonstration of that step alone by the
//   same driver (the demonstrator, seeded from the dataset seed, the trajectory and the part:
//   every paraphrase of the pair shares it), sampled at demoConfigFor(step). An utterance whose
//   segments do not match its steps is skipped and counted: which words belong to which part
//   is unknown there. A row's scale is partScale(part, magnitude_floor).
// - Poses are robot-frame at the row's start, metres and radians, H per trajectory.
// Deterministic; not thread-safe (one builder at a time).

#include <torch/torch.h>

#include <cstdint>
#include <string>
#include <vector>

#include "dlm/synthetic/dataset.h"
#include "dlm/text/standardizer.h"
#include "dlm/text/tokenizer.h"
#include "geometry/pose.h"

namespace s2t::dlm::training {

/// How rows are cut and scaled (from the model config).
struct ExampleSettings {
  bool part_by_part = false;
  double magnitude_floor = 2.0;  ///< m
  double position_scale = 6.0;   ///< m, whole commands
  bool bare_metres = false;      ///< model::partScale()'s unitless-number rule
};

struct TrainingExamples {
  std::vector<text::StandardizedCommand> commands;  ///< one per row: a part or a whole command
  std::vector<std::int64_t> trajectory;             ///< per row: index into `poses`
  std::vector<double> scale;                        ///< per row: metres per position unit
  std::vector<geometry::Path2> poses;               ///< the dataset's trajectories, then part demonstrations
  std::size_t sequences_split = 0;                  ///< utterances learnt part by part
  std::size_t sequences_skipped = 0;                ///< utterances whose segments did not match their steps
};

/// Every text standardized, or with `standardize` false split into raw tokens (the ablation):
/// each distinct text once (paraphrases repeat), on every core. Deterministic.
std::vector<text::StandardizedCommand> standardizeAll(const std::vector<std::string>& texts, bool standardize = true);

/// The rows' words as the network reads them, each (N, max_tokens): token ids (int64), the
/// numeric channel (float) and the attention mask (int64).
struct EncodedRows {
  torch::Tensor ids, numeric, attention;
};
EncodedRows encodeRows(const std::vector<text::StandardizedCommand>& commands, const text::Tokenizer& tokenizer,
                       std::int64_t max_tokens);

/// Rows from `utterances` (standardized, all ok) of `dataset`, `trajectory_of[i]` the dataset
/// trajectory of utterance i.
TrainingExamples buildExamples(const synthetic::Dataset& dataset,
                               const std::vector<text::StandardizedCommand>& utterances,
                               const std::vector<std::int64_t>& trajectory_of, const ExampleSettings& settings);

}  // namespace s2t::dlm::training
