#pragma once
// A command set: hand-written commands with the final pose each must reach, for measuring the
// model on text no generator produced (a blind set, a user's phrasings, a regression list).
//
// Contract
// - File: UTF-8 text, tab-separated. Line 1 is exactly the header
//     command	x_m	y_m	theta_deg	parts	kind
//   then one row per command with exactly these six fields: the raw command (non-empty, no
//   tab), the expected final pose in the robot frame of ../shared/COMMANDS.md (x, y in metres,
//   heading in degrees, finite numbers), the number of parts of the directive (an integer >= 1,
//   "turn left and go forward 2 m" has 2) and a free label for breakdowns (non-empty, e.g.
//   "blind", "implicit goal"). Blank lines are skipped; a trailing '\r' is dropped, so files
//   saved on Windows read the same.
// - Anything else (no header, a wrong header, a missing or extra field, a number that does not
//   parse completely, NaN or infinity, parts < 1, no row at all, an unreadable file) throws
//   CommandSetError whose what() names the file and the 1-based line: "<path>: line 4: ...".
// - Pure: reading allocates and returns values; thread-safe.
#include <cstddef>
#include <string>
#include <vector>

#include "core/error.h"
#include "geometry/pose.h"

namespace s2t::dlm::training {

/// A command set file (or text) that cannot be used.
class CommandSetError : public core::Error {
 public:
  using core::Error::Error;
};

/// One row of a command set.
struct CommandCase {
  std::string command;
  geometry::Pose2 expected;  ///< theta in radians (the file says degrees)
  int parts = 1;
  std::string kind;
  std::size_t line = 0;  ///< 1-based line in its file, for messages
};

struct CommandSet {
  std::string source;  ///< the file path (or the name given to parseCommandSet)
  std::vector<CommandCase> cases;
};

/// The exact header line, without a line end.
const char* commandSetHeader();

/// Reads a command set file. Throws CommandSetError (see the contract).
CommandSet readCommandSet(const std::string& path);

/// Parses command set text; `source` names it in errors. Throws CommandSetError.
CommandSet parseCommandSet(const std::string& text, const std::string& source);

}  // namespace s2t::dlm::training
