#pragma once
// The one exception type of the maps module: a map or scenario file that cannot
// be used. what() reads "<source>: <problem>" so a user sees which file and why.

#include <utility>

#include "core/error.h"

namespace s2t::maps {

/// A map, scenario or path file that is missing, corrupt or invalid.
class MapError : public core::Error {
 public:
  /// `source` is the file path (or a description such as "<scenario JSON>").
  MapError(std::string source, std::string problem) : core::Error(std::move(source), std::move(problem)) {}
};

}  // namespace s2t::maps
