#!/usr/bin/env python3
"""Probe set I: 300 independent natural-language motion commands with ground-truth final poses.

WHAT THIS IS
    An unseen check for the Directive Language Model (DLM).  Every row is one command a person
    might say or type to a mobile robot, together with the final pose that the project's motion
    conventions say the robot must reach.  Settings and speakers were chosen to be unlike the
    earlier probe sets: an art gallery opening, a vineyard, a car repair workshop, a cruise ship
    corridor, a university library basement, a recycling centre and a yoga studio; twelve kinds of
    speaker (sports coach, surgeon, grandparent, sarcastic teenager, person on the phone, non-native
    speaker translating word by word, surveyor, landmark giver, tired night-shift worker, DJ, formal
    event host, small child), and about a third of the rows rendered as a speech recogniser's
    transcript of what such a speaker said.

WHO WROTE IT, FROM WHAT
    Written by a helper session that read exactly one project file, shared/COMMANDS.md (the
    definition of what each command means).  No code, data, tests, docs or other probe sets of the
    project were read.  Standard library only.

OUTPUT
    probe_i_commands.tsv next to this script: UTF-8, '\\n' line endings, a header line and 300 rows
        command <TAB> x_m <TAB> y_m <TAB> theta_deg <TAB> parts <TAB> kind
    x_m forward, y_m to the robot's left (metres), theta_deg counter-clockwise (degrees), all in the
    robot's start frame (REP-103), 4 decimals, theta wrapped to (-180, 180], negative zero printed as
    0.0000.  parts = number of parts of a sequence (2 or 3), 1 for everything else.  kind is one of
    forward backward left right diagonal turn slight_turn turn_around small_move side_amount
    long_move implicit_goal stop sequence2 sequence3 correction.

HOW IT IS BUILT AND CHECKED
    Each row is first a structure: a list of parts, each a COMMANDS.md directive with its
    parameters (spoken value + unit, angle, side), plus, for corrections, the abandoned directive.
    The wording is then generated from the structure, as a list of segments (persona framing,
    connectors, fillers, one segment per part).  Generation is seeded (SEED below) and uses only
    lists, so the output is byte-identical on every run, whatever PYTHONHASHSEED is.
    * Pose, computation 1: each part's local pose (x, y, theta) from the COMMANDS.md table, composed
      as 3x3 homogeneous SE(2) matrices, each part starting where the previous one ended.
    * Pose, computation 2 (independent): a separate parser reads the numbers, units and side words
      back out of each part's segment of the WORDING, a separate unit table (inches-based) turns
      them into metres, and the part is replayed as "rotate, then translate along the new heading"
      with complex numbers.  The two must agree to 1e-9 or nothing is written.
    * The script also refuses to write on: a duplicate text (exact or after lower-casing and
      dropping punctuation), a tab/newline/odd whitespace in a text, a kind that does not follow
      from the structure, a parts count that disagrees with the kind, numbers in a segment that are
      not exactly the structure's (value and unit), a number with no unit word, a unit word with no
      number, a missing or contradicting left/right/back/forward/around word, motion, number,
      direction or correction words in framing or fillers, magnitudes outside 0.1-12 m or
      over 180 degrees, digits in a transcript row, and a mix that differs from the quotas.

RUN
    cd /work/main/tests/dlm/dev && python3 make_probe_i.py
    (writes probe_i_commands.tsv, the same bytes every run, and prints the mix counts)

CONVENTIONS (COMMANDS.md, as applied here)
    forward D -> (D,0,0); backward D -> (-D,0,0), heading kept; left D -> (0,D,+90);
    right D -> (0,-D,-90); turn -> +-90; turn A -> +-A (clockwise = right = negative);
    turn around -> 180; slight turn -> +-15; small move -> 0.5 m; small amount to the side -> +-15;
    "a couple of" = 2, "a few" = 3 (of the unit said); no distance -> 1 m; no direction -> forward;
    stop -> (0,0,0); implicit goal: go to the place and face the way travelled, behind D ->
    (-D,0,180); sequences compose part by part.  Units: metres (m, meter(s), metre(s)),
    centimetres (cm), feet (ft, foot, feet = 0.3048 m), inches (0.0254 m), yards (0.9144 m), degrees.

JUDGEMENT CALLS WHERE COMMANDS.md IS SILENT (applied consistently)
    R1  Kind precedence: correction > sequence (2 or 3 parts) > implicit_goal > stop >
        turn_around > slight_turn > side_amount > small_move > turn > diagonal > long_move >
        forward/backward/left/right.  long_move = one straight forward/backward/left/right move of
        6 to 12 m; plain forward/backward/left/right rows are under 6 m.  Diagonals and implicit
        goals keep their own kind whatever the distance.
    R2  Corrections: only what the speaker finally meant is executed; the abandoned directive
        moves nothing.  A correction that names only the changed element (a number, a unit, or a
        side/direction) keeps every other element of the abandoned directive.  Every correction
        resolves to a single directive (or stop), so parts = 1.
    R3  Left/right with a smallness word (a bit, a little, a touch, a tad, a smidge, a hair,
        slightly, marginally, small, tiny) and no distance is the +-15 degree slight turn: kind
        side_amount when a move verb is used (shift, move, scoot, step, nudge, edge, slide, budge,
        shuffle), slight_turn when a turn verb or no verb is used.  Left/right with neither a
        distance nor a smallness word is a 1 m move (whatever the verb, e.g. "slide").
    R4  Forward/back with a smallness word and no distance is the 0.5 m small move; a small move
        back keeps the heading.
    R5  A turn with no angle is 90 degrees, also for "rotate clockwise / counter-clockwise" and
        "hang a left/right"; "counter-clockwise", "anticlockwise" = left; "clockwise" = right.
    R6  Turn-around wordings ("turn around", "turn round", "u-turn", "about-face", "face the other
        way", "rotate 180 degrees" with no side) are 180 degrees, kind turn_around.
    R7  Diagonals are forward diagonals only: "forward-left/right" or "diagonally ... left/right"
        with no angle is 45 degrees; with an angle, the angle is measured from straight ahead
        towards the side; the final heading is along the motion.  Back diagonals are not used.
    R8  Implicit goals always state a distance and a single bearing: ahead -> (D,0,0), behind ->
        (-D,0,180), left/right -> (0,+-D,+-90), "diagonally ahead on your left/right" -> the
        45-degree diagonal.  The goal point is the person's/object's own position (no stand-off).
        "Behind" is used only for implicit goals, never for plain reversing.
    R9  Number words: "a <unit>" = 1, "half a <unit>" = 0.5, "a quarter of a <unit>" = 0.25,
        "three quarters of a <unit>" = 0.75, "N and a half" = N + 0.5, "a <unit> and a half" = 1.5,
        "N 1/2" = N + 0.5, "point five" = 0.5.  Every spoken number in this set carries a unit word
        (degrees for angles), even though COMMANDS.md allows unit-less metres.
    R10 Sequences contain no stop and no implicit goal; connectors (and, then, after that, next,
        a full stop) keep the spoken order; no reordering words (before, after you ...) are used.
    R11 Framing, politeness, stories, phone asides, fillers carry no motion (COMMANDS.md) and are
        checked to contain no number, unit, direction, motion, smallness or correction word.
    R12 Transcript rows: lower case, no punctuation, contractions expanded, numbers in words,
        US unit spellings, fillers (uh, um, so, okay, like, er, hmm, you know).  Homophones a
        recogniser plausibly produces, all read as the intended word: write/rite = right,
        tern = turn, foreword = forward, feat = feet, "a head" = ahead, to/too directly before a
        unit = two, for directly before a unit = four.
    R13 Typed casual rows may carry one typo (forwrd, foward, rigth, lfet, metrs, trun, arround,
        bakc), read as the nearest word (COMMANDS.md).
    R14 Persona idioms: "on the current heading", "advance", "proceed" = forward; "yaw" = turn;
        non-native "to front" = forward, "to back" = backward (reverse, heading kept),
        "<side> side" = that side; a landmark named alongside a move or turn is flavour only and
        changes nothing.
"""
import cmath
import math
import os
import random
import re
import sys
from collections import Counter
from fractions import Fraction as F

SEED = 90731
HERE = os.path.dirname(os.path.abspath(__file__))
OUT_PATH = os.path.join(HERE, "probe_i_commands.tsv")

KINDS = ["forward", "backward", "left", "right", "diagonal", "turn", "slight_turn", "turn_around",
         "small_move", "side_amount", "long_move", "implicit_goal", "stop", "sequence2",
         "sequence3", "correction"]
N_ASR = 100

# ----------------------------------------------------------------------------------------------
# Generator side: units, numbers
# ----------------------------------------------------------------------------------------------
UNIT_M = {"m": F(1), "cm": F(1, 100), "in": F(254, 10000), "ft": F(3048, 10000),
          "yd": F(9144, 10000)}


def fr(s):
    return F(s)


CAND = {
    "m": [fr(x) for x in ("0.3 0.4 0.5 0.6 0.75 0.8 1 1.2 1.25 1.5 1.6 1.8 2 2.2 2.25 2.4 2.5 "
                          "2.75 3 3.2 3.5 3.75 4 4.2 4.5 5 5.5 6 6.4 6.5 7 7.2 7.5 8 8.5 9 9.5 "
                          "10 10.5 11 11.5 12").split()],
    "cm": [fr(x) for x in ("10 15 20 25 30 40 45 50 60 70 75 80 90 120 125 150 175 200 250 300 "
                           "350 400 450 500 600 650 700 750 800 850 900 950 1000").split()],
    "ft": [fr(x) for x in ("1 1.5 2 2.5 3 3.5 4 5 6 7 8 9 10 12 14 15 16 18 20 22 24 25 26 28 30 "
                           "32 33 35 36 38").split()],
    "in": [fr(x) for x in "6 8 9 10 12 15 18 20 24 30 36 40 48 60 72 100 120 150 240 250 300 360 400 450".split()],
    "yd": [fr(x) for x in "1 1.5 2 2.5 3 4 5 6 7 8 9 10 11 12 13".split()],
}
SURV_M = [fr(x) for x in ("0.65 0.85 1.05 1.35 1.875 2.15 2.35 2.675 3.05 3.45 4.125 4.6 5.25 6.35 "
                          "7.125 8.45 9.05 10.275 11.4").split()]
SURV_CM = [fr(x) for x in "37.5 87.5 112.5 137.5 162.5 212.5 287.5 645 712.5".split()]
ANGLES = [10, 20, 25, 30, 35, 40, 45, 50, 60, 70, 75, 80, 90, 100, 110, 120, 130, 135, 140, 150,
          160, 170]
SURV_ANGLES = [fr(x) for x in "12.5 22.5 37.5 52.5 67.5 112.5 127.5 142.5".split()]
DIAG_ANGLES = [20, 30, 35, 45, 60]

G_ONES = ("zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen "
          "fifteen sixteen seventeen eighteen nineteen").split()
G_TENS = {2: "twenty", 3: "thirty", 4: "forty", 5: "fifty", 6: "sixty", 7: "seventy",
          8: "eighty", 9: "ninety"}


def g_int(n, rng, asr):
    if n < 20:
        return G_ONES[n]
    if n < 100:
        t, r = divmod(n, 10)
        if r == 0:
            return G_TENS[t]
        return G_TENS[t] + (" " if (asr or rng.random() < 0.4) else "-") + G_ONES[r]
    if n < 1000:
        h, r = divmod(n, 100)
        head = "a hundred" if (h == 1 and rng.random() < 0.5) else G_ONES[h] + " hundred"
        if r == 0:
            return head
        return head + (" and " if rng.random() < 0.6 else " ") + g_int(r, rng, asr)
    if n == 1000:
        return rng.choice(["a thousand", "one thousand"])
    raise ValueError(n)


def g_dec(v):
    """Exact decimal string of a Fraction whose denominator divides a power of ten."""
    if v.denominator == 1:
        return str(v.numerator)
    for k in range(1, 7):
        s = v * 10 ** k
        if s.denominator == 1:
            st = str(s.numerator).rjust(k + 1, "0")
            return st[:-k] + "." + st[-k:]
    raise ValueError(v)


def g_point_words(v, rng, asr):
    ip = v.numerator // v.denominator
    frac_digits = g_dec(v).split(".")[1]
    return g_int(ip, rng, asr) + " point " + " ".join(G_ONES[int(c)] for c in frac_digits)


UNIT_WORDS = {
    "m": (["metre", "meter"], ["metres", "meters"], "m"),
    "cm": (["centimetre", "centimeter"], ["centimetres", "centimeters"], "cm"),
    "ft": (["foot"], ["feet"], "ft"),
    "in": (["inch"], ["inches"], None),
    "yd": (["yard"], ["yards"], None),
}


def unit_sg_pl(u, asr, spell):
    sg, pl, _ = UNIT_WORDS[u]
    i = 1 if (asr or spell == "us") else 0
    return sg[min(i, len(sg) - 1)], pl[min(i, len(pl) - 1)]


def say_dist(q, rng, asr, spell):
    v, u, form = q["v"], q["u"], q["form"]
    sg, pl = unit_sg_pl(u, asr, spell)
    abbr = UNIT_WORDS[u][2]
    ip = v.numerator // v.denominator
    frc = v - ip
    if form == "vague":
        return {1: "a " + sg, 2: "a couple of " + pl, 3: "a few " + pl}[int(v)]
    if form == "digits":
        d = g_dec(v)
        if abbr and rng.random() < 0.4:
            return d + ("" if rng.random() < 0.3 else " ") + abbr
        return d + " " + (sg if v == 1 else pl)
    if form == "slash":
        frs = "%d/%d" % (frc.numerator, frc.denominator)
        if ip == 0:
            return frs + " " + (abbr if abbr else pl)
        return "%d %s %s" % (ip, frs, pl)
    if form == "mixed":
        return "%d and a half %s" % (ip, pl)
    # words
    if v == F(1, 2):
        return rng.choice(["half a " + sg, "zero point five " + pl, "point five " + pl])
    if v == F(3, 4):
        return rng.choice(["three quarters of a " + sg, "zero point seven five " + pl])
    if v == F(1, 4):
        return rng.choice(["a quarter of a " + sg, "zero point two five " + pl])
    if v == 1:
        return rng.choice(["one " + sg, "a " + sg])
    if frc == 0:
        return g_int(ip, rng, asr) + " " + pl
    if frc == F(1, 2):
        opts = [g_int(ip, rng, asr) + " and a half " + pl, g_point_words(v, rng, asr) + " " + pl]
        if ip == 1:
            opts.append("a " + sg + " and a half")
        return rng.choice(opts)
    if frc == F(1, 4) and rng.random() < 0.6:
        return g_int(ip, rng, asr) + " and a quarter " + pl
    return g_point_words(v, rng, asr) + " " + pl


def say_ang(q, rng, asr):
    v, form = q["v"], q["form"]
    if form == "digits" and not asr:
        d = g_dec(v)
        return d + ("°" if rng.random() < 0.25 else " degrees")
    if v.denominator == 1:
        return g_int(v.numerator, rng, asr) + " degrees"
    return g_point_words(v, rng, asr) + " degrees"


def metric(q):
    return q["v"] * UNIT_M[q["u"]]


def pick_dist(rng, lo, hi, ctx, allow_vague=True):
    lo, hi = F(lo), F(hi)
    asr = ctx["ch"] == "asr"
    if ctx["persona"] == "surveyor" and rng.random() < 0.7:
        pool = [("m", v) for v in SURV_M] + [("cm", v) for v in SURV_CM]
        pool = [(u, v) for (u, v) in pool if lo <= v * UNIT_M[u] <= hi]
        if pool:
            u, v = rng.choice(pool)
            return {"v": v, "u": u, "form": "words" if asr or rng.random() < 0.2 else "digits"}
    if allow_vague and rng.random() < 0.08:
        pool = [(u, F(n)) for u in ("m", "ft", "yd") for n in (1, 2, 3)
                if lo <= n * UNIT_M[u] <= hi]
        if pool:
            u, v = rng.choice(pool)
            return {"v": v, "u": u, "form": "vague"}
    units = ["m"] * 10 + ["cm"] * 3 + ["ft"] * 3 + ["yd"] * 2 + ["in"] * 2
    for _ in range(50):
        u = rng.choice(units)
        pool = [v for v in CAND[u] if lo <= v * UNIT_M[u] <= hi]
        if pool:
            break
    v = rng.choice(pool)
    frc = v - v.numerator // v.denominator
    if asr:
        form = "words"
    else:
        r = rng.random()
        if r < 0.05 and frc in (F(1, 2), F(1, 4), F(3, 4)):
            form = "slash"
        elif r < 0.09 and frc == F(1, 2) and v > 1:
            form = "mixed"
        elif r < 0.55:
            form = "digits"
        else:
            form = "words"
    return {"v": v, "u": u, "form": form}


def pick_ang(rng, ctx, pool=None):
    asr = ctx["ch"] == "asr"
    if pool is None:
        if ctx["persona"] == "surveyor" and rng.random() < 0.6:
            v = rng.choice(SURV_ANGLES)
        else:
            v = F(rng.choice(ANGLES))
    else:
        v = F(rng.choice(pool))
    form = "words" if asr else ("digits" if rng.random() < 0.55 else "words")
    return {"v": v, "u": "deg", "form": form}


# ----------------------------------------------------------------------------------------------
# Settings and speakers
# ----------------------------------------------------------------------------------------------
SETTINGS = {
    "art_gallery_opening": {
        "L": ["bronze sculpture", "drinks table", "big abstract canvas", "ticket desk",
              "photo wall", "champagne tower", "coat check", "marble pedestal"],
        "WHO": ["the artist", "the curator", "the waiter with the canapés",
                "my friend in the red dress", "the photographer"],
        "remark": ["Mind the champagne glasses.", "Careful near the sculptures.",
                   "Lovely crowd tonight.", "Quite the opening, isn't it?"],
        "story": ["Oh, your grandfather loved paintings like these, dear, he had such an eye for colour.",
                  "Goodness, in my youth an opening like this meant gloves and hats, and we thought ourselves very grand."],
    },
    "vineyard": {
        "L": ["row of wine barrels", "tractor", "pile of picking crates", "tasting tent", "water trough",
              "old wine press", "stack of crates"],
        "WHO": ["the winemaker", "the picker in the straw hat", "the foreman", "the sommelier"],
        "remark": ["Mind the vines.", "Watch the grapes.", "Lovely harvest weather.",
                   "The soil is soft today."],
        "story": ["My father kept vines like these, and oh, the smell of the grapes at harvest time.",
                  "We picked grapes as children, dear, and ate more than we picked."],
    },
    "car_repair_workshop": {
        "L": ["hydraulic lift", "tyre rack", "red toolbox", "oil drum", "parts washer",
              "workbench", "spray booth"],
        "WHO": ["the mechanic", "the apprentice", "the customer in overalls", "the foreman"],
        "remark": ["Mind the oil on the floor.", "Watch the air hoses.",
                   "Careful, the compressor is loud."],
        "story": ["Your grandad fixed every car we ever owned himself, with grease to his elbows.",
                  "I learned to change a tyre before I learned to cook, you know."],
    },
    "cruise_ship_corridor": {
        "L": ["cabin door", "lifeboat muster sign", "fire hose cabinet", "elevator",
              "ice machine", "porthole", "housekeeping cart"],
        "WHO": ["the steward", "the purser", "the cabin attendant", "the passenger in the sun hat"],
        "remark": ["The sea is choppy today.", "Mind the trays.",
                   "Quiet, passengers are sleeping."],
        "story": ["We had a voyage like this for our anniversary, and I was seasick the whole week, dear.",
                  "Your grandfather proposed on a ship just like this, under the stars."],
    },
    "university_library_basement": {
        "L": ["microfiche reader", "archive shelving", "photocopier", "map cabinet",
              "book trolley", "boiler room door", "study carrel"],
        "WHO": ["the librarian", "the archivist", "the student with the laptop",
                "the security guard"],
        "remark": ["Quiet, please.", "Mind the dust.", "It is stuffy in the stacks."],
        "story": ["I spent my courting days in a library like this, among the dusty old atlases.",
                  "Oh, the smell of old books, dear, it reminds me of my schooldays."],
    },
    "recycling_centre": {
        "L": ["glass bin", "paper baler", "cardboard skip", "compactor", "battery collection box",
              "weighbridge", "green container"],
        "WHO": ["the attendant", "the lorry driver", "the volunteer in the yellow vest"],
        "remark": ["Watch the broken glass.", "Mind the forklift.", "Smells awful today."],
        "story": ["In my day we mended things rather than throwing them out.",
                  "We kept every jam jar, you know, your grandfather used them for screws."],
    },
    "yoga_studio": {
        "L": ["mat stack", "water cooler", "mirror wall", "bolster pile", "gong",
              "window bench", "incense stand"],
        "WHO": ["the instructor", "the receptionist", "the student on the purple mat"],
        "remark": ["Namaste.", "Breathe.", "Keep your voice low, class is on."],
        "story": ["I took up yoga after my hip operation, and my goodness, the stretching!",
                  "When I was a girl we called this keeping fit, dear."],
    },
}
SETTING_NAMES = list(SETTINGS)

PERSONAS = ["coach", "surgeon", "grandparent", "teen", "phone", "nonnative", "surveyor",
            "landmarker", "nightshift", "dj", "host", "child"]
PERSONA_LABEL = {
    "coach": "sports coach", "surgeon": "surgeon giving crisp orders",
    "grandparent": "grandparent telling a story", "teen": "sarcastic teenager",
    "phone": "person on the phone with someone else", "nonnative": "non-native speaker translating word by word",
    "surveyor": "surveyor using precise decimals", "landmarker": "landmark and people's-positions giver",
    "nightshift": "tired night-shift worker", "dj": "DJ", "host": "formal event host",
    "child": "small child",
}
PERSONA_STYLES = {
    "coach": ["coach", "coach", "casual", "plain"], "surgeon": ["terse"],
    "grandparent": ["plain", "formal"], "teen": ["casual", "plain"],
    "phone": ["plain", "casual"], "nonnative": ["nn"], "surveyor": ["tech", "tech", "plain"],
    "landmarker": ["plain"], "nightshift": ["casual", "plain"], "dj": ["dj", "dj", "casual"],
    "host": ["formal", "plain"], "child": ["casual", "plain"],
}
GOAL_STYLE = {"coach": "coach", "surgeon": "terse", "grandparent": "gran", "teen": "casual",
              "phone": "plain", "nonnative": "nn", "surveyor": "tech", "landmarker": "landmark",
              "nightshift": "casual", "dj": "dj", "host": "formal", "child": "child"}
PREFIX = {
    "coach": ["Okay, team!", "Listen in!", "On my whistle!", "Eyes on me!", "Big effort now!",
              "Drill time!"],
    "surgeon": ["Robot.", "Next.", "Attention."],
    "grandparent": [],
    "teen": ["ugh, fine.", "wow ok.", "seriously?", "whatever.", "omg.", "k so"],
    "phone": ["Yeah, yeah, I hear you, Sam. Robot,", "Mm-hmm, totally. Robot:",
              "Hang on, Priya, talking to the robot.", "Yes, Mum, I know. Robot,"],
    "nonnative": ["Excuse me, robot.", "Hello robot, please listen.", "Robot, I ask you:"],
    "surveyor": ["Station set.", "Reading confirmed.", "Copy.", "Mark."],
    "landmarker": [],
    "nightshift": ["Long night.", "Hnngh. Okay.", "Is it morning yet?", "Coffee first... fine."],
    "dj": ["Yo yo yo!", "Make some noise!", "DJ in the house!", "Bass check!"],
    "host": ["Ladies and gentlemen, a moment.", "Welcome, everyone.", "If I may,", "Excuse me, robot."],
    "child": ["robot robot!", "hey robot!!", "look mummy!", "i'm the boss now!"],
}
SUFFIX = {
    "coach": ["Beautiful!", "Good work!", "Attaboy!", "You got this!", "Great energy!", "Keep it tight!"],
    "surgeon": ["Now.", "Thank you.", "Good.", "Clean."],
    "grandparent": ["Thank you, dear.", "Good robot.", "Lovely, just lovely.", "Bless you."],
    "teen": ["happy now?", "not that hard.", "literally so easy.", "genius."],
    "phone": ["Anyway, Sam, as I was saying.", "Yeah, I'm still listening, Priya.",
              "Okay Mum, love you.", "Where were we, Sam?"],
    "nonnative": ["Thank you very much.", "Is good.", "Please, thank you."],
    "surveyor": ["Copy that.", "Log it.", "Confirm on arrival."],
    "landmarker": ["You can't miss it.", "Thanks!"],
    "nightshift": ["After this I'm sleeping.", "I need a nap.", "Whatever, good enough."],
    "dj": ["Whoo!", "Let's get it!", "Feel the beat!", "Everybody scream!"],
    "host": ["Thank you kindly.", "Much obliged.", "Splendid."],
    "child": ["pleeeease!", "wheee!", "that's an order!", "yay!"],
}
WRAPPERS = {
    "grandparent": [("would you", ", dear?"), ("be a love and", "."), ("could you", " for me, sweetheart?"),
                    ("", ", my dear.")],
    "host": [("would you kindly", "?"), ("if you would,", "."), ("", ", if you please.")],
    "nonnative": [("please,", "."), ("", ", please.")],
}
END_PUNCT = {"coach": "!", "dj": "!", "child": "!", "teen": ""}
LOWER = {"teen", "child"}
TYPO_PERSONAS = {"teen", "nightshift", "child"}

# ----------------------------------------------------------------------------------------------
# Templates (fragments: lower case start, no final punctuation)
# ----------------------------------------------------------------------------------------------
T = {
    "fwd": {
        "plain": ["move forward {D}", "go forward {D}", "drive forward {D}", "go straight ahead {D}",
                  "move {D} forward", "roll forward {D}", "go forwards {D}", "travel {D} straight ahead",
                  "move ahead {D}", "drive {D} straight on"],
        "casual": ["just go forward {D}", "scoot forward {D}", "go {D} forward", "roll ahead {D}",
                   "go like {D} forward"],
        "terse": ["forward {D}", "advance {D}", "{D} forward", "ahead, {D}", "straight ahead {D}"],
        "tech": ["advance {D} on the current heading", "proceed {D} forward", "translate {D} forward",
                 "move {D} along your current heading", "proceed straight ahead for {D}"],
        "formal": ["kindly proceed {D} forward", "please move forward {D}", "advance {D}, if you would"],
        "nn": ["go to front {D}", "you go forward {D}", "move to the front {D}",
               "go in the front direction {D}", "{D} to front you go", "make forward {D}"],
        "dj": ["roll it forward {D}", "bring it forward {D}", "slide forward {D}", "cruise forward {D}"],
        "coach": ["drive forward {D}", "push forward {D}", "sprint {D} straight ahead",
                  "charge forward {D}", "hustle forward {D}"],
    },
    "fwd0": {
        "plain": ["move forward", "go forward", "drive forward", "go straight ahead", "roll forward",
                  "move ahead"],
        "casual": ["just go forward", "scoot forward"],
        "terse": ["forward", "advance"],
        "tech": ["advance on the current heading"],
        "formal": ["kindly move forward"],
        "nn": ["go to front", "you move forward"],
        "dj": ["roll it forward"],
        "coach": ["drive forward", "charge forward"],
    },
    "fwdX": {
        "plain": ["move {D}", "go {D}", "drive {D}", "travel {D}"],
        "nn": ["you move {D}"],
        "tech": ["proceed {D}"],
    },
    "back": {
        "plain": ["go back {D}", "move back {D}", "back up {D}", "reverse {D}", "move backward {D}",
                  "move {D} backwards", "go backwards {D}", "back up {D} without turning"],
        "casual": ["back it up {D}", "scoot back {D}", "reverse like {D}", "just back up {D}"],
        "terse": ["back {D}", "reverse, {D}", "{D} back"],
        "tech": ["reverse {D} along the current heading", "back up {D}, heading unchanged",
                 "reverse {D} without turning"],
        "formal": ["kindly reverse {D}", "please move back {D}", "back up {D}, if you would"],
        "nn": ["go to back {D}", "you make backward {D}", "move {D} in the back direction",
               "to back you go {D}"],
        "dj": ["rewind it back {D}", "bring it back {D}", "slide back {D}"],
        "coach": ["backpedal {D}", "back up {D}, quick", "drop back {D}"],
    },
    "back0": {
        "plain": ["go back", "back up", "reverse", "move backwards", "move back"],
        "casual": ["back it up", "scoot back"],
        "terse": ["back", "reverse"],
        "tech": ["reverse on the current heading"],
        "formal": ["kindly back up"],
        "nn": ["go to back", "you go backward"],
        "dj": ["bring it back"],
        "coach": ["backpedal", "drop back"],
    },
    "lat": {
        "plain": ["move {D} to the {S}", "go {S} {D}", "go {D} to your {S}", "head {S} {D}",
                  "move {S} {D}", "go to the {S} for {D}", "move {D} {S}", "travel {D} to the {S}",
                  "head {D} over to your {S}"],
        "casual": ["go {S} like {D}", "scoot {S} {D}", "just go {D} to the {S}", "hop {D} to the {S}"],
        "terse": ["{S}, {D}", "{S} {D}", "go {S}, {D}"],
        "tech": ["move {D} to the {S}", "relocate {D} to your {S}", "displace {D} to the {S}"],
        "formal": ["kindly move {D} to your {S}", "please go {D} to the {S}", "proceed {D} to your {S}"],
        "nn": ["go to the {S} side {D}", "you move {D} in {S} direction", "to {S} you go {D}",
               "go {D} on the {S} side"],
        "dj": ["slide to the {S} {D}", "slide {D} to the {S}", "take it {D} to the {S}"],
        "coach": ["cut {S} {D}", "break {S} {D}", "shuffle {D} to your {S}"],
    },
    "lat0": {
        "plain": ["go {S}", "move {S}", "move to the {S}", "head {S}", "go to your {S}"],
        "casual": ["just go {S}"],
        "terse": ["go {S}"],
        "tech": ["move to the {S}"],
        "formal": ["kindly move to your {S}"],
        "nn": ["go to {S} side", "you move to the {S}"],
        "dj": ["slide to the {S}", "take it to the {S}"],
        "coach": ["cut {S}", "break {S}"],
    },
    "diag": {
        "plain": ["go forward-{S} {D}", "head diagonally forward-{S} for {D}",
                  "go {D} diagonally to the front {S}", "move {D} forward-{S} on the diagonal",
                  "cut diagonally forward to the {S}, {D}", "move diagonally forward {S} {D}"],
        "terse": ["forward-{S}, {D}", "diagonal forward-{S}, {D}"],
        "tech": ["proceed {D} on the forward-{S} diagonal", "advance {D} diagonally forward-{S}"],
        "nn": ["go diagonal to front-{S} {D}", "you go {D} in diagonal to front {S}"],
        "casual": ["go diagonal forward-{S} like {D}"],
        "dj": ["slide diagonal forward-{S}, {D}"],
        "coach": ["cut diagonally forward-{S} {D}"],
        "formal": ["kindly proceed {D} diagonally forward to your {S}"],
    },
    "diagA": {
        "plain": ["head off {A} to the {S} of straight ahead for {D}", "go {D} at {A} to your {S}",
                  "move {D} forward on a line {A} to the {S}", "travel {D} diagonally, {A} off to the {S}"],
        "tech": ["proceed {D} on a bearing {A} {S} of your heading",
                 "advance {D} along a line {A} to the {S}"],
        "terse": ["{D} at {A} {S}"],
        "nn": ["go {D} in direction {A} to the {S}"],
    },
    "turn0": {
        "plain": ["turn {S}", "turn to your {S}", "make a {S} turn", "turn to the {S}", "face {S}"],
        "casual": ["hang a {S}", "just turn {S}", "turn {S} already"],
        "terse": ["turn {S}", "{S} turn", "rotate {S}"],
        "tech": ["rotate {CW}", "rotate to the {S}"],
        "formal": ["kindly turn to your {S}", "please turn {S}"],
        "nn": ["make the turn to {S} side", "you turn on the {S}", "turn yourself to the {S}"],
        "dj": ["swing to the {S}", "twist it to the {S}"],
        "coach": ["pivot {S}", "pivot to your {S}"],
    },
    "turnA": {
        "plain": ["turn {S} {A}", "turn {A} to the {S}", "rotate {A} to your {S}", "turn {S} by {A}",
                  "rotate {CW} {A}", "turn {A} {CW}"],
        "casual": ["turn like {A} {S}", "rotate {S} {A}"],
        "terse": ["rotate {S} {A}", "{S} {A}", "turn {A} {S}"],
        "tech": ["yaw {S} {A}", "rotate {A} {CW}", "rotate {CW} through {A}", "adjust heading {A} {CW}"],
        "formal": ["kindly turn {A} to your {S}", "please rotate {CW} by {A}"],
        "nn": ["turn you {A} to {S} side", "make rotation of {A} to the {S}", "you turn {A} on the {S}"],
        "dj": ["spin it {CW} {A}", "spin {A} to the {S}", "twist {A} to the {S}"],
        "coach": ["pivot {A} to your {S}", "pivot {S}, {A}"],
    },
    "around": {
        "plain": ["turn around", "do a u-turn", "turn all the way around", "face the other way",
                  "turn round", "turn yourself around"],
        "casual": ["just turn around", "flip around", "pull a u-turn"],
        "terse": ["about-face", "turn around", "u-turn"],
        "tech": ["execute a u-turn in place"],
        "formal": ["kindly turn around", "please face the other way"],
        "nn": ["you turn around yourself", "make a u-turn", "turn to the other way completely"],
        "dj": ["turn it all the way around", "u-turn, baby"],
        "coach": ["about-face", "turn around, sharp"],
    },
    "around180": {
        "plain": ["turn {A}", "rotate {A}"],
        "tech": ["rotate {A}", "turn through {A}"],
        "terse": ["rotate {A}"],
        "nn": ["make rotation of {A}"],
    },
    "slight": {
        "plain": ["turn slightly {S}", "turn a bit to the {S}", "rotate a little to the {S}",
                  "turn a touch to the {S}", "a bit to the {S}", "just a little to the {S}",
                  "angle yourself slightly {S}", "turn just a tad {S}"],
        "casual": ["turn a smidge {S}", "like a tiny bit {S}", "turn {S} a tiny bit"],
        "terse": ["slightly {S}", "a touch {S}", "rotate {S}, a hair"],
        "tech": ["rotate marginally {CW}", "adjust heading slightly {S}"],
        "formal": ["kindly turn ever so slightly to your {S}"],
        "nn": ["turn only a little bit to {S}", "rotate small bit on the {S} side"],
        "dj": ["twist a touch to the {S}", "swing it a little to the {S}"],
        "coach": ["pivot a little {S}", "turn a hair to your {S}"],
    },
    "side": {
        "plain": ["shift a smidge to the {S}", "move a bit to the {S}", "scoot a little to the {S}",
                  "step a touch to the {S}", "nudge a bit {S}", "edge a little to the {S}",
                  "slide a tad to the {S}", "budge a little to your {S}"],
        "casual": ["scoot over a tad to the {S}", "move like a tiny bit {S}"],
        "terse": ["shift {S}, a touch"],
        "tech": ["shift marginally to the {S}"],
        "formal": ["kindly shift a little to your {S}"],
        "nn": ["move a little bit to {S} side"],
        "dj": ["slide a little to the {S}"],
        "coach": ["shuffle a bit to your {S}"],
    },
    "small_f": {
        "plain": ["move forward a little", "go a bit further ahead", "creep forward a touch",
                  "move a little further forward", "edge forward a bit", "nudge forward a tad",
                  "go forward just a bit"],
        "casual": ["scoot forward a smidge", "like a tiny bit forward"],
        "terse": ["forward, a touch", "ahead a hair"],
        "tech": ["advance ahead a small increment"],
        "formal": ["kindly ease forward a little"],
        "nn": ["go to front only a little bit", "make small move to front"],
        "dj": ["roll it forward a little"],
        "coach": ["creep forward a touch"],
    },
    "small_b": {
        "plain": ["back up a little", "move back a bit", "reverse a touch", "ease back a little",
                  "go back just a bit", "back off a tad"],
        "casual": ["scoot back a smidge"],
        "terse": ["back, a hair", "reverse a touch"],
        "tech": ["reverse a small increment"],
        "formal": ["kindly ease back a little"],
        "nn": ["go to back only a little bit", "make small move to back"],
        "dj": ["bring it back a little"],
        "coach": ["drop back a touch"],
    },
    "stop": {
        "plain": ["stop", "stay where you are", "don't move", "hold your position", "freeze",
                  "stay put", "halt"],
        "casual": ["just stop", "omg stop"],
        "terse": ["hold. Don't move", "stop", "freeze"],
        "tech": ["hold position"],
        "formal": ["kindly stay where you are"],
        "nn": ["please you stop, not moving any more"],
        "dj": ["freeze"],
        "coach": ["hold it", "freeze"],
    },
}
GOAL_T = {
    "plain": ["I'm standing {POS}, {D} away. Come to me", "I am {D} {POS}; come to me",
              "{WHO} is waiting {D} {POS}; go to them", "the {L} is {D} {POS}; go over to it",
              "go to the {L}, it's {D} {POS}", "head for the {L}, {D} {POS}",
              "{WHO} is {D} {POS}. Please go there", "come to me, I'm {D} {POS}"],
    "casual": ["I'm like {D} {POS}, come here", "the {L} is like {D} {POS}, go there",
               "come find me, I'm {D} {POS}", "I'm literally {D} {POS}, come here"],
    "terse": ["to me. {D}, {POS}", "target: the {L}, {D} {POS}. Go", "I'm {D} {POS}. Come"],
    "tech": ["the target is {D} {POS}; proceed to it", "benchmark at {D} {POS}; move onto it",
             "the {L} is {D} {POS}; position yourself on it"],
    "formal": ["{WHO} is {D} {POS}; kindly go to them", "might you join me? I'm {D} {POS}",
               "kindly make your way to the {L}, {D} {POS}"],
    "nn": ["my friend, he stands {D} {POS}. Go to him", "the {L} is {D} {POS}, you go to it",
           "I am {POS}, {D}. Come to me"],
    "dj": ["your fans are {D} {POS}, go say hi", "the bar is {D} {POS}, go get a drink",
           "I'm {D} {POS}, get over here"],
    "coach": ["I'm {D} {POS}, get over here", "the cones are {D} {POS}, get to them",
              "{WHO} is {D} {POS}, go"],
    "landmark": ["{WHO} is by the {L}, {D} {POS}. Go to them",
                 "the {L} is {D} {POS}; I'm standing next to it. Come to me",
                 "see the {L}? It's {D} {POS}. Go there", "I'm next to the {L}, {D} {POS}. Come over"],
    "child": ["I'm hiding {D} {POS}! Come find me", "the {L} is {D} {POS}, go there",
              "I'm {D} {POS}, come get me"],
    "gran": ["I'm sitting {D} {POS}, dear, come over to me", "{WHO} is {D} {POS}; go and say hello"],
}
POS = {
    "ahead": ["ahead of you", "straight ahead", "in front of you", "dead ahead", "directly in front of you"],
    "behind": ["behind you", "directly behind you", "behind your back", "at your back"],
    "left": ["to your left", "on your left", "off to your left", "on your left-hand side"],
    "right": ["to your right", "on your right", "off to your right", "on your right-hand side"],
    "fl": ["diagonally ahead to your left", "diagonally in front of you on the left"],
    "fr": ["diagonally ahead to your right", "diagonally in front of you on the right"],
}
POS_NN = {
    "ahead": ["in front of you", "to the front of you"], "behind": ["behind of you", "in back of you"],
    "left": ["on your left side"], "right": ["on your right side"],
    "fl": ["in diagonal in front of you on the left side"], "fr": ["in diagonal in front of you on the right side"],
}
LAND_TAIL = [", toward the {L}", ", past the {L}", ", by the {L}", " toward the {L}"]
CONN_TYPED = [", then", " and then", " and", ", and after that", ". Then", ". Next,", "; then",
              " — then", ", next", " then"]
CONN_NN = [" and after", ", after this", " and then", ", then after"]
CONN_TERSE = [".", ". Then", ", then"]
CONN_ASR = ["and then", "then", "and", "and uh", "after that", "then uh", "and then um"]
FIX_NUM_TYPED = ["— no, sorry,", ", no,", "... I mean", ", no wait, make that", ", actually",
                 " — correction:", ", sorry, make that", ", oops,"]
FIX_NUM_NN = [", ah no, I want to say", ", no, I mean", ", sorry, is"]
FIX_NUM_ASR = ["no wait", "i mean", "no no", "sorry i mean", "actually make that", "no sorry"]
FIX_WHOLE_TYPED = [" — actually, scratch that:", ". No wait, forget that,", "... actually no,",
                   " — sorry, I mean,"]
FIX_WHOLE_ASR = ["actually scratch that", "no wait forget that", "actually no"]
FIX_STOP_TYPED = [" — no, wait,", "... no no,", ", actually,"]
FIX_STOP_ASR = ["no wait", "no no no", "actually"]
FILLERS = ["uh", "um", "uh", "so", "okay", "like", "er", "hmm", "you know"]
CONTRACTIONS = [("isn't it", "is it not"), ("i'm", "i am"), ("it's", "it is"), ("don't", "do not"), ("you're", "you are"),
                ("that's", "that is"), ("can't", "cannot"), ("i'll", "i will"), ("let's", "let us"),
                ("isn't", "is not"), ("é", "e")]
TYPOS = [("forward", ["forwrd", "foward"]), ("right", ["rigth"]), ("left", ["lfet"]),
         ("metres", ["metrs"]), ("turn", ["trun"]), ("around", ["arround"]), ("back", ["bakc"])]


# ----------------------------------------------------------------------------------------------
# Structure generation
# ----------------------------------------------------------------------------------------------
def part(d, **kw):
    p = {"d": d, "side": 0, "dist": None, "ang": None, "goal": None, "sdir": 0, "var": None}
    p.update(kw)
    return p


def mk_move(d, rng, ctx, lo, hi, nodist=False, nodir=False):
    side = {"left": 1, "right": -1}.get(d, 0)
    dist = None if nodist else pick_dist(rng, lo, hi, ctx)
    return part(d, side=side, dist=dist, var="nodir" if nodir else None)


def mk_turn(rng, ctx, with_angle):
    return part("turn", side=rng.choice([1, -1]), ang=pick_ang(rng, ctx) if with_angle else None)


def mk_diag(rng, ctx, with_angle, lo=0.5, hi=5):
    ang = pick_ang(rng, ctx, DIAG_ANGLES) if with_angle else None
    return part("diag", side=rng.choice([1, -1]), dist=pick_dist(rng, lo, hi, ctx, False), ang=ang)


def mk_around(rng, ctx):
    if rng.random() < (0.5 if ctx["persona"] == "surveyor" else 0.1):
        return part("around", ang={"v": F(180), "u": "deg",
                                   "form": "words" if ctx["ch"] == "asr" or rng.random() < 0.4 else "digits"})
    return part("around")


def mk_goal(rng, ctx, g, lo=0.5, hi=10):
    side = {"left": 1, "right": -1, "fl": 1, "fr": -1}.get(g, 0)
    return part("goal", goal=g, side=side, dist=pick_dist(rng, lo, hi, ctx, True))


def mk_seq_part(rng, ctx, prev):
    while True:
        r = rng.random()
        if r < 0.28:
            p = mk_move("fwd", rng, ctx, 0.3, 5)
        elif r < 0.35:
            p = mk_move("back", rng, ctx, 0.3, 4)
        elif r < 0.47:
            p = mk_move("left", rng, ctx, 0.3, 5)
        elif r < 0.59:
            p = mk_move("right", rng, ctx, 0.3, 5)
        elif r < 0.64:
            p = mk_move(rng.choice(["fwd", "back", "left", "right"]), rng, ctx, 0, 0, nodist=True)
        elif r < 0.76:
            p = mk_turn(rng, ctx, False)
        elif r < 0.85:
            p = mk_turn(rng, ctx, True)
        elif r < 0.89:
            p = mk_around(rng, ctx)
        elif r < 0.93:
            p = part("slight", side=rng.choice([1, -1]))
        elif r < 0.96:
            p = part("small", sdir=rng.choice([1, 1, -1]))
        else:
            p = mk_diag(rng, ctx, rng.random() < 0.3, 0.5, 4)
        rot_only = p["d"] in ("turn", "around", "slight")
        if prev is not None and rot_only and prev["d"] in ("turn", "around", "slight"):
            continue
        return p


def translates(p):
    return p["d"] in ("fwd", "back", "left", "right", "diag", "small", "goal")


def make_structure(kind, sub, rng, ctx):
    """Returns (parts, abandoned, change)."""
    if kind in ("forward", "backward", "left", "right"):
        d = {"forward": "fwd", "backward": "back", "left": "left", "right": "right"}[kind]
        if sub == "nodist":
            return [mk_move(d, rng, ctx, 0, 0, nodist=True)], [], None
        if sub == "nodir":
            return [mk_move(d, rng, ctx, 0.3, 5.9, nodir=True)], [], None
        if isinstance(sub, tuple):  # a fixed quantity, so that every unit spelling occurs
            _, u, v, form = sub
            return [part(d, side={"left": 1, "right": -1}.get(d, 0),
                         dist={"v": F(v), "u": u, "form": form})], [], None
        return [mk_move(d, rng, ctx, 0.1, 5.9)], [], None
    if kind == "long_move":
        return [mk_move(sub, rng, ctx, 6, 12)], [], None
    if kind == "diagonal":
        return [mk_diag(rng, ctx, sub == "angle")], [], None
    if kind == "turn":
        return [mk_turn(rng, ctx, sub == "angle")], [], None
    if kind == "slight_turn":
        return [part("slight", side=rng.choice([1, -1]))], [], None
    if kind == "side_amount":
        return [part("side", side=rng.choice([1, -1]))], [], None
    if kind == "small_move":
        return [part("small", sdir=1 if sub == "f" else -1)], [], None
    if kind == "turn_around":
        return [mk_around(rng, ctx)], [], None
    if kind == "stop":
        return [part("stop")], [], None
    if kind == "implicit_goal":
        return [mk_goal(rng, ctx, sub)], [], None
    if kind in ("sequence2", "sequence3"):
        n = 2 if kind == "sequence2" else 3
        while True:
            ps, prev = [], None
            for _ in range(n):
                prev = mk_seq_part(rng, ctx, prev)
                ps.append(prev)
            if any(translates(p) for p in ps):
                return ps, [], None
    if kind == "correction":
        if sub == "num":
            c = rng.random()
            if c < 0.5:
                ab = mk_move(rng.choice(["fwd", "back", "left", "right"]), rng, ctx, 0.3, 6)
            elif c < 0.75:
                ab = mk_turn(rng, ctx, True)
            else:
                ab = mk_goal(rng, ctx, rng.choice(["ahead", "behind", "left", "right"]), 0.5, 6)
            fin = dict(ab)
            key = "ang" if ab["d"] == "turn" else "dist"
            while True:
                if key == "ang":
                    q = pick_ang(rng, ctx)
                else:
                    q = pick_dist(rng, 0.3, 6, ctx, False)
                    q["u"] = ab["dist"]["u"] if rng.random() < 0.7 else q["u"]
                    if q["u"] != ab["dist"]["u"] or not (F("0.1") <= metric(q) <= 12):
                        continue
                if q["v"] != ab[key]["v"] and (key == "ang" or q["v"] in CAND[q["u"]] or
                                               q["v"] in SURV_M + SURV_CM):
                    break
            fin[key] = q
            return [fin], [ab], "num"
        if sub == "dir":
            c = rng.random()
            if c < 0.4:
                d = rng.choice(["left", "right"])
                ab = mk_move(d, rng, ctx, 0.3, 5)
                fin = dict(ab, d="right" if d == "left" else "left", side=-ab["side"])
            elif c < 0.55:
                d = rng.choice(["fwd", "back"])
                ab = mk_move(d, rng, ctx, 0.3, 5)
                fin = dict(ab, d="back" if d == "fwd" else "fwd")
            elif c < 0.8:
                ab = mk_turn(rng, ctx, rng.random() < 0.5)
                fin = dict(ab, side=-ab["side"])
            else:
                g = rng.choice(["left", "right"])
                ab = mk_goal(rng, ctx, g, 0.5, 6)
                fin = dict(ab, goal="right" if g == "left" else "left", side=-ab["side"])
            return [fin], [ab], "dir"
        if sub == "unit":
            d = rng.choice(["fwd", "back", "left", "right"])
            while True:
                ab = mk_move(d, rng, ctx, 0.3, 5)
                q = ab["dist"]
                if q["form"] == "vague":
                    continue
                u2 = rng.choice([u for u in ("m", "ft", "yd", "cm") if u != q["u"]])
                q2 = dict(q, u=u2)
                if F("0.1") <= metric(q2) <= 12 and q["v"] == int(q["v"]):
                    break
            fin = dict(ab, dist=q2)
            return [fin], [ab], "unit"
        if sub == "whole":
            opts = [lambda: mk_move(rng.choice(["fwd", "back", "left", "right"]), rng, ctx, 0.3, 5),
                    lambda: mk_turn(rng, ctx, rng.random() < 0.5), lambda: mk_around(rng, ctx),
                    lambda: mk_diag(rng, ctx, False)]
            ab = rng.choice(opts)()
            while True:
                fin = rng.choice(opts)()
                if fin["d"] != ab["d"]:
                    break
            return [fin], [ab], "whole"
        if sub == "tostop":
            ab = mk_move(rng.choice(["fwd", "back", "left", "right"]), rng, ctx, 0.3, 5)
            return [part("stop")], [ab], "tostop"
    raise ValueError((kind, sub))


# ----------------------------------------------------------------------------------------------
# Wording
# ----------------------------------------------------------------------------------------------
def side_word(s):
    return "left" if s > 0 else "right"


def cw_word(s, rng, asr):
    if s < 0:
        return "clockwise"
    return rng.choice(["counterclockwise", "counter clockwise"] if asr else
                      ["counter-clockwise", "anticlockwise", "counterclockwise"])


def tpl_key(p):
    d = p["d"]
    if d == "fwd":
        return "fwd0" if p["dist"] is None else ("fwdX" if p["var"] == "nodir" else "fwd")
    if d == "back":
        return "back0" if p["dist"] is None else "back"
    if d in ("left", "right"):
        return "lat0" if p["dist"] is None else "lat"
    if d == "diag":
        return "diagA" if p["ang"] else "diag"
    if d == "turn":
        return "turnA" if p["ang"] else "turn0"
    if d == "around":
        return "around180" if p["ang"] else "around"
    if d == "small":
        return "small_f" if p["sdir"] > 0 else "small_b"
    return d


def render_part(p, ctx, rng):
    asr = ctx["ch"] == "asr"
    persona = ctx["persona"]
    st = SETTINGS[ctx["setting"]]
    spell = ctx["spell"]
    if p["d"] == "goal":
        gs = GOAL_STYLE[persona]
        t = rng.choice(GOAL_T[gs])
        posl = POS_NN if persona == "nonnative" else POS
        s = t.replace("{POS}", rng.choice(posl[p["goal"]]))
        s = s.replace("{WHO}", rng.choice(st["WHO"])).replace("{L}", ctx["L"])
        s = s.replace("{D}", say_dist(p["dist"], rng, asr, spell))
        return s
    style = rng.choice(PERSONA_STYLES[persona])
    bank = T[tpl_key(p)]
    t = rng.choice(bank.get(style) or bank["plain"])
    s = t
    if "{D}" in s:
        s = s.replace("{D}", say_dist(p["dist"], rng, asr, spell))
    if "{A}" in s:
        s = s.replace("{A}", say_ang(p["ang"], rng, asr))
    if "{CW}" in s:
        s = s.replace("{CW}", cw_word(p["side"], rng, asr))
    if "{S}" in s:
        s = s.replace("{S}", side_word(p["side"]))
    if persona == "landmarker" and p["d"] not in ("stop",) and rng.random() < 0.6:
        s += rng.choice(LAND_TAIL).replace("{L}", ctx["L"] if rng.random() < 0.5 else rng.choice(st["L"]))
    return s


def render_fix(fin, ab, change, ctx, rng):
    asr = ctx["ch"] == "asr"
    nn = ctx["persona"] == "nonnative"
    if change in ("num", "unit"):
        m = rng.choice(FIX_NUM_ASR if asr else (FIX_NUM_NN if nn else FIX_NUM_TYPED))
        q = fin["ang"] if fin["d"] == "turn" and change == "num" else fin["dist"]
        val = say_ang(q, rng, asr) if q["u"] == "deg" else say_dist(q, rng, asr, ctx["spell"])
        return m + " " + val
    if change == "dir":
        m = rng.choice(FIX_NUM_ASR if asr else (FIX_NUM_NN if nn else FIX_NUM_TYPED))
        d = fin["d"]
        if d in ("left", "right"):
            w = rng.choice(["to the {S}", "{S}", "to your {S}"])
        elif d == "fwd":
            w = rng.choice(["forward", "forwards"])
        elif d == "back":
            w = rng.choice(["back", "backwards"])
        elif d == "turn":
            w = rng.choice(["{S}", "turn {S}"])
        else:
            w = rng.choice(["to your {S}", "on your {S}"])
        return m + " " + w.replace("{S}", side_word(fin["side"]))
    if change == "whole":
        m = rng.choice(FIX_WHOLE_ASR if asr else FIX_WHOLE_TYPED)
        return m + " " + render_part(fin, ctx, rng)
    if change == "tostop":
        m = rng.choice(FIX_STOP_ASR if asr else FIX_STOP_TYPED)
        return m + " " + rng.choice(["stop", "stay where you are", "don't move", "hold your position"])
    raise ValueError(change)


def asr_clean(s):
    s = s.lower().replace("’", "'")
    s = " " + s + " "
    for a, b in CONTRACTIONS:
        s = s.replace(a, b)
    s = s.replace("°", " degrees")
    s = re.sub(r"[-—–]", " ", s)
    s = re.sub(r"[^\w\s]", " ", s)
    return re.sub(r"\s+", " ", s).strip()


def sub_word(s, a, b):
    return re.sub(r"\b%s\b" % re.escape(a), b, s, count=1)


ASR_HOMOPHONES = [("right", "write", 0.3), ("right", "rite", 0.08), ("turn", "tern", 0.1),
                  ("forward", "foreword", 0.12), ("feet", "feat", 0.35), ("ahead", "a head", 0.2),
                  ("two meters", "to meters", 0.3), ("two feet", "too feet", 0.3),
                  ("four meters", "for meters", 0.3), ("four yards", "for yards", 0.3)]
G_NUMWORDS = set(G_ONES) | set(G_TENS.values()) | {"hundred", "thousand", "point", "and", "a"}


def homophone_ok(s, a):
    """A number homophone only where the number word stands alone (not 'twenty two', 'point two')."""
    m = re.search(r"\b%s\b" % a, s)
    if not m:
        return False
    if " " not in a:
        return True
    before = s[:m.start()].split()
    return not before or before[-1] not in G_NUMWORDS


def assemble(segs, ctx):
    """segs: list of [role, idx, text]. Returns final text and the per-segment texts."""
    out = []
    for role, idx, text in segs:
        if text.strip():
            out.append([role, idx, text.strip()])
    text = " ".join(t for _, _, t in out)
    text = re.sub(r"\s+([,.;:!?])", r"\1", text)
    text = re.sub(r"\s+", " ", text).strip()
    if ctx["ch"] != "asr" and ctx["persona"] not in LOWER:
        text = text[0].upper() + text[1:]
        text = re.sub(r"([.!?:] )([a-z])", lambda m: m.group(1) + m.group(2).upper(), text)
    return text, out


def build_row(kind, sub, persona, setting, ch, rng, seen):
    for attempt in range(200):
        ctx = {"persona": persona, "setting": setting, "ch": ch,
               "spell": "us" if ch == "asr" else ("uk" if isinstance(sub, tuple) else rng.choice(["uk", "us"])),
               "L": rng.choice(SETTINGS[setting]["L"])}
        parts, abandoned, change = make_structure(kind, sub, rng, ctx)
        asr = ch == "asr"
        core = []
        if abandoned:
            core.append(["ab", 0, render_part(abandoned[0], ctx, rng)])
            core.append(["fix", 0, render_fix(parts[0], abandoned[0], change, ctx, rng)])
        else:
            for i, p in enumerate(parts):
                if i > 0:
                    if asr:
                        c = rng.choice(CONN_ASR)
                    elif persona == "nonnative":
                        c = rng.choice(CONN_NN)
                    elif persona == "surgeon":
                        c = rng.choice(CONN_TERSE)
                    else:
                        c = rng.choice(CONN_TYPED)
                    core.append(["conn", None, c])
                core.append(["part", i, render_part(p, ctx, rng)])
        segs = []
        st = SETTINGS[setting]
        wrap = None
        if (persona in WRAPPERS and rng.random() < 0.6 and not abandoned
                and parts[0]["d"] != "goal"):
            wrap = rng.choice(WRAPPERS[persona])
        prefixes = [x for x in PREFIX[persona] if not (wrap and wrap[0] and x.endswith(","))]
        if persona == "grandparent" and rng.random() < 0.65:
            segs.append(["frame", None, rng.choice(st["story"])])
        elif persona == "landmarker" and parts[0]["d"] != "goal" and rng.random() < 0.5:
            segs.append(["frame", None, rng.choice(["See the {L}?", "You know the {L}?",
                                                    "Okay, look for the {L}."]).replace("{L}", ctx["L"])])
        elif prefixes and rng.random() < 0.6:
            segs.append(["frame", None, rng.choice(prefixes)])
        if rng.random() < 0.2:
            segs.insert(0, ["frame", None, rng.choice(st["remark"])])
        if wrap and any(re.search(r"if you (would|please)", c[2]) for c in core):
            wrap = None
        if wrap:
            core[0][2] = re.sub(r"^(kindly|please) ", "", core[0][2])
        if wrap and wrap[0]:
            segs.append(["frame", None, wrap[0]])
        segs.extend(core)
        if wrap:
            segs.append(["frame", None, wrap[1]])
        else:
            end = END_PUNCT.get(persona, ".")
            last = segs[-1][2]
            if end and last[-1] not in ".!?":
                segs.append(["frame", None, end])
        if rng.random() < (0.45 if wrap is None else 0.15):
            segs.append(["frame", None, rng.choice(SUFFIX[persona])])
        notes = []
        if asr:
            new = []
            for s in segs:
                t = asr_clean(s[2])
                if not t:
                    continue
                new.append([s[0], s[1], t])
            segs = []
            nfill = rng.choice([0, 1, 1, 2])
            slots = sorted(rng.sample(range(len(new) + 1), min(nfill, len(new) + 1)))
            for j, s in enumerate(new):
                if j in slots:
                    segs.append(["frame", None, rng.choice(FILLERS)])
                segs.append(s)
            if len(new) in slots:
                segs.append(["frame", None, rng.choice(FILLERS)])
            done = False
            for a, b, pr in ASR_HOMOPHONES:
                if done:
                    break
                for s in segs:
                    if s[0] in ("part", "ab", "fix") and homophone_ok(s[2], a) and rng.random() < pr:
                        s[2] = sub_word(s[2], a, b)
                        notes.append("homophone")
                        done = True
                        break
            if rng.random() < 0.08:
                for s in segs:
                    if s[0] in ("part", "ab") and re.search(r"\bthe\b", s[2]):
                        s[2] = sub_word(s[2], "the", "the the")
                        notes.append("repeat")
                        break
        elif persona in TYPO_PERSONAS and rng.random() < 0.35:
            for w, reps in TYPOS:
                hit = [s for s in segs if s[0] in ("part", "ab", "fix") and re.search(r"\b%s\b" % w, s[2])]
                if hit:
                    hit[0][2] = sub_word(hit[0][2], w, rng.choice(reps))
                    notes.append("typo")
                    break
        text, segs = assemble(segs, ctx)
        key = norm_key(text)
        if text in seen or key in seen:
            continue
        seen.add(text)
        seen.add(key)
        return {"kind": kind, "sub": sub, "persona": persona, "setting": setting, "ch": ch,
                "parts": parts, "abandoned": abandoned, "change": change, "segs": segs,
                "text": text, "notes": notes}
    raise RuntimeError("could not make a unique row for %s/%s" % (kind, sub))


def norm_key(text):
    return " ".join(re.sub(r"[^\w\s]", " ", text.lower()).split())


# ----------------------------------------------------------------------------------------------
# Pose computation 1: SE(2) homogeneous matrices from the structure
# ----------------------------------------------------------------------------------------------
def local_pose(p):
    d = p["d"]
    D = float(metric(p["dist"])) if p["dist"] else 1.0
    if d == "fwd":
        return (D, 0.0, 0.0)
    if d == "back":
        return (-D, 0.0, 0.0)
    if d == "left":
        return (0.0, D, 90.0)
    if d == "right":
        return (0.0, -D, -90.0)
    if d == "diag":
        a = p["side"] * (float(p["ang"]["v"]) if p["ang"] else 45.0)
        return (D * math.cos(math.radians(a)), D * math.sin(math.radians(a)), a)
    if d == "turn":
        return (0.0, 0.0, p["side"] * (float(p["ang"]["v"]) if p["ang"] else 90.0))
    if d == "around":
        return (0.0, 0.0, 180.0)
    if d in ("slight", "side"):
        return (0.0, 0.0, p["side"] * 15.0)
    if d == "small":
        return (p["sdir"] * 0.5, 0.0, 0.0)
    if d == "stop":
        return (0.0, 0.0, 0.0)
    if d == "goal":
        g = p["goal"]
        if g == "ahead":
            return (D, 0.0, 0.0)
        if g == "behind":
            return (-D, 0.0, 180.0)
        if g == "left":
            return (0.0, D, 90.0)
        if g == "right":
            return (0.0, -D, -90.0)
        a = 45.0 if g == "fl" else -45.0
        return (D * math.cos(math.radians(a)), D * math.sin(math.radians(a)), a)
    raise ValueError(d)


def se2(x, y, th):
    c, s = math.cos(math.radians(th)), math.sin(math.radians(th))
    return [[c, -s, x], [s, c, y], [0.0, 0.0, 1.0]]


def matmul(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def pose_primary(parts):
    M = se2(0.0, 0.0, 0.0)
    for p in parts:
        M = matmul(M, se2(*local_pose(p)))
    return M[0][2], M[1][2], math.degrees(math.atan2(M[1][0], M[0][0]))


def wrap_deg(t):
    t = math.fmod(t, 360.0)
    if t <= -180.0:
        t += 360.0
    elif t > 180.0:
        t -= 360.0
    return t


def fmt4(v):
    s = "%.4f" % v
    return "0.0000" if s == "-0.0000" else s


def fmt_theta(t):
    s = fmt4(wrap_deg(t))
    return "180.0000" if s == "-180.0000" else s


# ----------------------------------------------------------------------------------------------
# Checker side (written separately from the generator): tokeniser, number parser, lexicon
# ----------------------------------------------------------------------------------------------
C_IN = F(254, 10000)
C_FACTOR = {"m": F(1), "cm": F(1, 100), "in": C_IN, "ft": 12 * C_IN, "yd": 36 * C_IN}
C_UNIT = {"m": "m", "metre": "m", "metres": "m", "meter": "m", "meters": "m",
          "cm": "cm", "centimetre": "cm", "centimetres": "cm", "centimeter": "cm", "centimeters": "cm",
          "ft": "ft", "foot": "ft", "feet": "ft", "inch": "in", "inches": "in",
          "yard": "yd", "yards": "yd", "degree": "deg", "degrees": "deg"}
C_SMALLNUM = {w: i for i, w in enumerate(
    "zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen fifteen "
    "sixteen seventeen eighteen nineteen".split())}
C_TENS = {"twenty": 20, "thirty": 30, "forty": 40, "fifty": 50, "sixty": 60, "seventy": 70,
          "eighty": 80, "ninety": 90}
C_DIGITWORD = dict(C_SMALLNUM)
C_DIGITWORD["oh"] = 0
C_NUMBERISH = set(C_SMALLNUM) | set(C_TENS) | {"hundred", "thousand", "half", "quarter", "quarters",
                                               "couple", "few", "dozen", "point"}
C_HOMO_NUM = {"for": 4, "to": 2, "too": 2, "ate": 8}
C_MAP = {"write": "right", "rite": "right", "tern": "turn", "foreword": "forward", "feat": "feet",
         "forwrd": "forward", "foward": "forward", "rigth": "right", "lfet": "left", "metrs": "metres",
         "trun": "turn", "arround": "around", "bakc": "back"}
C_BIGRAM = {("a", "head"): "ahead", ("u", "turn"): "uturn", ("counter", "clockwise"): "counterclockwise",
            ("anti", "clockwise"): "anticlockwise", ("about", "face"): "aboutface",
            ("other", "way"): "otherway"}
LEFTW = {"left", "counterclockwise", "anticlockwise"}
RIGHTW = {"right", "clockwise"}
BACKW = {"back", "backward", "backwards", "reverse", "behind", "backpedal"}
FWDW = {"forward", "forwards", "ahead", "front", "straight", "onward", "onwards"}
AROUNDW = {"around", "round", "uturn", "aboutface", "otherway"}
SMALLW = {"bit", "little", "slightly", "touch", "tad", "smidge", "hair", "marginally", "small", "tiny"}
TURNV = {"turn", "rotate", "pivot", "yaw", "spin", "face", "angle", "twist", "swing", "heading"}
MOVEV = {"move", "shift", "scoot", "step", "nudge", "edge", "slide", "budge", "shuffle", "go", "drive",
         "roll", "creep", "ease", "head", "advance", "proceed", "travel", "cut", "break", "charge",
         "sprint", "push", "cruise", "bring", "relocate", "translate", "displace", "hop", "hustle",
         "drop", "rewind", "carry", "reverse"}
STOPW = {"stop", "stay", "freeze", "halt", "hold"}
CORRW = {"no", "sorry", "mean", "actually", "wait", "scratch", "correction", "oops", "mistake",
         "forget", "instead"}
FRAME_BAN = (LEFTW | RIGHTW | BACKW | FWDW | AROUNDW | SMALLW | TURNV | MOVEV | STOPW | CORRW |
             {"come", "coming", "went", "walk", "walking", "run", "running", "dance", "jump", "here",
              "there", "away", "toward", "towards", "over", "diagonal", "diagonally", "side", "move",
              "moving", "turning", "going", "then"})
CONN_BAN = FRAME_BAN - {"then"}


def c_tokens(text):
    t = text.lower().replace("’", "'").replace("°", " degrees ")
    t = t.replace("'", "")
    t = re.sub(r"(\d)(cm|m|ft)\b", r"\1 \2", t)
    t = re.sub(r"(?<=\d)\.(?=\d)", "\x01", t)
    t = re.sub(r"(?<=\d)/(?=\d)", "\x02", t)
    t = re.sub(r"[^a-z0-9\x01\x02]+", " ", t)
    toks = [w.replace("\x01", ".").replace("\x02", "/") for w in t.split()]
    toks = [C_MAP.get(w, w) for w in toks]
    out, i = [], 0
    while i < len(toks):
        if i + 1 < len(toks) and (toks[i], toks[i + 1]) in C_BIGRAM:
            out.append(C_BIGRAM[(toks[i], toks[i + 1])])
            i += 2
        else:
            out.append(toks[i])
            i += 1
    return out


def c_is_digits(w):
    return re.fullmatch(r"\d+(\.\d+)?", w) is not None


def c_is_frac(w):
    return re.fullmatch(r"\d+/\d+", w) is not None


def c_below100(toks, i):
    if i < len(toks) and toks[i] in C_TENS:
        v = C_TENS[toks[i]]
        if i + 1 < len(toks) and toks[i + 1] in C_SMALLNUM and 1 <= C_SMALLNUM[toks[i + 1]] <= 9:
            return v + C_SMALLNUM[toks[i + 1]], i + 2
        return v, i + 1
    if i < len(toks) and toks[i] in C_SMALLNUM:
        return C_SMALLNUM[toks[i]], i + 1
    return None


def c_cardinal(toks, i):
    n = len(toks)
    if i + 1 < n and toks[i + 1] == "thousand" and (toks[i] in ("a", "one")):
        return 1000, i + 2
    if i + 1 < n and toks[i + 1] == "hundred" and (toks[i] == "a" or toks[i] in C_SMALLNUM):
        v = 100 * (1 if toks[i] == "a" else C_SMALLNUM[toks[i]])
        j = i + 2
        if j < n and toks[j] == "and" and c_below100(toks, j + 1):
            r, j = c_below100(toks, j + 1)
            return v + r, j
        if c_below100(toks, j):
            r, j = c_below100(toks, j)
            return v + r, j
        return v, j
    return c_below100(toks, i)


def c_number(toks, i):
    """Parse a number starting at token i. Returns (Fraction, j) or None."""
    n = len(toks)
    w = toks[i]
    nxt = toks[i + 1] if i + 1 < n else None
    if w in C_HOMO_NUM and nxt in C_UNIT and C_UNIT[nxt] != "deg":
        return F(C_HOMO_NUM[w]), i + 1
    if w == "half" and nxt in ("a", "an"):
        return F(1, 2), i + 2
    if w == "a" and nxt == "half":
        return F(1, 2), i + 2
    if w == "three" and nxt == "quarters":
        j = i + 2
        if toks[j:j + 2] == ["of", "a"]:
            j += 2
        return F(3, 4), j
    if w == "a" and nxt == "quarter":
        j = i + 2
        if toks[j:j + 2] == ["of", "a"]:
            j += 2
        return F(1, 4), j
    if w == "a" and nxt == "couple":
        j = i + 2
        return F(2), j + (1 if j < n and toks[j] == "of" else 0)
    if w == "couple" and nxt == "of":
        return F(2), i + 2
    if w == "a" and nxt == "few":
        return F(3), i + 2
    if w in ("a", "an") and nxt in C_UNIT:
        return F(1), i + 1
    v, j = None, i
    if c_is_digits(w):
        v, j = F(w), i + 1
        if j < n and c_is_frac(toks[j]):
            v, j = v + F(toks[j]), j + 1
    elif c_is_frac(w):
        v, j = F(w), i + 1
    elif w == "point" and nxt in C_DIGITWORD:
        v, j = F(0), i
    else:
        c = c_cardinal(toks, i)
        if c is None:
            return None
        v, j = F(c[0]), c[1]
    if j < n and toks[j] == "point" and j + 1 < n and toks[j + 1] in C_DIGITWORD:
        k, digs = j + 1, ""
        while k < n and toks[k] in C_DIGITWORD:
            digs += str(C_DIGITWORD[toks[k]])
            k += 1
        v, j = v + F(int(digs), 10 ** len(digs)), k
    tail = toks[j:j + 3]
    if tail == ["and", "a", "half"]:
        v, j = v + F(1, 2), j + 3
    elif tail == ["and", "a", "quarter"]:
        v, j = v + F(1, 4), j + 3
    elif tail[:2] == ["and", "three"] and toks[j + 2:j + 3] == ["quarters"]:
        v, j = v + F(3, 4), j + 3
    return v, j


def c_quantities(toks):
    """All (value, unit) in a token list; errors for numbers without unit and units without number."""
    qs, errs, used = [], [], set()
    i, n = 0, len(toks)
    while i < n:
        r = c_number(toks, i)
        if r is None:
            i += 1
            continue
        v, j = r
        if j < n and toks[j] in C_UNIT:
            u = C_UNIT[toks[j]]
            used.add(j)
            j += 1
            if toks[j:j + 3] == ["and", "a", "half"]:
                v, j = v + F(1, 2), j + 3
            qs.append((v, u))
        else:
            errs.append("number without unit near '%s'" % " ".join(toks[i:j + 1]))
        used.update(range(i, j))
        i = j
    for k, w in enumerate(toks):
        if k not in used and (w in C_NUMBERISH or c_is_digits(w) or c_is_frac(w)):
            errs.append("stray number word '%s'" % w)
        if k not in used and w in C_UNIT:
            errs.append("unit word without number '%s'" % w)
    return qs, errs


def expected_q(p):
    out = []
    if p["dist"] is not None:
        out.append((p["dist"]["v"], p["dist"]["u"]))
    if p["ang"] is not None:
        out.append((p["ang"]["v"], "deg"))
    return out


def has(toks, S):
    return any(t in S for t in toks)


def dir_errors(p, toks):
    """Direction-word checks for a fully worded part."""
    e = []
    d = p["d"]
    L, R, B, Fw, A = has(toks, LEFTW), has(toks, RIGHTW), has(toks, BACKW), has(toks, FWDW), has(toks, AROUNDW)
    small = has(toks, SMALLW)
    if d in ("fwd", "back", "left", "right", "diag", "turn", "goal") and small:
        e.append("smallness word in a sized directive")
    if d == "fwd":
        if L or R or B or A:
            e.append("forward part with side/back/around word")
    elif d == "back":
        if not B:
            e.append("backward part without back word")
        if L or R or Fw or A or "behind" in toks:
            e.append("backward part with contradicting word")
    elif d in ("left", "right"):
        want, other = (L, R) if d == "left" else (R, L)
        if not want or other or B or A or Fw:
            e.append("lateral part side word missing or contradicted")
    elif d == "diag":
        want, other = (L, R) if p["side"] > 0 else (R, L)
        if not want or other or B or A:
            e.append("diagonal side word missing or contradicted")
        if not (Fw or "diagonally" in toks or "diagonal" in toks or p["ang"] is not None):
            e.append("diagonal without forward/diagonal word")
    elif d in ("turn", "slight", "side"):
        want, other = (L, R) if p["side"] > 0 else (R, L)
        if not want or other or B or A or Fw:
            e.append("turn side word missing or contradicted")
        if d in ("slight", "side") and not small:
            e.append("slight/side without smallness word")
        if d == "side" and (not has(toks, MOVEV) or has(toks, TURNV)):
            e.append("side amount needs a move verb and no turn verb")
        if d == "slight" and has(toks, MOVEV) and not has(toks, TURNV):
            e.append("slight turn worded with a move verb")
        if d == "turn" and small:
            e.append("turn with smallness word")
    elif d == "around":
        if L or R or B or Fw:
            e.append("turn-around with side/back/forward word")
        if not A and not (p["ang"] and p["ang"]["v"] == 180):
            e.append("turn-around without around word")
    elif d == "small":
        if not small or L or R or A:
            e.append("small move wording")
        if p["sdir"] > 0 and (B or not Fw):
            e.append("small forward wording")
        if p["sdir"] < 0 and (not B or Fw):
            e.append("small back wording")
    elif d == "stop":
        if L or R or B or Fw or A:
            e.append("stop with direction word")
        if not (has(toks, STOPW) or any(toks[k] in ("dont", "not") and toks[k + 1] in ("move", "moving")
                                        for k in range(len(toks) - 1))):
            e.append("stop without stop word")
    elif d == "goal":
        g = p["goal"]
        if g == "ahead" and (not Fw or L or R or B):
            e.append("goal ahead wording")
        if g == "behind" and ("behind" not in toks and "back" not in toks or L or R or Fw):
            e.append("goal behind wording")
        if g in ("left", "right"):
            want, other = (L, R) if g == "left" else (R, L)
            if not want or other or B or Fw:
                e.append("goal side wording")
        if g in ("fl", "fr"):
            want, other = (L, R) if g == "fl" else (R, L)
            if not want or other or B or not Fw or not ("diagonally" in toks or "diagonal" in toks):
                e.append("goal diagonal wording")
    return e


def c_side(toks):
    if has(toks, LEFTW) and not has(toks, RIGHTW):
        return 1
    if has(toks, RIGHTW) and not has(toks, LEFTW):
        return -1
    return 0


def secondary_step(d, toks, qs, struct_goal_hint=None):
    """Rotation (deg) then signed translation (m) along the new heading, from the WORDING."""
    dist = [q for q in qs if q[1] != "deg"]
    ang = [q for q in qs if q[1] == "deg"]
    D = float(dist[0][0] * C_FACTOR[dist[0][1]]) if dist else 1.0
    A = float(ang[0][0]) if ang else None
    s = c_side(toks)
    if d == "fwd":
        return 0.0, D
    if d == "back":
        return 0.0, -D
    if d == "left" or d == "right":
        return 90.0 * s, D
    if d == "diag":
        return s * (A if A is not None else 45.0), D
    if d == "turn":
        return s * (A if A is not None else 90.0), 0.0
    if d == "around":
        return 180.0, 0.0
    if d in ("slight", "side"):
        return 15.0 * s, 0.0
    if d == "small":
        return 0.0, (-0.5 if has(toks, BACKW) else 0.5)
    if d == "stop":
        return 0.0, 0.0
    if d == "goal":
        if "behind" in toks or "back" in toks:
            return 180.0, D
        if s != 0 and ("diagonally" in toks or "diagonal" in toks):
            return 45.0 * s, D
        if s != 0:
            return 90.0 * s, D
        return 0.0, D
    raise ValueError(d)


def classify(row):
    if row["abandoned"]:
        return "correction"
    ps = row["parts"]
    if len(ps) == 2:
        return "sequence2"
    if len(ps) == 3:
        return "sequence3"
    p = ps[0]
    d = p["d"]
    simple = {"goal": "implicit_goal", "stop": "stop", "around": "turn_around", "slight": "slight_turn",
              "side": "side_amount", "small": "small_move", "turn": "turn", "diag": "diagonal"}
    if d in simple:
        return simple[d]
    D = metric(p["dist"]) if p["dist"] else F(1)
    if D >= 6:
        return "long_move"
    return {"fwd": "forward", "back": "backward", "left": "left", "right": "right"}[d]


def validate(rows):
    errs = []
    texts, keys = set(), set()
    for n, row in enumerate(rows):
        tag = "row %d (%s)" % (n + 1, row["kind"])
        text = row["text"]
        if re.search(r"[\t\n\r\x0b\x0c]", text) or text != text.strip() or "  " in text or not text:
            errs.append(tag + ": bad whitespace")
        if text in texts or norm_key(text) in keys:
            errs.append(tag + ": duplicate text")
        texts.add(text)
        keys.add(norm_key(text))
        if classify(row) != row["kind"]:
            errs.append(tag + ": kind does not follow from structure (%s)" % classify(row))
        want_parts = {"sequence2": 2, "sequence3": 3}.get(row["kind"], 1)
        if row["nparts"] != want_parts or (not row["abandoned"] and len(row["parts"]) != want_parts):
            errs.append(tag + ": parts count disagrees with kind")
        if row["kind"] == "long_move" and not (6 <= metric(row["parts"][0]["dist"]) <= 12):
            errs.append(tag + ": long move out of 6-12 m")
        if row["kind"] in ("forward", "backward", "left", "right"):
            if row["parts"][0]["dist"] is not None and metric(row["parts"][0]["dist"]) >= 6:
                errs.append(tag + ": plain move not under 6 m")
        for p in row["parts"] + row["abandoned"]:
            if p["dist"] is not None and not (F(1, 10) <= metric(p["dist"]) <= 12):
                errs.append(tag + ": distance out of range")
            if p["ang"] is not None and not (0 < p["ang"]["v"] <= 180):
                errs.append(tag + ": angle out of range")
        if row["ch"] == "asr":
            if re.search(r"[0-9]", text) or text != text.lower() or re.search(r"[^a-z ]", text):
                errs.append(tag + ": transcript row has digits, capitals or punctuation")
        all_tok = c_tokens(text)
        seg_tok = []
        for _, _, t in row["segs"]:
            seg_tok += c_tokens(t)
        if all_tok != seg_tok:
            errs.append(tag + ": segments do not cover the text")
        allq, qerr = c_quantities(all_tok)
        errs += [tag + ": " + e for e in qerr]
        expect_all = []
        parsed = {}
        for role, idx, t in row["segs"]:
            toks = c_tokens(t)
            qs, qerr = c_quantities(toks)
            errs += [tag + ": " + e for e in qerr]
            if role in ("frame", "conn"):
                bad = [w for w in toks if w in (FRAME_BAN if role == "frame" else CONN_BAN)]
                if qs or bad:
                    errs.append(tag + ": framing carries motion/number words %r" % (bad or qs))
                continue
            if role == "part":
                p = row["parts"][idx]
                exp = expected_q(p)
                errs += [tag + ": " + e for e in dir_errors(p, toks)]
            elif role == "ab":
                p = row["abandoned"][0]
                exp = expected_q(p)
                errs += [tag + ": " + e for e in dir_errors(p, toks)]
            else:  # fix
                p, ab, ch = row["parts"][0], row["abandoned"][0], row["change"]
                if ch in ("num", "unit"):
                    exp = [q for q in expected_q(p) if q not in expected_q(ab)]
                    if has(toks, LEFTW | RIGHTW | BACKW | FWDW | AROUNDW):
                        errs.append(tag + ": number correction restates a direction")
                elif ch == "dir":
                    exp = []
                    want = {"left": LEFTW, "right": RIGHTW, "back": BACKW, "fwd": FWDW}
                    if p["d"] in want:
                        ok = has(toks, want[p["d"]])
                    else:
                        ok = c_side(toks) == p["side"] and c_side(toks) != 0
                    if not ok:
                        errs.append(tag + ": direction correction lacks the new direction")
                else:
                    exp = expected_q(p)
                    errs += [tag + ": " + e for e in dir_errors(p, toks)]
                if not has(toks, CORRW):
                    errs.append(tag + ": correction without a correction marker")
            if role in ("part", "ab") and has(toks, CORRW):
                errs.append(tag + ": correction word outside a correction")
            if sorted(qs) != sorted(exp):
                errs.append(tag + ": numbers in wording %r differ from structure %r" % (qs, exp))
            expect_all += exp
            parsed[(role, idx)] = (toks, qs)
        if sorted(allq) != sorted(expect_all):
            errs.append(tag + ": whole-text numbers differ")
        # pose computation 2, from the wording
        pos, head = 0j, 0.0
        for i, p in enumerate(row["parts"]):
            if row["abandoned"]:
                ftoks, fqs = parsed.get(("fix", 0), ([], []))
                atoks, aqs = parsed.get(("ab", 0), ([], []))
                ch = row["change"]
                if ch in ("num", "unit"):
                    toks = atoks
                    rep = {q[1] == "deg" for q in fqs}
                    qs = fqs + [q for q in aqs if (q[1] == "deg") not in rep]
                elif ch == "dir":
                    toks, qs = ftoks, aqs
                    if p["d"] == "goal" and c_side(ftoks) == 0:
                        toks = atoks
                else:
                    toks, qs = ftoks, fqs
            else:
                toks, qs = parsed[("part", i)]
            rot, tr = secondary_step(p["d"], toks, qs)
            head += rot
            pos += tr * cmath.exp(1j * math.radians(head))
        x1, y1, t1 = row["pose"]
        dth = abs(wrap_deg(head - t1))
        if abs(pos - complex(x1, y1)) > 1e-9 or min(dth, 360 - dth) > 1e-9:
            errs.append(tag + ": pose mismatch primary (%.6f, %.6f, %.6f) vs wording (%.6f, %.6f, %.6f)"
                        % (x1, y1, t1, pos.real, pos.imag, wrap_deg(head)))
    return errs


# ----------------------------------------------------------------------------------------------
# The mix
# ----------------------------------------------------------------------------------------------
def spec_list():
    s = []
    s += [("forward", "dist")] * 9 + [("forward", "nodist")] * 3 + [("forward", "nodir")] * 2
    s += [("backward", "dist")] * 9 + [("backward", "nodist")] * 2 + [("backward", ("fix", "ft", 1, "words"))]
    s += [("left", "dist")] * 9 + [("left", "nodist")] * 2 + [("left", ("fix", "m", 1, "vague"))]
    s += [("right", "dist")] * 9 + [("right", "nodist")] * 2 + [("right", ("fix", "in", 20, "words"))]
    s += [("long_move", "fwd")] * 10 + [("long_move", "back")] * 6 + [("long_move", "left")] * 7 \
        + [("long_move", "right")] * 7
    s += [("diagonal", "45")] * 9 + [("diagonal", "angle")] * 6
    s += [("turn", "noangle")] * 10 + [("turn", "angle")] * 15
    s += [("slight_turn", None)] * 15 + [("side_amount", None)] * 10
    s += [("small_move", "f")] * 9 + [("small_move", "b")] * 6
    s += [("turn_around", None)] * 10 + [("stop", None)] * 5
    s += [("implicit_goal", "ahead")] * 9 + [("implicit_goal", "behind")] * 10 \
        + [("implicit_goal", "left")] * 9 + [("implicit_goal", "right")] * 9 \
        + [("implicit_goal", "fl")] * 2 + [("implicit_goal", "fr")] * 1
    s += [("correction", "num")] * 5 + [("correction", "dir")] * 4 + [("correction", "unit")] * 2 \
        + [("correction", "whole")] * 3 + [("correction", "tostop")] * 1
    s += [("sequence2", None)] * 50 + [("sequence3", None)] * 20
    return s


AFFINITY = {("landmarker", "implicit_goal"): 4.0, ("surveyor", "long_move"): 2.0,
            ("surveyor", "diagonal"): 2.0, ("surgeon", "stop"): 2.0, ("coach", "sequence3"): 2.0,
            ("dj", "turn_around"): 2.0, ("phone", "correction"): 2.5, ("nonnative", "sequence2"): 1.5}


def build_all():
    rng = random.Random(SEED)
    specs = spec_list()
    assert len(specs) == 300, len(specs)
    rng.shuffle(specs)
    settings = (SETTING_NAMES * 43)[:300]
    rng.shuffle(settings)
    asr_idx = set(rng.sample(range(300), N_ASR))
    pcount = Counter()
    rows, seen = [], set()
    for n, (kind, sub) in enumerate(specs):
        weights = [AFFINITY.get((p, kind), 1.0) / (1.0 + pcount[p]) ** 2 for p in PERSONAS]
        persona = rng.choices(PERSONAS, weights=weights)[0]
        pcount[persona] += 1
        ch = "asr" if n in asr_idx else "typed"
        row = build_row(kind, sub, persona, settings[n], ch, rng, seen)
        row["nparts"] = len(row["parts"]) if kind in ("sequence2", "sequence3") else 1
        row["pose"] = pose_primary(row["parts"])
        rows.append(row)

    errs = validate(rows)
    kc = Counter(r["kind"] for r in rows)
    quota = Counter(k for k, _ in spec_list())
    if kc != quota:
        errs.append("kind mix differs from quota")
    if sum(1 for r in rows if r["ch"] == "asr") != N_ASR:
        errs.append("transcript count")
    if len({r["persona"] for r in rows}) < 10 or len({r["setting"] for r in rows}) != 7:
        errs.append("too few speakers or settings")
    utoks = Counter()
    for r in rows:
        for w in c_tokens(r["text"]):
            if w in C_UNIT:
                utoks[w] += 1
    for w in ("m", "meter", "meters", "metre", "metres", "cm", "ft", "foot", "feet", "inches",
              "yards", "degrees"):
        if utoks[w] == 0:
            errs.append("unit form never used: " + w)
    return rows, errs, kc, utoks


def main():
    rows, errs, kc, utoks = build_all()
    if errs:
        for e in errs[:60]:
            print("REFUSED:", e, file=sys.stderr)
        print("%d problems; nothing written." % len(errs), file=sys.stderr)
        sys.exit(1)

    lines = ["command\tx_m\ty_m\ttheta_deg\tparts\tkind"]
    for r in rows:
        x, y, t = r["pose"]
        lines.append("\t".join([r["text"], fmt4(x), fmt4(y), fmt_theta(t), str(r["nparts"]), r["kind"]]))
    with open(OUT_PATH, "w", encoding="utf-8", newline="\n") as f:
        f.write("\n".join(lines) + "\n")

    print("wrote %s: %d rows" % (OUT_PATH, len(rows)))
    print("by kind:")
    for k in KINDS:
        print("  %-14s %3d" % (k, kc[k]))
    print("by setting:")
    for s, c in Counter(r["setting"] for r in rows).most_common():
        print("  %-28s %3d" % (s, c))
    print("by speaker:")
    for p, c in Counter(r["persona"] for r in rows).most_common():
        print("  %-12s %3d  (%s)" % (p, c, PERSONA_LABEL[p]))
    print("by channel:")
    for c, k in Counter(r["ch"] for r in rows).most_common():
        print("  %-6s %3d" % (c, k))
    forms = Counter()
    for r in rows:
        for p in r["parts"] + r["abandoned"]:
            for q in (p["dist"], p["ang"]):
                if q:
                    forms[q["form"]] += 1
    print("number forms:", dict(sorted(forms.items())))
    print("unit words:", dict(sorted(utoks.items())))
    notes = Counter(n for r in rows for n in r["notes"])
    print("transcript homophones: %d, repeated words: %d, typed typos: %d"
          % (notes["homophone"], notes["repeat"], notes["typo"]))


if __name__ == "__main__":
    main()
