#include "dlm/text/src/lexicon.h"

#include <unordered_set>

#include "dlm/text/spoken_numbers.h"

namespace s2t::dlm::text::detail {
namespace {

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
  static const Words w = [] {
    Words v = {// implicit goals and function words
               "i", "am", "me", "my", "you", "your", "we", "us", "is", "are", "be", "the", "a", "an", "to", "of", "on",
               "in", "at", "from", "over", "here", "there", "it", "them", "this", "that", "these", "those", "standing",
               "stand", "sit", "sitting", "waiting", "object", "dock", "door", "wall", "position", "place", "spot",
               "side", "way", "where", "near", "next", "beside", "by", "with", "for", "location", "target", "goal",
               "charger", "station", "person", "me", "up", "down", "all", "again", "once", "twice", "times", "full",
               "circle", "angle", "what", "where", "and", "or",
               // vague quantities
               "little", "bit", "slightly", "couple", "few", "several", "tad", "tiny", "small", "some", "more",
               "further", "much", "lot", "quite", "very", "less", "same", "half", "quarter", "about", "around",
               "approximately", "roughly",
               // negation and sequences
               "do", "not", "no", "don't", "then", "after", "afterwards", "afterward", "finally", "first", "followed",
               "which", "make", "take", "before", "when", "have"};
    // number words
    v.insert(v.end(), numberWordList().begin(), numberWordList().end());
    v.push_back("point");
    // filler (known so it is recognised, then removed)
    for (const char* f :
         {"um",    "umm",   "uh",     "uhh",   "er",    "erm",      "hmm",       "ah",    "eh",    "oh",    "please",
          "pls",   "plz",   "kindly", "okay",  "ok",    "alright",  "hey",       "hi",    "hello", "robot", "thanks",
          "thank", "could", "would",  "can",   "will",  "want",     "like",      "need",  "so",    "well",  "just",
          "only",  "now",   "yeah",   "yes",   "sure",  "actually", "basically", "buddy", "let",   "if",    "when",
          "ready", "mind",  "good",   "great", "sorry", "excuse",   "should",    "must",  "shall", "might"}) {
      v.push_back(f);
    }
    return v;
  }();
  return w;
}

}  // namespace

// Built-in vocabulary. Canonical words are what the model sees; variants map onto them here
// rather than through WordNet because WordNet's first sense is wrong for a robot ("reverse"
// is first "change by reversal -> turn").

const std::vector<std::pair<std::string, std::string>>& canonicalTable() {
  static const std::vector<std::pair<std::string, std::string>> table = {
      {"go", "move"},
      {"drive", "move"},
      {"head", "move"},
      {"walk", "move"},
      {"roll", "move"},
      {"ride", "move"},
      {"navigate", "move"},
      {"forwards", "forward"},
      {"backward", "back"},
      {"backwards", "back"},
      {"reverse", "move back"},
      {"anticlockwise", "counterclockwise"},
      {"farther", "further"},
      {"towards", "toward"},
      {"uturn", "turn around"},
      {"degree", "degrees"},
      {"cw", "clockwise"},
      {"ccw", "counterclockwise"},
      // British "round" is "around" ("trun round" is spelt right only after mapping); a swing
      // of a robot is a turn (WordNet: a move in an arc); a backpedal goes back; a rotation is
      // a turn said as a noun ("make rotation of 20 degrees to the left").
      {"round", "around"},
      {"swing", "turn"},
      {"backpedal", "move back"},
      {"rotation", "turn"},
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

// Multi-word rewrites, longest first within each table. Filler maps to nothing.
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
        {{"i", "ask", "you"}, {}},  // "Robot, I ask you: ..." (a request translated word by word)
        // Said to a caller beside the robot: "can you hear me, not you, the robot: ...".
        {{"can", "you", "hear", "me"}, {}},
        {{"not", "you", "the", "robot"}, {}},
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
        {{"if", "you", "please"}, {}},
        {{"if", "you", "can"}, {}},
        {{"if", "you", "could"}, {}},
        {{"if", "you", "would"}, {}},
        {{"if", "you", "do", "not", "mind"}, {}},
        {{"if", "possible"}, {}},
        {{"yourself"}, {}},                // "turn yourself round", "move yourself back"
        {{"take", "yourself"}, {"move"}},  // "take yourself four feet to the left"
        // A reason or a time said beside the command is a sentence of its own ("back up 2 m,
        // because I'm trying to get past", "go right 7 m while I finish this call").
        {{"because"}, {kBoundary}},
        {{"while", "i"}, {kBoundary, "i"}},
        {{"while", "we"}, {kBoundary, "we"}},
        {{"that", "is", "it"}, {}},
        {{"that", "is", "all"}, {}},
        // A request's lead ("give me a quarter turn to the left") and hedges said after the
        // number ("eight metres or so"): the number is the target, as for "about".
        {{"give", "me"}, {}},
        {{"if", "it", "is", "no", "trouble"}, {}},
        {{"if", "it", "is", "not", "too", "much", "trouble"}, {}},
        {{"i", "think"}, {}},
        {{"in", "a", "rush"}, {}},
        {{"in", "a", "hurry"}, {}},
        // "try and back off a smidge": the attempt asked for is the motion.
        {{"try", "and"}, {}},
        // Urging and praise say nothing of the motion ("hurry" is WordNet's going, "work" its
        // "go": "oh, and nice work yesterday" went 0.75 m).
        {{"hurry", "up"}, {}},
        {{"chop", "chop"}, {}},
        {{"nice", "work"}, {}},
        {{"good", "work"}, {}},
        {{"great", "work"}, {}},
        {{"nice", "job"}, {}},
        {{"good", "job"}, {}},
        {{"great", "job"}, {}},
        {{"well", "done"}, {}},
        // A remark that opens a sentence of its own ("before i forget, your battery light is
        // on"; "by the way your wheels squeak"): not the order of a part ("before").
        {{"before", "i", "forget"}, {kBoundary}},
        {{"by", "the", "way"}, {kBoundary}},
        {{"acknowledge", "and", "execute"}, {}},
        {{"i", "do", "apologise"}, {}},
        {{"i", "do", "apologize"}, {}},
        {{"for", "the", "bother"}, {}},
        {{"sorry", "to", "bother", "you"}, {}},
        {{"or", "so"}, {}},
        {{"or", "thereabouts"}, {}},
        {{"or", "something"}, {}},
        {{"or", "something", "like", "that"}, {}},
        {{"give", "or", "take"}, {}},
        // How far or how at once, said as emphasis: "reverse all the way back, seven metres",
        // "forward and left at the same time".
        {{"all", "the", "way"}, {}},
        {{"all", "the", "way", "around"}, {"all", "the", "way", "around"}},  // the trained half turn
        {{"at", "the", "same", "time"}, {}},
        // Assent said as a hum: "Mm-hmm, totally" ("mm" alone after a number is millimetres).
        {{"mm", "hmm"}, {}},
        {{"mm", "hm"}, {}},
        {{"mhm"}, {}},
        {{"uh", "huh"}, {}},
    };
    for (const char* w :
         {"um",       "umm",       "uh",    "uhh",    "er",   "erm",   "hmm",     "ah",   "eh",  "oh",
          "please",   "pls",       "plz",   "kindly", "okay", "ok",    "alright", "hey",  "hi",  "hello",
          "robot",    "thanks",    "so",    "well",   "just", "only",  "now",     "yeah", "yes", "sure",
          "actually", "basically", "buddy", "like",   "good", "great", "sorry",   "aight"}) {
      v.push_back({{w}, {}});
    }
    return v;
  }();
  return r;
}

// Half of a whole turn, whichever noun says the turn, is the half turn of COMMANDS.md ("rotate
// half a turn" read -9 deg, "turn half a circle" 9 deg).
void addHalfTurns(std::vector<Rewrite>& r) {
  for (const char* noun : {"turn", "circle", "rotation", "revolution", "spin"}) {
    for (const char* verb : {"make", "do"}) {
      r.push_back({{verb, "a", "half", noun}, {"turn", "around"}});
      r.push_back({{verb, "half", "a", noun}, {"turn", "around"}});
    }
    r.push_back({{"half", "a", noun}, {"around"}});
    r.push_back({{"a", "half", noun}, {"around"}});
    r.push_back({{"half", noun}, {"turn", "around"}});  // "Half turn, please."
  }
}

// A diagonal said as a noun or an adjective is the adverb ("go 2 m on a diagonal to the right"
// and "go diagonal left 2 m" went right and left).
void addDiagonals(std::vector<Rewrite>& r) {
  for (const char* preposition : {"at", "on", "in", "along"}) {
    for (const char* article : {"a", "the"}) r.push_back({{preposition, article, "diagonal"}, {"diagonally"}});
  }
  r.push_back({{"take", "the", "diagonal"}, {"move", "diagonally"}});
  r.push_back({{"take", "a", "diagonal"}, {"move", "diagonally"}});
  r.push_back({{"diagonal"}, {"diagonally"}});
}

// "slightly" is said of turns in the training texts; of a drive forward or back it is the small
// move those texts say "a little" ("move back slightly" turned 10 deg), after a comma too ("back
// up, um, just slightly").
void addSlightMoves(std::vector<Rewrite>& r) {
  for (const char* way : {"forward", "ahead", "back", "backward", "backwards"}) {
    r.push_back({{way, "slightly"}, {way, "a", "little"}});
    r.push_back({{way, ",", "slightly"}, {way, "a", "little"}});
    r.push_back({{"slightly", way}, {"a", "little", way}});
  }
}

// A step said small is the small move ("take a small step forward" went 1.36 m).
// "go forward another metre": one more of the unit (every part runs from where the last ended).
void addAnotherUnit(std::vector<Rewrite>& r) {
  for (const char* unit : {"meter", "metre", "m", "foot", "yard"}) {
    r.push_back({{"another", unit}, {"a", unit}});
    // "go back a fraction of a meter": less than one, the small move ("a bit of 1 m" went 0.75 m).
    r.push_back({{"a", "fraction", "of", "a", unit}, {"a", "bit"}});
  }
}

void addSmallSteps(std::vector<Rewrite>& r) {
  for (const char* size : {"small", "little", "tiny", "baby", "short"}) {
    r.push_back({{"take", "a", size, "step"}, {"move", "a", "little"}});
    r.push_back({{"a", size, "step"}, {"a", "little"}});
    // "make small move to front", "make a small move back": the small move said as a noun.
    r.push_back({{"make", "a", size, "move"}, {"move", "a", "little"}});
    r.push_back({{"make", size, "move"}, {"move", "a", "little"}});
    r.push_back({{"a", size, "move"}, {"a", "little"}});
  }
  // "make a small turn to the right", "small turn to right": the slight turn said as a noun (it
  // turned the quarter turn).
  for (const char* size : {"small", "tiny", "slight"}) {  // "forward a little turn left" is two parts
    for (const char* verb : {"make", "take", "do"}) r.push_back({{verb, "a", size, "turn"}, {"turn", "a", "little"}});
    r.push_back({{"a", size, "turn"}, {"turn", "a", "little"}});
    r.push_back({{size, "turn"}, {"turn", "a", "little"}});
  }
}

// The way said as a direction a motion goes in: "move 2.4 m in left direction" (a speaker
// translating word by word), "go 4 m in direction 30 degrees to the left" (the angle's way).
void addWaysInADirection(std::vector<Rewrite>& r) {
  for (const auto& [way, said] : std::vector<std::pair<const char*, Words>>{{"left", {"to", "the", "left"}},
                                                                            {"right", {"to", "the", "right"}},
                                                                            {"forward", {"forward"}},
                                                                            {"backward", {"back"}},
                                                                            {"back", {"back"}}}) {
    r.push_back({{"in", "the", way, "direction"}, said});
    r.push_back({{"in", way, "direction"}, said});
    // "60 degrees right of your heading": that many degrees to that side.
    if (said.size() == 3) r.push_back({{way, "of", "your", "heading"}, said});
  }
  r.push_back({{"in", "direction"}, {"at"}});
  r.push_back({{"in", "the", "direction"}, {"at"}});
  r.push_back({{"on", "a", "bearing", "of"}, {"at"}});
  r.push_back({{"on", "a", "bearing"}, {"at"}});
}

const std::vector<Rewrite>& phraseRewrites() {
  static const std::vector<Rewrite> r = [] {
    std::vector<Rewrite> v = {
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
        // A clause of time in one word, so that segments.cpp reads one lead ("as soon as you").
        {{"as", "soon", "as"}, {"once"}},
        {{"back", "up"}, {"move", "back"}},
        // Going said as a way made: "make your way 8.5 metres to the left".
        {{"make", "your", "way"}, {"move"}},
        {{"make", "its", "way"}, {"move"}},
        // An angle said as a participle is the angle of the motion: "go 3 m forward, angled 45
        // deg to your left".
        {{"angled"}, {"at"}},
        {{"back", "it", "up"}, {"move", "back"}},
        {{"back", "straight", "up"}, {"move", "back"}},
        {{"back", "away"}, {"move", "back"}},
        {{"back", "off"}, {"move", "back"}},
        // The last part said as a purpose ("and to finish, go straight"; "finish" is read "stop").
        {{"to", "finish"}, {"finally"}},
        {{"to", "finish", "off"}, {"finally"}},
        {{"lastly"}, {"finally"}},
        // "turn round" is "turn around" (WordNet's "round" is a verb of going: "turn move").
        {{"turn", "round"}, {"turn", "around"}},
        {{"spin", "round"}, {"spin", "around"}},
        {{"swing", "round"}, {"swing", "around"}},
        {{"wheel", "round"}, {"wheel", "around"}},
        {{"come", "round"}, {"come", "around"}},
        {{"about", "turn"}, {"turn", "around"}},
        // A corner named by its sides is that diagonal ("toward the back left corner").
        {{"left", "corner"}, {"left"}},
        {{"right", "corner"}, {"right"}},
        // A place found is a place that is: "you'll find the cooler 9 m to your right", said as a
        // sentence of its own ("... these things are everywhere now anyway you'll find ...").
        {{"you", "will", "find"}, {kBoundary, "there", "is"}},
        // Where the speaker is, said from them: "over here" adds nothing, "from you" is "away".
        {{"i", "am", "over", "here"}, {"i", "am"}},
        {{"from", "you"}, {"away"}},
        // Backing said with a particle or an object between ("back on up", "back her up").
        {{"back", "out"}, {"move", "back"}},
        {{"back", "on", "up"}, {"move", "back"}},
        {{"back", "her", "up"}, {"move", "back"}},
        {{"back", "him", "up"}, {"move", "back"}},
        // A quarter of a whole turn is the turn of COMMANDS.md, 90 degrees.
        {{"make", "a", "quarter", "turn"}, {"turn", "90", "degrees"}},
        {{"do", "a", "quarter", "turn"}, {"turn", "90", "degrees"}},
        {{"a", "quarter", "turn"}, {"90", "degrees"}},
        // So is a right angle ("turn left a right angle", "make a right angle turn to the right").
        {{"a", "right", "angle", "turn"}, {"turn", "90", "degrees"}},
        {{"a", "right", "angle"}, {"90", "degrees"}},
        // "go little bit forward" (an article left out), "proceed a further 5 m" (the number says it).
        {{"little", "bit"}, {"a", "little"}},
        {{"a", "further"}, {}},
        // Up is ahead when moving ("scoot up a bit", "go up and to the left diagonally"), once
        // "back up" has been read above.
        {{"move", "up"}, {"move", "forward"}},
        {{"come", "up"}, {"come", "forward"}},
        // Facing the way one came is a half turn, said as the state it ends in: "face around"
        // until the parts are known (segments.cpp), since after "turn around" it says the same
        // half turn again.
        {{"face", "the", "other", "way"}, {"face", "around"}},
        {{"face", "the", "opposite", "way"}, {"face", "around"}},
        {{"face", "the", "other", "direction"}, {"face", "around"}},
        {{"face", "the", "opposite", "direction"}, {"face", "around"}},
        {{"turn", "to", "face", "around"}, {"face", "around"}},  // read by the pass after mapping
        {{"face", "behind", "you"}, {"face", "around"}},
        {{"face", "backward"}, {"face", "around"}},
        {{"face", "backwards"}, {"face", "around"}},
        // Driving backwards said as a gear; "go in reverse" would read "go in move back".
        {{"in", "reverse"}, {"back"}},
        // How far, said as a noun phrase: the number alone says it.
        {{"at", "a", "distance", "of"}, {}},
        {{"a", "distance", "of"}, {}},
        {{"a", "tad"}, {"a", "bit"}},
        {{"a", "touch"}, {"a", "bit"}},     // WordNet's verb "touch" would make it a move
        {{"a", "hair"}, {"a", "bit"}},      // the hair's breadth, not the hair (a natural object)
        {{"a", "fraction"}, {"a", "bit"}},  // "move a fraction forward" went 0.64 m
        {{"straight", "on"}, {"forward"}},
        {{"at", "your", "back"}, {"behind", "you"}},
        {{"behind", "your", "back"}, {"behind", "you"}},
        // "nudge" says how much, not how (WordNet makes it a push, a move): "nudge left" is a
        // slight turn like "slightly left", "nudge forward" a small move.
        {{"nudge"}, {"slightly"}},
        // The turn said as a thing made or taken: "and make the turn to the right" is a second
        // part (a part starts at a verb of motion).
        {{"make", "the", "turn"}, {"turn"}},
        {{"make", "a", "turn"}, {"turn"}},
        {{"take", "the", "turn"}, {"turn"}},
        {{"take", "a", "turn"}, {"turn"}},
        {{"do", "a", "turn"}, {"turn"}},
        {{"pull", "a", "u", "turn"}, {"turn", "around"}},
        // Coming to fetch the speaker is coming to them: "come find me, I'm 9 m behind you".
        {{"come", "find", "me"}, {"come", "to", "me"}},
        {{"come", "get", "me"}, {"come", "to", "me"}},
        {{"come", "and", "find", "me"}, {"come", "to", "me"}},
        {{"come", "and", "get", "me"}, {"come", "to", "me"}},
        // No turn in place goes diagonally: "cut diagonally forward-right 3 m" (WordNet's "cut" is
        // a sharp turn) is the going.
        {{"turn", "diagonally"}, {"move", "diagonally"}},
        // A recogniser's "ahead" in two words ("roll a head six meters").
        {{"a", "head"}, {"ahead"}},
        // Keeping the heading while going is what a translation does already (COMMANDS.md):
        // "back up 2.25 m without turning" read "turn" as a second part.
        {{"without", "turning", "around"}, {}},
        {{"without", "turning"}, {}},
        {{"without", "changing", "your", "heading"}, {}},
        {{"without", "changing", "your", "direction"}, {}},
        {{"without", "changing", "your", "orientation"}, {}},
        {{"without", "changing", "heading"}, {}},
        {{"without", "changing", "direction"}, {}},
        // The way the robot faces is ahead ("go a few feet in the direction you're facing").
        {{"towards", "the", "front"}, {"forward"}},
        {{"toward", "the", "front"}, {"forward"}},
        {{"in", "the", "direction", "you", "are", "facing"}, {"forward"}},
        // The end of a part said as its own clause: "once you've done that", "when you're done".
        {{"once", "you", "have", "done", "that"}, {"then"}},
        {{"when", "you", "are", "done"}, {"then"}},
        // "proceed 4 meters from there": from where the last part ended, as every part runs.
        {{"from", "there"}, {}},
        {{"from", "here"}, {}},
        {{"backup"}, {"back", "up"}},
        {{"the", "way", "you", "are", "facing"}, {"forward"}},
        // A hold said as keeping still ("stand still", "hold still").
        {{"stand", "still"}, {"stop"}},
        {{"hold", "still"}, {"stop"}},
        {{"keep", "still"}, {"stop"}},
        {{"stay", "still"}, {"stop"}},
        // A dozen of a unit is twelve ("make your way a dozen yards right").
        {{"half", "a", "dozen"}, {"6"}},
        {{"a", "dozen"}, {"12"}},
        {{"without", "rotating"}, {}},
        {{"without", "spinning"}, {}},
        // "barely" says how much as "slightly" does ("turn left but just barely").
        {{"barely"}, {"slightly"}},
        // Where the person is: one wording for the goal phrases.
        {{"my", "position", "is"}, {"i", "am"}},
        {{"you", "will", "find", "me"}, {kBoundary, "i", "am"}},
        {{"you", "can", "find", "me"}, {kBoundary, "i", "am"}},
        {{"meet", "me"}, {"i", "am"}},
        {{"is", "located"}, {"is"}},
        {{"are", "located"}, {"are"}},
        {{"object", "sit"}, {"object", "is"}},
        // Typed as people chat: "scoot forward a lil", "on ur right" (your), "ur in the way"
        // (you are).
        {{"lil"}, {"little"}},
        {{"ur"}, {"you", "are"}},
        {{"on", "ur"}, {"on", "your"}},
        {{"to", "ur"}, {"to", "your"}},
        {{"at", "ur"}, {"at", "your"}},
        {{"of", "ur"}, {"of", "your"}},
        {{"behind", "ur"}, {"behind", "your"}},
        {{"from", "ur"}, {"from", "your"}},
        // Typed short: "fwd 2m", "diag right", "im behind u", "turn l", "rotate cw 90" (a lone "u"
        // stays unknown: the recogniser says it for the "u" of "u-turn" before a misheard word).
        {{"fwd"}, {"forward"}},
        // Zero said the British way ("nought point six metres").
        {{"nought"}, {"zero"}},
        {{"naught"}, {"zero"}},
        // "can u turn left": a chatted "you" before a turn to a side is no u-turn; a
        // recogniser's u-turn ("do a u tern").
        {{"u", "turn", "left"}, {"you", "turn", "left"}},
        {{"u", "turn", "right"}, {"you", "turn", "right"}},
        {{"u", "tern"}, {"turn", "around"}},
        // "in reverse" after its "reverse" was mapped ("ten meters in revrse").
        {{"in", "move", "back"}, {"back"}},
        {{"fwds"}, {"forward"}},
        {{"diag"}, {"diagonally"}},
        {{"cw"}, {"clockwise"}},
        {{"ccw"}, {"counterclockwise"}},
        {{"turn", "l"}, {"turn", "left"}},
        {{"turn", "r"}, {"turn", "right"}},
        {{"rotate", "l"}, {"rotate", "left"}},
        {{"rotate", "r"}, {"rotate", "right"}},
        // "No move, please", "no moving": a motion refused is the hold of COMMANDS.md.
        {{"no", "move"}, {"stop"}},
        {{"no", "moving"}, {"stop"}},
        {{"no", "movement"}, {"stop"}},
        {{"no", "motion"}, {"stop"}},
        {{"object", "stand"}, {"object", "is"}},
        {{"object", "lie"}, {"object", "is"}},
    };
    addHalfTurns(v);
    addDiagonals(v);
    addSmallSteps(v);
    addWaysInADirection(v);
    addAnotherUnit(v);
    addSlightMoves(v);
    return v;
  }();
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

bool isMotionVerb(const std::string& word) {
  return motionVerbs().count(word) > 0;
}

bool isDirection(const std::string& word) {
  return directionWords().count(word) > 0;
}

bool isMotionWord(const std::string& word) {
  return isMotionVerb(word) || isDirection(word);
}

std::optional<VagueCount> vagueCountAt(const Words& w, std::size_t i) {
  if (matchesAt(w, i, {"a", "few"})) return VagueCount{3, 2};
  if (matchesAt(w, i, {"a", "couple", "of"})) return VagueCount{2, 3};
  if (matchesAt(w, i, {"a", "couple"})) return VagueCount{2, 2};
  return std::nullopt;
}

bool isFiller(const std::string& w) {
  for (const auto& r : fillerRewrites()) {
    if (r.from.size() == 1 && r.from[0] == w) return true;
  }
  return w == "could" || w == "would" || w == "can" || w == "will" || w == "want" || w == "need" || w == "thank" ||
         w == "let" || w == "mind" || w == "ready";
}

const Words& builtinVocabulary() {
  static const Words vocabulary = [] {
    Words v;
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
    for (const auto& u : unitSpellings()) add(u.word);
    for (const auto& w : otherKnownWords()) add(w);
    return v;
  }();
  return vocabulary;
}

}  // namespace s2t::dlm::text::detail
