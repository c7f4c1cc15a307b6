#pragma once
// The one exception type of the maps module: a map or scenario file that cannot
// be used. what() reads "<source>: <problem>" so a user sees which file and why.

#include <stdexcept>
#include <string>

namespace s2t::maps {

/// A map, scenario or path file that is missing, corrupt or invalid.
class MapError : public std::runtime_error {
 public:
  /// `source` is the file path (or a description such as "<scenario JSON>").
  MapError(std::string source, std::string problem);

  /// The file (or description) the problem was found in.
  const std::string& source() const { return source_; }
  /// The problem alone, without the source.
  const std::string& problem() const { return problem_; }

 private:
  std::string source_;
  std::string problem_;
};

}  // namespace s2t::maps
