// A written command as a person says it: the words a speech recognizer should hear.
//
// Contract
// - spokenForm() lower-cases, writes numbers in words ("2.5" -> "two point five", "165" ->
//   "a hundred and sixty five", "2 1/2" -> "two and a half", "-3" -> "minus three"), names
//   unit symbols ("m" -> "meters", "cm" -> "centimeters", "°"/"deg" -> "degrees", "ft" ->
//   "feet"; "5.5m" is split first), spells units the American way ("metres" -> "meters": the
//   same sound, one spelling for the recognizer), turns hyphens and slashes into spaces and drops
//   other punctuation (an apostrophe inside a word stays: "that's", "i'm"); "counter-clockwise"
//   and "anti-clockwise" are written as one word, as the dictionary has them.
// - Numbers of 1000 or more are left in digits (nobody asks a robot for them).
// - `wording` picks between the equivalent ways of saying a number.
// - The language model's corpus and the spoken test set are both made with it, so what the
//   recognizer learns and what it is tested on are spelled alike. Pure function: thread-safe.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/random.h"
#include "dlm/text/spoken_numbers.h"
#include "dlm/text/standardizer.h"

namespace s2t::dlm::text {

/// The words a person says for `written`, space-separated (see the contract).
std::string spokenForm(std::string_view written, const NumberWording& wording = {});

/// The same, as a list of words.
std::vector<std::string> spokenWords(std::string_view written, const NumberWording& wording = {});

/// spokenForm() of `written` as its writer meant it: nobody says a typo, so a word that
/// `pronounceable` rejects ("rigth") is said as `standardizer` corrects its spelling ("right");
/// a rejected word with no spelling correction, and every other word, as spokenForm() says it.
std::string spokenFormAsMeant(std::string_view written, const Standardizer& standardizer,
                              const std::function<bool(const std::string&)>& pronounceable,
                              const NumberWording& wording = {});

/// `spoken` (a spokenForm() sentence) with every number in it replaced by another, drawn by
/// `rng` (whole numbers to 20, multiples of five to 180, halves, quarters and tenths) and said in
/// a wording `rng` picks. A language model built on such variants does not prefer the numbers
/// its corpus happened to use: a person may say any of them, and the acoustics should decide.
std::string withOtherNumbers(const std::string& spoken, core::SplitMix64& rng);

}  // namespace s2t::dlm::text
