#pragma once
// What the three learned baselines share: the DLM's text front end and encoder, the DLM's
// part-by-part representation, and the way an answer is assembled.
//
// Contract
// - The front end is a model::DirectiveModel built on the training set's tokenizer: its
//   prepare() standardizes, cuts a command into parts and scales each part
//   (model/command_parts.h: positions divided by max(2 m, the part's distance)), and its
//   network's encode() is the DLM's BERT-style encoder. A baseline only replaces what turns the
//   encoder's memory into trajectories (the head).
// - A head works in a part's units: targets and answers are (B, H, 3) tensors of x / scale,
//   y / scale (robot frame at the part's start) and theta (rad, continuous, 0 at the start).
// - sample(): each part encoded once and answered with K trajectories of H poses by
//   sampleHead(); those in metres, cut by ATLD when SampleOptions::atld (model/atld.h, the
//   DLM's defaults) and chained, sample k on sample k and consensus on consensus, exactly as
//   DirectiveModel::samplePrepared() chains the DLM's parts. Part p draws from a generator
//   seeded with seed + p * golden ratio, as the DLM's does. InferenceMode inside; thread-safe.
// - Training (baseline_training.h) calls loss() on batches; the weights it updates are
//   trainableParameters() (the encoder's and the head's; the regression's is the whole DLM
//   network). The unused noise-predictor layers of the front end's network are kept, at the
//   smallest shape, so that the DLM's network class is reused as it is; parameterCount()
//   counts only the weights an answer depends on.

#include <torch/torch.h>

#include <memory>
#include <string>
#include <vector>

#include "dlm/model/directive_model.h"
#include "dlm/training/baseline.h"

namespace s2t::dlm::training {

class BaselineFileReader;  // src/baseline_file.h

class LearnedBaseline : public Baseline {
 public:
  explicit LearnedBaseline(std::shared_ptr<model::DirectiveModel> front);

  model::MotionSamples sample(std::string_view command, const model::SampleOptions& options) const override;
  std::int64_t parameterCount() const override;
  void save(const std::string& path) const override;

  /// The standardizer, tokenizer and encoder (see the contract).
  const model::DirectiveModel& front() const { return *front_; }
  /// Memory (B, L, d) and padding mask (B, L) of token rows, through the front end's encoder.
  std::pair<torch::Tensor, torch::Tensor> encode(const torch::Tensor& ids, const torch::Tensor& numeric,
                                                 const torch::Tensor& attention) const;
  /// Every weight training updates.
  virtual std::vector<torch::Tensor> trainableParameters() const;
  /// The training loss of a batch: memory and mask from encode(), targets (B, H, 3) in part units.
  virtual torch::Tensor loss(const torch::Tensor& memory, const torch::Tensor& mask, const torch::Tensor& targets) = 0;
  /// Training mode on or off for the front end's network and the head.
  void setTraining(bool on);
  /// The weights of a baseline file of the same kind and shape (loadBaseline()).
  void loadWeights(BaselineFileReader& file);
  /// Provenance written to the file header (the training run).
  std::string provenance;

 protected:
  /// K trajectories (K, H, 3) in part units for one encoded part (memory (1, L, d)).
  virtual torch::Tensor sampleHead(const torch::Tensor& memory, const torch::Tensor& mask, int samples,
                                   at::Generator& generator) const = 0;
  /// The head's own weights (none: the regression's head is the front end's network).
  virtual torch::nn::Module* head() const = 0;
  /// The head's settings for the file header (a JSON object, as text).
  virtual std::string headSettings() const = 0;

  std::shared_ptr<model::DirectiveModel> front_;
};

/// The weights of the DLM network's encoder (embeddings, numeric projection, positions,
/// encoder layers, memory norm): what every learned baseline shares with the DLM.
std::vector<torch::Tensor> encoderParameters(const model::DlmNetwork& network);

/// The front end's model config and tokenizer as stored in a baseline file header (JSON text),
/// and the front end built from them (random weights until the file's are loaded).
std::string frontSettings(const model::DirectiveModel& front);
std::shared_ptr<model::DirectiveModel> frontFromSettings(const std::string& settings);

}  // namespace s2t::dlm::training
