#include "dlm/training/baseline_training.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <numeric>
#include <stdexcept>
#include <thread>
#include <unordered_map>

#include "core/random.h"
#include "dlm/training/regression_baseline.h"
#include "dlm/training/rule_parser.h"
#include "dlm/training/src/training_examples.h"

namespace s2t::dlm::training {
namespace {

/// The training rows as tensors: tokens per row, targets per trajectory in metres, the row's
/// trajectory and 1 / scale.
struct Rows {
  torch::Tensor ids, numeric, attention;  // (N, L)
  torch::Tensor poses;                    // (trajectories, H, 3), metres and radians
  torch::Tensor trajectory, gain;         // (N)
  std::vector<text::StandardizedCommand> commands;
};

Rows rowsOf(const synthetic::Dataset& train, const BaselineTrainingConfig& config,
            const std::function<void(const std::string&)>& say) {
  std::vector<std::string> texts;
  std::vector<std::int64_t> trajectory_of;
  for (const synthetic::Utterance& u : train.utterances) {
    texts.push_back(u.text);
    trajectory_of.push_back(u.trajectory);
  }
  say("standardizing " + std::to_string(texts.size()) + " utterances");
  std::vector<text::StandardizedCommand> standardized = standardizeAll(texts);
  std::vector<text::StandardizedCommand> kept;
  std::vector<std::int64_t> kept_trajectory;
  for (std::size_t i = 0; i < standardized.size(); ++i)
    if (standardized[i].ok()) {
      kept.push_back(std::move(standardized[i]));
      kept_trajectory.push_back(trajectory_of[i]);
    }
  if (kept.empty()) throw std::invalid_argument("baseline training: no utterance with a motion meaning");
  const TrainingExamples examples = buildExamples(train, kept, kept_trajectory, {true, config.magnitude_floor, 6.0});
  say(std::to_string(examples.commands.size()) + " rows (part by part), " + std::to_string(examples.sequences_skipped) +
      " utterances skipped");
  Rows r;
  r.commands = examples.commands;
  const std::int64_t T = std::int64_t(examples.poses.size()), H = train.horizon;
  r.poses = torch::empty({T, H, 3}, torch::kFloat);
  auto p = r.poses.accessor<float, 3>();
  for (std::int64_t t = 0; t < T; ++t)
    for (std::int64_t i = 0; i < H; ++i) {
      const geometry::Pose2& q = examples.poses[std::size_t(t)].at(std::size_t(i));
      p[t][i][0] = float(q.x), p[t][i][1] = float(q.y), p[t][i][2] = float(q.theta);
    }
  r.trajectory = torch::tensor(examples.trajectory, torch::kLong);
  std::vector<float> gain;
  for (double s : examples.scale) gain.push_back(float(1.0 / s));
  r.gain = torch::tensor(gain, torch::kFloat);
  return r;
}

std::shared_ptr<LearnedBaseline> makeLearned(const BaselineTrainingConfig& c,
                                             std::shared_ptr<model::DirectiveModel> front) {
  torch::manual_seed(c.seed ^ 0xBA5Eull);  // the head's initial weights, from the run's seed
  switch (c.kind) {
    case BaselineKind::kRegression:
      return std::make_shared<RegressionBaseline>(std::move(front));
    case BaselineKind::kAutoregressive:
      return std::make_shared<AutoregressiveBaseline>(std::move(front), c.autoregressive);
    case BaselineKind::kDiscreteAction:
      return std::make_shared<ActionPolicyBaseline>(std::move(front), c.action);
    case BaselineKind::kRuleParser:
      break;
  }
  throw std::invalid_argument("baseline training: the rule parser learns nothing");
}

/// The trainer's schedule: linear warm-up, then cosine decay to 5 % of the peak.
double scheduled(int s, int steps, int warmup, double peak) {
  if (s < warmup) return peak * (s + 1) / warmup;
  const double progress = double(s - warmup) / std::max(1, steps - warmup);
  return peak * (0.05 + 0.95 * 0.5 * (1 + std::cos(M_PI * std::min(progress, 1.0))));
}

}  // namespace

double BaselineTrainingReport::meanLossOfFirst(int n) const {
  const int k = std::min<int>(n, int(losses.size()));
  return k ? std::accumulate(losses.begin(), losses.begin() + k, 0.0) / k : 0.0;
}

double BaselineTrainingReport::meanLossOfLast(int n) const {
  const int k = std::min<int>(n, int(losses.size()));
  return k ? std::accumulate(losses.end() - k, losses.end(), 0.0) / k : 0.0;
}

std::shared_ptr<Baseline> trainBaseline(const BaselineTrainingConfig& c, const synthetic::Dataset& train,
                                        BaselineTrainingReport* report,
                                        const std::function<void(const std::string&)>& log,
                                        const std::function<void(const BaselineProgress&)>& progress) {
  BaselineTrainingReport local;
  BaselineTrainingReport& rep = report ? *report : local;
  rep = {};
  if (c.kind == BaselineKind::kRuleParser) return std::make_shared<RuleParserBaseline>(train.horizon, train.time_step);
  if (c.steps < 1 || c.batch < 1 || c.warmup < 0 || !(c.learning_rate > 0) || c.ema < 0 || c.ema >= 1)
    throw std::invalid_argument("baseline training: steps, batch >= 1, warmup >= 0, learning rate > 0, ema in [0, 1)");
  const auto say = [&](const std::string& s) {
    if (log) log(s);
  };
  Rows rows = rowsOf(train, c, say);
  text::TokenizerOptions token_options;
  token_options.max_length = c.max_tokens;
  text::Tokenizer tokenizer = text::Tokenizer::build(rows.commands, token_options);
  EncodedRows encoded = encodeRows(rows.commands, tokenizer, std::int64_t(c.max_tokens));
  rows.ids = std::move(encoded.ids);
  rows.numeric = std::move(encoded.numeric);
  rows.attention = std::move(encoded.attention);
  say("vocabulary of " + std::to_string(tokenizer.size()) + " tokens");

  model::ModelConfig mc;
  mc.shape = c.shape;
  mc.shape.horizon = train.horizon;
  // Only the regression runs the network's noise-predictor layers; the others keep the smallest.
  if (c.kind != BaselineKind::kRegression) mc.shape.decoder_layers = 1;
  mc.time_step = train.time_step;
  mc.part_by_part = true;
  mc.magnitude_floor = c.magnitude_floor;
  auto front = std::make_shared<model::DirectiveModel>(mc, std::move(tokenizer), c.seed);
  std::shared_ptr<LearnedBaseline> b = makeLearned(c, front);
  b->setTraining(true);
  say(b->describe());

  const std::vector<torch::Tensor> params = b->trainableParameters();
  torch::optim::AdamW optimizer(params, torch::optim::AdamWOptions(c.learning_rate).weight_decay(c.weight_decay));
  std::vector<torch::Tensor> ema;
  for (const torch::Tensor& p : params) ema.push_back(p.detach().clone());
  core::SplitMix64 batch_rng(c.seed * 0x9e3779b97f4a7c15ull + 1);
  const std::int64_t N = rows.ids.size(0);
  const auto start = std::chrono::steady_clock::now();
  std::deque<float> recent;
  double recent_sum = 0;
  for (int s = 0; s < c.steps; ++s) {
    std::vector<std::int64_t> pick(static_cast<std::size_t>(c.batch));
    for (auto& i : pick) i = static_cast<std::int64_t>(batch_rng.below(static_cast<std::size_t>(N)));
    const torch::Tensor index = torch::tensor(pick, torch::kLong);
    // The batch's token rows cut after its longest command, as the trainer does: padding costs
    // the encoder as much as words do.
    const torch::Tensor attention = rows.attention.index_select(0, index);
    const std::int64_t length = std::max<std::int64_t>(1, attention.sum(1).max().item<std::int64_t>());
    const auto [memory, mask] =
        b->encode(rows.ids.index_select(0, index).narrow(1, 0, length),
                  rows.numeric.index_select(0, index).narrow(1, 0, length), attention.narrow(1, 0, length));
    const torch::Tensor gain = rows.gain.index_select(0, index).view({-1, 1, 1});
    const torch::Tensor targets = rows.poses.index_select(0, rows.trajectory.index_select(0, index)) *
                                  torch::cat({gain, gain, torch::ones_like(gain)}, 2);
    const torch::Tensor loss = b->loss(memory, mask, targets);
    const double lr = scheduled(s, c.steps, c.warmup, c.learning_rate);
    for (auto& group : optimizer.param_groups()) static_cast<torch::optim::AdamWOptions&>(group.options()).lr(lr);
    optimizer.zero_grad();
    loss.backward();
    torch::nn::utils::clip_grad_norm_(params, 1.0);
    optimizer.step();
    {
      torch::NoGradGuard no_grad;
      const double decay = std::min(c.ema, (1.0 + s) / (10.0 + s));
      for (std::size_t i = 0; i < params.size(); ++i) ema[i].mul_(decay).add_(params[i].detach(), 1 - decay);
    }
    const float value = loss.item<float>();
    rep.losses.push_back(value);
    recent.push_back(value), recent_sum += value;
    if (recent.size() > 200) recent_sum -= recent.front(), recent.pop_front();
    rep.steps = s + 1;
    rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (progress) progress({s + 1, c.steps, recent_sum / recent.size(), lr, rep.seconds});
    if (c.max_minutes > 0 && rep.seconds > c.max_minutes * 60) break;
  }
  {
    torch::NoGradGuard no_grad;
    for (std::size_t i = 0; i < params.size(); ++i) params[i].copy_(ema[i]);
  }
  b->setTraining(false);
  b->provenance = "dlm-baseline train: " + std::string(baselineName(c.kind)) + ", seed " + std::to_string(c.seed) +
                  ", " + std::to_string(rep.steps) + " of " + std::to_string(c.steps) + " steps of " +
                  std::to_string(c.batch) + ", " + std::to_string(int(rep.seconds)) + " s";
  return b;
}

}  // namespace s2t::dlm::training
