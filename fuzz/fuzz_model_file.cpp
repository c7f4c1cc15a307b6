// Fuzzes the model file reader (format in dlm/model/directive_model.h). A file
// ends with a checksum of everything before it, which random bytes never match;
// so for inputs whose first byte is odd the target appends the right checksum
// to the rest, and the fuzzer reaches the header, the shapes and the tensors.
// A bad file must give ModelError, nothing else.

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/hash.h"
#include "dlm/model/directive_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  if (!bytes.empty() && (bytes[0] & 1)) {
    bytes.erase(0, 1);
    const std::uint64_t sum = s2t::core::fnv1a(bytes.data(), bytes.size(), s2t::core::kModelFileBasis);
    bytes.append(reinterpret_cast<const char*>(&sum), sizeof(sum));  // little-endian, as the format
  }
  try {
    s2t::dlm::model::DirectiveModel::fromBytes(bytes, "<fuzz>");
  } catch (const s2t::dlm::model::ModelError&) {
  }
  return 0;
}
