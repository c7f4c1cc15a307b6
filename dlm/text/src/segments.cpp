#include "dlm/text/src/segments.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

#include "dlm/text/src/direction_phrases.h"
#include "dlm/text/src/end_remarks.h"
#include "dlm/text/src/lexicon.h"
#include "dlm/text/src/number_slots.h"

namespace s2t::dlm::text::detail {
namespace {

Words clauseAt(const Words& w, std::size_t i);

// "forward 1, left 1", "forward 3 m and left 2 m": after a comma or "and", a direction with its
// own number in a segment that already has a direction and a number starts the next motion.
bool startsNewDirection(const Words& segment, const Words& w, std::size_t next) {
  auto has = [&](auto pred) { return std::any_of(segment.begin(), segment.end(), pred); };
  // A vague count says a distance as a number does, and a small amount an amount ("turn right a
  // bit, forward half a meter").
  const auto number = [](const std::string& x) {
    return isOneOf(x, {Standardizer::kNumberToken, "few", "couple", "several", "little", "bit", "slightly"});
  };
  if (next >= w.size() || !isDirection(w[next]) || !has(number) || !has(isDirection)) return false;
  for (std::size_t j = next + 1; j < w.size() && j < next + 4 && w[j] != ","; ++j) {
    if (w[j] == "at") return false;  // "forward and left at 45 deg": the angle of the same motion
    if (number(w[j])) return true;
  }
  return false;
}

// "turn left, forward 1 m", "turn right and 2 m ahead": after a turn that has its side, a way
// ahead or back, with its distance or not, is the next motion, not more of the turn (a turn in place goes
// nowhere); an angle ("turn left, 30 degrees") still completes it.
bool startsMotionAfterTurn(const Words& segment, const Words& w, std::size_t next) {
  if (segment.empty() || segment.front() != "turn" || next >= w.size()) return false;
  const bool sided = std::any_of(segment.begin(), segment.end(), [](const std::string& x) {
    return isOneOf(x, {"left", "right", "around", "clockwise", "counterclockwise"});
  });
  if (!sided) return false;
  const auto way = [&](std::size_t j) {
    return j < w.size() && isOneOf(w[j], {"forward", "ahead", "back", "backward", "straight"});
  };
  // "turn left, 2 m forward"; a distance alone ("cut left, eight yards") is the going that way
  // of direction_phrases.h, which ends in the same pose.
  return way(next) ||
         (w[next] == Standardizer::kNumberToken && next + 1 < w.size() && w[next + 1] == "m" && way(next + 2));
}

// "take a left", "make a right turn": a turn said as a noun, which starts a motion as a verb
// does ("turn around and take a left" is two parts).
bool startsTurnNoun(const Words& w, std::size_t next) {
  if (next + 1 >= w.size() || !isOneOf(w[next], {"take", "make", "do"})) return false;
  if (w[next + 1] == "turn" || matchesAt(w, next + 1, {"a", "turn"})) return true;  // "make a turn to the left"
  return next + 2 < w.size() && w[next + 1] == "a" && (w[next + 2] == "left" || w[next + 2] == "right");
}

// "rotate anticlockwise five meters forward": with no mark at all, a distance and its way after
// a turn that has its side and no amount is the next motion (as startsMotionAfterTurn's after a
// comma; a distance alone is the going that way).
bool startsUnmarkedMotionAfterTurn(const Words& segment, const Words& w, std::size_t next) {
  if (std::find(segment.begin(), segment.end(), Standardizer::kNumberToken) != segment.end()) return false;
  if (next + 2 >= w.size() || w[next] != Standardizer::kNumberToken || w[next + 1] != "m") return false;
  return startsMotionAfterTurn(segment, w, next);
}

// "after you turn left", "once you've backed up", "as soon as you", "before you": a clause of
// time whose part runs after (before, for "before") the part it is said with. Returns the
// number of its lead words, 0 when none starts at `i`.
std::size_t temporalLead(const Words& w, std::size_t i) {
  std::size_t n = 0;
  if (matchesAt(w, i, {"as", "soon", "as", "you"})) {
    n = 4;
  } else if (i + 1 < w.size() && isOneOf(w[i], {"after", "once", "when", "before"}) && w[i + 1] == "you") {
    n = 2;
  } else if (i + 1 < w.size() && isOneOf(w[i], {"after", "before"}) && isMotionVerb(w[i + 1])) {
    return 1;  // "after going 10 m", "before moving" (the mapper reads the verb's base form)
  } else {
    return 0;
  }
  if (i + n < w.size() && isOneOf(w[i + n], {"have", "are"})) ++n;  // "you've turned", "you're done"
  // "once you're done backing up 2 m" (the mapper reads "done" as its base form, "do").
  if (i + n + 1 < w.size() && w[i + n] == "do" && isMotionVerb(w[i + n + 1])) ++n;
  return n;
}

// "go forward two meters turn left", "turn right go forward three meters": a speech
// recogniser writes no comma, so a verb of motion right after a part that is complete (its own
// verb and its way, then a direction, a unit or an amount just before) starts the next part as
// "and" would.
// After an article or a preposition the verb is a noun ("toward the turn").
bool startsUnmarkedVerb(const Words& segment, const Words& w, std::size_t next) {
  if (next == 0 || next >= w.size() || segment.empty() || !isMotionVerb(w[next])) return false;
  const std::string& before = w[next - 1];
  const bool ended = isDirection(before) || isUnitWord(before) ||
                     isOneOf(before, {"m", "deg", "around", "little", "bit", "slightly", "further", "more"});
  // The part says its way: "travel 2 m bearing 60 degrees right" (the mapper's "bearing" -> "turn")
  // is one angled motion, and no way is said before it. A going with its distance and no way is
  // complete too ("advance five feet go right five yards"), when the next going says a distance
  // of its own ("advance five meters go to the left" is the recogniser's "over to the left") and
  // no angle ("travel two meters bearing sixty degrees right": "bearing" read "move" there).
  const Words rest = clauseAt(w, next);
  const bool distance_only = std::none_of(segment.begin(), segment.end(), isDirection) && segment.size() >= 3 &&
                             segment[segment.size() - 2] == Standardizer::kNumberToken && segment.back() == "m" &&
                             w[next] != "turn" && std::find(rest.begin(), rest.end(), "m") != rest.end() &&
                             std::find(rest.begin(), rest.end(), "deg") == rest.end();
  // A way said without how far, then a second verb of going, says that way again ("go straight
  // proceed for 1.5 m", "drive back-right advance 11.5 m"); a turn or a hold after it, or any verb
  // after a part with its amount or after a turn, is the next part.
  const bool amount = std::any_of(segment.begin(), segment.end(), [](const std::string& x) {
    return isOneOf(x, {Standardizer::kNumberToken, "little", "bit", "slightly", "few", "couple"});
  });
  // "a little bit back shift leftwards": a small amount and its way are a part with no verb.
  const bool small_way =
      isDirection(segment.back()) && std::all_of(segment.begin(), segment.end() - 1, [](const std::string& x) {
        return isOneOf(x, {"a", "little", "bit", "slightly", "more"});
      });
  const bool verb = std::any_of(segment.begin(), segment.end(), isMotionVerb) || small_way;
  if (!ended || !verb || (std::none_of(segment.begin(), segment.end(), isDirection) && !distance_only) ||
      temporalLead(segment, 0) > 0)
    return false;
  // A verb with nothing after it in its clause is no part ("... 150 degrees okay turn": a
  // recogniser's "erm"), and a turn after a way said without how far needs its own side ("wheel
  // left turn forty five degrees" is the recogniser's "through", "proceed right turn 5.5 m" its
  // "rightward").
  const auto said = [&](std::size_t j) { return j < w.size() && w[j] != "," && w[j] != kBoundary; };
  if (!said(next + 1)) return false;
  if (amount || segment.front() == "turn") return true;
  if (w[next] == "turn") return isOneOf(w[next + 1], {"left", "right", "around", "clockwise", "counterclockwise"});
  return isOneOf(w[next], {"stop", "stay", "wait", "face"});
}

// "don't hit the wall", "careful not to bump the chair", "never stop": a clause that says what
// not to do. Beside a part that moves it is a caution, no motion of its own; alone ("don't
// move") it is the command.
bool startsCaution(const Words& w, std::size_t i) {
  return matchesAt(w, i, {"do", "not"}) || matchesAt(w, i, {"not", "to"}) || (i < w.size() && w[i] == "never");
}

bool cautions(const Words& part) {
  return startsCaution(part, 0) || matchesAt(part, 0, {"and", "do", "not"});
}

// A part as cut: its words, and how it began.
struct Part {
  Words words;
  bool apart = false;     ///< at a comma or a sentence end
  bool sentence = false;  ///< at a sentence end
};

bool pointsBack(const Words& segment);
bool statesPlace(const Words& segment);

// The part an amount said on its own completes, counting back from `i - 1`: past a thing only
// named ("BEHIND YOU! THE LADDER! FIVE METRES!") and past a pointing at a place stated just
// before it ("I'm on your left! Come to me! Three metres!"), both read with that place.
std::size_t partAnAmountCompletes(const std::vector<Part>& parts, std::size_t i) {
  std::size_t t = i - 1;
  const auto named = [](const Words& s) {
    return !hasMotionMeaning(s) && std::find(s.begin(), s.end(), Standardizer::kNumberToken) == s.end();
  };
  while (t > 0 && named(parts[t].words)) --t;
  if (t > 0 && pointsBack(parts[t].words) && statesPlace(parts[t - 1].words)) --t;
  return t;
}

// "Can you go left? Like, four meters.", "I'm behind you! Three meters behind you!", "TURN
// LEFT! ONE THIRTY-FIVE!": a part said in a sentence of its own that is only a magnitude (no
// verb, no direction the part before did not say) completes the part before it when that part
// said no amount; of a turn only an angle or a bare number does ("turn right, then 3 m to the
// right" is two motions).
void joinMagnitudes(std::vector<Part>& parts) {
  const auto has = [](const Words& s, auto pred) { return std::any_of(s.begin(), s.end(), pred); };
  const auto amount = [](const std::string& w) {
    return isOneOf(w, {Standardizer::kNumberToken, "few", "couple", "several"});
  };
  const auto turns = [](const std::string& w) { return isOneOf(w, {"turn", "around"}); };
  for (std::size_t i = 1; i < parts.size();) {
    Words& before = parts[partAnAmountCompletes(parts, i)].words;
    const Words& part = parts[i].words;
    const bool restates = std::all_of(part.begin(), part.end(), [&](const std::string& w) {
      return !isDirection(w) || std::find(before.begin(), before.end(), w) != before.end();
    });
    const bool magnitude = has(part, [](const std::string& w) { return w == Standardizer::kNumberToken; });
    const bool angle = !has(part, [](const std::string& w) { return w == "m"; });
    if (!parts[i].sentence || !magnitude || has(part, isMotionVerb) || !restates || has(before, amount) ||
        (has(before, turns) && !angle)) {
      ++i;
      continue;
    }
    for (const auto& w : part)
      if (!isDirection(w)) before.push_back(w);
    parts.erase(parts.begin() + static_cast<std::ptrdiff_t>(i));
  }
}

// A part of nothing but ways and sides ("BACK!", "left", "DIAGONAL!").
bool onlyDirections(const Words& part) {
  return !part.empty() && std::all_of(part.begin(), part.end(), isDirection);
}

// `part` says the way `word` says: the word itself, or a diagonal by its way and side.
bool says(const Words& part, const std::string& word) {
  const auto has = [&](std::initializer_list<const char*> words) {
    return std::any_of(part.begin(), part.end(), [&](const std::string& w) { return isOneOf(w, words); });
  };
  if (std::find(part.begin(), part.end(), word) != part.end()) return true;
  return isOneOf(word, {"diagonal", "diagonally"}) && has({"forward", "ahead", "back", "backward"}) &&
         has({"left", "right"});
}

bool saysAll(const Words& part, const Words& ways) {
  return std::all_of(ways.begin(), ways.end(), [&](const std::string& w) { return says(part, w); });
}

// "BACK A BIT! BACK!", "Look left, robot! Turn left!", "DIAGONAL! BACK-LEFT! TWO METRES!": a part
// said apart that is only ways and sides the part beside it says too is that part said again
// (shouted, or said first and then in full), no motion of its own; the fuller one is kept.
void dropRestatedWays(std::vector<Part>& parts) {
  for (std::size_t i = 1; i < parts.size();) {
    const Words& before = parts[i - 1].words;
    const Words& part = parts[i].words;
    if (!parts[i].apart) {
      ++i;
    } else if (onlyDirections(part) && saysAll(before, part)) {
      parts.erase(parts.begin() + static_cast<std::ptrdiff_t>(i));
    } else if (onlyDirections(before) && saysAll(part, before)) {
      parts[i].apart = parts[i - 1].apart;
      parts.erase(parts.begin() + static_cast<std::ptrdiff_t>(i - 1));
    } else {
      ++i;
    }
  }
}

// "go go go!", "go on", "move it", "I'll ring you later" (WordNet reads "ring" as a verb of
// going): a verb of going with nothing of where or how far urges or chats. Said apart, after a
// comma or in a sentence of its own, beside a part that moves, it is no motion of its own
// ("turn left and go" still goes: COMMANDS.md's 1 m forward).
bool urges(const Words& segment) {
  if (pointsBack(segment)) return false;  // "go to it", read with the place it points at
  for (const auto& w : segment) {
    if (w == Standardizer::kNumberToken || isDirection(w) || isUnitWord(w)) return false;
    if (isMotionVerb(w) && !isOneOf(w, {"move", "come"})) return false;
    if (isOneOf(w, {"little", "bit", "slightly", "further"})) return false;  // how far: a small move
  }
  return true;
}

void dropCautions(std::vector<Part>& parts) {
  const auto caution = [](const Part& p) { return cautions(p.words); };
  // Only beside a part that moves: "no no, don't move, stay there" is the hold. Alone, a motion
  // said not to be done is the hold too ("don't turn right", "never go back" turned and went):
  // COMMANDS.md's empty motion, in the hold's trained words.
  if (std::none_of(parts.begin(), parts.end(),
                   [&](const Part& p) { return !caution(p) && hasMotionMeaning(p.words); })) {
    for (Part& p : parts)
      if (caution(p) && hasMotionMeaning(p.words)) p.words = {"do", "not", "move"};
    return;
  }
  parts.erase(std::remove_if(parts.begin(), parts.end(), caution), parts.end());
}

void dropUrging(std::vector<Part>& parts) {
  const bool moves = std::any_of(parts.begin(), parts.end(), [](const Part& p) { return !urges(p.words); });
  // The first part is apart when the next one is ("hang on, go forward 3 m", "coming through!").
  for (std::size_t i = parts.size(); moves && i-- > 0;) {
    const bool apart = i > 0 ? parts[i].apart : parts.size() > 1 && parts[1].apart;
    if (apart && urges(parts[i].words)) parts.erase(parts.begin() + static_cast<std::ptrdiff_t>(i));
  }
}

// "keep it quiet near surgery": a keeping of anything but a way or a going, an order of no motion.
bool keepsAThing(const Words& part) {
  return part.size() > 1 && part.front() == "keep" && !isMotionWord(part[1]);
}

// "Go left 10 m, across the lane", "forward 7 m, everyone is waiting at the next painting",
// "back 8 m, I need the aisle clear", "reverse 7 m so the group can gather here": a part said
// apart that says nothing of where, how far or how much (no direction, number, unit, amount or
// turn) and is no order (it does not start with a verb of motion or of holding; "keep facing
// me" is one) is a remark on a part that does say where; the mapper's guesses for its words
// ("gather" -> "move", "is waiting" -> "is wait") are no motion.
bool remarks(const Words& part) {
  // "keep facing me": the heading a part keeps, which every way ahead or back keeps.
  const bool keeps_facing = matchesAt(part, 0, {"keep", "face"}) || matchesAt(part, 0, {"stay", "face"});
  if (part.empty() || (isMotionVerb(part.front()) && !keeps_facing && !keepsAThing(part))) return false;
  // ", after that, ...", ", then come here": a clause that a marker of order or time opens is a part.
  const bool marked = std::any_of(sequenceMarkers().begin(), sequenceMarkers().end(),
                                  [&](const Words& m) { return matchesAt(part, 0, m); });
  if (marked || isOneOf(part.front(), {"and", "next", "first"}) || temporalLead(part, 0) > 0 || cautions(part))
    return false;
  return std::none_of(part.begin(), part.end(), [](const std::string& w) {
    return w == Standardizer::kNumberToken || isDirection(w) || isUnitWord(w) ||
           isOneOf(w, {"little", "bit", "slightly", "further", "turn", "few", "couple"});
  });
}

bool saysWhere(const Words& part) {
  return std::any_of(part.begin(), part.end(),
                     [](const std::string& w) { return w == Standardizer::kNumberToken || isDirection(w); });
}

bool glue(const std::string& w) {
  return isOneOf(w, {"to", "your", "the", "on", "at", "in", "of", "a", "over", "right", "off", "away", "just", "and"});
}

// "we are rocking turn forty degrees clockwise", "it is loud in here", "the deck is slippery
// turn to your right", "... 110 degrees to the right we're near the cinema entrance": a
// statement said without a mark that says nothing of where (no number, no way) is a remark, as
// it is after a comma. It runs from its subject (a pronoun or a thing, "the" before it or not)
// and its "is|are" to the next verb of motion or the sentence's end, or to a way that follows a
// word of its own ("we are near the entrance forward 3 m"; "the door is near the window on your
// left" says where the door is). Returns its length; 0 when none starts at `i`.
std::size_t statementRemarkAt(const Words& w, std::size_t i) {
  std::size_t be = i + 1;
  if (i < w.size() && w[i] == "the") ++be;
  // A thing said without its article ("patients are waiting") is a subject too; the speaker,
  // the listener and "there is" say where someone or something is.
  const auto thing = [&](std::size_t k) {
    return k < w.size() && !isMotionWord(w[k]) && !isUnitWord(w[k]) && w[k] != Standardizer::kNumberToken &&
           !isOneOf(w[k], {"i", "you", "there", "here", "what", "where", "that", "this", "which", "who", ","}) &&
           w[k] != kBoundary;
  };
  const bool subject = i < w.size() && (w[i] == "the" ? thing(i + 1) : thing(i));
  if (!subject || be >= w.size() || !isOneOf(w[be], {"is", "are"})) return 0;
  // Its own participle first ("we are rocking", read "we are move").
  std::size_t j = be + 1 < w.size() && isMotionVerb(w[be + 1]) && w[be + 1] != "turn" ? be + 2 : be + 1;
  // A comma does not end it: "Grandma's at the table, 2 m to your right" says where after one.
  for (; j < w.size() && w[j] != kBoundary && !isMotionVerb(w[j]); ++j) {
    if (w[j] == Standardizer::kNumberToken || isUnitWord(w[j]) || isOneOf(w[j], {"little", "bit", "few", "couple"}))
      return 0;
    if (isDirection(w[j])) {
      // A way right after "is", after glue or after a word of standing says where; one after a
      // noun phrase of the statement's own ("near the entrance forward") starts the motion.
      const bool own_phrase =
          std::any_of(w.begin() + static_cast<std::ptrdiff_t>(be + 1), w.begin() + static_cast<std::ptrdiff_t>(j),
                      [](const std::string& x) { return x == "the" || x == "a"; });
      if (j == be + 1 || glue(w[j - 1]) || !own_phrase) return 0;
      break;
    }
  }
  return j - i;
}

// The words from `i` to the next comma or sentence end.
Words clauseAt(const Words& w, std::size_t i) {
  Words clause;
  for (; i < w.size() && w[i] != "," && w[i] != kBoundary; ++i) clause.push_back(w[i]);
  return clause;
}

void dropRemarks(std::vector<Part>& parts) {
  if (std::none_of(parts.begin(), parts.end(), [](const Part& p) { return saysWhere(p.words); })) return;
  for (std::size_t i = parts.size(); i-- > 0;) {
    const bool apart = i > 0 ? parts[i].apart : parts.size() > 1 && parts[1].apart;
    // A keeping is an order of its own, said apart or run on ("75 degrees lol keep it quiet").
    if ((apart || keepsAThing(parts[i].words)) && remarks(parts[i].words))
      parts.erase(parts.begin() + static_cast<std::ptrdiff_t>(i));
  }
}

// "nudge a bit" (read "slightly a bit"), "then just a little further": a part that is only a
// small amount ("a bit", "a little"), with no verb or direction, is COMMANDS.md's small move,
// said as trained ("move a little", forward by direction_phrases.h). After a turn without
// "further" it is more of that turn and is left alone ("turn left, a bit more"); after a part
// that already said a small amount, without "more" or "further", it restates that amount and is
// dropped ("go forward a tiny bit more? Just a little." went twice as far). A bare "slightly"
// (a lone "nudge") says no amount of anything and is left alone.
void moveOfASmallAmount(std::vector<Part>& parts) {
  const auto has = [](const Words& s, std::initializer_list<const char*> words) {
    return std::any_of(s.begin(), s.end(), [&](const std::string& w) { return isOneOf(w, words); });
  };
  for (std::size_t i = 0; i < parts.size(); ++i) {
    Words& s = parts[i].words;
    const bool only_amount = std::all_of(s.begin(), s.end(), [](const std::string& w) {
      return isOneOf(w, {"a", "little", "bit", "slightly", "further", "more"});
    });
    if (!only_amount || !has(s, {"little", "bit"})) continue;
    const Words* before = i > 0 ? &parts[i - 1].words : nullptr;
    const bool adds = has(s, {"further", "more"});
    if (before != nullptr && !before->empty() && before->front() == "turn" && !has(s, {"further"})) continue;
    if (before != nullptr && has(*before, {"little", "bit", "slightly"}) && !adds) {
      parts.erase(parts.begin() + static_cast<std::ptrdiff_t>(i--));
      continue;
    }
    s.erase(std::remove_if(s.begin(), s.end(), [](const std::string& w) { return w != "further"; }), s.end());
    s.insert(s.begin(), {"move", "a", "little"});
  }
}

// "go to it", "come here", "go over there", "come to where I am": a clause that only points back
// at a place the command names elsewhere ("there's a chair 3 m behind you, go to it") asks for no
// motion of its own. It has no direction, no number and no unit, a word that points (it, there,
// here, where, ...) and a verb of going, and no other verb.
bool pointsBack(const Words& segment) {
  bool points = false, goes = false;
  for (const auto& w : segment) {
    if (w == Standardizer::kNumberToken || isDirection(w) || isUnitWord(w)) return false;
    if (isMotionVerb(w) && !isOneOf(w, {"move", "come", "return"})) return false;
    points = points || isOneOf(w, {"it", "there", "here", "where", "that", "them", "me", "us"});
    goes = goes || isMotionVerb(w);
  }
  return points && goes;  // "hey there" is talk, not a clause of going
}

// "when you've gone 2 m forward turn right": a clause of time said without a comma ends at the
// next verb of motion once it has its own verb and a direction or number, or once it points at
// the place ("when you get there turn left": the turn was read inside the clause).
bool endsTemporalClause(const Words& segment, const std::string& next) {
  const std::size_t lead = temporalLead(segment, 0);
  if (lead == 0 || !isMotionVerb(next)) return false;
  const Words clause(segment.begin() + static_cast<std::ptrdiff_t>(lead), segment.end());
  if (pointsBack(clause) || clause == Words{"there"} || clause == Words{"here"}) return true;  // "once you're there"
  bool verb = false, said = false;
  for (std::size_t j = lead; j < segment.size(); ++j) {
    verb = verb || isMotionVerb(segment[j]);
    said = said || (verb && (isDirection(segment[j]) || segment[j] == Standardizer::kNumberToken));
  }
  return said;
}

// The command cut into parts at its markers (splitSegments), each with how it began.
std::vector<Part> cutParts(const Words& w) {
  std::vector<Part> parts(1);
  for (std::size_t i = 0; i < w.size();) {
    std::size_t skip = 0;
    for (const auto& m : sequenceMarkers()) {
      if (matchesAt(w, i, m)) {
        skip = m.size();
        break;
      }
    }
    // "turn to right side, and you move forward 5 meter": the listener named before the verb.
    const bool you_verb = i + 2 < w.size() && w[i + 1] == "you" && isMotionVerb(w[i + 2]);
    const bool before_verb = i + 1 < w.size() && (isMotionVerb(w[i + 1]) || startsTurnNoun(w, i + 1) || you_verb);
    // ", you're in the way", ", we are lost": after a comma, another subject starts a clause of
    // its own (dropped as talk when it says nothing of motion).
    const bool before_subject = i + 1 < w.size() && (isOneOf(w[i + 1], {"you", "we", "she", "he", "they"}) ||
                                                     matchesAt(w, i + 1, {"there", "is"}));
    if (skip == 0 && w[i] == "," && before_subject && !parts.back().words.empty()) skip = 1;
    // A statement with no mark that says nothing of where is dropped where it stands; what
    // follows it starts apart (a stray verb after it urges).
    if (const std::size_t n = statementRemarkAt(w, i); n > 0 && saysWhere(w)) {
      // "head to it now it is loud" (the two "it"s said as one): the pointing keeps its "it".
      if (i > 0 && w[i - 1] == "to" && w[i] == "it") parts.back().words.push_back(w[i]);
      if (!parts.back().words.empty()) parts.emplace_back();
      parts.back().apart = true;
      i += n;
      continue;
    }
    // A remark after a part that says where is said to the end of its clause and dropped there
    // (its "next" or "and" before a word the mapper made a verb starts nothing).
    if (skip == 0 && w[i] == "," && saysWhere(parts.back().words) && remarks(clauseAt(w, i + 1))) {
      i += 1 + clauseAt(w, i + 1).size();
      continue;
    }
    if (skip == 0 && isOneOf(w[i], {"and", ",", "next"}) && before_verb) skip = 1;
    const bool clause = (temporalLead(w, i) > 0 && !parts.back().words.empty()) ||
                        (endsTemporalClause(parts.back().words, w[i]) && !startsTurnNoun(w, i));
    const bool unmarked = (startsUnmarkedVerb(parts.back().words, w, i) && !startsTurnNoun(w, i)) ||
                          startsUnmarkedMotionAfterTurn(parts.back().words, w, i);
    // "dont knock the pots reverse straight back": a caution said to its object ends at the next
    // verb of motion (a recogniser writes no comma).
    const Words& part = parts.back().words;
    const bool after_caution =
        cautions(part) && part.size() >= 4 && isMotionVerb(w[i]) && !isMotionVerb(part.back()) && part.back() != "to";
    if (skip == 0 && (clause || unmarked || after_caution || (startsCaution(w, i) && !part.empty())))
      parts.emplace_back();
    if (skip == 0 && isOneOf(w[i], {",", "and", "next"}) &&
        (startsNewDirection(parts.back().words, w, i + 1) || startsMotionAfterTurn(parts.back().words, w, i + 1)))
      skip = 1;
    if (skip > 0) {
      if (!parts.back().words.empty()) parts.emplace_back();
      parts.back().apart = isOneOf(w[i], {",", kBoundary});
      parts.back().sentence = w[i] == kBoundary;
      i += skip;
      continue;
    }
    if (w[i] != ",") parts.back().words.push_back(w[i]);
    ++i;
  }
  parts.erase(std::remove_if(parts.begin(), parts.end(), [](const Part& p) { return p.words.empty(); }), parts.end());
  return parts;
}

// Splits on sequence markers, on "and" / "," / "next" before a motion verb or a turn said as a
// noun, on "and" / "," before a new direction with its own number, before a clause of time and
// before another subject after a comma; then joins an amount said on its own and drops urging.
std::vector<Words> splitSegments(const Words& w) {
  std::vector<Part> parts = cutParts(w);
  joinMagnitudes(parts);
  dropRestatedWays(parts);
  dropCautions(parts);
  dropRemarks(parts);
  moveOfASmallAmount(parts);
  dropUrging(parts);
  std::vector<Words> cleaned;
  for (auto& part : parts) {
    Words& s = part.words;
    if (!s.empty() && s.front() == "first") s.erase(s.begin());
    if (s.size() > 1 && s.front() == "do" && isMotionVerb(s[1])) s.erase(s.begin());  // "do turn around"
    // "you go front 2 meter", "you turn left": the listener named before the verb.
    if (s.size() > 1 && s.front() == "you" && isMotionVerb(s[1])) s.erase(s.begin());
    // "then nip forward two metres" (WordNet's "nip" is a bit): an amount's noun with no article
    // before a way is a verb of going, as no clause starts with an amount; "angle a bit to the
    // left" opens with the verb of turning its noun names, "angle forward-left 3 yards" with a
    // going (it has a distance).
    if (s.size() > 1 && s.front() == "bit" && isDirection(s[1])) s.front() = "move";
    if (s.size() > 1 && s.front() == "angle")
      s.front() = std::find(s.begin(), s.end(), "m") != s.end() ? "move" : "turn";
    while (!s.empty() && s.front() == "and") s.erase(s.begin());
    while (!s.empty() && s.back() == "and") s.pop_back();
    if (!s.empty()) cleaned.push_back(std::move(s));
  }
  return cleaned;
}

// The slots of each segment, in the segments' order.
std::vector<std::vector<NumericSlot>> slotsBySegment(const std::vector<Words>& segments,
                                                     const std::vector<NumericSlot>& slots) {
  std::vector<std::vector<NumericSlot>> out;
  std::size_t slot = 0;
  for (const auto& s : segments) {
    const auto n = static_cast<std::size_t>(std::count(s.begin(), s.end(), Standardizer::kNumberToken));
    out.emplace_back(slots.begin() + static_cast<std::ptrdiff_t>(slot),
                     slots.begin() + static_cast<std::ptrdiff_t>(slot + n));
    slot += n;
  }
  return out;
}

// A clause of time runs in the order it says, not the order it is said in: "turn left after you
// go forward 2 m" and "before you turn left, go forward 2 m" both go first. Its lead words are
// dropped ("once you turn left, go forward" was read with "once you" in the turn).
void orderTemporalClauses(std::vector<Words>& segments, std::vector<NumericSlot>& slots) {
  auto own = slotsBySegment(segments, slots);
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::size_t lead = temporalLead(segments[i], 0);
    if (lead == 0) continue;
    const bool before = segments[i][0] == "before";
    segments[i].erase(segments[i].begin(), segments[i].begin() + static_cast<std::ptrdiff_t>(lead));
    // "and when you get there, ...", "once you're done", "when you're ready": a clause that says
    // only when says what the order of the parts already says.
    if (pointsBack(segments[i]) || !hasMotionMeaning(segments[i])) {
      segments[i].clear();
      own[i].clear();
      continue;
    }
    // "before you Y, X" and "X after you Y": the clause trades places with its main part.
    const bool first = i == 0;
    if (before && first && segments.size() > 1) {
      std::swap(segments[0], segments[1]);
      std::swap(own[0], own[1]);
      ++i;
    } else if (!before && !first) {
      std::swap(segments[i - 1], segments[i]);
      std::swap(own[i - 1], own[i]);
    }
  }
  slots.clear();
  for (const auto& o : own) slots.insert(slots.end(), o.begin(), o.end());
  segments.erase(std::remove_if(segments.begin(), segments.end(), [](const Words& s) { return s.empty(); }),
                 segments.end());
}

// "turn left twice", "go forward 2 m two times": a part said with how many times it is done is
// that part done so many times, each from where the last ended (COMMANDS.md's sequence): "turn
// left twice" is the half turn. Two to four times, and only of a part that moves.
void repeatCountedParts(std::vector<Words>& segments, std::vector<NumericSlot>& slots) {
  auto own = slotsBySegment(segments, slots);
  std::vector<Words> said;
  std::vector<NumericSlot> said_slots;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    Words s = segments[i];
    std::vector<NumericSlot> o = own[i];
    int times = 1;
    if (s.size() > 1 && s.back() == "twice") {
      times = 2;
      s.pop_back();
    } else if (s.size() > 2 && s.back() == "times" && s[s.size() - 2] == Standardizer::kNumberToken && !o.empty() &&
               o.back().kind == QuantityKind::kCount && o.back().value >= 2 && o.back().value <= 4 &&
               o.back().value == std::floor(o.back().value)) {
      times = static_cast<int>(o.back().value);
      s.resize(s.size() - 2);
      o.pop_back();
    }
    if (times > 1 && !hasMotionMeaning(s)) {
      s = segments[i];
      o = own[i];
      times = 1;
    }
    for (int t = 0; t < times; ++t) {
      said.push_back(s);
      said_slots.insert(said_slots.end(), o.begin(), o.end());
    }
  }
  segments.swap(said);
  slots.swap(said_slots);
}

// "the door is 2 m ahead", "I'm on your left": a part that says where something is (a form of
// "be"), not what to do.
bool statesPlace(const Words& segment) {
  return std::any_of(segment.begin(), segment.end(), [](const std::string& w) {
    return isOneOf(w, {"is", "am", "are"});
  });
}

// "go", "come", "move" and nothing else: beside a part that states a place, the going there.
bool goesThere(const Words& segment, const Words& beside) {
  return segment.size() == 1 && isOneOf(segment[0], {"move", "come"}) && statesPlace(beside);
}

// Such a clause joins the part before it (the one after it, when it comes first: "follow me,
// I'm 2 m to your left"), so that it is read with the place it points at.
void joinPointers(std::vector<Words>& segments) {
  if (segments.size() > 1 && (pointsBack(segments[0]) || goesThere(segments[0], segments[1]))) {
    segments[1].insert(segments[1].begin(), segments[0].begin(), segments[0].end());
    segments.erase(segments.begin());
  }
  for (std::size_t i = 1; i < segments.size();) {
    if (!pointsBack(segments[i]) && !goesThere(segments[i], segments[i - 1])) {
      ++i;
      continue;
    }
    segments[i - 1].insert(segments[i - 1].end(), segments[i].begin(), segments[i].end());
    segments.erase(segments.begin() + static_cast<std::ptrdiff_t>(i));
  }
}

// "face around" (lexicon.cpp: "face the other way") is the state a half turn ends in. Right after
// a part that turns around ("spin around and face the other way") it says that half turn again
// and is dropped; anywhere else it is the half turn, "turn around". Two half turns said as
// actions ("u-turn, then make a u-turn") stay two.
void readFacingAround(std::vector<Words>& segments) {
  const Words face_around = {"face", "around"}, half_turn = {"turn", "around"};
  for (std::size_t i = 0; i < segments.size();) {
    if (segments[i] != face_around) {
      ++i;
      continue;
    }
    const bool restated = i > 0 && segments[i - 1].size() >= 2 && segments[i - 1].back() == "around";
    if (restated) {
      segments.erase(segments.begin() + static_cast<std::ptrdiff_t>(i));
      continue;
    }
    segments[i++] = half_turn;
  }
  // Going around with no place to go around is the half turn too ("wheel around": "move around").
  for (auto& s : segments) {
    if (s == Words{"move", "around"} || s == Words{"come", "around"}) s = half_turn;
  }
}

// A part with no motion meaning beside parts that have one is left-over talk ("be so kind
// and ..."): drop it with its slots. A lone part stays, so that the status can say what it is.
void dropTalk(std::vector<Words>& segments, std::vector<NumericSlot>& slots) {
  if (segments.size() < 2 || std::none_of(segments.begin(), segments.end(), hasMotionMeaning)) return;
  const auto own = slotsBySegment(segments, slots);
  std::vector<Words> kept;
  std::vector<NumericSlot> kept_slots;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (!hasMotionMeaning(segments[i])) continue;
    kept_slots.insert(kept_slots.end(), own[i].begin(), own[i].end());
    kept.push_back(std::move(segments[i]));
  }
  segments.swap(kept);
  slots.swap(kept_slots);
}

// "The hay bales are on your left, turn to face them", "turn so you're facing the desk, it's
// to your right": a turn to face a thing said to be on one side, with no side or angle of its
// own, is the turn to that side (the model turned back, or not at all). The statement said
// beside it goes with it.
void turnToFaceAPlace(std::vector<Words>& segments) {
  const auto number = [](const Words& s) {
    return std::find(s.begin(), s.end(), Standardizer::kNumberToken) != s.end();
  };
  const auto sideOf = [](const Words& s, std::size_t from) -> std::string {
    std::string side;
    for (std::size_t i = from; i < s.size(); ++i) {
      if (!isOneOf(s[i], {"left", "right"})) continue;
      if (!side.empty() && side != s[i]) return "";
      side = s[i];
    }
    return side;
  };
  for (std::size_t i = 0; i < segments.size(); ++i) {
    Words& s = segments[i];
    const auto face = std::find(s.begin(), s.end(), "face");
    if (s.empty() || !isOneOf(s[0], {"turn", "face"}) || face == s.end() || number(s) ||
        !sideOf(Words(s.begin(), face), 0).empty())
      continue;
    // The thing's place said in the same part, after the facing ("... facing the desk, it's to
    // your right"); a side of the facing's own ("turn to face left") is the turn already.
    const auto be = std::find_if(face, s.end(), [](const std::string& w) { return isOneOf(w, {"is", "are", "am"}); });
    if (!sideOf(Words(s.begin(), be), 0).empty()) continue;
    if (const std::string side = sideOf(s, static_cast<std::size_t>(be - s.begin())); be != s.end() && !side.empty()) {
      s = {"turn", side};
      continue;
    }
    for (const std::size_t j : {i - 1, i + 1}) {
      if (j >= segments.size() || !statesPlace(segments[j]) || number(segments[j])) continue;
      const std::string side = sideOf(segments[j], 0);
      if (side.empty()) continue;
      s = {"turn", side};
      segments.erase(segments.begin() + static_cast<std::ptrdiff_t>(j));
      if (j < i) --i;
      break;
    }
  }
}

// One wording per direction (direction_phrases.h), segment by segment; a segment the wording
// says as a sequence ("turn right <num> deg then move forward <num> m", a place behind and to
// a side) becomes its parts.
void canonicalizeSegments(std::vector<Words>& segments, std::vector<NumericSlot>& slots) {
  auto own = slotsBySegment(segments, slots);
  slots.clear();
  std::vector<Words> said;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    detail::canonicalizeDirections(segments[i], own[i]);
    slots.insert(slots.end(), own[i].begin(), own[i].end());
    Words part;
    for (auto& w : segments[i]) {
      if (w != "then") {
        part.push_back(std::move(w));
      } else if (!part.empty()) {
        said.push_back(std::move(part));
        part.clear();
      }
    }
    if (!part.empty()) said.push_back(std::move(part));
  }
  segments.swap(said);
}

}  // namespace

bool hasMotionMeaning(const Words& segment) {
  for (const auto& w : segment) {
    if (w == Standardizer::kNumberToken) continue;  // a bare count is no motion
    if (isMotionWord(w) || isUnitWord(w)) return true;
  }
  return false;
}

std::vector<Words> toSegments(const Words& words, std::vector<NumericSlot>& slots) {
  auto segments = splitSegments(words);
  orderTemporalClauses(segments, slots);
  repeatCountedParts(segments, slots);
  joinPointers(segments);
  readFacingAround(segments);
  turnToFaceAPlace(segments);
  dropTalk(segments, slots);
  dropEndRemarks(segments);  // before the wordings are canonical: "you are so cool" is no place statement
  canonicalizeSegments(segments, slots);
  return segments;
}

}  // namespace s2t::dlm::text::detail
