#include "dlm/text/src/lexing.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>

#include "core/utf8.h"
#include "dlm/text/spoken_numbers.h"
#include "dlm/text/src/lexicon.h"

namespace s2t::dlm::text::detail {
namespace {

struct Decoded {
  std::string ascii;
  bool truncated = false;
  bool non_ascii = false;
  bool invalid_utf8 = false;
};

// The handful of non-ASCII characters that carry meaning in a command.
const char* asciiFor(unsigned code) {
  switch (code) {
    case 0xB0:
    case 0xBA:
      return " deg ";  // degree sign, ordinal often used for it
    case 0xBD:
      return " 0.5 ";  // one half
    case 0xBC:
      return " 0.25 ";  // one quarter
    case 0x2018:
    case 0x2019:
    case 0x2032:
      return "'";  // curly apostrophes, prime
    case 0x201C:
    case 0x201D:
    case 0xA0:
    case 0x2013:
    case 0x2014:
      return " ";
    default:
      break;
  }
  // Latin-1 letters lose their accent ("mètres" -> metres) so spelling and WordNet still work.
  static const char* kLatin1 = "aaaaaaaceeeeiiiidnooooo ouuuuytsaaaaaaaceeeeiiiidnooooo ouuuuyty";
  if (code >= 0xC0 && code <= 0xFF && kLatin1[code - 0xC0] != ' ') {
    static thread_local char letter[2] = {0, 0};
    letter[0] = kLatin1[code - 0xC0];
    return letter;
  }
  return nullptr;
}

// One past an escape sequence starting at text[i] (ESC): CSI "ESC [ params final", OSC
// "ESC ] ... BEL or ESC \\", or ESC and one more byte.
std::size_t escapeEnd(std::string_view text, std::size_t i) {
  if (i + 1 >= text.size()) return i + 1;
  const char kind = text[i + 1];
  std::size_t k = i + 2;
  if (kind == '[') {
    while (k < text.size() && static_cast<unsigned char>(text[k]) >= 0x20 && static_cast<unsigned char>(text[k]) < 0x40)
      ++k;  // parameter and intermediate bytes
    return k < text.size() && static_cast<unsigned char>(text[k]) >= 0x40 && static_cast<unsigned char>(text[k]) < 0x7F
               ? k + 1
               : k;
  }
  if (kind == ']') {
    while (k < text.size() && text[k] != '\a' && !(text[k] == 0x1B && k + 1 < text.size() && text[k + 1] == '\\')) ++k;
    return k >= text.size() ? k : text[k] == '\a' ? k + 1 : k + 2;
  }
  return i + 2;
}

Decoded decode(std::string_view text, std::size_t max_chars) {
  Decoded d;
  if (text.size() > max_chars) {
    // Cut at the last space before the limit so that no word is half-read.
    std::size_t cut = text.rfind(' ', max_chars);
    text = text.substr(0, cut == std::string_view::npos || cut == 0 ? max_chars : cut);
    d.truncated = true;
  }
  d.ascii.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == 0x1B) {
      // A terminal escape sequence ("\x1b[31m") is formatting, not words: its "31m" is no distance.
      i = escapeEnd(text, i);
      d.ascii.push_back(' ');
      continue;
    }
    if (c < 0x80) {
      // A line break ends a typed step as a full stop does; other control characters are spaces.
      d.ascii.push_back(c == '\n' ? ';' : c < 0x20 || c == 0x7F ? ' ' : static_cast<char>(std::tolower(c)));
      ++i;
      continue;
    }
    unsigned code = 0;
    const std::size_t len = core::utf8SequenceAt(text, i, code);
    if (len == 0) {
      d.invalid_utf8 = true;
      d.ascii.push_back(' ');
      ++i;
      continue;
    }
    d.non_ascii = true;
    const char* mapped = asciiFor(code);
    d.ascii += mapped != nullptr ? mapped : " ";
    i += len;
  }
  return d;
}

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}
bool isAlpha(char c) {
  return c >= 'a' && c <= 'z';
}

// Suffixes glued to digits ("5m", "30deg", "2nd").
std::optional<std::string> digitSuffixWord(const std::string& suffix) {
  if (suffix == "in") return std::string("inch");  // "in" alone is a preposition
  if (suffix == "st" || suffix == "nd" || suffix == "rd" || suffix == "th") return std::string();
  return std::nullopt;
}

// Splits "2.5m" into "2.5" "m"; "5in" into "5" "inch"; "2nd" into "2".
void pushToken(std::string token, Words& out) {
  while (!token.empty() && token.front() == '\'') token.erase(token.begin());
  while (!token.empty() && token.back() == '\'') token.pop_back();
  if (token.empty()) return;
  const bool numeric =
      isDigit(token[0]) || (token.size() > 1 && (token[0] == '-' || token[0] == '.') && isDigit(token[1]));
  if (!numeric) {
    out.push_back(std::move(token));
    return;
  }
  std::size_t k = 1;
  while (k < token.size() && (isDigit(token[k]) || token[k] == '.' || token[k] == '/')) ++k;
  while (k > 1 && (token[k - 1] == '.' || token[k - 1] == '/')) --k;  // "5." is "5"
  out.push_back(token.substr(0, k));
  if (k == token.size()) return;
  std::string suffix = token.substr(k);
  if (auto mapped = digitSuffixWord(suffix)) {
    if (!mapped->empty()) out.push_back(*mapped);
  } else {
    pushToken(std::move(suffix), out);
  }
}

// A list item's number closed by a bracket, "1)", kept as a word of its own (readListMarkers).
constexpr const char* kItemBracket = ")";

// A single digit or number word from 1 to 9 ("3", "three"): its value, 0 otherwise. Steps of a
// list and counts of them are small.
int smallCount(const std::string& w) {
  if (w.size() == 1 && w[0] >= '1' && w[0] <= '9') return w[0] - '0';
  const NumberWord* n = numberWord(w);
  return n != nullptr && n->kind == NumberWord::Kind::kUnit ? n->value : 0;
}

// "three steps: forward 2 m, ...", "do two things: turn right, then ...": a count of the steps
// announced before a colon at the start says how many parts follow, not how far (the count was
// read as a distance of steps). Dropped from `out`, the words so far, at the colon.
void dropAnnouncedCount(Words& out) {
  if (out.size() < 2 || !isOneOf(out.back(), {"steps", "things", "parts", "moves", "instructions", "commands"})) return;
  const bool count = smallCount(out[out.size() - 2]) >= 2;
  const std::size_t at = out.size() - 2;
  const bool first = std::all_of(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(at), [](const std::string& w) {
    return isFiller(w) || w == "," || w == kBoundary || isOneOf(w, {"do", "in", "just"});
  });
  if (count && first) out.resize(at);
}

Words lex(const std::string& s) {
  Words out;
  std::string token;
  auto flush = [&] {
    pushToken(std::move(token), out);
    token.clear();
  };
  int open_brackets = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const char prev = i > 0 ? s[i - 1] : ' ';
    const char next = i + 1 < s.size() ? s[i + 1] : ' ';
    open_brackets += c == '(' ? 1 : 0;
    if (c == ')' && open_brackets == 0 && !token.empty() &&
        std::all_of(token.begin(), token.end(), isDigit)) {  // "2)", not "(about 2)"
      flush();
      out.emplace_back(kItemBracket);
      continue;
    }
    if (c == ')' && open_brackets > 0) --open_brackets;
    if (isAlpha(c) || isDigit(c) || c == '\'') {
      token.push_back(c);
    } else if ((c == '.' || c == '/') && isDigit(next) && (isDigit(prev) || (c == '.' && token.empty()))) {
      token.push_back(c);  // decimal point or fraction bar
    } else if (c == '-' && token.empty() && isDigit(next)) {
      token.push_back(c);  // a negative number
    } else if (c == ',' && isDigit(prev) && i + 3 < s.size() && isDigit(s[i + 1]) && isDigit(s[i + 2]) &&
               isDigit(s[i + 3]) && (i + 4 >= s.size() || !isDigit(s[i + 4]))) {
      // thousands separator "1,000": dropped
    } else if (c == ',' && isDigit(prev) && isDigit(next) && std::all_of(token.begin(), token.end(), isDigit) &&
               (i + 2 >= s.size() || !isDigit(s[i + 2]) || i + 3 >= s.size() || !isDigit(s[i + 3]))) {
      token.push_back('.');  // a decimal comma, "2,5 m" as much of Europe writes 2.5 (read "2 , 5")
    } else if (c == '.' && (next == '.' || prev == '.')) {
      // "..." is a pause, not the end of a sentence: a comma ("What do I want here... okay,
      // there's the drill press" set the thinking aloud apart from the place).
      flush();
      if (next != '.' && (out.empty() || out.back() != ",")) out.emplace_back(",");
    } else if (c == '.' || c == '!' || c == '?' || c == ';' || c == '|' || ((c == '-' || c == '=') && next == '>') ||
               (c == '/' && prev == ' ' && next == ' ')) {
      // Typed steps are sentences too: "forward 2 m -> turn left", "forward 2 m / turn right".
      flush();
      out.emplace_back(kBoundary);
      if (next == '>') ++i;
    } else if (c == ',' || c == ':') {
      flush();
      if (c == ':') dropAnnouncedCount(out);
      out.emplace_back(",");
    } else {
      flush();  // spaces, hyphens, brackets, quotes, symbols
    }
  }
  flush();
  return out;
}

// The number of a list item `n` at w[i] ("2", "two"), with "step" before it or not: how many
// words, 0 when none. Its closing mark (")", ".", ",", ":") must follow.
std::size_t listItemAt(const Words& w, std::size_t i, int n) {
  const std::size_t lead = i < w.size() && w[i] == "step" ? 1 : 0;
  const std::size_t at = i + lead;
  if (at + 1 >= w.size()) return 0;
  const bool digit = w[at].size() == 1 && std::isdigit(static_cast<unsigned char>(w[at][0]));
  const bool number = smallCount(w[at]) == n && (digit || lead == 1);  // "2)", "step two,"
  const bool mark = w[at + 1] == kItemBracket || w[at + 1] == kBoundary || w[at + 1] == ",";
  return number && mark ? lead + 2 : 0;
}

// "1) forward 3 m 2) turn right 90 degrees", "1. forward 2 m 2. turn right", "Step one, turn
// left. Step two, ...": steps numbered 1, 2, 3 ... in order, the first at the start (after
// filler), are the parts of a sequence: each number and its mark become a sentence end (the
// numbers were read as distances). Fewer than two items is no list. Brackets left are dropped.
Words readListMarkers(const Words& w) {
  std::size_t first = 0;
  while (first < w.size() && (isFiller(w[first]) || w[first] == "," || w[first] == kBoundary)) ++first;
  std::vector<std::pair<std::size_t, std::size_t>> items;  // [begin, end) of each item's number
  for (std::size_t i = first; i < w.size(); ++i) {
    if (items.empty() && i > first) break;
    const std::size_t n = listItemAt(w, i, static_cast<int>(items.size()) + 1);
    if (n > 0) items.emplace_back(i, i + n), i += n - 1;
  }
  Words out;
  std::size_t item = 0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (items.size() >= 2 && item < items.size() && i == items[item].first) {
      out.emplace_back(kBoundary);
      i = items[item++].second - 1;
      continue;
    }
    if (w[i] != kItemBracket) out.push_back(w[i]);
  }
  return out;
}

// The mark expandContraction() leaves for a "'s" that may be "is" (placeOfAnS reads it).
constexpr const char* kApostropheS = "\x01s";

// "don't" -> "do not", "i'm" -> "i am", "robot's" -> "robot" (and the mark of its "'s").
void expandContraction(const std::string& w, Words& out) {
  static const std::unordered_map<std::string, Words> special = {
      {"don't", {"do", "not"}},     {"can't", {"can", "not"}}, {"won't", {"will", "not"}}, {"let's", {"let", "us"}},
      {"i'm", {"i", "am"}},         {"it's", {"it", "is"}},    {"that's", {"that", "is"}}, {"what's", {"what", "is"}},
      {"there's", {"there", "is"}}, {"here's", {"here", "is"}}};
  // As a recogniser writes them, with no apostrophe ("its a couple of meters behind you", "dont
  // go left", "youll find me ..."): read here, before any phrase, so that a phrase of the full
  // form matches ("you will find me"). "were", "well", "id" and "ill" are words of their own,
  // and "theyre" is read by its spelling ("there": "they" would be read "them").
  static const std::unordered_map<std::string, Words> unmarked = {
      {"im", {"i", "am"}},       {"its", {"it", "is"}},       {"ive", {"i", "have"}},      {"youve", {"you", "have"}},
      {"youre", {"you", "are"}}, {"thats", {"that", "is"}},   {"theres", {"there", "is"}}, {"youll", {"you", "will"}},
      {"dont", {"do", "not"}},   {"doesnt", {"does", "not"}}, {"cant", {"can", "not"}},    {"wont", {"will", "not"}},
      {"isnt", {"is", "not"}},   {"arent", {"are", "not"}}};
  if (w.find('\'') == std::string::npos) {
    if (auto it = unmarked.find(w); it != unmarked.end()) {
      out.insert(out.end(), it->second.begin(), it->second.end());
      return;
    }
    out.push_back(w);
    return;
  }
  if (auto it = special.find(w); it != special.end()) {
    out.insert(out.end(), it->second.begin(), it->second.end());
    return;
  }
  static const std::vector<std::pair<std::string, std::string>> suffixes = {
      {"n't", "not"}, {"'re", "are"}, {"'ll", "will"}, {"'ve", "have"}, {"'d", "would"}, {"'s", ""}};
  for (const auto& [suffix, expansion] : suffixes) {
    if (w.size() > suffix.size() && w.compare(w.size() - suffix.size(), suffix.size(), suffix) == 0) {
      std::string stem = w.substr(0, w.size() - suffix.size());
      stem.erase(std::remove(stem.begin(), stem.end(), '\''), stem.end());
      if (!stem.empty()) out.push_back(stem);
      if (!expansion.empty()) out.push_back(expansion);
      if (suffix == "'s" && !stem.empty()) out.push_back(kApostropheS);
      return;
    }
  }
  std::string plain = w;
  plain.erase(std::remove(plain.begin(), plain.end(), '\''), plain.end());
  if (!plain.empty()) out.push_back(plain);
}

// "Grandma's at the table", "the cart's 3 m behind you": a "'s" before a word of place or a
// number is "is"; before anything else it was a possessive ("the robot's left"), dropped.
Words placeOfAnS(const Words& w) {
  Words out;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (w[i] != kApostropheS) {
      out.push_back(w[i]);
      continue;
    }
    const std::string next = i + 1 < w.size() ? w[i + 1] : "";
    const bool place =
        isOneOf(next,
                {"at",    "on",       "in",      "behind",        "over",    "by",       "near",     "next", "beside",
                 "right", "just",     "about",   "around",        "like",    "ahead",    "straight", "to",   "up",
                 "down",  "directly", "roughly", "approximately", "waiting", "standing", "sitting"}) ||
        readDigits(next) || numberWord(next) != nullptr;
    if (place) out.emplace_back("is");
  }
  return out;
}

}  // namespace

Words lexWords(std::string_view text, const StandardizerOptions& options, StandardizedCommand& out) {
  const Decoded d = decode(text, options.max_chars);
  out.truncated = d.truncated;
  out.non_ascii = d.non_ascii;
  out.invalid_utf8 = d.invalid_utf8;
  Words words;
  std::size_t count = 0;
  for (const auto& w : readListMarkers(lex(d.ascii))) {
    // Hesitations carry no motion and do not count: twenty "um"s must not push the command's
    // own words past the cap (max_chars still bounds the work).
    if (w != kBoundary && w != "," && !isFiller(w) && ++count > options.max_words) {
      out.truncated = true;
      break;
    }
    expandContraction(w, words);
  }
  return placeOfAnS(words);
}

}  // namespace s2t::dlm::text::detail
