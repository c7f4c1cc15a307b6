#include "core/bounded_read.h"

#include <sys/stat.h>

#include <fstream>

namespace s2t::core {

ReadOutcome readBounded(const std::string& path, std::size_t max_bytes, std::string& bytes) {
  bytes.clear();
  // A directory opens as a stream on Linux and reads as nothing: refuse it by name.
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0 || S_ISDIR(info.st_mode)) return ReadOutcome::kCannotOpen;
  std::ifstream in(path, std::ios::binary);
  if (!in) return ReadOutcome::kCannotOpen;
  constexpr std::size_t kChunk = 1 << 16;
  char chunk[kChunk];
  while (in) {
    in.read(chunk, kChunk);
    bytes.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (bytes.size() > max_bytes) {
      bytes.clear();
      return ReadOutcome::kTooLarge;
    }
  }
  return in.bad() ? ReadOutcome::kReadError : ReadOutcome::kOk;
}

std::string describe(ReadOutcome outcome, std::size_t max_bytes) {
  switch (outcome) {
    case ReadOutcome::kOk:
      return "";
    case ReadOutcome::kCannotOpen:
      return "cannot open the file (missing, unreadable or a directory)";
    case ReadOutcome::kTooLarge:
      return "the file is larger than " + std::to_string(max_bytes) + " bytes (the limit; docs/RELIABILITY.md)";
    case ReadOutcome::kReadError:
      return "read error";
  }
  return "read error";
}

}  // namespace s2t::core
