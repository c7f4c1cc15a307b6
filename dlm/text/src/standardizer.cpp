#include "dlm/text/standardizer.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <shared_mutex>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "dlm/text/src/direction_phrases.h"
#include "dlm/text/wordnet.h"

namespace s2t::dlm::text {
namespace {

using Words = std::vector<std::string>;

constexpr const char* kBoundary = "<b>";  // sentence end inside the pipeline
constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------------
// Built-in vocabulary. Canonical words are what the model sees; variants map onto them here
// rather than through WordNet because WordNet's first sense is wrong for a robot ("reverse"
// is first "change by reversal -> turn").

const std::vector<std::pair<std::string, std::string>>& canonicalTable() {
  static const std::vector<std::pair<std::string, std::string>> table = {
      {"go", "move"},         {"drive", "move"},     {"head", "move"},         {"walk", "move"},
      {"roll", "move"},       {"ride", "move"},      {"navigate", "move"},     {"forwards", "forward"},
      {"backward", "back"},   {"backwards", "back"}, {"reverse", "move back"}, {"anticlockwise", "counterclockwise"},
      {"farther", "further"}, {"towards", "toward"}, {"uturn", "turn around"}, {"degree", "degrees"},
  };
  return table;
}

// Motion verbs in canonical form: "and" or "," before one of them starts a new segment.
// Vectors, not sets, because their order is the spelling-correction priority.
const Words& motionVerbList() {
  static const Words w = {"move", "turn", "stop", "stay",   "wait", "hold",
                          "face", "come", "step", "return", "keep", "continue"};
  return w;
}

const Words& directionList() {
  static const Words w = {
      "forward",          "back",     "left",       "right",    "straight", "ahead", "around", "clockwise",
      "counterclockwise", "diagonal", "diagonally", "sideways", "behind",   "away",  "front",  "toward"};
  return w;
}

const std::unordered_set<std::string>& motionVerbs() {
  static const std::unordered_set<std::string> s(motionVerbList().begin(), motionVerbList().end());
  return s;
}

const std::unordered_set<std::string>& directionWords() {
  static const std::unordered_set<std::string> s(directionList().begin(), directionList().end());
  return s;
}

// Everything else the standardizer keeps as is: function words of implicit goals, vague
// quantities, negation, sequence words, number words and filler (removed later, but known so
// that it is never "corrected" into something else).
const Words& otherKnownWords() {
  static const Words w = {
      // implicit goals and function words
      "i", "am", "me", "my", "you", "your", "we", "us", "is", "are", "be", "the", "a", "an", "to", "of", "on", "in",
      "at", "from", "over", "here", "there", "it", "this", "that", "standing", "stand", "sit", "sitting", "waiting",
      "object", "dock", "door", "wall", "position", "place", "spot", "side", "way", "where", "near", "next", "beside",
      "by", "with", "for", "location", "target", "goal", "charger", "station", "person", "me", "up", "down", "all",
      "again", "once", "twice", "times", "full", "circle", "angle", "what", "where", "and", "or",
      // vague quantities
      "little", "bit", "slightly", "couple", "few", "several", "tad", "tiny", "small", "some", "more", "further",
      "much", "lot", "quite", "very", "less", "same", "half", "quarter", "about", "around", "approximately", "roughly",
      // negation and sequences
      "do", "not", "no", "don't", "then", "after", "afterwards", "afterward", "finally", "first", "followed", "which",
      "make", "take",
      // number words
      "zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven", "twelve",
      "thirteen", "fourteen", "fifteen", "sixteen", "seventeen", "eighteen", "nineteen", "twenty", "thirty", "forty",
      "fifty", "sixty", "seventy", "eighty", "ninety", "hundred", "thousand", "point",
      // filler (known so it is recognised, then removed)
      "um", "umm", "uh", "uhh", "er", "erm", "hmm", "ah", "eh", "oh", "please", "pls", "plz", "kindly", "okay", "ok",
      "alright", "hey", "hi", "hello", "robot", "thanks", "thank", "could", "would", "can", "will", "want", "like",
      "need", "so", "well", "just", "only", "now", "yeah", "yes", "sure", "actually", "basically", "buddy", "let", "if", "when",
      "ready", "mind", "good", "great", "sorry", "excuse"};
  return w;
}

struct Unit {
  std::string name;  // canonical unit word for text without a number
  QuantityKind kind;
  double factor;  // to metres or radians
};

// Ordered (the vocabulary's order must not depend on the standard library's hashing).
const std::vector<std::pair<std::string, Unit>>& unitList() {
  static const std::vector<std::pair<std::string, Unit>> t = [] {
    std::vector<std::pair<std::string, Unit>> u;
    auto add = [&u](std::initializer_list<const char*> names, Unit unit) {
      for (const char* n : names) u.emplace_back(n, unit);
    };
    add({"meters", "meter", "metres", "metre", "m", "mtr", "mtrs"}, {"m", QuantityKind::kDistance, 1.0});
    add({"centimeters", "centimeter", "centimetres", "centimetre", "cm", "cms"}, {"cm", QuantityKind::kDistance, 0.01});
    add({"millimeters", "millimeter", "millimetres", "millimetre", "mm"}, {"mm", QuantityKind::kDistance, 0.001});
    add({"kilometers", "kilometer", "kilometres", "kilometre", "km"}, {"km", QuantityKind::kDistance, 1000.0});
    add({"feet", "foot", "ft"}, {"ft", QuantityKind::kDistance, 0.3048});
    add({"inches", "inch"}, {"inch", QuantityKind::kDistance, 0.0254});
    add({"yards", "yard", "yd", "yds"}, {"yd", QuantityKind::kDistance, 0.9144});
    add({"degrees", "deg", "degs"}, {"deg", QuantityKind::kAngle, kPi / 180.0});
    add({"radians", "radian", "rad", "rads"}, {"rad", QuantityKind::kAngle, 1.0});
    return u;
  }();
  return t;
}

const std::unordered_map<std::string, Unit>& unitTable() {
  static const std::unordered_map<std::string, Unit> t(unitList().begin(), unitList().end());
  return t;
}

// Canonical unit word written after <num>: one word per kind, the value carries the scale.
const char* slotUnitWord(QuantityKind kind) {
  switch (kind) {
    case QuantityKind::kDistance:
      return "m";
    case QuantityKind::kAngle:
      return "deg";
    case QuantityKind::kCount:
      return "";
  }
  return "";
}

// Suffixes glued to digits ("5m", "30deg", "2nd").
std::optional<std::string> digitSuffixWord(const std::string& suffix) {
  if (suffix == "in") return std::string("inch");  // "in" alone is a preposition
  if (suffix == "st" || suffix == "nd" || suffix == "rd" || suffix == "th") return std::string();
  return std::nullopt;
}

struct NumberWord {
  int value;
  enum Type { kUnit, kTeen, kTen, kHundred, kThousand } type;
};

const std::unordered_map<std::string, NumberWord>& numberWords() {
  static const std::unordered_map<std::string, NumberWord> m = {
      {"zero", {0, NumberWord::kUnit}},         {"one", {1, NumberWord::kUnit}},
      {"two", {2, NumberWord::kUnit}},          {"three", {3, NumberWord::kUnit}},
      {"four", {4, NumberWord::kUnit}},         {"five", {5, NumberWord::kUnit}},
      {"six", {6, NumberWord::kUnit}},          {"seven", {7, NumberWord::kUnit}},
      {"eight", {8, NumberWord::kUnit}},        {"nine", {9, NumberWord::kUnit}},
      {"ten", {10, NumberWord::kTeen}},         {"eleven", {11, NumberWord::kTeen}},
      {"twelve", {12, NumberWord::kTeen}},      {"thirteen", {13, NumberWord::kTeen}},
      {"fourteen", {14, NumberWord::kTeen}},    {"fifteen", {15, NumberWord::kTeen}},
      {"sixteen", {16, NumberWord::kTeen}},     {"seventeen", {17, NumberWord::kTeen}},
      {"eighteen", {18, NumberWord::kTeen}},    {"nineteen", {19, NumberWord::kTeen}},
      {"twenty", {20, NumberWord::kTen}},       {"thirty", {30, NumberWord::kTen}},
      {"forty", {40, NumberWord::kTen}},        {"fifty", {50, NumberWord::kTen}},
      {"sixty", {60, NumberWord::kTen}},        {"seventy", {70, NumberWord::kTen}},
      {"eighty", {80, NumberWord::kTen}},       {"ninety", {90, NumberWord::kTen}},
      {"hundred", {100, NumberWord::kHundred}}, {"thousand", {1000, NumberWord::kThousand}},
  };
  return m;
}

// Multi-word rewrites, longest first within each table. Filler maps to nothing.
struct Rewrite {
  Words from;
  Words to;
};

const std::vector<Rewrite>& fillerRewrites() {
  static const std::vector<Rewrite> r = [] {
    std::vector<Rewrite> v = {
        {{"i", "would", "like", "you", "to"}, {}},
        {{"would", "you", "mind"}, {}},
        {{"i", "want", "you", "to"}, {}},
        {{"i", "need", "you", "to"}, {}},
        {{"when", "you", "are", "ready"}, {}},
        {{"if", "you", "can"}, {}},
        {{"if", "you", "could"}, {}},
        {{"could", "you"}, {}},
        {{"can", "you"}, {}},
        {{"would", "you"}, {}},
        {{"will", "you"}, {}},
        {{"thank", "you"}, {}},
        {{"go", "ahead", "and"}, {}},
        {{"for", "me"}, {}},
        {{"hey", "robot"}, {}},
        {{"let", "us"}, {}},
        {{"you", "know"}, {}},
        {{"i", "mean"}, {}},
        {{"excuse", "me"}, {}},
        {{"be", "so", "kind", "as", "to"}, {}},
        {{"be", "so", "kind", "and"}, {}},
        {{"that", "is", "it"}, {}},
        {{"that", "is", "all"}, {}},
    };
    for (const char* w : {"um",  "umm",    "uh",       "uhh",       "er",     "erm",  "hmm",  "ah",      "eh",
                          "oh",  "please", "pls",      "plz",       "kindly", "okay", "ok",   "alright", "hey",
                          "hi",  "hello",  "robot",    "thanks",    "so",     "well", "just", "only", "now",     "yeah",
                          "yes", "sure",   "actually", "basically", "buddy",  "like", "good", "great",   "sorry"}) {
      v.push_back({{w}, {}});
    }
    return v;
  }();
  return r;
}

const std::vector<Rewrite>& phraseRewrites() {
  static const std::vector<Rewrite> r = {
      {{"make", "a", "u", "turn"}, {"turn", "around"}},
      {{"do", "a", "u", "turn"}, {"turn", "around"}},
      {{"make", "a", "turn", "around"}, {"turn", "around"}},
      {{"do", "a", "turn", "around"}, {"turn", "around"}},
      {{"a", "little", "bit"}, {"a", "little"}},
      {{"a", "tiny", "bit"}, {"a", "bit"}},
      {{"u", "turn"}, {"turn", "around"}},
      {{"about", "face"}, {"turn", "around"}},
      {{"counter", "clockwise"}, {"counterclockwise"}},
      {{"anti", "clockwise"}, {"counterclockwise"}},
      {{"back", "up"}, {"move", "back"}},
      {{"a", "tad"}, {"a", "bit"}},
      {{"a", "touch"}, {"a", "bit"}},  // WordNet's verb "touch" would make it a move
      {{"straight", "on"}, {"forward"}},
      {{"at", "your", "back"}, {"behind", "you"}},
      // "nudge" says how much, not how (WordNet makes it a push, a move): "nudge left" is a
      // slight turn like "slightly left", "nudge forward" a small move.
      {{"nudge"}, {"slightly"}},
      // Where the person is: one wording for the goal phrases.
      {{"my", "position", "is"}, {"i", "am"}},
      {{"you", "will", "find", "me"}, {"i", "am"}},
      {{"you", "can", "find", "me"}, {"i", "am"}},
      {{"object", "sit"}, {"object", "is"}},
      {{"object", "stand"}, {"object", "is"}},
      {{"object", "lie"}, {"object", "is"}},
  };
  return r;
}

// Sequence markers that end a segment (consumed).
const std::vector<Words>& sequenceMarkers() {
  static const std::vector<Words> m = {{"and", "after", "that"},
                                       {"and", "then"},
                                       {"after", "that"},
                                       {"after", "which"},
                                       {"followed", "by"},
                                       {"and", "finally"},
                                       {"then"},
                                       {"afterwards"},
                                       {"afterward"},
                                       {"finally"},
                                       {kBoundary}};
  return m;
}

// ---------------------------------------------------------------------------------------------
// Text to ASCII words.

struct Decoded {
  std::string ascii;
  bool truncated = false;
  bool non_ascii = false;
  bool invalid_utf8 = false;
};

// Length of a valid UTF-8 sequence at s[i], 0 when invalid; `code` receives the code point.
std::size_t utf8Sequence(std::string_view s, std::size_t i, unsigned& code) {
  const auto b0 = static_cast<unsigned char>(s[i]);
  const std::size_t len = b0 >= 0xF5 ? 0 : b0 >= 0xF0 ? 4 : b0 >= 0xE0 ? 3 : b0 >= 0xC2 ? 2 : 0;
  if (len == 0 || i + len > s.size()) return 0;
  code = b0 & (0xFF >> (len + 1));
  for (std::size_t k = 1; k < len; ++k) {
    const auto b = static_cast<unsigned char>(s[i + k]);
    if ((b & 0xC0) != 0x80) return 0;
    code = (code << 6) | (b & 0x3F);
  }
  const bool overlong = (len == 3 && code < 0x800) || (len == 4 && code < 0x10000);
  if (overlong || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
  return len;
}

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
    if (c < 0x80) {
      d.ascii.push_back(c < 0x20 || c == 0x7F ? ' ' : static_cast<char>(std::tolower(c)));
      ++i;
      continue;
    }
    unsigned code = 0;
    const std::size_t len = utf8Sequence(text, i, code);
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

bool matchesAt(const Words& words, std::size_t i, const Words& pattern) {
  if (i + pattern.size() > words.size()) return false;
  for (std::size_t k = 0; k < pattern.size(); ++k) {
    if (words[i + k] != pattern[k]) return false;
  }
  return true;
}

Words applyRewrites(const Words& words, const std::vector<Rewrite>& rewrites) {
  Words out;
  out.reserve(words.size());
  for (std::size_t i = 0; i < words.size();) {
    const Rewrite* hit = nullptr;
    for (const auto& r : rewrites) {
      if (matchesAt(words, i, r.from) && (hit == nullptr || r.from.size() > hit->from.size())) hit = &r;
    }
    if (hit == nullptr) {
      out.push_back(words[i++]);
      continue;
    }
    out.insert(out.end(), hit->to.begin(), hit->to.end());
    i += hit->from.size();
  }
  return out;
}

// Optimal string alignment distance (a transposition costs 1: "rigth" -> "right"), with an
// early exit once every cell of a row exceeds `limit`.
std::size_t editDistance(const std::string& a, const std::string& b, std::size_t limit) {
  const std::size_t n = a.size(), m = b.size();
  if ((n > m ? n - m : m - n) > limit) return limit + 1;
  std::vector<std::size_t> prev2(m + 1), prev(m + 1), cur(m + 1);
  for (std::size_t j = 0; j <= m; ++j) prev[j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    cur[0] = i;
    std::size_t row_min = cur[0];
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        cur[j] = std::min(cur[j], prev2[j - 2] + 1);
      }
      row_min = std::min(row_min, cur[j]);
    }
    if (row_min > limit) return limit + 1;
    prev2.swap(prev);
    prev.swap(cur);
  }
  return prev[m];
}

std::size_t spellingLimit(std::size_t length) {
  return length < 3 ? 0 : length < 6 ? 1 : 2;
}

// ---------------------------------------------------------------------------------------------
// Numbers.

std::optional<double> parseDigits(const std::string& w) {
  if (w.empty() || !(isDigit(w[0]) || w[0] == '-' || w[0] == '.')) return std::nullopt;
  const auto slash = w.find('/');
  const char* begin = w.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (slash != std::string::npos) {
    if (end != begin + slash) return std::nullopt;
    const double den = std::strtod(begin + slash + 1, &end);
    if (*end != '\0' || den == 0.0) return std::nullopt;
    return v / den;
  }
  if (end == begin || *end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

struct ParsedNumber {
  double value = 0.0;
  std::size_t end = 0;  // one past the last word consumed
};

// Digits after "point": "five" -> .5, "two five" -> .25, "25" -> .25.
std::size_t parseDecimals(const Words& w, std::size_t i, double& fraction) {
  const auto& nw = numberWords();
  if (i < w.size() && !w[i].empty() && isDigit(w[i][0]) && w[i].find_first_not_of("0123456789") == std::string::npos) {
    fraction = std::strtod(("0." + w[i]).c_str(), nullptr);
    return i + 1;
  }
  double scale = 0.1;
  fraction = 0.0;
  std::size_t k = i;
  for (; k < w.size(); ++k) {
    auto it = nw.find(w[k]);
    if (it == nw.end() || it->second.type != NumberWord::kUnit) break;
    fraction += scale * it->second.value;
    scale /= 10.0;
  }
  return k;
}

// "and a half", "and a quarter" after a number.
std::size_t parseFractionTail(const Words& w, std::size_t i, double& value) {
  if (matchesAt(w, i, {"and", "a", "half"})) {
    value += 0.5;
    return i + 3;
  }
  if (matchesAt(w, i, {"and", "a", "quarter"})) {
    value += 0.25;
    return i + 3;
  }
  return i;
}

// Number words: "a hundred and twenty", "twenty five", "two thousand three hundred".
std::optional<ParsedNumber> parseNumberWords(const Words& w, std::size_t i) {
  const auto& nw = numberWords();
  double total = 0.0, current = 0.0;
  std::size_t k = i;
  bool any = false;
  NumberWord::Type last = NumberWord::kThousand;
  if (k < w.size() && (w[k] == "a" || w[k] == "an") && k + 1 < w.size() &&
      (w[k + 1] == "hundred" || w[k + 1] == "thousand")) {
    current = 1.0;
    ++k;
  }
  while (k < w.size()) {
    if (w[k] == "and" && any && (last == NumberWord::kHundred || last == NumberWord::kThousand) && k + 1 < w.size()) {
      auto nx = nw.find(w[k + 1]);
      if (nx != nw.end() && nx->second.type <= NumberWord::kTen) {
        ++k;
        continue;
      }
      break;
    }
    auto it = nw.find(w[k]);
    if (it == nw.end()) break;
    const NumberWord n = it->second;
    const bool follows_small = any && (last == NumberWord::kUnit || last == NumberWord::kTeen);
    if (n.type == NumberWord::kHundred) {
      current = (current == 0.0 ? 1.0 : current) * 100.0;
    } else if (n.type == NumberWord::kThousand) {
      total += (current == 0.0 ? 1.0 : current) * 1000.0;
      current = 0.0;
    } else if (follows_small || (any && last == NumberWord::kTen && n.type != NumberWord::kUnit)) {
      break;  // "one two" or "twenty thirty" are two numbers
    } else {
      current += n.value;
    }
    any = true;
    last = n.type;
    ++k;
  }
  if (!any) return std::nullopt;
  return ParsedNumber{total + current, k};
}

std::optional<ParsedNumber> parseNumber(const Words& w, std::size_t i) {
  std::optional<ParsedNumber> n;
  if (auto d = parseDigits(w[i])) {
    n = ParsedNumber{*d, i + 1};
    // "2 1/2": a whole number followed by a fraction is one number.
    if (n->end < w.size() && w[n->end].find('/') != std::string::npos && std::floor(*d) == *d) {
      if (auto f = parseDigits(w[n->end]); f && *f > 0.0 && *f < 1.0) {
        n->value += *d < 0 ? -*f : *f;
        ++n->end;
      }
    }
    if (n->end < w.size() && (w[n->end] == "hundred" || w[n->end] == "thousand")) {
      n->value *= w[n->end] == "hundred" ? 100.0 : 1000.0;
      ++n->end;
    }
  } else if (w[i] == "point" && i + 1 < w.size()) {
    double fraction = 0.0;
    const std::size_t end = parseDecimals(w, i + 1, fraction);
    if (end == i + 1) return std::nullopt;
    return ParsedNumber{fraction, end};
  } else {
    n = parseNumberWords(w, i);
  }
  if (!n) return std::nullopt;
  if (n->end + 1 < w.size() && w[n->end] == "point") {
    double fraction = 0.0;
    const std::size_t end = parseDecimals(w, n->end + 1, fraction);
    if (end > n->end + 1) {
      n->value += n->value < 0 ? -fraction : fraction;
      n->end = end;
    }
  }
  n->end = parseFractionTail(w, n->end, n->value);
  return n;
}

const Unit* unitAt(const Words& w, std::size_t i) {
  if (i >= w.size()) return nullptr;
  auto it = unitTable().find(w[i]);
  return it == unitTable().end() ? nullptr : &it->second;
}

// A quantity said without digits or number words: "a meter", "half a meter", "a half meter".
std::optional<ParsedNumber> parseImplicitQuantity(const Words& w, std::size_t i) {
  const bool article = w[i] == "a" || w[i] == "an";
  if (article && unitAt(w, i + 1) != nullptr) return ParsedNumber{1.0, i + 1};
  if (article && i + 1 < w.size() && w[i + 1] == "half" && unitAt(w, i + 2) != nullptr) {
    return ParsedNumber{0.5, i + 2};
  }
  if (w[i] != "half") return std::nullopt;
  for (const Words& link : {Words{"of", "a"}, Words{"of", "an"}, Words{"a"}, Words{"an"}, Words{}}) {
    if (matchesAt(w, i + 1, link) && unitAt(w, i + 1 + link.size()) != nullptr) {
      return ParsedNumber{0.5, i + 1 + link.size()};
    }
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------

struct Mapping {
  Words to;  // empty: unknown
  bool changed = false;
  WordChange::Method method = WordChange::Method::kCanonical;
};

}  // namespace

const char* toString(StandardizeStatus status) {
  switch (status) {
    case StandardizeStatus::kOk:
      return "ok";
    case StandardizeStatus::kEmpty:
      return "empty";
    case StandardizeStatus::kNotAMotion:
      return "not a motion";
  }
  return "unknown";
}

struct Standardizer::Impl {
  StandardizerOptions options;
  std::unordered_map<std::string, std::string> canonical;
  std::unordered_set<std::string> known;
  Words spelling_targets;  // motion words first: they win ties
  mutable std::shared_mutex cache_mutex;
  mutable std::unordered_map<std::string, Mapping> cache;

  explicit Impl(StandardizerOptions o) : options(std::move(o)) {
    for (const auto& [from, to] : canonicalTable()) canonical.emplace(from, to);
    for (const auto& w : builtinVocabulary()) known.insert(w);
    Words others;
    for (const auto& w : options.extra_vocabulary) {
      if (w.empty() || w[0] == '<' || w[0] == '[' || w.size() > WordNet::kMaxWordLength) continue;
      if (known.insert(w).second) others.push_back(w);
    }
    // Spelling targets: motion words first (they win ties), then units, numbers and content
    // words. Filler and short function words are left out: "caf" must not become "can".
    Words motion, rest;
    for (const auto& w : builtinVocabulary()) {
      if (w.size() < 3 || w.find('\'') != std::string::npos || isFiller(w)) continue;
      if (isMotionWord(canonicalOf(w))) {
        motion.push_back(w);
      } else if (w.size() >= 4 || unitTable().count(w) > 0 || numberWords().count(w) > 0) {
        rest.push_back(w);
      }
    }
    spelling_targets = motion;
    spelling_targets.insert(spelling_targets.end(), rest.begin(), rest.end());
    for (const auto& w : others) {
      if (w.size() >= 3) spelling_targets.push_back(w);
    }
  }

  static bool isFiller(const std::string& w) {
    for (const auto& r : fillerRewrites()) {
      if (r.from.size() == 1 && r.from[0] == w) return true;
    }
    return w == "could" || w == "would" || w == "can" || w == "will" || w == "want" || w == "need" || w == "thank" ||
           w == "let" || w == "mind" || w == "ready";
  }

  std::string canonicalOf(const std::string& w) const {
    auto it = canonical.find(w);
    return it == canonical.end() ? w : it->second;
  }

  static Words split(const std::string& phrase) {
    Words out;
    std::size_t start = 0;
    while (start <= phrase.size()) {
      std::size_t sp = phrase.find(' ', start);
      if (sp == std::string::npos) sp = phrase.size();
      if (sp > start) out.push_back(phrase.substr(start, sp - start));
      start = sp + 1;
    }
    return out;
  }

  Mapping knownWord(const std::string& w, WordChange::Method method, bool changed) const {
    const std::string c = canonicalOf(w);
    return Mapping{split(c), changed || c != w, method};
  }

  // A verb WordNet may map onto: the few unambiguous motion verbs, or a "verb direction"
  // expression such as "move back" or "go forward".
  bool isVerbTarget(const std::string& w) const {
    static const std::unordered_set<std::string> verbs = {"move", "go",    "travel", "turn",
                                                          "stop", "drive", "walk",   "stay"};
    static const std::unordered_set<std::string> dirs = {"forward",   "forwards", "back", "backward",
                                                         "backwards", "ahead",    "left", "right"};
    const auto sp = w.find(' ');
    if (sp == std::string::npos) return verbs.count(w) > 0;
    if (verbIdioms().count(w) > 0) return true;
    const std::string v = w.substr(0, sp), d = w.substr(sp + 1);
    return (v == "move" || v == "go" || v == "travel" || v == "drive") && dirs.count(d) > 0;
  }

  // Canonical form of a WordNet target: "travel" is only a target, never a vocabulary word
  // (it is one of the leaders' held-out words).
  std::string targetCanonical(const std::string& w) const {
    return w == "travel" ? std::string("move") : canonicalOf(w);
  }

  // WordNet verb expressions that mean a canonical motion word ("freeze" = "stop dead").
  static const std::unordered_map<std::string, std::string>& verbIdioms() {
    static const std::unordered_map<std::string, std::string> m = {
        {"stop dead", "stop"}, {"stand still", "stay"}, {"stay put", "stay"}, {"hold still", "stay"}};
    return m;
  }

  // Motion adverbs, and "slightly": our paraphraser offers its WordNet synonym "somewhat",
  // which used to be dropped, leaving "turn left" (90 degrees) for a slight turn.
  static bool isAdverbTarget(const std::string& w) {
    static const std::unordered_set<std::string> adverbs = {"forward",   "forwards", "ahead",     "backward",
                                                            "backwards", "around",   "clockwise", "counterclockwise",
                                                            "straight",  "sideways", "slightly"};
    return adverbs.count(w) > 0;
  }

  // WordNet::relate() for verbs, except that "turn" is accepted as a hypernym only in its
  // rotation sense: "freeze" ("change state, turn") and "correct" must not become turns.
  std::optional<WordRelation> relateVerb(const std::string& w) const {
    constexpr std::size_t kMaxSenses = 4, kDepth = 2;
    const auto senses = WordNet::instance().senses(w, PartOfSpeech::kVerb, kMaxSenses);
    // Single-word synonyms first: "proceed" is "move" (its "go forward" sense would add a
    // direction that "proceed 2 m leftward" does not have); then expressions ("move back").
    for (const bool multiword : {false, true}) {
      for (std::size_t s = 0; s < senses.size(); ++s) {
        for (const auto& syn : senses[s].synonyms) {
          const bool is_multiword = syn.find(' ') != std::string::npos;
          if (is_multiword == multiword && syn != w && isVerbTarget(syn)) {
            return WordRelation{syn, WordRelation::Kind::kSynonym, PartOfSpeech::kVerb, s, 0};
          }
        }
      }
    }
    for (std::size_t d = 0; d < kDepth; ++d) {
      for (std::size_t s = 0; s < senses.size(); ++s) {
        if (d >= senses[s].hypernyms.size()) continue;
        const auto& level = senses[s].hypernyms[d];
        for (const auto& h : level) {
          // "turn" counts only as the rotation synset, where it stands alone; with company it
          // is "change state, turn" or "change by reversal, turn, reverse".
          if (h == "turn" && level.size() > 1) continue;
          if (isVerbTarget(h)) return WordRelation{h, WordRelation::Kind::kHypernym, PartOfSpeech::kVerb, s, d + 1};
        }
      }
    }
    return std::nullopt;
  }

  std::optional<Mapping> viaWordNet(const std::string& w) const {
    const WordNet& wn = WordNet::instance();
    if (!wn.available()) return std::nullopt;
    for (PartOfSpeech pos :
         {PartOfSpeech::kVerb, PartOfSpeech::kNoun, PartOfSpeech::kAdjective, PartOfSpeech::kAdverb}) {
      for (const auto& base : wn.baseForms(w, pos)) {
        if (base != w && known.count(base) > 0) return knownWord(base, WordChange::Method::kLemma, true);
      }
    }
    auto rel = relateVerb(w);
    if (!rel) {
      RelateOptions adverbs;
      adverbs.order = {PartOfSpeech::kAdverb};
      adverbs.hypernym_depth = 0;
      rel = wn.relate(w, isAdverbTarget, adverbs);
    }
    if (!rel) return std::nullopt;
    Words to;
    if (auto idiom = verbIdioms().find(rel->known); idiom != verbIdioms().end()) {
      to.push_back(idiom->second);
    } else {
      for (const auto& part : split(rel->known)) {
        for (const auto& c : split(targetCanonical(part))) to.push_back(c);
      }
    }
    const auto method =
        rel->kind == WordRelation::Kind::kSynonym ? WordChange::Method::kSynonym : WordChange::Method::kHypernym;
    return Mapping{to, true, method};
  }

  bool wordNetKnowsCommonWord(const std::string& w) const {
    const WordNet& wn = WordNet::instance();
    if (!wn.knows(w)) return false;
    int tagged = 0;
    for (int p = 1; p <= 4; ++p) tagged += wn.taggedCount(w, static_cast<PartOfSpeech>(p));
    return tagged > 0;
  }

  std::optional<Mapping> viaSpelling(const std::string& w) const {
    std::size_t limit = spellingLimit(w.size());
    if (limit == 0 || (options.use_wordnet && wordNetKnowsCommonWord(w))) return std::nullopt;
    // A rare word WordNet knows ("tern", "smidge") is a typo only when one edit away.
    if (options.use_wordnet && WordNet::instance().knows(w)) limit = 1;
    const std::string* best = nullptr;
    std::size_t best_d = limit + 1;
    for (const auto& t : spelling_targets) {
      const std::size_t d = editDistance(w, t, best_d - 1);
      if (d < best_d) {
        best_d = d;
        best = &t;
        if (d == 1) break;  // targets are ordered by priority: the first distance-1 hit wins
      }
    }
    if (best == nullptr || best_d > limit) return std::nullopt;
    return knownWord(*best, WordChange::Method::kSpelling, true);
  }

  // "leftward", "rightwards": a direction with the suffix -ward(s).
  std::optional<Mapping> viaDirectionSuffix(const std::string& w) const {
    for (const std::string suffix : {"wards", "ward"}) {
      if (w.size() <= suffix.size() || w.compare(w.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
      const std::string stem = canonicalOf(w.substr(0, w.size() - suffix.size()));
      if (directionWords().count(stem) > 0) return knownWord(stem, WordChange::Method::kLemma, true);
    }
    return std::nullopt;
  }

  // Concrete nouns the vocabulary does not list become a class word through their WordNet
  // hypernyms, so "the crate is 3 m to your left" keeps its shape: "the object is ...".
  std::optional<Mapping> viaNounClass(const std::string& w) const {
    static const std::vector<std::pair<std::string, std::string>> classes = {{"small indefinite quantity", "bit"},
                                                                             {"person", "person"},
                                                                             {"physical object", "object"},
                                                                             {"artifact", "object"}};
    constexpr std::size_t kMaxSenses = 3;
    for (const auto& sense : WordNet::instance().senses(w, PartOfSpeech::kNoun, kMaxSenses)) {
      for (const auto& level : sense.hypernyms) {
        for (const auto& [hypernym, word] : classes) {
          if (std::find(level.begin(), level.end(), hypernym) != level.end()) {
            return Mapping{{word}, true, WordChange::Method::kHypernym};
          }
        }
      }
    }
    return std::nullopt;
  }

  Mapping computeMapping(const std::string& w) const {
    if (known.count(w) > 0 || canonical.count(w) > 0) {
      return knownWord(w, WordChange::Method::kCanonical, false);
    }
    if (w.size() > WordNet::kMaxWordLength) return {};
    if (auto m = viaDirectionSuffix(w)) return *m;
    if (options.use_wordnet) {
      if (auto m = viaWordNet(w)) return *m;
    }
    // Spelling before noun classes: a rare WordNet word ("tern") is more likely a typo.
    if (options.spelling_correction) {
      if (auto m = viaSpelling(w)) return *m;
    }
    if (options.use_wordnet) {
      if (auto m = viaNounClass(w)) return *m;
    }
    return {};
  }

  // A pair that WordNet lists as one verb ("stay put"), tried when either word is unknown.
  std::optional<Mapping> mapPair(const std::string& a, const std::string& b) const {
    // Only when the second word is unknown: "spin around" must keep its "around".
    if (!options.use_wordnet || known.count(b) > 0 || canonical.count(b) > 0) return std::nullopt;
    const std::string key = a + " " + b;  // single words never contain a space: no clash
    Mapping m = cached(key, [&] {
      if (!WordNet::instance().contains(key, PartOfSpeech::kVerb)) return Mapping{};
      auto rel = relateVerb(key);
      if (!rel) return Mapping{};
      auto idiom = verbIdioms().find(rel->known);
      Words to = idiom != verbIdioms().end() ? Words{idiom->second} : Words{};
      if (to.empty()) {
        for (const auto& part : split(rel->known)) {
          for (const auto& c : split(targetCanonical(part))) to.push_back(c);
        }
      }
      return Mapping{
          to, true,
          rel->kind == WordRelation::Kind::kSynonym ? WordChange::Method::kSynonym : WordChange::Method::kHypernym};
    });
    if (m.to.empty()) return std::nullopt;
    return m;
  }

  template <typename F>
  Mapping cached(const std::string& key, F&& compute) const {
    {
      std::shared_lock<std::shared_mutex> lock(cache_mutex);
      if (auto it = cache.find(key); it != cache.end()) return it->second;
    }
    Mapping m = compute();
    std::unique_lock<std::shared_mutex> lock(cache_mutex);
    if (cache.size() > 100000) cache.clear();  // bounded against adversarial input
    cache.emplace(key, m);
    return m;
  }

  Mapping map(const std::string& w) const {
    return cached(w, [&] { return computeMapping(w); });
  }

  Words mapWords(const Words& words, StandardizedCommand& out) const {
    Words mapped;
    mapped.reserve(words.size());
    for (std::size_t i = 0; i < words.size(); ++i) {
      const std::string& w = words[i];
      if (w == kBoundary || w == "," || parseDigits(w)) {
        mapped.push_back(w);
        continue;
      }
      std::optional<Mapping> pair;
      if (i + 1 < words.size()) pair = mapPair(w, words[i + 1]);
      if (pair) {
        out.changes.push_back({w + " " + words[i + 1], join(pair->to), pair->method});
        mapped.insert(mapped.end(), pair->to.begin(), pair->to.end());
        ++i;
        continue;
      }
      const Mapping m = map(w);
      if (m.to.empty()) {
        // A 2,000-character "word" is reported by its start only.
        out.unknown_words.push_back(w.size() > WordNet::kMaxWordLength ? w.substr(0, WordNet::kMaxWordLength) + "..."
                                                                       : w);
        if (options.keep_unknown_words) mapped.push_back(w);
        continue;
      }
      if (m.changed) {
        std::string to;
        for (const auto& t : m.to) to += (to.empty() ? "" : " ") + t;
        out.changes.push_back({w, to, m.method});
      }
      mapped.insert(mapped.end(), m.to.begin(), m.to.end());
    }
    return mapped;
  }

  // Numbers and units to "<num> unit" with slots; each slot's segment is set later.
  Words extractNumbers(const Words& w, std::vector<NumericSlot>& slots) const {
    Words out;
    for (std::size_t i = 0; i < w.size();) {
      std::optional<ParsedNumber> n = parseImplicitQuantity(w, i);
      if (!n) n = parseNumber(w, i);
      if (!n) {
        const Unit* unit = unitAt(w, i);
        out.push_back(unit != nullptr ? unit->name : w[i]);
        ++i;
        continue;
      }
      NumericSlot slot;
      slot.spoken = n->value;
      std::size_t end = n->end;
      const Unit* unit = unitAt(w, end);
      if (unit == nullptr && matchesAt(w, end, {"of", "a"}) && unitAt(w, end + 2)) {
        end += 2;  // "a quarter of a meter" style tails
        unit = unitAt(w, end);
      }
      if (unit != nullptr) {
        ++end;
        end = parseFractionTail(w, end, slot.spoken);  // "two meters and a half"
        slot.kind = unit->kind;
        slot.value = slot.spoken * unit->factor;
        slot.spoken_unit = unit->name;
      } else {
        slot.kind = QuantityKind::kCount;
        slot.value = n->value;
      }
      slots.push_back(slot);
      out.emplace_back(Standardizer::kNumberToken);
      if (unit != nullptr) out.emplace_back(slotUnitWord(unit->kind));
      i = end;
    }
    return out;
  }

  // "go go forward", "proceed onward" (-> "move forward forward"): a word said twice in a
  // row is said once. Numbers are never merged ("1 1" is two numbers).
  static Words collapseRepeats(const Words& w) {
    Words out;
    for (const auto& x : w) {
      if (out.empty() || x != out.back() || parseDigits(x) || numberWords().count(x) > 0) out.push_back(x);
    }
    return out;
  }

  static bool hasMotionMeaning(const Words& segment) {
    for (const auto& w : segment) {
      if (w == Standardizer::kNumberToken) continue;  // a bare count is no motion
      if (isMotionWord(w) || unitTable().count(w) > 0) return true;
    }
    return false;
  }

  // Splits on sequence markers, and on "and" / "," before a motion verb.
  static std::vector<Words> splitSegments(const Words& w) {
    std::vector<Words> segments(1);
    for (std::size_t i = 0; i < w.size();) {
      std::size_t skip = 0;
      for (const auto& m : sequenceMarkers()) {
        if (matchesAt(w, i, m)) {
          skip = m.size();
          break;
        }
      }
      const bool before_verb = i + 1 < w.size() && motionVerbs().count(w[i + 1]) > 0;
      if (skip == 0 && (w[i] == "and" || w[i] == ",") && before_verb) skip = 1;
      if (skip > 0) {
        if (!segments.back().empty()) segments.emplace_back();
        i += skip;
        continue;
      }
      if (w[i] != ",") segments.back().push_back(w[i]);
      ++i;
    }
    std::vector<Words> cleaned;
    for (auto& s : segments) {
      if (!s.empty() && s.front() == "first") s.erase(s.begin());
      while (!s.empty() && s.front() == "and") s.erase(s.begin());
      while (!s.empty() && s.back() == "and") s.pop_back();
      if (!s.empty()) cleaned.push_back(std::move(s));
    }
    return cleaned;
  }

  // A part with no motion meaning beside parts that have one is left-over talk ("be so kind
  // and ..."): drop it with its slots. A lone part stays, so that the status can say what it is.
  static void dropTalk(std::vector<Words>& segments, std::vector<NumericSlot>& slots) {
    if (segments.size() < 2 || std::none_of(segments.begin(), segments.end(), hasMotionMeaning)) return;
    std::vector<Words> kept;
    std::vector<NumericSlot> kept_slots;
    std::size_t slot = 0;
    for (auto& s : segments) {
      const auto n = static_cast<std::size_t>(std::count(s.begin(), s.end(), Standardizer::kNumberToken));
      if (hasMotionMeaning(s)) {
        kept_slots.insert(kept_slots.end(), slots.begin() + static_cast<std::ptrdiff_t>(slot),
                          slots.begin() + static_cast<std::ptrdiff_t>(slot + n));
        kept.push_back(std::move(s));
      }
      slot += n;
    }
    segments.swap(kept);
    slots.swap(kept_slots);
  }

  // One wording per direction (dlm/src/direction_phrases.h), segment by segment.
  static void canonicalizeSegments(std::vector<Words>& segments, std::vector<NumericSlot>& slots) {
    std::vector<NumericSlot> all;
    std::size_t slot = 0;
    for (auto& s : segments) {
      const auto n = static_cast<std::size_t>(std::count(s.begin(), s.end(), Standardizer::kNumberToken));
      std::vector<NumericSlot> own(slots.begin() + static_cast<std::ptrdiff_t>(slot),
                                   slots.begin() + static_cast<std::ptrdiff_t>(slot + n));
      detail::canonicalizeDirections(s, own);
      all.insert(all.end(), own.begin(), own.end());
      slot += n;
    }
    slots.swap(all);
  }

  static std::string join(const Words& w) {
    std::string s;
    for (const auto& x : w) s += (s.empty() ? "" : " ") + x;
    return s;
  }

  void finish(const std::vector<Words>& segments, StandardizedCommand& out) const {
    std::size_t slot = 0;
    bool motion = false;
    for (std::size_t s = 0; s < segments.size(); ++s) {
      for (const auto& w : segments[s]) {
        if (w == Standardizer::kNumberToken) {
          if (out.slots[slot].kind != QuantityKind::kCount) motion = true;
          out.slots[slot++].segment = s;
        } else if (isMotionWord(w) || unitTable().count(w) > 0) {
          motion = true;  // "a couple of m" is a distance: the model gives it a direction
        }
      }
      out.segments.push_back(join(segments[s]));
      out.text += (out.text.empty() ? "" : " then ") + out.segments.back();
    }
    if (out.segments.empty()) {
      out.status = StandardizeStatus::kEmpty;
      out.message =
          out.unknown_words.empty() ? "empty command: no words, or only filler" : "no known word in the command";
      if (!out.unknown_words.empty()) out.status = StandardizeStatus::kNotAMotion;
    } else {
      out.status = motion ? StandardizeStatus::kOk : StandardizeStatus::kNotAMotion;
      if (!motion) out.message = "not a motion: no motion word or distance/angle in the command";
    }
    addWarnings(out);
  }

  void addWarnings(StandardizedCommand& out) const {
    auto note = [&out](const std::string& s) { out.message += (out.message.empty() ? "" : "; ") + s; };
    if (out.truncated) {
      note("input truncated to " + std::to_string(options.max_chars) + " characters / " +
           std::to_string(options.max_words) + " words");
    }
    if (out.invalid_utf8) note("invalid UTF-8 bytes dropped");
    if (out.non_ascii) note("non-ASCII characters mapped or dropped");
    if (!out.unknown_words.empty() && !options.keep_unknown_words) {
      std::string list;
      for (std::size_t i = 0; i < out.unknown_words.size() && i < 5; ++i) {
        list += (i == 0 ? "" : ", ") + out.unknown_words[i];
      }
      if (out.unknown_words.size() > 5) list += ", ...";
      note("unknown words dropped: " + list);
    }
  }

  StandardizedCommand run(std::string_view text) const {
    StandardizedCommand out;
    const Decoded d = decode(text, options.max_chars);
    out.truncated = d.truncated;
    out.non_ascii = d.non_ascii;
    out.invalid_utf8 = d.invalid_utf8;
    Words raw = lex(d.ascii);
    Words words;
    std::size_t count = 0;
    for (const auto& w : raw) {
      if (w != kBoundary && w != "," && ++count > options.max_words) {
        out.truncated = true;
        break;
      }
      expandContraction(w, words);
    }
    words = applyRewrites(applyRewrites(words, fillerRewrites()), phraseRewrites());
    words = mapWords(words, out);
    words = collapseRepeats(applyRewrites(applyRewrites(words, fillerRewrites()), phraseRewrites()));
    words = extractNumbers(words, out.slots);
    auto segments = splitSegments(words);
    dropTalk(segments, out.slots);
    canonicalizeSegments(segments, out.slots);
    finish(segments, out);
    return out;
  }
};

Standardizer::Standardizer(StandardizerOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
Standardizer::~Standardizer() = default;
Standardizer::Standardizer(Standardizer&&) noexcept = default;
Standardizer& Standardizer::operator=(Standardizer&&) noexcept = default;

StandardizedCommand Standardizer::standardize(std::string_view text) const {
  return impl_->run(text);
}

bool Standardizer::isKnown(const std::string& word) const {
  return impl_->known.count(word) > 0 || impl_->canonical.count(word) > 0;
}

bool Standardizer::isMotionWord(const std::string& word) {
  return motionVerbs().count(word) > 0 || directionWords().count(word) > 0;
}

const std::vector<std::string>& Standardizer::builtinVocabulary() {
  static const std::vector<std::string> vocabulary = [] {
    std::vector<std::string> v;
    std::unordered_set<std::string> seen;
    auto add = [&](const std::string& w) {
      if (seen.insert(w).second) v.push_back(w);
    };
    for (const auto& w : directionList()) add(w);
    for (const auto& w : motionVerbList()) add(w);
    for (const auto& [from, to] : canonicalTable()) {
      add(from);
      if (to.find(' ') == std::string::npos) add(to);
    }
    for (const auto& [w, unit] : unitList()) add(w);
    for (const auto& w : otherKnownWords()) add(w);
    return v;
  }();
  return vocabulary;
}

const StandardizerOptions& Standardizer::options() const {
  return impl_->options;
}

}  // namespace s2t::dlm::text
