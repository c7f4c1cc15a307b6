#include "dlm/training/learned_baseline.h"

#include <ATen/CPUGeneratorImpl.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "dlm/model/atld.h"
#include "dlm/model/consensus.h"
#include "dlm/training/action_policy_baseline.h"
#include "dlm/training/autoregressive_baseline.h"
#include "dlm/training/regression_baseline.h"
#include "dlm/training/src/baseline_file.h"

namespace s2t::dlm::training {

using nlohmann::json;

namespace {

/// One part's tokens as a batch of one, cut after its last real token (as the DLM encodes it).
struct PartTokens {
  torch::Tensor ids, numeric, attention;
};
PartTokens tokensOf(const text::Encoding& e) {
  const std::int64_t L = static_cast<std::int64_t>(std::clamp<std::size_t>(e.length, 1, e.ids.size()));
  PartTokens t;
  t.ids = torch::from_blob(const_cast<std::int64_t*>(e.ids.data()), {1, L}, torch::kLong).clone();
  t.numeric = torch::from_blob(const_cast<float*>(e.numeric.data()), {1, L}, torch::kFloat).clone();
  t.attention = torch::empty({1, L}, torch::kLong);
  for (std::int64_t i = 0; i < L; ++i) t.attention[0][i] = e.attention[i];
  return t;
}

/// Part units (K, H, 3) -> K paths in metres.
std::vector<geometry::Path2> pathsOf(const torch::Tensor& units, double scale) {
  const torch::Tensor u = units.to(torch::kDouble).contiguous();
  auto a = u.accessor<double, 3>();
  std::vector<geometry::Path2> out(static_cast<std::size_t>(u.size(0)));
  for (std::int64_t k = 0; k < u.size(0); ++k)
    for (std::int64_t i = 0; i < u.size(1); ++i) out[k].push_back({a[k][i][0] * scale, a[k][i][1] * scale, a[k][i][2]});
  return out;
}

// `tail` moved to start at `from` (both robot-frame paths; headings stay continuous).
void appendFrom(const geometry::Pose2& from, const geometry::Path2& tail, geometry::Path2& whole) {
  for (const geometry::Pose2& p : tail) whole.push_back(geometry::compose(from, p));
}

json configJson(const model::ModelConfig& c) {
  return {{"vocabulary", c.shape.vocabulary},
          {"max_tokens", c.shape.max_tokens},
          {"horizon", c.shape.horizon},
          {"width", c.shape.width},
          {"heads", c.shape.heads},
          {"encoder_layers", c.shape.encoder_layers},
          {"decoder_layers", c.shape.decoder_layers},
          {"feedforward", c.shape.feedforward},
          {"bag_of_words", c.shape.bag_of_words},
          {"position_scale", c.position_scale},
          {"time_step", c.time_step},
          {"standardize", c.standardize},
          {"part_by_part", c.part_by_part},
          {"magnitude_floor", c.magnitude_floor}};
}

}  // namespace

LearnedBaseline::LearnedBaseline(std::shared_ptr<model::DirectiveModel> front) : front_(std::move(front)) {
  if (!front_) throw std::invalid_argument("learned baseline: no front end");
}

std::pair<torch::Tensor, torch::Tensor> LearnedBaseline::encode(const torch::Tensor& ids, const torch::Tensor& numeric,
                                                                const torch::Tensor& attention) const {
  return front_->network()->encode(ids, numeric, attention);
}

std::vector<torch::Tensor> LearnedBaseline::trainableParameters() const {
  std::vector<torch::Tensor> out = encoderParameters(front_->network());
  if (torch::nn::Module* h = head())
    for (const torch::Tensor& p : h->parameters()) out.push_back(p);
  return out;
}

std::int64_t LearnedBaseline::parameterCount() const {
  std::int64_t n = 0;
  for (const torch::Tensor& p : trainableParameters()) n += p.numel();
  return n;
}

void LearnedBaseline::setTraining(bool on) {
  front_->network()->train(on);
  if (torch::nn::Module* h = head()) h->train(on);
}

model::MotionSamples LearnedBaseline::sample(std::string_view command, const model::SampleOptions& o) const {
  const model::PreparedCommand prepared = front_->prepare(command);
  model::MotionSamples out;
  out.status = prepared.status;
  out.message = prepared.message;
  out.standardized = prepared.canonical;
  out.ignored_words = prepared.ignored_words;
  out.mapped_words = prepared.mapped_words;
  out.warnings = prepared.warnings;
  if (prepared.status != model::MotionSamples::Status::kOk || prepared.parts.empty()) {
    if (out.status == model::MotionSamples::Status::kOk) out.status = model::MotionSamples::Status::kEmpty;
    return out;
  }
  const int K = std::clamp(o.samples, 1, 4096);
  out.samples.assign(static_cast<std::size_t>(K), {});
  c10::InferenceMode guard;
  for (std::size_t p = 0; p < prepared.parts.size(); ++p) {
    const model::PreparedPart& part = prepared.parts[p];
    const PartTokens t = tokensOf(part.encoding);
    const auto [memory, mask] = encode(t.ids, t.numeric, t.attention);
    auto generator = at::detail::createCPUGenerator(o.seed + p * 0x9E3779B97F4A7C15ull);
    std::vector<geometry::Path2> full = pathsOf(sampleHead(memory, mask, K, generator), part.scale);
    std::vector<double> spread;
    geometry::Path2 consensus = model::consensusOf(full, &spread, o.centre);
    if (o.atld) {
      consensus = model::atldCut(consensus, o.atld_options);
      spread.resize(consensus.size());
      for (geometry::Path2& s : full) s = model::atldCut(s, o.atld_options);
    }
    const geometry::Pose2 origin = out.consensus.empty() ? geometry::Pose2{} : out.consensus.back();
    for (std::size_t k = 0; k < full.size(); ++k) {
      const geometry::Pose2 from = out.samples[k].empty() ? geometry::Pose2{} : out.samples[k].back();
      appendFrom(from, full[k], out.samples[k]);
    }
    appendFrom(origin, consensus, out.consensus);
    out.spread.insert(out.spread.end(), spread.begin(), spread.end());
    out.parts.push_back({part.canonical, out.consensus.back(), out.consensus.size()});
  }
  return out;
}

void LearnedBaseline::save(const std::string& path) const {
  BaselineFileWriter file(kind());
  file.header["front"] = json::parse(frontSettings(*front_));
  file.header["head"] = json::parse(headSettings());
  file.header["provenance"] = provenance;
  file.add("network", *front_->network());
  if (torch::nn::Module* h = head()) file.add("head", *h);
  file.write(path);
}

void LearnedBaseline::loadWeights(BaselineFileReader& file) {
  file.load("network", *front_->network());
  if (torch::nn::Module* h = head()) file.load("head", *h);
}

std::vector<torch::Tensor> encoderParameters(const model::DlmNetwork& network) {
  std::vector<torch::Tensor> out;
  for (const auto& item : network->named_parameters()) {
    const std::string& n = item.key();
    if (n.rfind("token_", 0) == 0 || n.rfind("numeric_", 0) == 0 || n.rfind("encoder", 0) == 0 ||
        n.rfind("memory_norm", 0) == 0)
      out.push_back(item.value());
  }
  return out;
}

std::string frontSettings(const model::DirectiveModel& front) {
  return json{{"config", configJson(front.config())}, {"tokenizer", front.tokenizer().serialize()}}.dump();
}

std::shared_ptr<model::DirectiveModel> frontFromSettings(const std::string& settings) {
  const json j = json::parse(settings);
  const json& c = j.at("config");
  model::ModelConfig config;
  config.shape.vocabulary = c.at("vocabulary");
  config.shape.max_tokens = c.at("max_tokens");
  config.shape.horizon = c.at("horizon");
  config.shape.width = c.at("width");
  config.shape.heads = c.at("heads");
  config.shape.encoder_layers = c.at("encoder_layers");
  config.shape.decoder_layers = c.at("decoder_layers");
  config.shape.feedforward = c.at("feedforward");
  config.shape.bag_of_words = c.at("bag_of_words");
  config.position_scale = c.at("position_scale");
  config.time_step = c.at("time_step");
  config.standardize = c.at("standardize");
  config.part_by_part = c.at("part_by_part");
  config.magnitude_floor = c.at("magnitude_floor");
  return std::make_shared<model::DirectiveModel>(
      config, text::Tokenizer::deserialize(j.at("tokenizer").get<std::string>(), "baseline file"));
}

std::shared_ptr<Baseline> loadLearnedBaseline(BaselineFileReader& file) {
  const json& h = file.header();
  std::shared_ptr<model::DirectiveModel> front = frontFromSettings(h.at("front").dump());
  const json& s = h.at("head");
  std::shared_ptr<LearnedBaseline> out;
  switch (file.kind()) {
    case BaselineKind::kRegression:
      out = std::make_shared<RegressionBaseline>(front);
      break;
    case BaselineKind::kAutoregressive: {
      AutoregressiveSettings a;
      a.position_bins = s.at("position_bins");
      a.position_range = s.at("position_range");
      a.heading_bins = s.at("heading_bins");
      a.heading_range = s.at("heading_range");
      a.layers = s.at("layers");
      out = std::make_shared<AutoregressiveBaseline>(front, a);
      break;
    }
    case BaselineKind::kDiscreteAction: {
      ActionSettings a;
      a.speed_bins = s.at("speed_bins");
      a.max_speed = s.at("max_speed");
      a.turn_bins = s.at("turn_bins");
      a.max_turn = s.at("max_turn");
      out = std::make_shared<ActionPolicyBaseline>(front, a);
      break;
    }
    case BaselineKind::kRuleParser:
      throw std::invalid_argument("the rule parser has no weights");
  }
  out->loadWeights(file);
  out->provenance = h.value("provenance", "");
  out->setTraining(false);
  return out;
}

}  // namespace s2t::dlm::training
