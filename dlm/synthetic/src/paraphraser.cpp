#include "dlm/synthetic/paraphraser.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>

#include "core/random.h"
#include "dlm/text/spoken_numbers.h"
#include "dlm/text/wordnet.h"

namespace s2t::dlm::synthetic {
namespace {

using Words = std::vector<std::string>;

/// This file's stream: the project's SplitMix64 with its own seed offset.
core::SplitMix64 makeRng(std::uint64_t seed) {
  return core::SplitMix64(seed ^ 0x9A5A9A5Eull);
}

// ---------------------------------------------------------------- tokens
const std::set<std::string> kPunct = {",", ".", "!", "?", ";", ":"};

// The units whose exact rewrites this file knows (renderQuantity()); the others ("mm", "km",
// "yards", "radians") and informal spellings ("mtrs") stay plain words here.
enum class Unit { None, M, Cm, Ft, In, Deg };
Unit unitOf(const std::string& w) {
  const auto u = text::readUnit(w, /*informal_too=*/false);
  if (!u) return Unit::None;
  switch (*u) {
    case text::SpokenUnit::kMetre:
      return Unit::M;
    case text::SpokenUnit::kCentimetre:
      return Unit::Cm;
    case text::SpokenUnit::kFoot:
      return Unit::Ft;
    case text::SpokenUnit::kInch:
      return Unit::In;
    case text::SpokenUnit::kDegree:
      return Unit::Deg;
    default:
      return Unit::None;
  }
}

Words tokenize(const std::string& text) {
  Words out;
  std::string cur;
  auto flush = [&] {
    if (cur.empty()) return;
    // Split a unit glued to its number: "5m", "120cm", "2.5ft".
    std::size_t k = 0;
    while (k < cur.size() && (std::isdigit(static_cast<unsigned char>(cur[k])) || cur[k] == '.')) ++k;
    if (k > 0 && k < cur.size() && unitOf(cur.substr(k)) != Unit::None && text::isPlainDecimal(cur.substr(0, k))) {
      out.push_back(cur.substr(0, k));
      out.push_back(cur.substr(k));
    } else {
      out.push_back(cur);
    }
    cur.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = char(std::tolower(static_cast<unsigned char>(text[i])));
    const bool digit_dot = c == '.' && !cur.empty() && std::isdigit(static_cast<unsigned char>(cur.back())) &&
                           i + 1 < text.size() && std::isdigit(static_cast<unsigned char>(text[i + 1]));
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '\'' || c == '-' || digit_dot) {
      cur += c;
    } else {
      flush();
      if (kPunct.count(std::string(1, c))) out.push_back(std::string(1, c));
    }
  }
  flush();
  return out;
}

std::string join(const Words& raw) {
  // Drop doubled and leading/trailing commas that rewrites may leave behind.
  Words t;
  for (const auto& w : raw) {
    if (w == "," && (t.empty() || kPunct.count(t.back()))) continue;
    t.push_back(w);
  }
  while (!t.empty() && t.back() == ",") t.pop_back();
  std::string s;
  for (const auto& w : t) {
    if (!s.empty() && !kPunct.count(w)) s += ' ';
    s += w;
  }
  return s;
}

// ---------------------------------------------------------------- numbers
struct Quantity {
  std::size_t begin = 0, end = 0;  // token span, unit included
  double value = 0;                // in `unit` as said
  Unit unit = Unit::None;
};

const std::string& at(const Words& t, std::size_t i) {
  static const std::string empty;
  return i < t.size() ? t[i] : empty;
}

std::vector<Quantity> findQuantities(const Words& t) {
  std::vector<Quantity> out;
  for (std::size_t i = 0; i < t.size();) {
    Quantity q;
    q.begin = i;
    auto unitAt = [&](std::size_t k) { return unitOf(at(t, k)); };
    if (t[i] == "half" && at(t, i + 1) == "a" && unitAt(i + 2) != Unit::None) {
      q.value = 0.5, q.unit = unitAt(i + 2), q.end = i + 3;
    } else if (t[i] == "a" && unitAt(i + 1) != Unit::None && at(t, i + 2) != "hundred") {
      q.value = 1.0, q.unit = unitAt(i + 1), q.end = i + 2;
    } else if (auto n = text::readWritableNumber(t, i)) {
      q.value = n->value, q.end = n->end;
      if ((q.unit = unitAt(q.end)) != Unit::None) ++q.end;
    } else {
      ++i;
      continue;
    }
    out.push_back(q);
    i = q.end;
  }
  return out;
}

bool near(double a, double b) {
  return std::abs(a - b) < 1e-6;
}

std::string digits(double v) {
  return text::numberInDigits(v, 3);
}

// A value in words, or "" when it has no short spoken form (beyond hundredths).
std::string words(double v, core::SplitMix64& r) {
  if (v < 0 || v >= 1000) return "";
  const int whole = int(std::floor(v + 1e-9));
  const int milli = int(std::lround((v - whole) * 1000));
  if (milli % 10) return "";
  // Drawn in this order because the former call intWords(whole, chance(0.5), chance(0.6)) had
  // its arguments evaluated right to left (GCC): the datasets' bytes depend on the draws.
  text::NumberWording wording;
  wording.with_and = r.chance(0.6);
  wording.a_hundred = r.chance(0.5);
  wording.and_a_half = milli / 10 == 50 && whole > 0 && r.chance(0.5);
  return text::numberInWords(v, wording);
}

// The paraphraser's own spellings, not the leaders': the words read are
// dlm/text/spoken_numbers.h's, the choice among them is each writer's.
std::string unitSpelling(Unit u, bool one, core::SplitMix64& r) {
  switch (u) {
    case Unit::M:
      return one ? r.pick(Words{"meter", "metre", "m"}) : r.pick(Words{"meters", "metres", "m"});
    case Unit::Cm:
      return one ? r.pick(Words{"centimeter", "cm"}) : r.pick(Words{"centimeters", "centimetres", "cm"});
    case Unit::Ft:
      return one ? r.pick(Words{"foot", "ft"}) : r.pick(Words{"feet", "ft"});
    case Unit::In:
      return one ? "inch" : "inches";
    case Unit::Deg:
      return one ? "degree" : r.pick(Words{"degrees", "degrees", "deg"});
    case Unit::None:
      return "";
  }
  return "";
}

// The same quantity, possibly in another exact unit and another number form.
Words renderQuantity(const Quantity& q, core::SplitMix64& r) {
  double v = q.value;
  Unit u = q.unit;
  // Exact unit rewrites only: the value in SI never changes.
  if (r.chance(0.4)) {
    if (u == Unit::M && near(v * 100, std::round(v * 100)) && v < 10)
      v = std::round(v * 100), u = Unit::Cm;
    else if (u == Unit::Cm && near(v / 5, std::round(v / 5)))
      v /= 100, u = Unit::M;
    else if (u == Unit::Ft && near(v * 12, std::round(v * 12)) && v <= 6)
      v = std::round(v * 12), u = Unit::In;
    else if (u == Unit::In && near(v / 6, std::round(v / 6)))
      v /= 12, u = Unit::Ft;
  }
  if (u == Unit::M && near(v, 0.5) && r.chance(0.3)) return {"half", "a", r.pick(Words{"meter", "metre"})};
  if (u == Unit::M && near(v, 1.0) && r.chance(0.3)) return {"a", r.pick(Words{"meter", "metre"})};
  std::string num = r.chance(0.5) ? words(v, r) : "";
  if (num.empty()) num = digits(v);
  Words out = tokenize(num);
  if (u != Unit::None) out.push_back(unitSpelling(u, near(v, 1.0), r));
  return out;
}

// ---------------------------------------------------------------- words no rewrite touches
// Direction words, by meaning class: a synonym may replace a word only within its class.
const std::map<std::string, std::string> kDirections = {{"left", "left"},
                                                        {"right", "right"},
                                                        {"forward", "forward"},
                                                        {"forwards", "forward"},
                                                        {"frontward", "forward"},
                                                        {"frontwards", "forward"},
                                                        {"ahead", "ahead"},
                                                        {"front", "front"},
                                                        {"back", "back"},
                                                        {"backward", "back"},
                                                        {"backwards", "back"},
                                                        {"behind", "behind"},
                                                        {"clockwise", "clockwise"},
                                                        {"counterclockwise", "ccw"},
                                                        {"anticlockwise", "ccw"},
                                                        {"counter-clockwise", "ccw"},
                                                        {"leftward", "left"},
                                                        {"rightward", "right"},
                                                        {"onward", "forward"},
                                                        {"rearward", "back"},
                                                        {"forward-left", "forward-left"},
                                                        {"forward-right", "forward-right"},
                                                        {"back-left", "back-left"},
                                                        {"back-right", "back-right"},
                                                        {"diagonally", "diagonally"},
                                                        {"around", "around"},
                                                        {"u-turn", "around"},
                                                        {"not", "not"},
                                                        {"don't", "not"},
                                                        {"no", "no"},
                                                        {"never", "not"},
                                                        {"couple", "couple"},
                                                        {"few", "few"},
                                                        {"up", "up"},
                                                        {"straight", "straight"},
                                                        {"directly", "straight"}};

// Motion verbs and adverbs: which WordNet senses are the motion senses (the
// others would change the meaning: "turn" = "become"), plus the curated
// equivalents WordNet lacks for these senses ("move" ~ "drive" for a robot).
struct SynonymSource {
  text::PartOfSpeech pos;
  std::vector<std::size_t> senses;
  Words curated;
};
const std::map<std::string, SynonymSource> kSynonymSources = {
    {"move", {text::PartOfSpeech::kVerb, {0}, {"go", "drive"}}},
    {"go", {text::PartOfSpeech::kVerb, {0, 1}, {"move", "drive"}}},
    {"drive", {text::PartOfSpeech::kVerb, {1}, {"move", "go"}}},
    {"head", {text::PartOfSpeech::kVerb, {}, {"go", "move"}}},
    {"walk", {text::PartOfSpeech::kVerb, {0}, {"go", "move"}}},
    {"turn", {text::PartOfSpeech::kVerb, {}, {"rotate"}}},
    {"rotate", {text::PartOfSpeech::kVerb, {0, 1}, {"turn"}}},
    {"stop", {text::PartOfSpeech::kVerb, {0}, {}}},
    {"stay", {text::PartOfSpeech::kVerb, {0, 1}, {}}},
    {"forward", {text::PartOfSpeech::kAdverb, {0}, {}}},
    {"slightly", {text::PartOfSpeech::kAdverb, {0}, {}}},
    {"straight", {text::PartOfSpeech::kAdverb, {0}, {}}},
    {"just", {text::PartOfSpeech::kAdverb, {}, {"only"}}},
};
// Multi-word or rare WordNet synonyms that read wrong in a command.
const std::set<std::string> kRejected = {"more or less", "go around", "locomote", "forrad",  "forrard",
                                         "motor",        "rest",      "direct",   "revolve", "stick"};

const Words kFillers = {"um", "uh", "okay", "so", "now", "well", "please"};
const std::set<std::string> kRemovable = {"um", "uh", "okay", "so", "now", "well", "please", "hey", "robot"};

const std::vector<std::pair<Words, Words>> kContractions = {
    {{"do", "not"}, {"don't"}}, {{"i", "am"}, {"i'm"}},         {{"you", "are"}, {"you're"}},
    {{"it", "is"}, {"it's"}},   {{"there", "is"}, {"there's"}}, {{"let", "us"}, {"let's"}},
    {{"i", "will"}, {"i'll"}},  {{"that", "is"}, {"that's"}},   {{"you", "will"}, {"you'll"}}};

const std::vector<Words> kConnectors = {
    {"then"}, {"and", "then"}, {",", "then"}, {"after", "that"}, {",", "after", "that", ","}};
const std::set<std::string> kDirectionHeads = {"forward",   "forwards", "ahead", "back",    "backward",
                                               "backwards", "left",     "right", "straight"};

bool matchAt(const Words& t, std::size_t i, const Words& pat) {
  if (i + pat.size() > t.size()) return false;
  for (std::size_t k = 0; k < pat.size(); ++k)
    if (t[i + k] != pat[k]) return false;
  return true;
}

void replaceSpan(Words& t, std::size_t i, std::size_t n, const Words& with) {
  t.erase(t.begin() + long(i), t.begin() + long(i + n));
  t.insert(t.begin() + long(i), with.begin(), with.end());
}

}  // namespace

struct Paraphraser::Impl {
  ParaphraseConfig config;
  std::set<std::string> forbidden;
  std::map<std::string, Words> synonyms;  // built once: immutable afterwards

  explicit Impl(ParaphraseConfig c) : config(std::move(c)) {
    if (config.count < 0) throw std::invalid_argument("dlm::synthetic::Paraphraser: count must be >= 0");
    for (const auto& w : config.forbidden_words) forbidden.insert(w);
    const text::WordNet& wn = text::WordNet::instance();
    for (const auto& source : kSynonymSources) {
      // Named, not a structured binding: C++17 lambdas cannot capture those (clang refuses).
      const std::string& word = source.first;
      const auto& src = source.second;
      Words out;
      auto add = [&](const std::string& s) {
        if (s == word || kRejected.count(s) || forbidden.count(s)) return;
        if (s.find(' ') != std::string::npos || s.find('_') != std::string::npos) return;
        if (kDirections.count(s) && (!kDirections.count(word) || kDirections.at(s) != kDirections.at(word))) return;
        if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
      };
      const auto senses = wn.senses(word, src.pos);
      for (std::size_t k : src.senses)
        if (k < senses.size())
          for (const auto& s : senses[k].synonyms) add(s);
      for (const auto& s : src.curated) add(s);
      synonyms[word] = out;
    }
  }

  // ---- one rewrite each; each returns false when it found nothing to do ----
  bool synonym(Words& t, core::SplitMix64& r) const {
    std::vector<std::size_t> spots;
    for (std::size_t i = 0; i < t.size(); ++i) {
      auto it = synonyms.find(t[i]);
      // "turn around" and "back up" are phrases: their verb stays.
      if (it != synonyms.end() && !it->second.empty() && at(t, i + 1) != "around" && at(t, i + 1) != "up")
        spots.push_back(i);
    }
    if (spots.empty()) return false;
    const std::size_t i = r.pick(spots);
    t[i] = r.pick(synonyms.at(t[i]));
    return true;
  }

  static bool quantity(Words& t, core::SplitMix64& r) {
    const auto qs = findQuantities(t);
    if (qs.empty()) return false;
    const Quantity& q = qs[r.below(qs.size())];
    replaceSpan(t, q.begin, q.end - q.begin, renderQuantity(q, r));
    return true;
  }

  // Direction next to a quantity swaps with it: "forward 5 m" <-> "5 m forward".
  static bool reorder(Words& t, core::SplitMix64& r) {
    // A diagonal's direction is two words ("forward ... right"): never pull them apart.
    if (std::find(t.begin(), t.end(), "diagonally") != t.end()) return false;
    const auto qs = findQuantities(t);
    auto dirLen = [&](std::size_t i) -> std::size_t {
      if (kDirectionHeads.count(at(t, i))) return 1;
      if (at(t, i) == "to" && (at(t, i + 1) == "the" || at(t, i + 1) == "your") &&
          (at(t, i + 2) == "left" || at(t, i + 2) == "right"))
        return 3;
      return 0;
    };
    struct Spot {
      std::size_t k, n;
      bool after;
    };
    std::vector<Spot> spots;
    for (std::size_t k = 0; k < qs.size(); ++k) {
      if (qs[k].unit == Unit::None) continue;  // "rotate clockwise 90": keep the bare number in place
      if (std::size_t n = dirLen(qs[k].end)) spots.push_back({k, n, true});
      if (qs[k].begin >= 3 && dirLen(qs[k].begin - 3) == 3)
        spots.push_back({k, 3, false});
      else if (qs[k].begin >= 1 && dirLen(qs[k].begin - 1) == 1)
        spots.push_back({k, 1, false});
    }
    if (spots.empty()) return false;
    const Spot sp = r.pick(spots);
    const Quantity& q = qs[sp.k];
    const std::size_t from = sp.after ? q.begin : q.begin - sp.n;
    const std::size_t len = q.end - q.begin + sp.n;
    Words qty(t.begin() + long(q.begin), t.begin() + long(q.end));
    Words dir = sp.after ? Words(t.begin() + long(q.end), t.begin() + long(q.end + sp.n))
                         : Words(t.begin() + long(q.begin - sp.n), t.begin() + long(q.begin));
    Words swapped = sp.after ? dir : qty;
    const Words& second = sp.after ? qty : dir;
    swapped.insert(swapped.end(), second.begin(), second.end());
    replaceSpan(t, from, len, swapped);
    return true;
  }

  static bool contraction(Words& t, core::SplitMix64& r) {
    std::vector<std::pair<std::size_t, std::size_t>> spots;  // position, pair index (+ 1000 when contracted)
    for (std::size_t i = 0; i < t.size(); ++i)
      for (std::size_t k = 0; k < kContractions.size(); ++k) {
        if (matchAt(t, i, kContractions[k].first)) spots.push_back({i, k});
        if (matchAt(t, i, kContractions[k].second)) spots.push_back({i, k + 1000});
      }
    if (spots.empty()) return false;
    const auto [i, k] = r.pick(spots);
    const auto& pair = kContractions[k % 1000];
    if (k >= 1000)
      replaceSpan(t, i, pair.second.size(), pair.first);
    else
      replaceSpan(t, i, pair.first.size(), pair.second);
    return true;
  }

  static bool connector(Words& t, core::SplitMix64& r) {
    const auto qs = findQuantities(t);
    auto inQuantity = [&](std::size_t i) {
      for (const auto& q : qs)
        if (i >= q.begin && i < q.end) return true;
      return false;
    };
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (inQuantity(i)) continue;
      for (auto c = kConnectors.rbegin(); c != kConnectors.rend(); ++c)  // longest first
        if (matchAt(t, i, *c)) {
          replaceSpan(t, i, c->size(), r.pick(kConnectors));
          return true;
        }
    }
    return false;
  }

  bool filler(Words& t, core::SplitMix64& r) const {
    std::vector<std::size_t> removable;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (kRemovable.count(t[i]) && !(t[i] == "robot" && i > 0 && t[i - 1] != "hey")) removable.push_back(i);
    if (!removable.empty() && r.chance(0.5)) {
      std::size_t i = r.pick(removable);
      const std::size_t n = t[i] == "hey" && at(t, i + 1) == "robot" ? 2 : 1;
      if (t[i] == "robot" && i > 0 && t[i - 1] == "hey") --i;
      t.erase(t.begin() + long(i), t.begin() + long(i + n));
      if (i < t.size() && t[i] == ",") t.erase(t.begin() + long(i));
      if (i == 0 && !t.empty() && t[0] == ",") t.erase(t.begin());
      return !t.empty();
    }
    const std::string f = r.pick(kFillers);
    if (forbidden.count(f)) return false;
    if (r.chance(0.6))
      t.insert(t.begin(), {f, ","});
    else
      t.insert(t.end(), {",", f});
    return true;
  }

  std::string variant(const Words& base, core::SplitMix64& r) const {
    Words t = base;
    while (!t.empty() && (t.back() == "." || t.back() == "!" || t.back() == "?")) t.pop_back();
    bool changed = false;
    for (int round = 0; round < 4 && (!changed || r.chance(0.5)); ++round) {
      switch (r.below(6)) {
        case 0:
          changed |= synonym(t, r);
          break;
        case 1:
          changed |= quantity(t, r);
          break;
        case 2:
          changed |= reorder(t, r);
          break;
        case 3:
          changed |= contraction(t, r);
          break;
        case 4:
          changed |= connector(t, r);
          break;
        default:
          changed |= filler(t, r);
          break;
      }
    }
    if (t.empty()) t = base;
    std::string s = join(t);
    if (r.chance(0.35)) s[0] = char(std::toupper(static_cast<unsigned char>(s[0])));
    if (r.chance(0.3)) s += r.chance(0.8) ? "." : "!";
    return s;
  }

  bool allowed(const std::string& s) const {
    if (forbidden.empty()) return true;
    for (const auto& w : tokenize(s))
      if (forbidden.count(w)) return false;
    return true;
  }
};

Paraphraser::Paraphraser(ParaphraseConfig config) : impl_(std::make_unique<Impl>(std::move(config))) {}
Paraphraser::~Paraphraser() = default;
Paraphraser::Paraphraser(Paraphraser&&) noexcept = default;
Paraphraser& Paraphraser::operator=(Paraphraser&&) noexcept = default;

std::vector<std::string> Paraphraser::paraphrase(const std::string& command, std::uint64_t seed) const {
  const std::size_t k = std::size_t(impl_->config.count);
  std::vector<std::string> out;
  if (k == 0) return out;
  core::SplitMix64 r = makeRng(seed);
  const Words base = tokenize(command);
  if (base.empty()) return std::vector<std::string>(k, command);
  std::set<std::string> seen = {join(base), command};
  std::vector<std::string> repeats;  // valid but already seen: used only when variants run out
  for (int attempt = 0; attempt < int(k) * 12 && out.size() < k; ++attempt) {
    std::string s = impl_->variant(base, r);
    if (!impl_->allowed(s)) continue;
    if (seen.insert(s).second)
      out.push_back(s);
    else if (repeats.size() < k)
      repeats.push_back(s);
  }
  if (repeats.empty()) repeats.push_back(command);
  for (std::size_t i = 0; out.size() < k; ++i) out.push_back(repeats[i % repeats.size()]);
  return out;
}

std::vector<SpokenQuantity> Paraphraser::quantities(const std::string& command) {
  std::vector<SpokenQuantity> out;
  for (const Quantity& q : findQuantities(tokenize(command))) {
    SpokenQuantity s;
    switch (q.unit) {
      case Unit::M:
        s.kind = SpokenQuantity::Kind::Length, s.value = q.value;
        break;
      case Unit::Cm:
        s.kind = SpokenQuantity::Kind::Length, s.value = q.value / 100;
        break;
      case Unit::Ft:
        s.kind = SpokenQuantity::Kind::Length, s.value = q.value * text::kMetresPerFoot;
        break;
      case Unit::In:
        s.kind = SpokenQuantity::Kind::Length, s.value = q.value * text::kMetresPerInch;
        break;
      case Unit::Deg:
        s.kind = SpokenQuantity::Kind::Angle, s.value = q.value;
        break;
      case Unit::None:
        s.kind = SpokenQuantity::Kind::Bare, s.value = q.value;
        break;
    }
    out.push_back(s);
  }
  return out;
}

std::vector<std::string> Paraphraser::protectedWords(const std::string& command) {
  std::vector<std::string> out;
  for (const auto& w : tokenize(command)) {
    auto it = kDirections.find(w);
    if (it != kDirections.end()) out.push_back(it->second);
  }
  return out;
}

std::vector<std::string> Paraphraser::synonymsOf(const std::string& word) const {
  auto it = impl_->synonyms.find(word);
  return it == impl_->synonyms.end() ? std::vector<std::string>{} : it->second;
}

}  // namespace s2t::dlm::synthetic
