#pragma once
// Reading a whole file with a size cap, so a huge file or an endless stream
// (/dev/zero, a FIFO) is refused after at most `max_bytes + 1` bytes instead
// of filling memory. Each module turns the outcome into its own Error
// (MapError, ModelError, ...) naming the file. Thread-safe (no shared state).

#include <cstddef>
#include <string>

namespace s2t::core {

enum class ReadOutcome {
  kOk,          ///< `bytes` holds the whole file
  kCannotOpen,  ///< missing, unreadable, or a directory
  kTooLarge,    ///< more than `max_bytes` bytes (or endless)
  kReadError,   ///< the read failed part way
};

/// Reads `path` into `bytes` (binary) if it holds at most `max_bytes` bytes.
ReadOutcome readBounded(const std::string& path, std::size_t max_bytes, std::string& bytes);

/// "cannot open the file (missing, unreadable or a directory)", "the file is larger than
/// N bytes (the limit)", "read error"; empty for kOk.
std::string describe(ReadOutcome outcome, std::size_t max_bytes);

}  // namespace s2t::core
