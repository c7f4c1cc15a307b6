#include "dlm/text/spoken_form.h"

#include <cctype>
#include <cmath>
#include <map>
#include <optional>

namespace s2t::dlm::text {
namespace {

// Unit symbols and spellings, as said (American spelling: one spelling per sound).
const std::map<std::string, std::string>& unitNames() {
  static const std::map<std::string, std::string> names = {{"m", "meters"},
                                                           {"cm", "centimeters"},
                                                           {"mm", "millimeters"},
                                                           {"km", "kilometers"},
                                                           {"ft", "feet"},
                                                           {"yd", "yards"},
                                                           {"yds", "yards"},
                                                           {"deg", "degrees"},
                                                           {"degs", "degrees"},
                                                           {"°", "degrees"},
                                                           {"rad", "radians"},
                                                           {"metre", "meter"},
                                                           {"metres", "meters"},
                                                           {"centimetre", "centimeter"},
                                                           {"centimetres", "centimeters"},
                                                           {"millimetre", "millimeter"},
                                                           {"millimetres", "millimeters"},
                                                           {"kilometre", "kilometer"},
                                                           {"kilometres", "kilometers"},
                                                           {"ok", "okay"}};
  return names;
}

bool isDigitish(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) || c == '.';
}

// "5.5m" -> "5.5", "m"; "90°" -> "90", "°"; "x2" stays one piece.
std::vector<std::string> splitNumberAndUnit(const std::string& token) {
  if (token.empty() || !std::isdigit(static_cast<unsigned char>(token[0]))) return {token};
  std::size_t i = 0;
  while (i < token.size() && (isDigitish(token[i]) || token[i] == '/')) ++i;
  if (i == token.size()) return {token};
  return {token.substr(0, i), token.substr(i)};
}

std::optional<double> plainNumber(const std::string& w) {
  if (w.empty() || w.find_first_not_of("0123456789.") != std::string::npos) return std::nullopt;
  if (w.find('.') != w.rfind('.') || w == ".") return std::nullopt;
  return std::stod(w);
}

std::string fractionWords(const std::string& w) {
  if (w == "1/2") return "a half";
  if (w == "1/4") return "a quarter";
  if (w == "3/4") return "three quarters";
  if (w == "1/3") return "a third";
  return "";
}

void append(std::vector<std::string>& out, const std::string& words) {
  std::size_t at = 0;
  while (at < words.size()) {
    const std::size_t sp = words.find(' ', at);
    const std::string w = words.substr(at, sp == std::string::npos ? std::string::npos : sp - at);
    if (!w.empty()) out.push_back(w);
    if (sp == std::string::npos) break;
    at = sp + 1;
  }
}

// Lower case; hyphens, slashes between words and punctuation to spaces; the degree sign kept apart.
std::vector<std::string> rawTokens(std::string_view written) {
  std::string s;
  for (std::size_t i = 0; i < written.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(written[i]);
    if (c == 0xC2 && i + 1 < written.size() && static_cast<unsigned char>(written[i + 1]) == 0xB0) {
      s += " ° ";
      ++i;
    } else if (std::isalnum(c) || c == '\'' || c == '.' || c == '/') {
      s += static_cast<char>(std::tolower(c));
    } else if (c == '-' && i + 1 < written.size() && std::isdigit(static_cast<unsigned char>(written[i + 1])) &&
               (i == 0 || written[i - 1] == ' ')) {
      s += " minus ";
    } else {
      s += ' ';
    }
  }
  std::vector<std::string> out;
  std::string cur;
  const auto flush = [&] {
    // Sentence dots and quotes go; a decimal point or an inner apostrophe stays.
    while (!cur.empty() && (cur.back() == '.' || cur.back() == '\'' || cur.back() == '/')) cur.pop_back();
    while (!cur.empty() &&
           (cur.front() == '\'' || cur.front() == '/' ||
            (cur.front() == '.' && (cur.size() < 2 || !std::isdigit(static_cast<unsigned char>(cur[1]))))))
      cur.erase(cur.begin());
    if (cur.find('/') != std::string::npos && fractionWords(cur).empty()) {
      for (char& ch : cur)
        if (ch == '/') ch = ' ';
      append(out, cur);
    } else if (!cur.empty()) {
      for (std::string& piece : splitNumberAndUnit(cur)) out.push_back(piece);
    }
    cur.clear();
  };
  for (char c : s) {
    if (c == ' ')
      flush();
    else
      cur += c;
  }
  flush();
  return out;
}

std::vector<std::string> wordsAsSaid(std::string_view written, const NumberWording& wording) {
  const std::vector<std::string> tokens = rawTokens(written);
  std::vector<std::string> out;
  bool after_number = false;
  for (const std::string& t : tokens) {
    if (const auto v = plainNumber(t); v && *v < 1000.0) {
      append(out, numberInWords(*v, wording));
      after_number = true;
      continue;
    }
    if (const std::string f = fractionWords(t); !f.empty()) {
      append(out, after_number ? "and " + f : f);
      after_number = false;
      continue;
    }
    const auto unit = unitNames().find(t);
    // "m" is a unit only after a number (alone it may be the letter); every other symbol always.
    if (unit != unitNames().end() && (after_number || t != "m"))
      append(out, unit->second);
    else
      out.push_back(t);
    after_number = numberWord(t) != nullptr || t == "half" || t == "quarter";
  }
  return out;
}

}  // namespace

std::string spokenForm(std::string_view written, const NumberWording& wording) {
  // One spelling per sound: a hyphenated compound the dictionary also has in one word is said
  // the same either way, so the recognizer should not have to choose.
  static const std::vector<std::pair<std::string, std::string>> joined = {{"counter clockwise", "counterclockwise"},
                                                                          {"anti clockwise", "anticlockwise"}};
  std::string s;
  for (const std::string& w : wordsAsSaid(written, wording)) s += (s.empty() ? "" : " ") + w;
  for (const auto& [apart, together] : joined)
    for (std::size_t at = s.find(apart); at != std::string::npos; at = s.find(apart, at + together.size())) {
      const bool starts = at == 0 || s[at - 1] == ' ';
      const bool ends = at + apart.size() == s.size() || s[at + apart.size()] == ' ';
      if (starts && ends) s.replace(at, apart.size(), together);
    }
  return s;
}

std::vector<std::string> spokenWords(std::string_view written, const NumberWording& wording) {
  std::vector<std::string> out;
  append(out, spokenForm(written, wording));
  return out;
}

std::string spokenFormAsMeant(std::string_view written, const Standardizer& standardizer,
                              const std::function<bool(const std::string&)>& pronounceable,
                              const NumberWording& wording) {
  std::string out;
  for (const std::string& w : spokenWords(written, wording)) {
    std::string said = w;
    if (!pronounceable(w))
      for (const WordChange& c : standardizer.standardize(w).changes)
        if (c.method == WordChange::Method::kSpelling && c.from == w) said = spokenForm(c.to);
    out += (out.empty() ? "" : " ") + said;
  }
  return out;
}

std::string withOtherNumbers(const std::string& spoken, core::SplitMix64& rng) {
  std::vector<std::string> words;
  append(words, spoken);
  std::string out;
  for (std::size_t i = 0; i < words.size();) {
    const auto number = readNumber(words, i);
    std::string said;
    if (number && number->end > i) {
      const double kind = rng.uniform();
      const double value = kind < 0.4    ? double(1 + rng.next() % 20)
                           : kind < 0.7  ? 5.0 * double(1 + rng.next() % 36)
                           : kind < 0.85 ? double(rng.next() % 12) + 0.5
                           : kind < 0.93 ? double(rng.next() % 4) + 0.25
                                         : 0.1 * double(1 + rng.next() % 9);
      NumberWording wording;
      wording.a_hundred = rng.chance(0.5);
      wording.with_and = rng.chance(0.6);
      wording.and_a_half = rng.chance(0.5);
      said = numberInWords(value, wording);
      i = number->end;
    } else {
      said = words[i++];
    }
    out += (out.empty() ? "" : " ") + said;
  }
  return out;
}

}  // namespace s2t::dlm::text
