#include "dlm/training/trainer.h"

#include <ATen/CPUGeneratorImpl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <exception>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <numeric>
#include <thread>
#include <unordered_map>

#include "core/random.h"
#include "dlm/model/diffusion_schedule.h"
#include "dlm/training/src/training_examples.h"
#include "dlm/training/src/word_corruption.h"

namespace s2t::dlm::training {

using nlohmann::json;

namespace {

/// Text stored in a checkpoint as an int64 tensor of its bytes.
std::string tensorText(const torch::Tensor& t) {
  const torch::Tensor bytes = t.to(torch::kLong).contiguous();
  const std::int64_t* p = bytes.data_ptr<std::int64_t>();
  return std::string(p, p + bytes.numel());
}

}  // namespace

struct Trainer::Impl {
  TrainingConfig config;
  std::shared_ptr<model::DirectiveModel> model;
  model::DiffusionSchedule schedule;                  // replaced by the model config's T once the model exists
  torch::Tensor alpha_bar;                            // (T)
  torch::Tensor ids, numeric, attention, trajectory;  // per row
  torch::Tensor position_gain;                        // per row: 1 / its scale (m)
  torch::Tensor features;                             // (trajectories, H, 4), positions in metres
  std::vector<torch::Tensor> ema;
  std::unique_ptr<torch::optim::AdamW> optimizer;
  torch::nn::Linear mlm_head{nullptr};  // memory -> token logits; pretraining only, not shipped
  std::unique_ptr<torch::optim::AdamW> mlm_optimizer;
  at::Generator generator;
  core::SplitMix64 batch_rng{0};
  int step = 0;
  std::vector<float> losses;                // this run's
  std::vector<model::DlmNetwork> replicas;  // one per batch thread beyond the first (shardedBackward)

  int totalSteps() const { return config.mlm_steps + config.steps; }
  bool pretraining() const { return step < config.mlm_steps; }

  /// Warm-up then cosine decay over `steps`, at step `s` of that phase (a floor of 5 % of the peak).
  double scheduled(int s, int steps, int warmup) const {
    const double peak = config.learning_rate;
    if (s < warmup) return peak * (s + 1) / warmup;
    const double progress = double(s - warmup) / std::max(1, steps - warmup);
    return peak * (0.05 + 0.95 * 0.5 * (1 + std::cos(M_PI * std::min(progress, 1.0))));
  }
  double learningRate() const {
    return pretraining() ? scheduled(step, config.mlm_steps, std::min(config.warmup, config.mlm_steps / 2))
                         : scheduled(step - config.mlm_steps, config.steps, config.warmup);
  }

  std::vector<torch::Tensor> encoderParameters() const {
    std::vector<torch::Tensor> out;
    for (const auto& item : model->network()->named_parameters()) {
      const std::string& n = item.key();
      if (n.rfind("token_", 0) == 0 || n.rfind("numeric_", 0) == 0 || n.rfind("encoder", 0) == 0 ||
          n.rfind("memory_norm", 0) == 0)
        out.push_back(item.value());
    }
    for (const auto& p : mlm_head->parameters()) out.push_back(p);
    return out;
  }

  std::vector<torch::Tensor> mlmHeadParameters() const {
    return mlm_head ? mlm_head->parameters() : std::vector<torch::Tensor>{};
  }

  torch::Tensor pickBatch() {
    std::vector<std::int64_t> pick(static_cast<std::size_t>(config.batch));
    for (auto& p : pick) p = static_cast<std::int64_t>(batch_rng.below(static_cast<std::size_t>(ids.size(0))));
    return torch::tensor(pick, torch::kLong);
  }

  /// The batch's token rows, cut after its longest command. Encodings pad every command to
  /// max_tokens, and padding costs the encoder and the cross-attention as much as words do
  /// while the key mask makes it inert: most commands are far shorter than the limit.
  struct TextBatch {
    torch::Tensor ids, numeric, attention;
  };
  TextBatch textOf(const torch::Tensor& index, std::int64_t spare = 0) const {
    const torch::Tensor a = attention.index_select(0, index);
    const std::int64_t length =
        std::min(ids.size(1), std::max<std::int64_t>(1, a.sum(1).max().item<std::int64_t>()) + spare);
    return {ids.index_select(0, index).narrow(1, 0, length), numeric.index_select(0, index).narrow(1, 0, length),
            a.narrow(1, 0, length)};
  }

  // Words the standardizer could not read, or that were lost, reach the network as [UNK] or
  // not at all (word_corruption.h), so it learns to read the rest.
  void corruptWords(TextBatch& t) {
    const WordCorruption c{config.unknown_replace, config.word_dropout, config.unknown_insert};
    if (!c.any()) return;
    t.ids = t.ids.clone().contiguous(), t.numeric = t.numeric.clone().contiguous(),
    t.attention = t.attention.clone().contiguous();
    const std::int64_t L = t.ids.size(1);
    for (std::int64_t b = 0; b < t.ids.size(0); ++b) {
      TokenRow row{t.ids.data_ptr<std::int64_t>() + b * L, t.numeric.data_ptr<float>() + b * L,
                   t.attention.data_ptr<std::int64_t>() + b * L, L, 0};
      while (row.length < L && row.attention[row.length]) ++row.length;
      training::corruptWords(row, c, batch_rng);
    }
  }

  // BERT's masked-LM objective on the encoder: a fraction of the real tokens become [MASK]
  // (their numeric channel too) and the memory at those places predicts them.
  float mlmStep() {
    const TextBatch text = textOf(pickBatch());
    const torch::Tensor& batch_ids = text.ids;
    const torch::Tensor& batch_attention = text.attention;
    const torch::Tensor real = batch_attention.eq(1) & batch_ids.gt(text::Tokenizer::kMask);
    torch::Tensor masked = real & torch::rand(batch_ids.sizes(), generator).lt(config.mlm_mask_fraction);
    if (masked.sum().item<std::int64_t>() == 0) masked = real;  // never a step without a target
    const torch::Tensor input = batch_ids.masked_fill(masked, text::Tokenizer::kMask);
    const torch::Tensor input_numeric = text.numeric.masked_fill(masked, 0.0);
    model::DlmNetwork net = model->network();
    const torch::Tensor memory = net->encode(input, input_numeric, batch_attention).first;
    const torch::Tensor logits = mlm_head(memory.index({masked}));
    const torch::Tensor loss = torch::cross_entropy_loss(logits, batch_ids.index({masked}));
    for (auto& group : mlm_optimizer->param_groups())
      static_cast<torch::optim::AdamWOptions&>(group.options()).lr(learningRate());
    mlm_optimizer->zero_grad();
    loss.backward();
    torch::nn::utils::clip_grad_norm_(mlm_optimizer->param_groups().front().params(), 1.0);
    mlm_optimizer->step();
    ++step;
    return loss.item<float>();
  }

  float trainStep() {
    const std::int64_t B = config.batch;
    const torch::Tensor index = pickBatch();
    const torch::Tensor gain = position_gain.index_select(0, index).view({B, 1, 1});
    const torch::Tensor ones = torch::ones({B, 1, 1});
    const torch::Tensor x0 =
        features.index_select(0, trajectory.index_select(0, index)) * torch::cat({gain, gain, ones, ones}, 2);
    const torch::Tensor t = torch::randint(0, schedule.steps(), {B}, generator, torch::kLong);
    const torch::Tensor eps = torch::randn(x0.sizes(), generator);
    const torch::Tensor ab = alpha_bar.index_select(0, t).view({B, 1, 1});
    const torch::Tensor noisy = ab.sqrt() * x0 + (1 - ab).sqrt() * eps;
    // The network's target: the noise, or v = sqrt(ab) eps - sqrt(1 - ab) x0 (ModelConfig::v_prediction).
    const torch::Tensor target = config.v_prediction ? ab.sqrt() * eps - (1 - ab).sqrt() * x0 : eps;

    model::DlmNetwork net = model->network();
    TextBatch text = textOf(index, config.unknown_insert > 0 ? 1 : 0);
    corruptWords(text);
    float loss_value = 0;
    if (replicas.empty()) {
      auto [memory, mask] = net->encode(text.ids, text.numeric, text.attention);
      const torch::Tensor loss = torch::mse_loss(net->predictNoise(noisy, t, memory, mask), target);
      for (auto& group : optimizer->param_groups())
        static_cast<torch::optim::AdamWOptions&>(group.options()).lr(learningRate());
      optimizer->zero_grad();
      loss.backward();
      loss_value = loss.item<float>();
    } else {
      for (auto& group : optimizer->param_groups())
        static_cast<torch::optim::AdamWOptions&>(group.options()).lr(learningRate());
      loss_value = shardedBackward(noisy, t, target, text);
    }
    torch::nn::utils::clip_grad_norm_(net->parameters(), 1.0);
    optimizer->step();
    updateEma();
    syncReplicas();
    ++step;
    return loss_value;
  }

  /// The batch's rows split into one contiguous shard per thread, each shard's loss (its share
  /// of the batch mean) back-propagated through its own copy of the network at once; the
  /// copies' gradients are then added to the network's in shard order, so the sum, and the
  /// weights, are the same on every run with the same number of threads.
  float shardedBackward(const torch::Tensor& noisy, const torch::Tensor& t, const torch::Tensor& target,
                        const TextBatch& text) {
    const std::int64_t B = noisy.size(0), S = std::int64_t(replicas.size()) + 1;
    std::vector<float> losses(static_cast<std::size_t>(S), 0.0f);
    std::vector<std::exception_ptr> failures(static_cast<std::size_t>(S));
    auto work = [&](std::int64_t s) {
      try {
        model::DlmNetwork net = s == 0 ? model->network() : replicas[std::size_t(s - 1)];
        const std::int64_t from = B * s / S, rows = B * (s + 1) / S - from;
        const auto shard = [&](const torch::Tensor& x) { return x.narrow(0, from, rows); };
        for (auto& p : net->parameters()) p.mutable_grad() = torch::Tensor();
        auto [memory, mask] = net->encode(shard(text.ids), shard(text.numeric), shard(text.attention));
        const torch::Tensor loss =
            torch::mse_loss(net->predictNoise(shard(noisy), shard(t), memory, mask), shard(target)) *
            (double(rows) / B);
        loss.backward();
        losses[std::size_t(s)] = loss.item<float>();
      } catch (...) {
        failures[std::size_t(s)] = std::current_exception();
      }
    };
    std::vector<std::thread> pool;
    for (std::int64_t s = 1; s < S; ++s) pool.emplace_back(work, s);
    work(0);
    for (auto& thread : pool) thread.join();
    for (const auto& failure : failures)
      if (failure) std::rethrow_exception(failure);
    torch::NoGradGuard no_grad;
    const auto params = model->network()->parameters();
    for (const model::DlmNetwork& replica : replicas) {
      const auto copies = replica->parameters();
      for (std::size_t i = 0; i < params.size(); ++i) {
        const torch::Tensor& g = copies[i].grad();
        if (!g.defined()) continue;
        if (params[i].grad().defined())
          params[i].mutable_grad().add_(g);
        else
          params[i].mutable_grad() = g.clone();
      }
    }
    float total = 0;
    for (float l : losses) total += l;
    return total;
  }

  /// The network's weights copied into every replica (after a step, and after a restore).
  void syncReplicas() {
    if (replicas.empty()) return;
    torch::NoGradGuard no_grad;
    const auto params = model->network()->parameters();
    for (const model::DlmNetwork& replica : replicas) {
      const auto copies = replica->parameters();
      for (std::size_t i = 0; i < params.size(); ++i) copies[i].copy_(params[i]);
    }
  }

  void updateEma() {
    torch::NoGradGuard no_grad;
    // A short warm-up of the decay so early EMA weights are not the random init (nor the
    // decoder's init during pretraining, which the EMA never sees).
    const int s = step - config.mlm_steps;
    const double decay = std::min(config.ema, (1.0 + s) / (10.0 + s));
    const auto params = model->network()->parameters();
    for (std::size_t i = 0; i < params.size(); ++i) ema[i].mul_(decay).add_(params[i].detach(), 1 - decay);
  }

  void save(const std::string& path) const {
    torch::serialize::OutputArchive archive;
    const std::string cfg = config.toJson();
    archive.write("config", torch::tensor(std::vector<std::int64_t>(cfg.begin(), cfg.end())));
    const std::string vocabulary = model->tokenizer().serialize();
    archive.write("tokenizer", torch::tensor(std::vector<std::int64_t>(vocabulary.begin(), vocabulary.end())));
    archive.write("step", torch::tensor(static_cast<std::int64_t>(step)));
    archive.write("batch_state", torch::tensor(static_cast<std::int64_t>(batch_rng.state())));
    archive.write("generator", generator.get_state());
    const auto params = model->network()->parameters();
    for (std::size_t i = 0; i < params.size(); ++i) {
      archive.write("param" + std::to_string(i), params[i].detach());
      archive.write("ema" + std::to_string(i), ema[i]);
    }
    torch::serialize::OutputArchive optim;
    optimizer->save(optim);
    archive.write("optimizer", optim);
    if (mlm_head) {
      const auto head = mlmHeadParameters();
      for (std::size_t i = 0; i < head.size(); ++i) archive.write("mlm_head" + std::to_string(i), head[i].detach());
      torch::serialize::OutputArchive mlm_optim;
      mlm_optimizer->save(mlm_optim);
      archive.write("mlm_optimizer", mlm_optim);
    }
    const std::string tmp = path + ".tmp";
    archive.save_to(tmp);
    if (std::rename(tmp.c_str(), path.c_str()) != 0) throw TrainingError(path, "could not write checkpoint");
  }

  void restore(const std::string& path) {
    torch::serialize::InputArchive archive;
    archive.load_from(path);
    torch::Tensor cfg;
    archive.read("config", cfg);
    const std::string text = tensorText(cfg);
    if (text != config.toJson())
      throw TrainingError(path, "the checkpoint was made with another training config; remove it or use that config");
    // The same config on other data (or another standardizer) gives another vocabulary, and the
    // weights would not fit it.
    torch::Tensor vocabulary;
    if (!archive.try_read("tokenizer", vocabulary) || tensorText(vocabulary) != model->tokenizer().serialize())
      throw TrainingError(path,
                          "the checkpoint was made on other training data (its vocabulary differs); "
                          "remove it to train afresh");
    torch::Tensor s, b, g;
    archive.read("step", s);
    archive.read("batch_state", b);
    archive.read("generator", g);
    step = static_cast<int>(s.item<std::int64_t>());
    batch_rng = core::SplitMix64(static_cast<std::uint64_t>(b.item<std::int64_t>()));
    generator.set_state(g);
    torch::NoGradGuard no_grad;
    auto params = model->network()->parameters();
    for (std::size_t i = 0; i < params.size(); ++i) {
      torch::Tensor p, e;
      archive.read("param" + std::to_string(i), p);
      archive.read("ema" + std::to_string(i), e);
      params[i].copy_(p);
      ema[i].copy_(e);
    }
    torch::serialize::InputArchive optim;
    archive.read("optimizer", optim);
    optimizer->load(optim);
    if (mlm_head) {
      auto head = mlmHeadParameters();
      for (std::size_t i = 0; i < head.size(); ++i) {
        torch::Tensor p;
        archive.read("mlm_head" + std::to_string(i), p);
        head[i].copy_(p);
      }
      torch::serialize::InputArchive mlm_optim;
      archive.read("mlm_optimizer", mlm_optim);
      mlm_optimizer->load(mlm_optim);
    }
  }
};

Trainer::Trainer(TrainingConfig config, const synthetic::Dataset& train,
                 const std::function<void(const std::string&)>& log)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.config = std::move(config);
  auto say = [&](const std::string& s) {
    if (log) log(s);
  };
  if (train.horizon != m.config.shape.horizon)
    throw std::invalid_argument("trainer: the dataset's horizon differs from the config's");

  std::vector<std::string> texts;
  std::vector<std::int64_t> trajectory_of;
  for (const synthetic::Utterance& u : train.utterances) {
    if (u.paraphrase && !m.config.augmentation) continue;
    texts.push_back(u.text);
    trajectory_of.push_back(u.trajectory);
  }
  say("standardizing " + std::to_string(texts.size()) + " utterances");
  std::vector<text::StandardizedCommand> standardized = standardizeAll(texts, m.config.standardize);
  std::vector<text::StandardizedCommand> kept;
  std::vector<std::int64_t> kept_trajectory;
  for (std::size_t i = 0; i < standardized.size(); ++i)
    if (standardized[i].ok()) {
      kept.push_back(std::move(standardized[i]));
      kept_trajectory.push_back(trajectory_of[i]);
    }
  say("kept " + std::to_string(kept.size()) + " with a motion meaning");
  if (kept.empty()) throw std::invalid_argument("trainer: no utterance with a motion meaning");

  const TrainingExamples rows =
      buildExamples(train, kept, kept_trajectory,
                    {m.config.part_by_part, m.config.magnitude_floor, m.config.position_scale, m.config.bare_metres});
  if (m.config.part_by_part)
    say(std::to_string(rows.commands.size()) + " rows, " + std::to_string(rows.sequences_split) +
        " sequences learnt part by part, " + std::to_string(rows.sequences_skipped) +
        " utterances skipped (segments do not match steps)");
  if (rows.commands.empty()) throw std::invalid_argument("trainer: no utterance to learn from");

  text::TokenizerOptions token_options;
  token_options.max_length = m.config.max_tokens;
  text::Tokenizer tokenizer = text::Tokenizer::build(rows.commands, token_options);
  say("vocabulary of " + std::to_string(tokenizer.size()) + " tokens");

  model::ModelConfig model_config;
  model_config.shape = m.config.shape;
  model_config.position_scale = m.config.position_scale;
  model_config.time_step = train.time_step;
  model_config.standardize = m.config.standardize;
  model_config.part_by_part = m.config.part_by_part;
  model_config.magnitude_floor = m.config.magnitude_floor;
  model_config.bare_metres = m.config.bare_metres;
  model_config.v_prediction = m.config.v_prediction;
  model_config.provenance = "trained by dlm-train on synthetic::DatasetConfig::training(" +
                            std::to_string(m.config.dataset_seed) + "); config " +
                            json::parse(m.config.toJson()).dump();
  m.model = std::make_shared<model::DirectiveModel>(model_config, std::move(tokenizer), m.config.seed);
  m.model->network()->train();

  EncodedRows encoded = encodeRows(rows.commands, m.model->tokenizer(), static_cast<std::int64_t>(m.config.max_tokens));
  m.ids = std::move(encoded.ids);
  m.numeric = std::move(encoded.numeric);
  m.attention = std::move(encoded.attention);
  m.trajectory = torch::tensor(rows.trajectory, torch::kLong);
  std::vector<float> gain;
  for (double s : rows.scale) gain.push_back(float(1.0 / s));
  m.position_gain = torch::tensor(gain, torch::kFloat);
  m.features = m.model->toFeatures(rows.poses, 1.0);

  std::vector<double> ab;
  m.schedule = model::DiffusionSchedule(m.model->config().diffusion_steps);  // the T that sample() uses
  for (int t = 0; t < m.schedule.steps(); ++t) ab.push_back(m.schedule.alphaBar(t));
  m.alpha_bar = torch::tensor(ab, torch::kFloat);
  for (const auto& p : m.model->network()->parameters()) m.ema.push_back(p.detach().clone());
  m.optimizer = std::make_unique<torch::optim::AdamW>(
      m.model->network()->parameters(),
      torch::optim::AdamWOptions(m.config.learning_rate).weight_decay(m.config.weight_decay));
  if (m.config.mlm_steps > 0) {
    torch::manual_seed(m.config.seed ^ 0x313u);  // the head's initial weights, from the config's seed
    m.mlm_head = torch::nn::Linear(m.config.shape.width, m.model->tokenizer().size());
    m.mlm_optimizer = std::make_unique<torch::optim::AdamW>(
        m.encoderParameters(), torch::optim::AdamWOptions(m.config.learning_rate).weight_decay(m.config.weight_decay));
  }
  m.generator = at::detail::createCPUGenerator(m.config.seed ^ 0x5eed);
  m.batch_rng = core::SplitMix64(m.config.seed * 0x9e3779b97f4a7c15ull + 1);
  say("network of " + std::to_string(m.model->parameterCount()) + " parameters");
}

Trainer::~Trainer() = default;

void Trainer::setBatchThreads(int threads) {
  Impl& m = *impl_;
  if (threads < 1 || threads > m.config.batch)
    throw std::invalid_argument("trainer: batch threads must be between 1 and the batch size");
  m.replicas.clear();
  for (int k = 1; k < threads; ++k) {
    model::DlmNetwork replica(m.model->network()->shape());
    replica->train();
    m.replicas.push_back(replica);
  }
  m.syncReplicas();
}

int Trainer::run(const std::string& checkpoint, const std::function<void(const TrainingProgress&)>& progress) {
  Impl& m = *impl_;
  if (!checkpoint.empty() && std::ifstream(checkpoint).good()) m.restore(checkpoint);
  m.syncReplicas();
  const auto start = std::chrono::steady_clock::now();
  const int first = m.step;
  std::deque<float> recent;
  double recent_sum = 0;
  while (m.step < m.totalSteps()) {
    const bool pretraining = m.pretraining();
    const float loss = pretraining ? m.mlmStep() : m.trainStep();
    m.losses.push_back(loss);
    recent.push_back(loss);
    recent_sum += loss;
    if (recent.size() > 200) recent_sum -= recent.front(), recent.pop_front();
    const float shown = float(recent_sum / recent.size());
    if (pretraining != m.pretraining()) recent.clear(), recent_sum = 0;  // another loss from here on
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const bool out_of_time = m.config.max_minutes > 0 && elapsed > m.config.max_minutes * 60;
    if (!checkpoint.empty() && (m.step % m.config.checkpoint_every == 0 || m.step == m.totalSteps() || out_of_time))
      m.save(checkpoint);
    if (progress)
      progress({m.step, m.totalSteps(), shown, m.learningRate(), (m.step - first) / std::max(elapsed, 1e-9), elapsed,
                pretraining});
    if (out_of_time) break;
  }
  return m.step;
}

std::shared_ptr<model::DirectiveModel> Trainer::emaModel() const {
  const Impl& m = *impl_;
  torch::NoGradGuard no_grad;
  auto copy = std::make_shared<model::DirectiveModel>(m.model->config(), m.model->tokenizer());
  const auto params = copy->network()->parameters();
  for (std::size_t i = 0; i < params.size(); ++i) params[i].copy_(m.ema[i]);
  copy->network()->eval();
  return copy;
}

double Trainer::meanLossOfFirst(int n) const {
  const auto& l = impl_->losses;
  const int k = std::min<int>(n, l.size());
  return k ? std::accumulate(l.begin(), l.begin() + k, 0.0) / k : 0.0;
}

double Trainer::meanLossOfLast(int n) const {
  const auto& l = impl_->losses;
  const int k = std::min<int>(n, l.size());
  return k ? std::accumulate(l.end() - k, l.end(), 0.0) / k : 0.0;
}

}  // namespace s2t::dlm::training
