#pragma once
// The direct-regression baseline (the paper's Wav2Vec / PaLM-E with a regression head): the
// DLM's own network, trained to output the whole trajectory in one pass instead of denoising.
//
// Contract
// - Network: model::DlmNetwork unchanged (same encoder, same transformer decoder over H pose
//   queries cross-attending to [step token; text memory], same shape as the DLM's), called
//   with an all-zero input trajectory at diffusion step 0, so its H learned pose positions are
//   the queries. Output (B, H, 4) = (x / scale, y / scale, cos theta, sin theta) of a part.
// - Loss: mean squared error against the demonstration's features (the DLM's x0, the same
//   units). Regressing the mean of the drivers gives one average path: the point of the
//   comparison.
// - Deterministic: sample() answers K copies of the one path (see baseline.h).
// Thread-safety as learned_baseline.h.

#include "dlm/training/learned_baseline.h"

namespace s2t::dlm::training {

class RegressionBaseline : public LearnedBaseline {
 public:
  explicit RegressionBaseline(std::shared_ptr<model::DirectiveModel> front);

  BaselineKind kind() const override { return BaselineKind::kRegression; }
  std::string describe() const override;
  std::vector<torch::Tensor> trainableParameters() const override;
  torch::Tensor loss(const torch::Tensor& memory, const torch::Tensor& mask, const torch::Tensor& targets) override;

  /// Features (B, H, 4) for an encoded batch.
  torch::Tensor predict(const torch::Tensor& memory, const torch::Tensor& mask) const;

 protected:
  torch::Tensor sampleHead(const torch::Tensor& memory, const torch::Tensor& mask, int samples,
                           at::Generator& generator) const override;
  torch::nn::Module* head() const override { return nullptr; }
  std::string headSettings() const override { return "{}"; }
};

}  // namespace s2t::dlm::training
