// Fuzzes the scenario reader and the map it builds: any JSON text handed to
// dlm-plan --scenario. parseScenario() either throws MapError or returns a
// scenario that buildOcTree() turns into a tree; nothing else may escape.

#include <cstddef>
#include <cstdint>
#include <string>

#include "maps/map_error.h"
#include "maps/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  s2t::maps::Scenario scenario;
  try {
    scenario = s2t::maps::parseScenario(text, "<fuzz>");
  } catch (const s2t::maps::MapError&) {
    return 0;
  }
  try {
    s2t::maps::buildOcTree(scenario);
  } catch (const s2t::maps::MapError&) {
  }
  return 0;
}
