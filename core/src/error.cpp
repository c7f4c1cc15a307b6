#include "core/error.h"

#include <utility>

namespace s2t::core {
namespace {

std::string message(const std::string& source, const std::string& field, const std::string& problem) {
  return field.empty() ? source + ": " + problem : source + ": " + field + ": " + problem;
}

}  // namespace

Error::Error(std::string source, std::string problem, std::string field)
    : std::runtime_error(message(source, field, problem)),
      source_(std::move(source)),
      field_(std::move(field)),
      problem_(std::move(problem)) {}

}  // namespace s2t::core
