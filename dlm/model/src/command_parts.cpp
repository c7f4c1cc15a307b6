#include "dlm/model/command_parts.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "core/limits.h"

namespace s2t::dlm::model {

std::vector<text::StandardizedCommand> splitParts(const text::StandardizedCommand& command) {
  std::vector<text::StandardizedCommand> parts;
  for (std::size_t i = 0; i < command.segments.size(); ++i) {
    text::StandardizedCommand part;
    part.status = text::StandardizeStatus::kOk;
    part.text = command.segments[i];
    part.segments = {command.segments[i]};
    for (const text::NumericSlot& slot : command.slots)
      if (slot.segment == i) part.slots.push_back(slot);
    parts.push_back(std::move(part));
  }
  return parts;
}

namespace {

bool turns(const std::string& canonical) {
  static const char* const words[] = {"turn", "face", "clockwise", "counterclockwise", "around", "deg"};
  std::istringstream in(canonical);
  for (std::string w; in >> w;)
    for (const char* t : words)
      if (w == t) return true;
  return false;
}

}  // namespace

double partScale(const text::StandardizedCommand& part, double floor, bool bare_metres) {
  for (const text::NumericSlot& slot : part.slots)
    if (slot.kind == text::QuantityKind::kDistance) return std::max(floor, slot.value);
  if (bare_metres && !turns(part.text))
    for (const text::NumericSlot& slot : part.slots)
      if (slot.kind == text::QuantityKind::kCount && std::isfinite(slot.value) &&
          slot.value <= core::limits::kMaxDistance)  // past it, a bare number is no distance (degrees, a count)
        return std::max(floor, slot.value);
  return floor;
}

}  // namespace s2t::dlm::model
