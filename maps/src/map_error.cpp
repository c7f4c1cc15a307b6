#include "maps/map_error.h"

namespace s2t::maps {

MapError::MapError(std::string source, std::string problem)
    : std::runtime_error(source + ": " + problem), source_(std::move(source)), problem_(std::move(problem)) {}

}  // namespace s2t::maps
