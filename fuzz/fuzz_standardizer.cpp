// Fuzzes the standardizer: any bytes a person (or a transcript, or a file) may
// hand it. Its contract: never throws, never crashes, and what it returns holds
// together whatever the input (one finite slot per number token).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "dlm/text/standardizer.h"

namespace {

std::size_t countNumberTokens(const std::string& text) {
  std::size_t n = 0;
  const std::string token = s2t::dlm::text::Standardizer::kNumberToken;
  for (std::size_t at = text.find(token); at != std::string::npos; at = text.find(token, at + 1)) ++n;
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // One standardizer for the whole run: WordNet is read once, as in the product.
  static const s2t::dlm::text::Standardizer standardizer;
  const auto result = standardizer.standardize(std::string_view(reinterpret_cast<const char*>(data), size));
  if (result.slots.size() != countNumberTokens(result.text)) std::abort();
  for (const auto& slot : result.slots)
    if (!std::isfinite(slot.value)) std::abort();
  return 0;
}
