#include "dlm/model/directive_model.h"

#include <ATen/CPUGeneratorImpl.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "dlm/model/command_limits.h"
#include "dlm/model/command_parts.h"
#include "dlm/model/denoiser.h"
#include "dlm/model/diffusion_schedule.h"
#include "dlm/model/src/helper_threads.h"
#include "dlm/model/src/model_file.h"

namespace s2t::dlm::model {

using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

/// The time since `since` (ms), and `since` moved to now: one stage's share of a call.
double lap(Clock::time_point& since) {
  const Clock::time_point now = Clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - since).count();
  since = now;
  return ms;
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
    if (std::isalnum(u) || c == '.')
      word += static_cast<char>(std::tolower(u));
    else
      flush();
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
  for (const text::WordChange& c : s.changes)
    if (c.method != text::WordChange::Method::kCanonical && c.method != text::WordChange::Method::kLemma)
      out.mapped_words.push_back(c.from + " -> " + c.to);
  switch (s.status) {
    case text::StandardizeStatus::kOk:
      out.status = MotionSamples::Status::kOk;
      break;
    case text::StandardizeStatus::kNotAMotion:
      out.status = MotionSamples::Status::kNotAMotion;
      break;
    case text::StandardizeStatus::kEmpty:
      out.status = MotionSamples::Status::kEmpty;
      break;
    case text::StandardizeStatus::kUnplacedGoal:
      out.status = MotionSamples::Status::kUnplacedGoal;
      break;
  }
  if (s.truncated)
    out.warnings.push_back("command: cut at the standardizer's limit (" +
                           std::to_string(standardizer_.options().max_chars) + " bytes, " +
                           std::to_string(standardizer_.options().max_words) + " words): the rest was not read");
  if (out.status != MotionSamples::Status::kOk) return out;
  auto refuse = [&out](std::string why) {
    out.status = MotionSamples::Status::kOutOfRange;
    out.message = std::move(why);
    return out;
  };
  if (auto problem = notANumberProblem(command)) return refuse(*problem);
  if (auto problem = magnitudeProblem(s)) return refuse(*problem);
  if (!config_.part_by_part) {
    out.parts.push_back({s.text, tokenizer_.encode(s), config_.position_scale});
  } else {
    for (const text::StandardizedCommand& part : splitParts(s))
      out.parts.push_back(
          {part.text, tokenizer_.encode(part), partScale(part, config_.magnitude_floor, config_.bare_metres)});
    if (out.parts.empty()) out.parts.push_back({s.text, tokenizer_.encode(s), config_.magnitude_floor});
  }
  for (std::size_t i = 0; i < out.parts.size(); ++i)
    if (out.parts[i].encoding.truncated)
      out.warnings.push_back("command: part " + std::to_string(i + 1) + " (\"" + out.parts[i].canonical +
                             "\") was cut at the tokenizer's " + std::to_string(tokenizer_.options().max_length) +
                             " tokens: its end was not read");
  return out;
}

torch::Tensor DirectiveModel::toFeatures(const std::vector<geometry::Path2>& trajectories, double scale) const {
  const std::int64_t B = static_cast<std::int64_t>(trajectories.size()), H = config_.shape.horizon;
  torch::Tensor f = torch::empty({B, H, kPoseFeatures});
  auto a = f.accessor<float, 3>();
  const double s = scale > 0 ? scale : config_.position_scale;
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

std::vector<geometry::Path2> DirectiveModel::fromFeatures(const torch::Tensor& features, double scale) const {
  const torch::Tensor f = features.to(torch::kFloat).contiguous();
  auto a = f.accessor<float, 3>();
  std::vector<geometry::Path2> out(f.size(0));
  const double s = scale > 0 ? scale : config_.position_scale;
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
  const Clock::time_point start = Clock::now();
  const PreparedCommand prepared = prepare(command);
  const double prepare_ms = msSince(start);
  if (prepared.status != MotionSamples::Status::kOk) {
    MotionSamples out;
    out.status = prepared.status;
    out.message = prepared.message.empty() ? "the command has no motion meaning" : prepared.message;
    out.standardized = prepared.canonical;
    out.ignored_words = prepared.ignored_words;
    out.mapped_words = prepared.mapped_words;
    out.warnings = prepared.warnings;
    return out;
  }
  MotionSamples out = samplePrepared(prepared, options);
  out.warnings = prepared.warnings;
  out.timings.prepare_ms = prepare_ms;
  out.timings.total_ms = msSince(start);
  return out;
}

namespace {

/// The memory (1, L, d) and its mask of one part's real tokens: padding would cost every
/// denoising step's cross-attention.
std::pair<torch::Tensor, torch::Tensor> encodePart(DlmNetworkImpl& network, const text::Encoding& e) {
  const std::int64_t L = static_cast<std::int64_t>(std::clamp<std::size_t>(e.length, 1, e.ids.size()));
  const torch::Tensor ids = torch::from_blob(const_cast<std::int64_t*>(e.ids.data()), {1, L}, torch::kLong).clone();
  const torch::Tensor numeric = torch::from_blob(const_cast<float*>(e.numeric.data()), {1, L}, torch::kFloat).clone();
  torch::Tensor attention = torch::empty({1, L}, torch::kLong);
  for (std::int64_t i = 0; i < L; ++i) attention[0][i] = e.attention[i];
  return network.encode(ids, numeric, attention);
}

/// One DDIM update of `x` in place: the reference loop's arithmetic (referenceLoop()) in one pass
/// over the floats, so the same up to float rounding; `noise` (when defined) the step's fresh
/// noise. All three contiguous, of one shape.
void ddimUpdateInPlace(torch::Tensor& x, const torch::Tensor& eps, double alpha_bar, const DiffusionSchedule::Update& u,
                       const torch::Tensor& noise, double noise_scale) {
  float* xs = x.data_ptr<float>();
  const float* es = eps.data_ptr<float>();
  const float* ns = noise.defined() ? noise.data_ptr<float>() : nullptr;
  const auto from_eps = static_cast<float>(std::sqrt(1 - alpha_bar)),
             to_x0 = static_cast<float>(1 / std::sqrt(alpha_bar));
  const auto signal = static_cast<float>(u.signal), direction = static_cast<float>(u.direction),
             scale = static_cast<float>(noise_scale);
  for (std::int64_t i = 0, n = x.numel(); i < n; ++i) {
    // Clipping x0 keeps early, noisy predictions inside the data's range.
    const float x0 = std::clamp((xs[i] - from_eps * es[i]) * to_x0, -3.0f, 3.0f);
    xs[i] = direction * es[i] + signal * x0 + (ns ? scale * ns[i] : 0.0f);
  }
}

/// The network's output as the noise it predicts: itself, or, from v (ModelConfig::v_prediction),
/// eps = sqrt(1 - ab) x + sqrt(ab) v, written into `buffer` (x's shape).
const torch::Tensor& asNoise(const torch::Tensor& out, const torch::Tensor& x, double alpha_bar, bool v,
                             torch::Tensor& buffer) {
  if (!v) return out;
  at::mul_out(buffer, x, std::sqrt(1 - alpha_bar));
  buffer.add_(out, std::sqrt(alpha_bar));
  return buffer;
}

/// What the DDIM loop of one part needs besides the network: its steps, the options, the random
/// stream, and where its stages' times go.
struct DdimLoop {
  const DiffusionSchedule& schedule;
  const std::vector<int>& steps;
  const SampleOptions& options;
  bool v_prediction;  ///< the network predicts v, not the noise
  at::Generator& generator;
  SampleTimings& time;
  Clock::time_point& clock;

  DiffusionSchedule::Update update(std::size_t i) const {
    return schedule.ddimUpdate(steps[i], i + 1 < steps.size() ? steps[i + 1] : -1, options.eta);
  }
  std::optional<double> noiseScale(std::size_t i) const {
    if (update(i).noise > 0 && i + 1 < steps.size()) return options.temperature * update(i).noise;
    return std::nullopt;
  }
};

/// Standard normal noise of `sizes` (K first), in antithetic pairs when asked
/// (SampleOptions::antithetic): the first K - K/2 rows drawn, the last K/2 the negated first.
torch::Tensor gaussian(torch::IntArrayRef sizes, at::Generator& generator, bool antithetic) {
  if (!antithetic || sizes[0] < 2) return torch::randn(sizes, generator);
  std::vector<std::int64_t> drawn(sizes.begin(), sizes.end());
  const std::int64_t pairs = sizes[0] / 2;
  drawn[0] = sizes[0] - pairs;
  const torch::Tensor first = torch::randn(drawn, generator);
  return torch::cat({first, -first.narrow(0, 0, pairs)}, 0).contiguous();
}

/// The loop's fresh noise drawn up front, in the order the reference loop draws it (so the same
/// numbers): per step (K, H, 4), undefined where the step adds none.
std::vector<torch::Tensor> drawNoise(const DdimLoop& loop, torch::IntArrayRef sizes) {
  std::vector<torch::Tensor> noise(loop.steps.size());
  for (std::size_t i = 0; i < loop.steps.size(); ++i)
    if (loop.noiseScale(i)) noise[i] = gaussian(sizes, loop.generator, loop.options.antithetic);
  return noise;
}

/// The fast loop on samples [first, first + K') of the part, `x` (K', H, 4) a view of them.
void denoiseSamples(Denoiser& denoiser, const DdimLoop& loop, const std::vector<torch::Tensor>& noise, torch::Tensor x,
                    std::int64_t first, SampleTimings& time, Clock::time_point& clock) {
  const std::int64_t count = x.size(0);
  torch::Tensor noise_of_v = torch::empty_like(x);
  for (std::size_t i = 0; i < loop.steps.size(); ++i) {
    const double ab = loop.schedule.alphaBar(loop.steps[i]);
    const torch::Tensor& eps = asNoise(denoiser.predictNoise(x, i), x, ab, loop.v_prediction, noise_of_v);
    time.step_ms[i] += lap(clock);
    const torch::Tensor step_noise = noise[i].defined() ? noise[i].narrow(0, first, count) : torch::Tensor();
    ddimUpdateInPlace(x, eps, ab, loop.update(i), step_noise, loop.noiseScale(i).value_or(0.0));
    time.update_ms += lap(clock);
  }
}

/// The loop on the fast path: the noise predictor of dlm/model/denoiser.h, updates in place, the
/// K samples split over SampleOptions::threads threads (they are independent given the noise,
/// which is drawn here first, and share the predictor's weights, prepared once): the calling one
/// and helpers that stay (src/helper_threads.h). The calling thread takes the first share and
/// times its stages.
void fastLoop(DlmNetworkImpl& network, const torch::Tensor& memory, const torch::Tensor& mask, const DdimLoop& loop,
              torch::Tensor& x) {
  const std::vector<torch::Tensor> noise = drawNoise(loop, x.sizes());
  loop.time.update_ms += lap(loop.clock);
  const auto count = std::clamp<std::int64_t>(loop.options.threads, 1, x.size(0));
  const std::vector<torch::Tensor> shares = x.chunk(count, 0);  // views: the updates land in x
  std::vector<Denoiser> denoisers;
  denoisers.reserve(shares.size());  // the others refer to the first while they are made
  denoisers.emplace_back(network, memory, mask, loop.steps, shares.front().size(0));
  for (std::size_t w = 1; w < shares.size(); ++w) denoisers.emplace_back(denoisers.front(), shares[w].size(0));
  loop.time.setup_ms += lap(loop.clock);
  std::vector<std::function<void()>> jobs;
  jobs.emplace_back([&] { denoiseSamples(denoisers.front(), loop, noise, shares.front(), 0, loop.time, loop.clock); });
  std::int64_t first = shares.front().size(0);
  for (std::size_t w = 1; w < shares.size(); ++w) {
    jobs.emplace_back([&, w, first] {
      c10::InferenceMode guard;  // thread-local, like samplePart()'s
      SampleTimings untimed;
      untimed.step_ms.resize(loop.steps.size());
      Clock::time_point clock = Clock::now();
      denoiseSamples(denoisers[w], loop, noise, shares[w], first, untimed, clock);
    });
    first += shares[w].size(0);
  }
  HelperThreads::forThisThread().run(jobs);
  loop.time.wait_ms += lap(loop.clock);
}

/// The loop as training's forward computes it: the network's predictNoise() on K copies of the
/// memory at every step. The fast path's reference (SampleOptions::path).
void referenceLoop(DlmNetworkImpl& network, const torch::Tensor& memory, const torch::Tensor& mask,
                   const DdimLoop& loop, torch::Tensor& x) {
  const std::int64_t K = x.size(0);
  const torch::Tensor memories = memory.expand({K, memory.size(1), memory.size(2)});
  const torch::Tensor masks = mask.expand({K, mask.size(1)});
  for (std::size_t i = 0; i < loop.steps.size(); ++i) {
    const int t = loop.steps[i];
    const torch::Tensor out = network.predictNoise(x, torch::full({K}, t, torch::kLong), memories, masks);
    const double ab = loop.schedule.alphaBar(t);
    const torch::Tensor eps = loop.v_prediction ? std::sqrt(1 - ab) * x + std::sqrt(ab) * out : out;
    loop.time.step_ms[i] += lap(loop.clock);
    const DiffusionSchedule::Update u = loop.update(i);
    // Clipping x0 keeps early, noisy predictions inside the data's range.
    const torch::Tensor x0_hat = ((x - std::sqrt(1 - ab) * eps) / std::sqrt(ab)).clamp(-3.0, 3.0);
    x = u.signal * x0_hat + u.direction * eps;
    if (const auto scale = loop.noiseScale(i))
      x = x + *scale * gaussian(x.sizes(), loop.generator, loop.options.antithetic);
    loop.time.update_ms += lap(loop.clock);
  }
}

}  // namespace

std::vector<geometry::Path2> DirectiveModel::samplePart(const PreparedPart& part, const SampleOptions& o,
                                                        std::uint64_t seed, SampleTimings* timings) const {
  SampleTimings local;
  SampleTimings& time = timings ? *timings : local;
  Clock::time_point clock = Clock::now();
  const DiffusionSchedule schedule(config_.diffusion_steps);
  const std::vector<int> steps = schedule.samplingSteps(std::clamp(o.ddim_steps, 1, schedule.steps()));
  if (time.step_ms.size() < steps.size()) time.step_ms.resize(steps.size(), 0.0);
  c10::InferenceMode guard;
  DlmNetworkImpl& network = *network_.ptr();
  const auto [memory, mask] = encodePart(network, part.encoding);
  time.encode_ms += lap(clock);
  auto generator = at::detail::createCPUGenerator(seed);
  const DdimLoop loop{schedule, steps, o, config_.v_prediction, generator, time, clock};
  torch::Tensor x =
      o.temperature * gaussian({o.samples, config_.shape.horizon, kPoseFeatures}, generator, o.antithetic);
  if (o.path == InferencePath::kFast)
    fastLoop(network, memory, mask, loop, x);
  else
    referenceLoop(network, memory, mask, loop, x);
  std::vector<geometry::Path2> out = fromFeatures(x, part.scale);
  time.decode_ms += lap(clock);
  return out;
}

namespace {

// `tail` moved to start at `from` (both robot-frame paths; headings stay continuous).
void appendFrom(const geometry::Pose2& from, const geometry::Path2& tail, geometry::Path2& whole) {
  for (const geometry::Pose2& p : tail) whole.push_back(geometry::compose(from, p));
}

}  // namespace

std::vector<std::vector<geometry::Path2>> DirectiveModel::sampleParts(const PreparedCommand& command,
                                                                      const SampleOptions& o,
                                                                      SampleTimings& timings) const {
  const std::size_t parts = command.parts.size();
  // Part 0 keeps the seed, so a one-part command samples as it always did.
  const auto seedOf = [&](std::size_t p) { return o.seed + p * 0x9E3779B97F4A7C15ull; };
  std::vector<std::vector<geometry::Path2>> out(parts);
  // A part is conditioned on its own words only (the chaining comes after), so with T threads
  // T parts at a time run whole, one a thread: each then pays its fixed cost (encoding, set-up)
  // on its own thread, where splitting each part's K samples pays it on the critical path and
  // waits for the slower share. The parts left over split their samples as before.
  const auto threads = static_cast<std::size_t>(std::max(1, o.threads));
  std::size_t p = 0;
  if (o.path == InferencePath::kFast && threads > 1) {
    SampleOptions one = o;
    one.threads = 1;
    for (; p + threads <= parts; p += threads) {
      // The calling thread's part is timed by stage, and its wait for the others as wait_ms.
      Clock::time_point own_done;
      std::vector<std::function<void()>> jobs;
      jobs.emplace_back([&, p] {
        out[p] = samplePart(command.parts[p], one, seedOf(p), &timings);
        own_done = Clock::now();
      });
      for (std::size_t q = p + 1; q < p + threads; ++q)
        jobs.emplace_back([&, q] { out[q] = samplePart(command.parts[q], one, seedOf(q)); });
      HelperThreads::forThisThread().run(jobs);
      timings.wait_ms += msSince(own_done);
    }
  }
  for (; p < parts; ++p) out[p] = samplePart(command.parts[p], o, seedOf(p), &timings);
  return out;
}

MotionSamples DirectiveModel::samplePrepared(const PreparedCommand& command, const SampleOptions& o) const {
  if (command.status != MotionSamples::Status::kOk || command.parts.empty())
    throw std::invalid_argument("samplePrepared: not a motion");
  if (o.samples < 1 || o.samples > 4096) throw std::invalid_argument("samples must lie in [1, 4096]");
  MotionSamples out;
  out.status = MotionSamples::Status::kOk;
  out.standardized = command.canonical;
  out.ignored_words = command.ignored_words;
  out.mapped_words = command.mapped_words;
  out.samples.assign(static_cast<std::size_t>(o.samples), {});
  const Clock::time_point start = Clock::now();
  const std::vector<std::vector<geometry::Path2>> sampled = sampleParts(command, o, out.timings);
  for (std::size_t p = 0; p < command.parts.size(); ++p) {
    const std::vector<geometry::Path2>& full = sampled[p];
    Clock::time_point clock = Clock::now();
    std::vector<double> spread;
    geometry::Path2 consensus = consensusOf(full, &spread, o.centre);
    out.timings.consensus_ms += lap(clock);
    std::vector<geometry::Path2> cut;
    if (o.atld) {
      consensus = atldCut(consensus, o.atld_options);
      spread.resize(consensus.size());
      for (const geometry::Path2& sample : full) cut.push_back(atldCut(sample, o.atld_options));
      out.timings.atld_ms += lap(clock);
    }
    const std::vector<geometry::Path2>& kept = o.atld ? cut : full;
    const geometry::Pose2 origin = out.consensus.empty() ? geometry::Pose2{} : out.consensus.back();
    for (std::size_t k = 0; k < kept.size(); ++k) {
      const geometry::Pose2 from = out.samples[k].empty() ? geometry::Pose2{} : out.samples[k].back();
      appendFrom(from, kept[k], out.samples[k]);
    }
    appendFrom(origin, consensus, out.consensus);
    out.spread.insert(out.spread.end(), spread.begin(), spread.end());
    out.parts.push_back({command.parts[p].canonical, out.consensus.back(), out.consensus.size()});
  }
  out.timings.total_ms = msSince(start);
  return out;
}

}  // namespace s2t::dlm::model
