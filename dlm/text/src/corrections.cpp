#include "dlm/text/src/corrections.h"

#include <algorithm>
#include <optional>
#include <utility>

#include "dlm/text/spoken_numbers.h"
#include "dlm/text/src/homophones.h"
#include "dlm/text/src/lexicon.h"
#include "dlm/text/src/way_words.h"

namespace s2t::dlm::text::detail {
namespace {

// A word that says how exactly a number is meant ("only", "just", "about").
bool isHedge(const std::string& x) {
  return isOneOf(x, {"only", "just", "exactly", "about", "roughly", "approximately", "like", "maybe", "nearly",
                     "almost", "precisely"});
}

bool isHesitation(const std::string& x) {
  return isOneOf(x, {"uh", "um", "umm", "er", "erm", "uhm", "hmm", "ah", "oh"});
}
// How many words of a correction's mark start at `i` ("no", "sorry", "i mean", "no wait",
// "make it", "or rather"), the marks said in a row taken together ("no, sorry, make it"); 0: none.
std::size_t correctionMarkAt(const Words& w, std::size_t i) {
  std::size_t j = i;
  // "wait, make that three": the hold verb said as a pause, only before another mark.
  if (matchesAt(w, i, {"wait"}) && !matchesAt(w, i + 1, {"no"})) {
    const std::size_t k = i + 1 < w.size() && w[i + 1] == "," ? i + 2 : i + 1;
    if (k >= w.size() || w[k] == "wait" || correctionMarkAt(w, k) == 0) return 0;
    j = k;
  }
  for (bool more = true; more;) {
    more = false;
    for (const Words& mark : {Words{"no", "wait"},
                              Words{"wait", "no"},
                              Words{"i", "mean"},
                              Words{"i", "meant"},
                              Words{"or", "rather"},
                              Words{"scratch", "that"},
                              Words{"make", "it"},
                              Words{"make", "that"},
                              Words{"my", "bad"},
                              Words{"no"},
                              Words{"sorry"},
                              Words{"actually"},
                              Words{"rather"},
                              Words{"correction"},
                              Words{"oops"},
                              Words{"nope"},
                              Words{"let", "me", "rephrase"},
                              Words{"let", "me", "try", "again"},
                              Words{"hang", "on"},
                              Words{"hold", "on"},
                              Words{"forget", "that"},
                              Words{"never", "mind"},
                              Words{"cancel", "that"},
                              Words{"i", "have", "changed", "my", "mind"},
                              Words{"i", "changed", "my", "mind"},
                              Words{"change", "of", "plan"},
                              Words{"better", "idea"},
                              Words{"on", "reflection"},
                              Words{"on", "second", "thought"},
                              Words{"on", "second", "thoughts"},
                              Words{"silly", "me"},
                              Words{"but", "actually"},
                              Words{","},
                              Words{"uh"},
                              Words{"um"},
                              Words{"er"},
                              Words{"erm"}}) {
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

// Where the number said at `r` ends: a number's words, or one said with its unit's words ("half
// a metre", "a few feet", "a foot"); nothing when none is said there.
std::optional<std::size_t> numberEndAt(const Words& w, std::size_t r) {
  if (const auto n = readNumber(w, r)) return n->end;
  const auto before_unit = [&](std::size_t k) -> std::optional<std::size_t> {
    if (k < w.size() && readUnit(w[k])) return k;
    return std::nullopt;
  };
  if (matchesAt(w, r, {"half", "a"}) || matchesAt(w, r, {"half", "an"})) return before_unit(r + 2);
  if (const auto vague = vagueCountAt(w, r)) return before_unit(r + vague->words);
  if (isOneOf(w[r], {"a", "an"})) return before_unit(r + 1);
  return std::nullopt;
}

// The last number said in w[0, end): its first word and the word after it (its unit's, when
// `with_unit` and one follows). "a metre" is a number of its unit ("move back a metre, no, one
// foot"). Nothing when none.
std::optional<std::pair<std::size_t, std::size_t>> lastNumberBefore(const Words& w, std::size_t end, bool with_unit) {
  std::optional<std::pair<std::size_t, std::size_t>> last;
  for (std::size_t a = 0; a < end;) {
    const auto n = numberEndAt(w, a);  // "a metre", "a few metres", "half a metre" too
    if (!n || *n > end) {
      ++a;
      continue;
    }
    std::size_t b = *n;
    if (with_unit && b < end && readUnit(w[b])) ++b;
    last = std::make_pair(a, b);
    a = std::max(*n, a + 1);
  }
  return last;
}

// A mark that, opening a sentence, corrects the sentence before ("No, forward.", "Correction:
// retreat 0.8 m.", "Wait, no. Make a turn to the right.").
bool opensASentence(const std::string& mark) {
  return isOneOf(mark, {"no", "sorry", "actually", "i", "wait", "correction", "oops", "nope", "scratch", "forget",
                        "let", "hang", "hold", "cancel", "change", "better", "on", "silly"});
}

// A verb at w[r]: one of motion, or a word a way or a number follows ("cut diagonally
// forward-left", "swivel 45 degrees").
bool saysAGoing(const Words& w, std::size_t r) {
  const auto way = [](const std::string& x) { return isSaidDirection(x) || isOneOf(x, {"diagonally", "sideways"}); };
  const bool said_after = r + 1 < w.size() && (way(w[r + 1]) || readNumber(w, r + 1));
  // "make a left turn", "take yourself four feet to the left": a verb of doing with its object.
  const bool doing = r + 1 < w.size() && isOneOf(w[r], {"make", "take", "do", "hang", "pull"}) &&
                     isOneOf(w[r + 1], {"a", "an", "turn", "yourself"});
  return isSaidVerb(w[r]) || doing || (r + 1 < w.size() && w[r + 1] == "yourself") ||
         (said_after && !way(w[r]) && !readNumber(w, r) && !numberEndAt(w, r) && !isHedge(w[r]) &&
          !isOneOf(w[r], {"to", "the", "your", "and", ",", "then", "by", "for", "around"}));
}

// Where the part holding w[c] starts: after the last comma, "then", "and" or sentence end before
// it (not the "and" of a number: "four and a half meters").
std::size_t partStart(const Words& w, std::size_t c) {
  for (std::size_t k = c; k-- > 0;) {
    const bool of_a_number =
        w[k] == "and" && (matchesAt(w, k + 1, {"a", "half"}) || matchesAt(w, k + 1, {"a", "quarter"}));
    if ((isOneOf(w[k], {",", "then", "and"}) && !of_a_number) || w[k] == kBoundary) return k + 1;
  }
  return 0;
}

// True when w[from, to) is one clause: no "then", "and" (but that of a number) or sentence end,
// and no verb, only the words of a place ("300 cm, on your right-hand side").
bool oneClause(const Words& w, std::size_t from, std::size_t to) {
  for (std::size_t k = from; k < to; ++k)
    if (isOneOf(w[k], {"then", "and"}) || w[k] == kBoundary || (k > from && isSaidVerb(w[k]))) return false;
  return true;
}

// A verb that says its way ("reverse 12 inches, sorry, I mean forwards"): it is what a way of
// ahead or back corrects.
bool isVerbOfAWay(const std::string& x) {
  return isOneOf(x, {"reverse", "backpedal", "retreat", "advance"});
}

// A word a recogniser writes for a side ("turn 120 degrees to the write, sorry, I mean left":
// the sound is read only when words are mapped, after this first reading).
bool soundsAsASide(const std::string& x) {
  const auto sound = soundAlikeTarget(x);
  return sound && isSide(*sound);
}
bool isSaidWay(const std::string& x) {
  return isSaidDirection(x) || soundsAsASide(x);
}
bool isSideOrSoundsAsOne(const std::string& x) {
  return isSaidDirection(x) ? isSideWord(x) : soundsAsASide(x);
}

// The last way of `way`'s kind (a side for a side, else any way) in the part before w[c], or,
// when the part says none ("the tractor is 5 yards on your left; go to it, no, to your right"),
// in the sentence before it.
std::optional<std::size_t> lastWayBefore(const Words& w, std::size_t c, const std::string& way) {
  std::size_t from = partStart(w, c - 1);
  for (int tries = 0; tries < 2; ++tries) {
    std::optional<std::size_t> old, any;
    for (std::size_t k = from; k < c; ++k) {
      if (!isSaidWay(w[k]) && !(isVerbOfAWay(w[k]) && !isSideWord(way))) continue;
      any = k;
      if (isSaidWay(w[k]) && isSideOrSoundsAsOne(w[k]) == isSideWord(way)) old = k;
    }
    if (old || any) return old ? old : any;
    if (from < 2 || w[from - 1] != kBoundary) return std::nullopt;
    c = from - 1;
    from = c;
    while (from > 0 && w[from - 1] != kBoundary) --from;
  }
  return std::nullopt;
}

// The correction at mark `i` (its `n` words) applied: what the person finally meant, or nothing
// when the words after the mark are not a direction, a number or a verb, or nothing precedes it.
std::optional<Words> applyCorrection(const Words& w, std::size_t i, std::size_t n) {
  std::size_t c = i;  // the last word said before the mark
  while (c > 0 && (w[c - 1] == "," || isHesitation(w[c - 1]))) --c;
  if (c == 0 || i + n >= w.size()) return std::nullopt;
  // "move 3 m to the left, or rather to the right": the way said with its preposition.
  std::size_t r = i + n;  // the replacement
  // A mark said as a sentence of its own: the next one corrects ("Turn 110 degrees left. Wait,
  // no. Make a turn of 110 to the right."); "actually no, you go right 2.5 m": the listener named
  // before the verb; "no, only 120 degrees": a hedge before the number.
  if (r + 1 < w.size() && w[r] == kBoundary) ++r;
  if (r + 1 < w.size() && w[r] == "you" && isSaidVerb(w[r + 1])) ++r;
  while (r + 1 < w.size() && isHedge(w[r])) ++r;
  while (r + 1 < w.size() && isOneOf(w[r], {"to", "the", "your"}) && !isSaidDirection(w[r]) &&
         (isSaidDirection(w[r + 1]) || isOneOf(w[r + 1], {"the", "your"})))
    ++r;
  if (w[c - 1] == kBoundary && c >= 2 && isSaidDirection(w[r]) && opensASentence(w[i])) {
    --c;  // "Go back 2 m. No, forward.": the way of the sentence before, said again
  } else if (w[c - 1] == kBoundary) {
    // "Go left 2 m. Actually no, go forward 2 m.": a sentence that opens with a mark and a verb
    // says the sentence before it again.
    if (c < 2 || !saysAGoing(w, r) || !opensASentence(w[i])) return std::nullopt;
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
    // A part of only a number goes with the verb and way of the one before it ("drive over to
    // the left, five meters, no, sorry, go ahead just a little").
    std::size_t start = partStart(w, c - 1);
    const auto saysHow = [&](std::size_t from, std::size_t to) {
      for (std::size_t k = from; k < to; ++k)
        if (saysAGoing(w, k) || isSaidDirection(w[k])) return true;
      return false;
    };
    while (start >= 2 && w[start - 1] == "," && !saysHow(start, c)) {
      const std::size_t before = partStart(w, start - 1);
      if (before >= start - 1) break;
      start = before;
    }
    const bool said = std::any_of(
        w.begin() + static_cast<std::ptrdiff_t>(start), w.begin() + static_cast<std::ptrdiff_t>(c),
        [&](const std::string& x) { return isSaidVerb(x) || isSaidDirection(x) || readDigits(x) || numberWord(x); });
    if (!said) return std::nullopt;
    Words out = head(start);
    const Words rest = tail(r);
    out.insert(out.end(), rest.begin(), rest.end());
    return out;
  };
  if (const auto said_end = numberEndAt(w, r)) {
    const bool own_unit = *said_end < w.size() && readUnit(w[*said_end]);
    const std::size_t said_to = *said_end + (own_unit ? 1 : 0);
    const auto old = lastNumberBefore(w, c, own_unit);
    if (!old || (old->first < partStart(w, c - 1) && !oneClause(w, old->first, c))) return std::nullopt;
    Words out = head(old->first);
    out.insert(out.end(), w.begin() + static_cast<std::ptrdiff_t>(r), w.begin() + static_cast<std::ptrdiff_t>(said_to));
    for (std::size_t k = old->second; k < c; ++k) out.push_back(w[k]);  // "degrees" of "30 degrees, sorry, 60"
    const Words rest = tail(said_to);
    out.insert(out.end(), rest.begin(), rest.end());
    return out;
  }
  if (isSaidDirection(w[r])) {
    // A direction with a number or an amount of its own says the part again ("forward 2 m, no,
    // right 3 m", "go right 2.5 m, oops, I meant back up a little"), as one said as a verb does.
    if (matchesAt(w, r, {"back", "up"})) return restart();
    for (std::size_t k = r + 1; k < w.size() && k <= r + 3 && w[k] != "," && w[k] != kBoundary; ++k)
      if (readNumber(w, k) || isAmountWord(w[k])) return restart();
    const std::optional<std::size_t> old = lastWayBefore(w, c, w[r]);
    if (!old) return std::nullopt;
    Words out = head(*old);
    if (isVerbOfAWay(w[*old])) out.push_back("go");
    out.push_back(w[r]);
    for (std::size_t k = *old + 1; k < c; ++k) out.push_back(w[k]);
    const Words rest = tail(r + 1);
    out.insert(out.end(), rest.begin(), rest.end());
    return out;
  }
  if (saysAGoing(w, r)) return restart();
  return std::nullopt;
}

// "not left, right, 2 metres", "not left but right", "go right, not left": a way said with "not"
// beside another way of its kind is the one not meant; the other is.
Words readNegatedWays(const Words& w) {
  Words out;
  for (std::size_t i = 0; i < w.size(); ++i) {
    // "not your left": the way with its determiner.
    const std::size_t d = i + 2 < w.size() && isOneOf(w[i + 1], {"your", "the"}) ? 1 : 0;
    const bool negated =
        w[i] == "not" && i + 1 + d < w.size() && isSaidDirection(w[i + 1 + d]) && (i == 0 || w[i - 1] != "do");
    if (!negated) {
      out.push_back(w[i]);
      continue;
    }
    const std::string& way = w[i + 1 + d];
    const auto sameKind = [&](const std::string& x) { return isSaidDirection(x) && isSideWord(x) == isSideWord(way); };
    // Before the way meant: "not left, right" / "not left but right".
    const std::size_t k = i + 2 + d < w.size() && isOneOf(w[i + 2 + d], {",", "but"}) ? i + 3 + d : w.size();
    if (k < w.size() && sameKind(w[k])) {
      i += 2 + d;  // the "," or "but" goes with the words not meant
      continue;
    }
    // After it: "go right, not left", "to your right not your left" (a recogniser writes no comma).
    const bool comma = !out.empty() && out.back() == ",";
    const std::size_t before = out.size() - (comma ? 1 : 0);
    if (before >= 1 && sameKind(out[before - 1]) && out[before - 1] != way) {
      if (comma) out.pop_back();
      i += d + 1;
      continue;
    }
    out.push_back(w[i]);
  }
  return out;
}

// "go left 2 m, no, the other way", "no the other way right": after a mark, "the other way" is
// the opposite of the side said last; before a side it only announces that side.
Words readOtherWay(const Words& w) {
  Words out;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const bool marked =
        i > 0 && (correctionMarkAt(w, i - 1) > 0 || (w[i - 1] == "," && i > 1 && correctionMarkAt(w, i - 2) > 0));
    const bool other = matchesAt(w, i, {"the", "other", "way"}) && marked &&
                       !(i + 3 < w.size() && isOneOf(w[i + 3], {"is", "are"}));  // "the other way is blocked"
    if (!other) {
      out.push_back(w[i]);
      continue;
    }
    if (i + 3 < w.size() && isSideWord(w[i + 3])) {
      i += 2;
      continue;
    }
    const auto last =
        std::find_if(out.rbegin(), out.rend(), [](const std::string& x) { return x == "left" || x == "right"; });
    if (last == out.rend()) {
      out.push_back(w[i]);
      continue;
    }
    out.push_back(*last == "left" ? "right" : "left");
    i += 2;
  }
  return out;
}

}  // namespace

Words readCorrections(const Words& words) {
  Words w = readOtherWay(readNegatedWays(words));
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

}  // namespace s2t::dlm::text::detail
