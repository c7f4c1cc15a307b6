#pragma once
// Leaders: how a person *says* a directive, in one of 24 fixed styles.
//
// Contract: speak() turns a Directive (dlm/directive.h) into one English
// utterance, the way the style's person would say it; the same (directive,
// style, seed) always gives the same text. The text means exactly the
// directive under ../shared/COMMANDS.md: a distance is said in a unit in which
// its value is exact (so a leader who thinks in feet must be given a distance
// in whole or half feet: use chooseDistance()), numbers in digits or words,
// filler and politeness carry no motion. Training styles say a fraction
// (`compositional`) of their utterances through the composer (src/composer.h),
// which covers 1 to 3 steps, 0.1 to 12 m and turns up to 180 degrees. 14 styles are for training and 10
// for the test set; test styles also use templates and words that no training
// style ever produces (heldOutWords()); blindLeaders() are the test styles with
// yet another set (blindWords()). Units in: metres; angles: radians.
// Plain data and pure functions, thread-safe.

#include <cstdint>
#include <string>
#include <vector>

#include "dlm/synthetic/directive.h"

namespace s2t::dlm::synthetic {

/// How much a leader talks around the motion.
enum class Register { Terse, Plain, Polite, Chatty };

/// One leader's habits of speech and of choosing what to ask for.
struct LeaderStyle {
  std::string name;  ///< "train-leader-00-terse-digits", ...
  Register reg = Register::Plain;
  double word_numbers = 0.3;              ///< probability a number is said in words
  double filler = 0.1;                    ///< probability of hesitation / address filler
  double unit_weights[4] = {1, 0, 0, 0};  ///< metres, centimetres, feet, inches: how the leader thinks of distances
  double unitless = 0.0;                  ///< probability of a bare number for metres ("forward 3")
  double implicit = 0.05;                 ///< probability a translation is said as a place ("I'm on your left, 3 m")
  double vague = 0.1;                     ///< probability of "a little", "a couple", no magnitude, ...
  double sequence = 0.1;                  ///< probability of a two-part command
  /// Probability an utterance is built by the composer (src/composer.h) rather than from the
  /// templates: training styles only; test and blind styles never compose, so what they say
  /// stays what every earlier evaluation heard.
  double compositional = 0.0;
  bool held_out = false;  ///< a test style: also speaks the held-out templates and words
  bool blind = false;     ///< with held_out: the blind set's templates and words instead
};

constexpr int kTrainingLeaders = 14;
constexpr int kTestLeaders = 10;

/// The fixed catalogs.
std::vector<LeaderStyle> trainingLeaders();
std::vector<LeaderStyle> testLeaders();

/// The test styles speaking a third set of templates and words (blindWords()), kept for a
/// blind check: written before any model or standardizer rule saw them and never tuned
/// against, unlike the test set, whose failures the standardizer's direction grammar was
/// written from. Same habits (register, units, ...) as testLeaders().
std::vector<LeaderStyle> blindLeaders();

/// Words (lower case, whole tokens) that only test-set leaders say.
const std::vector<std::string>& heldOutWords();

/// Words (lower case, whole tokens) that only the blind leaders say.
const std::vector<std::string>& blindWords();

/// One utterance of `directive` by `style`. Throws std::invalid_argument for
/// an empty directive.
std::string speak(const Directive& directive, const LeaderStyle& style, std::uint64_t seed);

/// The distance (m) this leader would actually say for a rough wish of
/// `rough` metres: rounded in the unit the leader thinks in (half metres,
/// tens of centimetres, whole feet, whole inches), never below 0.1 m (COMMANDS.md's smallest
/// translation).
double chooseDistance(double rough, const LeaderStyle& style, std::uint64_t seed);

/// The turn angle (rad, magnitude) this leader would say for a rough wish:
/// a multiple of 15 degrees (or of 5 below 30), in [10, 180] degrees.
double chooseAngle(double rough, const LeaderStyle& style, std::uint64_t seed);

/// A number in words: 2 -> "two", 120 -> "a hundred and twenty" or "one
/// hundred twenty", 2.5 -> "two and a half" or "two point five", 0.25 ->
/// "zero point two five". `variant` picks among the equivalent forms.
/// Accepts 0 <= value < 1000 with at most two decimals.
std::string numberInWords(double value, int variant = 0);

/// A number in digits without trailing zeros: 2 -> "2", 2.5 -> "2.5".
std::string numberInDigits(double value);

}  // namespace s2t::dlm::synthetic
