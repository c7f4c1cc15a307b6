#pragma once
// The Directive Language Model: a spoken command (as text) in, a distribution
// of human-like SE(2) trajectories out.
//
// Pipeline: standardize (dlm/text/standardizer.h) -> cut into parts and scale
// each (dlm/model/command_parts.h) -> tokenize with the numeric channel
// (dlm/text/tokenizer.h) -> encode -> K DDIM samples of the diffusion policy
// (dlm/model/network.h, diffusion_schedule.h) -> ATLD cut (atld.h) -> consensus
// (per-pose median of positions, median of headings about their circular mean)
// and spread -> the parts chained, each from the previous part's final pose. Poses are in the robot frame at the pose
// the command was given (REP-103: x forward, y left, m; theta rad, continuous, not wrapped); the implicit origin (0, 0,
// 0) is not part of a trajectory.
//
// A command with no motion meaning gives status kNotAMotion (or kEmpty) and
// no samples; "stop" is a motion (an empty one). sample() is const and safe to
// call from several threads at once; the same command, options and seed give
// the same samples.
//
// Model files: "S2TDLMMD", a version, a JSON header (shape, tokenizer, scales,
// provenance), named float32 tensors, an FNV-1a checksum. load() refuses a
// wrong magic, another version, a shape that does not match the header, a
// truncated or corrupt file with a ModelError naming the file and the problem.

#include <cstdint>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "dlm/model/atld.h"
#include "dlm/model/consensus.h"
#include "dlm/model/network.h"
#include "dlm/text/standardizer.h"
#include "dlm/text/tokenizer.h"
#include "geometry/pose.h"

namespace s2t::dlm::model {

/// The shipped model, relative to the repository root: every program's default.
inline constexpr const char* kDefaultModelFile = "models/dlm.model";

/// A model file that cannot be used, or a model that cannot be built:
/// `source` is the file (or a description), `problem` what is wrong with it.
class ModelError : public core::Error {
 public:
  using core::Error::Error;
};

/// What a model is beyond its weights; stored in the file's header.
struct ModelConfig {
  NetworkShape shape;
  int diffusion_steps = 100;    ///< T of DDPM training
  double position_scale = 6.0;  ///< metres mapped to 1 in the network's pose features
  double time_step = 1.0;       ///< s between poses of a trajectory (from the dataset)
  bool standardize = true;      ///< false: the "without standardization" ablation
  std::string provenance;       ///< free text: dataset seed, training config, steps
  /// The representation (dlm/model/command_parts.h). false, every model file before it: the whole
  /// command is one encoding and positions are divided by position_scale, so nothing past about
  /// position_scale metres can be reached. true: each part of a sequence is sampled on its own
  /// words and chained from the previous part's final pose, and a part's positions are divided
  /// by partScale(part, magnitude_floor).
  bool part_by_part = false;
  double magnitude_floor = 2.0;  ///< m, the smallest part scale (part_by_part only)
  /// A part's unitless number is its scale in metres where it names no distance and no turn
  /// (partScale()); false, every model file before it: such a part gets magnitude_floor.
  bool bare_metres = false;
  /// What the noise predictor's output is. false, every model file before it: the noise eps.
  /// true: v = sqrt(ab) eps - sqrt(1 - ab) x0 (Salimans & Ho 2022), whose x0 estimate stays
  /// well-conditioned at the noisiest steps, where eps's divides by sqrt(ab); sampling turns
  /// it into the noise, eps = sqrt(1 - ab) x_t + sqrt(ab) v, exactly.
  bool v_prediction = false;
};

/// Which code evaluates the noise predictor at every DDIM step. Both give the same samples
/// within float rounding (tests/dlm/model/denoiser_test.cpp holds them to 1e-4).
enum class InferencePath {
  kFast,       ///< dlm/model/denoiser.h: the text's share of the work done once per command part
  kReference,  ///< DlmNetworkImpl::predictNoise on K copies of the memory at every step (the training forward)
};

/// How to sample.
struct SampleOptions {
  int samples = 16;        ///< K
  std::uint64_t seed = 0;  ///< same seed, same samples
  int ddim_steps = 10;     ///< denoising iterations, in [1, T]
  double eta = 1.0;        ///< stochasticity of DDIM: 0 deterministic, 1 DDPM-like
  /// Scale of the starting noise and of every step's fresh noise: 1 samples the learnt
  /// distribution, below 1 draws nearer its centre (samples and their spread shrink).
  double temperature = 1.0;
  /// How each part's consensus is taken from the K samples. The mean: a part's samples are one
  /// driver-like spread about one end, and the median of 16 keeps more of that spread (measured
  /// side by side in docs/RESULTS.md, 2026-12-22).
  Centre centre = Centre::kMean;
  /// Draw the noise in antithetic pairs: sample K - K/2 + k starts and steps with the negated
  /// noise of sample k (an odd K's middle sample has no partner). Each sample is still a draw
  /// of the learnt distribution; the pairs' errors about its centre cancel to first order, so
  /// the mean of K samples lies nearer the centre than that of K independent ones (the drivers'
  /// spread grows with the distance: measured in docs/RESULTS.md, 2026-12-22 (antithetic)).
  /// false: every sample its own noise, the sampler before.
  bool antithetic = true;
  bool atld = true;  ///< cut each sample where it has converged
  AtldOptions atld_options;
  InferencePath path = InferencePath::kFast;
  /// Fast path: this many threads (the calling one and threads - 1 helpers that stay): a
  /// sequence's parts run that many at a time, one a thread, and a part left over splits its K
  /// samples over them; the same samples for any count (to float rounding). 1: all on the
  /// calling thread. More threads than free cores cost more than they give (docs/BENCHMARKS.md).
  int threads = 1;
};

/// Where one sample() call spent its time, stage by stage (steady clock, ms). A sequence's parts
/// add up; step_ms[i] is the network's call at the i-th DDIM step, summed over the parts. With
/// SampleOptions::threads > 1 the loop's stages are the calling thread's share (its samples of
/// a part, or its own parts of a sequence).
struct SampleTimings {
  double prepare_ms = 0;        ///< standardize, cut into parts, tokenize
  double encode_ms = 0;         ///< the text encoder, once per part
  double setup_ms = 0;          ///< the fast path's once-per-part set-up (dlm/model/denoiser.h)
  std::vector<double> step_ms;  ///< the network's call at each DDIM step
  double update_ms = 0;         ///< the DDIM updates with their fresh noise, all steps
  double wait_ms = 0;           ///< threads > 1: the calling thread waiting for the other shares or parts
  double decode_ms = 0;         ///< network features back to poses
  double consensus_ms = 0;      ///< consensus and spread of the K samples
  double atld_ms = 0;           ///< ATLD cuts of the consensus and of every sample
  double total_ms = 0;          ///< the whole call, the stages above and the rest
};

/// One part of a sampled command (a sequence has several; any other command one).
struct MotionPart {
  std::string standardized;    ///< the part's canonical text
  geometry::Pose2 final_pose;  ///< the part's consensus end, in the frame of the whole command
  std::size_t end = 0;         ///< one past the part's last pose in MotionSamples::consensus
};

/// The answer of sample().
struct MotionSamples {
  /// kOutOfRange: a magnitude beyond the limits of command_limits.h (the message names it).
  /// kUnplacedGoal: a going to a place the words do not place ("go to the kitchen"); the message
  /// asks where (text::StandardizeStatus::kUnplacedGoal). No samples, as for kNotAMotion.
  enum class Status { kOk, kNotAMotion, kEmpty, kOutOfRange, kUnplacedGoal };
  Status status = Status::kEmpty;
  std::string message;       ///< why, when not kOk
  std::string standardized;  ///< the canonical text the model saw
  /// Words of the command the standardizer could not map and dropped ("turn left marginally"
  /// is read as "turn left"): a caller may tell the user what was not understood.
  std::vector<std::string> ignored_words;
  /// Words the standardizer did not know and read by meaning ("amble" -> "move"), "from -> to".
  std::vector<std::string> mapped_words;
  /// K trajectories, each cut by ATLD when asked; for a sequence, sample k of every part chained
  /// on sample k of the part before.
  std::vector<geometry::Path2> samples;
  geometry::Path2 consensus;      ///< the typical trajectory (each part's consensus, chained), cut by ATLD when asked
  std::vector<double> spread;     ///< per consensus pose: RMS distance of the samples from it, m
  std::vector<MotionPart> parts;  ///< in order; parts.back().end == consensus.size()
  /// What was not read, whatever the status: the command cut at the standardizer's limits or
  /// a part cut at the tokenizer's max_length tokens. Empty when all of it was read.
  std::vector<std::string> warnings;
  SampleTimings timings;  ///< what the call cost (not part of the result: it differs run to run)
  bool ok() const { return status == Status::kOk; }
};

/// One part of a command prepared for the network.
struct PreparedPart {
  std::string canonical;  ///< the part's canonical text
  text::Encoding encoding;
  double scale = 1.0;  ///< metres per unit of the network's position features
};

/// A command prepared for the network.
struct PreparedCommand {
  MotionSamples::Status status = MotionSamples::Status::kEmpty;
  std::string message;
  std::string canonical;
  std::vector<std::string> ignored_words;  ///< see MotionSamples
  std::vector<std::string> mapped_words;   ///< see MotionSamples
  std::vector<std::string> warnings;       ///< see MotionSamples
  /// What the network samples, in order: every part of a sequence for a part-by-part model, the
  /// whole command (at position_scale) otherwise.
  std::vector<PreparedPart> parts;
};

class DirectiveModel {
 public:
  /// A freshly initialised model (random weights from `seed`) around a tokenizer.
  DirectiveModel(ModelConfig config, text::Tokenizer tokenizer, std::uint64_t seed = 0);

  /// Reads a model file. Throws ModelError.
  static std::shared_ptr<DirectiveModel> load(const std::string& path);
  /// The same from a model file's bytes, already in memory; `source` names them in errors.
  static std::shared_ptr<DirectiveModel> fromBytes(const std::string& bytes, const std::string& source);
  /// Writes the model file. Throws ModelError on an I/O failure.
  void save(const std::string& path) const;

  /// Samples trajectories for a command (see the contract above).
  MotionSamples sample(std::string_view command, const SampleOptions& options = {}) const;
  /// Text -> tokens as sample() does it (standardization or the raw ablation).
  PreparedCommand prepare(std::string_view command) const;
  /// Samples for an already prepared command; its status must be kOk.
  MotionSamples samplePrepared(const PreparedCommand& command, const SampleOptions& options) const;
  /// K full-horizon trajectories (not cut) of one part, in the part's own frame, from `seed`;
  /// the stages' times are added to `timings` when given.
  std::vector<geometry::Path2> samplePart(const PreparedPart& part, const SampleOptions& options, std::uint64_t seed,
                                          SampleTimings* timings = nullptr) const;

  /// Poses (B, H) -> network features (B, H, 4), and back, positions divided (multiplied) by
  /// `scale` metres (ModelConfig::position_scale when <= 0).
  torch::Tensor toFeatures(const std::vector<geometry::Path2>& trajectories, double scale = 0) const;
  std::vector<geometry::Path2> fromFeatures(const torch::Tensor& features, double scale = 0) const;

  const ModelConfig& config() const { return config_; }
  ModelConfig& mutableConfig() { return config_; }
  const text::Tokenizer& tokenizer() const { return tokenizer_; }
  DlmNetwork network() const { return network_; }
  /// Number of trainable scalars.
  std::int64_t parameterCount() const;

 private:
  /// Every part's K full-horizon trajectories (not cut), in the part's own frame: with
  /// options.threads = T > 1, T parts at a time, one a thread (the calling thread's timed into
  /// `timings`), and the parts left over with their samples split over the T threads.
  std::vector<std::vector<geometry::Path2>> sampleParts(const PreparedCommand& command, const SampleOptions& options,
                                                        SampleTimings& timings) const;

  ModelConfig config_;
  text::Tokenizer tokenizer_;
  text::Standardizer standardizer_;
  DlmNetwork network_{nullptr};
};

/// Text tokens for the "without standardization" ablation: lower case, words
/// split on anything not a letter, digit or '.', digit strings as numbers
/// (value unconverted, kind count). It never looks words up.
text::StandardizedCommand rawTokens(std::string_view text);

}  // namespace s2t::dlm::model
