// Spoken numbers and units: reading them from words, and writing them as people say them.
//
// Contract
// - One place for the number words ("zero" .. "ninety", "hundred", "thousand"), the unit words
//   and their factors to SI (metres, radians), and the inverse: a number written in words or
//   digits. The standardizer, the leaders and the paraphraser all use these tables.
// - Reading works on words already lower-cased and split (std::vector<std::string>); a reader
//   returns the value and one past the last word it consumed, or nothing.
//   Two grammars, because their callers need different things:
//   readNumber() is the standardizer's: anything a person says ("2 1/2", "-3", "two thousand",
//   "one point five", "two and a quarter"); readWritableNumber() is the paraphraser's: only the
//   forms the writers below produce (digits, numbers in words below 1000, "point" decimals,
//   "and a half"), so that a paraphrase can say the same value back exactly.
// - Units: every spelling read, with its unit; a unit's canonical symbol, kind and factor.
//   Informal spellings ("mtrs", "cms", "degs") are read only when asked for.
// - Writing: numberInWords() / numberInDigits(); the choices between equivalent forms ("a
//   hundred" or "one hundred", "and" or not, "and a half" or "point five") are the caller's.
// - Plain data and pure functions: thread-safe.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace s2t::dlm::text {

/// What a numeric slot measures.
enum class QuantityKind { kDistance, kAngle, kCount };

// ---------------------------------------------------------------------------------------------
// Number words.

/// One number word: its value and its role in a spoken number.
struct NumberWord {
  enum class Kind { kUnit, kTeen, kTen, kHundred, kThousand };  ///< ordered: a grammar compares them
  int value = 0;
  Kind kind = Kind::kUnit;
};

/// The number word `word` ("seven", "forty", "hundred"), or nullptr.
const NumberWord* numberWord(std::string_view word);

/// Every number word, smallest first: "zero" .. "nineteen", "twenty" .. "ninety", "hundred",
/// "thousand".
const std::vector<std::string>& numberWordList();

/// "zero" .. "nineteen" for 0 <= n < 20.
const std::string& onesWord(int n);
/// "twenty" .. "ninety" for 2 <= tens <= 9.
const std::string& tensWord(int tens);

// ---------------------------------------------------------------------------------------------
// Reading.

/// A number read from words: its value and one past the last word consumed.
struct ReadNumber {
  double value = 0.0;
  std::size_t end = 0;
};

/// A number in digits: "2", "-3", ".5", "2.5", "1/2"; nothing for anything else.
std::optional<double> readDigits(const std::string& word);

/// Digits with at most one inner point, no sign, no fraction bar ("12", "2.5"): the digit
/// forms numberInDigits() writes.
bool isPlainDecimal(const std::string& word);

/// A number at words[i] as anyone may say it: digits ("2.5", "2 1/2", "3 hundred"), number
/// words ("a hundred and twenty", "two thousand three hundred", "one two" is two numbers, "one
/// thirty five" is 135: "one" before a tens word says a hundred),
/// "point" decimals ("one point five", "point two five", "2 point 25"), "and a half" / "and a
/// quarter" tails. Nothing when no number starts at i.
std::optional<ReadNumber> readNumber(const std::vector<std::string>& words, std::size_t i);

/// "and a half" (+0.5), "and a quarter" (+0.25) or "and three quarters" (+0.75) at words[i], added to `value`; returns
/// the index after it, or i when there is none.
std::size_t readFractionTail(const std::vector<std::string>& words, std::size_t i, double& value);

/// A quantity said without a number before a unit word (informal spellings included): "a
/// meter" (1), "a half meter", "half a meter", "half of a meter", "half meter" (0.5), and
/// quarters the same ways, counted or not ("a quarter of a meter" 0.25, "three quarters of a
/// metre" 0.75, "one quarter foot"). `end` is the index of the unit word, which the caller
/// reads.
std::optional<ReadNumber> readImplicitQuantity(const std::vector<std::string>& words, std::size_t i);

/// A number at words[i] in the forms the writers below produce: plain digits (isPlainDecimal),
/// or words below 1000 ("a hundred and five", "twenty one") with "point" digits or "and a
/// half". Nothing when none starts at i.
std::optional<ReadNumber> readWritableNumber(const std::vector<std::string>& words, std::size_t i);

// ---------------------------------------------------------------------------------------------
// Units.

enum class SpokenUnit { kMetre, kCentimetre, kMillimetre, kKilometre, kFoot, kInch, kYard, kDegree, kRadian };

/// A unit's canonical symbol ("m", "cm", "mm", "km", "ft", "inch", "yd", "deg", "rad"), what it
/// measures and its factor to metres or radians.
struct UnitInfo {
  std::string symbol;
  QuantityKind kind = QuantityKind::kDistance;
  double factor = 1.0;
};

/// One way of writing a unit. `informal`: a shorthand only the standardizer reads ("mtrs").
struct UnitSpelling {
  std::string word;
  SpokenUnit unit = SpokenUnit::kMetre;
  bool informal = false;
};

constexpr double kMetresPerFoot = 0.3048;
constexpr double kMetresPerInch = 0.0254;

/// Every spelling, grouped by unit in SpokenUnit order, plural before singular.
const std::vector<UnitSpelling>& unitSpellings();

/// The unit `word` spells, or nothing; informal spellings only when `informal_too`.
std::optional<SpokenUnit> readUnit(std::string_view word, bool informal_too = true);

const UnitInfo& unitInfo(SpokenUnit unit);

// ---------------------------------------------------------------------------------------------
// Writing.

/// The choices between equivalent wordings of one number.
struct NumberWording {
  bool a_hundred = true;   ///< 100..199 as "a hundred ..." rather than "one hundred ..."
  bool with_and = true;    ///< "a hundred and five" rather than "a hundred five"
  bool and_a_half = true;  ///< x.5 (x > 0) as "x and a half" rather than "x point five"
};

/// 0 <= n < 1000 in words: "seven", "twenty one", "a hundred and twenty".
std::string integerInWords(int n, const NumberWording& wording = {});

/// 0 <= value < 1000 in words, to the hundredth: 2.5 -> "two and a half" or "two point five",
/// 0.25 -> "zero point two five". The caller checks the range.
std::string numberInWords(double value, const NumberWording& wording = {});

/// `value` in digits rounded to `decimals` places, trailing zeros dropped: 2 -> "2", 2.5 -> "2.5".
std::string numberInDigits(double value, int decimals = 2);

}  // namespace s2t::dlm::text
