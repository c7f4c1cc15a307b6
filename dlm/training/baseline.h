#pragma once
// The comparison models of the paper's Table "Comparative analysis" (issue 18), built on the
// DLM's own data and text front end so that only the way a trajectory is produced differs.
//
// Contract
// - A Baseline answers a command as DirectiveModel::sample() does: a MotionSamples with a
//   status (a command the standardizer finds no motion in is refused, never thrown), the
//   canonical text, K trajectories and their consensus (per-pose median, model/consensus.h),
//   and one MotionPart per part of a sequence. Poses are in the robot frame at the pose the
//   command was given (REP-103: x forward, y left, metres; theta rad, continuous), the implicit
//   origin excluded, as everywhere in dlm/.
// - sample() reads SampleOptions::samples (K) and ::seed; the learned baselines also read
//   ::atld (each part cut where it has converged before the next is chained, as the DLM does).
//   The same command, K and seed give the same answer. A deterministic baseline (the rule
//   parser, the regression) answers K copies of its one path: it has no distribution to draw
//   from, and the style measures (motion_measures.h) are meant to show that.
// - sample() is const and safe to call from several threads at once.
// - Files: a LibTorch archive holding the kind, a JSON header (the text front end's settings,
//   the head's settings, provenance) and the weights. loadBaseline() refuses anything else
//   with a BaselineError naming the file and the problem.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "core/error.h"
#include "dlm/model/directive_model.h"

namespace s2t::dlm::training {

/// The four baselines of issue 18.
enum class BaselineKind {
  kRuleParser,      ///< no learning: canonical text -> directive -> the COMMANDS.md pose, driven turn-then-go
  kRegression,      ///< the DLM's network regressing the whole H x 3 trajectory at once (no diffusion)
  kAutoregressive,  ///< encoder-decoder emitting discretised poses token by token (T5 / VIMA style)
  kDiscreteAction,  ///< speed and turn bins chosen per step from the text and the pose so far (D3QN style)
};

/// "rule", "regression", "autoregressive", "discrete-action".
const char* baselineName(BaselineKind kind);
/// The kind of a name baselineName() gives; throws std::invalid_argument for any other.
BaselineKind baselineKindOf(const std::string& name);

/// A baseline file that cannot be used: `source` is the file.
class BaselineError : public core::Error {
 public:
  using core::Error::Error;
};

class Baseline {
 public:
  virtual ~Baseline() = default;
  virtual BaselineKind kind() const = 0;
  /// K trajectories for `command` (see the contract).
  virtual model::MotionSamples sample(std::string_view command, const model::SampleOptions& options) const = 0;
  /// Trainable scalars the answer depends on (0 for the rule parser).
  virtual std::int64_t parameterCount() const = 0;
  /// One line for logs and tables: the kind, its shape, how it was trained.
  virtual std::string describe() const = 0;
  /// Writes the baseline file. Throws BaselineError on an I/O failure.
  virtual void save(const std::string& path) const = 0;
};

/// Reads a baseline file written by Baseline::save(). Throws BaselineError.
std::shared_ptr<Baseline> loadBaseline(const std::string& path);

}  // namespace s2t::dlm::training
