#include "dlm/training/src/training_examples.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <thread>
#include <unordered_map>
#include <utility>

#include "core/random.h"
#include "dlm/model/command_parts.h"
#include "dlm/model/directive_model.h"
#include "dlm/synthetic/demonstrator.h"
#include "dlm/synthetic/driver.h"

namespace s2t::dlm::training {
namespace {

// The dataset's driver of a trajectory, looked up by name in the fixed catalogs.
const synthetic::DriverStyle& driverOf(const synthetic::Dataset& ds, std::size_t trajectory) {
  static const std::vector<synthetic::DriverStyle> all = [] {
    std::vector<synthetic::DriverStyle> v = synthetic::trainingDrivers();
    for (const auto& d : synthetic::testDrivers()) v.push_back(d);
    return v;
  }();
  const std::string& name = ds.drivers.at(ds.sessions.at(ds.trajectories.at(trajectory).session).driver);
  for (const auto& d : all)
    if (d.name == name) return d;
  throw std::invalid_argument("training examples: the dataset names an unknown driver '" + name + "'");
}

class Builder {
 public:
  Builder(const synthetic::Dataset& ds, const ExampleSettings& s) : ds_(ds), settings_(s) {
    for (const auto& t : ds.trajectories) out_.poses.push_back(t.poses);
  }

  void add(const text::StandardizedCommand& command, std::int64_t trajectory) {
    if (!settings_.part_by_part) return row(command, trajectory, settings_.position_scale);
    const auto& steps = ds_.trajectories.at(std::size_t(trajectory)).directive.steps;
    const std::vector<text::StandardizedCommand> parts = model::splitParts(command);
    if (parts.size() != steps.size()) {
      out_.sequences_skipped += 1;
      return;
    }
    if (parts.size() == 1)
      return row(parts[0], trajectory, model::partScale(parts[0], settings_.magnitude_floor, settings_.bare_metres));
    out_.sequences_split += 1;
    for (std::size_t p = 0; p < parts.size(); ++p)
      row(parts[p], partDemo(std::size_t(trajectory), p),
          model::partScale(parts[p], settings_.magnitude_floor, settings_.bare_metres));
  }

  TrainingExamples take() { return std::move(out_); }

 private:
  void row(const text::StandardizedCommand& c, std::int64_t trajectory, double scale) {
    out_.commands.push_back(c);
    out_.trajectory.push_back(trajectory);
    out_.scale.push_back(scale);
  }

  // Index in out_.poses of step `part` of a trajectory demonstrated alone, made once.
  std::int64_t partDemo(std::size_t trajectory, std::size_t part) {
    const auto key = std::make_pair(trajectory, part);
    const auto found = made_.find(key);
    if (found != made_.end()) return found->second;
    const synthetic::Directive alone(ds_.trajectories[trajectory].directive.steps[part]);
    synthetic::DemoConfig base;
    base.horizon = ds_.horizon;
    base.time_step = ds_.time_step;
    const std::uint64_t seed = core::SplitMix64(ds_.seed ^ (trajectory * 8 + part) * 0x9E3779B97F4A7C15ull).next();
    const synthetic::Demonstration demo =
        synthetic::demonstrate(alone, driverOf(ds_, trajectory), seed, synthetic::demoConfigFor(alone, base));
    out_.poses.push_back(demo.poses);
    const std::int64_t index = std::int64_t(out_.poses.size()) - 1;
    made_.emplace(key, index);
    return index;
  }

  const synthetic::Dataset& ds_;
  ExampleSettings settings_;
  TrainingExamples out_;
  std::map<std::pair<std::size_t, std::size_t>, std::int64_t> made_;
};

}  // namespace

TrainingExamples buildExamples(const synthetic::Dataset& dataset,
                               const std::vector<text::StandardizedCommand>& utterances,
                               const std::vector<std::int64_t>& trajectory_of, const ExampleSettings& settings) {
  if (utterances.size() != trajectory_of.size())
    throw std::invalid_argument("training examples: one trajectory per utterance");
  Builder b(dataset, settings);
  for (std::size_t i = 0; i < utterances.size(); ++i) b.add(utterances[i], trajectory_of[i]);
  return b.take();
}

std::vector<text::StandardizedCommand> standardizeAll(const std::vector<std::string>& texts, bool standardize) {
  std::unordered_map<std::string, std::size_t> first;
  std::vector<std::size_t> unique;
  for (std::size_t i = 0; i < texts.size(); ++i)
    if (first.emplace(texts[i], i).second) unique.push_back(i);
  std::vector<text::StandardizedCommand> done(texts.size());
  const text::Standardizer standardizer;
  const unsigned workers = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (unsigned w = 0; w < workers; ++w)
    pool.emplace_back([&, w] {
      for (std::size_t u = w; u < unique.size(); u += workers) {
        const std::string& text = texts[unique[u]];
        done[unique[u]] = standardize ? standardizer.standardize(text) : model::rawTokens(text);
      }
    });
  for (std::thread& t : pool) t.join();
  for (std::size_t i = 0; i < texts.size(); ++i) done[i] = done[first.at(texts[i])];
  return done;
}

EncodedRows encodeRows(const std::vector<text::StandardizedCommand>& commands, const text::Tokenizer& tokenizer,
                       std::int64_t max_tokens) {
  const std::int64_t n = static_cast<std::int64_t>(commands.size()), l = max_tokens;
  EncodedRows r{torch::empty({n, l}, torch::kLong), torch::empty({n, l}, torch::kFloat),
                torch::empty({n, l}, torch::kLong)};
  auto ids = r.ids.accessor<std::int64_t, 2>();
  auto numeric = r.numeric.accessor<float, 2>();
  auto attention = r.attention.accessor<std::int64_t, 2>();
  for (std::int64_t i = 0; i < n; ++i) {
    const text::Encoding e = tokenizer.encode(commands[static_cast<std::size_t>(i)]);
    for (std::int64_t j = 0; j < l; ++j) {
      ids[i][j] = e.ids[j];
      numeric[i][j] = e.numeric[j];
      attention[i][j] = e.attention[j];
    }
  }
  return r;
}

}  // namespace s2t::dlm::training
