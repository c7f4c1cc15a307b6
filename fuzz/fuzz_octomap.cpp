// Fuzzes the .bt/.ot reader: octomap's own readers trust their input, so every
// byte passes our validator first (maps/octomap_io.h). A corrupt file must give
// MapError, never a crash, a hang or an allocation the file does not justify.

#include <cstddef>
#include <cstdint>
#include <string>

#include "maps/map_error.h"
#include "maps/octomap_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    s2t::maps::parseOcTree(std::string(reinterpret_cast<const char*>(data), size), "<fuzz>");
  } catch (const s2t::maps::MapError&) {
  }
  return 0;
}
