#pragma once
// What a command may ask, checked before the network sees it: the magnitudes
// of ../shared/COMMANDS.md ("translations from 0.1 m to 12 m", turns up to a
// full turn here), a positive distance (direction is said in words: "back
// 3 m", not "-3 m") and numbers that are numbers ("nan", "inf" are not). The
// network was never shown anything else, so an answer outside the range would
// be a motion nobody asked for: the command is refused, naming the value
// (MotionSamples::Status::kOutOfRange, the planner's kBadRequest).
//
// Units: metres and radians in the slots, as the standardizer gives them.
// Pure functions; thread-safe.

#include <optional>
#include <string>
#include <string_view>

#include "dlm/text/standardizer.h"

namespace s2t::dlm::model {

/// Why the standardized command asks for a magnitude outside the limits (core/limits.h:
/// a distance above kMaxDistance or below 0, an angle above kMaxAngleDeg), or nothing.
std::optional<std::string> magnitudeProblem(const text::StandardizedCommand& command);

/// Why the raw text holds a word that reads as a number but is none ("nan", "inf",
/// "infinity", with or without a sign; the standardizer would read "nan" as a noun), or nothing.
std::optional<std::string> notANumberProblem(std::string_view raw);

}  // namespace s2t::dlm::model
