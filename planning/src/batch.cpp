#include "planning/batch.h"

#include <exception>

#include "core/limits.h"
#include "core/utf8.h"
#include "planning/plan_json.h"

namespace s2t::planning {
namespace {

namespace limits = core::limits;

bool blank(const std::string& s) {
  return s.find_first_not_of(" \t\r") == std::string::npos;
}

// Reads up to the next '\n' (consumed) into `text`, at most `cap` bytes kept; true when the
// line was longer (the rest up to `skip` bytes is read and dropped).
struct Raw {
  bool any = false, too_long = false, endless = false;
};

Raw readRaw(std::istream& in, std::string& text) {
  Raw raw;
  text.clear();
  std::size_t dropped = 0;
  for (std::istream::int_type c = in.get(); c != std::istream::traits_type::eof(); c = in.get()) {
    raw.any = true;
    if (c == '\n') return raw;
    if (!raw.too_long && text.size() < limits::kMaxBatchLineBytes) {
      text.push_back(static_cast<char>(c));
      continue;
    }
    if (!raw.too_long) {
      raw.too_long = true;
      text.clear();
    }
    if (++dropped > limits::kMaxBatchLineSkipBytes) {
      raw.endless = true;
      return raw;
    }
  }
  return raw;
}

PlanResult refused(const BatchLine& line, std::string error) {
  PlanResult r;
  r.status = PlanStatus::kBadRequest;
  r.command = core::toValidUtf8(line.text);
  r.error = std::move(error);
  return r;
}

}  // namespace

std::optional<BatchLine> readBatchLine(std::istream& in, std::size_t& line_number) {
  std::string text;
  while (true) {
    const Raw raw = readRaw(in, text);
    if (!raw.any) return std::nullopt;
    ++line_number;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (!raw.too_long && blank(text)) continue;
    BatchLine line;
    line.text = std::move(text);
    line.number = line_number;
    line.too_long = raw.too_long;
    line.endless = raw.endless;
    return line;
  }
}

BatchSummary runBatch(std::istream& in, std::ostream* out, const std::function<PlanResult(const std::string&)>& plan,
                      const std::function<void(const PlanResult&)>& each, std::optional<double> map_ms) {
  BatchSummary summary;
  std::size_t number = 0;
  while (auto line = readBatchLine(in, number)) {
    PlanResult r;
    if (line->too_long) {
      r = refused(*line, "line " + std::to_string(line->number) + ": longer than " +
                             std::to_string(limits::kMaxBatchLineBytes) + " bytes (the limit); not planned");
    } else {
      try {
        r = plan(line->text);
      } catch (const std::exception& e) {
        r = refused(*line, "line " + std::to_string(line->number) + ": " + e.what());
      }
    }
    if (out) {
      *out << dumpLine(toJson(r, map_ms)) << "\n" << std::flush;
      if (!*out) summary.write_error = true;
    }
    if (each) each(r);
    ++summary.answered;
    if (line->endless) {
      summary.endless_line = true;
      break;
    }
    if (summary.write_error) break;
  }
  summary.read_error = in.bad();
  return summary;
}

}  // namespace s2t::planning
