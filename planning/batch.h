#pragma once
// A batch of commands, one a line, answered one JSON object a line, in order,
// every line with its own status: a line that cannot be planned (too long,
// bytes that are not UTF-8, a command the planner refuses) is answered, and
// the next line is read. What dlm-plan --batch runs, a function so that tests
// and fuzzers drive it without a model (the plan is a callback).
//
// Limits (core/limits.h): a line holds at most kMaxBatchLineBytes bytes; a
// longer one is answered "bad request" and its rest skipped up to the next
// newline; a rest over kMaxBatchLineSkipBytes (an endless line, /dev/zero) ends
// the batch with `endless_line` set. Blank lines are skipped unanswered; a
// trailing '\r' is dropped.
// Thread safety: one call uses its streams and callback only.

#include <cstddef>
#include <functional>
#include <istream>
#include <optional>
#include <ostream>
#include <string>

#include "planning/plan_result.h"

namespace s2t::planning {

/// One line of a batch: its text (at most the limit), and whether it was longer.
struct BatchLine {
  std::string text;
  std::size_t number = 0;  ///< 1-based line number in the input
  bool too_long = false;   ///< the line had more than kMaxBatchLineBytes bytes (text holds none of it)
  bool endless = false;    ///< its rest had no newline within kMaxBatchLineSkipBytes: the input ends here
};

/// Reads the next non-blank line of `in`, or nothing at the end of the input.
std::optional<BatchLine> readBatchLine(std::istream& in, std::size_t& line_number);

/// What a batch did.
struct BatchSummary {
  std::size_t answered = 0;   ///< lines answered (one JSON object each)
  bool endless_line = false;  ///< the input ended inside a line with no end (see above)
  bool read_error = false;    ///< the input stream failed (not at its end)
  bool write_error = false;   ///< `out` failed: answers were lost
};

/// Plans every line of `in` with `plan` and writes one JSON line per answer to `out` (null: no
/// JSON), calling `each` (if set) with every result. `plan` is called with the line's text;
/// an exception it throws is answered as kBadRequest for that line (the batch goes on).
BatchSummary runBatch(std::istream& in, std::ostream* out, const std::function<PlanResult(const std::string&)>& plan,
                      const std::function<void(const PlanResult&)>& each = {},
                      std::optional<double> map_ms = std::nullopt);

}  // namespace s2t::planning
