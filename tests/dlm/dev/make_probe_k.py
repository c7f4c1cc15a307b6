#!/usr/bin/env python3
"""make_probe_k.py - generator of probe set "k": 300 natural-language robot motion
commands with their ground-truth final poses (probe_k_commands.tsv).

WHO / FROM WHAT
    Written by a helper session that read exactly one project file,
    shared/COMMANDS.md (the motion conventions), and nothing else of the project:
    no code, no data, no tests, no other probe sets.  Every pose below follows from
    COMMANDS.md plus the judgement calls listed at the end of this docstring.
    Python 3 standard library only.

OUTPUT  (probe_k_commands.tsv, next to this script)
    UTF-8, '\\n' line endings, one header line
        command<TAB>x_m<TAB>y_m<TAB>theta_deg<TAB>parts<TAB>kind
    and exactly 300 rows.  x_m forward, y_m to the robot's left (metres), theta_deg
    counter-clockwise (degrees): the final pose in the robot's start frame (REP-103),
    4 decimals, theta wrapped to (-180, 180], negative zero printed 0.0000.
    parts = number of parts of a sequence (2 or 3), 1 otherwise (corrections too).
    kind is one of: forward backward left right diagonal turn slight_turn
    turn_around small_move side_amount long_move implicit_goal stop sequence2
    sequence3 correction.

HOW IT IS BUILT
    * A fixed list of 300 row specs (kind + sub-type, quotas below) is shuffled with
      random.Random(SEED); each row gets a speaker (12 kinds, 25 rows each), a
      setting (7 settings, round robin, shuffled), a transcript flag (exactly 100
      rows) and a typo flag (exactly 12 typed rows).
    * Each row is first built as a STRUCTURE: a list of parts, each a COMMANDS.md
      directive with its parameters (quantity as unit + value, side, angle,
      implicit-goal offsets), and for corrections the abandoned directive(s) too.
    * The wording is then generated FROM the structure: per-directive templates,
      quantities worded as digits or words (fractions, "a couple of", "a few",
      "half a ..."), framing and filler from the speaker and the setting,
      sequence connectors, correction markers.  Transcript rows are lower-cased,
      stripped of punctuation, numbers always in words, and 32 of them get one
      speech-recogniser mishearing (homophones a human still understands);
      12 typed rows get one typo in a motion word.
    * Only lists/tuples/dicts and one random.Random(SEED) are used (no set
      iteration, no hash-dependent order), so the output is byte-identical whatever
      PYTHONHASHSEED is.

HOW IT IS CHECKED (it raises and writes nothing if any check fails)
    1. Pose computed twice, independently: (a) from the structure, with 3x3
       homogeneous SE(2) matrices composed part by part; (b) by re-parsing each
       part's WORDING (a separate parser with its own unit table, number-word
       grammar, side/direction lexicon, mishearing/typo table) and replaying with
       complex numbers.  They must agree within 1e-9 (x, y in m; theta in deg,
       wrapped).  The directive type the parser reads must equal the structure's.
    2. Duplicates: exact, and after lower-casing and dropping punctuation.
    3. Whitespace: no leading/trailing/double spaces, tabs, CR/LF; allowed
       characters only.
    4. kind must follow from the structure; parts must equal the structure's part
       count and agree with the kind.
    5. Numbers with no unit, units with no number (in every part).
    6. Side/direction words: present where the directive needs one, absent where
       it must have none, no contradicting word (left vs right, ahead vs behind).
    7. Framing/filler must carry no motion, number, unit, direction, stop,
       correction or sequence word; connectors and correction markers must use
       only their own small vocabularies.  Every framing text in the tables is
       checked at start-up, used or not; implicit-goal referents may carry no
       motion, number or homophone word.
    8. Magnitudes: translations 0.1-12 m, long moves 6-12 m, plain moves < 6 m,
       turns 0 < A <= 180 deg, implicit offsets >= 0.1 m and goal within 12 m,
       sequence end point within 12 m.
    9. Transcript rows: lower case letters and single spaces only (no digits, no
       punctuation).
   10. Corrections: the abandoned wording re-parses to the abandoned structure and
       its pose differs from the final one.
   11. Each part's wording occurs verbatim, in order, in the command.
   12. The mix: per-kind quotas, per-parts counts, sub-type quotas, 100
       transcripts, 12 typos, 32 mishearings (in transcripts), every unit used, every speaker and
       setting used; the whole build is run twice in-process and must be identical.

HOW TO RUN
    cd tests/dlm/dev && python3 make_probe_k.py
    (writes probe_k_commands.tsv beside this file; run twice and compare sha256.)

SETTINGS (none used by earlier sets): data-centre server hall, laundromat,
    veterinary clinic, craft brewery, courthouse, seaside boardwalk, ski lodge.
SPEAKERS: chatty polite grandmother; terse teenage gamer (lower case); tired
    night-shift technician; German-speaking learner; Indian-English speaker;
    Scottish speaker; Australian; excited young child; anxious first-timer;
    rambling storyteller (before and after); Southern-US speaker; sceptical
    engineer.  People who change their mind appear in the correction rows.

QUOTAS (kind: rows)
    sequence2 40, sequence3 20, implicit_goal 35 (10 on one axis: 3 ahead, 3
    behind, 2 left, 2 right; 15 ahead+side; 10 behind+side), long_move 30 (14
    forward, 6 backward, 5 left, 5 right), turn 28 (25 with an angle, 3 plain),
    diagonal 15 (5 with the angle said), small_move 15, slight_turn 15,
    side_amount 15, correction 15, stop 6, forward 18 (2 without distance, 2
    without direction), backward 14, left 14, right 14 (2 each without distance),
    turn_around 6 (2 said as 180 degrees).

CONVENTIONS APPLIED (COMMANDS.md) AND JUDGEMENT CALLS (where it is silent)
    * forward D (D,0,0); backward D (-D,0,0), heading kept; left D (0,D,+90);
      right D (0,-D,-90); turn (0,0,+-90); turn A (0,0,+-A), clockwise = right =
      negative; turn around (0,0,180); slight turn and small amount to the side
      (0,0,+-15); small move 0.5 m; no distance 1 m; no direction = forward;
      "a couple of" = 2, "a few" = 3, "a metre" = 1, "half a metre" = 0.5;
      feet 0.3048 m, inches 0.0254 m, yards 0.9144 m, centimetres 0.01 m.
    * JUDGEMENT: a left/right move WITH a distance is left/right D (turn to face
      that side and go) whatever the verb ("shift 2 m to the left" too); only
      distance-less small amounts to a side become the 15-degree slight turn.
    * JUDGEMENT: vague counts apply to the unit said: "a couple of feet" = 2 ft,
      "a few yards" = 3 yd, "a foot" = 1 ft.
    * JUDGEMENT: diagonal default is 45 deg from straight ahead toward the named
      side; an angle said with a diagonal ("2 m at 30 degrees to your left") is
      measured from straight ahead toward that side; the heading ends along the
      motion: (D cos a, D sin a, a).  Only forward diagonals are generated (the
      meaning of a backward diagonal is not fixed by COMMANDS.md).
    * JUDGEMENT: implicit goal with two offsets (ahead/behind AND left/right): go
      to the point (x, y) = (ahead - behind, left - right) and face the direction
      of travel, theta = atan2(y, x); this reproduces COMMANDS.md's one-axis
      examples (left 3 m -> (0,3,+90), behind 3 m -> (-3,0,180)) and gives e.g.
      behind-and-left a heading between +90 and +180.
    * JUDGEMENT: an unqualified "turn left/right" (also "face left", "make a left
      turn") is 90 deg; "rotate clockwise" without an angle is not used.
    * JUDGEMENT: "turn 180 degrees" with no side is a turn around (kind
      turn_around); turns of kind turn use 10-170 deg.
    * JUDGEMENT: slight_turn vs side_amount (same pose, +-15 deg) is decided by the
      verb: turn-family verbs or no verb ("a bit to the left", as COMMANDS.md lists
      it under slight turn) -> slight_turn; move/shift/scoot/slide/nudge/step...
      -> side_amount.  Small moves are only forward/backward.
    * JUDGEMENT: inside a sequence, a part with a distance but no direction ("turn
      left, then go 2 m") is forward along the heading the previous part ended
      in; "go forward" without a distance inside a sequence is 1 m.
    * JUDGEMENT: corrections: only the final intention counts; the abandoned
      directive(s) contribute nothing; the final intention is always restated in
      full (direction and unit) and is one directive, so parts = 1; a correction
      to "stop" gives (0,0,0).
    * JUDGEMENT: kind of a multi-part command is sequence2/sequence3 whatever its
      parts are; a one-part translation of 6 m or more is long_move, below 6 m it
      is forward/backward/left/right.
    * JUDGEMENT: mishearings/typos mean the intended word (COMMANDS.md: closest
      word); the homophones "for", "too", "ate" directly before a unit are the
      numbers four, two, eight; "you turn" is "u-turn"; hesitations inside a part
      ("um") carry no motion; transcripts drop apostrophes ("im", "dont").
    * theta exactly -180 is printed as 180.0000; negative zero as 0.0000.
"""

import cmath
import math
import os
import random
import re
import sys

SEED = 4127
OUT_NAME = "probe_k_commands.tsv"
HEADER = "command\tx_m\ty_m\ttheta_deg\tparts\tkind"
N_ROWS = 300
TOL = 1e-9
N_MISHEAR = 32


class ProbeError(Exception):
    pass


def fail(msg):
    raise ProbeError(msg)


# ===========================================================================
# Generator side: units, quantities, number words
# ===========================================================================

GEN_FACTOR = {"m": 1.0, "cm": 0.01, "ft": 0.3048, "in": 0.0254, "yd": 0.9144}
GEN_UNAMES = {
    "m": (["metre", "meter"], ["metres", "meters"]),
    "cm": (["centimetre", "centimeter"], ["centimetres", "centimeters"]),
    "ft": (["foot"], ["feet"]),
    "in": (["inch"], ["inches"]),
    "yd": (["yard"], ["yards"]),
    "deg": (["degree"], ["degrees"]),
}
GEN_ABBR = {"m": ["m"], "cm": ["cm"], "ft": ["ft"], "in": [], "yd": ["yd"],
            "deg": ["deg", "°"]}
GEN_CAND = {
    "m": [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.75, 0.8, 1, 1.2, 1.5, 2, 2.5, 3, 3.5, 4,
          4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12],
    "cm": [10, 15, 20, 25, 30, 35, 40, 45, 50, 60, 70, 75, 80, 90, 120, 150, 180,
           200, 250, 300],
    "ft": [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 12, 14, 15, 16, 18, 20, 22, 24, 25, 26,
           28, 30, 32, 34, 35, 36, 38],
    "in": [5, 6, 8, 9, 10, 12, 15, 18, 20, 24, 30, 36, 40, 48],
    "yd": [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13],
}
GEN_VAGUE = [("m", "a", 1), ("m", "couple", 2), ("m", "few", 3),
             ("ft", "a", 1), ("ft", "couple", 2), ("ft", "few", 3),
             ("yd", "a", 1), ("yd", "couple", 2), ("yd", "few", 3)]
W_NORMAL = [("m", 50), ("cm", 12), ("ft", 18), ("in", 7), ("yd", 9)]
W_LONG = [("m", 60), ("ft", 22), ("yd", 18)]
TURN_ANGLES = [10, 15, 20, 25, 30, 35, 40, 45, 50, 60, 70, 75, 80, 90, 100, 110,
               120, 130, 135, 145, 150, 160, 170]
DIAG_ANGLES = [20, 30, 35, 40, 45, 60, 70]

G_ONES = ["zero", "one", "two", "three", "four", "five", "six", "seven", "eight",
          "nine", "ten", "eleven", "twelve", "thirteen", "fourteen", "fifteen",
          "sixteen", "seventeen", "eighteen", "nineteen"]
G_TENS = ["", "", "twenty", "thirty", "forty", "fifty", "sixty", "seventy",
          "eighty", "ninety"]


def wchoice(rng, pairs):
    total = 0.0
    for _, w in pairs:
        total += w
    r = rng.random() * total
    acc = 0.0
    for item, w in pairs:
        acc += w
        if r < acc:
            return item
    return pairs[-1][0]


def q_m(q):
    """metres of a generator quantity (structure side)"""
    return q["val"] * GEN_FACTOR[q["unit"]]


def pick_q(rng, lo, hi, weights, p_vague=0.12):
    if p_vague and rng.random() < p_vague:
        c = [v for v in GEN_VAGUE
             if lo <= v[2] * GEN_FACTOR[v[0]] <= hi]
        if c:
            u, vg, val = rng.choice(c)
            return {"unit": u, "val": val, "vague": vg}
    for _ in range(100):
        u = wchoice(rng, weights)
        vals = [v for v in GEN_CAND[u] if lo - 1e-12 <= v * GEN_FACTOR[u] <= hi + 1e-12]
        if vals:
            return {"unit": u, "val": rng.choice(vals), "vague": None}
    fail("no quantity in range %r-%r" % (lo, hi))


def deg_q(a):
    return {"unit": "deg", "val": a, "vague": None}


def g_int_words(rng, n, hy):
    if n < 20:
        return G_ONES[n]
    if n < 100:
        t, u = divmod(n, 10)
        if u == 0:
            return G_TENS[t]
        return G_TENS[t] + ("-" if hy else " ") + G_ONES[u]
    h, r = divmod(n, 100)
    head = rng.choice(["a hundred", "one hundred"]) if h == 1 else G_ONES[h] + " hundred"
    if r == 0:
        return head
    return head + rng.choice([" and ", " "]) + g_int_words(rng, r, hy)


def fmt_dig(v):
    return ("%.4f" % v).rstrip("0").rstrip(".")


def qty_text(rng, q, style, hy):
    u, v, vg = q["unit"], q["val"], q["vague"]
    sings, plurs = GEN_UNAMES[u]
    k = rng.randrange(len(sings))
    sing, plur = sings[k], plurs[k]
    if vg == "a":
        return "a " + sing
    if vg == "couple":
        return "a couple of " + plur
    if vg == "few":
        return "a few " + plur
    ip = int(v)
    frac = round(v - ip, 4)
    if style == "digits":
        if frac == 0.5 and ip >= 1 and rng.random() < 0.25:
            return "%d and a half %s" % (ip, plur)
        num = fmt_dig(v)
        abbr = GEN_ABBR[u]
        if abbr and rng.random() < 0.45:
            a = rng.choice(abbr)
            if a == "°":
                return num + "°"
            if u in ("m", "cm") and rng.random() < 0.4:
                return num + a
            return num + " " + a
        return num + " " + (sing if v == 1 else plur)
    # words
    if frac == 0:
        return g_int_words(rng, ip, hy) + " " + (sing if ip == 1 else plur)
    w = g_int_words(rng, ip, hy)
    if frac == 0.5:
        if ip == 0:
            return rng.choice(["half a " + sing, "zero point five " + plur,
                               "point five " + plur])
        if ip == 1:
            return rng.choice(["one and a half " + plur, "a " + sing + " and a half",
                               "one point five " + plur])
        return rng.choice([w + " and a half " + plur, w + " point five " + plur])
    if frac == 0.25:
        if ip == 0:
            return rng.choice(["a quarter of a " + sing, "zero point two five " + plur])
        return rng.choice([w + " and a quarter " + plur, w + " point two five " + plur])
    if frac == 0.75:
        if ip == 0:
            return rng.choice(["three quarters of a " + sing,
                               "zero point seven five " + plur,
                               "point seven five " + plur])
        return w + " point seven five " + plur
    digs = fmt_dig(v).split(".")[1]
    dw = " ".join(G_ONES[int(c)] for c in digs)
    if ip == 0:
        return rng.choice(["zero point ", "point ", "nought point "]) + dw + " " + plur
    return w + " point " + dw + " " + plur


# ===========================================================================
# Generator side: settings and speakers
# ===========================================================================

# refs: (phrase, object pronoun, plural?, person?)
SETTINGS = [
    {"id": "data-centre server hall",
     "lines": ["It's so loud with all these servers.", "Mind the cables on the floor.",
               "The night crew is short-staffed."],
     "refs": [("the cooling unit", "it", False, False),
              ("the blue server rack", "it", False, False),
              ("the fire suppression panel", "it", False, False),
              ("the cable trolley", "it", False, False),
              ("the badge reader", "it", False, False),
              ("the loading bay door", "it", False, False),
              ("my colleague Priya", "her", False, True),
              ("the night technician", "him", False, True)]},
    {"id": "laundromat",
     "lines": ["All the dryers are busy today.", "Watch out for the laundry baskets.",
               "It smells of fabric softener."],
     "refs": [("the big dryer", "it", False, False),
              ("the folding table", "it", False, False),
              ("the coin machine", "it", False, False),
              ("the laundry basket", "it", False, False),
              ("the soap dispenser", "it", False, False),
              ("the exit", "it", False, False),
              ("my mum", "her", False, True),
              ("the attendant", "him", False, True)]},
    {"id": "veterinary clinic",
     "lines": ["The cats are nervous, so gently please.",
               "The reception is full of dogs today.",
               "Try to be quiet for the puppies."],
     "refs": [("the weighing scale", "it", False, False),
              ("the cat carrier", "it", False, False),
              ("the reception desk", "it", False, False),
              ("the treatment table", "it", False, False),
              ("the water bowl", "it", False, False),
              ("the consulting room door", "it", False, False),
              ("the vet nurse", "her", False, True),
              ("Doctor Okafor", "him", False, True),
              ("my spaniel", "her", False, True)]},
    {"id": "craft brewery",
     "lines": ["Mind the hoses.", "Brewing day is always chaos.",
               "The floor is wet, careful."],
     "refs": [("the fermentation tank", "it", False, False),
              ("the stack of kegs", "it", False, False),
              ("the grain sacks", "them", True, False),
              ("the tasting bar", "it", False, False),
              ("the hose reel", "it", False, False),
              ("the loading door", "it", False, False),
              ("Sam the brewer", "him", False, True)]},
    {"id": "courthouse",
     "lines": ["Court is adjourned for lunch.",
               "Quietly please, the judge is in chambers.",
               "The usher said you'd be useful."],
     "refs": [("the clerk's desk", "it", False, False),
              ("the evidence table", "it", False, False),
              ("the jury box", "it", False, False),
              ("the water jug", "it", False, False),
              ("the public gallery door", "it", False, False),
              ("the usher", "her", False, True),
              ("the court clerk", "him", False, True)]},
    {"id": "seaside boardwalk",
     "lines": ["Careful of the sand.", "The seagulls are everywhere today.",
               "Lovely day for it, isn't it?"],
     "refs": [("the ice cream kiosk", "it", False, False),
              ("the lifeguard tower", "it", False, False),
              ("the bench", "it", False, False),
              ("the bin", "it", False, False),
              ("the surfboard rack", "it", False, False),
              ("the pier entrance", "it", False, False),
              ("my daughter", "her", False, True),
              ("the lifeguard", "him", False, True)]},
    {"id": "ski lodge",
     "lines": ["Mind the wet boots.", "Everyone is warming their hands by the fire.",
               "It's snowing hard today."],
     "refs": [("the fireplace", "it", False, False),
              ("the boot rack", "it", False, False),
              ("the ski lockers", "them", True, False),
              ("the hot chocolate hatch", "it", False, False),
              ("the coat hooks", "them", True, False),
              ("the boot room door", "it", False, False),
              ("the instructor", "her", False, True),
              ("my husband", "him", False, True)]},
]

# pre: (text, embeds-a-verb?, end punctuation when embedding)
SPEAKERS = [
    {"id": "grandmother", "case": "sentence", "nn": False, "hes": False,
     "pre": [("Oh hello dear, my grandson says you understand plain English.", False, ""),
             ("Oh dear, I'm hopeless with gadgets, so bear with me, love.", False, ""),
             ("Good morning, clever machine. Would you please", True, "?"),
             ("Excuse me, robot, could you please", True, "?"),
             ("Well, let's give this a try, shall we?", False, "")],
     "post": ["Thank you, dear.", "Lovely, thank you ever so much.",
              "My grandson will be so impressed.", "Aren't you clever."],
     "fillers": ["now,"], "end": ".", "p_pre": 0.8, "p_post": 0.6, "p_set": 0.3,
     "digits": 0.3},
    {"id": "teen gamer", "case": "lower", "nn": False, "hes": False,
     "pre": [("yo robot", False, ""), ("ok bot", False, ""), ("bruh", False, ""),
             ("aight bot", False, "")],
     "post": ["lol", "ty", "pls", "ez", "thx"],
     "fillers": ["like"], "end": "", "p_pre": 0.5, "p_post": 0.35, "p_set": 0.0,
     "digits": 0.75},
    {"id": "night-shift technician", "case": "sentence", "nn": False, "hes": False,
     "pre": [("Okay.", False, ""), ("Listen.", False, ""), ("Quickly now.", False, ""),
             ("Robot.", False, "")],
     "post": ["Thanks.", "Cheers.", "Done.", "Cheers, I need coffee."],
     "fillers": [], "end": ".", "p_pre": 0.4, "p_post": 0.3, "p_set": 0.1,
     "digits": 0.8},
    {"id": "German-speaking learner", "case": "sentence", "nn": True, "hes": False,
     "pre": [("Hello. Please, I would like that you", True, "."),
             ("Excuse me, robot, you must please", True, "."),
             ("So, robot, now please", True, "."),
             ("Good day. Please", True, "."),
             ("Hello robot.", False, ""), ("Guten Tag, robot.", False, "")],
     "post": ["Thank you very much.", "Is it correct like this?", "Danke.",
              "I hope you understand my English."],
     "fillers": ["so,"], "end": ".", "p_pre": 0.7, "p_post": 0.5, "p_set": 0.2,
     "digits": 0.5},
    {"id": "Indian-English speaker", "case": "sentence", "nn": True, "hes": False,
     "pre": [("Hello robot, kindly", True, "."), ("Listen, boss,", False, ""),
             ("Good morning, please", True, "."), ("Hello ji, simply", True, "."),
             ("Hello robot.", False, "")],
     "post": ["Okay? Thank you.", "That's all, na.", "Thank you, ji.", "Very good."],
     "fillers": ["okay,"], "end": ".", "p_pre": 0.7, "p_post": 0.5, "p_set": 0.2,
     "digits": 0.5},
    {"id": "Scottish speaker", "case": "sentence", "nn": False, "hes": False,
     "pre": [("Aye, okay, robot,", False, ""), ("Och, let's see now.", False, ""),
             ("Okay pal,", False, ""), ("Cheers for this, pal.", False, ""),
             ("Could ye", True, "?")],
     "post": ["Cheers pal.", "Magic.", "Ta.", "Brilliant."],
     "fillers": ["och,"], "end": ".", "p_pre": 0.6, "p_post": 0.4, "p_set": 0.25,
     "digits": 0.4},
    {"id": "Australian", "case": "sentence", "nn": False, "hes": False,
     "pre": [("G'day mate,", False, ""), ("Okay mate,", False, ""),
             ("Oi, robot,", False, ""), ("Hey mate, can you", True, "?")],
     "post": ["Cheers mate.", "Good on ya.", "Legend.", "Sweet as."],
     "fillers": ["yeah,"], "end": ".", "p_pre": 0.6, "p_post": 0.4, "p_set": 0.25,
     "digits": 0.5},
    {"id": "young child", "case": "sentence", "nn": False, "hes": False,
     "pre": [("Robot robot!", False, ""), ("Hi robot! Can you", True, "?"),
             ("Mummy says I can have a try!", False, ""),
             ("Hello Mister Robot!", False, "")],
     "post": ["Yay!", "You're so cool!", "Hehe.", "Do it do it!"],
     "fillers": ["ooh,"], "end": "!", "p_pre": 0.7, "p_post": 0.5, "p_set": 0.1,
     "digits": 0.2},
    {"id": "anxious first-timer", "case": "sentence", "nn": False, "hes": True,
     "pre": [("Um, hi, I hope this is working.", False, ""),
             ("Okay, um, I hope I'm doing this properly.", False, ""),
             ("Hello? Can you hear me? Okay.", False, ""),
             ("Um, robot, if that's okay, could you", True, "?")],
     "post": ["Is that okay?", "I hope that made sense.", "Um, thanks, I think.",
              "Did that work?"],
     "fillers": ["um,", "uh,"], "end": ".", "p_pre": 0.75, "p_post": 0.55,
     "p_set": 0.25, "digits": 0.4},
    {"id": "rambling storyteller", "case": "sentence", "nn": False, "hes": True,
     "pre": [("So my brother-in-law was telling me all about these robots, and I said "
              "I'd believe it when I see it. Anyway,", False, ""),
             ("Okay so I was just saying to Margaret that these things are everywhere "
              "now. Anyway,", False, ""),
             ("You know, when I was young we had nothing like this, we had a dog and a "
              "bicycle. Well,", False, ""),
             ("I read about you in the newspaper, you know, the local paper, lovely "
              "article. So,", False, "")],
     "post": ["And honestly, you listen better than my husband.",
              "Isn't technology something?", "Anyway, I'll leave you to it.",
              "My sister won't believe this."],
     "fillers": ["well,", "so,"], "end": ".", "p_pre": 0.95, "p_post": 0.7,
     "p_set": 0.6, "digits": 0.3},
    {"id": "Southern-US speaker", "case": "sentence", "nn": False, "hes": False,
     "pre": [("Well bless your heart, young fella,", False, ""),
             ("Y'all ready? Okay, sugar,", False, ""), ("Hey darlin',", False, ""),
             ("Well I'll be, a talking robot. Okay,", False, ""),
             ("Sugar, would you", True, "?")],
     "post": ["Thank you kindly.", "Ain't that something.", "Bless you, hon."],
     "fillers": ["well,"], "end": ".", "p_pre": 0.7, "p_post": 0.5, "p_set": 0.25,
     "digits": 0.45},
    {"id": "sceptical engineer", "case": "sentence", "nn": False, "hes": False,
     "pre": [("Okay, sanity check.", False, ""), ("Let's test the parser.", False, ""),
             ("Test command:", False, ""),
             ("Let's see if this thing is any good.", False, "")],
     "post": ["We'll see.", "If that works I'll be impressed.", "Logging this.",
              "Let's see what it does."],
     "fillers": ["okay,"], "end": ".", "p_pre": 0.55, "p_post": 0.45, "p_set": 0.2,
     "digits": 0.8},
]

# ===========================================================================
# Generator side: wording templates
# ===========================================================================

T_FWD = ["go forward {q}", "move forward {q}", "drive forward {q}", "roll forward {q}",
         "go {q} forward", "move {q} ahead", "head straight ahead for {q}",
         "go straight for {q}", "go straight ahead {q}", "forward {q}", "{q} forward",
         "advance {q}", "drive {q} straight ahead", "come forward {q}",
         "carry on forward for {q}", "move ahead {q}", "go ahead about {q}",
         "roll {q} forwards", "keep going straight for {q}"]
T_FWD_NN = ["go to front {q}", "you go forward {q}", "go in front {q}",
            "make forward {q}", "go straight {q} only"]
T_FWD_ND = ["go forward", "move forward", "drive ahead", "go straight ahead",
            "roll forward", "come forward", "move ahead"]
T_NODIR = ["go {q}", "move {q}", "drive {q}", "roll {q}", "travel {q}"]
T_BACK = ["go back {q}", "back up {q}", "reverse {q}", "move backwards {q}",
          "go backward {q}", "back off {q}", "roll back {q}", "reverse by {q}",
          "{q} backwards", "move back {q}", "drive backwards {q}",
          "back up about {q}", "go {q} backwards"]
T_BACK_NN = ["go to back {q}", "make reverse {q}", "you go back {q}"]
T_BACK_ND = ["back up", "go back", "reverse", "move backwards", "roll back"]
T_SIDE = ["go {side} {q}", "move {q} to the {side}", "head {q} to your {side}",
          "go {q} to the {side}", "{q} to the {side}", "move {side} {q}",
          "drive {q} to your {side}", "go over to the {side} {q}",
          "shift {q} to the {side}", "go {q} over to your {side}", "{q} {side}",
          "head {side} for {q}"]
T_SIDE_NN = ["go to {side} side {q}", "to the {side} side go {q}", "you go {side} {q}"]
T_SIDE_ND = ["go {side}", "move to the {side}", "head {side}", "go to your {side}",
             "move over to the {side}"]
T_DIAG = ["go diagonally forward {side} {q}", "move {q} diagonally to the front {side}",
          "head forward-{side} {q}", "go forward-{side} {q}",
          "go {q} diagonally forward and to the {side}",
          "cut across diagonally to your front {side}, about {q}",
          "drive diagonally {side} and forward for {q}",
          "go {q} on the diagonal, forward {side}"]
T_DIAG_ANG = ["go {q} at {a} to your {side}", "move {q} forward-{side} at {a}",
              "head off at {a} to the {side} for {q}",
              "go {q} at an angle of {a} to the {side}",
              "drive {q} on a line {a} to the {side} of straight ahead"]
T_TURN_ANG = ["turn {side} {a}", "turn {a} to the {side}", "turn to your {side} by {a}",
              "spin {a} to the {side}", "pivot {side} {a}", "turn {side} by about {a}",
              "rotate {a} to your {side}", "swivel {a} to the {side}",
              "rotate {side} {a}", "rotate {a} {cw}", "rotate {cw} {a}",
              "turn {cw} {a}", "turn {a} {cw}", "spin {cw} by {a}"]
T_TURN_ANG_NN = ["make turn {a} to {side}", "turn {a} on the {side} side",
                 "please turn to {side} {a}"]
T_TURN_PLAIN = ["turn {side}", "turn to the {side}", "turn to your {side}",
                "face {side}", "rotate {side}", "make a {side} turn",
                "pivot to the {side}", "turn {side} on the spot"]
T_TURN_PLAIN_NN = ["do turn to {side}", "turn on {side} side"]
T_AROUND = ["turn around", "turn round", "do a u-turn", "spin around",
            "turn yourself around", "do an about-face", "flip around", "u-turn",
            "turn all the way around", "spin round to face the other way"]
T_AROUND_SAID = ["turn {a}", "spin a full {a}", "rotate {a}", "turn through {a}"]
T_SLIGHT = ["turn slightly {side}", "turn a bit to the {side}",
            "turn a little to your {side}", "rotate a touch {cw}", "a bit to the {side}",
            "angle slightly to the {side}", "veer a tad {side}", "turn {side} a little",
            "turn just a hair to the {side}", "swivel a bit {side}",
            "turn a smidge {side}", "rotate slightly {cw}",
            "face a little more to the {side}", "just a touch to your {side}"]
T_SLIGHT_NN = ["turn only little to {side}", "small turn to {side} please"]
T_SIDEAMT = ["shift a smidge to the {side}", "move a bit to the {side}",
             "scoot over a touch to your {side}", "slide a little to the {side}",
             "nudge {side} a bit", "step a tad to the {side}",
             "shuffle a little bit {side}", "edge a little to your {side}",
             "move {side} a tiny bit", "budge a bit to the {side}",
             "shift {side} slightly", "scoot a wee bit {side}"]
T_SIDEAMT_NN = ["go little bit to {side} side", "move small to {side}"]
T_SMALL_F = ["move forward a little", "a bit further ahead", "scoot forward a tad",
             "nudge forward a bit", "creep ahead a little bit",
             "go a wee bit further forward", "edge forward slightly",
             "come forward a little", "roll forward a touch",
             "a little further forward", "forward a smidge"]
T_SMALL_B = ["back up a little", "reverse a touch", "back off a smidge",
             "roll back a tiny bit", "move back a bit", "go backwards a little",
             "back up slightly", "ease back a bit"]
T_SMALL_NN = ["go little forward", "go back only little"]
T_STOP = ["stop", "stay", "don't move", "hold your position", "freeze", "stay put",
          "halt", "stay where you are", "hold still", "stop moving", "stand still"]

IX_AHEAD = ["ahead", "in front of you", "ahead of you", "straight ahead"]
IX_BEHIND = ["behind you"]
IY = ["to your {s}", "on your {s}", "to the {s}", "off to your {s}", "over on your {s}"]
IMP1_SELF = ["I'm {q} {d}", "I am standing {q} {d}", "come to me, I'm {q} {d}",
             "I'm {d}, about {q} away", "I am {d}, {q} away", "I'm {d} {q}"]
IMP1_REF = ["{R} {be} {q} {d}", "{R} {be} {d}, {q} away", "you'll find {R} {q} {d}",
            "{R} {be} about {q} {d}, please go to {P}", "head for {R}, {C} {q} {d}"]
IMP1_PERSON = ["{R} {be} waiting {q} {d}", "{R} {be} sitting {q} {d}"]
IMP2_SELF = ["I'm {q1} {d1} and {q2} {d2}", "I'm standing {q1} {d1} and {q2} {d2}",
             "come to me, I'm {q1} {d1} and {q2} {d2}"]
IMP2_REF = ["{R} {be} {q1} {d1} and {q2} {d2}", "{R} {be} about {q1} {d1} and {q2} {d2}",
            "go to {R}, {C} {q1} {d1} and {q2} {d2}",
            "you'll find {R} {q1} {d1} and {q2} {d2}"]

C2 = [", then", " then", " and then", ", and then", ", after that", ". Then",
      " and", ", and", "; then", ", next", ". After that,", " and after that"]
C_MID = [",", ", then", " then", " and", ", and then", ". Then"]
C_LAST = [", and finally", " and then", ", then", ". Finally,", " and finally",
          ", and after that", " then"]
AB_CONN = [" and", " and then", ", then"]
MARKERS = [", no wait,", ", sorry, I mean", ", scratch that,", "... actually no,",
           ", or rather", ". Hmm, no,", ", no no,", ", oops, I meant",
           ". Wait, change of plan:", ", nope,", " - no, sorry,", ", actually,",
           ". No, let me rephrase:", ", hang on, no,", ", correction,"]

VERB_OK = ["go", "move", "turn", "rotate", "spin", "drive", "roll", "head", "back",
           "reverse", "advance", "come", "carry", "shift", "scoot", "slide", "nudge",
           "step", "shuffle", "edge", "budge", "creep", "ease", "pivot", "swivel",
           "veer", "face", "angle", "stop", "stay", "hold", "freeze", "halt", "do",
           "cut", "make", "travel", "flip", "keep", "stand", "just"]

GEN_MISHEAR = [("forward", "for word"), ("forwards", "for words"), ("right", "write"),
               ("right", "rite"), ("turn", "tern"), ("degrees", "decrees"),
               ("feet", "feat"), ("backwards", "back words"),
               ("clockwise", "clock wise"), ("around", "a round"),
               ("slightly", "sightly"), ("u turn", "you turn")]
GEN_NUM_MISHEAR = [("four", "for"), ("two", "too"), ("eight", "ate")]
GEN_UNIT_WORDS = ["metres", "meters", "metre", "meter", "feet", "foot", "yards",
                  "yard", "centimetres", "centimeters", "inches", "degrees"]
GEN_TYPO = [("forward", "forwrd"), ("forward", "foward"), ("right", "rigth"),
            ("left", "lfet"), ("metres", "metrs"), ("meters", "meteres"),
            ("degrees", "degress"), ("backwards", "backwrds"), ("turn", "trun"),
            ("around", "arround"), ("diagonally", "diagnoally"),
            ("slightly", "slighlty"), ("behind", "behnid"), ("ahead", "ahaed"),
            ("straight", "stright"), ("reverse", "reverce"), ("left", "letf"),
            ("right", "rihgt")]


def side_word(s):
    return "left" if s > 0 else "right"


def cw_word(rng, s):
    if s < 0:
        return "clockwise"
    return rng.choice(["anticlockwise", "counterclockwise", "counter-clockwise",
                       "anti-clockwise"])


def pool(rng, base, nn_list, nn):
    if nn and nn_list and rng.random() < 0.4:
        return nn_list
    return base


def word_part(rng, d, ctx):
    t = d["type"]
    st, hy, nn = ctx["num"], ctx["hy"], ctx["nn"]

    def Q(q):
        return qty_text(rng, q, st, hy)

    if t == "forward":
        if d["mode"] == "nodist":
            return rng.choice(T_FWD_ND)
        if d["mode"] == "nodir":
            return rng.choice(T_NODIR).format(q=Q(d["q"]))
        return rng.choice(pool(rng, T_FWD, T_FWD_NN, nn)).format(q=Q(d["q"]))
    if t == "backward":
        if d["mode"] == "nodist":
            return rng.choice(T_BACK_ND)
        return rng.choice(pool(rng, T_BACK, T_BACK_NN, nn)).format(q=Q(d["q"]))
    if t in ("left", "right"):
        s = t
        if d["mode"] == "nodist":
            return rng.choice(T_SIDE_ND).format(side=s)
        return rng.choice(pool(rng, T_SIDE, T_SIDE_NN, nn)).format(q=Q(d["q"]), side=s)
    if t == "diagonal":
        s = side_word(d["side"])
        if d["ang"] is None:
            return rng.choice(T_DIAG).format(q=Q(d["q"]), side=s)
        return rng.choice(T_DIAG_ANG).format(q=Q(d["q"]), side=s, a=Q(d["ang"]))
    if t == "turn":
        s = side_word(d["side"])
        cw = cw_word(rng, d["side"])
        if d["ang"] is None:
            return rng.choice(pool(rng, T_TURN_PLAIN, T_TURN_PLAIN_NN, nn)).format(side=s)
        return rng.choice(pool(rng, T_TURN_ANG, T_TURN_ANG_NN, nn)).format(
            side=s, cw=cw, a=Q(d["ang"]))
    if t == "turn_around":
        if d["said"] is None:
            return rng.choice(T_AROUND)
        return rng.choice(T_AROUND_SAID).format(a=Q(d["said"]))
    if t == "slight_turn":
        s = side_word(d["side"])
        return rng.choice(pool(rng, T_SLIGHT, T_SLIGHT_NN, nn)).format(
            side=s, cw=cw_word(rng, d["side"]))
    if t == "side_amount":
        return rng.choice(pool(rng, T_SIDEAMT, T_SIDEAMT_NN, nn)).format(
            side=side_word(d["side"]))
    if t == "small":
        base = T_SMALL_F if d["sign"] > 0 else T_SMALL_B
        nnl = [T_SMALL_NN[0]] if d["sign"] > 0 else [T_SMALL_NN[1]]
        return rng.choice(pool(rng, base, nnl, nn))
    if t == "stop":
        return rng.choice(T_STOP)
    if t == "implicit":
        return word_implicit(rng, d, Q)
    fail("no wording for %r" % t)


def word_implicit(rng, d, Q):
    comps, ref = d["comps"], d["ref"]

    def dphrase(c):
        if c["axis"] == "x":
            return rng.choice(IX_AHEAD if c["sign"] > 0 else IX_BEHIND)
        return rng.choice(IY).format(s=side_word(c["sign"]))

    if ref is not None:
        phrase, pron, plural, person = ref
        be = "are" if plural else "is"
        C = {"it": "it's", "them": "they're", "her": "she's", "him": "he's"}[pron]
    if len(comps) == 1:
        c = comps[0]
        if ref is None:
            tpl = rng.choice(IMP1_SELF)
            return tpl.format(q=Q(c["q"]), d=dphrase(c))
        tpls = IMP1_REF + (IMP1_PERSON if person else [])
        return rng.choice(tpls).format(q=Q(c["q"]), d=dphrase(c), R=phrase, be=be,
                                       C=C, P=pron)
    c1, c2 = comps if d["order"] == "xy" else [comps[1], comps[0]]
    if ref is None:
        return rng.choice(IMP2_SELF).format(q1=Q(c1["q"]), d1=dphrase(c1),
                                            q2=Q(c2["q"]), d2=dphrase(c2))
    return rng.choice(IMP2_REF).format(q1=Q(c1["q"]), d1=dphrase(c1), q2=Q(c2["q"]),
                                       d2=dphrase(c2), R=phrase, be=be, C=C)


# ===========================================================================
# Structure side: directives, poses (SE(2) matrices), kinds
# ===========================================================================

def mk(t, **kw):
    d = {"type": t}
    for k in kw:
        d[k] = kw[k]
    return d


def trans_dist(d):
    return 1.0 if d["q"] is None else q_m(d["q"])


def rel_pose(d):
    """Final pose (x, y, theta_deg) of one directive, per COMMANDS.md."""
    t = d["type"]
    if t == "forward":
        return (trans_dist(d), 0.0, 0.0)
    if t == "backward":
        return (-trans_dist(d), 0.0, 0.0)
    if t == "left":
        return (0.0, trans_dist(d), 90.0)
    if t == "right":
        return (0.0, -trans_dist(d), -90.0)
    if t == "diagonal":
        a = d["side"] * (45.0 if d["ang"] is None else float(d["ang"]["val"]))
        D = q_m(d["q"])
        return (D * math.cos(math.radians(a)), D * math.sin(math.radians(a)), a)
    if t == "turn":
        return (0.0, 0.0, d["side"] * (90.0 if d["ang"] is None else float(d["ang"]["val"])))
    if t == "turn_around":
        return (0.0, 0.0, 180.0)
    if t in ("slight_turn", "side_amount"):
        return (0.0, 0.0, 15.0 * d["side"])
    if t == "small":
        return (0.5 * d["sign"], 0.0, 0.0)
    if t == "stop":
        return (0.0, 0.0, 0.0)
    if t == "implicit":
        x = y = 0.0
        for c in d["comps"]:
            if c["axis"] == "x":
                x += c["sign"] * q_m(c["q"])
            else:
                y += c["sign"] * q_m(c["q"])
        return (x, y, math.degrees(math.atan2(y, x)))
    fail("unknown directive %r" % t)


def se2(x, y, th):
    r = math.radians(th)
    c, s = math.cos(r), math.sin(r)
    return [[c, -s, x], [s, c, y], [0.0, 0.0, 1.0]]


def matmul(A, B):
    return [[A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j]
             for j in range(3)] for i in range(3)]


def pose_struct(parts):
    M = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    for d in parts:
        M = matmul(M, se2(*rel_pose(d)))
    return (M[0][2], M[1][2], math.degrees(math.atan2(M[1][0], M[0][0])))


KIND_OF_TYPE = {"diagonal": "diagonal", "turn": "turn", "turn_around": "turn_around",
                "slight_turn": "slight_turn", "side_amount": "side_amount",
                "small": "small_move", "implicit": "implicit_goal", "stop": "stop"}


def derive_kind(st):
    if st["abandoned"]:
        return "correction"
    n = len(st["parts"])
    if n == 2:
        return "sequence2"
    if n == 3:
        return "sequence3"
    if n != 1:
        fail("bad part count %d" % n)
    d = st["parts"][0]
    if d["type"] in ("forward", "backward", "left", "right"):
        return "long_move" if trans_dist(d) >= 6.0 else d["type"]
    return KIND_OF_TYPE[d["type"]]


def S(parts, abandoned=None):
    return {"parts": parts, "abandoned": abandoned}


TURNISH = ["turn", "turn_ang", "around", "slight"]
SEQ_POOL = [("fwd", 30), ("turn", 18), ("turn_ang", 12), ("back", 6), ("left", 7),
            ("right", 7), ("around", 4), ("small", 4), ("slight", 4), ("diag", 3),
            ("fwd_nodist", 3)]
TRANSLATING = ["fwd", "back", "left", "right", "small", "diag", "fwd_nodist"]
SAME_AXIS = ["fwd", "fwd_nodist", "small"]   # never two of these in a row


def build_seq(rng, n):
    for _ in range(200):
        ks = [wchoice(rng, SEQ_POOL) for _ in range(n)]
        ok = any(k in TRANSLATING for k in ks)
        for i in range(1, n):
            if ks[i] == ks[i - 1] or (ks[i] in TURNISH and ks[i - 1] in TURNISH):
                ok = False
            if ks[i] in SAME_AXIS and ks[i - 1] in SAME_AXIS:
                ok = False
        if not ok:
            continue
        parts = []
        for i, k in enumerate(ks):
            prev_turn = i > 0 and ks[i - 1] in TURNISH
            s = rng.choice([1, -1])
            if k == "fwd":
                mode = "nodir" if (prev_turn and rng.random() < 0.4) else "dist"
                parts.append(mk("forward", q=pick_q(rng, 0.3, 4.0, W_NORMAL), mode=mode))
            elif k == "fwd_nodist":
                parts.append(mk("forward", q=None, mode="nodist"))
            elif k == "back":
                parts.append(mk("backward", q=pick_q(rng, 0.3, 3.0, W_NORMAL), mode="dist"))
            elif k in ("left", "right"):
                parts.append(mk(k, q=pick_q(rng, 0.3, 4.0, W_NORMAL), mode="dist"))
            elif k == "turn":
                parts.append(mk("turn", side=s, ang=None))
            elif k == "turn_ang":
                parts.append(mk("turn", side=s, ang=deg_q(rng.choice(TURN_ANGLES))))
            elif k == "around":
                parts.append(mk("turn_around", said=None))
            elif k == "small":
                parts.append(mk("small", sign=rng.choice([1, 1, -1])))
            elif k == "slight":
                parts.append(mk("slight_turn", side=s))
            elif k == "diag":
                parts.append(mk("diagonal", side=s, q=pick_q(rng, 0.5, 3.0, W_NORMAL),
                                ang=None))
        x, y, _ = pose_struct(parts)
        if math.hypot(x, y) > 12.0:
            continue
        return parts
    fail("could not build a sequence")


def other_val(rng, q, lo, hi):
    u = q["unit"]
    vals = [v for v in GEN_CAND[u]
            if lo <= v * GEN_FACTOR[u] <= hi and v != q["val"]]
    return {"unit": u, "val": rng.choice(vals), "vague": None}


CORRECTION_RECIPES = ["side_flip_move", "number_change", "turn_side_flip",
                      "angle_change", "fwd_to_back", "unit_change", "turn_to_move",
                      "seq_to_single", "move_to_stop", "diag_side_flip",
                      "move_to_turn_around", "small_to_dist", "back_number_change",
                      "slight_to_turn", "implicit_side_flip"]


def build_correction(rng, recipe):
    s = rng.choice([1, -1])
    if recipe == "side_flip_move":
        q = pick_q(rng, 0.5, 5.0, W_NORMAL, 0)
        return S([mk(side_word(-s), q=dict(q), mode="dist")],
                 [mk(side_word(s), q=q, mode="dist")])
    if recipe == "number_change":
        q = pick_q(rng, 0.5, 5.0, [("m", 60), ("ft", 25), ("yd", 15)], 0)
        return S([mk("forward", q=other_val(rng, q, 0.5, 5.0), mode="dist")],
                 [mk("forward", q=q, mode="dist")])
    if recipe == "back_number_change":
        q = pick_q(rng, 0.5, 4.0, [("m", 50), ("cm", 30), ("ft", 20)], 0)
        return S([mk("backward", q=other_val(rng, q, 0.3, 4.0), mode="dist")],
                 [mk("backward", q=q, mode="dist")])
    if recipe == "turn_side_flip":
        a = rng.choice([None, deg_q(rng.choice(TURN_ANGLES))])
        return S([mk("turn", side=-s, ang=a)], [mk("turn", side=s, ang=a)])
    if recipe == "angle_change":
        a1 = rng.choice(TURN_ANGLES)
        a2 = rng.choice([a for a in TURN_ANGLES if a != a1])
        return S([mk("turn", side=s, ang=deg_q(a2))], [mk("turn", side=s, ang=deg_q(a1))])
    if recipe == "fwd_to_back":
        q = pick_q(rng, 0.5, 3.0, W_NORMAL, 0)
        return S([mk("backward", q=dict(q), mode="dist")], [mk("forward", q=q, mode="dist")])
    if recipe == "unit_change":
        v = rng.choice([2, 3, 4, 5])
        t = rng.choice(["forward", "left", "right"])
        return S([mk(t, q={"unit": "m", "val": v, "vague": None}, mode="dist")],
                 [mk(t, q={"unit": "ft", "val": v, "vague": None}, mode="dist")])
    if recipe == "turn_to_move":
        return S([mk(side_word(s), q=pick_q(rng, 0.5, 4.0, W_NORMAL, 0), mode="dist")],
                 [mk("turn", side=s, ang=None)])
    if recipe == "seq_to_single":
        return S([mk("turn", side=s, ang=None)],
                 [mk("forward", q=pick_q(rng, 0.5, 4.0, W_NORMAL, 0), mode="dist"),
                  mk("turn", side=s, ang=None)])
    if recipe == "move_to_stop":
        return S([mk("stop")], [mk("forward", q=pick_q(rng, 0.5, 5.0, W_NORMAL, 0),
                                   mode="dist")])
    if recipe == "diag_side_flip":
        q = pick_q(rng, 0.5, 4.0, W_NORMAL, 0)
        return S([mk("diagonal", side=-s, q=dict(q), ang=None)],
                 [mk("diagonal", side=s, q=q, ang=None)])
    if recipe == "move_to_turn_around":
        return S([mk("turn_around", said=None)],
                 [mk("forward", q=pick_q(rng, 0.5, 5.0, W_NORMAL, 0), mode="dist")])
    if recipe == "small_to_dist":
        return S([mk("forward", q=pick_q(rng, 1.0, 3.0, W_NORMAL, 0), mode="dist")],
                 [mk("small", sign=1)])
    if recipe == "slight_to_turn":
        return S([mk("turn", side=s, ang=deg_q(rng.choice([30, 40, 45, 60])))],
                 [mk("slight_turn", side=s)])
    if recipe == "implicit_side_flip":
        q = pick_q(rng, 1.0, 5.0, W_NORMAL, 0)
        return S([mk("implicit", comps=[{"axis": "y", "sign": -s, "q": dict(q)}],
                     ref=None, order="xy")],
                 [mk("implicit", comps=[{"axis": "y", "sign": s, "q": q}], ref=None,
                     order="xy")])
    fail("unknown recipe %r" % recipe)


def build_implicit(rng, sub, setting):
    ref = None if rng.random() < 0.35 else rng.choice(setting["refs"])
    if sub in ("ahead", "behind"):
        comps = [{"axis": "x", "sign": 1 if sub == "ahead" else -1,
                  "q": pick_q(rng, 0.5, 8.0, W_NORMAL)}]
    elif sub in ("left", "right"):
        comps = [{"axis": "y", "sign": 1 if sub == "left" else -1,
                  "q": pick_q(rng, 0.5, 8.0, W_NORMAL)}]
    else:
        comps = [{"axis": "x", "sign": 1 if sub == "ahead_side" else -1,
                  "q": pick_q(rng, 0.5, 6.0, W_NORMAL)},
                 {"axis": "y", "sign": rng.choice([1, -1]),
                  "q": pick_q(rng, 0.5, 5.0, W_NORMAL)}]
    return S([mk("implicit", comps=comps, ref=ref, order=rng.choice(["xy", "yx"]))])


def build_structure(rng, kind, sub, setting):
    if kind in ("forward", "backward", "left", "right"):
        q = None if sub == "nodist" else pick_q(rng, 0.2, 5.5, W_NORMAL)
        return S([mk(kind, q=q, mode=sub)])
    if kind == "long_move":
        return S([mk(sub, q=pick_q(rng, 6.0, 12.0, W_LONG, 0), mode="dist")])
    if kind == "turn_around":
        return S([mk("turn_around", said=deg_q(180) if sub == "said180" else None)])
    if kind == "turn":
        a = deg_q(rng.choice(TURN_ANGLES)) if sub == "angle" else None
        return S([mk("turn", side=rng.choice([1, -1]), ang=a)])
    if kind == "diagonal":
        a = deg_q(rng.choice(DIAG_ANGLES)) if sub == "angle" else None
        return S([mk("diagonal", side=rng.choice([1, -1]),
                     q=pick_q(rng, 0.5, 5.0, W_NORMAL), ang=a)])
    if kind == "small_move":
        return S([mk("small", sign=1 if sub == "fwd" else -1)])
    if kind == "slight_turn":
        return S([mk("slight_turn", side=1 if sub == "left" else -1)])
    if kind == "side_amount":
        return S([mk("side_amount", side=1 if sub == "left" else -1)])
    if kind == "stop":
        return S([mk("stop")])
    if kind == "implicit_goal":
        return build_implicit(rng, sub, setting)
    if kind == "sequence2":
        return S(build_seq(rng, 2))
    if kind == "sequence3":
        return S(build_seq(rng, 3))
    if kind == "correction":
        return build_correction(rng, sub)
    fail("unknown kind %r" % kind)


def build_specs():
    specs = []

    def add(kind, sub, n):
        for _ in range(n):
            specs.append((kind, sub))

    add("forward", "dist", 14); add("forward", "nodist", 2); add("forward", "nodir", 2)
    add("backward", "dist", 12); add("backward", "nodist", 2)
    add("left", "dist", 12); add("left", "nodist", 2)
    add("right", "dist", 12); add("right", "nodist", 2)
    add("turn_around", "plain", 4); add("turn_around", "said180", 2)
    add("turn", "angle", 25); add("turn", "plain", 3)
    add("long_move", "forward", 14); add("long_move", "backward", 6)
    add("long_move", "left", 5); add("long_move", "right", 5)
    add("diagonal", "default", 10); add("diagonal", "angle", 5)
    add("small_move", "fwd", 9); add("small_move", "back", 6)
    add("slight_turn", "left", 8); add("slight_turn", "right", 7)
    add("side_amount", "left", 7); add("side_amount", "right", 8)
    add("stop", "-", 6)
    add("implicit_goal", "ahead", 3); add("implicit_goal", "behind", 3)
    add("implicit_goal", "left", 2); add("implicit_goal", "right", 2)
    add("implicit_goal", "ahead_side", 15); add("implicit_goal", "behind_side", 10)
    add("sequence2", "-", 40); add("sequence3", "-", 20)
    for r in CORRECTION_RECIPES:
        add("correction", r, 1)
    return specs


QUOTA = [("sequence2", 40), ("sequence3", 20), ("implicit_goal", 35),
         ("long_move", 30), ("turn", 28), ("diagonal", 15), ("small_move", 15),
         ("slight_turn", 15), ("side_amount", 15), ("correction", 15), ("stop", 6),
         ("forward", 18), ("backward", 14), ("left", 14), ("right", 14),
         ("turn_around", 6)]

# ===========================================================================
# Parser side (independent re-reading of the wording)
# ===========================================================================

P_INCH = 0.0254
P_FOOT = 12 * P_INCH
P_YARD = 3 * P_FOOT
P_UNIT = {"m": 1.0, "metre": 1.0, "metres": 1.0, "meter": 1.0, "meters": 1.0,
          "cm": 1.0 / 100, "centimetre": 1.0 / 100, "centimetres": 1.0 / 100,
          "centimeter": 1.0 / 100, "centimeters": 1.0 / 100,
          "inch": P_INCH, "inches": P_INCH, "ft": P_FOOT, "foot": P_FOOT,
          "feet": P_FOOT, "yd": P_YARD, "yds": P_YARD, "yard": P_YARD,
          "yards": P_YARD}
P_ANGLE = {"degree": 1.0, "degrees": 1.0, "deg": 1.0}
P_ONES = {"zero": 0, "nought": 0, "one": 1, "two": 2, "three": 3, "four": 4,
          "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9, "ten": 10,
          "eleven": 11, "twelve": 12, "thirteen": 13, "fourteen": 14, "fifteen": 15,
          "sixteen": 16, "seventeen": 17, "eighteen": 18, "nineteen": 19}
P_TENS = {"twenty": 20, "thirty": 30, "forty": 40, "fifty": 50, "sixty": 60,
          "seventy": 70, "eighty": 80, "ninety": 90}
P_NUMERICISH = ["hundred", "thousand", "half", "quarter", "quarters", "couple", "few",
                "point", "dozen", "first", "second", "third", "several"]
# word-level fixes: mishearings, typos, dropped apostrophes
P_WORDFIX = {"write": "right", "rite": "right", "tern": "turn", "decrees": "degrees",
             "feat": "feet", "sightly": "slightly", "im": "i'm", "its": "it's",
             "dont": "don't", "youll": "you'll", "shes": "she's", "hes": "he's",
             "theyre": "they're",
             "forwrd": "forward", "foward": "forward", "fowrard": "forward",
             "rigth": "right", "rihgt": "right", "lfet": "left", "letf": "left",
             "metrs": "metres", "mtres": "metres", "meteres": "meters",
             "degress": "degrees", "dgrees": "degrees", "backwrds": "backwards",
             "trun": "turn", "tunr": "turn", "aroud": "around", "arround": "around",
             "diagnoally": "diagonally", "slighlty": "slightly", "behnid": "behind",
             "ahaed": "ahead", "stright": "straight", "reverce": "reverse"}
P_PHRASES = [("for words", "forwards"), ("for word", "forward"),
             ("back words", "backwards"), ("clock wise", "clockwise"),
             ("anti clockwise", "anticlockwise"),
             ("counter clockwise", "counterclockwise"), ("u turn", "uturn"),
             ("you turn", "uturn"), ("about face", "aboutface"), ("a round", "around")]
P_HOMOPHONE = {"for": "four", "too": "two", "ate": "eight"}

P_FWDW = ["forward", "forwards", "ahead", "straight", "front", "onward", "onwards",
          "advance"]
P_BACKW = ["back", "backward", "backwards", "reverse", "behind"]
P_LEFTW = ["left", "anticlockwise", "counterclockwise"]
P_RIGHTW = ["right", "clockwise"]
P_DIAGW = ["diagonal", "diagonally"]
P_AROUNDW = ["around", "round", "uturn", "aboutface"]
P_TURNV = ["turn", "rotate", "spin", "pivot", "swivel", "face", "veer", "angle",
           "twist", "swing"]
P_MOVEV = ["move", "shift", "scoot", "slide", "nudge", "step", "shuffle", "edge",
           "budge", "go", "drift", "ease"]
P_VAGUEW = ["bit", "little", "tad", "touch", "smidge", "slightly", "hair", "wee",
            "smidgen", "tiny", "small"]
P_STOPW = ["stop", "stay", "halt", "freeze", "hold", "still", "don't"]
P_IMPLW = ["is", "are", "am", "i'm", "it's", "she's", "he's", "they're", "you'll",
           "find", "standing", "sitting", "waiting", "away"]


def p_norm(text):
    s = text.lower().replace("°", " degrees ").replace("-", " ")
    toks = re.findall(r"\d+(?:\.\d+)?|[a-z]+(?:'[a-z]+)?", s)
    toks = [P_WORDFIX.get(t, t) for t in toks]
    s2 = " " + " ".join(toks) + " "
    for a, b in P_PHRASES:
        s2 = s2.replace(" " + a + " ", " " + b + " ")
    toks = s2.split()
    for i in range(len(toks) - 1):
        if toks[i] in P_HOMOPHONE and (toks[i + 1] in P_UNIT or toks[i + 1] in P_ANGLE):
            toks[i] = P_HOMOPHONE[toks[i]]
    return toks


def p_is_number_token(t):
    return (re.fullmatch(r"\d+(?:\.\d+)?", t) is not None or t in P_ONES or t in P_TENS
            or t in P_NUMERICISH)


def p_decimals(toks, j):
    s = ""
    while j < len(toks) and toks[j] in P_ONES and P_ONES[toks[j]] < 10:
        s += str(P_ONES[toks[j]])
        j += 1
    if not s:
        fail("'point' without digits")
    return float("0." + s), j


def p_words_int(toks, i):
    n = len(toks)
    cur = 0
    j = i
    if toks[j] in ("a", "an"):
        cur = 1
        j += 1
    while j < n:
        t = toks[j]
        if t in P_ONES:
            cur += P_ONES[t]
        elif t in P_TENS:
            cur += P_TENS[t]
        elif t == "hundred":
            cur = (cur if cur else 1) * 100
        elif t == "and" and j + 1 < n and (toks[j + 1] in P_ONES or toks[j + 1] in P_TENS):
            pass
        else:
            break
        j += 1
    v = float(cur)
    if j < n and toks[j] == "point":
        dv, j = p_decimals(toks, j + 1)
        v += dv
    elif toks[j:j + 3] == ["and", "a", "half"]:
        v += 0.5
        j += 3
    elif toks[j:j + 3] == ["and", "a", "quarter"]:
        v += 0.25
        j += 3
    elif j < n and toks[j] == "quarters" and toks[j + 1:j + 3] in (["of", "a"], ["of", "an"]):
        v = cur / 4.0
        j += 3
    return v, j


def p_number(toks, i):
    n = len(toks)
    t = toks[i]
    nxt = toks[i + 1] if i + 1 < n else ""
    if re.fullmatch(r"\d+(?:\.\d+)?", t):
        v = float(t)
        j = i + 1
        if toks[j:j + 3] == ["and", "a", "half"]:
            return v + 0.5, j + 3
        return v, j
    if t in ("a", "an"):
        if nxt == "couple" and i + 2 < n and toks[i + 2] == "of":
            return 2.0, i + 3
        if nxt == "few":
            return 3.0, i + 2
        if nxt == "quarter" and toks[i + 2:i + 4] in (["of", "a"], ["of", "an"]):
            return 0.25, i + 4
        if nxt == "half":
            return 0.5, i + 2
        if nxt == "hundred":
            return p_words_int(toks, i)
        return 1.0, i + 1
    if t == "half":
        if nxt in ("a", "an"):
            return 0.5, i + 2
        return 0.5, i + 1
    if t == "couple" and nxt == "of":
        return 2.0, i + 2
    if t == "point":
        return p_decimals(toks, i + 1)
    if t in P_ONES or t in P_TENS:
        return p_words_int(toks, i)
    return None


def p_quantities(toks):
    n = len(toks)
    used = [False] * n
    qs = []
    i = 0
    while i < n:
        r = p_number(toks, i)
        if r is not None:
            v, j = r
            if j < n and (toks[j] in P_UNIT or toks[j] in P_ANGLE):
                u = toks[j]
                k = j + 1
                if toks[k:k + 3] == ["and", "a", "half"]:
                    v += 0.5
                    k += 3
                for m in range(i, k):
                    used[m] = True
                if u in P_UNIT:
                    qs.append({"kind": "dist", "value": v * P_UNIT[u], "start": i, "end": k})
                else:
                    qs.append({"kind": "ang", "value": v * P_ANGLE[u], "start": i, "end": k})
                i = k
                continue
        i += 1
    for idx in range(n):
        if not used[idx]:
            t = toks[idx]
            if p_is_number_token(t):
                fail("number without unit: %r in %r" % (t, " ".join(toks)))
            if t in P_UNIT or t in P_ANGLE:
                fail("unit without number: %r in %r" % (t, " ".join(toks)))
    return qs


def p_has(toks, words):
    for t in toks:
        if t in words:
            return True
    return False


def p_implicit(toks, qs):
    if not qs or len(qs) > 2 or any(q["kind"] != "dist" for q in qs):
        fail("implicit goal needs one or two distances")

    def dirs_in(a, b):
        out = []
        for k in range(a, b):
            t = toks[k]
            if t in ("forward", "forwards", "ahead", "front", "straight"):
                out.append(("x", 1))
            elif t in ("behind", "back", "backward", "backwards"):
                out.append(("x", -1))
            elif t == "left":
                out.append(("y", 1))
            elif t == "right":
                out.append(("y", -1))
        return out

    comps = []
    for idx, q in enumerate(qs):
        end = qs[idx + 1]["start"] if idx + 1 < len(qs) else len(toks)
        comps.append(dirs_in(q["end"], end))
    prefix = dirs_in(0, qs[0]["start"])
    if prefix:
        if comps[0]:
            fail("unattached direction word in implicit goal")
        comps[0] = prefix
    x = y = 0.0
    axes = []
    for q, ds in zip(qs, comps):
        if not ds:
            fail("implicit distance without direction")
        for dd in ds:
            if dd != ds[0]:
                fail("contradicting directions in implicit goal")
        ax, sg = ds[0]
        if ax in axes:
            fail("axis given twice in implicit goal")
        axes.append(ax)
        if ax == "x":
            x += sg * q["value"]
        else:
            y += sg * q["value"]
    p = complex(x, y)
    return "implicit", p, math.degrees(cmath.phase(p))


def p_parse(text):
    """-> (directive type, displacement as complex, rotation in degrees)"""
    toks = p_norm(text)
    qs = p_quantities(toks)
    dist = [q for q in qs if q["kind"] == "dist"]
    ang = [q for q in qs if q["kind"] == "ang"]
    left, right = p_has(toks, P_LEFTW), p_has(toks, P_RIGHTW)
    if left and right:
        fail("both sides in %r" % text)
    side = 1 if left else (-1 if right else 0)
    fwd, back = p_has(toks, P_FWDW), p_has(toks, P_BACKW)
    if p_has(toks, P_STOPW):
        if qs or side or fwd or back:
            fail("stop with motion in %r" % text)
        return "stop", 0j, 0.0
    if p_has(toks, P_IMPLW):
        if ang:
            fail("angle in implicit goal")
        return p_implicit(toks, qs)
    if dist:
        if len(dist) != 1 or len(ang) > 1:
            fail("several quantities in %r" % text)
        D = dist[0]["value"]
        if fwd and back:
            fail("forward and back in %r" % text)
        if p_has(toks, P_DIAGW) or (side and fwd) or (side and ang):
            if not side or back:
                fail("bad diagonal %r" % text)
            a = side * (ang[0]["value"] if ang else 45.0)
            return "diagonal", cmath.rect(D, math.radians(a)), a
        if ang:
            fail("angle with a straight move in %r" % text)
        if side:
            return ("left" if side > 0 else "right"), complex(0.0, side * D), 90.0 * side
        if back:
            return "backward", complex(-D, 0.0), 0.0
        return "forward", complex(D, 0.0), 0.0
    if ang:
        if len(ang) != 1 or fwd or back:
            fail("bad turn %r" % text)
        A = ang[0]["value"]
        if side:
            return "turn", 0j, side * A
        if abs(A - 180.0) < 1e-12:
            return "turn_around", 0j, 180.0
        fail("turn without side %r" % text)
    if p_has(toks, P_AROUNDW):
        if side or fwd or back:
            fail("bad turn around %r" % text)
        return "turn_around", 0j, 180.0
    if p_has(toks, P_VAGUEW):
        if side:
            if fwd or back:
                fail("bad slight %r" % text)
            if p_has(toks, P_TURNV):
                return "slight_turn", 0j, 15.0 * side
            if p_has(toks, P_MOVEV):
                return "side_amount", 0j, 15.0 * side
            return "slight_turn", 0j, 15.0 * side
        if fwd and not back:
            return "small", complex(0.5, 0.0), 0.0
        if back and not fwd:
            return "small", complex(-0.5, 0.0), 0.0
        fail("vague without direction %r" % text)
    if side:
        if fwd or back:
            fail("bad side %r" % text)
        if p_has(toks, P_TURNV):
            return "turn", 0j, 90.0 * side
        return ("left" if side > 0 else "right"), complex(0.0, float(side)), 90.0 * side
    if back and not fwd:
        return "backward", complex(-1.0, 0.0), 0.0
    if fwd and not back:
        return "forward", complex(1.0, 0.0), 0.0
    fail("no motion read in %r" % text)


def pose_parsed(texts):
    p = 0j
    h = 1 + 0j
    types = []
    for t in texts:
        typ, disp, rot = p_parse(t)
        types.append(typ)
        p += h * disp
        h *= cmath.exp(1j * math.radians(rot))
    return (p.real, p.imag, math.degrees(cmath.phase(h))), types


# ===========================================================================
# Independent checks
# ===========================================================================

BANNED_FRAME = [
    # motion verbs
    "go", "goes", "going", "gone", "went", "move", "moves", "moving", "moved", "drive",
    "driving", "roll", "rolling", "head", "heading", "walk", "come", "coming", "step",
    "steps", "turn", "turns", "turning", "rotate", "spin", "pivot", "swivel", "face",
    "facing", "veer", "shift", "scoot", "slide", "nudge", "edge", "budge", "shuffle",
    "creep", "ease", "back", "reverse", "travel", "proceed", "advance", "get", "follow",
    "run", "drift", "cut", "carry", "push", "pull", "lift", "park", "flip", "swing",
    # directions
    "forward", "forwards", "ahead", "front", "behind", "left", "right", "straight",
    "around", "round", "uturn", "u", "side", "sideways", "diagonal", "diagonally",
    "clockwise", "anticlockwise", "counterclockwise", "counter", "anti", "north",
    "south", "east", "west", "up", "down", "over", "toward", "towards", "away", "here",
    "there", "way", "across", "along", "onward", "onwards", "further", "farther",
    "closer", "nearer", "near", "far", "beside", "opposite", "write", "rite", "tern",
    # numbers
    "zero", "nought", "one", "two", "three", "four", "five", "six", "seven", "eight",
    "nine", "ten", "eleven", "twelve", "thirteen", "fourteen", "fifteen", "sixteen",
    "seventeen", "eighteen", "nineteen", "twenty", "thirty", "forty", "fifty", "sixty",
    "seventy", "eighty", "ninety", "hundred", "thousand", "half", "quarter", "quarters",
    "couple", "few", "several", "point", "dozen", "first", "second", "third", "once",
    "twice", "both", "pair", "single", "double", "another", "too", "ate",
    # units
    "m", "cm", "mm", "metre", "metres", "meter", "meters", "centimetre", "centimetres",
    "centimeter", "centimeters", "foot", "feet", "ft", "inch", "inches", "yard", "yards",
    "yd", "yds", "degree", "degrees", "deg", "mile", "miles", "pace", "paces",
    # vague amounts
    "bit", "little", "tad", "touch", "smidge", "slightly", "slight", "hair", "wee",
    "tiny", "small", "more", "less",
    # stop words
    "stop", "stay", "halt", "freeze", "wait", "hold", "still", "don't", "dont", "put",
    "stand", "standing", "sit", "sitting", "position", "spot",
    # correction words
    "no", "not", "nope", "actually", "sorry", "instead", "mean", "meant", "scratch",
    "rather", "cancel", "forget", "oops", "change",
    # sequence words
    "then", "after", "afterwards", "next", "finally", "before", "again", "also",
]
FILLER_OK = ["um", "uh", "erm", "well", "so", "now", "like", "okay", "ooh", "och",
             "yeah", "hmm"]
CONNECTOR_OK = ["then", "and", "after", "that", "next", "finally"]
MARKER_OK = ["no", "wait", "sorry", "i", "mean", "meant", "scratch", "that", "actually",
             "or", "rather", "hmm", "oops", "change", "of", "plan", "nope", "let", "me",
             "rephrase", "hang", "on", "correction", "instead"]

D_FWD = ["forward", "forwards", "ahead", "straight", "front", "onward", "advance"]
D_BACK = ["back", "backward", "backwards", "reverse", "behind"]
D_LEFT = ["left", "anticlockwise", "counterclockwise"]
D_RIGHT = ["right", "clockwise"]
D_DIAG = ["diagonal", "diagonally"]
D_AROUND = ["around", "round", "uturn", "aboutface"]


def plain_tokens(text):
    return re.findall(r"[a-z0-9]+(?:'[a-z]+)?", text.lower())


def check_direction_words(d, text):
    toks = p_norm(text)

    def has(L):
        return p_has(toks, L)

    t = d["type"]
    where = "%s part %r" % (t, text)

    def need(cond, what):
        if not cond:
            fail("direction words: %s (%s)" % (what, where))

    sides = has(D_LEFT) or has(D_RIGHT)
    if t == "forward":
        if d["mode"] == "nodir":
            need(not has(D_FWD) and not has(D_BACK) and not sides, "stray direction")
        else:
            need(has(D_FWD), "missing forward word")
            need(not has(D_BACK) and not sides, "contradicting word")
    elif t == "backward":
        need(has(D_BACK), "missing backward word")
        need(not has(D_FWD) and not sides, "contradicting word")
    elif t in ("left", "right"):
        mine, other = (D_LEFT, D_RIGHT) if t == "left" else (D_RIGHT, D_LEFT)
        need("left" in toks if t == "left" else "right" in toks, "missing side word")
        need(not has(other) and not has(D_FWD) and not has(D_BACK), "contradicting word")
    elif t in ("diagonal", "turn", "slight_turn", "side_amount"):
        mine, other = (D_LEFT, D_RIGHT) if d["side"] > 0 else (D_RIGHT, D_LEFT)
        need(has(mine), "missing side word")
        need(not has(other) and not has(D_BACK), "contradicting word")
        if t == "diagonal":
            need(has(D_FWD) or has(D_DIAG) or d["ang"] is not None, "not diagonal")
        else:
            need(not has(D_FWD) and not has(D_AROUND), "stray direction")
    elif t == "turn_around":
        need(not sides and not has(D_FWD) and not has(D_BACK), "stray direction")
        need(has(D_AROUND) or d["said"] is not None, "missing around word")
    elif t == "small":
        mine, other = (D_FWD, D_BACK) if d["sign"] > 0 else (D_BACK, D_FWD)
        need(has(mine), "missing direction word")
        need(not has(other) and not sides, "contradicting word")
    elif t == "implicit":
        ax = {}
        for c in d["comps"]:
            ax[c["axis"]] = c["sign"]
        xw = [w for w in D_FWD + D_BACK if w != "advance" and w != "reverse"]
        if "x" in ax:
            mine, other = (D_FWD, D_BACK) if ax["x"] > 0 else (D_BACK, D_FWD)
            need(has(mine) and not has(other), "ahead/behind word")
        else:
            need(not has(xw), "stray ahead/behind word")
        if "y" in ax:
            mine, other = (["left"], ["right"]) if ax["y"] > 0 else (["right"], ["left"])
            need(has(mine) and not has(other), "side word")
        else:
            need(not sides, "stray side word")
    elif t == "stop":
        need(not sides and not has(D_FWD) and not has(D_BACK) and not has(D_AROUND),
             "stray direction")
    else:
        fail("unknown type in direction check")


def check_magnitudes(st, kind):
    def dcheck(d):
        t = d["type"]
        if t in ("forward", "backward", "left", "right"):
            D = trans_dist(d)
            if not (0.1 - 1e-12 <= D <= 12.0 + 1e-12):
                fail("translation out of range %r" % D)
        elif t == "diagonal":
            if not (0.1 <= q_m(d["q"]) <= 12.0):
                fail("diagonal out of range")
            if d["ang"] is not None and not (0 < d["ang"]["val"] < 90):
                fail("diagonal angle out of range")
        elif t == "turn":
            if d["ang"] is not None and not (0 < d["ang"]["val"] <= 180):
                fail("turn out of range")
        elif t == "implicit":
            for c in d["comps"]:
                if q_m(c["q"]) < 0.1:
                    fail("implicit offset too small")
            x, y, _ = rel_pose(d)
            if math.hypot(x, y) > 12.0:
                fail("implicit goal too far")
    for d in st["parts"]:
        dcheck(d)
    for d in (st["abandoned"] or []):
        dcheck(d)
    d0 = st["parts"][0]
    if kind == "long_move" and not (6.0 <= trans_dist(d0) <= 12.0 + 1e-12):
        fail("long move out of 6-12 m")
    if kind in ("forward", "backward", "left", "right") and trans_dist(d0) >= 6.0:
        fail("plain move too long")
    if kind == "turn" and d0["ang"] is not None and d0["ang"]["val"] > 170:
        fail("turn angle above 170 (180 is turn_around)")
    x, y, _ = pose_struct(st["parts"])
    if math.hypot(x, y) > 12.0 + 1e-9:
        fail("end point beyond 12 m")


def angdiff(a, b):
    return abs(((a - b + 180.0) % 360.0) - 180.0)


TYPED_CHARS = re.compile(r"^[A-Za-z0-9 ,.!?;:'°-]+$")
TRANSCRIPT_CHARS = re.compile(r"^[a-z]+( [a-z]+)*$")


def validate_row(row, kind_label):
    st, segs, cmd = row["struct"], row["segs"], row["command"]
    # whitespace / charset
    if cmd != cmd.strip() or "  " in cmd or "\t" in cmd or "\n" in cmd or "\r" in cmd:
        fail("odd whitespace in %r" % cmd)
    if row["transcript"]:
        if not TRANSCRIPT_CHARS.match(cmd):
            fail("transcript row with digits/punctuation/case: %r" % cmd)
    elif not TYPED_CHARS.match(cmd):
        fail("odd characters in %r" % cmd)
    # non-part segments
    for role, text in segs:
        toks = plain_tokens(text)
        if role in ("frame", "filler"):
            for tk in toks:
                if re.search(r"\d", tk) or tk in BANNED_FRAME:
                    fail("motion/number word %r in %s %r" % (tk, role, text))
            if role == "filler":
                for tk in toks:
                    if tk not in FILLER_OK:
                        fail("odd filler %r" % text)
        elif role == "connector":
            for tk in toks:
                if tk not in CONNECTOR_OK:
                    fail("odd connector %r" % text)
        elif role == "marker":
            for tk in toks:
                if tk not in MARKER_OK:
                    fail("odd correction marker %r" % text)
        elif role == "punct":
            if toks:
                fail("punct segment with words")
        elif role not in ("part", "abandoned"):
            fail("unknown role %r" % role)
        if text != text.strip() and role not in ("connector", "marker", "punct"):
            fail("segment whitespace %r" % text)
    part_texts = [t for r, t in segs if r == "part"]
    ab_texts = [t for r, t in segs if r == "abandoned"]
    # kind / parts
    kind = derive_kind(st)
    if kind != kind_label:
        fail("kind %r does not follow from structure (%r)" % (kind_label, kind))
    nparts = row["parts"]
    exp_parts = len(st["parts"]) if kind in ("sequence2", "sequence3") else 1
    if nparts != exp_parts or len(part_texts) != len(st["parts"]):
        fail("parts count mismatch")
    if kind == "sequence2" and nparts != 2 or kind == "sequence3" and nparts != 3:
        fail("sequence parts mismatch")
    if kind == "correction":
        if len(st["parts"]) != 1 or not ab_texts or len(ab_texts) != len(st["abandoned"]):
            fail("correction structure")
    elif ab_texts or st["abandoned"]:
        fail("abandoned text outside a correction")
    check_magnitudes(st, kind)
    # verbatim order
    pos = 0
    for r, t in segs:
        if r in ("part", "abandoned"):
            k = cmd.find(t, pos)
            if k < 0:
                fail("part text not verbatim in command")
            pos = k + len(t)
    # direction words
    for d, t in zip(st["parts"], part_texts):
        check_direction_words(d, t)
    for d, t in zip(st["abandoned"] or [], ab_texts):
        check_direction_words(d, t)
    # two independent poses
    p1 = pose_struct(st["parts"])
    p2, types = pose_parsed(part_texts)
    for d, ty in zip(st["parts"], types):
        if d["type"] != ty:
            fail("parser reads %r where structure says %r: %r" % (ty, d["type"], cmd))
    if abs(p1[0] - p2[0]) > TOL or abs(p1[1] - p2[1]) > TOL or angdiff(p1[2], p2[2]) > TOL:
        fail("pose mismatch %r vs %r for %r" % (p1, p2, cmd))
    if st["abandoned"]:
        a1 = pose_struct(st["abandoned"])
        a2, atypes = pose_parsed(ab_texts)
        for d, ty in zip(st["abandoned"], atypes):
            if d["type"] != ty:
                fail("abandoned part misread")
        if abs(a1[0] - a2[0]) > TOL or abs(a1[1] - a2[1]) > TOL or angdiff(a1[2], a2[2]) > TOL:
            fail("abandoned pose mismatch")
        if (abs(a1[0] - p1[0]) < 1e-6 and abs(a1[1] - p1[1]) < 1e-6
                and angdiff(a1[2], p1[2]) < 1e-6):
            fail("correction that changes nothing")
    return p1


# ===========================================================================
# Row assembly
# ===========================================================================

def cap_first(s):
    """capitalise a segment that starts with a letter (not '32 feet ...')"""
    if s[:1].isalpha():
        return s[0].upper() + s[1:]
    return s


def to_transcript(text):
    s = text.lower().replace("°", " degrees ")
    s = s.replace("-", " ").replace("'", "")
    s = re.sub(r"[,.!?;:]", " ", s)
    return " ".join(s.split())


def join_segs(texts):
    out = ""
    for t in texts:
        if not out:
            out = t
        elif t[0] in ",.;:!?":
            out += t
        else:
            out += " " + t.lstrip()
    return out


def apply_mishear(rng, text):
    """text is already in transcript form; returns new text or None"""
    opts = []
    words = text.split(" ")
    for a, b in GEN_MISHEAR:
        if re.search(r"(?<![a-z])" + a + r"(?![a-z])", text):
            opts.append((a, b))
    for i in range(len(words) - 1):
        w = words[i]
        prev = words[i - 1] if i > 0 else ""
        for a, b in GEN_NUM_MISHEAR:
            if w == a and words[i + 1] in GEN_UNIT_WORDS and prev not in G_TENS:
                opts.append((a + " " + words[i + 1], b + " " + words[i + 1]))
    if not opts:
        return None
    a, b = rng.choice(opts)
    return re.sub(r"(?<![a-z])" + a + r"(?![a-z])", b, text, count=1)


def apply_typo(rng, text):
    opts = [(a, b) for a, b in GEN_TYPO
            if re.search(r"(?<![A-Za-z])" + a + r"(?![A-Za-z])", text)]
    if not opts:
        return None
    a, b = rng.choice(opts)
    return re.sub(r"(?<![A-Za-z])" + a + r"(?![A-Za-z])", b, text, count=1)


def make_row(rng, spec, spk, sett, transcript, typo, mishear):
    kind, sub = spec
    st = build_structure(rng, kind, sub, sett)
    if transcript:
        num = "words"
    else:
        num = "digits" if rng.random() < spk["digits"] else "words"
    ctx = {"num": num, "nn": spk["nn"], "hy": (not transcript) and rng.random() < 0.5}

    def hesitate(t):
        if spk["hes"] and rng.random() < 0.15 and " " in t:
            a, b = t.split(" ", 1)
            if a in VERB_OK:
                return a + ", um, " + b
        return t

    core = []
    if st["abandoned"]:
        for i, d in enumerate(st["abandoned"]):
            if i:
                core.append(("connector", rng.choice(AB_CONN)))
            core.append(("abandoned", word_part(rng, d, ctx)))
        core.append(("marker", rng.choice(MARKERS)))
        ft = word_part(rng, st["parts"][0], ctx)
        if rng.random() < 0.25 and ft.split(" ")[0] in VERB_OK:
            ft = "just " + ft
        core.append(("part", ft))
        if rng.random() < 0.15:
            core.append(("marker", "instead"))
    else:
        n = len(st["parts"])
        for i, d in enumerate(st["parts"]):
            if i:
                if n == 2:
                    c = rng.choice(C2)
                elif i == 1:
                    c = rng.choice(C_MID)
                else:
                    c = rng.choice(C_LAST)
                core.append(("connector", c))
            core.append(("part", hesitate(word_part(rng, d, ctx))))
    first_word = plain_tokens(core[0][1])[0]
    embed_ok = first_word in VERB_OK and first_word != "just"
    for r, t in core:
        if r in ("connector", "marker") and re.match(r"^\.(?!\.)", t):
            embed_ok = False   # no "Could you ... . Then ...?" questions
    segs = []
    pre = None
    if rng.random() < spk["p_pre"]:
        cands = [p for p in spk["pre"] if embed_ok or not p[1]]
        pre = rng.choice(cands)
    if rng.random() < spk["p_set"]:
        segs.append(("frame", rng.choice(sett["lines"])))
    if pre is not None:
        segs.append(("frame", pre[0]))
    filler_ok = pre is None or (not pre[1] and plain_tokens(pre[0])[-1] not in FILLER_OK)
    if filler_ok and spk["fillers"] and rng.random() < 0.25:
        segs.append(("filler", rng.choice(spk["fillers"])))
    segs += core
    endp = pre[2] if (pre is not None and pre[1]) else spk["end"]
    if endp:
        segs.append(("punct", endp))
    if rng.random() < spk["p_post"]:
        segs.append(("frame", rng.choice(spk["post"])))

    # casing / transcript form, per segment
    out = []
    if transcript:
        for r, t in segs:
            t2 = to_transcript(t)
            if t2:
                out.append((r, t2))
    elif spk["case"] == "lower":
        out = [(r, t.lower()) for r, t in segs]
    else:
        sentence_start = True
        for r, t in segs:
            if sentence_start and r != "punct":
                t = cap_first(t)
            out.append((r, t))
            sentence_start = t.rstrip()[-1:] in (".", "!", "?")
    segs = out
    misheard = False
    if mishear:
        idxs = [i for i, (r, _) in enumerate(segs) if r == "part"]
        i = rng.choice(idxs)
        t2 = apply_mishear(rng, segs[i][1])
        if t2 is None:
            return None
        segs[i] = ("part", t2)
        misheard = True
    if typo:
        idxs = [i for i, (r, _) in enumerate(segs) if r == "part"]
        i = rng.choice(idxs)
        t2 = apply_typo(rng, segs[i][1])
        if t2 is None:
            return None
        segs[i] = ("part", t2)
    if transcript:
        cmd = " ".join(t for _, t in segs)
    else:
        cmd = join_segs([t for _, t in segs])
    return {"struct": st, "segs": segs, "command": cmd, "transcript": transcript,
            "typo": typo, "misheard": misheard, "kind": kind, "sub": sub,
            "parts": len(st["parts"]) if kind in ("sequence2", "sequence3") else 1,
            "speaker": spk["id"], "setting": sett["id"]}


def dupkey(cmd):
    return " ".join(re.sub(r"[^a-z0-9]+", " ", cmd.lower()).split())


def fmt4(v):
    s = "%.4f" % v
    if s == "-0.0000":
        s = "0.0000"
    return s


def fmt_theta(a):
    a = math.fmod(a, 360.0)
    if a <= -180.0:
        a += 360.0
    if a > 180.0:
        a -= 360.0
    s = fmt4(a)
    if s == "-180.0000":
        s = "180.0000"
    return s


def units_of(st):
    out = []
    for d in st["parts"] + (st["abandoned"] or []):
        for key in ("q", "ang", "said"):
            if key in d and d[key] is not None:
                out.append(d[key]["unit"])
        if d["type"] == "implicit":
            for c in d["comps"]:
                out.append(c["q"]["unit"])
    return out


def check_static_vocab():
    """every framing/filler/connector/marker text, used or not, is motion-free"""
    def frame_ok(text):
        for tk in plain_tokens(text):
            if re.search(r"\d", tk) or tk in BANNED_FRAME:
                fail("motion/number word %r in framing %r" % (tk, text))
    for sp in SPEAKERS:
        for text, _, _ in sp["pre"]:
            frame_ok(text)
        for text in sp["post"]:
            frame_ok(text)
        for text in sp["fillers"]:
            frame_ok(text)
            for tk in plain_tokens(text):
                if tk not in FILLER_OK:
                    fail("odd filler %r" % text)
    for se in SETTINGS:
        for text in se["lines"]:
            frame_ok(text)
        for ref in se["refs"]:
            for tk in plain_tokens(ref[0]):
                if (tk in BANNED_FRAME or tk in P_IMPLW or tk in P_HOMOPHONE
                        or tk in P_WORDFIX):
                    fail("referent %r carries a motion/number word" % ref[0])
    for text in C2 + C_MID + C_LAST + AB_CONN:
        for tk in plain_tokens(text):
            if tk not in CONNECTOR_OK:
                fail("odd connector %r" % text)
    for text in MARKERS:
        for tk in plain_tokens(text):
            if tk not in MARKER_OK:
                fail("odd marker %r" % text)


def build():
    check_static_vocab()
    rng = random.Random(SEED)
    specs = build_specs()
    if len(specs) != N_ROWS:
        fail("spec count %d" % len(specs))
    rng.shuffle(specs)
    spk_order = [i % len(SPEAKERS) for i in range(N_ROWS)]
    rng.shuffle(spk_order)
    set_order = [i % len(SETTINGS) for i in range(N_ROWS)]
    rng.shuffle(set_order)
    tr_idx = rng.sample(list(range(N_ROWS)), 100)
    transcript = [False] * N_ROWS
    for i in tr_idx:
        transcript[i] = True
    typed = [i for i in range(N_ROWS) if not transcript[i]]
    typo = [False] * N_ROWS
    for i in rng.sample(typed, 12):
        typo[i] = True
    mishear = [False] * N_ROWS
    for i in rng.sample(sorted(tr_idx), N_MISHEAR):
        mishear[i] = True

    rows = []
    seen_exact = {}
    seen_norm = {}
    for i in range(N_ROWS):
        row = None
        for _ in range(300):
            cand = make_row(rng, specs[i], SPEAKERS[spk_order[i]], SETTINGS[set_order[i]],
                            transcript[i], typo[i], mishear[i])
            if cand is None:
                continue
            if cand["command"] in seen_exact or dupkey(cand["command"]) in seen_norm:
                continue
            row = cand
            break
        if row is None:
            fail("could not make row %d (%r)" % (i, specs[i]))
        row["pose"] = validate_row(row, specs[i][0])
        seen_exact[row["command"]] = True
        seen_norm[dupkey(row["command"])] = True
        rows.append(row)
    check_mix(rows)
    lines = [HEADER]
    for r in rows:
        x, y, th = r["pose"]
        lines.append("\t".join([r["command"], fmt4(x), fmt4(y), fmt_theta(th),
                                str(r["parts"]), r["kind"]]))
    return "\n".join(lines) + "\n", rows


def check_mix(rows):
    if len(rows) != N_ROWS:
        fail("row count")
    exact, norm = {}, {}
    for r in rows:
        k = dupkey(r["command"])
        if r["command"] in exact or k in norm:
            fail("duplicate command text")
        exact[r["command"]] = True
        norm[k] = True
    counts = {}
    for r in rows:
        counts[r["kind"]] = counts.get(r["kind"], 0) + 1
    for k, n in QUOTA:
        if counts.get(k, 0) != n:
            fail("quota %s: %d != %d" % (k, counts.get(k, 0), n))
    if sum(n for _, n in QUOTA) != N_ROWS or len(counts) != len(QUOTA):
        fail("quota total")
    pc = {1: 0, 2: 0, 3: 0}
    for r in rows:
        pc[r["parts"]] += 1
    if pc != {1: 240, 2: 40, 3: 20}:
        fail("parts mix %r" % pc)
    if sum(1 for r in rows if r["transcript"]) != 100:
        fail("transcript count")
    if sum(1 for r in rows if r["typo"]) != 12:
        fail("typo count")
    if sum(1 for r in rows if r["misheard"]) != N_MISHEAR:
        fail("mishearing count")
    for r in rows:
        if r["misheard"] and not r["transcript"]:
            fail("mishearing outside a transcript")
    # sub-type quotas
    sub_exp = [(("turn", "angle"), 25), (("turn", "plain"), 3),
               (("diagonal", "angle"), 5), (("implicit_goal", "ahead_side"), 15),
               (("implicit_goal", "behind_side"), 10), (("turn_around", "said180"), 2),
               (("forward", "nodir"), 2), (("forward", "nodist"), 2)]
    for key, n in sub_exp:
        got = sum(1 for r in rows if (r["kind"], r["sub"]) == key)
        if got != n:
            fail("sub-quota %r: %d != %d" % (key, got, n))
    for r in rows:
        st = r["struct"]
        if r["kind"] == "turn" and r["sub"] == "angle" and st["parts"][0]["ang"] is None:
            fail("turn without angle")
    uc = {}
    for r in rows:
        for u in units_of(r["struct"]):
            uc[u] = uc.get(u, 0) + 1
    for u in ["m", "cm", "ft", "in", "yd", "deg"]:
        if uc.get(u, 0) < 8:
            fail("unit %s used only %d times" % (u, uc.get(u, 0)))
    for s in SPEAKERS:
        if sum(1 for r in rows if r["speaker"] == s["id"]) != 25:
            fail("speaker mix")
    for s in SETTINGS:
        if sum(1 for r in rows if r["setting"] == s["id"]) < 40:
            fail("setting mix")


def summary(rows):
    counts = {}
    for r in rows:
        counts[r["kind"]] = counts.get(r["kind"], 0) + 1
    uc = {}
    for r in rows:
        for u in units_of(r["struct"]):
            uc[u] = uc.get(u, 0) + 1
    return ("kinds: " + ", ".join("%s %d" % (k, counts[k]) for k, _ in QUOTA)
            + "\ntranscripts %d, mishearings %d, typos %d"
            % (sum(1 for r in rows if r["transcript"]),
               sum(1 for r in rows if r["misheard"]),
               sum(1 for r in rows if r["typo"]))
            + "\nunits: " + ", ".join("%s %d" % (u, uc[u]) for u in
                                      ["m", "cm", "ft", "in", "yd", "deg"]))


def main():
    data1, rows = build()
    data2, _ = build()
    if data1 != data2:
        fail("build is not deterministic")
    # re-read check of the text about to be written
    lines = data1.split("\n")
    if lines[0] != HEADER or lines[-1] != "" or len(lines) != N_ROWS + 2:
        fail("output framing")
    kinds = [k for k, _ in QUOTA]
    for ln in lines[1:-1]:
        f = ln.split("\t")
        if len(f) != 6 or f[5] not in kinds or f[4] not in ("1", "2", "3"):
            fail("bad output line")
        for v in f[1:4]:
            if not re.fullmatch(r"-?\d+\.\d{4}", v) or v == "-0.0000":
                fail("bad number %r" % v)
        th = float(f[3])
        if not (-180.0 < th <= 180.0):
            fail("theta out of range")
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), OUT_NAME)
    with open(path, "w", encoding="utf-8", newline="\n") as fh:
        fh.write(data1)
    print("wrote %s (%d rows)" % (path, N_ROWS))
    print(summary(rows))


if __name__ == "__main__":
    try:
        main()
    except ProbeError as e:
        sys.stderr.write("make_probe_k: REFUSING TO WRITE: %s\n" % e)
        sys.exit(1)
