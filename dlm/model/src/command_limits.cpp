#include "dlm/model/command_limits.h"

#include <cctype>
#include <cmath>
#include <sstream>

#include "core/limits.h"

namespace s2t::dlm::model {
namespace {

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string said(const text::NumericSlot& slot) {
  return number(slot.spoken) + (slot.spoken_unit.empty() ? "" : " " + slot.spoken_unit);
}

}  // namespace

std::optional<std::string> magnitudeProblem(const text::StandardizedCommand& command) {
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  for (const text::NumericSlot& slot : command.slots) {
    if (!std::isfinite(slot.value)) return "the number " + said(slot) + " is not finite";
    if (slot.kind == text::QuantityKind::kDistance) {
      if (slot.value < 0)
        return "the distance " + said(slot) +
               " is negative: say the direction in words (\"back 3 meters\"), the distance as a positive number";
      if (slot.value > core::limits::kMaxDistance + 1e-9)
        return "the distance " + said(slot) + (slot.spoken_unit == "m" ? "" : " (" + number(slot.value) + " m)") +
               " is more than " + number(core::limits::kMaxDistance) + " m, the most one command may ask (COMMANDS.md)";
    } else if (slot.kind == text::QuantityKind::kAngle) {
      if (std::abs(slot.value) * kDeg > core::limits::kMaxAngleDeg + 1e-6)
        return "the angle " + said(slot) + " is more than " + number(core::limits::kMaxAngleDeg) +
               " degrees, the most one command may ask";
    } else if (slot.value < 0) {
      return "the number " + said(slot) + " is negative";
    }
  }
  return std::nullopt;
}

std::optional<std::string> notANumberProblem(std::string_view raw) {
  std::string word;
  auto check = [&]() -> std::optional<std::string> {
    std::string w = word;
    word.clear();
    while (!w.empty() && (w.front() == '-' || w.front() == '+')) w.erase(w.begin());
    if (w == "nan" || w == "inf" || w == "infinity") return "'" + w + "' is not a number a command can ask";
    return std::nullopt;
  };
  for (const char c : raw) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalpha(u) || c == '-' || c == '+') {
      word.push_back(static_cast<char>(std::tolower(u)));
    } else if (auto problem = check()) {
      return problem;
    }
  }
  return check();
}

}  // namespace s2t::dlm::model
