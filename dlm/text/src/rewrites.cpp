#include "dlm/text/src/rewrites.h"

#include <algorithm>
#include <initializer_list>
#include <optional>
#include <utility>

#include "dlm/text/spoken_numbers.h"

namespace s2t::dlm::text::detail {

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

namespace {

// The number 180 at `i`, said as "180", "one eighty" or "one hundred eighty": how many words.
std::size_t halfTurnNumberAt(const Words& w, std::size_t i) {
  if (matchesAt(w, i, {"180"})) return 1;
  if (matchesAt(w, i, {"one", "eighty"})) return 2;
  if (matchesAt(w, i, {"one", "hundred", "eighty"})) return 3;
  if (matchesAt(w, i, {"one", "hundred", "and", "eighty"})) return 4;
  return 0;
}

}  // namespace

Words readHalfTurns(const Words& w) {
  Words out;
  for (std::size_t i = 0; i < w.size();) {
    const bool idiom =
        isOneOf(w[i], {"do", "make", "pull", "hang", "perform", "execute"}) && i + 1 < w.size() && w[i + 1] == "a";
    // "spin one-eighty": a verb of turning and the number said the way people say a half turn
    // (two numbers to the number reader, "one" and "eighty").
    const bool turned =
        isOneOf(w[i], {"turn", "spin", "rotate", "pivot", "swing", "whip"}) && matchesAt(w, i + 1, {"one", "eighty"});
    const std::size_t lead = idiom ? 2 : 1;
    const std::size_t n = idiom ? halfTurnNumberAt(w, i + 2) : turned ? 2 : 0;
    const std::size_t after = i + lead + n;
    const bool unit_after = after < w.size() && isOneOf(w[after], {"degree", "degrees", "deg", "turn"});
    if (n == 0 || unit_after) {
      out.push_back(w[i++]);
      continue;
    }
    out.insert(out.end(), {"turn", "around"});
    i = after;
  }
  return out;
}

namespace {

// How many words of a fraction of a whole turn start at `i` ("a quarter", "halfway", "half way",
// "a half", each with an optional "of a turn|circle|rotation|revolution|spin"); 0: none there,
// or the fraction counts a length ("a quarter mile", "a quarter of a meter").
std::size_t turnFractionAt(const Words& w, std::size_t i, bool& half) {
  std::size_t n = 0;
  if (matchesAt(w, i, {"a", "quarter"}) || matchesAt(w, i, {"one", "quarter"})) n = 2, half = false;
  if (matchesAt(w, i, {"a", "half"}) || matchesAt(w, i, {"half", "way"})) n = 2, half = true;
  if (matchesAt(w, i, {"halfway"})) n = 1, half = true;
  if (n == 0) return 0;
  if (matchesAt(w, i + n, {"of", "a"}) && i + n + 2 < w.size()) {
    if (!isOneOf(w[i + n + 2], {"turn", "circle", "rotation", "revolution", "spin"})) return 0;
    n += 3;
  }
  if (i + n < w.size() && (readUnit(w[i + n]) || isOneOf(w[i + n], {"of", "mile", "miles"}))) return 0;
  return n;
}

}  // namespace

Words readTurnFractions(const Words& w) {
  Words out;
  for (std::size_t i = 0; i < w.size();) {
    if (!isOneOf(w[i], {"turn", "spin", "rotate", "pivot", "swing", "whip", "twist", "revolve"})) {
      out.push_back(w[i++]);
      continue;
    }
    std::size_t j = i + 1;  // past the side, said before the fraction ("turn to the left a quarter")
    while (j < w.size() && j - i <= 4 &&
           isOneOf(w[j], {"left", "right", "to", "the", "your", "clockwise", "counterclockwise", "anticlockwise"}))
      ++j;
    bool half = false;
    const std::size_t n = turnFractionAt(w, j, half);
    if (n == 0) {
      out.push_back(w[i++]);
      continue;
    }
    if (half) {
      // A half turn ends facing back whichever way it goes: its side says nothing of the pose.
      out.insert(out.end(), {"turn", "around"});
      i = j + n;
      if (i < w.size() && isOneOf(w[i], {"around", "round", "about"})) ++i;
      continue;
    }
    out.insert(out.end(), w.begin() + static_cast<std::ptrdiff_t>(i), w.begin() + static_cast<std::ptrdiff_t>(j));
    out.insert(out.end(), {"90", "degrees"});
    i = j + n;
  }
  return out;
}

namespace {

bool isHesitation(const std::string& x) {
  return isOneOf(x, {"uh", "um", "umm", "er", "erm", "uhm", "hmm", "ah", "oh"});
}
bool isSaidDirection(const std::string& x) {
  return isOneOf(x, {"left", "right", "forward", "forwards", "ahead", "back", "backward", "backwards", "straight",
                     "around", "clockwise", "counterclockwise", "anticlockwise"});
}
bool isSideWord(const std::string& x) {
  return isOneOf(x, {"left", "right", "clockwise", "counterclockwise", "anticlockwise"});
}
bool isSaidVerb(const std::string& x) {
  return isMotionVerb(x) || isOneOf(x, {"go", "drive", "walk", "rotate", "spin", "head", "reverse", "roll", "step",
                                        "pivot", "proceed", "travel"});
}

// How many words of a correction's mark start at `i` ("no", "sorry", "i mean", "no wait",
// "make it", "or rather"), the marks said in a row taken together ("no, sorry, make it"); 0: none.
std::size_t correctionMarkAt(const Words& w, std::size_t i) {
  std::size_t j = i;
  for (bool more = true; more;) {
    more = false;
    for (const Words& mark : {Words{"no", "wait"}, Words{"wait", "no"},   Words{"i", "mean"},
                              Words{"i", "meant"}, Words{"or", "rather"}, Words{"scratch", "that"},
                              Words{"make", "it"}, Words{"make", "that"}, Words{"my", "bad"},
                              Words{"no"},         Words{"sorry"},        Words{"actually"},
                              Words{"rather"},     Words{"correction"},   Words{"oops"},
                              Words{","},          Words{"uh"},           Words{"um"},
                              Words{"er"},         Words{"erm"}}) {
      if (!matchesAt(w, j, mark)) continue;
      if (j == i && (mark == Words{","} || isHesitation(mark[0]))) continue;  // a mark starts it
      j += mark.size();
      more = true;
      break;
    }
  }
  if (j > i && j < w.size() && w[j] == "then") ++j;  // "left no then right two meters"
  return j - i;
}

// The last number said in w[0, end): its first word and the word after it (its unit's, when
// `with_unit` and one follows). Nothing when none.
std::optional<std::pair<std::size_t, std::size_t>> lastNumberBefore(const Words& w, std::size_t end, bool with_unit) {
  std::optional<std::pair<std::size_t, std::size_t>> last;
  for (std::size_t a = 0; a < end;) {
    const auto n = readNumber(w, a);
    if (!n || n->end > end) {
      ++a;
      continue;
    }
    std::size_t b = n->end;
    if (with_unit && b < end && readUnit(w[b])) ++b;
    last = std::make_pair(a, b);
    a = n->end;
  }
  return last;
}

// Where the part holding w[c] starts: after the last comma, "then", "and" or sentence end before it.
std::size_t partStart(const Words& w, std::size_t c) {
  for (std::size_t k = c; k-- > 0;)
    if (isOneOf(w[k], {",", "then", "and"}) || w[k] == kBoundary) return k + 1;
  return 0;
}

// The correction at mark `i` (its `n` words) applied: what the person finally meant, or nothing
// when the words after the mark are not a direction, a number or a verb, or nothing precedes it.
std::optional<Words> applyCorrection(const Words& w, std::size_t i, std::size_t n) {
  std::size_t c = i;  // the last word said before the mark
  while (c > 0 && (w[c - 1] == "," || isHesitation(w[c - 1]))) --c;
  if (c == 0 || i + n >= w.size()) return std::nullopt;
  const std::size_t r = i + n;  // the replacement
  if (w[c - 1] == kBoundary) {
    // "Go left 2 m. Actually no, go forward 2 m.": a sentence that opens with a mark and a verb
    // says the sentence before it again.
    if (c < 2 || !isSaidVerb(w[r]) || !isOneOf(w[i], {"no", "sorry", "actually", "i"})) return std::nullopt;
    std::size_t start = c - 1;
    while (start > 0 && w[start - 1] != kBoundary) --start;
    Words out(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(start));
    out.insert(out.end(), w.begin() + static_cast<std::ptrdiff_t>(r), w.end());
    return out;
  }
  const auto tail = [&](std::size_t from) { return Words(w.begin() + static_cast<std::ptrdiff_t>(from), w.end()); };
  const auto head = [&](std::size_t to) { return Words(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(to)); };
  const auto restart = [&]() -> std::optional<Words> {
    // Only a part that said something of the motion is said again ("alrighty, sorry, come back"
    // corrects nothing).
    const std::size_t start = partStart(w, c - 1);
    const bool said = std::any_of(
        w.begin() + static_cast<std::ptrdiff_t>(start), w.begin() + static_cast<std::ptrdiff_t>(c),
        [&](const std::string& x) { return isSaidVerb(x) || isSaidDirection(x) || readDigits(x) || numberWord(x); });
    if (!said) return std::nullopt;
    Words out = head(start);
    const Words rest = tail(r);
    out.insert(out.end(), rest.begin(), rest.end());
    return out;
  };
  if (const auto said = readNumber(w, r)) {
    const bool own_unit = said->end < w.size() && readUnit(w[said->end]);
    const auto old = lastNumberBefore(w, c, own_unit);
    if (!old || old->first < partStart(w, c - 1)) return std::nullopt;
    Words out = head(old->first);
    out.insert(out.end(), w.begin() + static_cast<std::ptrdiff_t>(r),
               w.begin() + static_cast<std::ptrdiff_t>(said->end + (own_unit ? 1 : 0)));
    for (std::size_t k = old->second; k < c; ++k) out.push_back(w[k]);  // "degrees" of "30 degrees, sorry, 60"
    const Words rest = tail(said->end + (own_unit ? 1 : 0));
    out.insert(out.end(), rest.begin(), rest.end());
    return out;
  }
  if (isSaidDirection(w[r])) {
    // A direction with a number of its own says the part again ("forward 2 m, no, right 3 m").
    for (std::size_t k = r + 1; k < w.size() && k <= r + 3 && w[k] != "," && w[k] != kBoundary; ++k)
      if (readNumber(w, k)) return restart();
    std::optional<std::size_t> old, any;
    for (std::size_t k = partStart(w, c - 1); k < c; ++k) {
      if (!isSaidDirection(w[k])) continue;
      any = k;
      if (isSideWord(w[k]) == isSideWord(w[r])) old = k;
    }
    if (!old) old = any;
    if (!old) return std::nullopt;
    Words out = head(*old);
    out.push_back(w[r]);
    for (std::size_t k = *old + 1; k < c; ++k) out.push_back(w[k]);
    const Words rest = tail(r + 1);
    out.insert(out.end(), rest.begin(), rest.end());
    return out;
  }
  if (isSaidVerb(w[r])) return restart();
  return std::nullopt;
}

}  // namespace

Words readReasons(const Words& w) {
  Words out;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const bool lead = isOneOf(w[i], {"so", "because", "cause", "since", "coz", "cuz"});
    const std::string before = i > 0 ? w[i - 1] : "";
    const bool after_motion =
        i > 0 && (isSaidDirection(before) || readUnit(before) || readDigits(before) || numberWord(before) != nullptr);
    out.push_back(lead && after_motion && i + 1 < w.size() ? std::string(",") : w[i]);
  }
  return out;
}

Words readAfterAsThen(const Words& w) {
  Words out = w;
  for (std::size_t i = 1; i + 1 < out.size(); ++i) {
    const bool bare_verb = isOneOf(out[i + 1], {"go", "turn", "move", "drive", "walk", "come", "rotate", "back",
                                                "reverse", "spin", "head", "make", "take", "stop"});
    if (out[i] == "after" && (out[i - 1] == "," || out[i - 1] == kBoundary) && bare_verb) out[i] = "then";
  }
  return out;
}

Words readOpeningRight(const Words& w) {
  Words out;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const bool opens = i == 0 || w[i - 1] == kBoundary;
    if (opens && matchesAt(w, i, {"right", "then", ","})) {
      i += 2;
      continue;
    }
    out.push_back(w[i]);
  }
  return out;
}

Words readCorrections(const Words& words) {
  Words w = words;
  for (std::size_t i = 1; i < w.size(); ++i) {
    const std::size_t n = correctionMarkAt(w, i);
    if (n == 0) continue;
    // "actually" and "rather" correct only after a pause ("go left, actually right").
    if (isOneOf(w[i], {"actually", "rather"}) && w[i - 1] != "," && w[i - 1] != kBoundary) continue;
    if (auto corrected = applyCorrection(w, i, n)) {
      w = std::move(*corrected);
      i = 0;  // a later mark corrects what the earlier one left
    }
  }
  return w;
}

Words dropIntensifiers(const Words& w) {
  Words out;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const bool last = i + 1 == w.size();
    if (!last && w[i] == "right") {
      const bool before_place = w[i + 1] == "behind" || matchesAt(w, i + 1, {"in", "front"});
      const bool after_be = i > 0 && isOneOf(w[i - 1], {"am", "is", "are"}) &&
                            isOneOf(w[i + 1], {"here", "there", "over", "next", "beside", "by", "near", "ahead"});
      if (before_place || after_be) continue;
    }
    if (!last && w[i] == "straight" &&
        isOneOf(w[i + 1], {"back", "backward", "backwards", "behind", "left", "right", "to"}))
      continue;
    out.push_back(w[i]);
  }
  return out;
}

Words readInchAsVerb(const Words& w) {
  Words out;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const bool verb = isOneOf(w[i], {"inch", "inches"}) && i + 1 < w.size() &&
                      isOneOf(w[i + 1], {"forward", "forwards", "ahead", "back", "backward", "backwards", "left",
                                         "right", "closer", "over"});
    const bool counted =
        i > 0 && (isOneOf(w[i - 1], {"a", "an"}) || readDigits(w[i - 1]) || numberWord(w[i - 1]) != nullptr);
    if (!verb || counted) {
      out.push_back(w[i]);
      continue;
    }
    out.insert(out.end(), {"move", "a", "little"});
  }
  return out;
}

Words readSmallAsAmount(const Words& w) {
  Words out;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const bool amount =
        w[i] == "small" && (i == 0 || w[i - 1] != "a") &&
        (i + 1 == w.size() || isDirection(w[i + 1]) || isOneOf(w[i + 1], {"to", "and", ","}) || w[i + 1] == kBoundary);
    if (amount)
      out.insert(out.end(), {"a", "little"});
    else
      out.push_back(w[i]);
  }
  return out;
}

Words readVagueCounts(const Words& w) {
  Words out;
  for (std::size_t i = 0; i < w.size();) {
    const auto vague = vagueCountAt(w, i);
    const std::size_t after = vague ? i + vague->words : i;
    const auto unit = vague && after < w.size() ? readUnit(w[after]) : std::nullopt;
    if (!unit || *unit == SpokenUnit::kMetre || unitInfo(*unit).kind != QuantityKind::kDistance) {
      out.push_back(w[i++]);
      continue;
    }
    out.push_back(std::to_string(vague->count));
    i = after;
  }
  return out;
}

Words cleanUp(const Words& words) {
  const Words rewritten = applyRewrites(
      applyRewrites(readAfterAsThen(readReasons(readCorrections(readOpeningRight(words)))), fillerRewrites()),
      phraseRewrites());
  return readSmallAsAmount(
      readInchAsVerb(readVagueCounts(dropIntensifiers(readTurnFractions(readHalfTurns(rewritten))))));
}

Words collapseRepeats(const Words& w) {
  Words out;
  for (const auto& x : w) {
    if (out.empty() || x != out.back() || readDigits(x) || numberWord(x) != nullptr) out.push_back(x);
  }
  return out;
}

}  // namespace s2t::dlm::text::detail
