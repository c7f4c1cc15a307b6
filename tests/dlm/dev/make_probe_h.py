#!/usr/bin/env python3
"""Probe set H: 300 natural-language robot commands with their ground-truth final poses.

What this is
------------
An independent, held-out test set for the command reader/planner.  Each row is one
spoken or typed command and the final pose the robot must reach under the motion
conventions, as columns

    command <TAB> x_m <TAB> y_m <TAB> theta_deg <TAB> parts <TAB> kind

x_m metres forward, y_m metres to the robot's left, theta_deg counter-clockwise, all in
the robot's frame at the moment the command is given; 4 decimals; theta wrapped to
(-180, 180].  parts = number of parts of a sequence (2 or 3), 1 for everything else.

Who wrote it, from what
-----------------------
Written by a helper session that read exactly one project file, /work/shared/COMMANDS.md
(the motion conventions), and nothing else of the project: no code, data, tests or other
probe sets.  Only the Python 3 standard library is used.

Settings (new to this set): a shopping mall, a city park, a ferry deck, a dental clinic,
a bus depot, a science museum's workshop, a school gym after hours.  Settings show up as
named goals (things and people) and as short remarks that carry no motion.
Speakers (12 kinds): a speech-recogniser transcript (about a third of the rows: lower
case, no punctuation, numbers in words, fillers, some run-on sequences), a teenager
texting, a retired engineer who is very exact, a tourist with limited English, a parent
busy with a child, a nurse in a hurry, a gamer, someone who counts in feet, inches and
yards, a person thinking aloud, a polite elderly lady, a child, a security guard on a radio.

How poses are computed and checked
----------------------------------
Every command is a structure: a list of parts, each one directive of COMMANDS.md with its
parameters (distance with the unit and value as said, angle, side, bearing), plus, for a
correction, the abandoned part(s).  The wording is rendered from that structure.  The
pose is never typed by hand:
  * computation A composes each part's closed-form final pose (x, y, theta) as 3x3
    homogeneous SE(2) matrices, each part starting where the previous one ended;
  * computation B, written separately, turns each part into a turn-then-move program and
    runs it on complex numbers (position p, unit heading h), with its own unit table
    (inch-based: ft = 12 in, yd = 36 in).
The script refuses to write anything (exit 1) if the two disagree, if a text is a
duplicate (also after lower-casing and removing punctuation) or equals an example of
COMMANDS.md, if a text holds a tab or newline, if parts disagrees with the kind, if the
numbers found in the wording (digits and words, parsed back independently of the
renderer) and their units disagree with the structure, if a unit word is missing or
stray, if a left / right / back word is missing or contradicts the structure, if a
distance leaves 0.1..12 m or an angle exceeds 180 degrees, if a per-kind sanity check on
the pose fails, if a transcript row is not plain lower-case words, or if the mix counts
are off.

Conventions taken from COMMANDS.md
----------------------------------
forward D = (D,0,0); backward D = (-D,0,0) heading unchanged; left D = (0,D,+90);
right D = (0,-D,-90); diagonal D = D along +-45 deg (or the angle said), heading along the
motion; turn = +-90; turn A = +-A (clockwise = right = negative); turn around = 180;
slight turn = +-15; small move = 0.5 m; a little to a side (any verb) = +-15 in place;
a couple = 2, a few = 3; no distance = 1 m; no direction = forward; stop = (0,0,0);
implicit goal = go there facing the way travelled (behind D = (-D,0,180)); a sequence
composes its parts.  Units: m, cm, ft = 0.3048, in = 0.0254, yd = 0.9144, degrees.

Rules decided here where COMMANDS.md is silent (applied to every row)
----------------------------------------------------------------------
 1. Steps/paces are not a defined unit, so no row uses them; the "counts in steps and
    feet" speaker counts in feet, inches and yards only.
 2. Diagonals are only forward-left / forward-right; an angle said is measured from
    straight ahead toward the side named (below 90 deg); a diagonal with no distance is
    1 m at 45 deg.
 3. An implicit goal "ahead and to the left/right" lies at bearing +-45 deg at the
    straight-line distance said; the robot ends facing that bearing.
 4. A turn with a side but no angle is 90 deg, also when said as clockwise /
    counterclockwise / anticlockwise, or as "face left/right".  No row has a turn with an
    angle but no side, except "turn around 180 degrees" (kind turn_around).
 5. "Turn right 180 degrees" is -180, written as +180 after wrapping (kind turn).
 6. small_move rows are forward or backward only (0.5 m, heading unchanged); "a little"
    to the left/right with any verb is side_amount, (0,0,+-15).  slight_turn rows use a
    turning verb, side_amount rows a moving verb; both poses are (0,0,+-15).
 7. Vague counts ("a couple of", "a few") are used with metres only.
 8. "a"/"an" right before a unit means 1 of it; "half a <unit>" = 0.5, "a quarter of a
    <unit>" = 0.25, "three quarters of a <unit>" = 0.75 of it; "N and a half/quarter/three
    quarters" and "N point d..." as usual; a mixed digit fraction "2 1/2" = 2.5.
 9. A correction (the speaker changes their mind) has parts = 1 and its pose is only
    the final meaning; a correction that names only the changed element (a number, a
    side) keeps the rest of the abandoned directive; an abandoned number may lack its
    unit (it borrows the replacement's), the final one always has one.
10. In a sequence, a part with no direction word after a turn ("... and go 2 m") is
    forward; a part with no distance is 1 m; a sequence never contains a goal, a stop or
    a correction.
11. Kinds: long_move = one translation (forward/backward/left/right) of 6..12 m;
    forward/backward/left/right = one translation under 6 m or with no distance;
    implicit_goal, diagonal, turn ... whatever the distance.
12. Filler, politeness, the speaker's asides and the setting remarks carry no motion;
    they never contain a number, a unit word or a left/right/back word (checked).
13. Unit abbreviations (m, cm, ft, yd, deg, the degree sign) only follow digits; the
    tourist may say "meter" after any number.
14. Misspellings appear only on words that are not numbers, units or side/back words.

How to run
----------
    cd /work/main/tests/dlm/dev && python3 make_probe_h.py

writes probe_h_commands.tsv next to this script (UTF-8, '\\n' line endings, header plus
300 rows).  It is seeded (random.Random(SEED)), uses no set/hash iteration for
generation, and writes the same bytes on every run.  It prints the mix counts.
"""

import cmath
import collections
import math
import os
import random
import re
import sys

SEED = 80417
HERE = os.path.dirname(os.path.abspath(__file__))
OUT_PATH = os.path.join(HERE, "probe_h_commands.tsv")

# ----------------------------------------------------------------------------------------
# Units
# ----------------------------------------------------------------------------------------
UNIT_M = {"m": 1.0, "cm": 0.01, "ft": 0.3048, "in": 0.0254, "yd": 0.9144}

# ----------------------------------------------------------------------------------------
# The mix
# ----------------------------------------------------------------------------------------
KIND_COUNTS = [
    ("forward", 16), ("backward", 13), ("left", 13), ("right", 13),
    ("long_move", 30), ("implicit_goal", 40), ("turn", 25), ("slight_turn", 15),
    ("small_move", 15), ("turn_around", 10), ("diagonal", 15), ("correction", 10),
    ("side_amount", 10), ("stop", 5), ("sequence2", 50), ("sequence3", 20),
]
TOTAL = 300
N_ASR = 100

SETTINGS = ["shopping mall", "city park", "ferry deck", "dental clinic", "bus depot",
            "science museum workshop", "school gym after hours"]

SPEAKERS = ["asr_transcript", "teen_texting", "retired_engineer", "tourist",
            "busy_parent", "hurried_nurse", "gamer", "imperial_counter",
            "thinking_aloud", "polite_elderly", "child", "security_guard"]

# Examples printed in COMMANDS.md: no row may be one of them (after normalising).
COMMANDS_MD_EXAMPLES = [
    "move forward 5 meters", "go back three meters", "move 4 meters to the left",
    "go right five meters", "go forward-left 2 m", "turn left", "turn right",
    "turn left 30 degrees", "rotate clockwise 90", "turn around", "u-turn",
    "turn slightly right", "a bit to the left", "move forward a little",
    "a bit further ahead", "shift a smidge to the right", "move a bit to the left",
    "a couple of meters", "a few meters", "move forward", "go left", "move 2 meters",
    "stop", "stay", "don't move", "hold your position",
    "I am standing on your left, three meters away", "the dock is 2 m ahead",
    "I'm behind you 3 meters", "turn left and go forward two meters",
    "forward 2 m then left 2 m", "move forward five", "4 meters to the left",
    "banana purple",
]

# ----------------------------------------------------------------------------------------
# Settings: named goals (name, pronoun) and remarks that carry no motion
# ----------------------------------------------------------------------------------------
THINGS = {
    "shopping mall": [("the information desk", "it"), ("the fountain", "it"),
                      ("my husband", "him"), ("the escalator", "it"),
                      ("the pretzel stand", "it"), ("the lift doors", "them"),
                      ("the security guard", "her"), ("the phone kiosk", "it")],
    "city park": [("the bench", "it"), ("the picnic table", "it"), ("the big oak", "it"),
                  ("my dog", "him"), ("the drinking fountain", "it"),
                  ("the playground gate", "it"), ("the bike rack", "it"),
                  ("my grandson", "him")],
    "ferry deck": [("the snack bar", "it"), ("the lifebuoy", "it"),
                   ("the stairwell door", "it"), ("the deckhand", "him"),
                   ("the lifejacket locker", "it"), ("the bench seats", "them"),
                   ("my wife", "her")],
    "dental clinic": [("the reception desk", "it"), ("the sterilisation cart", "it"),
                      ("the dentist", "her"), ("the waiting-room door", "it"),
                      ("the hygienist", "him"), ("the x-ray room door", "it")],
    "bus depot": [("the fuel pump", "it"), ("the mechanic", "him"),
                  ("the tyre rack", "it"), ("the wash bay door", "it"),
                  ("the dispatcher's window", "it"), ("the toolbox", "it")],
    "science museum workshop": [("the laser cutter", "it"), ("the workbench", "it"),
                                ("the soldering station", "it"), ("the drill press", "it"),
                                ("the technician", "her"), ("the parts bin", "it")],
    "school gym after hours": [("the basketball hoop", "it"), ("the coach", "him"),
                               ("the bleachers", "them"), ("the water cooler", "it"),
                               ("the caretaker", "her"), ("the stack of mats", "it")],
}
REMARKS = {
    "shopping mall": ["It's packed by the food court", "Mind the shoppers",
                      "We're near the cinema entrance", "Careful, there's a stroller"],
    "city park": ["Mind the ducks", "Stay on the gravel path",
                  "Watch the kids on scooters", "It's muddy near the pond"],
    "ferry deck": ["The deck's slippery", "Hold steady, we're rocking",
                   "Mind the ropes", "Watch the puddles on deck"],
    "dental clinic": ["Quietly, patients are waiting", "Mind the chairs",
                      "Careful near the instrument trays", "Keep it quiet near surgery"],
    "bus depot": ["Mind the oil patch", "Watch out for the buses",
                  "Careful near the inspection pit", "It's loud in here"],
    "science museum workshop": ["Mind the soldering irons", "Watch the sawdust",
                                "Careful near the lathe", "Don't bump the robot arm"],
    "school gym after hours": ["The lights are dim", "Careful, the floor's just been waxed",
                               "Mind the mats", "Everyone's gone home"],
}

# ----------------------------------------------------------------------------------------
# Number words
# ----------------------------------------------------------------------------------------
ONES_LIST = ["zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine",
             "ten", "eleven", "twelve", "thirteen", "fourteen", "fifteen", "sixteen",
             "seventeen", "eighteen", "nineteen"]
TENS_LIST = ["", "", "twenty", "thirty", "forty", "fifty", "sixty", "seventy", "eighty",
             "ninety"]


def int_words(n, rng, hyphen=False):
    if n < 20:
        return ONES_LIST[n]
    if n < 100:
        t = TENS_LIST[n // 10]
        if n % 10 == 0:
            return t
        return t + ("-" if hyphen else " ") + ONES_LIST[n % 10]
    if n < 1000:
        h = n // 100
        head = (rng.choice(["a hundred", "one hundred"]) if h == 1
                else ONES_LIST[h] + " hundred")
        if n % 100 == 0:
            return head
        return head + rng.choice([" and ", " "]) + int_words(n % 100, rng, hyphen)
    if n < 10000:
        if n % 1000 == 0:
            return ONES_LIST[n // 1000] + " thousand"
        if n < 2000 and n % 100 == 0 and rng.random() < 0.5:
            return ONES_LIST[n // 100] + " hundred"
        head = ONES_LIST[n // 1000] + " thousand"
        return head + " " + int_words(n % 1000, rng, hyphen)
    raise ValueError(n)


def digits_str(v):
    if abs(v - round(v)) < 1e-9:
        return str(int(round(v)))
    return ("%.4f" % v).rstrip("0").rstrip(".")


def point_words(v, rng):
    """'two point three five', 'zero point eight' / 'point eight'."""
    s = digits_str(v)
    ip, dp = s.split(".")
    head = int_words(int(ip), rng)
    if ip == "0":
        head = rng.choice(["zero", "", "nought"])
    words = " ".join(ONES_LIST[int(c)] for c in dp)
    return (head + " point " + words).strip()


def number_words(v, rng, allow_article, hyphen=False):
    """Return (phrase, singular_unit) for a value said in words."""
    n = int(math.floor(v + 1e-9))
    frac = round(v - n, 6)
    opts = []
    if abs(v - 1) < 1e-9:
        opts.append(("one", True))
        if allow_article:
            opts.append(("a", True))
    if allow_article and abs(v - 0.5) < 1e-9:
        opts.append(("half a", True))
    if allow_article and abs(v - 0.25) < 1e-9:
        opts.append(("a quarter of a", True))
    if allow_article and abs(v - 0.75) < 1e-9:
        opts.append(("three quarters of a", True))
    if frac == 0 and n != 1:
        opts.append((int_words(n, rng, hyphen), False))
    if n >= 1 and frac == 0.5:
        opts.append((int_words(n, rng, hyphen) + " and a half", False))
    if n >= 1 and frac == 0.25:
        opts.append((int_words(n, rng, hyphen) + " and a quarter", False))
    if n >= 1 and frac == 0.75:
        opts.append((int_words(n, rng, hyphen) + " and three quarters", False))
    if frac != 0:
        opts.append((point_words(v, rng), False))
    return rng.choice(opts)


# ----------------------------------------------------------------------------------------
# Speakers (styles)
# ----------------------------------------------------------------------------------------
UNIT_WEIGHTS_MIXED = [("m", 45), ("cm", 15), ("ft", 20), ("in", 8), ("yd", 12)]


class Style:
    def __init__(self, name, p_words, units, types, wraps, abbrev, metre_word,
                 lowercase=False, remark_p=0.3):
        self.name = name
        self.p_words = p_words          # probability of saying numbers in words
        self.units = units              # [(unit, weight)]
        self.types = types              # template types this speaker uses
        self.wraps = wraps              # {type: (prefixes, suffixes)}
        self.abbrev = abbrev            # may abbreviate units after digits
        self.metre_word = metre_word    # spelling(s) of metres
        self.lowercase = lowercase
        self.remark_p = remark_p


def _w(imp, stmt=None, frag=None):
    return {"imp": imp, "stmt": stmt or imp, "frag": frag or imp}


STYLES = {
    "asr_transcript": Style(
        "asr_transcript", 1.0, UNIT_WEIGHTS_MIXED, ["imp", "frag", "stmt"],
        _w((["", "", "", "uh ", "um ", "okay so ", "hey robot ", "uh okay ", "so um ",
             "robot uh ", "alright uh "],
            ["", "", "", " please", " okay", " uh thanks", " thank you", " now"])),
        False, ["meters", "meter"], lowercase=True, remark_p=0.15),
    "teen_texting": Style(
        "teen_texting", 0.1, UNIT_WEIGHTS_MIXED, ["imp", "frag", "stmt"],
        _w((["", "", "ok ", "yo ", "pls ", "k so ", "omg ok "],
            ["", "", " pls", " lol", " thx", " ty", "!!", " asap", " k"])),
        True, ["m", "meters"], lowercase=True, remark_p=0.2),
    "retired_engineer": Style(
        "retired_engineer", 0.1, [("m", 70), ("cm", 30)], ["imp", "stmt"],
        _w((["", "Please ", "Now, ", "Kindly "],
            [".", ", exactly.", ", if you would.", ". Thank you.",
             ", as precisely as you can."]),
           (["", "For your information: ", "Note: "], [".", ". Thank you."])),
        True, ["metres", "m"], remark_p=0.25),
    "tourist": Style(
        "tourist", 0.3, [("m", 80), ("cm", 20)], ["imp", "stmt"],
        _w((["Please, ", "Excuse me, ", "Hello robot, ", "Robot, ", ""],
            [", please.", ". Thank you!", ", yes?", ". Is okay?", ", thank you very much.",
             " please."])),
        False, ["meter"], remark_p=0.1),
    "busy_parent": Style(
        "busy_parent", 0.5, UNIT_WEIGHTS_MIXED, ["imp", "stmt", "frag"],
        _w((["", "Okay, ", "Hang on. ", "Quick, ", "Leo, stop that! Robot, ",
             "Sweetie, hold my hand. Okay, "],
            [".", " -- no, Maya, not the balloon!", ". Sorry, she's tired.",
             ". Leo, put that down!", "... yes, honey, I see it."])),
        False, ["metres", "meters"], remark_p=0.25),
    "hurried_nurse": Style(
        "hurried_nurse", 0.2, UNIT_WEIGHTS_MIXED, ["imp", "frag", "stmt"],
        _w((["", "Quick, ", "Sorry, in a rush: ", "Okay, "],
            [".", ", quickly.", ", now please.", ". Thanks!", ", fast.", ". Gotta run."])),
        True, ["m", "metres"], remark_p=0.25),
    "gamer": Style(
        "gamer", 0.3, UNIT_WEIGHTS_MIXED, ["imp", "frag", "stmt"],
        _w((["", "Bro, ", "Okay squad, ", "Yo bot, ", "Alright, "],
            ["!", ", ez.", ", let's gooo!", ", no cap.", ", gg.", ", speedrun it!",
             ", clutch it."])),
        True, ["meters", "m"], remark_p=0.25),
    "imperial_counter": Style(
        "imperial_counter", 0.4, [("ft", 55), ("in", 20), ("yd", 25)],
        ["imp", "stmt", "frag"],
        _w((["", "Alright, ", "Okay, ", "Now then, "],
            [".", ", near enough.", ", give or take.", "."])),
        True, ["meters"], remark_p=0.25),
    "thinking_aloud": Style(
        "thinking_aloud", 0.6, UNIT_WEIGHTS_MIXED, ["imp", "stmt"],
        _w((["Hmm, let me think... ", "Okay, so... ", "Let's see... ",
             "What do I want here... okay, ", "So, um, "],
            ["... yeah, that should do it.", ", I think.", "... yes.",
             ". Hmm, yes, that's it.", "."])),
        False, ["meters", "metres"], remark_p=0.25),
    "polite_elderly": Style(
        "polite_elderly", 0.85, UNIT_WEIGHTS_MIXED, ["imp", "stmt"],
        {"imp": (["Would you be so kind as to ", "Could you please ",
                  "If it's no trouble, dear, could you ", "Excuse me, would you "],
                 ["?", ", dear?", ", please? Thank you ever so much.", "? Lovely.",
                  ", if you don't mind?"]),
         "stmt": (["Excuse me, dear. ", "Oh, hello there. ", ""],
                  [". Thank you, dear.", ", if you please.", ". Lovely, thank you."]),
         "frag": (["Excuse me, dear. "], [". Thank you, dear."])},
        False, ["metres"], remark_p=0.2),
    "child": Style(
        "child", 0.6, UNIT_WEIGHTS_MIXED, ["imp", "stmt"],
        _w((["Robot! ", "Hey robot, ", "Robot robot, ", "Mister robot, "],
            ["!", "! Pleeease!", "! That's so cool!", "! Now!", "! Hehe."])),
        False, ["meters"], remark_p=0.2),
    "security_guard": Style(
        "security_guard", 0.4, UNIT_WEIGHTS_MIXED, ["imp", "stmt", "frag"],
        _w((["Unit, ", "Control to robot: ", "Robot, this is security. ", "Copy, robot. "],
            [". Over.", ", over.", ". Confirm when done, over.", ". Copy?"])),
        True, ["metres", "m"], remark_p=0.25),
}

# ----------------------------------------------------------------------------------------
# Templates: (text, type).  {q} distance, {a} angle, {s} side word, {cw} clockwise word,
# {T} named goal, {it} its pronoun.  All lower case, no final punctuation.
# ----------------------------------------------------------------------------------------
I, S, F = "imp", "stmt", "frag"
GEN = {
    "fwd_q": [("move forward {q}", I), ("go forward {q}", I), ("go {q} forward", I),
              ("drive forward {q}", I), ("head straight ahead for {q}", I),
              ("roll forward {q}", I), ("go straight for {q}", I), ("move {q} ahead", I),
              ("advance {q}", I), ("forward {q}", F), ("{q} forward", F),
              ("keep going straight for {q}", I), ("come forward {q}", I),
              ("carry on ahead for {q}", I), ("travel {q} straight ahead", I),
              ("scoot forward {q}", I), ("drive {q} straight on", I),
              ("head forward {q}", I), ("straight ahead, {q}", F)],
    "fwd_noq": [("move forward please", I), ("go forward", I), ("drive ahead", I),
                ("head straight on", I), ("roll forward", I), ("go straight ahead", I),
                ("come forward", I), ("carry on forward", I)],
    "fwd_nodir": [("move {q}", I), ("go {q}", I), ("drive {q}", I), ("travel {q}", I),
                  ("roll {q}", I)],
    "back_q": [("go back {q}", I), ("move backward {q}", I), ("reverse {q}", I),
               ("back up {q}", I), ("move {q} backwards", I), ("roll back {q}", I),
               ("reverse by {q}", I), ("back off {q}", I), ("drive backwards {q}", I),
               ("go {q} in reverse", I), ("ease back {q}", I), ("back {q}", F),
               ("{q} backwards", F), ("back away {q}", I)],
    "back_noq": [("back up", I), ("go backwards", I), ("reverse", I), ("move back", I),
                 ("roll backward", I), ("back away", I)],
    "side_q": [("move {q} to the {s}", I), ("go {s} {q}", I), ("go {q} to your {s}", I),
               ("head {s} for {q}", I), ("move {s} {q}", I), ("drive {q} to the {s}", I),
               ("travel {q} to your {s}", I), ("head {q} {s}", I), ("{s} {q}", F),
               ("{q} to the {s}", F), ("go over to your {s}, {q}", I),
               ("make your way {q} to the {s}", I)],
    "side_noq": [("go to the {s}", I), ("move over to the {s}", I),
                 ("head to your {s}", I), ("go over to your {s}", I), ("head {s}", I)],
    "diag_q": [("go forward-{s} {q}", I), ("move diagonally forward and to the {s} {q}", I),
               ("head {q} diagonally ahead to the {s}", I),
               ("go {q} on the diagonal, forward and {s}", I),
               ("cut across forward-{s} for {q}", I),
               ("move {q} diagonally, ahead and {s}", I),
               ("diagonal forward {s}, {q}", F)],
    "diag_noq": [("go diagonally forward-{s}", I),
                 ("head off diagonally, ahead and to the {s}", I)],
    "diag_ang": [("go {q} at {a} to the {s}", I),
                 ("head {q} at an angle of {a} to your {s}", I),
                 ("move {q} along a line {a} to the {s} of straight ahead", I),
                 ("go {q} forward, angled {a} to your {s}", I)],
    "turn_a": [("turn {s} {a}", I), ("rotate {a} to the {s}", I), ("turn {a} to your {s}", I),
               ("turn {s} by {a}", I), ("pivot {s} {a}", I), ("swing {a} to the {s}", I),
               ("rotate {s} {a} on the spot", I), ("spin {a} to the {s}", I)],
    "turn_cw_a": [("rotate {a} {cw}", I), ("turn {cw} {a}", I), ("turn {a} {cw}", I),
                  ("rotate {cw} by {a}", I)],
    "turn_noa": [("turn to your {s}", I), ("face {s}", I), ("turn to face {s}", I),
                 ("rotate to the {s}", I), ("pivot to your {s}", I),
                 ("turn {s} on the spot", I), ("turn {s} please", I),
                 ("turn {s} in place", I)],
    "turn_cw_noa": [("rotate {cw}", I), ("turn {cw} on the spot", I),
                    ("turn {cw} in place", I)],
    "slight": [("turn slightly {s}", I), ("turn a little to the {s}", I),
               ("rotate a touch {s}", I), ("angle a bit to the {s}", I),
               ("turn just a bit {s}", I), ("tilt your heading slightly {s}", I),
               ("swivel a little {s}", I), ("turn a tad to the {s}", I),
               ("ease your heading a bit {s}", I), ("rotate slightly to your {s}", I),
               ("just a bit to the {s}", F), ("turn a hair to the {s}", I)],
    "sideamt": [("shift a bit to the {s}", I), ("scoot a little {s}", I),
                ("move a tad to the {s}", I), ("slide over a little to the {s}", I),
                ("edge a bit {s}", I), ("nudge over a touch to the {s}", I),
                ("budge a little to your {s}", I), ("shuffle a bit {s}", I),
                ("go a little to the {s}", I), ("drift a smidge {s}", I)],
    "small_f": [("move forward a little bit", I), ("go a bit further ahead", I),
                ("creep forward a tad", I), ("scoot up a little", I),
                ("go a touch further", I), ("nudge forward slightly", I),
                ("edge forward a bit", I), ("move up a little bit", I),
                ("roll ahead just a bit", I), ("a little further forward", F),
                ("come forward just a touch", I)],
    "small_b": [("back up a little", I), ("reverse a bit", I), ("ease back a smidge", I),
                ("move back a tad", I), ("go backwards a touch", I),
                ("roll back a little bit", I), ("back off a little", I)],
    "around": [("turn around please", I), ("do a u-turn", I), ("face the other way", I),
               ("spin around", I), ("about face", F), ("turn round", I),
               ("turn yourself around", I), ("flip around to face the opposite way", I),
               ("make a u-turn", I), ("turn all the way around", I)],
    "around_a": [("turn around {a}", I), ("spin around a full {a}", I)],
    "stop": [("stop now", I), ("stay put", I), ("don't move", F),
             ("hold your position please", I), ("freeze", I), ("halt", I),
             ("hold still", I), ("stay where you are", I), ("stop moving", I),
             ("stay there", I), ("stop there", I)],
    "goal_ahead_I": [("I'm {q} in front of you, come to me", S),
                     ("I'm standing straight ahead of you, {q} away, come here", S),
                     ("come to me, I'm {q} dead ahead", I)],
    "goal_ahead_T": [("{T} is {q} ahead of you, go there", S),
                     ("{T} is {q} straight ahead, head over to {it}", S),
                     ("go to {T}, it's {q} in front of you", I),
                     ("{T} is dead ahead, {q} away, go to {it}", S),
                     ("make your way to {T}, {q} straight ahead", I)],
    "goal_behind_I": [("I'm behind you, {q} away, come to me", S),
                      ("I'm standing {q} behind you, come here", S),
                      ("come to me, I'm {q} behind you", I),
                      ("I'm just behind you, about {q}, come over", S)],
    "goal_behind_T": [("{T} is {q} behind you, go to {it}", S),
                      ("go to {T}, {q} behind you", I),
                      ("there's {T} {q} behind you, go over there", S),
                      ("{T} is behind you, about {q}, head to {it}", S)],
    "goal_side_I": [("I'm on your {s}, {q} away, come over", S),
                    ("I'm standing {q} to your {s}, come to me", S),
                    ("come to me, I'm {q} off to your {s}", I),
                    ("I'm over on your {s}, {q} from you, come here", S)],
    "goal_side_T": [("{T} is {q} to your {s}, go there", S),
                    ("go to {T}, {q} on your {s}", I),
                    ("{T} is on your {s} side, {q} away, head to {it}", S),
                    ("there's {T} {q} to the {s} of you, go to {it}", S)],
    "goal_diag_I": [("I'm diagonally in front of you on the {s}, {q} away, come to me", S),
                    ("I'm ahead of you and off to the {s}, {q} away, come here", S)],
    "goal_diag_T": [("{T} is ahead of you and to the {s}, {q} away, go there", S),
                    ("go to {T}, {q} away, ahead and to your {s}", I),
                    ("{T} is {q} away, diagonally forward {s}, head to {it}", S)],
}

OVR = {  # speaker-specific templates (used most of the time when present)
    "tourist": {
        "fwd_q": [("you go front {q}", I), ("go straight {q}", I), ("go to front {q}", I),
                  ("you move forward {q}", I)],
        "fwd_noq": [("you go front", I), ("go to front, go", I)],
        "back_q": [("you go back {q}", I), ("go backward {q}", I)],
        "back_noq": [("you go back", I), ("go to back side", I)],
        "side_q": [("you go {s} side {q}", I), ("go to {s} {q}", I), ("go {q} {s} side", I)],
        "side_noq": [("you go {s} side", I), ("go to {s} side", I)],
        "turn_a": [("you turn {s} {a}", I), ("turn {s} side {a}", I)],
        "turn_noa": [("you turn {s}", I), ("turn to {s} side", I)],
        "slight": [("turn {s} just a little", I), ("you turn a little to {s}", I)],
        "sideamt": [("you move a little to {s}", I), ("go a little {s} side", I)],
        "small_f": [("you go front a little", I), ("go forward only a little", I)],
        "small_b": [("you go back a little", I)],
        "around": [("you turn around", I), ("turn around, other way", I)],
        "stop": [("stop, stop", I), ("no move", I), ("you stop here", I)],
        "diag_q": [("go diagonal front {s}, {q}", I), ("you go front-{s} {q}", I)],
        "goal_ahead_I": [("I am in front of you, {q}. Come", S)],
        "goal_ahead_T": [("{T} is in front, {q}. You go there", S)],
        "goal_behind_I": [("I am behind of you, {q}. Come to me", S)],
        "goal_behind_T": [("{T} is behind you, {q}, you go there", S)],
        "goal_side_I": [("I am at your {s} side, {q}. Come", S)],
        "goal_side_T": [("{T} is {s} side, {q} from you. Go there", S)],
        "goal_diag_I": [("I am front and {s} of you, {q}. Come", S)],
        "goal_diag_T": [("{T} is front and {s}, {q} away. You go there", S)],
    },
    "retired_engineer": {
        "fwd_q": [("proceed forward {q}", I), ("advance {q} along your current heading", I),
                  ("translate forward by {q}", I), ("move forward exactly {q}", I)],
        "back_q": [("reverse {q} while keeping your heading", I),
                   ("back up exactly {q}", I), ("translate backward by {q}", I)],
        "side_q": [("relocate {q} to your {s}", I), ("proceed {q} to your {s}", I)],
        "turn_a": [("yaw {a} to the {s}", I), ("rotate in place {a} to the {s}", I)],
        "turn_noa": [("rotate in place to face your {s}", I)],
        "slight": [("adjust your heading slightly to the {s}", I),
                   ("rotate marginally to the {s}", I)],
        "sideamt": [("shift very slightly to your {s}", I),
                    ("offset a touch to the {s}", I)],
        "small_f": [("advance a short distance", I),
                    ("creep forward a small amount", I)],
        "small_b": [("reverse a small amount", I)],
        "diag_q": [("proceed {q} diagonally, forward-{s}", I)],
        "diag_ang": [("proceed {q} on a bearing {a} to the {s} of your heading", I)],
        "around": [("rotate to face the opposite direction", I)],
        "stop": [("cease all motion", I), ("remain stationary", I)],
    },
    "hurried_nurse": {
        "fwd_q": [("forward {q}", F), ("straight {q}", F), ("{q} forward", F)],
        "back_q": [("back {q}", F), ("reverse {q}", I)],
        "side_q": [("{s} {q}", F), ("{q} {s}", F)],
        "stop": [("stop", I), ("stop there", I)],
    },
    "gamer": {
        "fwd_q": [("push forward {q}", I), ("rush {q} forward", I), ("go forward {q}", I)],
        "around": [("spin around", I), ("do a u-turn", I)],
        "stop": [("freeze", I), ("hold still, bro", I)],
    },
}

SEQ_JOIN2 = [", then ", " and then ", " then ", ", and ", ", after that ", "; then ",
             " and "]
SEQ_JOIN2_ASR = [" then ", " and then ", " uh then ", " and uh ", " ", " and "]
SEQ_FMT3 = ["{a}, then {b}, then {c}", "{a}, {b}, and then {c}",
            "first {a}, then {b}, and finally {c}", "{a}, after that {b}, then {c}"]
SEQ_FMT3_ASR = ["{a} then {b} then {c}", "{a} and then {b} and then {c}",
                "{a} uh {b} then {c}", "first {a} then uh {b} and then {c}"]


def pick_template(st, key, rng, need_end_q=False):
    cands = []
    ov = OVR.get(st.name, {}).get(key)
    if ov and (st.name == "tourist" or rng.random() < 0.7):
        cands = list(ov)
    if not cands:
        cands = list(GEN[key])
    ok = [(t, ty) for (t, ty) in cands if ty in st.types]
    if need_end_q:
        ok = [(t, ty) for (t, ty) in ok if t.endswith("{q}")] or ok
    if not ok:
        ok = [(t, ty) for (t, ty) in GEN[key] if ty in st.types]
    t, ty = rng.choice(ok)
    return t, ty


# ----------------------------------------------------------------------------------------
# Quantities
# ----------------------------------------------------------------------------------------
POOLS = {
    "plain": {"m": [0.3, 0.4, 0.5, 0.75, 0.8, 1, 1.2, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5,
                    1.25, 2.75],
              "cm": [15, 20, 25, 30, 40, 50, 60, 75, 80, 90, 120, 150, 200, 250, 300, 450],
              "ft": [1, 1.5, 2, 2.5, 3, 4, 5, 6, 8, 10, 12, 15, 18],
              "in": [6, 8, 10, 12, 18, 24, 30, 36, 48, 60, 72],
              "yd": [0.5, 1, 1.5, 2, 2.5, 3, 4, 5, 6]},
    "long": {"m": [6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 11, 11.5, 12],
             "cm": [600, 650, 700, 750, 800, 900, 1000, 1100, 1200],
             "ft": [20, 22, 25, 30, 33, 35, 39],
             "in": [240, 250, 300, 360, 400, 450],
             "yd": [7, 8, 9, 10, 11, 12, 13]},
}
ENGINEER_EXTRA = {"plain": [1.35, 2.35, 0.85, 3.6, 4.25, 1.05, 0.65],
                  "long": [6.75, 7.25, 10.4, 8.15]}
ANGLES = [10, 20, 25, 30, 40, 45, 60, 70, 75, 90, 100, 110, 120, 135, 150, 160, 170, 180]
ENGINEER_ANGLES = [12, 22.5, 37.5, 67.5, 105]


def wchoice(rng, pairs):
    tot = sum(w for _, w in pairs)
    r = rng.random() * tot
    for k, w in pairs:
        r -= w
        if r < 0:
            return k
    return pairs[-1][0]


def mkq(st, ctx, rng, lo=0.1, hi=12.0):
    """A distance said by this speaker: {'v': value in unit, 'u': unit}."""
    for _ in range(1000):
        u = wchoice(rng, st.units)
        pool = list(POOLS["long" if ctx == "long" else "plain"][u])
        if st.name == "retired_engineer" and u == "m":
            pool += ENGINEER_EXTRA["long" if ctx == "long" else "plain"]
        v = rng.choice(pool)
        d = v * UNIT_M[u]
        if lo - 1e-9 <= d <= hi + 1e-9:
            return {"v": v, "u": u}
    raise RuntimeError("no quantity")


def mka(st, rng, pool=None):
    pool = list(pool or ANGLES)
    if st.name == "retired_engineer":
        pool += ENGINEER_ANGLES
    return {"v": rng.choice(pool), "u": "deg"}


UNIT_SING = {"cm": ["centimeter", "centimetre"], "ft": ["foot"], "in": ["inch"],
             "yd": ["yard"], "deg": ["degree"]}
UNIT_PLUR = {"cm": ["centimeters", "centimetres"], "ft": ["feet"], "in": ["inches"],
             "yd": ["yards"], "deg": ["degrees"]}
UNIT_ABBR = {"m": ["m"], "cm": ["cm"], "ft": ["ft"], "yd": ["yd"], "deg": ["deg", "°"],
             "in": []}


def unit_word(u, singular, st, rng, digits):
    if digits and st.abbrev and UNIT_ABBR[u] and rng.random() < 0.5:
        ab = UNIT_ABBR[u]
        if u == "deg":
            ab = ["°"] if st.name == "retired_engineer" else (["deg"] if st.name in (
                "teen_texting", "gamer") else [])
            if not ab:
                return unit_word(u, singular, st, rng, False)
        return rng.choice(ab)
    if u == "m":
        if st.name == "tourist":
            return "meter"
        full = [w for w in st.metre_word if w != "m"] or ["meters"]
        if singular:
            return rng.choice(["meter" if "meters" in full or "meter" in full else "metre"])
        return rng.choice([w for w in full if w.endswith("s")] or ["meters"])
    if st.name in ("retired_engineer", "polite_elderly") and u == "cm":
        return "centimetre" if singular else "centimetres"
    if st.name == "asr_transcript" and u == "cm":
        return "centimeter" if singular else "centimeters"
    return rng.choice(UNIT_SING[u] if singular else UNIT_PLUR[u])


def qphrase(q, st, rng, unitless=False):
    v, u = q["v"], q["u"]
    if q.get("form") == "vague":
        head = {2: "a couple of", 3: "a few"}[int(v)]
        return head + " " + ("metres" if "metres" in st.metre_word else "meters")
    words = rng.random() < st.p_words
    if not words:
        if (not unitless and st.name in ("imperial_counter", "busy_parent", "thinking_aloud")
                and v >= 1 and abs(v - int(v) - 0.5) < 1e-9 and rng.random() < 0.35):
            s = "%d 1/2" % int(v)
        else:
            s = digits_str(v)
        if unitless:
            return s
        uw = unit_word(u, abs(v - 1) < 1e-9, st, rng, True)
        if uw == "°":
            return s + uw
        if st.name == "teen_texting" and uw in ("m", "cm", "ft") and rng.random() < 0.6:
            return s + uw
        return s + " " + uw
    hyphen = st.name in ("polite_elderly", "retired_engineer") and rng.random() < 0.5
    phrase, sing = number_words(v, rng, allow_article=(not unitless and u != "deg"),
                                hyphen=hyphen)
    if unitless:
        return phrase
    return phrase + " " + unit_word(u, sing, st, rng, False)


# ----------------------------------------------------------------------------------------
# Parts (the structure).  Distances: {'v','u'} or None (= 1 m).
# ----------------------------------------------------------------------------------------
def P(op, **kw):
    d = {"op": op}
    d.update(kw)
    return d


def dist_m(q):
    return 1.0 if q is None else q["v"] * UNIT_M[q["u"]]


def part_pose_A(p):
    """Closed-form final pose (x, y, theta_deg) of one directive."""
    op = p["op"]
    if op == "fwd":
        return (dist_m(p.get("q")), 0.0, 0.0)
    if op == "back":
        return (-dist_m(p.get("q")), 0.0, 0.0)
    if op == "left":
        return (0.0, dist_m(p.get("q")), 90.0)
    if op == "right":
        return (0.0, -dist_m(p.get("q")), -90.0)
    if op == "diag":
        a = p["side"] * (45.0 if p.get("a") is None else p["a"]["v"])
        d = dist_m(p.get("q"))
        return (d * math.cos(math.radians(a)), d * math.sin(math.radians(a)), a)
    if op == "turn":
        return (0.0, 0.0, p["side"] * (90.0 if p.get("a") is None else p["a"]["v"]))
    if op == "slight":
        return (0.0, 0.0, p["side"] * 15.0)
    if op == "small":
        return (p["dir"] * 0.5, 0.0, 0.0)
    if op == "around":
        return (0.0, 0.0, 180.0)
    if op == "stop":
        return (0.0, 0.0, 0.0)
    if op == "goal":
        b = p["bearing"]
        d = dist_m(p["q"])
        return (d * math.cos(math.radians(b)), d * math.sin(math.radians(b)), float(b))
    raise ValueError(op)


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def compose_A(parts):
    m = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    for p in parts:
        x, y, th = part_pose_A(p)
        c, s = math.cos(math.radians(th)), math.sin(math.radians(th))
        m = matmul(m, [[c, -s, x], [s, c, y], [0.0, 0.0, 1.0]])
    return m[0][2], m[1][2], math.degrees(math.atan2(m[1][0], m[0][0]))


# computation B: its own unit table and a turn-then-move program on complex numbers
_INCH = 0.0254
UNIT_B = {"m": 1.0, "cm": 1.0 / 100.0, "in": _INCH, "ft": 12 * _INCH, "yd": 36 * _INCH}


def program_B(p):
    op = p["op"]
    q = p.get("q")
    d = 1.0 if q is None else q["v"] * UNIT_B[q["u"]]
    if op == "fwd":
        return [("move", d)]
    if op == "back":
        return [("move", -d)]
    if op == "left":
        return [("rot", 90.0), ("move", d)]
    if op == "right":
        return [("rot", -90.0), ("move", d)]
    if op == "diag":
        ang = 45.0 if p.get("a") is None else float(p["a"]["v"])
        return [("rot", ang if p["side"] > 0 else -ang), ("move", d)]
    if op == "turn":
        ang = 90.0 if p.get("a") is None else float(p["a"]["v"])
        return [("rot", ang if p["side"] > 0 else -ang)]
    if op == "slight":
        return [("rot", 15.0 if p["side"] > 0 else -15.0)]
    if op == "small":
        return [("move", 0.5 if p["dir"] > 0 else -0.5)]
    if op == "around":
        return [("rot", 180.0)]
    if op == "stop":
        return []
    if op == "goal":
        return [("rot", float(p["bearing"])), ("move", d)]
    raise ValueError(op)


def compose_B(parts):
    pos, head = 0j, 1 + 0j
    for p in parts:
        for prim, val in program_B(p):
            if prim == "rot":
                head *= cmath.exp(1j * val * math.pi / 180.0)
            else:
                pos += head * val
    return pos.real, pos.imag, math.degrees(cmath.phase(head))


def wrap_deg(t):
    t = round(t, 9)
    t = ((t + 180.0) % 360.0) - 180.0
    if t <= -180.0 + 1e-9:
        t = 180.0
    return t


def fmt4(v):
    s = "%.4f" % v
    return "0.0000" if s == "-0.0000" else s


# ----------------------------------------------------------------------------------------
# Rendering
# ----------------------------------------------------------------------------------------
def side_word(side):
    return "left" if side > 0 else "right"


def cw_word(side, rng):
    return "clockwise" if side < 0 else rng.choice(["counterclockwise", "anticlockwise"])


def fill(t, p, st, rng, unitless=False):
    out = t
    if "{q}" in out:
        out = out.replace("{q}", qphrase(p["q"], st, rng, unitless=unitless))
    if "{a}" in out:
        out = out.replace("{a}", qphrase(p["a"], st, rng))
    if "{s}" in out:
        out = out.replace("{s}", side_word(p["side"]))
    if "{cw}" in out:
        out = out.replace("{cw}", cw_word(p["side"], rng))
    if "{T}" in out:
        out = out.replace("{T}", p["who"][0]).replace("{it}", p["who"][1])
    return out


def part_key(p, pos, prev_op, rng):
    op = p["op"]
    if op == "fwd":
        if p.get("q") is None:
            return "fwd_noq"
        if p.get("nodir"):
            return "fwd_nodir"
        return "fwd_q"
    if op == "back":
        return "back_q" if p.get("q") is not None else "back_noq"
    if op in ("left", "right"):
        return "side_q" if p.get("q") is not None else "side_noq"
    if op == "diag":
        if p.get("a") is not None:
            return "diag_ang"
        return "diag_q" if p.get("q") is not None else "diag_noq"
    if op == "turn":
        if p.get("cw"):
            return "turn_cw_a" if p.get("a") is not None else "turn_cw_noa"
        return "turn_a" if p.get("a") is not None else "turn_noa"
    if op == "slight":
        return "slight" if p.get("verb") == "turn" else "sideamt"
    if op == "small":
        return "small_f" if p["dir"] > 0 else "small_b"
    if op == "around":
        return "around_a" if p.get("a") is not None else "around"
    if op == "stop":
        return "stop"
    if op == "goal":
        b = p["bearing"]
        base = {0: "goal_ahead", 180: "goal_behind", 90: "goal_side", -90: "goal_side",
                45: "goal_diag", -45: "goal_diag"}[b]
        return base + ("_I" if p["who"] == "I" else "_T")
    raise ValueError(op)


def render_part(p, st, rng, pos=0, prev_op=None, unitless=False):
    key = part_key(p, pos, prev_op, rng)
    q = dict(p)
    if q["op"] in ("left", "right"):
        q["side"] = 1 if q["op"] == "left" else -1
    if q["op"] == "goal" and q["bearing"] in (90, -90, 45, -45):
        q["side"] = 1 if q["bearing"] > 0 else -1
    t, ty = pick_template(st, key, rng, need_end_q=unitless)
    if unitless and not t.endswith("{q}"):
        unitless = False
    return fill(t, q, st, rng, unitless=unitless), ty, unitless


def render_correction(spec, st, rng):
    ctype = spec["ctype"]
    A = spec["abandoned"][0]
    Fp = spec["parts"][0]
    sep = rng.choice([", ", "... ", " -- "])
    unit_optional = False
    if ctype == "dist":
        unitless = rng.random() < 0.4
        a_txt, ty, unit_optional = render_part(A, st, rng, unitless=unitless)
        b = rng.choice(["no, make that {q2}", "sorry, I mean {q2}", "actually, {q2}",
                        "no wait, {q2}", "hmm, no, {q2}"])
        b = b.replace("{q2}", qphrase(Fp["q"], st, rng))
    elif ctype == "side":
        a_txt, ty, _ = render_part(A, st, rng)
        s1 = "left" if A["op"] == "left" else "right"
        s2 = "left" if Fp["op"] == "left" else "right"
        b = rng.choice(["no wait, to the {s2}", "sorry, I meant {s2}",
                        "no, the other way, {s2}", "hang on, {s2}, not {s1}"])
        b = b.replace("{s2}", s2).replace("{s1}", s1)
    elif ctype == "turnside":
        a_txt, ty, _ = render_part(A, st, rng)
        s2 = side_word(Fp["side"])
        b = rng.choice(["sorry, {s2}", "no, I mean {s2}", "wait, make that {s2}",
                        "oops, {s2}"]).replace("{s2}", s2)
    elif ctype == "turnangle":
        a_txt, ty, _ = render_part(A, st, rng)
        b = rng.choice(["actually, make it {a2}", "no, {a2}", "sorry, I mean {a2}"])
        b = b.replace("{a2}", qphrase(Fp["a"], st, rng))
    elif ctype == "op":
        a_txt, ty, _ = render_part(A, st, rng)
        b = rng.choice(["actually, never mind, just turn around",
                        "no wait, forget that, turn around instead",
                        "hmm, no, just do a u-turn"])
    elif ctype == "goalside":
        a_txt, ty, _ = render_part(A, st, rng)
        s1, s2 = side_word(1 if A["bearing"] > 0 else -1), side_word(
            1 if Fp["bearing"] > 0 else -1)
        b = rng.choice(["no, sorry, on your {s2}", "wait, I mean your {s2}",
                        "oops, to your {s2}, not your {s1}"])
        b = b.replace("{s2}", s2).replace("{s1}", s1)
    elif ctype == "backfwd":
        a_txt, ty, _ = render_part(A, st, rng)
        b = rng.choice(["no, sorry, forward {q}", "wait, I mean forward {q}",
                        "oops, not backwards, forward {q}"])
        b = b.replace("{q}", qphrase(Fp["q"], st, rng))
    else:
        raise ValueError(ctype)
    return a_txt + sep + b, "stmt", unit_optional


CONTRACTIONS = [("i'm", "i am"), ("it's", "it is"), ("there's", "there is"),
                ("don't", "do not"), ("you're", "you are"), ("that's", "that is"),
                ("let's", "let us"), ("we're", "we are"), ("she's", "she is"),
                ("floor's", "floor is"), ("deck's", "deck is"),
                ("everyone's", "everyone is"), ("gotta", "got to")]


def asr_transform(text):
    t = text.lower().replace("--", " ")
    for a, b in CONTRACTIONS:
        t = re.sub(r"\b%s\b" % re.escape(a), b, t)
    t = t.replace("'", "").replace("-", " ")
    t = re.sub(r"[^a-z0-9 ]", " ", t)
    return re.sub(r"\s+", " ", t).strip()


def teen_transform(text, rng):
    t = text.lower()
    t = re.sub(r"\bi'm\b", "im", t)
    t = re.sub(r"\bit's\b", "its", t)
    t = re.sub(r"\bdon't\b", "dont", t)
    t = re.sub(r"\byour\b", "ur", t)
    t = re.sub(r"\byou\b", "u", t)
    t = re.sub(r"\bplease\b", "pls", t)
    if rng.random() < 0.35:
        t = re.sub(r"\bforward\b", "fwd", t)
    elif rng.random() < 0.1:
        t = re.sub(r"\bforward\b", "foward", t)
    if rng.random() < 0.08:
        t = re.sub(r"\bturn\b", "trun", t, count=1)
    t = t.replace(" -- ", " ").replace("...", " ")
    t = re.sub(r"(?<!\d)[.,;:]|[.,;:](?!\d)", "", t)  # keep decimal points
    return re.sub(r"\s+", " ", t).strip()


def capitalise(text):
    text = text[0].upper() + text[1:]
    text = re.sub(r"(^|[^.][.!?] )([a-z])", lambda m: m.group(1) + m.group(2).upper(), text)
    text = re.sub(r"\bi\b", "I", text)
    text = re.sub(r"\bi'm\b", "I'm", text)
    return text


def render(spec, st, setting, rng):
    kind = spec["kind"]
    asr = st.name == "asr_transcript"
    unit_optional = False
    if kind in ("sequence2", "sequence3"):
        bodies = []
        prev = None
        first_ty = "imp"
        for i, p in enumerate(spec["parts"]):
            txt, ty, _ = render_part(p, st, rng, pos=i, prev_op=prev)
            if i == 0:
                first_ty = ty
            bodies.append(txt)
            prev = p["op"]
        if kind == "sequence2":
            j = rng.choice(SEQ_JOIN2_ASR if asr else SEQ_JOIN2)
            body = bodies[0] + j + bodies[1]
        else:
            f = rng.choice(SEQ_FMT3_ASR if asr else SEQ_FMT3)
            if f.startswith("first") and st.name == "polite_elderly":
                f = SEQ_FMT3[0]
            body = f.format(a=bodies[0], b=bodies[1], c=bodies[2])
        ty = first_ty
    elif kind == "correction":
        body, ty, unit_optional = render_correction(spec, st, rng)
    else:
        body, ty, _ = render_part(spec["parts"][0], st, rng)
    pre, suf = st.wraps[ty]
    suffixes = [x for x in suf if not (body.endswith("please") and "please" in x)] or [""]
    text = rng.choice(pre) + body + rng.choice(suffixes)
    if rng.random() < st.remark_p:
        rem = rng.choice(REMARKS[setting])
        if rng.random() < 0.6:
            text = rem + ". " + text
        elif text[-1] in ".!?":
            text = text + " " + rem + "."
        else:
            text = text + ". " + rem + "."
    if asr:
        text = asr_transform(text)
    elif st.name == "teen_texting":
        text = teen_transform(text, rng)
    else:
        text = capitalise(re.sub(r"\s+", " ", text).strip())
        text = text.replace(" -- ", " \u2014 ")
    return text, unit_optional


# ----------------------------------------------------------------------------------------
# Specs per kind
# ----------------------------------------------------------------------------------------
def goal_who(setting, rng, allow_I=True):
    if allow_I and rng.random() < 0.45:
        return "I"
    return rng.choice(THINGS[setting])


def make_spec(kind, variant, st, setting, rng):
    sp = {"kind": kind, "abandoned": []}
    side = lambda: rng.choice([1, -1])
    if kind in ("forward", "backward", "left", "right"):
        op = {"forward": "fwd", "backward": "back", "left": "left", "right": "right"}[kind]
        if variant == "noq":
            p = P(op, q=None)
        elif variant == "vague":
            p = P(op, q={"v": rng.choice([2, 3]), "u": "m", "form": "vague"})
        elif variant == "nodir":
            p = P(op, q=mkq(st, "plain", rng, hi=5.9), nodir=True)
        else:
            p = P(op, q=mkq(st, "plain", rng, hi=5.9))
        sp["parts"] = [p]
    elif kind == "long_move":
        op = variant
        sp["parts"] = [P(op, q=mkq(st, "long", rng, lo=6.0, hi=12.0))]
    elif kind == "implicit_goal":
        b = variant
        sp["parts"] = [P("goal", bearing=b, q=(mkq(st, "plain", rng, lo=0.5, hi=8.0)
                                               if rng.random() > 0.06 else
                                               {"v": rng.choice([2, 3]), "u": "m",
                                                "form": "vague"}),
                         who=goal_who(setting, rng))]
    elif kind == "turn":
        s = side()
        cw = rng.random() < 0.3
        a = mka(st, rng) if variant == "angle" else None
        sp["parts"] = [P("turn", side=s, a=a, cw=cw)]
    elif kind == "slight_turn":
        sp["parts"] = [P("slight", side=side(), verb="turn")]
    elif kind == "side_amount":
        sp["parts"] = [P("slight", side=side(), verb="side")]
    elif kind == "small_move":
        sp["parts"] = [P("small", dir=variant)]
    elif kind == "turn_around":
        a = {"v": 180, "u": "deg"} if variant == "angle" else None
        sp["parts"] = [P("around", a=a)]
    elif kind == "stop":
        sp["parts"] = [P("stop")]
    elif kind == "diagonal":
        s = side()
        if variant == "noq":
            sp["parts"] = [P("diag", side=s, q=None, a=None)]
        elif variant == "angle":
            sp["parts"] = [P("diag", side=s, q=mkq(st, "plain", rng, lo=0.5, hi=6.0),
                             a={"v": rng.choice([20, 30, 45, 60]), "u": "deg"})]
        else:
            sp["parts"] = [P("diag", side=s, q=mkq(st, "plain", rng, lo=0.5, hi=8.0),
                             a=None)]
    elif kind == "correction":
        sp["ctype"] = variant
        if variant == "dist":
            op = rng.choice(["fwd", "back", "left", "right", "fwd"])
            q1 = mkq(st, "plain", rng, lo=0.3, hi=5.0)
            for _ in range(100):
                q2 = mkq(st, "plain", rng, lo=0.3, hi=5.0)
                if q2["u"] == q1["u"] and q2["v"] != q1["v"]:
                    break
            else:
                q2 = {"v": q1["v"] + 1, "u": q1["u"]}
            sp["abandoned"] = [P(op, q=q1)]
            sp["parts"] = [P(op, q=q2)]
        elif variant == "side":
            op1 = rng.choice(["left", "right"])
            op2 = "right" if op1 == "left" else "left"
            q = mkq(st, "plain", rng, lo=0.3, hi=5.0)
            sp["abandoned"] = [P(op1, q=q)]
            sp["parts"] = [P(op2, q=q, voiced=False)]
        elif variant == "turnside":
            s = side()
            sp["abandoned"] = [P("turn", side=s, a=None, cw=False)]
            sp["parts"] = [P("turn", side=-s, a=None, cw=False)]
        elif variant == "turnangle":
            s = side()
            a1 = {"v": rng.choice([30, 45, 60]), "u": "deg"}
            a2 = {"v": rng.choice([20, 90, 120]), "u": "deg"}
            sp["abandoned"] = [P("turn", side=s, a=a1, cw=False)]
            sp["parts"] = [P("turn", side=s, a=a2, cw=False)]
        elif variant == "op":
            sp["abandoned"] = [P("fwd", q=mkq(st, "plain", rng, lo=0.5, hi=5.0))]
            sp["parts"] = [P("around", a=None)]
        elif variant == "goalside":
            b = rng.choice([90, -90])
            q = mkq(st, "plain", rng, lo=0.5, hi=6.0)
            who = goal_who(setting, rng)
            sp["abandoned"] = [P("goal", bearing=b, q=q, who=who)]
            sp["parts"] = [P("goal", bearing=-b, q=q, who=who, voiced=False)]
        elif variant == "backfwd":
            q = mkq(st, "plain", rng, lo=0.3, hi=5.0)
            sp["abandoned"] = [P("back", q=q)]
            sp["parts"] = [P("fwd", q=q)]
    elif kind in ("sequence2", "sequence3"):
        sp["parts"] = build_sequence(variant, st, rng)
    else:
        raise ValueError(kind)
    return sp


def seq_part(code, st, rng, prev):
    qq = lambda: mkq(st, "plain", rng, lo=0.3, hi=5.0)
    s = rng.choice([1, -1])
    if code == "fwd":
        if rng.random() < 0.08:
            return P("fwd", q=None)
        nodir = prev in ("turn", "slight", "around") and rng.random() < 0.4
        return P("fwd", q=qq(), nodir=nodir)
    if code == "back":
        return P("back", q=qq())
    if code == "side":
        return P("left" if s > 0 else "right", q=qq())
    if code == "turn":
        return P("turn", side=s, a=(mka(st, rng) if rng.random() < 0.5 else None),
                 cw=rng.random() < 0.2)
    if code == "turnA":
        return P("turn", side=s, a=mka(st, rng), cw=False)
    if code == "around":
        return P("around", a=None)
    if code == "slight":
        return P("slight", side=s, verb="turn")
    if code == "diag":
        return P("diag", side=s, q=qq(), a=None)
    if code == "small":
        return P("small", dir=1)
    raise ValueError(code)


SEQ2_PATTERNS = [(("turn", "fwd"), 10), (("fwd", "turn"), 5), (("fwd", "side"), 7),
                 (("back", "turn"), 3), (("around", "fwd"), 4), (("slight", "fwd"), 3),
                 (("side", "fwd"), 4), (("fwd", "back"), 2), (("diag", "turn"), 2),
                 (("small", "turn"), 2), (("fwd", "around"), 3), (("back", "side"), 2),
                 (("turnA", "back"), 1), (("side", "side"), 2)]
SEQ3_PATTERNS = [(("fwd", "turn", "fwd"), 6), (("turn", "fwd", "turn"), 3),
                 (("fwd", "side", "side"), 2), (("back", "turn", "fwd"), 2),
                 (("around", "fwd", "turn"), 2), (("side", "fwd", "around"), 1),
                 (("fwd", "slight", "fwd"), 2), (("turn", "fwd", "side"), 2)]


def build_sequence(pattern, st, rng):
    parts, prev = [], None
    for code in pattern:
        p = seq_part(code, st, rng, prev)
        parts.append(p)
        prev = p["op"]
    return parts


def variants_for(kind, n, rng):
    """Pre-assigned sub-variants so the sub-mix is exact."""
    def expand(pairs):
        out = []
        for v, c in pairs:
            out += [v] * c
        rng.shuffle(out)
        assert len(out) == n, (kind, len(out), n)
        return out
    if kind == "forward":
        return expand([("q", 11), ("noq", 2), ("nodir", 2), ("vague", 1)])
    if kind in ("backward", "left", "right"):
        return expand([("q", 10), ("noq", 2), ("vague", 1)])
    if kind == "long_move":
        return expand([("fwd", 20), ("back", 4), ("left", 3), ("right", 3)])
    if kind == "implicit_goal":
        return expand([(0, 8), (180, 10), (90, 9), (-90, 9), (45, 2), (-45, 2)])
    if kind == "turn":
        return expand([("angle", 15), ("noangle", 10)])
    if kind == "small_move":
        return expand([(1, 10), (-1, 5)])
    if kind == "turn_around":
        return expand([("plain", 9), ("angle", 1)])
    if kind == "diagonal":
        return expand([("q", 9), ("noq", 2), ("angle", 4)])
    if kind == "correction":
        return expand([("dist", 2), ("backfwd", 1), ("side", 2), ("turnside", 2),
                       ("turnangle", 1), ("op", 1), ("goalside", 1)])
    if kind == "sequence2":
        return expand(SEQ2_PATTERNS)
    if kind == "sequence3":
        return expand(SEQ3_PATTERNS)
    return [None] * n


# ----------------------------------------------------------------------------------------
# Independent wording checks
# ----------------------------------------------------------------------------------------
W_ONES = {w: i for i, w in enumerate(ONES_LIST)}
W_ONES["nought"] = 0
W_TENS = {w: i * 10 for i, w in enumerate(TENS_LIST) if w}
W_DIG = {"zero": 0, "oh": 0, "nought": 0, "one": 1, "two": 2, "three": 3, "four": 4,
         "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9}
UNIT_TOK = {"m": "m", "meter": "m", "meters": "m", "metre": "m", "metres": "m",
            "cm": "cm", "centimeter": "cm", "centimeters": "cm", "centimetre": "cm",
            "centimetres": "cm", "ft": "ft", "foot": "ft", "feet": "ft", "inch": "in",
            "inches": "in", "yard": "yd", "yards": "yd", "yd": "yd", "degree": "deg",
            "degrees": "deg", "deg": "deg", "°": "deg"}
STRAY = ["half", "quarter", "quarters", "couple", "few", "dozen", "hundred", "thousand",
         "point"]
L_WORDS = ["left", "counterclockwise", "anticlockwise"]
R_WORDS = ["right", "clockwise"]
B_WORDS = ["back", "backward", "backwards", "reverse", "behind"]


def tokenize(text):
    t = text.lower().replace("\u2019", "'")
    return re.findall(r"\d+/\d+|\d+(?:\.\d+)?|[a-z]+(?:'[a-z]+)*|°", t)


def extract_numbers(toks):
    out = []
    n = len(toks)
    at = lambda k: toks[k] if k < n else ""

    def tail(val, j):
        if toks[j:j + 3] == ["and", "a", "half"]:
            return val + 0.5, j + 3
        if toks[j:j + 3] == ["and", "a", "quarter"]:
            return val + 0.25, j + 3
        if toks[j:j + 3] == ["and", "three", "quarters"]:
            return val + 0.75, j + 3
        return val, j

    def decimals(j):
        ds = ""
        while at(j) in W_DIG:
            ds += str(W_DIG[at(j)])
            j += 1
        return ds, j

    def int_words_at(i):
        total, cur, j, last = 0, 0, i, None
        while True:
            w = at(j)
            if w == "a" and last is None and at(j + 1) in ("hundred", "thousand"):
                cur, j, last = 1, j + 1, "num"
            elif w in W_ONES and last not in ("ones",) and not (
                    last == "tens" and W_ONES[w] > 9):
                cur += W_ONES[w]
                j, last = j + 1, "ones"
            elif w in W_TENS and last not in ("ones", "tens"):
                cur += W_TENS[w]
                j, last = j + 1, "tens"
            elif w == "hundred" and last is not None:
                cur = (cur or 1) * 100
                j, last = j + 1, "scale"
            elif w == "thousand" and last is not None:
                total += (cur or 1) * 1000
                cur = 0
                j, last = j + 1, "scale"
            elif w == "and" and last == "scale" and (at(j + 1) in W_ONES or
                                                     at(j + 1) in W_TENS):
                j, last = j + 1, "and"
            else:
                break
        return total + cur, j

    i = 0
    while i < n:
        t = toks[i]
        val, j = None, i
        if re.fullmatch(r"\d+/\d+", t):
            a, b = t.split("/")
            val, j = int(a) / int(b), i + 1
        elif re.fullmatch(r"\d+(?:\.\d+)?", t):
            val, j = float(t), i + 1
            if re.fullmatch(r"\d+/\d+", at(j)):
                a, b = at(j).split("/")
                val, j = val + int(a) / int(b), j + 1
            else:
                val, j = tail(val, j)
        elif t in W_ONES or t in W_TENS or (t == "a" and at(i + 1) in ("hundred",
                                                                        "thousand")):
            val, j = int_words_at(i)
            if at(j) == "quarters" and at(j + 1) == "of" and at(j + 2) in ("a", "an"):
                val, j = val / 4.0, j + 3
            elif at(j) == "point":
                ds, j2 = decimals(j + 1)
                if not ds:
                    out.append((float("nan"), None))
                    i = j + 1
                    continue
                val, j = val + float("0." + ds), j2
            else:
                val, j = tail(val, j)
        elif t == "point" and at(i + 1) in W_DIG:
            ds, j = decimals(i + 1)
            val = float("0." + ds)
        elif t == "half" and at(i + 1) in ("a", "an"):
            val, j = 0.5, i + 2
        elif (t == "a" and at(i + 1) == "quarter" and at(i + 2) == "of"
              and at(i + 3) in ("a", "an")):
            val, j = 0.25, i + 4
        elif t == "a" and at(i + 1) == "couple":
            val, j = 2.0, i + 2
            if at(j) == "of":
                j += 1
        elif t == "a" and at(i + 1) == "few":
            val, j = 3.0, i + 2
        elif t in ("a", "an") and at(i + 1) in UNIT_TOK and len(at(i + 1)) > 3:
            val, j = 1.0, i + 1
        elif t in STRAY:
            out.append((float("nan"), None))
            i += 1
            continue
        if val is None:
            i += 1
            continue
        unit = UNIT_TOK.get(at(j))
        if unit:
            j += 1
        out.append((val, unit))
        i = j
    return out


def expected_numbers(spec):
    """[(value, unit, unit_required)] in the order the structure voices them."""
    exp = []
    allp = [(p, True) for p in spec["abandoned"]] + [(p, False) for p in spec["parts"]]
    for p, abandoned in allp:
        if p.get("voiced", True) is False:
            continue
        if p.get("q") is not None:
            exp.append((float(p["q"]["v"]), p["q"]["u"], not abandoned))
        if p.get("a") is not None:
            exp.append((float(p["a"]["v"]), "deg", not abandoned))
    return exp


def match_numbers(found, exp, unit_optional):
    found = list(found)
    rest = []
    for v, u, req in exp:
        hit = None
        for k, (fv, fu) in enumerate(found):
            if abs(fv - v) < 1e-9 and fu == u:
                hit = k
                break
        if hit is None:
            rest.append((v, u, req))
        else:
            found.pop(hit)
    for v, u, req in rest:
        if req or not unit_optional:
            return False, "missing %r %s (found left %r)" % (v, u, found)
        hit = None
        for k, (fv, fu) in enumerate(found):
            if abs(fv - v) < 1e-9 and fu is None:
                hit = k
                break
        if hit is None:
            return False, "missing unitless %r" % v
        found.pop(hit)
    if found:
        return False, "stray numbers %r" % found
    return True, ""


def need_flags(spec):
    L = R = B = False
    for p in spec["abandoned"] + spec["parts"]:
        op = p["op"]
        if op == "left":
            L = True
        elif op == "right":
            R = True
        elif op == "back":
            B = True
        elif op == "small" and p["dir"] < 0:
            B = True
        elif op in ("diag", "turn", "slight"):
            if p["side"] > 0:
                L = True
            else:
                R = True
        elif op == "goal":
            b = p["bearing"]
            if b in (90, 45):
                L = True
            elif b in (-90, -45):
                R = True
            elif b == 180:
                B = True
    return L, R, B


def norm(text):
    return re.sub(r"[^a-z0-9]+", " ", text.lower()).strip()


def kind_sanity(spec, pose):
    kind = spec["kind"]
    x, y, th = pose
    parts = spec["parts"]
    d = math.hypot(x, y)
    if kind in ("forward", "backward", "left", "right"):
        want = {"forward": 0, "backward": 0, "left": 90, "right": -90}[kind]
        sign_ok = {"forward": x > 0, "backward": x < 0, "left": y > 0, "right": y < 0}[kind]
        return abs(th - want) < 1e-6 and sign_ok and 0.1 - 1e-9 <= d < 6.0
    if kind == "long_move":
        return 6.0 - 1e-9 <= d <= 12.0 + 1e-9 and len(parts) == 1 and parts[0]["op"] in (
            "fwd", "back", "left", "right")
    if kind in ("slight_turn", "side_amount"):
        return d < 1e-9 and abs(abs(th) - 15) < 1e-6
    if kind == "turn":
        return d < 1e-9 and 0 < abs(th) <= 180
    if kind == "turn_around":
        return d < 1e-9 and abs(th - 180) < 1e-6
    if kind == "small_move":
        return abs(abs(x) - 0.5) < 1e-9 and abs(y) < 1e-9 and abs(th) < 1e-9
    if kind == "stop":
        return d < 1e-9 and abs(th) < 1e-9
    if kind == "implicit_goal":
        p = parts[0]
        return p["op"] == "goal" and abs(wrap_deg(th - p["bearing"])) < 1e-6 and d > 0.1
    if kind == "diagonal":
        return 0 < abs(th) < 90 and d > 0.1
    if kind == "correction":
        return len(spec["abandoned"]) >= 1 and len(parts) == 1
    if kind == "sequence2":
        return len(parts) == 2
    if kind == "sequence3":
        return len(parts) == 3
    return False


def check_row(row, seen):
    errs = []
    spec, text = row["spec"], row["text"]
    kind = spec["kind"]
    if "\t" in text or "\n" in text or "\r" in text:
        errs.append("tab/newline in text")
    if text != text.strip() or "  " in text or not text:
        errs.append("whitespace")
    nt = norm(text)
    if nt in seen:
        errs.append("duplicate text")
    if nt in [norm(e) for e in COMMANDS_MD_EXAMPLES]:
        errs.append("equals a COMMANDS.md example")
    # parts vs kind
    want_parts = {"sequence2": 2, "sequence3": 3}.get(kind, 1)
    if row["parts"] != want_parts or len(spec["parts"]) != want_parts:
        errs.append("parts/kind mismatch")
    # poses
    a = compose_A(spec["parts"])
    b = compose_B(spec["parts"])
    if (abs(a[0] - b[0]) > 1e-9 or abs(a[1] - b[1]) > 1e-9
            or abs(wrap_deg(a[2] - b[2])) > 1e-7):
        errs.append("pose A %r != B %r" % (a, b))
    pose = (a[0], a[1], wrap_deg(a[2]))
    if (fmt4(pose[0]), fmt4(pose[1]), fmt4(pose[2])) != (row["x"], row["y"], row["th"]):
        errs.append("written pose differs")
    if not kind_sanity(spec, pose):
        errs.append("kind sanity %r" % (pose,))
    # magnitudes
    for p in spec["abandoned"] + spec["parts"]:
        if p.get("q") is not None and not (0.1 - 1e-9 <= dist_m(p["q"]) <= 12 + 1e-9):
            errs.append("distance out of range")
        if p.get("a") is not None and not (0 < p["a"]["v"] <= 180):
            errs.append("angle out of range")
    # numbers and units
    toks = tokenize(text)
    found = extract_numbers(toks)
    if any(v != v for v, _ in found):
        errs.append("unparsed number word")
    else:
        ok, why = match_numbers(found, expected_numbers(spec), row["unit_optional"])
        if not ok:
            errs.append("numbers: " + why)
    n_units = sum(1 for t in toks if t in UNIT_TOK)
    if n_units != sum(1 for _, u in found if u is not None):
        errs.append("stray or missing unit word")
    # directions
    L, R, B = need_flags(spec)
    hasL = any(t in L_WORDS for t in toks)
    hasR = any(t in R_WORDS for t in toks)
    hasB = any(t in B_WORDS for t in toks)
    if (L, R, B) != (hasL, hasR, hasB):
        errs.append("direction words need %r have %r" % ((L, R, B), (hasL, hasR, hasB)))
    # transcript rows
    if row["speaker"] == "asr_transcript" and not re.fullmatch(r"[a-z ]+", text):
        errs.append("transcript not plain lower-case words")
    return errs


# ----------------------------------------------------------------------------------------
# Main
# ----------------------------------------------------------------------------------------
def build():
    rng = random.Random(SEED)
    kinds = []
    variants = {}
    for k, c in KIND_COUNTS:
        kinds += [k] * c
        variants[k] = variants_for(k, c, rng)
    assert len(kinds) == TOTAL
    rng.shuffle(kinds)
    others = [s for s in SPEAKERS if s != "asr_transcript"]
    speakers = ["asr_transcript"] * N_ASR
    i = 0
    while len(speakers) < TOTAL:
        speakers.append(others[i % len(others)])
        i += 1
    rng.shuffle(speakers)
    settings = [SETTINGS[i % len(SETTINGS)] for i in range(TOTAL)]
    rng.shuffle(settings)

    rows, seen = [], []
    seen_set = {}
    vidx = collections.Counter()
    examples = [norm(e) for e in COMMANDS_MD_EXAMPLES]
    for kind, spk, setting in zip(kinds, speakers, settings):
        st = STYLES[spk]
        variant = variants[kind][vidx[kind]]
        vidx[kind] += 1
        for attempt in range(400):
            spec = make_spec(kind, variant, st, setting, rng)
            text, unit_optional = render(spec, st, setting, rng)
            nt = norm(text)
            if nt in seen_set or nt in examples:
                continue
            break
        else:
            raise RuntimeError("could not make a unique text for %s" % kind)
        seen_set[nt] = True
        a = compose_A(spec["parts"])
        rows.append({"spec": spec, "text": text, "speaker": spk, "setting": setting,
                     "parts": len(spec["parts"]), "unit_optional": unit_optional,
                     "x": fmt4(a[0]), "y": fmt4(a[1]), "th": fmt4(wrap_deg(a[2]))})
    return rows


def main():
    rows = build()
    errors = []
    seen = {}
    for n, r in enumerate(rows):
        for e in check_row(r, seen):
            errors.append("row %d (%s/%s): %s" % (n + 1, r["spec"]["kind"], r["speaker"], e))
        seen[norm(r["text"])] = True
    counts = collections.Counter(r["spec"]["kind"] for r in rows)
    for k, c in KIND_COUNTS:
        if counts[k] != c:
            errors.append("kind %s has %d, want %d" % (k, counts[k], c))
    if len(rows) != TOTAL:
        errors.append("row count %d" % len(rows))
    spk = collections.Counter(r["speaker"] for r in rows)
    if spk["asr_transcript"] != N_ASR or len(spk) < 10:
        errors.append("speaker mix %r" % spk)
    if errors:
        for e in errors:
            print("REFUSED:", e, file=sys.stderr)
        print("nothing written", file=sys.stderr)
        sys.exit(1)

    lines = ["command\tx_m\ty_m\ttheta_deg\tparts\tkind"]
    for r in rows:
        lines.append("\t".join([r["text"], r["x"], r["y"], r["th"], str(r["parts"]),
                                r["spec"]["kind"]]))
    data = ("\n".join(lines) + "\n").encode("utf-8")
    with open(OUT_PATH, "wb") as f:
        f.write(data)

    # mix report
    print("wrote %s: %d rows" % (OUT_PATH, len(rows)))
    print("by kind:")
    for k, _ in KIND_COUNTS:
        print("  %-14s %3d" % (k, counts[k]))
    print("by parts:", dict(sorted(collections.Counter(r["parts"] for r in rows).items())))
    print("by setting:")
    for s, c in sorted(collections.Counter(r["setting"] for r in rows).items()):
        print("  %-26s %3d" % (s, c))
    print("by speaker:")
    for s in SPEAKERS:
        print("  %-18s %3d" % (s, spk[s]))
    units = collections.Counter()
    plain_units = collections.Counter()
    for r in rows:
        for p in r["spec"]["abandoned"] + r["spec"]["parts"]:
            if p.get("q") is not None:
                units[p["q"]["u"]] += 1
                if r["spec"]["kind"] in ("forward", "backward", "left", "right",
                                         "long_move"):
                    plain_units[p["q"]["u"]] += 1
            if p.get("a") is not None:
                units["deg"] += 1
    print("distance/angle quantities by unit (all rows):", dict(sorted(units.items())))
    print("units in plain and long moves:", dict(sorted(plain_units.items())))
    dig = sum(1 for r in rows if re.search(r"\d", r["text"]))
    wordnum = sum(1 for r in rows if any(
        t in W_ONES or t in W_TENS or t in ("half", "couple", "few", "point")
        for t in tokenize(r["text"])))
    frac = sum(1 for r in rows if re.search(r"\d\.\d|\d/\d|\bhalf\b|\bquarters?\b|\bpoint\b",
                                            r["text"]))
    print("rows with digits: %d, with number words: %d, with fractions/decimals: %d"
          % (dig, wordnum, frac))


if __name__ == "__main__":
    main()
