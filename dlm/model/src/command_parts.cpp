#include "dlm/model/command_parts.h"

#include <algorithm>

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

double partScale(const text::StandardizedCommand& part, double floor) {
  for (const text::NumericSlot& slot : part.slots)
    if (slot.kind == text::QuantityKind::kDistance) return std::max(floor, slot.value);
  return floor;
}

}  // namespace s2t::dlm::model
