#include "dlm/training/baseline.h"

#include <stdexcept>

#include "dlm/training/rule_parser.h"
#include "dlm/training/src/baseline_file.h"

namespace s2t::dlm::training {
namespace {

torch::Tensor textTensor(const std::string& s) {
  return torch::tensor(std::vector<std::int64_t>(s.begin(), s.end()), torch::kLong);
}

std::string tensorText(const torch::Tensor& t) {
  const torch::Tensor bytes = t.to(torch::kLong).contiguous();
  const std::int64_t* p = bytes.data_ptr<std::int64_t>();
  return std::string(p, p + bytes.numel());
}

}  // namespace

const char* baselineName(BaselineKind kind) {
  switch (kind) {
    case BaselineKind::kRuleParser:
      return "rule";
    case BaselineKind::kRegression:
      return "regression";
    case BaselineKind::kAutoregressive:
      return "autoregressive";
    case BaselineKind::kDiscreteAction:
      return "discrete-action";
  }
  return "?";
}

BaselineKind baselineKindOf(const std::string& name) {
  for (BaselineKind k : {BaselineKind::kRuleParser, BaselineKind::kRegression, BaselineKind::kAutoregressive,
                         BaselineKind::kDiscreteAction})
    if (name == baselineName(k)) return k;
  throw std::invalid_argument("'" + name + "' is not a baseline (rule, regression, autoregressive, discrete-action)");
}

void BaselineFileWriter::add(const std::string& name, const torch::nn::Module& module) {
  torch::serialize::OutputArchive sub;
  module.save(sub);
  archive_.write("module." + name, sub);
}

void BaselineFileWriter::write(const std::string& path) {
  archive_.write("magic", textTensor(kBaselineMagic));
  archive_.write("kind", textTensor(baselineName(kind_)));
  archive_.write("header", textTensor(header.dump()));
  try {
    archive_.save_to(path);
  } catch (const c10::Error& e) {  // LibTorch's what() carries a C++ backtrace: the message alone
    throw BaselineError(path, std::string("cannot write the baseline file: ") + e.what_without_backtrace());
  } catch (const std::exception& e) {
    throw BaselineError(path, std::string("cannot write the baseline file: ") + e.what());
  }
}

BaselineFileReader::BaselineFileReader(const std::string& path) : path_(path) {
  try {
    archive_.load_from(path);
    torch::Tensor magic, kind, header;
    if (!archive_.try_read("magic", magic) || tensorText(magic) != kBaselineMagic)
      throw BaselineError(path, "not a baseline file (no S2TBASE1 magic)");
    archive_.read("kind", kind);
    archive_.read("header", header);
    kind_ = baselineKindOf(tensorText(kind));
    header_ = nlohmann::json::parse(tensorText(header));
  } catch (const BaselineError&) {
    throw;
  } catch (const c10::Error& e) {  // LibTorch's what() carries a C++ backtrace: the message alone
    throw BaselineError(path, std::string("cannot read the baseline file: ") + e.what_without_backtrace());
  } catch (const std::exception& e) {
    throw BaselineError(path, std::string("cannot read the baseline file: ") + e.what());
  }
}

void BaselineFileReader::load(const std::string& name, torch::nn::Module& module) {
  try {
    torch::serialize::InputArchive sub;
    archive_.read("module." + name, sub);
    module.load(sub);
  } catch (const c10::Error& e) {  // LibTorch's what() carries a C++ backtrace: the message alone
    throw BaselineError(path_, "cannot read the weights of '" + name + "': " + e.what_without_backtrace());
  } catch (const std::exception& e) {
    throw BaselineError(path_, "cannot read the weights of '" + name + "': " + e.what());
  }
}

std::shared_ptr<Baseline> loadBaseline(const std::string& path) {
  BaselineFileReader file(path);
  try {
    if (file.kind() == BaselineKind::kRuleParser)
      return std::make_shared<RuleParserBaseline>(file.header().at("horizon").get<int>(),
                                                  file.header().at("time_step").get<double>());
    return loadLearnedBaseline(file);
  } catch (const BaselineError&) {
    throw;
  } catch (const std::exception& e) {
    throw BaselineError(path, std::string("bad baseline header: ") + e.what());
  }
}

}  // namespace s2t::dlm::training
