#include "dlm/training/regression_baseline.h"

namespace s2t::dlm::training {
namespace {

/// Part units (B, H, 3) -> the DLM's features (B, H, 4): x, y, cos theta, sin theta.
torch::Tensor featuresOf(const torch::Tensor& targets) {
  using torch::indexing::Slice;
  const torch::Tensor theta = targets.index({Slice(), Slice(), 2});
  return torch::cat(
      {targets.index({Slice(), Slice(), Slice(0, 2)}), theta.cos().unsqueeze(-1), theta.sin().unsqueeze(-1)}, 2);
}

}  // namespace

RegressionBaseline::RegressionBaseline(std::shared_ptr<model::DirectiveModel> front)
    : LearnedBaseline(std::move(front)) {}

std::string RegressionBaseline::describe() const {
  const model::NetworkShape& s = front_->config().shape;
  return "direct regression (the DLM network, one pass from zero input: d = " + std::to_string(s.width) + ", " +
         std::to_string(s.encoder_layers) + " + " + std::to_string(s.decoder_layers) + " layers, " +
         std::to_string(parameterCount()) + " parameters)";
}

std::vector<torch::Tensor> RegressionBaseline::trainableParameters() const {
  return front_->network()->parameters();
}

torch::Tensor RegressionBaseline::predict(const torch::Tensor& memory, const torch::Tensor& mask) const {
  const std::int64_t B = memory.size(0), H = front_->config().shape.horizon;
  // Zero input at step 0: the decoder's queries are its learned pose positions alone.
  return front_->network()->predictNoise(torch::zeros({B, H, model::kPoseFeatures}), torch::zeros({B}, torch::kLong),
                                         memory, mask);
}

torch::Tensor RegressionBaseline::loss(const torch::Tensor& memory, const torch::Tensor& mask,
                                       const torch::Tensor& targets) {
  return torch::mse_loss(predict(memory, mask), featuresOf(targets));
}

torch::Tensor RegressionBaseline::sampleHead(const torch::Tensor& memory, const torch::Tensor& mask, int samples,
                                             at::Generator&) const {
  using torch::indexing::Slice;
  const torch::Tensor f = predict(memory, mask);  // (1, H, 4)
  // Headings unwrapped from the origin's 0, as DirectiveModel::fromFeatures() does.
  const torch::Tensor raw = torch::atan2(f.index({0, Slice(), 3}), f.index({0, Slice(), 2}));
  std::vector<float> theta(static_cast<std::size_t>(raw.size(0)));
  double heading = 0;
  for (std::int64_t i = 0; i < raw.size(0); ++i) {
    heading += geometry::wrapAngle(raw[i].item<double>() - heading);
    theta[std::size_t(i)] = float(heading);
  }
  const torch::Tensor one =
      torch::cat({f.index({Slice(), Slice(), Slice(0, 2)}), torch::tensor(theta).view({1, -1, 1})}, 2);
  return one.expand({samples, one.size(1), 3});
}

}  // namespace s2t::dlm::training
