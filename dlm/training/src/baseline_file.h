#pragma once
// The baseline file (baseline.h): a LibTorch archive of the magic, the kind, a JSON header and,
// for a learned baseline, the weights of its modules, each module an archive of its own.
// Strings are stored as int64 tensors of their bytes, as the trainer's checkpoints store them.
// Not thread-safe; one writer or reader per file.

#include <torch/torch.h>

#include <nlohmann/json.hpp>
#include <string>

#include "dlm/training/baseline.h"

namespace s2t::dlm::training {

inline constexpr const char* kBaselineMagic = "S2TBASE1";

/// Collects a baseline's header and modules, then writes them in one go.
class BaselineFileWriter {
 public:
  explicit BaselineFileWriter(BaselineKind kind) : kind_(kind) {}
  nlohmann::json header = nlohmann::json::object();
  /// The module's parameters and buffers under `name`.
  void add(const std::string& name, const torch::nn::Module& module);
  /// Throws BaselineError naming `path` when it cannot be written.
  void write(const std::string& path);

 private:
  BaselineKind kind_;
  torch::serialize::OutputArchive archive_;
};

/// Opens a baseline file: its kind and header at once, the modules on demand.
class BaselineFileReader {
 public:
  /// Throws BaselineError naming `path` for a file that is not a baseline file.
  explicit BaselineFileReader(const std::string& path);
  BaselineKind kind() const { return kind_; }
  const nlohmann::json& header() const { return header_; }
  /// Loads the weights stored under `name` into `module` (same shape). Throws BaselineError.
  void load(const std::string& name, torch::nn::Module& module);

 private:
  std::string path_;
  BaselineKind kind_ = BaselineKind::kRuleParser;
  nlohmann::json header_;
  torch::serialize::InputArchive archive_;
};

}  // namespace s2t::dlm::training

namespace s2t::dlm::training {

/// A learned baseline from its file (src/learned_baseline.cpp dispatches on the kind).
std::shared_ptr<Baseline> loadLearnedBaseline(BaselineFileReader& file);

}  // namespace s2t::dlm::training
