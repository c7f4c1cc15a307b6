// The model file (format in directive_model.h): DirectiveModel::save() and
// DirectiveModel::load(). The bytes are checked (size, magic, version,
// checksum, header, every tensor's name and shape) before anything is built.

#include "dlm/model/src/model_file.h"

#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/bounded_read.h"
#include "core/hash.h"
#include "core/limits.h"
#include "dlm/model/directive_model.h"

namespace s2t::dlm::model {

using nlohmann::json;

namespace {

constexpr char kMagic[8] = {'S', '2', 'T', 'D', 'L', 'M', 'M', 'D'};
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kMaxFileBytes = core::limits::kMaxModelFileBytes;

std::uint64_t checksum(const char* data, std::size_t n) {
  return core::fnv1a(data, n, core::kModelFileBasis);
}

json shapeToJson(const NetworkShape& s) {
  return {{"vocabulary", s.vocabulary},
          {"max_tokens", s.max_tokens},
          {"horizon", s.horizon},
          {"width", s.width},
          {"heads", s.heads},
          {"encoder_layers", s.encoder_layers},
          {"decoder_layers", s.decoder_layers},
          {"feedforward", s.feedforward},
          {"bag_of_words", s.bag_of_words}};
}

NetworkShape shapeFromJson(const json& j) {
  NetworkShape s;
  s.vocabulary = j.at("vocabulary");
  s.max_tokens = j.at("max_tokens");
  s.horizon = j.at("horizon");
  s.width = j.at("width");
  s.heads = j.at("heads");
  s.encoder_layers = j.at("encoder_layers");
  s.decoder_layers = j.at("decoder_layers");
  s.feedforward = j.at("feedforward");
  s.bag_of_words = j.at("bag_of_words");
  return s;
}

/// Little-endian primitive writer/reader over a byte string.
struct Bytes {
  std::string data;
  template <typename T>
  void put(T v) {
    data.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
};

class Reader {
 public:
  Reader(const std::string& data, std::string source) : data_(data), source_(std::move(source)) {}
  template <typename T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string bytes(std::size_t n) {
    need(n);
    std::string s = data_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  void need(std::size_t n) const {
    if (pos_ + n > data_.size()) throw ModelError(source_, "the model file is truncated");
  }
  std::size_t position() const { return pos_; }

 private:
  const std::string& data_;
  std::string source_;
  std::size_t pos_ = 0;
};

}  // namespace

void validateShape(const NetworkShape& s, const std::string& where) {
  auto in = [](std::int64_t v, std::int64_t lo, std::int64_t hi) { return v >= lo && v <= hi; };
  if (!in(s.vocabulary, 6, 1 << 20) || !in(s.max_tokens, 4, 512) || !in(s.horizon, 2, 1024) || !in(s.width, 8, 4096) ||
      !in(s.heads, 1, 64) || s.width % s.heads != 0 || s.width % 2 != 0 || !in(s.encoder_layers, 0, 64) ||
      !in(s.decoder_layers, 1, 64) || !in(s.feedforward, 8, 1 << 16))
    throw ModelError(where, "the network shape is not a valid one");
}

void DirectiveModel::save(const std::string& path) const {
  json header = {{"shape", shapeToJson(config_.shape)},      {"diffusion_steps", config_.diffusion_steps},
                 {"position_scale", config_.position_scale}, {"time_step", config_.time_step},
                 {"standardize", config_.standardize},       {"provenance", config_.provenance},
                 {"tokenizer", tokenizer_.serialize()}};
  // Written only for the part-by-part representation, so that a model of the fixed-scale one
  // keeps its bytes (and its checksum) when it is saved again.
  if (config_.part_by_part) {
    header["part_by_part"] = true;
    header["magnitude_floor"] = config_.magnitude_floor;
    if (config_.bare_metres) header["bare_metres"] = true;
  }
  if (config_.v_prediction) header["prediction"] = "v";
  Bytes b;
  b.data.append(kMagic, sizeof(kMagic));
  b.put<std::uint32_t>(kVersion);
  const std::string text = header.dump();
  b.put<std::uint32_t>(static_cast<std::uint32_t>(text.size()));
  b.data += text;
  const auto params = network_->named_parameters(true);
  b.put<std::uint32_t>(static_cast<std::uint32_t>(params.size()));
  for (const auto& item : params) {
    const torch::Tensor t = item.value().detach().to(torch::kFloat).contiguous();
    b.put<std::uint16_t>(static_cast<std::uint16_t>(item.key().size()));
    b.data += item.key();
    b.put<std::uint8_t>(static_cast<std::uint8_t>(t.dim()));
    for (std::int64_t d : t.sizes()) b.put<std::int64_t>(d);
    b.data.append(reinterpret_cast<const char*>(t.data_ptr<float>()), t.numel() * sizeof(float));
  }
  b.put<std::uint64_t>(checksum(b.data.data(), b.data.size()));
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out.write(b.data.data(), static_cast<std::streamsize>(b.data.size()));
    if (!out) throw ModelError(path, "could not write the model file");
  }
  // Write-then-rename: a crash mid-write never leaves a half model under the real name.
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw ModelError(path, "could not move the model file into place");
}

std::shared_ptr<DirectiveModel> DirectiveModel::load(const std::string& path) {
  // Bounded: an endless stream (/dev/zero) is refused after kMaxFileBytes, not read to exhaustion.
  std::string data;
  const core::ReadOutcome outcome = core::readBounded(path, kMaxFileBytes, data);
  if (outcome == core::ReadOutcome::kCannotOpen)
    throw ModelError(path, "cannot open the model file (missing, unreadable or a directory)");
  if (outcome == core::ReadOutcome::kTooLarge)
    throw ModelError(path, "the file is too large to be a model (over " + std::to_string(kMaxFileBytes) + " bytes)");
  if (outcome != core::ReadOutcome::kOk) throw ModelError(path, "read error");
  return fromBytes(data, path);
}

std::shared_ptr<DirectiveModel> DirectiveModel::fromBytes(const std::string& data, const std::string& path) {
  if (data.size() > kMaxFileBytes)
    throw ModelError(path, "the file is too large to be a model (over " + std::to_string(kMaxFileBytes) + " bytes)");
  if (data.size() < sizeof(kMagic) + 4 || std::memcmp(data.data(), kMagic, sizeof(kMagic)) != 0)
    throw ModelError(path, "not a DLM model file (wrong magic)");
  if (data.size() < sizeof(kMagic) + 12) throw ModelError(path, "the model file is truncated");
  std::uint64_t stored;
  std::memcpy(&stored, data.data() + data.size() - 8, 8);
  Reader r(data, path);
  r.bytes(sizeof(kMagic));
  const auto version = r.get<std::uint32_t>();
  if (version != kVersion)
    throw ModelError(path, "model file version " + std::to_string(version) + "; this build reads version " +
                               std::to_string(kVersion));
  if (checksum(data.data(), data.size() - 8) != stored)
    throw ModelError(path, "the model file is corrupt or truncated (checksum mismatch)");

  ModelConfig config;
  std::shared_ptr<DirectiveModel> model;
  try {
    const json header = json::parse(r.bytes(r.get<std::uint32_t>()));
    config.shape = shapeFromJson(header.at("shape"));
    config.diffusion_steps = header.at("diffusion_steps");
    config.position_scale = header.at("position_scale");
    config.time_step = header.at("time_step");
    config.standardize = header.at("standardize");
    config.provenance = header.at("provenance");
    config.part_by_part = header.value("part_by_part", false);
    config.magnitude_floor = header.value("magnitude_floor", 0.0);
    config.bare_metres = header.value("bare_metres", false);
    const std::string prediction = header.value("prediction", std::string("epsilon"));
    if (prediction != "epsilon" && prediction != "v")
      throw ModelError(path, "prediction must be \"epsilon\" or \"v\", not \"" + prediction + "\"");
    config.v_prediction = prediction == "v";
    if (config.part_by_part && !(config.magnitude_floor > 0 && config.magnitude_floor < 1000))
      throw ModelError(path, "magnitude_floor must be a positive number of metres");
    validateShape(config.shape, path);
    text::Tokenizer tokenizer = text::Tokenizer::deserialize(header.at("tokenizer").get<std::string>(), path);
    if (static_cast<std::int64_t>(tokenizer.size()) != config.shape.vocabulary)
      throw ModelError(path, "the vocabulary does not match the network shape");
    model = std::make_shared<DirectiveModel>(config, std::move(tokenizer));
  } catch (const json::exception& e) {
    throw ModelError(path, "bad model header: " + std::string(e.what()).substr(0, 160));
  } catch (const ModelError&) {
    throw;
  } catch (const std::exception& e) {
    throw ModelError(path, e.what());
  }

  auto params = model->network_->named_parameters(true);
  const auto count = r.get<std::uint32_t>();
  if (count != params.size())
    throw ModelError(
        path, "the file holds " + std::to_string(count) + " tensors, the network has " + std::to_string(params.size()));
  torch::NoGradGuard no_grad;
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::string name = r.bytes(r.get<std::uint16_t>());
    torch::Tensor* target = params.find(name);
    if (!target) throw ModelError(path, "unknown tensor '" + name + "' for this network");
    std::vector<std::int64_t> dims(r.get<std::uint8_t>());
    for (auto& d : dims) d = r.get<std::int64_t>();
    if (torch::IntArrayRef(dims) != target->sizes())
      throw ModelError(path, "tensor '" + name + "' has the wrong shape for this network");
    const std::string raw = r.bytes(static_cast<std::size_t>(target->numel()) * sizeof(float));
    target->copy_(torch::from_blob(const_cast<char*>(raw.data()), target->sizes(), torch::kFloat));
  }
  if (r.position() != data.size() - 8) throw ModelError(path, "unexpected bytes after the tensors");
  return model;
}

}  // namespace s2t::dlm::model
