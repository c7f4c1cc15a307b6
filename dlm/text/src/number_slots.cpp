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

// Where a clause ends: nothing more of its amount can follow.
bool endsClause(const Words& w, std::size_t i) {
  return i >= w.size() || isOneOf(w[i], {",", kBoundary, "then", "and"});
}

// "five feet six inches", "two metres and fifty centimetres", "one metre twenty", "five foot
// six": a length said in two units, the larger first, is their sum. A bare second number ends
// its clause and is the larger unit's usual smaller one (inches of feet, centimetres of a metre);
// either way the second is less than one of the first.
// Returns the index after the second amount and adds it to `metres`, or `end` when none.
std::size_t readSecondUnit(const Words& w, std::size_t end, const UnitInfo& first, double& metres) {
  if (first.kind != QuantityKind::kDistance) return end;
  const std::size_t at = end < w.size() && w[end] == "and" ? end + 1 : end;
  const std::optional<ReadNumber> n = at < w.size() ? readNumber(w, at) : std::nullopt;
  if (!n) return end;
  if (const UnitInfo* second = unitAt(w, n->end)) {
    // The smaller unit says the remainder of one larger unit ("6 feet and 200 cm" is two lengths).
    if (second->kind != QuantityKind::kDistance || n->value * second->factor >= first.factor) return end;
    metres += n->value * second->factor;
    return n->end + 1;
  }
  const double smaller = first.symbol == "ft" ? kMetresPerInch : first.symbol == "m" ? 0.01 : 0.0;
  const double limit = first.symbol == "ft" ? 12.0 : 100.0;
  if (smaller == 0.0 || at != end || n->value <= 0.0 || n->value >= limit || !endsClause(w, n->end)) return end;
  metres += n->value * smaller;
  return n->end;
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
      const std::size_t after = readSecondUnit(w, end, *unit, slot.value);
      if (after != end) slot.spoken = slot.value / unit->factor;
      end = after;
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
