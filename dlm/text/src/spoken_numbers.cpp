#include "dlm/text/spoken_numbers.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <unordered_map>

#include "geometry/pose.h"

namespace s2t::dlm::text {
namespace {

using Words = std::vector<std::string>;

using geometry::kPi;

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

const std::string& wordAt(const Words& w, std::size_t i) {
  static const std::string empty;
  return i < w.size() ? w[i] : empty;
}

bool matchesAt(const Words& w, std::size_t i, const Words& pattern) {
  if (i + pattern.size() > w.size()) return false;
  for (std::size_t k = 0; k < pattern.size(); ++k) {
    if (w[i + k] != pattern[k]) return false;
  }
  return true;
}

const Words& onesWords() {
  static const Words w = {"zero",     "one",     "two",     "three",     "four",     "five",    "six",
                          "seven",    "eight",   "nine",    "ten",       "eleven",   "twelve",  "thirteen",
                          "fourteen", "fifteen", "sixteen", "seventeen", "eighteen", "nineteen"};
  return w;
}

const Words& tensWords() {
  static const Words w = {"", "", "twenty", "thirty", "forty", "fifty", "sixty", "seventy", "eighty", "ninety"};
  return w;
}

const std::unordered_map<std::string, NumberWord>& numberWordTable() {
  static const std::unordered_map<std::string, NumberWord> m = [] {
    std::unordered_map<std::string, NumberWord> t;
    for (int n = 0; n < 20; ++n) {
      t[onesWords()[std::size_t(n)]] = {n, n < 10 ? NumberWord::Kind::kUnit : NumberWord::Kind::kTeen};
    }
    for (int n = 2; n < 10; ++n) t[tensWords()[std::size_t(n)]] = {n * 10, NumberWord::Kind::kTen};
    t["hundred"] = {100, NumberWord::Kind::kHundred};
    t["thousand"] = {1000, NumberWord::Kind::kThousand};
    return t;
  }();
  return m;
}

// 0..19 said as one word (the paraphraser's "ones"), -1 otherwise.
int onesValue(const std::string& w) {
  const NumberWord* n = numberWord(w);
  return n != nullptr && n->kind <= NumberWord::Kind::kTeen ? n->value : -1;
}

int tensValue(const std::string& w) {
  const NumberWord* n = numberWord(w);
  return n != nullptr && n->kind == NumberWord::Kind::kTen ? n->value : -1;
}

// Digits after "point": "five" -> .5, "two five" -> .25, "25" -> .25.
std::size_t readDecimals(const Words& w, std::size_t i, double& fraction) {
  if (i < w.size() && !w[i].empty() && isDigit(w[i][0]) && w[i].find_first_not_of("0123456789") == std::string::npos) {
    fraction = std::strtod(("0." + w[i]).c_str(), nullptr);
    return i + 1;
  }
  double scale = 0.1;
  fraction = 0.0;
  std::size_t k = i;
  for (; k < w.size(); ++k) {
    const NumberWord* n = numberWord(w[k]);
    if (n == nullptr || n->kind != NumberWord::Kind::kUnit) break;
    fraction += scale * n->value;
    scale /= 10.0;
  }
  return k;
}

// "and" joins a hundred or thousand to a smaller part ("a hundred and five") only when a
// number word of at most tens follows it.
bool smallNumberWordAt(const Words& w, std::size_t k) {
  const NumberWord* next = k < w.size() ? numberWord(w[k]) : nullptr;
  return next != nullptr && next->kind <= NumberWord::Kind::kTen;
}

// Number words: "a hundred and twenty", "twenty five", "two thousand three hundred".
std::optional<ReadNumber> readNumberWords(const Words& w, std::size_t i) {
  using Kind = NumberWord::Kind;
  double total = 0.0, current = 0.0;
  std::size_t k = i;
  bool any = false;
  Kind last = Kind::kThousand;
  if (k < w.size() && (w[k] == "a" || w[k] == "an") && k + 1 < w.size() &&
      (w[k + 1] == "hundred" || w[k + 1] == "thousand")) {
    current = 1.0;
    ++k;
  }
  while (k < w.size()) {
    if (w[k] == "and" && any && (last == Kind::kHundred || last == Kind::kThousand) && k + 1 < w.size()) {
      if (!smallNumberWordAt(w, k + 1)) break;
      ++k;
      continue;
    }
    const NumberWord* found = numberWord(w[k]);
    if (found == nullptr) break;
    const NumberWord n = *found;
    const bool follows_small = any && (last == Kind::kUnit || last == Kind::kTeen);
    // "turn left one eighty", "one thirty five": a hundred and more said as people say angles
    // of a turn (at most 180), the "hundred" left out; only after a first word "one" ("three
    // thirty degrees" is 3 m at 30 degrees, "one two" two numbers).
    const bool hundreds_unsaid =
        follows_small && last == Kind::kUnit && k == i + 1 && current == 1.0 && n.kind == Kind::kTen;
    if (hundreds_unsaid) {
      current = current * 100.0 + n.value;
    } else if (n.kind == Kind::kHundred) {
      current = (current == 0.0 ? 1.0 : current) * 100.0;
    } else if (n.kind == Kind::kThousand) {
      total += (current == 0.0 ? 1.0 : current) * 1000.0;
      current = 0.0;
    } else if (follows_small || (any && last == Kind::kTen && n.kind != Kind::kUnit)) {
      break;  // "one two" or "twenty thirty" are two numbers
    } else {
      current += n.value;
    }
    any = true;
    last = n.kind;
    ++k;
  }
  if (!any) return std::nullopt;
  return ReadNumber{total + current, k};
}

// Digits, with what may follow them: "2 1/2", "3 hundred".
ReadNumber readDigitNumber(const Words& w, std::size_t i, double d) {
  ReadNumber n{d, i + 1};
  if (n.end < w.size() && w[n.end].find('/') != std::string::npos && std::floor(d) == d) {
    if (auto f = readDigits(w[n.end]); f && *f > 0.0 && *f < 1.0) {
      n.value += d < 0 ? -*f : *f;
      ++n.end;
    }
  }
  if (n.end < w.size() && (w[n.end] == "hundred" || w[n.end] == "thousand")) {
    n.value *= w[n.end] == "hundred" ? 100.0 : 1000.0;
    ++n.end;
  }
  return n;
}

// 0..99 in words at i; returns the words used (0 = none).
std::size_t readBelow100(const Words& t, std::size_t i, int& v) {
  const int tens = tensValue(wordAt(t, i));
  if (tens > 0) {
    const int o = onesValue(wordAt(t, i + 1));
    if (o >= 1 && o <= 9) return v = tens + o, 2;
    return v = tens, 1;
  }
  const int o = onesValue(wordAt(t, i));
  if (o >= 0) return v = o, 1;
  return 0;
}

}  // namespace

const NumberWord* numberWord(std::string_view word) {
  const auto& t = numberWordTable();
  auto it = t.find(std::string(word));
  return it == t.end() ? nullptr : &it->second;
}

const std::vector<std::string>& numberWordList() {
  static const Words list = [] {
    Words l = onesWords();
    l.insert(l.end(), tensWords().begin() + 2, tensWords().end());
    l.push_back("hundred");
    l.push_back("thousand");
    return l;
  }();
  return list;
}

const std::string& onesWord(int n) {
  return onesWords()[std::size_t(n)];
}

const std::string& tensWord(int tens) {
  return tensWords()[std::size_t(tens)];
}

std::optional<double> readDigits(const std::string& w) {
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

bool isPlainDecimal(const std::string& w) {
  if (w.empty() || !isDigit(w[0])) return false;
  int dots = 0;
  for (char c : w) {
    if (c == '.') {
      ++dots;
    } else if (!isDigit(c)) {
      return false;
    }
  }
  return dots <= 1 && w.back() != '.';
}

std::optional<ReadNumber> readNumber(const Words& w, std::size_t i) {
  std::optional<ReadNumber> n;
  if (auto d = readDigits(w[i])) {
    n = readDigitNumber(w, i, *d);
  } else if (w[i] == "point" && i + 1 < w.size()) {
    double fraction = 0.0;
    const std::size_t end = readDecimals(w, i + 1, fraction);
    if (end == i + 1) return std::nullopt;
    return ReadNumber{fraction, end};
  } else {
    n = readNumberWords(w, i);
  }
  if (!n) return std::nullopt;
  if (n->end + 1 < w.size() && w[n->end] == "point") {
    double fraction = 0.0;
    const std::size_t end = readDecimals(w, n->end + 1, fraction);
    if (end > n->end + 1) {
      n->value += n->value < 0 ? -fraction : fraction;
      n->end = end;
    }
  }
  n->end = readFractionTail(w, n->end, n->value);
  return n;
}

std::size_t readFractionTail(const Words& w, std::size_t i, double& value) {
  if (matchesAt(w, i, {"and", "a", "half"})) {
    value += 0.5;
    return i + 3;
  }
  if (matchesAt(w, i, {"and", "a", "quarter"})) {
    value += 0.25;
    return i + 3;
  }
  if (matchesAt(w, i, {"and", "three", "quarters"}) || matchesAt(w, i, {"and", "three", "quarter"})) {
    value += 0.75;
    return i + 3;
  }
  return i;
}

namespace {

// The share of a unit a fraction word names: half, quarter(s); 0 for any other word.
double fractionOfAUnit(const std::string& word, bool plural_too) {
  if (word == "half") return 0.5;
  if (word == "quarter" || (plural_too && word == "quarters")) return 0.25;
  return 0.0;
}

}  // namespace

std::optional<ReadNumber> readImplicitQuantity(const Words& w, std::size_t i) {
  auto unitAt = [&w](std::size_t k) { return k < w.size() && readUnit(w[k]).has_value(); };
  const bool article = w[i] == "a" || w[i] == "an";
  if (article && unitAt(i + 1)) return ReadNumber{1.0, i + 1};
  // "half a meter", "a quarter of a metre", "three quarters of a meter", "one quarter meter":
  // a count of the fraction (an article, "one" or a number word up to nine, or none), the
  // fraction, a link and the unit.
  const NumberWord* count = numberWord(w[i]);
  const int times = article ? 1 : count != nullptr && count->value >= 1 && count->value <= 9 ? count->value : 0;
  const std::size_t at = times > 0 ? i + 1 : i;
  const double share = at < w.size() ? fractionOfAUnit(w[at], times > 1) : 0.0;
  if (share == 0.0) return std::nullopt;
  for (const Words& link : {Words{"of", "a"}, Words{"of", "an"}, Words{"a"}, Words{"an"}, Words{}}) {
    if (matchesAt(w, at + 1, link) && unitAt(at + 1 + link.size()))
      return ReadNumber{std::max(times, 1) * share, at + 1 + link.size()};
  }
  return std::nullopt;
}

std::optional<ReadNumber> readWritableNumber(const Words& t, std::size_t i) {
  if (isPlainDecimal(wordAt(t, i))) return ReadNumber{std::stod(t[i]), i + 1};
  std::size_t j = i;
  int v = 0;
  const int lead = wordAt(t, j) == "a" ? 1 : onesValue(wordAt(t, j));
  if (lead >= 1 && lead <= 9 && wordAt(t, j + 1) == "hundred") {
    v = lead * 100;
    j += 2;
    int sub = 0;
    const std::size_t skip = wordAt(t, j) == "and" ? 1 : 0;
    if (std::size_t n = readBelow100(t, j + skip, sub)) v += sub, j += skip + n;
  } else if (std::size_t n = readBelow100(t, j, v)) {
    j += n;
  } else {
    return std::nullopt;
  }
  double frac = 0;
  if (wordAt(t, j) == "point" && onesValue(wordAt(t, j + 1)) >= 0 && onesValue(wordAt(t, j + 1)) <= 9) {
    double scale = 0.1;
    ++j;
    for (int d; (d = onesValue(wordAt(t, j))) >= 0 && d <= 9; ++j, scale /= 10) frac += d * scale;
  } else if (wordAt(t, j) == "and" && wordAt(t, j + 1) == "a" && wordAt(t, j + 2) == "half") {
    frac = 0.5, j += 3;
  }
  return ReadNumber{v + frac, j};
}

// ---------------------------------------------------------------------------------------------
// Units.

const std::vector<UnitSpelling>& unitSpellings() {
  // The order is the standardizer's vocabulary order: it must not change.
  static const std::vector<UnitSpelling> t = [] {
    std::vector<UnitSpelling> u;
    auto add = [&u](SpokenUnit unit, std::initializer_list<const char*> names,
                    std::initializer_list<const char*> informal) {
      for (const char* n : names) u.push_back({n, unit, false});
      for (const char* n : informal) u.push_back({n, unit, true});
    };
    add(SpokenUnit::kMetre, {"meters", "meter", "metres", "metre", "m"}, {"mtr", "mtrs"});
    add(SpokenUnit::kCentimetre, {"centimeters", "centimeter", "centimetres", "centimetre", "cm"}, {"cms"});
    add(SpokenUnit::kMillimetre, {"millimeters", "millimeter", "millimetres", "millimetre", "mm"}, {});
    add(SpokenUnit::kKilometre, {"kilometers", "kilometer", "kilometres", "kilometre", "km"}, {});
    add(SpokenUnit::kFoot, {"feet", "foot", "ft"}, {});
    add(SpokenUnit::kInch, {"inches", "inch"}, {});
    add(SpokenUnit::kYard, {"yards", "yard", "yd"}, {"yds"});
    add(SpokenUnit::kDegree, {"degrees", "deg"}, {"degs"});
    // Last of its group: the standardizer's vocabulary already has "degree" (a variant of
    // "degrees", listed before the units), so this entry adds no word there.
    u.push_back({"degree", SpokenUnit::kDegree, false});
    add(SpokenUnit::kRadian, {"radians", "radian", "rad"}, {"rads"});
    return u;
  }();
  return t;
}

std::optional<SpokenUnit> readUnit(std::string_view word, bool informal_too) {
  static const std::unordered_map<std::string, UnitSpelling> table = [] {
    std::unordered_map<std::string, UnitSpelling> m;
    for (const auto& s : unitSpellings()) m.emplace(s.word, s);
    return m;
  }();
  auto it = table.find(std::string(word));
  if (it == table.end() || (it->second.informal && !informal_too)) return std::nullopt;
  return it->second.unit;
}

const UnitInfo& unitInfo(SpokenUnit unit) {
  static const std::vector<UnitInfo> info = {{"m", QuantityKind::kDistance, 1.0},
                                             {"cm", QuantityKind::kDistance, 0.01},
                                             {"mm", QuantityKind::kDistance, 0.001},
                                             {"km", QuantityKind::kDistance, 1000.0},
                                             {"ft", QuantityKind::kDistance, kMetresPerFoot},
                                             {"inch", QuantityKind::kDistance, kMetresPerInch},
                                             {"yd", QuantityKind::kDistance, 0.9144},
                                             {"deg", QuantityKind::kAngle, kPi / 180.0},
                                             {"rad", QuantityKind::kAngle, 1.0}};
  return info[static_cast<std::size_t>(unit)];
}

// ---------------------------------------------------------------------------------------------
// Writing.

std::string integerInWords(int n, const NumberWording& wording) {
  if (n < 20) return onesWord(n);
  if (n < 100) return tensWord(n / 10) + (n % 10 ? " " + onesWord(n % 10) : "");
  std::string h = (n / 100 == 1 && wording.a_hundred ? std::string("a") : onesWord(n / 100)) + " hundred";
  if (n % 100) h += (wording.with_and ? " and " : " ") + integerInWords(n % 100, wording);
  return h;
}

std::string numberInWords(double v, const NumberWording& wording) {
  const int whole = int(std::floor(v + 1e-9));
  const int cents = int(std::lround((v - whole) * 100));
  std::string out = integerInWords(whole, wording);
  if (cents == 0) return out;
  if (cents == 50 && whole > 0 && wording.and_a_half) return out + " and a half";
  out += " point " + onesWord(cents / 10);
  if (cents % 10) out += " " + onesWord(cents % 10);
  return out;
}

std::string numberInDigits(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

}  // namespace s2t::dlm::text
