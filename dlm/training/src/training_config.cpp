#include "dlm/training/training_config.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

namespace s2t::dlm::training {

using nlohmann::json;

namespace {

// A key's value, or the fallback when the file leaves it out; `seen` collects the keys read, so
// that the caller can refuse the ones it does not know.
template <typename T>
T take(const json& j, const std::string& key, T fallback, std::set<std::string>& seen) {
  seen.insert(key);
  return j.contains(key) ? j.at(key).get<T>() : fallback;
}

}  // namespace

TrainingConfig TrainingConfig::fromJson(const std::string& text, const std::string& source) {
  TrainingConfig c;
  try {
    const json j = json::parse(text);
    if (!j.is_object()) throw std::runtime_error("expected a JSON object");
    std::set<std::string> seen;
    c.seed = take(j, "seed", c.seed, seen);
    c.dataset_seed = take(j, "dataset_seed", c.dataset_seed, seen);
    c.steps = take(j, "steps", c.steps, seen);
    c.batch = take(j, "batch", c.batch, seen);
    c.learning_rate = take(j, "learning_rate", c.learning_rate, seen);
    c.warmup = take(j, "warmup", c.warmup, seen);
    c.weight_decay = take(j, "weight_decay", c.weight_decay, seen);
    c.ema = take(j, "ema", c.ema, seen);
    c.checkpoint_every = take(j, "checkpoint_every", c.checkpoint_every, seen);
    c.max_minutes = take(j, "max_minutes", c.max_minutes, seen);
    c.standardize = take(j, "standardize", c.standardize, seen);
    c.augmentation = take(j, "augmentation", c.augmentation, seen);
    c.max_tokens = take(j, "max_tokens", c.max_tokens, seen);
    c.position_scale = take(j, "position_scale", c.position_scale, seen);
    c.shape.width = take(j, "width", c.shape.width, seen);
    c.shape.heads = take(j, "heads", c.shape.heads, seen);
    c.shape.encoder_layers = take(j, "encoder_layers", c.shape.encoder_layers, seen);
    c.shape.decoder_layers = take(j, "decoder_layers", c.shape.decoder_layers, seen);
    c.shape.feedforward = take(j, "feedforward", c.shape.feedforward, seen);
    c.shape.bag_of_words = take(j, "bag_of_words", c.shape.bag_of_words, seen);
    c.shape.horizon = take(j, "horizon", c.shape.horizon, seen);
    c.mlm_steps = take(j, "mlm_steps", c.mlm_steps, seen);
    c.mlm_mask_fraction = take(j, "mlm_mask_fraction", c.mlm_mask_fraction, seen);
    c.part_by_part = take(j, "part_by_part", c.part_by_part, seen);
    c.magnitude_floor = take(j, "magnitude_floor", c.magnitude_floor, seen);
    c.bare_metres = take(j, "bare_metres", c.bare_metres, seen);
    c.v_prediction = take(j, "v_prediction", c.v_prediction, seen);
    c.unknown_replace = take(j, "unknown_replace", c.unknown_replace, seen);
    c.unknown_insert = take(j, "unknown_insert", c.unknown_insert, seen);
    c.word_dropout = take(j, "word_dropout", c.word_dropout, seen);
    for (const auto& item : j.items())
      if (!seen.count(item.key())) throw std::runtime_error("'" + item.key() + "' is not a known key");
  } catch (const json::exception& e) {
    throw TrainingError(source, e.what());
  } catch (const std::runtime_error& e) {
    throw TrainingError(source, e.what());
  }
  if (c.steps < 1 || c.batch < 1 || c.warmup < 0 || !(c.learning_rate > 0) || c.ema < 0 || c.ema >= 1 ||
      c.checkpoint_every < 1 || !(c.position_scale > 0))
    throw TrainingError(source,
                        "steps, batch, checkpoint_every must be >= 1, learning_rate and "
                        "position_scale positive, ema in [0, 1)");
  if (c.mlm_steps < 0 || !(c.mlm_mask_fraction > 0 && c.mlm_mask_fraction < 1))
    throw TrainingError(source, "mlm_steps must be >= 0 and mlm_mask_fraction in (0, 1)");
  if (!(c.magnitude_floor > 0) || !(c.unknown_replace >= 0 && c.unknown_replace < 1) ||
      !(c.unknown_insert >= 0 && c.unknown_insert <= 1) || !(c.word_dropout >= 0 && c.word_dropout <= 1))
    throw TrainingError(source,
                        "magnitude_floor must be positive, unknown_replace in [0, 1), unknown_insert and "
                        "word_dropout in [0, 1]");
  if (c.mlm_steps > 0 && c.shape.bag_of_words)
    throw TrainingError(source, "mlm_steps needs the encoder; the bag-of-words ablation has none");
  return c;
}

TrainingConfig TrainingConfig::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw TrainingError(path, "cannot open the training config");
  std::ostringstream s;
  s << in.rdbuf();
  return fromJson(s.str(), path);
}

std::string TrainingConfig::toJson() const {
  json j{{"seed", seed},
         {"dataset_seed", dataset_seed},
         {"steps", steps},
         {"batch", batch},
         {"learning_rate", learning_rate},
         {"warmup", warmup},
         {"weight_decay", weight_decay},
         {"ema", ema},
         {"checkpoint_every", checkpoint_every},
         {"max_minutes", max_minutes},
         {"standardize", standardize},
         {"augmentation", augmentation},
         {"max_tokens", max_tokens},
         {"position_scale", position_scale},
         {"width", shape.width},
         {"heads", shape.heads},
         {"encoder_layers", shape.encoder_layers},
         {"decoder_layers", shape.decoder_layers},
         {"feedforward", shape.feedforward},
         {"bag_of_words", shape.bag_of_words},
         {"horizon", shape.horizon}};
  // Only when used, so that configs (and checkpoints) from before pretraining existed still match.
  if (mlm_steps > 0) {
    j["mlm_steps"] = mlm_steps;
    j["mlm_mask_fraction"] = mlm_mask_fraction;
  }
  if (part_by_part) {
    j["part_by_part"] = true;
    j["magnitude_floor"] = magnitude_floor;
    if (bare_metres) j["bare_metres"] = true;
  }
  if (v_prediction) j["v_prediction"] = true;
  if (unknown_replace > 0 || unknown_insert > 0) {
    j["unknown_replace"] = unknown_replace;
    j["unknown_insert"] = unknown_insert;
  }
  if (word_dropout > 0) j["word_dropout"] = word_dropout;
  return j.dump(2);
}

}  // namespace s2t::dlm::training
