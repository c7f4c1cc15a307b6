#include "dlm/model/directive_model.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include <ATen/CPUGeneratorImpl.h>

#include "core/hash.h"
#include "dlm/model/diffusion_schedule.h"

namespace s2t::dlm::model {

using nlohmann::json;

namespace {

constexpr char kMagic[8] = {'S', '2', 'T', 'D', 'L', 'M', 'M', 'D'};
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kMaxFileBytes = 256u << 20;

// The checksum basis of model file version 1 (see core/hash.h).
constexpr std::uint64_t kModelChecksumBasis = 1469598103934665603ull;

std::uint64_t checksum(const char* data, std::size_t n) { return core::fnv1a(data, n, kModelChecksumBasis); }

json shapeToJson(const NetworkShape& s) {
  return {{"vocabulary", s.vocabulary}, {"max_tokens", s.max_tokens}, {"horizon", s.horizon},
          {"width", s.width},           {"heads", s.heads},           {"encoder_layers", s.encoder_layers},
          {"decoder_layers", s.decoder_layers}, {"feedforward", s.feedforward}, {"bag_of_words", s.bag_of_words}};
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

void validateShape(const NetworkShape& s, const std::string& where) {
  auto in = [](std::int64_t v, std::int64_t lo, std::int64_t hi) { return v >= lo && v <= hi; };
  if (!in(s.vocabulary, 6, 1 << 20) || !in(s.max_tokens, 4, 512) || !in(s.horizon, 2, 1024) ||
      !in(s.width, 8, 4096) || !in(s.heads, 1, 64) || s.width % s.heads != 0 || s.width % 2 != 0 ||
      !in(s.encoder_layers, 0, 64) || !in(s.decoder_layers, 1, 64) || !in(s.feedforward, 8, 1 << 16))
    throw ModelError(where, "the network shape is not a valid one");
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

double median(std::vector<double> v) {
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  if (v.size() % 2) return v[mid];
  return (v[mid] + *std::max_element(v.begin(), v.begin() + mid)) / 2.0;
}

/// The median of the samples' headings at pose i, taken as offsets from their
/// circular mean: a median, like the positions' (the mean heading of a few
/// early and a few late turners lies between them, where no driver is), and
/// still right across +-pi, where unwrapped headings of 3.1 and -3.1 would
/// have a median near 0.
double circularMedian(const std::vector<geometry::Path2>& trajectories, std::size_t i) {
  double c = 0, s = 0;
  for (const geometry::Path2& t : trajectories) {
    c += std::cos(t[i].theta);
    s += std::sin(t[i].theta);
  }
  const double mean = std::atan2(s, c);
  std::vector<double> offsets;
  for (const geometry::Path2& t : trajectories) offsets.push_back(geometry::wrapAngle(t[i].theta - mean));
  return mean + median(offsets);
}

}  // namespace

text::StandardizedCommand rawTokens(std::string_view text) {
  text::StandardizedCommand out;
  std::string word;
  std::vector<std::string> words;
  auto flush = [&] {
    if (word.empty()) return;
    char* end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    if (end && *end == '\0' && std::isdigit(static_cast<unsigned char>(word[0])) && std::isfinite(v)) {
      text::NumericSlot slot;
      slot.value = slot.spoken = v;
      out.slots.push_back(slot);
      words.push_back(text::Standardizer::kNumberToken);
    } else {
      words.push_back(word);
    }
    word.clear();
  };
  for (char c : text) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '.') word += static_cast<char>(std::tolower(u));
    else flush();
  }
  flush();
  for (const std::string& w : words) out.text += (out.text.empty() ? "" : " ") + w;
  out.segments = {out.text};
  out.status = words.empty() ? text::StandardizeStatus::kEmpty : text::StandardizeStatus::kOk;
  if (words.empty()) out.message = "no words";
  return out;
}

DirectiveModel::DirectiveModel(ModelConfig config, text::Tokenizer tokenizer, std::uint64_t seed)
    : config_(std::move(config)), tokenizer_(std::move(tokenizer)) {
  config_.shape.vocabulary = static_cast<std::int64_t>(tokenizer_.size());
  config_.shape.max_tokens = static_cast<std::int64_t>(tokenizer_.options().max_length);
  validateShape(config_.shape, "model");
  text::StandardizerOptions options;
  options.extra_vocabulary = tokenizer_.words();
  standardizer_ = text::Standardizer(options);
  torch::manual_seed(seed);
  network_ = DlmNetwork(config_.shape);
  network_->eval();
}

std::int64_t DirectiveModel::parameterCount() const {
  std::int64_t n = 0;
  for (const auto& p : network_->parameters()) n += p.numel();
  return n;
}

PreparedCommand DirectiveModel::prepare(std::string_view command) const {
  PreparedCommand out;
  const text::StandardizedCommand s = config_.standardize ? standardizer_.standardize(command) : rawTokens(command);
  out.canonical = s.text;
  out.message = s.message;
  out.ignored_words = s.unknown_words;
  switch (s.status) {
    case text::StandardizeStatus::kOk: out.status = MotionSamples::Status::kOk; break;
    case text::StandardizeStatus::kNotAMotion: out.status = MotionSamples::Status::kNotAMotion; break;
    case text::StandardizeStatus::kEmpty: out.status = MotionSamples::Status::kEmpty; break;
  }
  if (out.status == MotionSamples::Status::kOk) out.encoding = tokenizer_.encode(s);
  return out;
}

torch::Tensor DirectiveModel::toFeatures(const std::vector<geometry::Path2>& trajectories) const {
  const std::int64_t B = static_cast<std::int64_t>(trajectories.size()), H = config_.shape.horizon;
  torch::Tensor f = torch::empty({B, H, kPoseFeatures});
  auto a = f.accessor<float, 3>();
  const double s = config_.position_scale;
  for (std::int64_t b = 0; b < B; ++b) {
    if (static_cast<std::int64_t>(trajectories[b].size()) != H)
      throw std::invalid_argument("toFeatures: every trajectory must have H poses");
    for (std::int64_t i = 0; i < H; ++i) {
      const geometry::Pose2& p = trajectories[b][i];
      a[b][i][0] = static_cast<float>(p.x / s);
      a[b][i][1] = static_cast<float>(p.y / s);
      a[b][i][2] = static_cast<float>(std::cos(p.theta));
      a[b][i][3] = static_cast<float>(std::sin(p.theta));
    }
  }
  return f;
}

std::vector<geometry::Path2> DirectiveModel::fromFeatures(const torch::Tensor& features) const {
  const torch::Tensor f = features.to(torch::kFloat).contiguous();
  auto a = f.accessor<float, 3>();
  std::vector<geometry::Path2> out(f.size(0));
  const double s = config_.position_scale;
  for (std::int64_t b = 0; b < f.size(0); ++b) {
    double heading = 0.0;  // the origin faces forward; unwrap from there
    for (std::int64_t i = 0; i < f.size(1); ++i) {
      heading += geometry::wrapAngle(std::atan2(a[b][i][3], a[b][i][2]) - heading);
      out[b].push_back({a[b][i][0] * s, a[b][i][1] * s, heading});
    }
  }
  return out;
}

MotionSamples DirectiveModel::sample(std::string_view command, const SampleOptions& options) const {
  const PreparedCommand prepared = prepare(command);
  if (prepared.status != MotionSamples::Status::kOk) {
    MotionSamples out;
    out.status = prepared.status;
    out.message = prepared.message.empty() ? "the command has no motion meaning" : prepared.message;
    out.standardized = prepared.canonical;
    out.ignored_words = prepared.ignored_words;
    return out;
  }
  return samplePrepared(prepared, options);
}

MotionSamples DirectiveModel::samplePrepared(const PreparedCommand& command, const SampleOptions& o) const {
  if (command.status != MotionSamples::Status::kOk) throw std::invalid_argument("samplePrepared: not a motion");
  if (o.samples < 1 || o.samples > 4096) throw std::invalid_argument("samples must lie in [1, 4096]");
  const DiffusionSchedule schedule(config_.diffusion_steps);
  const std::vector<int> steps = schedule.samplingSteps(std::clamp(o.ddim_steps, 1, schedule.steps()));
  c10::InferenceMode guard;
  const text::Encoding& e = command.encoding;
  // Only the real tokens: padding would cost every denoising step's cross-attention.
  const std::int64_t L = static_cast<std::int64_t>(std::clamp<std::size_t>(e.length, 1, e.ids.size()));
  const torch::Tensor ids = torch::from_blob(const_cast<std::int64_t*>(e.ids.data()), {1, L}, torch::kLong).clone();
  const torch::Tensor numeric = torch::from_blob(const_cast<float*>(e.numeric.data()), {1, L}, torch::kFloat).clone();
  torch::Tensor attention = torch::empty({1, L}, torch::kLong);
  for (std::int64_t i = 0; i < L; ++i) attention[0][i] = e.attention[i];
  auto [memory, mask] = network_.ptr()->encode(ids, numeric, attention);
  const std::int64_t K = o.samples;
  memory = memory.expand({K, memory.size(1), memory.size(2)});
  mask = mask.expand({K, mask.size(1)});

  auto generator = at::detail::createCPUGenerator(o.seed);
  torch::Tensor x = torch::randn({K, config_.shape.horizon, kPoseFeatures}, generator);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const int t = steps[i], t_prev = i + 1 < steps.size() ? steps[i + 1] : -1;
    const torch::Tensor eps = network_.ptr()->predictNoise(x, torch::full({K}, t, torch::kLong), memory, mask);
    const double ab = schedule.alphaBar(t);
    // Clipping x0 keeps early, noisy predictions inside the data's range.
    const torch::Tensor x0 = ((x - std::sqrt(1 - ab) * eps) / std::sqrt(ab)).clamp(-3.0, 3.0);
    const DiffusionSchedule::Update u = schedule.ddimUpdate(t, t_prev, o.eta);
    x = u.signal * x0 + u.direction * eps;
    if (u.noise > 0 && t_prev >= 0) x = x + u.noise * torch::randn(x.sizes(), generator);
  }

  MotionSamples out;
  out.status = MotionSamples::Status::kOk;
  out.standardized = command.canonical;
  out.ignored_words = command.ignored_words;
  const std::vector<geometry::Path2> full = fromFeatures(x);
  out.consensus = consensusOf(full, &out.spread);
  for (const geometry::Path2& s : full) out.samples.push_back(o.atld ? atldCut(s, o.atld_options) : s);
  if (o.atld) {
    out.consensus = atldCut(out.consensus, o.atld_options);
    out.spread.resize(out.consensus.size());
  }
  return out;
}

geometry::Path2 consensusOf(const std::vector<geometry::Path2>& trajectories, std::vector<double>* spread) {
  geometry::Path2 out;
  if (trajectories.empty()) return out;
  const std::size_t H = trajectories.front().size();
  double heading = 0.0;
  for (std::size_t i = 0; i < H; ++i) {
    std::vector<double> xs, ys;
    for (const geometry::Path2& t : trajectories) {
      xs.push_back(t[i].x);
      ys.push_back(t[i].y);
    }
    heading += geometry::wrapAngle(circularMedian(trajectories, i) - heading);
    out.push_back({median(xs), median(ys), heading});
  }
  if (spread) {
    spread->assign(H, 0.0);
    for (std::size_t i = 0; i < H; ++i) {
      for (const geometry::Path2& t : trajectories) (*spread)[i] += std::pow(geometry::distance(t[i], out[i]), 2);
      (*spread)[i] = std::sqrt((*spread)[i] / trajectories.size());
    }
  }
  return out;
}

void DirectiveModel::save(const std::string& path) const {
  const json header = {{"shape", shapeToJson(config_.shape)},
                       {"diffusion_steps", config_.diffusion_steps},
                       {"position_scale", config_.position_scale},
                       {"time_step", config_.time_step},
                       {"standardize", config_.standardize},
                       {"provenance", config_.provenance},
                       {"tokenizer", tokenizer_.serialize()}};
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
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(path, "cannot open the model file (missing or unreadable)");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string data = buffer.str();
  if (data.size() > kMaxFileBytes) throw ModelError(path, "the file is too large to be a model");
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
    throw ModelError(path, "the file holds " + std::to_string(count) + " tensors, the network has " +
                     std::to_string(params.size()));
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
