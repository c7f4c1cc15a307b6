// Fuzzes the batch reader and the JSON answers (planning/batch.h): any bytes
// as a --batch file. Every line must be answered, in order, with one line of
// valid JSON, whatever its bytes. The plan of each line is the standardizer's
// reading of it (no model: the batch's contract is about lines and answers,
// and the standardizer is where a line's bytes go first).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "dlm/text/standardizer.h"
#include "planning/batch.h"

namespace {

s2t::planning::PlanResult standardizeOnly(const std::string& line) {
  static const s2t::dlm::text::Standardizer standardizer;
  const auto standardized = standardizer.standardize(line);
  s2t::planning::PlanResult result;
  result.command = line;
  result.standardized = standardized.text;
  result.ignored_words = standardized.unknown_words;
  result.status = standardized.ok() ? s2t::planning::PlanStatus::kNoPath : s2t::planning::PlanStatus::kNotAMotion;
  return result;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::ostringstream out;
  const auto summary = s2t::planning::runBatch(in, &out, standardizeOnly);
  // One answer a line, and each answer parses back as JSON (valid UTF-8 included).
  std::istringstream answers(out.str());
  std::size_t lines = 0;
  for (std::string line; std::getline(answers, line); ++lines)
    if (!nlohmann::json::accept(line)) std::abort();
  if (lines != summary.answered || summary.write_error) std::abort();
  return 0;
}
