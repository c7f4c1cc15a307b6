#include "dlm/text/src/rewrites.h"

#include <algorithm>
#include <initializer_list>
#include <optional>
#include <utility>

#include "dlm/text/spoken_numbers.h"
#include "dlm/text/src/corrections.h"
#include "dlm/text/src/homophones.h"
#include "dlm/text/src/speeds.h"
#include "dlm/text/src/spelling.h"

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

// How many words of a fraction of a whole turn start at `i` ("a quarter", "an eighth", "halfway",
// "half way", "a half", each with an optional "of a turn|circle|rotation|revolution|spin"), and
// its `degrees`; 0: none there, or the fraction counts a length ("a quarter mile", "a quarter of
// a meter").
std::size_t turnFractionAt(const Words& w, std::size_t i, double& degrees) {
  std::size_t n = 0;
  if (matchesAt(w, i, {"a", "quarter"}) || matchesAt(w, i, {"one", "quarter"})) n = 2, degrees = 90;
  if (matchesAt(w, i, {"an", "eighth"}) || matchesAt(w, i, {"one", "eighth"})) n = 2, degrees = 45;
  if (matchesAt(w, i, {"a", "half"}) || matchesAt(w, i, {"half", "way"})) n = 2, degrees = 180;
  if (matchesAt(w, i, {"halfway"})) n = 1, degrees = 180;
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
    // Past the side, said before the fraction ("turn to the left a quarter", "rotate to the right
    // by a quarter").
    const auto sideWord = [](const std::string& x) {
      return isOneOf(x, {"left", "right", "to", "the", "your", "by", "clockwise", "counterclockwise", "anticlockwise"});
    };
    std::size_t j = i + 1;
    while (j < w.size() && j - i <= 5 && sideWord(w[j])) ++j;
    double degrees = 0;
    const std::size_t n = turnFractionAt(w, j, degrees);
    if (n == 0) {
      out.push_back(w[i++]);
      continue;
    }
    if (degrees == 180) {
      // A half turn ends facing back whichever way it goes: its side says nothing of the pose.
      out.insert(out.end(), {"turn", "around"});
      i = j + n;
      if (i < w.size() && isOneOf(w[i], {"around", "round", "about"})) ++i;
      continue;
    }
    out.insert(out.end(), w.begin() + static_cast<std::ptrdiff_t>(i), w.begin() + static_cast<std::ptrdiff_t>(j));
    if (!out.empty() && out.back() == "by") out.pop_back();
    out.insert(out.end(), {degrees == 90 ? "90" : "45", "degrees"});
    i = j + n;
  }
  return out;
}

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

Words readNumberSounds(const Words& w) {
  Words out = w;
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const auto unit = readUnit(w[i + 1], false);
    if (!unit || unitInfo(*unit).kind == QuantityKind::kCount) continue;
    if (i > 0 && (readDigits(w[i - 1]) || numberWord(w[i - 1]) != nullptr)) continue;  // "five to ten metres"
    if (w[i] == "ate") out[i] = "eight";
    if (w[i] == "won") out[i] = "one";
    if (w[i] == "to" || w[i] == "too") out[i] = "two";
    if (w[i] == "for" || w[i] == "fore") out[i] = "four";
    if (w[i] == "free") out[i] = "three";
  }
  return out;
}

Words readMisheardUnits(const Words& w) {
  Words out = w;
  for (std::size_t i = 1; i < w.size(); ++i) {
    const bool counted = readDigits(w[i - 1]) || numberWord(w[i - 1]) != nullptr;
    if (!counted || w[i].size() < 5 || readUnit(w[i]) || numberWord(w[i]) != nullptr) continue;
    for (const auto& u : unitSpellings()) {
      if (u.informal || u.word.size() < 5 || editDistance(w[i], u.word, 1) != 1) continue;
      out[i] = u.word;
      break;
    }
  }
  return out;
}

namespace {

// Two edits or fewer from a way of five letters or more ("forword", "backwords"): only such a
// pair is looked up by its sound (the dictionary is read at the first look-up).
bool spelledNearAWay(const std::string& joined) {
  return std::any_of(directionList().begin(), directionList().end(),
                     [&](const std::string& d) { return d.size() >= 5 && editDistance(joined, d, 2) <= 2; });
}

}  // namespace

Words joinSplitWays(const Words& w) {
  const auto way = [](const std::string& x) { return (isSaidDirection(x) || isDirection(x)) && x != "away"; };
  const auto joined = [&](std::size_t i, std::size_t n) {
    std::string whole;
    for (std::size_t k = i; k < i + n; ++k) whole += w[k];
    return whole;
  };
  Words out;
  for (std::size_t i = 0; i < w.size(); ++i) {
    std::size_t n = 3;  // three words, then two ("anti clock wise", "a round"; not "a left")
    while (n >= 2 && (i + n > w.size() || way(w[i + n - 1]) || !way(joined(i, n)))) --n;
    if (n >= 2) {
      out.push_back(joined(i, n));
      i += n - 1;
    } else if (const auto heard =
                   i + 1 < w.size() && !way(w[i]) && !way(w[i + 1]) && !isFiller(w[i]) && spelledNearAWay(joined(i, 2))
                       ? soundAlikeOfPair(w[i], w[i + 1])
                       : std::nullopt;
               heard && way(*heard)) {
      out.push_back(*heard);
      ++i;
    } else {
      out.push_back(w[i]);
    }
  }
  return out;
}

Words readDoneDistances(const Words& w) {
  Words out = w;
  for (std::size_t i = 0; i + 2 < w.size(); ++i) {
    if (!isOneOf(w[i], {"do", "cover"})) continue;
    const auto n = readNumber(w, i + 1);
    const auto unit = n && n->end < w.size() ? readUnit(w[n->end]) : std::nullopt;
    if (!unit || unitInfo(*unit).kind == QuantityKind::kCount) continue;
    out[i] = unitInfo(*unit).kind == QuantityKind::kAngle ? "turn" : "move";
  }
  return out;
}

Words readModalRequests(const Words& w) {
  Words out;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const bool request = w[i] == "you" && i + 2 < w.size() &&
                         isOneOf(w[i + 1], {"can", "could", "may", "might", "should", "must", "will", "would"}) &&
                         (isSaidVerb(w[i + 2]) || isOneOf(w[i + 2], {"back", "give", "make", "take", "do", "a", "an"}));
    if (request) {
      ++i;
      continue;
    }
    out.push_back(w[i]);
  }
  return out;
}

Words readSmallAsAmount(const Words& w) {
  Words out;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const bool amount = w[i] == "small" && (i + 1 == w.size() || isDirection(w[i + 1]) ||
                                            isOneOf(w[i + 1], {"to", "and", ","}) || w[i + 1] == kBoundary);
    // "reverse a small increment" (its noun unknown, dropped): "a small" is "a little" too.
    if (amount && i > 0 && w[i - 1] == "a")
      out.push_back("little");
    else if (amount)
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

namespace {

// "back up, um, just slightly": filler said between commas leaves two, which would keep apart
// the words a phrase rewrite reads together.
Words joinEmptyClauses(const Words& w) {
  Words out;
  for (const auto& x : w) {
    if (x != "," || out.empty() || out.back() != ",") out.push_back(x);
  }
  return out;
}

}  // namespace

Words cleanUp(const Words& words) {
  const Words said = readAfterAsThen(readReasons(readCorrections(
      readSpeedsAndDurations(readNumberSounds(readMisheardUnits(readOpeningRight(joinSplitWays(words))))))));
  const Words rewritten =
      applyRewrites(readModalRequests(joinEmptyClauses(applyRewrites(said, fillerRewrites()))), phraseRewrites());
  return readSmallAsAmount(readInchAsVerb(
      readVagueCounts(dropIntensifiers(readTurnFractions(readHalfTurns(readDoneDistances(rewritten)))))));
}

Words collapseRepeats(const Words& w) {
  Words out;
  for (const auto& x : w) {
    if (out.empty() || x != out.back() || readDigits(x) || numberWord(x) != nullptr) out.push_back(x);
  }
  return out;
}

}  // namespace s2t::dlm::text::detail
