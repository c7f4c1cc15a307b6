#pragma once
// The project's one error base. Every file or input the project cannot use is
// reported as an Error (or a module's subclass of it: MapError, ModelError,
// DatasetError, TokenizerError, TrainingError) naming where the problem is and
// what it is, so a caller can catch one type and a user sees which file and why.
//
// what() reads "<source>: <problem>", or "<source>: <field>: <problem>" when
// the problem belongs to one field (a JSON key, a record of a file).
// Thread safety: an immutable value once constructed.

#include <stdexcept>
#include <string>

namespace s2t::core {

/// A file, stream or text that is missing, corrupt or invalid.
class Error : public std::runtime_error {
 public:
  /// `source`: the file path, or a description such as "<scenario JSON>".
  /// `field`: the part of it at fault ("" when the whole source is).
  Error(std::string source, std::string problem, std::string field = "");

  /// The file (or description) the problem was found in.
  const std::string& source() const { return source_; }
  /// The field of the source at fault; empty when the whole source is.
  const std::string& field() const { return field_; }
  /// The problem alone, without the source or field.
  const std::string& problem() const { return problem_; }

 private:
  std::string source_;
  std::string field_;
  std::string problem_;
};

}  // namespace s2t::core
