#include "dlm/text/src/number_slots.h"

#include <optional>

#include "dlm/text/spoken_numbers.h"

namespace s2t::dlm::text::detail {
namespace {

const UnitInfo* unitAt(const Words& w, std::size_t i) {
  if (i >= w.size()) return nullptr;
  const auto unit = readUnit(w[i]);
  return unit ? &unitInfo(*unit) : nullptr;
}

// One word per kind after <num>: the slot's value carries the scale.
const char* slotUnitWord(QuantityKind kind) {
  switch (kind) {
    case QuantityKind::kDistance:
      return "m";
    case QuantityKind::kAngle:
      return "deg";
    case QuantityKind::kCount:
      return "";
  }
  return "";
}

}  // namespace

bool isUnitWord(const std::string& word) {
  return readUnit(word).has_value();
}

Words extractNumbers(const Words& w, std::vector<NumericSlot>& slots) {
  Words out;
  for (std::size_t i = 0; i < w.size();) {
    std::optional<ReadNumber> n = readImplicitQuantity(w, i);
    if (!n) n = readNumber(w, i);
    if (!n) {
      const UnitInfo* unit = unitAt(w, i);
      out.push_back(unit != nullptr ? unit->symbol : w[i]);
      ++i;
      continue;
    }
    NumericSlot slot;
    slot.spoken = n->value;
    std::size_t end = n->end;
    const UnitInfo* unit = unitAt(w, end);
    if (unit == nullptr && matchesAt(w, end, {"of", "a"}) && unitAt(w, end + 2)) {
      end += 2;  // "a quarter of a meter" style tails
      unit = unitAt(w, end);
    }
    if (unit != nullptr) {
      ++end;
      end = readFractionTail(w, end, slot.spoken);  // "two meters and a half"
      slot.kind = unit->kind;
      slot.value = slot.spoken * unit->factor;
      slot.spoken_unit = unit->symbol;
    } else {
      slot.kind = QuantityKind::kCount;
      slot.value = n->value;
    }
    slots.push_back(slot);
    // "about 3 m": a hedge says the number is not exact, and COMMANDS.md's target is the number;
    // kept, it would carry the one meaning training texts gave it ("the door is on your left
    // about <num> m"), and "back up about 0.8 m" was read as a place behind.
    if (!out.empty() && isOneOf(out.back(), {"about", "approximately", "roughly"})) out.pop_back();
    out.emplace_back(Standardizer::kNumberToken);
    if (unit != nullptr) out.emplace_back(slotUnitWord(unit->kind));
    i = end;
  }
  return out;
}

}  // namespace s2t::dlm::text::detail
