#include "dlm/text/src/speeds.h"

#include <cstddef>
#include <optional>
#include <sstream>
#include <string>

#include "dlm/text/spoken_numbers.h"

namespace s2t::dlm::text::detail {
namespace {

struct Span {
  std::size_t from = 0, to = 0;  // [from, to), with its "at" or "for"
  double value = 0;              // the speed per second, or the duration in seconds
  std::string unit;              // the speed's unit as said
};

bool endsClause(const std::string& w) {
  return w == "," || w == "then" || w == kBoundary;
}

std::optional<Span> speedAt(const Words& w, std::size_t i) {
  std::optional<ReadNumber> n = readNumber(w, i);
  if (!n && matchesAt(w, i, {"half", "a"})) n = ReadNumber{0.5, i + 1};  // "half a metre a second"
  if (!n) return std::nullopt;
  const std::size_t unit = n->end + (matchesAt(w, n->end, {"a"}) ? 1 : 0);
  if (unit + 2 >= w.size() || !readUnit(w[unit])) return std::nullopt;
  const std::size_t per = unit + 1;
  if (!isOneOf(w[per], {"per", "a", "every"}) || !isOneOf(w[per + 1], {"second", "sec"})) return std::nullopt;
  const std::size_t from = i > 0 && w[i - 1] == "at" ? i - 1 : i;
  return Span{from, per + 2, n->value, w[unit]};
}

std::optional<Span> durationAt(const Words& w, std::size_t i) {
  const auto n = readNumber(w, i);
  if (!n || n->end >= w.size()) return std::nullopt;
  double factor = 0;
  if (isOneOf(w[n->end], {"second", "seconds", "sec", "secs"})) factor = 1;
  if (isOneOf(w[n->end], {"minute", "minutes", "min", "mins"})) factor = 60;
  if (factor == 0) return std::nullopt;
  const std::size_t from = i > 0 && w[i - 1] == "for" ? i - 1 : i;
  return Span{from, n->end + 1, n->value * factor, {}};
}

std::string decimal(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

// The clause [from, to) holding w[i].
std::pair<std::size_t, std::size_t> clauseOf(const Words& w, std::size_t i) {
  std::size_t from = i, to = i;
  while (from > 0 && !endsClause(w[from - 1])) --from;
  while (to < w.size() && !endsClause(w[to])) ++to;
  return {from, to};
}

}  // namespace

Words readSpeedsAndDurations(const Words& w) {
  for (std::size_t i = 0; i < w.size(); ++i) {
    std::optional<Span> speed = speedAt(w, i), duration;
    if (!speed) duration = durationAt(w, i);
    if (!speed && !duration) continue;
    const auto [from, to] = clauseOf(w, i);
    for (std::size_t k = from; k < to && !(speed && duration); ++k) {
      if (!speed && k != i) speed = speedAt(w, k);
      if (!duration && (!speed || k < speed->from || k >= speed->to)) duration = durationAt(w, k);
    }
    Words out;
    for (std::size_t k = 0; k < w.size(); ++k) {
      if (speed && k == speed->from && duration)
        out.insert(out.end(), {decimal(speed->value * duration->value), speed->unit});
      const bool dropped =
          (speed && k >= speed->from && k < speed->to) || (duration && k >= duration->from && k < duration->to);
      if (!dropped) out.push_back(w[k]);
    }
    return readSpeedsAndDurations(out);  // the next speed or duration, in what is left
  }
  return w;
}

}  // namespace s2t::dlm::text::detail
