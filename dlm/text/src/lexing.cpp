#include "dlm/text/src/lexing.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>

#include "core/utf8.h"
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
      d.ascii.push_back(c < 0x20 || c == 0x7F ? ' ' : static_cast<char>(std::tolower(c)));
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

Words lex(const std::string& s) {
  Words out;
  std::string token;
  auto flush = [&] {
    pushToken(std::move(token), out);
    token.clear();
  };
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const char prev = i > 0 ? s[i - 1] : ' ';
    const char next = i + 1 < s.size() ? s[i + 1] : ' ';
    if (isAlpha(c) || isDigit(c) || c == '\'') {
      token.push_back(c);
    } else if ((c == '.' || c == '/') && isDigit(next) && (isDigit(prev) || (c == '.' && token.empty()))) {
      token.push_back(c);  // decimal point or fraction bar
    } else if (c == '-' && token.empty() && isDigit(next)) {
      token.push_back(c);  // a negative number
    } else if (c == ',' && isDigit(prev) && i + 3 < s.size() && isDigit(s[i + 1]) && isDigit(s[i + 2]) &&
               isDigit(s[i + 3]) && (i + 4 >= s.size() || !isDigit(s[i + 4]))) {
      // thousands separator "1,000": dropped
    } else if (c == '.' && (next == '.' || prev == '.')) {
      flush();  // "..." is hesitation, not the end of a sentence
    } else if (c == '.' || c == '!' || c == '?' || c == ';') {
      flush();
      out.emplace_back(kBoundary);
    } else if (c == ',' || c == ':') {
      flush();
      out.emplace_back(",");
    } else {
      flush();  // spaces, hyphens, brackets, quotes, symbols
    }
  }
  flush();
  return out;
}

// "don't" -> "do not", "i'm" -> "i am", "robot's" -> "robot".
void expandContraction(const std::string& w, Words& out) {
  static const std::unordered_map<std::string, Words> special = {
      {"don't", {"do", "not"}},     {"can't", {"can", "not"}}, {"won't", {"will", "not"}}, {"let's", {"let", "us"}},
      {"i'm", {"i", "am"}},         {"it's", {"it", "is"}},    {"that's", {"that", "is"}}, {"what's", {"what", "is"}},
      {"there's", {"there", "is"}}, {"here's", {"here", "is"}}};
  if (w.find('\'') == std::string::npos) {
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
      return;
    }
  }
  std::string plain = w;
  plain.erase(std::remove(plain.begin(), plain.end(), '\''), plain.end());
  if (!plain.empty()) out.push_back(plain);
}

}  // namespace

Words lexWords(std::string_view text, const StandardizerOptions& options, StandardizedCommand& out) {
  const Decoded d = decode(text, options.max_chars);
  out.truncated = d.truncated;
  out.non_ascii = d.non_ascii;
  out.invalid_utf8 = d.invalid_utf8;
  Words words;
  std::size_t count = 0;
  for (const auto& w : lex(d.ascii)) {
    // Hesitations carry no motion and do not count: twenty "um"s must not push the command's
    // own words past the cap (max_chars still bounds the work).
    if (w != kBoundary && w != "," && !isFiller(w) && ++count > options.max_words) {
      out.truncated = true;
      break;
    }
    expandContraction(w, words);
  }
  return words;
}

}  // namespace s2t::dlm::text::detail
