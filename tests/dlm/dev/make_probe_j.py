#!/usr/bin/env python3
"""Probe set J: an independent, blind test set of natural-language robot motion commands.

Who wrote it, from what
    A helper session of the project wrote this generator having read exactly one project
    file, shared/COMMANDS.md (the motion conventions: the ground truth for every pose).  No
    project code, data, tests, docs or other probe sets were opened.  Python 3 standard
    library only.

Output
    probe_j_commands.tsv next to this script: UTF-8, '\\n' line endings, a header line
        command <TAB> x_m <TAB> y_m <TAB> theta_deg <TAB> parts <TAB> kind
    and exactly 300 rows.  x_m is forward and y_m to the robot's left, in metres; theta_deg
    is counter-clockwise, in degrees; the final pose is in the robot's start frame (REP-103).
    Four decimals; theta wrapped to (-180, 180]; negative zero printed as 0.0000.  parts is
    the number of parts of a sequence (2 or 3), 1 otherwise (a correction counts its final
    intention, which is always one directive).  kind is one of forward backward left right
    diagonal turn slight_turn turn_around small_move side_amount long_move implicit_goal
    stop sequence2 sequence3 correction.

How to run
    cd tests/dlm/dev && python3 make_probe_j.py
    Deterministic: one random.Random(SEED), lists and insertion-ordered dicts only (no set
    or hash order reaches the output), so the file is byte-identical on every run, whatever
    PYTHONHASHSEED.  It prints counts and the sha256 of the file, never a row.

How it is built
    1. A plan fixes, per kind, how many rows, which sub-variants, how many are speech-
       recogniser transcripts, typed rows with a typo, and transcripts with a
       misrecognised word.  Every row also gets one of 12 speakers and one of 7 settings.
    2. Each row is first built as a STRUCTURE: a list of parts, each a COMMANDS.md
       directive with its parameters (quantities keep number, unit and number form); a
       correction also keeps the abandoned directive and whether the correction restates
       the amount only, the side only, or the whole directive.
    3. The wording is generated from the structure as labelled segments (frame = filler
       and politeness, part, conn = connector, abandoned, final), joined into the text.
       Transcript rows are lower-cased, stripped of punctuation and use number words only.
    4. The pose is computed twice, independently:
       (a) from the structure: each directive's COMMANDS.md pose as a 3x3 homogeneous
           SE(2) matrix, composed part by part (the structure's own unit table);
       (b) from the wording: a separate parser re-reads every part segment (its own unit
           table, number-word grammar, homophone table and nearest-word spelling repair),
           decides the directive, side, amount and angle, and replays the parts with
           complex numbers (position += heading * local displacement).
       The script raises and writes nothing if (a) and (b) differ by more than 1e-9.

Checks (any failure raises; the file is written only after all pass, then re-read)
    - pose (a) == pose (b) within 1e-9 (x, y in metres, theta in degrees, wrapped);
    - per part, the parsed directive, side, amount, angle and "direction said" flag equal
      the structure's; for a correction, the abandoned part parses to the abandoned
      directive and differs in pose from the final intention;
    - kind: the planned kind == the kind derived from the structure == the kind the parser
      derives from the wording; parts: structure == parsed part segments == column;
    - numbers with no unit, units with no number, "half" without "a", a misspelling close
      to two different words: refused by the parser;
    - a missing side word (turn, left, right, diagonal, slight turn, side amount), both
      left and right, or both forward and backward in one part: refused;
    - framing, filler and connector segments: no digits, and no motion, direction, number,
      unit, stop or "small amount" word, nor a homophone or one-letter misspelling of one;
    - magnitudes: every distance 0.1-12 m, every angle in (0, 180], implicit goals at most
      12 m away, long moves 6-12 m, plain moves under 6 m, diagonal angles 10-80 degrees,
      and every row's final position (sequences included) at most 12 m from the start;
    - sequences: no stop or implicit goal inside, no directive type twice in a row, no two
      rotations in a row, a move without a distance only next to rotations;
    - transcript rows: lower case letters and single spaces only (so no digits, no
      punctuation); typed rows must not look like a transcript;
    - typo rows have exactly one repaired misspelling and other rows none; misrecognition
      rows exactly one homophone and other rows none;
    - duplicates: exact, and after lower-casing and dropping punctuation;
    - whitespace: no leading/trailing/double spaces, no tab/newline/other whitespace, no
      space before , . ; : ! ?; the segments join back to the text;
    - the mix: counts per kind, per parts, per sub-variant, transcripts, typos and
      misrecognitions equal the quotas; exactly 300 rows; header and number formats.

Conventions applied (COMMANDS.md)
    forward D (D,0,0); backward D (-D,0,0), heading kept; left D (0,D,+90); right D
    (0,-D,-90); diagonal D along +/-45 degrees or the angle said, heading along the motion;
    turn (0,0,+/-90); turn A (0,0,+/-A), clockwise = right = negative; turn around (0,0,180);
    slight turn and "a bit to the side" (0,0,+/-15); small move 0.5 m; no distance 1 m;
    no direction = forward; "a couple of" = 2, "a few" = 3; half a X = 0.5 X; stop (0,0,0);
    implicit goal: go to the place and face the way travelled (behind D = (-D,0,180));
    sequences compose part by part, each part relative to where the previous one ended;
    filler carries no motion; misspelt or misheard words mean the nearest word.
    Units: metre 1, cm 0.01, inch 0.0254, foot 12 inches, yard 3 feet.

Judgement calls where COMMANDS.md is silent
    - Implicit goal with both an ahead/behind and a side offset: drive straight to that
      point; final heading = direction of that straight line from the start, atan2(y, x).
    - Diagonal with a stated angle: the angle is measured from straight ahead towards the
      named side, and the heading ends along it.  Only forward diagonals are used.
    - Vague counts and fractions apply to any length unit: "a couple of feet" = 2 ft,
      "a few yards" = 3 yd, "three quarters of a metre" = 0.75 m, "a foot and a half" =
      1.5 ft; "N feet M inches" is the sum.
    - Corrections: only the final intention counts (the abandoned directive contributes
      nothing), so parts = 1.  A correction that restates only an amount keeps the
      abandoned directive and side; one that restates only a side keeps the directive and
      amount (for left/right moves, the other side's move); one with its own directive
      word is read on its own.
    - slight_turn = a slight amount WITH a turn verb; side_amount = a slight amount to a
      side WITHOUT a turn verb (pose identical, +/-15 degrees).  small_move = forward or
      backward with little/bit/touch/tad/smidge and no number = 0.5 m.
    - long_move = a single forward/backward/left/right directive of 6-12 m; such a row is
      counted as long_move, not as forward/backward/left/right (those rows are < 6 m).
    - A turn with a stated 180 degrees is kind "turn" (pose as turn around); right 180
      is printed as 180.0000 (wrap to (-180, 180]).
    - Hedges (about, roughly, like) do not change the amount.
    - In a sequence, a distance with no direction word after a turn ("...and go N")
      is forward along the new heading; a lone "turn left" inside a sequence is 90 degrees.
    - "go left N" is the left directive (turn to face left, then go), never a strafe.
    - A sequence never repeats the same directive type in consecutive parts, and never
      has two rotations in a row; its final position is kept within 12 m of the start.
      A move without a distance (1 m) in a sequence only stands next to rotations, so
      that no reader carries a neighbour's distance over to it.

Settings (7, none used by earlier sets): public aquarium, ice rink, bowling alley, fire
station, campsite, television studio, wedding reception.

Speakers (12): retired British schoolteacher (polite, chatty); bored teenager (terse,
lower-case slang); impatient electrician (brusque); Spanish-speaking visitor (non-native,
friendly, singular units); German student (non-native, precise, polite); eight-year-old
child (excited); elderly first-time user (hesitant); robotics test engineer (terse,
abbreviations, digits); nervous first-timer (apologetic); grumpy sceptic (sarcastic);
cheerful gamer (upbeat slang); busy American parent (feet, inches, yards).
"""

import cmath
import hashlib
import math
import os
import random
import re
import sys

SEED = 73104291
N_ROWS = 300
HERE = os.path.dirname(os.path.abspath(__file__))
OUT_PATH = os.path.join(HERE, 'probe_j_commands.tsv')
HEADER = 'command\tx_m\ty_m\ttheta_deg\tparts\tkind'
TOL = 1e-9

KINDS = ['forward', 'backward', 'left', 'right', 'diagonal', 'turn', 'slight_turn',
         'turn_around', 'small_move', 'side_amount', 'long_move', 'implicit_goal', 'stop',
         'sequence2', 'sequence3', 'correction']

# kind -> (rows, transcript rows, typo rows, misrecognition rows, [(variant, count), ...])
PLAN = [
    ('sequence2', 40, 13, 2, 3, [(None, 40)]),
    ('sequence3', 20, 7, 0, 2, [(None, 20)]),
    ('implicit_goal', 35, 12, 1, 2, [('F', 6), ('B', 7), ('L', 5), ('R', 5), ('FS', 8), ('BS', 4)]),
    ('long_move', 30, 10, 1, 2, [('F', 12), ('B', 5), ('L', 7), ('R', 6)]),
    ('turn', 25, 8, 1, 2, [('L', 13), ('R', 12)]),
    ('diagonal', 15, 5, 1, 1, [('d45', 9), ('dA', 6)]),
    ('small_move', 15, 5, 0, 0, [('F', 9), ('B', 6)]),
    ('slight_turn', 15, 5, 1, 0, [('L', 8), ('R', 7)]),
    ('side_amount', 15, 5, 0, 0, [('L', 7), ('R', 8)]),
    ('correction', 15, 5, 0, 1, [('amount', 6), ('side', 4), ('full', 5)]),
    ('stop', 8, 3, 0, 0, [(None, 8)]),
    ('forward', 18, 6, 1, 1, [('dist', 13), ('nodist', 3), ('nodir', 2)]),
    ('backward', 14, 5, 1, 0, [('dist', 12), ('nodist', 2)]),
    ('left', 14, 4, 0, 0, [('dist', 12), ('nodist', 2)]),
    ('right', 14, 5, 1, 1, [('dist', 12), ('nodist', 2)]),
    ('turn_around', 7, 2, 0, 0, [(None, 7)]),
]
QUOTA_TRANSCRIPT = 100
QUOTA_TYPO = 10
QUOTA_MISREC = 15
QUOTA_PARTS = [(1, 240), (2, 40), (3, 20)]


class Refuse(Exception):
    """A check failed: the file is not written."""


def refuse(msg):
    raise Refuse(msg)


# =====================================================================================
# Generator side: settings, speakers, structures, wording
# =====================================================================================

SETTINGS = [
    {'key': 'aquarium',
     'things': ['the jellyfish tank', 'the ticket desk', 'the gift kiosk', 'the shark tunnel entrance',
                'the penguin window', 'the seahorse display'],
     'people': [('the keeper', 'they'), ('my son', 'he'), ('our tour guide', 'she')],
     'asides': ['Mind the glass.', 'Careful near the tanks.', 'The fish are watching.']},
    {'key': 'ice_rink',
     'things': ['the skate rental counter', 'the rink gate', 'the first aid box', 'the hot chocolate stall',
                'the bench'],
     'people': [('my coach', 'he'), ('my daughter', 'she'), ('the rink attendant', 'they')],
     'asides': ['Careful, the floor is slippery.', 'Watch the skaters.']},
    {'key': 'bowling_alley',
     'things': ['the shoe counter', 'the snack bar', 'the ball rack', 'the scoreboard', 'the claw machine'],
     'people': [('my brother', 'he'), ('the manager', 'she'), ('my mate Dave', 'he')],
     'asides': ['Mind the gutter.', 'Watch out for the bowlers.']},
    {'key': 'fire_station',
     'things': ['the fire engine', 'the hose reel', 'the kit room door', 'the brass pole', 'the coffee machine'],
     'people': [('the captain', 'she'), ('the duty officer', 'he'), ('the trainee', 'they')],
     'asides': ['Mind the hoses.', 'Keep clear of the engine bay.']},
    {'key': 'campsite',
     'things': ['the tent', 'the campfire', 'the water tap', 'the picnic table', 'the camper van'],
     'people': [('my dad', 'he'), ('Grandma', 'she'), ('the site warden', 'he')],
     'asides': ['Watch the guy ropes.', 'Mind the tent pegs.']},
    {'key': 'tv_studio',
     'things': ["the presenter's desk", 'the green room door', 'the autocue', 'the sofa', 'the coffee urn'],
     'people': [('the floor manager', 'she'), ('the director', 'he'), ('the weather presenter', 'she')],
     'asides': ['Quietly, we are live.', 'Mind the cables.']},
    {'key': 'wedding_reception',
     'things': ['the cake table', 'the DJ booth', 'the gift table', 'the bar', 'the photo booth'],
     'people': [('the bride', 'she'), ('the best man', 'he'), ('my aunt', 'she')],
     'asides': ["Don't bump the guests.", 'Mind the dance floor.']},
]

# prefix entries: (text, needs a verb right after it)
SPEAKERS = [
    {'key': 'retired_teacher', 'spelling': 'uk', 'units': [('m', 6), ('cm', 2), ('ft', 1)],
     'digits': 0.25, 'hyphen': True, 'a_hundred': 0.6, 'nought': True, 'caps': True, 'quirk_sing': False,
     'p_pre': 0.75, 'pre': [('Now then, robot,', False), ('Would you kindly', True),
                            ('If you would be so good,', True), ('Good afternoon. Please', True),
                            ('Splendid. Now,', False)],
     'p_suf': 0.5, 'suf': ['Thank you ever so much.', 'Lovely.', 'There is a good robot.', 'Much obliged.'],
     'extra': {}},
    {'key': 'teenager', 'spelling': 'us', 'units': [('m', 4), ('ft', 3)],
     'digits': 0.7, 'hyphen': False, 'a_hundred': 0.3, 'nought': False, 'caps': False, 'quirk_sing': False,
     'p_pre': 0.5, 'pre': [('yo', False), ('ok so', False), ('bro', False), ('ugh fine', False), ('lol ok', False)],
     'p_suf': 0.5, 'suf': ['lol', 'pls', 'thx', 'ty', 'ngl this is cool'],
     'extra': {'side': ['{v} {s} like {q}'], 'forward': ['{v} forward like {q}']}},
    {'key': 'electrician', 'spelling': 'uk', 'units': [('m', 4), ('ft', 3), ('cm', 1)],
     'digits': 0.5, 'hyphen': False, 'a_hundred': 0.5, 'nought': False, 'caps': True, 'quirk_sing': False,
     'p_pre': 0.6, 'pre': [('Oi,', False), ('Quick,', False), ('Just', True), ('Chop chop,', False),
                           ('Look, mate,', False)],
     'p_suf': 0.4, 'suf': ['Cheers.', 'Sharpish.', 'Today, please.', 'Ta.'],
     'extra': {}},
    {'key': 'spanish_visitor', 'spelling': 'us', 'units': [('m', 8), ('cm', 3)],
     'digits': 0.4, 'hyphen': False, 'a_hundred': 0.2, 'nought': False, 'caps': True, 'quirk_sing': True,
     'p_pre': 0.7, 'pre': [('Please, robot,', False), ('Hello robot, you can', True), ('Is possible to', True),
                           ('Okay robot, now you', True)],
     'p_suf': 0.5, 'suf': ['please.', 'thank you very much!', 'okay?', 'gracias.'],
     'extra': {'side': ['{v} to the {s} side {q}', '{v} for the {s} {q}'],
               'forward': ['{v} in front {q}', '{v} to forward {q}']}},
    {'key': 'german_student', 'spelling': 'uk', 'units': [('m', 8), ('cm', 4)],
     'digits': 0.6, 'hyphen': False, 'a_hundred': 0.2, 'nought': False, 'caps': True, 'quirk_sing': False,
     'p_pre': 0.6, 'pre': [('So, robot, please', True), ('Please', True), ('Now please', True), ('Okay, so,', False)],
     'p_suf': 0.4, 'suf': ['Thank you.', 'Danke.', 'Good.', 'Exactly so.'],
     'extra': {'forward': ['drive forwards {q}', '{v} {q} forwards'],
               'backward': ['drive backwards {q}', '{v} {q} backwards']}},
    {'key': 'child', 'spelling': 'uk', 'units': [('m', 6), ('ft', 2)],
     'digits': 0.2, 'hyphen': False, 'a_hundred': 0.8, 'nought': False, 'caps': True, 'quirk_sing': False,
     'p_pre': 0.7, 'pre': [('Robot!', False), ('Robot robot,', False), ('Hey Mr Robot,', False), ('Um, robot,', False),
                           ('Robot, can you', True)],
     'p_suf': 0.6, 'suf': ['Yay!', 'Pretty please!', 'You are so cool.', 'Hehe.', 'Do it!'],
     'extra': {'forward': ['zoom forward {q}'], 'side': ['zoom {q} to the {s}']}},
    {'key': 'elderly_first_timer', 'spelling': 'uk', 'units': [('m', 5), ('ft', 3), ('yd', 1)],
     'digits': 0.15, 'hyphen': True, 'a_hundred': 0.7, 'nought': True, 'caps': True, 'quirk_sing': False,
     'p_pre': 0.8, 'pre': [('Um,', False), ('Er, let me see,', False), ('Oh dear. Hello?', False), ('Hello? Um,', False),
                           ('Now, er, could you', True)],
     'p_suf': 0.5, 'suf': ['Is that how it works?', 'I think.', 'If you can hear me.', 'Oh my.'],
     'extra': {}},
    {'key': 'test_engineer', 'spelling': 'abbr', 'units': [('m', 6), ('cm', 3)],
     'digits': 0.95, 'hyphen': False, 'a_hundred': 0.0, 'nought': False, 'caps': False, 'quirk_sing': False,
     'p_pre': 0.3, 'pre': [('Test:', False), ('Next:', False), ('Okay,', False)],
     'p_suf': 0.1, 'suf': ['Over.', 'Log it.'],
     'extra': {'forward': ['fwd {q}'], 'turn': ['yaw {s} {a}']}},
    {'key': 'nervous_first_timer', 'spelling': 'us', 'units': [('m', 5), ('ft', 3)],
     'digits': 0.5, 'hyphen': False, 'a_hundred': 0.4, 'nought': False, 'caps': True, 'quirk_sing': False,
     'p_pre': 0.8, 'pre': [('Sorry, um,', False), ('Okay, I hope this works.', False), ('Is this on? Okay,', False),
                           ('Hi, sorry, could you', True), ('Um, hi.', False)],
     'p_suf': 0.6, 'suf': ['Sorry!', 'If that is okay.', 'Thanks, I think?', 'Did that work?'],
     'extra': {}},
    {'key': 'grumpy_sceptic', 'spelling': 'uk', 'units': [('m', 4), ('ft', 4), ('yd', 1)],
     'digits': 0.4, 'hyphen': False, 'a_hundred': 0.5, 'nought': False, 'caps': True, 'quirk_sing': False,
     'p_pre': 0.7, 'pre': [('Fine.', False), ('Whatever.', False), ("Let's see if you can even", True),
                           ('Prove it:', False), ('I doubt this works, but', True)],
     'p_suf': 0.5, 'suf': ['Or not.', 'Unbelievable.', 'Typical.', 'Hmph.'],
     'extra': {}},
    {'key': 'cheerful_gamer', 'spelling': 'us', 'units': [('m', 5), ('ft', 3)],
     'digits': 0.6, 'hyphen': False, 'a_hundred': 0.3, 'nought': False, 'caps': True, 'quirk_sing': False,
     'p_pre': 0.6, 'pre': [('Okay buddy,', False), ('Sweet, now', True), ('Nice! Now', True), ('Alrighty,', False),
                           ('Yo robot,', False)],
     'p_suf': 0.5, 'suf': ['Nice!', 'Epic!', 'GG.', 'Love it!'],
     'extra': {}},
    {'key': 'busy_parent', 'spelling': 'us', 'units': [('ft', 6), ('in', 3), ('yd', 3), ('m', 1)],
     'digits': 0.5, 'hyphen': False, 'a_hundred': 0.4, 'nought': False, 'caps': True, 'quirk_sing': False,
     'p_pre': 0.6, 'pre': [('Hang on, honey. Okay, robot,', False), ('Okay, robot,', False), ('Kids, watch this:', False),
                           ('Alright,', False), ('Could you', True)],
     'p_suf': 0.5, 'suf': ['Thanks!', 'Careful of the kids.', 'Good job.', 'Perfect.'],
     'extra': {}},
]

# ---- the structure side's own unit table (metres per unit) ----
S_INCH = 0.0254
S_UNIT_M = {'m': 1.0, 'cm': 1.0 / 100.0, 'in': S_INCH, 'ft': 12.0 * S_INCH, 'yd': 36.0 * S_INCH}

UNIT_WORDS = {
    'm': {'uk': ('metre', 'metres'), 'us': ('meter', 'meters'), 'abbr': ('m', 'm')},
    'cm': {'uk': ('centimetre', 'centimetres'), 'us': ('centimeter', 'centimeters'), 'abbr': ('cm', 'cm')},
    'ft': {'uk': ('foot', 'feet'), 'us': ('foot', 'feet'), 'abbr': ('ft', 'ft')},
    'in': {'uk': ('inch', 'inches'), 'us': ('inch', 'inches'), 'abbr': ('inch', 'inches')},
    'yd': {'uk': ('yard', 'yards'), 'us': ('yard', 'yards'), 'abbr': ('yd', 'yd')},
    'deg': {'uk': ('degree', 'degrees'), 'us': ('degree', 'degrees'), 'abbr': ('deg', 'deg')},
}
GEN_UNIT_TOKENS = []
for _u in UNIT_WORDS:
    for _sp in UNIT_WORDS[_u]:
        for _w in UNIT_WORDS[_u][_sp]:
            if _w not in GEN_UNIT_TOKENS:
                GEN_UNIT_TOKENS.append(_w)

POOLS = {
    'plain': {'m': [0.3, 0.4, 0.6, 0.75, 0.8, 1, 1.2, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5],
              'cm': [20, 25, 30, 40, 50, 60, 75, 80, 90, 120, 150, 200, 250],
              'ft': [1, 2, 3, 4, 5, 6, 8, 10, 12, 15, (2, 6), (4, 6)],
              'in': [6, 8, 10, 12, 18, 20, 24, 30, 36, 48],
              'yd': [0.5, 1, 1.5, 2, 3, 4, 5]},
    'long': {'m': [6, 6.5, 7, 7.5, 8, 8.5, 9, 10, 10.5, 11, 12],
             'cm': [600, 650, 700, 750, 800, 900],
             'ft': [20, 24, 25, 30, 35, 36, 39],
             'in': [240, 300, 360],
             'yd': [7, 8, 9, 10, 11, 12, 13]},
    'diag': {'m': [0.5, 1, 1.5, 2, 2.5, 3, 4, 5],
             'cm': [50, 75, 100, 150, 200],
             'ft': [2, 3, 4, 5, 6, 8, 10],
             'in': [18, 24, 36],
             'yd': [1, 2, 3, 4]},
    'imp': {'m': [0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 5, 6, 7, 8],
            'cm': [50, 80, 150, 200, 250, 300],
            'ft': [3, 4, 5, 6, 8, 10, 12, 15, 20],
            'in': [24, 36, 48],
            'yd': [1, 2, 3, 4, 5, 6, 8]},
}
ANGLES_TURN = [10, 15, 20, 25, 30, 35, 40, 45, 50, 60, 70, 75, 80, 90, 100, 110, 120, 135, 150, 160,
               170, 180, 22.5, 12.5]
ANGLES_DIAG = [20, 25, 30, 35, 40, 50, 55, 60, 70]
ANGLES_SEQ = [15, 20, 30, 45, 60, 75, 90, 120, 135, 180]

ONES = ['zero', 'one', 'two', 'three', 'four', 'five', 'six', 'seven', 'eight', 'nine', 'ten', 'eleven',
        'twelve', 'thirteen', 'fourteen', 'fifteen', 'sixteen', 'seventeen', 'eighteen', 'nineteen']
TENS = ['', '', 'twenty', 'thirty', 'forty', 'fifty', 'sixty', 'seventy', 'eighty', 'ninety']
GEN_NUMBER_TOKENS = ONES + TENS[2:] + ['hundred', 'point', 'nought']


def wchoice(rng, pairs):
    pairs = [(v, w) for (v, w) in pairs if w > 0]
    total = sum(w for _, w in pairs)
    r = rng.random() * total
    acc = 0.0
    for v, w in pairs:
        acc += w
        if r < acc:
            return v
    return pairs[-1][0]


def int_words(n, hyphen=False, uk_and=True, a_hundred=False):
    n = int(n)
    if n < 20:
        return ONES[n]
    if n < 100:
        t, u = divmod(n, 10)
        return TENS[t] + (('-' if hyphen else ' ') + ONES[u] if u else '')
    h, r = divmod(n, 100)
    head = 'a hundred' if (h == 1 and a_hundred) else ONES[h] + ' hundred'
    if r == 0:
        return head
    return head + (' and ' if uk_and else ' ') + int_words(r, hyphen)


def fmt_digits(n):
    if float(n) == int(n):
        return str(int(n))
    return ('%.3f' % n).rstrip('0').rstrip('.')


def dec_words(n, nought=False):
    s = fmt_digits(n)
    ip, fp = s.split('.')
    head = 'nought' if (int(ip) == 0 and nought) else int_words(int(ip))
    return head + ' point ' + ' '.join(ONES[int(c)] for c in fp)


def q_metres(q):
    """Structure side: metres of a distance quantity."""
    if q['form'] == 'compound':
        return q['n'] * S_UNIT_M['ft'] + q['n2'] * S_UNIT_M['in']
    return q['n'] * S_UNIT_M[q['unit']]


def choose_form(rng, n, unit, tr, sp):
    if isinstance(n, tuple):
        return 'compound'
    dig = 0.0 if tr else sp['digits']
    wrd = 1.0 - dig
    opts = []
    lengthy = unit in ('m', 'ft', 'yd', 'in')
    if n == 1 and lengthy:
        opts += [('a', wrd * 0.6), ('words', wrd * 0.4)]
    elif n == 0.5 and lengthy:
        opts += [('half_a', wrd * 0.8), ('point', wrd * 0.2)]
    elif n == 1.5 and lengthy:
        opts += [('a_and_half', wrd * 0.4), ('and_half', wrd * 0.4), ('point', wrd * 0.2)]
    elif n == 0.75 and unit in ('m', 'ft', 'yd'):
        opts += [('quarters', wrd * 0.6), ('point', wrd * 0.4)]
    elif float(n) == int(n):
        if n == 2 and lengthy:
            opts += [('couple', wrd * 0.5), ('words', wrd * 0.5)]
        elif n == 3 and lengthy:
            opts += [('few', wrd * 0.5), ('words', wrd * 0.5)]
        else:
            opts.append(('words', wrd))
    elif float(n * 2) == int(n * 2) and n > 1:
        opts += [('and_half', wrd * 0.6), ('point', wrd * 0.4)]
    else:
        opts.append(('point', wrd))
    if dig > 0:
        opts.append(('digits', dig))
    return wchoice(rng, opts)


def make_q(rng, sp, tr, pool):
    unit = wchoice(rng, sp['units'])
    n = rng.choice(POOLS[pool][unit])
    form = choose_form(rng, n, unit, tr, sp)
    if form == 'compound':
        return {'n': n[0], 'n2': n[1], 'unit': 'ft', 'form': 'compound'}
    return {'n': n, 'unit': unit, 'form': form}


def make_angle(rng, sp, tr, values):
    n = rng.choice(values)
    form = choose_form(rng, n, 'deg', tr, sp)
    return {'n': n, 'unit': 'deg', 'form': form}


class Ctx(object):
    def __init__(self, rng, sp, setting, tr):
        self.rng = rng
        self.sp = sp
        self.setting = setting
        self.tr = tr


def article(word):
    return 'an' if word[0] in 'aeiou' else 'a'


def render_q(q, ctx):
    sp = ctx.sp
    tr = ctx.tr
    rng = ctx.rng
    spelling = sp['spelling']
    form = q['form']
    if spelling == 'abbr' and (form != 'digits' or tr):
        spelling = 'uk'
    hy = sp['hyphen'] and not tr
    a_h = rng.random() < sp['a_hundred']
    n = q['n']
    if form == 'compound':
        fs, fp = UNIT_WORDS['ft'][spelling if spelling != 'abbr' else 'uk']
        ins, inp = UNIT_WORDS['in']['uk']
        if (not tr) and rng.random() < sp['digits']:
            a = str(n) + ' ' + (fs if n == 1 else fp)
            b = str(q['n2']) + ' ' + (ins if q['n2'] == 1 else inp)
        else:
            a = int_words(n) + ' ' + (fs if n == 1 else fp)
            b = int_words(q['n2']) + ' ' + (ins if q['n2'] == 1 else inp)
        return a + ' ' + b
    sing, plur = UNIT_WORDS[q['unit']][spelling]
    if sp['quirk_sing'] and rng.random() < 0.5:
        plur = sing
    if form == 'digits':
        num = fmt_digits(n)
        if spelling == 'abbr':
            return num + rng.choice(['', ' ']) + sing
        return num + ' ' + (sing if n == 1 else plur)
    if form == 'words':
        return int_words(n, hy, spelling != 'us' or rng.random() < 0.5, a_h) + ' ' + (sing if n == 1 else plur)
    if form == 'point':
        return dec_words(n, sp['nought']) + ' ' + plur
    if form == 'and_half':
        return int_words(int(n), hy) + ' and a half ' + plur
    if form == 'a':
        return article(sing) + ' ' + sing
    if form == 'half_a':
        return 'half ' + article(sing) + ' ' + sing
    if form == 'a_and_half':
        return article(sing) + ' ' + sing + ' and a half'
    if form == 'couple':
        if tr and rng.random() < 0.5:
            return 'a couple ' + plur
        return 'a couple of ' + plur
    if form == 'few':
        return 'a few ' + plur
    if form == 'quarters':
        return ('three-quarters' if hy else 'three quarters') + ' of ' + article(sing) + ' ' + sing
    refuse('unknown quantity form ' + form)


SIDE_WORD = {'L': 'left', 'R': 'right'}


def cw_word(side, ctx):
    if side == 'R':
        return 'clockwise'
    if ctx.sp['spelling'] == 'us':
        return ctx.rng.choice(['counterclockwise', 'counter-clockwise'])
    return ctx.rng.choice(['anticlockwise', 'anti-clockwise'])


V_FWD = ['go', 'move', 'drive', 'roll', 'head']
V_BACK = ['go', 'move', 'roll', 'drive']
V_SIDE = ['go', 'move', 'head', 'drive']
V_DIAG = ['go', 'move', 'head', 'drive']
V_NODIR = ['go', 'move', 'drive', 'roll']

T_FWD_Q = ['{v} forward {q}', '{v} {q} forward', '{v} forwards {q}', '{v} straight ahead {q}', '{v} ahead {q}',
           '{v} {q} straight ahead', 'forward {q}', '{q} forward', '{v} forward by {q}',
           '{v} straight forward for {q}', '{v} forward about {q}', '{v} ahead roughly {q}', '{v} {q} ahead',
           'forward, {q}', '{v} on ahead for {q}', 'straight ahead, {q}']
T_FWD_0 = ['{v} forward', '{v} forwards', '{v} straight ahead', '{v} ahead', 'forward', '{v} straight forward']
T_FWD_NODIR = ['{v} {q}', 'just {v} {q}', '{v} for {q}', '{v} on for {q}']
T_BACK_Q = ['{v} back {q}', 'back up {q}', 'reverse {q}', '{v} backwards {q}', '{v} backward {q}',
            '{v} {q} backwards', 'back off {q}', '{q} back', 'reverse about {q}', '{v} back by {q}',
            'back up by {q}', '{v} {q} back', 'back {q}', 'backwards {q}']
T_BACK_0 = ['back up', '{v} backwards', 'reverse', '{v} back', 'back off', '{v} backward']
T_SIDE_Q = ['{v} {s} {q}', '{v} {q} to the {s}', '{v} to your {s} {q}', '{v} {q} to your {s}', '{q} to the {s}',
            '{s} {q}', '{v} {s} for {q}', '{v} {s} by {q}', '{v} off to the {s} for {q}',
            '{v} over to the {s}, {q}', '{q} to your {s}', '{v} {q} {s}']
T_SIDE_0 = ['{v} {s}', '{v} to the {s}', '{v} to your {s}', '{v} off to the {s}']
T_DIAG45 = ['{v} diagonally forward {s} {q}', '{v} forward-{s} {q}', '{v} {q} diagonally to the front {s}',
            '{v} {q} forward and to the {s}, diagonally', '{v} diagonally ahead and to the {s}, {q}',
            '{v} {q} on the diagonal, forward {s}', '{v} front-{s} {q}', '{q} diagonally forward {s}',
            '{v} diagonally to your front {s} for {q}', 'forward-{s} diagonal, {q}']
T_DIAGA = ['{v} {q} at {a} to the {s}', '{v} at {a} to your {s} for {q}',
           '{v} forward at an angle of {a} to the {s}, {q}', '{v} {q} angled {a} {s} of straight ahead',
           '{v} off at {a} to the {s}, {q}']
T_TURN_A = ['turn {s} {a}', 'turn {a} to the {s}', 'turn {a} {s}', 'turn {s} by {a}', 'turn to your {s} {a}',
            'rotate {a} to the {s}', 'rotate {s} {a}', 'spin {a} to the {s}', 'pivot {s} {a}',
            'swivel {a} to your {s}', 'turn {s}, {a}', 'rotate {a} {cw}', 'rotate {cw} {a}', 'turn {a} {cw}',
            'turn {cw} by {a}', 'spin {cw} {a}']
T_TURN_0 = ['turn {s}', 'turn to the {s}', 'turn to your {s}', 'rotate to the {s}']
T_AROUND = ['turn around', 'turn round', 'do a u-turn', 'u-turn', 'spin around', 'turn all the way around',
            'turn yourself around', 'make a u-turn', 'turn around completely', 'spin round', 'pull a u-turn']
T_SLIGHT = ['turn slightly {s}', 'turn a little to the {s}', 'turn {s} a touch', 'rotate a bit to the {s}',
            'turn just a tad to the {s}', 'swivel a little {s}', 'turn a wee bit {s}', 'pivot slightly to the {s}',
            'rotate a touch {cw}', 'turn a little bit {s}', 'turn ever so slightly {s}',
            'spin a tiny bit to the {s}']
T_SIDEAMT = ['shift a smidge to the {s}', 'move a bit to the {s}', 'scoot a little to the {s}', 'edge a touch {s}',
             'slide a tad to the {s}', 'a bit to the {s}', 'nudge a little {s}', 'move over slightly to the {s}',
             'shuffle a bit {s}', 'a little more to the {s}', 'shift over a tiny bit {s}', 'go a touch more {s}']
T_SMALL_F = ['move forward a little', 'a bit further ahead', 'creep forward a touch', 'go forward a tiny bit',
             'nudge forward slightly', 'a little further forward', 'forward a tad', 'roll ahead a little bit',
             'scoot forward a smidge', 'edge forward a bit', 'go ahead just a little']
T_SMALL_B = ['back up a little', 'move back a bit', 'reverse a touch', 'go backwards a tiny bit',
             'back off slightly', 'a little bit back', 'roll back a smidge', 'ease back a tad',
             'back up just a little']
T_STOP = ['stop', 'stay where you are', "don't move", 'hold your position', 'freeze', 'halt', 'stay put',
          'stop moving', 'stand still', 'stop there', 'stay still', 'stop, stop']

IMP_SUBJ_I = ["I'm", 'I am', "I'm standing", "I'm sitting", "I'm waiting", "we're"]
IMP_LOC1 = {
    'F': ['{q} ahead of you', '{q} in front of you', 'straight ahead, {q} away', 'about {q} in front of you',
          'dead ahead, {q} from you'],
    'B': ['{q} behind you', 'behind you, {q} away', 'directly behind you, about {q}', 'about {q} behind you'],
    'S': ['on your {s}, {q} away', '{q} to your {s}', '{q} to the {s} of you', 'to your {s}, about {q} off',
          'over on your {s}, {q} from you'],
}
IMP_CLAUSE = {
    'F': ['{q} ahead', '{q} in front of you', '{q} ahead of you', '{q} forward'],
    'B': ['{q} behind you', '{q} behind'],
    'S': ['{q} to your {s}', '{q} to the {s}', '{q} over to your {s}', '{q} on your {s}'],
}

SEQ_CONN = [', then', 'and then', ', and then', ', after that', '; then', 'then', ', and', 'and', '. Then', ', next']
SEQ_CONN_LAST3 = [', and finally', 'and finally', ', then', 'and then', ', then finally']
CORR_CONN = {
    'amount': [', no wait,', ', sorry, I mean', '... actually, make that', ', no, make it', ' \u2014 no, sorry,',
               ', er, correction:', ', oops, I meant'],
    'side': [', no wait,', ', sorry, I mean', ', no no,', ', oops, I meant', ', er, I mean', ' \u2014 no, sorry,'],
    'full': [', no wait,', '. Scratch that,', ', hang on, not that,', ', actually no,', ', sorry, I mean',
             ', oops, I meant', ' \u2014 no, sorry,', ', or rather'],
}
FRAG_AMOUNT = ['{q}', '{q} instead', 'just {q}', 'only {q}']
FRAG_SIDE = ['{s}', 'to the {s}', '{s} instead', 'the {s}']
TRANSCRIPT_FILLERS = ['um', 'uh', 'er', 'okay', 'hey robot', 'okay robot', 'hey robert']

VERB_START = ['go', 'move', 'drive', 'roll', 'head', 'turn', 'rotate', 'spin', 'pivot', 'swivel', 'reverse', 'back',
              'shift', 'scoot', 'edge', 'slide', 'nudge', 'creep', 'shuffle', 'ease', 'stop', 'stay', 'hold',
              'freeze', 'halt', 'stand', 'do', 'make', 'pull', 'come', 'zoom', 'yaw', 'just']

GEN_MISREC = [('right', 'write', False), ('right', 'rite', False), ('feet', 'feat', False),
              ('two', 'too', True), ('three', 'tree', True), ('degrees', 'degrease', False),
              ('forward', 'foreword', False), ('turn', 'tern', False), ('one', 'won', True),
              ('eight', 'ate', True)]
GEN_TYPOS = [('forward', ['forwrd', 'foward', 'froward']), ('forwards', ['fowards', 'forwads']),
             ('right', ['rigth', 'rihgt']), ('left', ['letf', 'lfet']), ('metres', ['metrse', 'mteres']),
             ('meters', ['meteres', 'mters']), ('degrees', ['degress', 'degres', 'dgerees']),
             ('turn', ['trun', 'tunr']), ('backwards', ['bakwards', 'backwrads']), ('around', ['aroudn', 'arund']),
             ('diagonally', ['diagonaly', 'diagnoally']), ('rotate', ['roate', 'rotaet']),
             ('three', ['thre', 'threee']), ('slightly', ['slighty', 'sligthly']),
             ('clockwise', ['clcokwise', 'clockwsie']), ('behind', ['behidn', 'bhind']),
             ('ahead', ['ahaed', 'ahed'])]


def fill(tpl, ctx, verbs=None, q=None, s=None, a=None):
    if ('{q}' in tpl) != (q is not None):
        refuse('template/quantity mismatch: ' + tpl)
    if ('{a}' in tpl) != (a is not None):
        refuse('template/angle mismatch: ' + tpl)
    out = tpl
    if q is not None and q['form'] in ('couple', 'few', 'a', 'half_a', 'quarters'):
        out = out.replace('about {q}', '{q}').replace('roughly {q}', '{q}')
    if '{v}' in out:
        out = out.replace('{v}', ctx.rng.choice(verbs))
    if '{q}' in out:
        out = out.replace('{q}', render_q(q, ctx))
    if '{a}' in out:
        out = out.replace('{a}', render_q(a, ctx))
    if '{cw}' in out:
        out = out.replace('{cw}', cw_word(s, ctx))
    if '{s}' in out:
        out = out.replace('{s}', SIDE_WORD[s])
    return out


def render_part(d, ctx):
    rng = ctx.rng
    ex = ctx.sp['extra']
    k = d['d']
    if k == 'forward':
        if not d['dir_said']:
            return fill(rng.choice(T_FWD_NODIR), ctx, V_NODIR, q=d['q'])
        if d['q'] is None:
            return fill(rng.choice(T_FWD_0), ctx, V_FWD)
        return fill(rng.choice(T_FWD_Q + ex.get('forward', [])), ctx, V_FWD, q=d['q'])
    if k == 'backward':
        if d['q'] is None:
            return fill(rng.choice(T_BACK_0), ctx, V_BACK)
        return fill(rng.choice(T_BACK_Q + ex.get('backward', [])), ctx, V_BACK, q=d['q'])
    if k in ('left', 'right'):
        s = 'L' if k == 'left' else 'R'
        if d['q'] is None:
            return fill(rng.choice(T_SIDE_0), ctx, V_SIDE, s=s)
        return fill(rng.choice(T_SIDE_Q + ex.get('side', [])), ctx, V_SIDE, q=d['q'], s=s)
    if k == 'diagonal':
        if d['angle'] is None:
            return fill(rng.choice(T_DIAG45), ctx, V_DIAG, q=d['q'], s=d['side'])
        return fill(rng.choice(T_DIAGA), ctx, V_DIAG, q=d['q'], s=d['side'], a=d['angle'])
    if k == 'turn':
        if d['angle'] is None:
            return fill(rng.choice(T_TURN_0), ctx, s=d['side'])
        return fill(rng.choice(T_TURN_A + ex.get('turn', [])), ctx, s=d['side'], a=d['angle'])
    if k == 'turn_around':
        return rng.choice(T_AROUND)
    if k == 'slight_turn':
        return fill(rng.choice(T_SLIGHT), ctx, s=d['side'])
    if k == 'side_amount':
        return fill(rng.choice(T_SIDEAMT), ctx, s=d['side'])
    if k == 'small_move':
        return rng.choice(T_SMALL_F if d['dirn'] == 'F' else T_SMALL_B)
    if k == 'stop':
        return rng.choice(T_STOP)
    if k == 'implicit':
        return render_implicit(d, ctx)
    refuse('unknown directive ' + k)


def render_implicit(d, ctx):
    rng = ctx.rng
    st = ctx.setting
    who = rng.choice(['I', 'I', 'person', 'thing', 'thing'])
    lead = ''
    if who == 'I':
        subj = rng.choice(IMP_SUBJ_I)
        if rng.random() < 0.4:
            if subj == "we're":
                lead = rng.choice(['come to us,', 'come over here,', 'come find us,'])
            else:
                lead = rng.choice(['come to me,', 'come over here,', 'come find me,'])
    elif who == 'person':
        p, pron = rng.choice(st['people'])
        if rng.random() < 0.4:
            lead = 'go over to ' + p + ','
            subj = rng.choice({'he': ["he's", 'he is'], 'she': ["she's", 'she is'],
                               'they': ["they're", 'they are']}[pron])
        else:
            subj = p + rng.choice([' is', ' is standing', ' is waiting'])
    else:
        t = rng.choice(st['things'])
        if rng.random() < 0.4:
            lead = 'go to ' + t + ','
            subj = rng.choice(["it's", 'it is'])
        else:
            subj = t + ' is'
    comps = d['comps']
    if len(comps) == 1:
        axis, q = comps[0]
        key = 'S' if axis in ('L', 'R') else axis
        loc = fill(rng.choice(IMP_LOC1[key]), ctx, q=q, s=(axis if key == 'S' else None))
    else:
        cl = []
        for axis, q in comps:
            key = 'S' if axis in ('L', 'R') else axis
            cl.append(fill(rng.choice(IMP_CLAUSE[key]), ctx, q=q, s=(axis if key == 'S' else None)))
        loc = cl[0] + ' and ' + cl[1]
    return (lead + ' ' if lead else '') + subj + ' ' + loc


def render_fragment(st, ctx):
    rng = ctx.rng
    fin = st['parts'][0]
    if st['frag'] == 'amount':
        q = fin['angle'] if fin['d'] == 'turn' else fin['q']
        return fill(rng.choice(FRAG_AMOUNT), ctx, q=q)
    if st['frag'] == 'side':
        side = fin.get('side')
        if fin['d'] in ('left', 'right'):
            side = 'L' if fin['d'] == 'left' else 'R'
        return fill(rng.choice(FRAG_SIDE), ctx, s=side)
    return render_part(fin, ctx)


# ---- structure builders ----

def d_move(k, q, dir_said=True):
    return {'d': k, 'q': q, 'dir_said': dir_said}


def build_directive(t, rng, sp, tr, pool='plain', nodist_p=0.0):
    """t in forward backward left right turn0 turnA turn_around diagonal small_move slight_turn side_amount."""
    side = rng.choice(['L', 'R'])
    if t in ('forward', 'backward', 'left', 'right'):
        if rng.random() < nodist_p:
            return d_move(t, None)
        return d_move(t, make_q(rng, sp, tr, pool))
    if t == 'turn0':
        return {'d': 'turn', 'side': side, 'angle': None}
    if t == 'turnA':
        return {'d': 'turn', 'side': side, 'angle': make_angle(rng, sp, tr, ANGLES_SEQ)}
    if t == 'turn_around':
        return {'d': 'turn_around'}
    if t == 'diagonal':
        ang = make_angle(rng, sp, tr, ANGLES_DIAG) if rng.random() < 0.35 else None
        return {'d': 'diagonal', 'side': side, 'q': make_q(rng, sp, tr, 'diag'), 'angle': ang}
    if t == 'small_move':
        return {'d': 'small_move', 'dirn': 'F' if rng.random() < 0.7 else 'B'}
    if t in ('slight_turn', 'side_amount'):
        return {'d': t, 'side': side}
    refuse('unknown directive type ' + t)


ROTATIONS = ['turn0', 'turnA', 'turn_around', 'slight_turn', 'side_amount']
SEQ_W = [('forward', 30), ('turn0', 12), ('turnA', 10), ('left', 8), ('right', 8), ('backward', 6),
         ('turn_around', 5), ('diagonal', 3), ('small_move', 3), ('slight_turn', 3), ('side_amount', 2)]


def build_structure(kind, variant, rng, sp, tr):
    st = {'parts': [], 'abandoned': None, 'frag': None}
    if kind in ('forward', 'backward', 'left', 'right'):
        if variant == 'nodist':
            st['parts'] = [d_move(kind, None)]
        elif variant == 'nodir':
            st['parts'] = [d_move('forward', make_q(rng, sp, tr, 'plain'), dir_said=False)]
        else:
            st['parts'] = [d_move(kind, make_q(rng, sp, tr, 'plain'))]
    elif kind == 'long_move':
        k = {'F': 'forward', 'B': 'backward', 'L': 'left', 'R': 'right'}[variant]
        st['parts'] = [d_move(k, make_q(rng, sp, tr, 'long'))]
    elif kind == 'turn':
        st['parts'] = [{'d': 'turn', 'side': variant, 'angle': make_angle(rng, sp, tr, ANGLES_TURN)}]
    elif kind == 'turn_around':
        st['parts'] = [{'d': 'turn_around'}]
    elif kind == 'stop':
        st['parts'] = [{'d': 'stop'}]
    elif kind == 'diagonal':
        ang = make_angle(rng, sp, tr, ANGLES_DIAG) if variant == 'dA' else None
        st['parts'] = [{'d': 'diagonal', 'side': rng.choice(['L', 'R']), 'q': make_q(rng, sp, tr, 'diag'),
                        'angle': ang}]
    elif kind == 'small_move':
        st['parts'] = [{'d': 'small_move', 'dirn': variant}]
    elif kind in ('slight_turn', 'side_amount'):
        st['parts'] = [{'d': kind, 'side': variant}]
    elif kind == 'implicit_goal':
        side = rng.choice(['L', 'R'])
        if variant in ('F', 'B', 'L', 'R'):
            comps = [(variant, make_q(rng, sp, tr, 'imp'))]
        else:
            fb = 'F' if variant == 'FS' else 'B'
            comps = [(fb, make_q(rng, sp, tr, 'imp')), (side, make_q(rng, sp, tr, 'imp'))]
            if rng.random() < 0.35:
                comps = [comps[1], comps[0]]
        st['parts'] = [{'d': 'implicit', 'comps': comps}]
    elif kind in ('sequence2', 'sequence3'):
        n = 2 if kind == 'sequence2' else 3
        while True:
            types = [wchoice(rng, SEQ_W) for _ in range(n)]
            bad = False
            for i in range(1, n):
                if types[i] in ROTATIONS and types[i - 1] in ROTATIONS:
                    bad = True
                if types[i] == types[i - 1]:
                    bad = True
            if all(t in ROTATIONS for t in types) or types.count('turn_around') > 1:
                bad = True
            if not bad:
                break
        parts = []
        for i, t in enumerate(types):
            pool = 'long' if (t == 'forward' and rng.random() < 0.1) else 'plain'
            nodist_ok = all(types[j] in ROTATIONS for j in (i - 1, i + 1) if 0 <= j < n)
            d = build_directive(t, rng, sp, tr, pool=pool, nodist_p=(0.15 if nodist_ok else 0.0))
            if (t == 'forward' and i > 0 and types[i - 1] in ('turn0', 'turnA', 'turn_around')
                    and d['q'] is not None and rng.random() < 0.4):
                d['dir_said'] = False
            parts.append(d)
        st['parts'] = parts
    elif kind == 'correction':
        st['frag'] = variant
        while True:
            if variant == 'amount':
                t = rng.choice(['forward', 'forward', 'backward', 'left', 'right', 'turnA', 'turnA', 'diagonal'])
                ab = build_directive(t, rng, sp, tr)
                fin = dict(ab)
                if t == 'turnA':
                    ab['angle'] = make_angle(rng, sp, tr, ANGLES_TURN)
                    fin['angle'] = make_angle(rng, sp, tr, ANGLES_TURN)
                    ok = ab['angle']['n'] != fin['angle']['n']
                else:
                    fin['q'] = make_q(rng, sp, tr, 'diag' if t == 'diagonal' else 'plain')
                    ok = abs(q_metres(fin['q']) - q_metres(ab['q'])) > 0.05
            elif variant == 'side':
                t = rng.choice(['turnA', 'turnA', 'left', 'right', 'slight_turn', 'side_amount', 'diagonal'])
                ab = build_directive(t, rng, sp, tr)
                if t in ('left', 'right'):
                    ab = d_move(t, make_q(rng, sp, tr, 'plain'))
                    fin = d_move('right' if t == 'left' else 'left', ab['q'])
                else:
                    fin = dict(ab)
                    fin['side'] = 'R' if ab['side'] == 'L' else 'L'
                ok = True
            else:
                t_ab = rng.choice(['forward', 'left', 'right', 'turnA', 'backward', 'diagonal', 'turn0'])
                t_fin = rng.choice(['stop', 'turn_around', 'backward', 'forward', 'turnA', 'turn0', 'small_move'])
                ab = build_directive(t_ab, rng, sp, tr)
                if t_ab in ('forward', 'left', 'right', 'backward') and ab['q'] is None:
                    ab['q'] = make_q(rng, sp, tr, 'plain')
                fin = {'d': 'stop'} if t_fin == 'stop' else build_directive(t_fin, rng, sp, tr, nodist_p=0.2)
                ok = t_ab != t_fin and not (ab['d'] == fin['d'])
            if ok:
                break
        st['abandoned'] = ab
        st['parts'] = [fin]
    else:
        refuse('unknown kind ' + kind)
    return st


# ---- rows: segments, joining, transcript transform, typos, misrecognitions ----

def join_segments(segs):
    out = ''
    for _, text in segs:
        if not text:
            continue
        if not out:
            out = text
        elif text[0] in ',.;:!?':
            out += text
        else:
            out += ' ' + text.lstrip(' ')
    return out


def to_transcript(text):
    s = text.lower().replace('-', ' ').replace('\u2014', ' ')
    s = re.sub(r"[^a-z ]", '', s)
    return re.sub(r' +', ' ', s).strip()


def render_row(st, kind, ctx):
    rng = ctx.rng
    sp = ctx.sp
    core = []
    if st['abandoned'] is not None:
        core.append(['abandoned', render_part(st['abandoned'], ctx)])
        core.append(['conn', rng.choice(CORR_CONN[st['frag']])])
        core.append(['final', render_fragment(st, ctx)])
    else:
        n = len(st['parts'])
        for i, d in enumerate(st['parts']):
            if i > 0:
                pool = SEQ_CONN_LAST3 if (n == 3 and i == 2) else SEQ_CONN
                core.append(['conn', rng.choice(pool)])
            core.append(['part', render_part(d, ctx)])
    first_word = re.findall(r"[a-z']+", core[0][1].lower())[0]
    verb_start = first_word in VERB_START
    segs = []
    question = False
    if rng.random() < sp['p_pre']:
        opts = [p for p in sp['pre'] if verb_start or not p[1]]
        if opts:
            pre = rng.choice(opts)
            segs.append(['frame', pre[0]])
            question = re.search(r'(could|can) you$|^is possible to$', pre[0], re.I) is not None
    if not segs and ctx.tr and rng.random() < 0.35:
        segs.append(['frame', rng.choice(TRANSCRIPT_FILLERS)])
    segs += core
    end = '?' if question else ('!' if sp['key'] == 'child' else '.')
    suffix = None
    if rng.random() < sp['p_suf']:
        suffix = rng.choice(sp['suf'])
    elif rng.random() < 0.1:
        suffix = rng.choice(ctx.setting['asides'])
    if suffix is not None and 'please' in suffix.lower() and any('please' in t.lower() for _, t in segs):
        suffix = None
    if suffix is not None:
        if suffix[0].isupper():
            segs.append(['frame', end])
        segs.append(['frame', suffix])
    elif question or (sp['caps'] and rng.random() < 0.6):
        segs.append(['frame', end])
    if ctx.tr:
        segs = [[r, to_transcript(t)] for r, t in segs]
        segs = [s for s in segs if s[1]]
    else:
        prev = ''
        for s in segs:
            if sp['caps'] and (prev == '' or prev.rstrip()[-1] in '.!?') and s[1][0].isalpha():
                s[1] = s[1][0].upper() + s[1][1:]
            prev = s[1] if not prev else prev + s[1]
        text = join_segments(segs)
        if re.fullmatch(r'[a-z]+( [a-z]+)*', text):
            segs[0][1] = segs[0][1][0].upper() + segs[0][1][1:]
    return segs


def word_positions(text, word):
    return [m.start() for m in re.finditer(r'(?<![A-Za-z])' + re.escape(word) + r'(?![A-Za-z])', text, re.I)]


def apply_misrec(segs, rng):
    cands = []
    for si, (role, text) in enumerate(segs):
        if role not in ('part', 'abandoned', 'final'):
            continue
        toks = text.split(' ')
        for ti, tok in enumerate(toks):
            for word, rep, need_unit in GEN_MISREC:
                if tok != word:
                    continue
                if need_unit:
                    if ti + 1 >= len(toks) or toks[ti + 1] not in GEN_UNIT_TOKENS:
                        continue
                    if ti > 0 and toks[ti - 1] in GEN_NUMBER_TOKENS:
                        continue
                cands.append((si, ti, rep))
    if not cands:
        return False
    si, ti, rep = rng.choice(cands)
    toks = segs[si][1].split(' ')
    toks[ti] = rep
    segs[si][1] = ' '.join(toks)
    return True


def apply_typo(segs, rng):
    cands = []
    for si, (role, text) in enumerate(segs):
        if role not in ('part', 'abandoned', 'final'):
            continue
        for word, variants in GEN_TYPOS:
            for pos in word_positions(text, word):
                cands.append((si, pos, word, variants))
    if not cands:
        return False
    si, pos, word, variants = rng.choice(cands)
    text = segs[si][1]
    rep = rng.choice(variants)
    if text[pos].isupper():
        rep = rep[0].upper() + rep[1:]
    segs[si][1] = text[:pos] + rep + text[pos + len(word):]
    return True


# =====================================================================================
# Pose (a): structure -> 3x3 homogeneous SE(2) matrices
# =====================================================================================

S_SLIGHT_DEG = 15.0
S_SMALL_M = 0.5
S_DEFAULT_M = 1.0
S_DEFAULT_TURN = 90.0
S_DEFAULT_DIAG = 45.0


def s_sign(side):
    return 1.0 if side == 'L' else -1.0


def struct_directive_pose(d):
    k = d['d']
    if k in ('forward', 'backward', 'left', 'right'):
        D = S_DEFAULT_M if d['q'] is None else q_metres(d['q'])
        return {'forward': (D, 0.0, 0.0), 'backward': (-D, 0.0, 0.0),
                'left': (0.0, D, 90.0), 'right': (0.0, -D, -90.0)}[k]
    if k == 'diagonal':
        D = q_metres(d['q'])
        a = s_sign(d['side']) * (S_DEFAULT_DIAG if d['angle'] is None else float(d['angle']['n']))
        return (D * math.cos(math.radians(a)), D * math.sin(math.radians(a)), a)
    if k == 'turn':
        A = S_DEFAULT_TURN if d['angle'] is None else float(d['angle']['n'])
        return (0.0, 0.0, s_sign(d['side']) * A)
    if k == 'turn_around':
        return (0.0, 0.0, 180.0)
    if k in ('slight_turn', 'side_amount'):
        return (0.0, 0.0, s_sign(d['side']) * S_SLIGHT_DEG)
    if k == 'small_move':
        return ((S_SMALL_M if d['dirn'] == 'F' else -S_SMALL_M), 0.0, 0.0)
    if k == 'stop':
        return (0.0, 0.0, 0.0)
    if k == 'implicit':
        x = 0.0
        y = 0.0
        for axis, q in d['comps']:
            m = q_metres(q)
            if axis == 'F':
                x += m
            elif axis == 'B':
                x -= m
            elif axis == 'L':
                y += m
            else:
                y -= m
        return (x, y, math.degrees(math.atan2(y, x)))
    refuse('no pose for ' + k)


def se2(x, y, th_deg):
    t = math.radians(th_deg)
    c = math.cos(t)
    s = math.sin(t)
    return [[c, -s, x], [s, c, y], [0.0, 0.0, 1.0]]


def matmul(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def struct_pose(st):
    M = se2(0.0, 0.0, 0.0)
    for d in st['parts']:
        M = matmul(M, se2(*struct_directive_pose(d)))
    return (M[0][2], M[1][2], math.degrees(math.atan2(M[1][0], M[0][0])))


def struct_kind(st):
    if st['abandoned'] is not None:
        return 'correction'
    n = len(st['parts'])
    if n == 2:
        return 'sequence2'
    if n == 3:
        return 'sequence3'
    d = st['parts'][0]
    k = d['d']
    if k in ('forward', 'backward', 'left', 'right'):
        D = S_DEFAULT_M if d['q'] is None else q_metres(d['q'])
        return 'long_move' if D >= 6.0 else k
    if k == 'implicit':
        return 'implicit_goal'
    return k


def struct_norm(d):
    """Normalised description of a structure directive, for comparison with the parser's."""
    k = d['d']
    out = {'cls': k, 'side': None, 'dist': None, 'angle': None, 'dirn': None, 'dir_word': None, 'vec': None}
    if k in ('forward', 'backward', 'left', 'right'):
        out['dist'] = S_DEFAULT_M if d['q'] is None else q_metres(d['q'])
        if k in ('left', 'right'):
            out['side'] = 'L' if k == 'left' else 'R'
        if k == 'forward':
            out['dir_word'] = d['dir_said']
    elif k == 'diagonal':
        out['side'] = d['side']
        out['dist'] = q_metres(d['q'])
        out['angle'] = S_DEFAULT_DIAG if d['angle'] is None else float(d['angle']['n'])
    elif k == 'turn':
        out['side'] = d['side']
        out['angle'] = S_DEFAULT_TURN if d['angle'] is None else float(d['angle']['n'])
    elif k in ('slight_turn', 'side_amount'):
        out['side'] = d['side']
    elif k == 'small_move':
        out['dirn'] = d['dirn']
    elif k == 'implicit':
        x, y, _ = struct_directive_pose(d)
        out['vec'] = (x, y, len(d['comps']))
    return out


def struct_magnitudes(st):
    """Range checks on the structure."""
    ds = list(st['parts'])
    if st['abandoned'] is not None:
        ds.append(st['abandoned'])
    for d in ds:
        k = d['d']
        if d.get('q') is not None:
            m = q_metres(d['q'])
            if not (0.1 - 1e-12 <= m <= 12.0 + 1e-12):
                refuse('distance out of range: %r' % m)
        if k in ('turn', 'diagonal') and d.get('angle') is not None:
            a = float(d['angle']['n'])
            if not (0.0 < a <= 180.0):
                refuse('angle out of range: %r' % a)
            if k == 'diagonal' and not (10.0 <= a <= 80.0):
                refuse('diagonal angle out of range: %r' % a)
        if k == 'implicit':
            for _, q in d['comps']:
                m = q_metres(q)
                if not (0.1 <= m <= 12.0):
                    refuse('implicit offset out of range')
            x, y, _ = struct_directive_pose(d)
            if math.hypot(x, y) > 12.0:
                refuse('implicit goal too far')
    kind = struct_kind(st)
    if kind in ('forward', 'backward', 'left', 'right'):
        if struct_norm(st['parts'][0])['dist'] >= 6.0:
            refuse('plain move of 6 m or more')
    if kind == 'long_move':
        D = struct_norm(st['parts'][0])['dist']
        if not (6.0 <= D <= 12.0):
            refuse('long move out of 6-12 m')


# =====================================================================================
# Pose (b): wording -> independent parser -> complex-number replay
# =====================================================================================

class PErr(Exception):
    pass


# The parser's own unit table: word -> (dimension, metres or degrees per unit).
P_UNITS = {}
for _w in ['m', 'meter', 'meters', 'metre', 'metres']:
    P_UNITS[_w] = ('L', 1.0)
for _w in ['cm', 'centimeter', 'centimeters', 'centimetre', 'centimetres']:
    P_UNITS[_w] = ('L', 0.01)
for _w in ['ft', 'foot', 'feet']:
    P_UNITS[_w] = ('L', 0.3048)
for _w in ['inch', 'inches']:
    P_UNITS[_w] = ('L', 0.0254)
for _w in ['yd', 'yds', 'yard', 'yards']:
    P_UNITS[_w] = ('L', 0.9144)
for _w in ['degree', 'degrees', 'deg', 'degs']:
    P_UNITS[_w] = ('A', 1.0)

P_SMALLNUM = {'zero': 0, 'nought': 0, 'one': 1, 'two': 2, 'three': 3, 'four': 4, 'five': 5, 'six': 6,
              'seven': 7, 'eight': 8, 'nine': 9, 'ten': 10, 'eleven': 11, 'twelve': 12, 'thirteen': 13,
              'fourteen': 14, 'fifteen': 15, 'sixteen': 16, 'seventeen': 17, 'eighteen': 18, 'nineteen': 19}
P_TENSNUM = {'twenty': 20, 'thirty': 30, 'forty': 40, 'fifty': 50, 'sixty': 60, 'seventy': 70, 'eighty': 80,
             'ninety': 90}
P_NUMWORDS = list(P_SMALLNUM) + list(P_TENSNUM) + ['hundred', 'point', 'half', 'quarter', 'quarters',
                                                    'couple', 'few', 'dozen']
P_FWD = ['forward', 'forwards', 'ahead', 'fwd', 'straight', 'further', 'onward', 'onwards', 'front']
P_BACK = ['back', 'backward', 'backwards', 'reverse', 'reversing']
P_BEHIND = ['behind']
P_CCW_WORDS = ['anticlockwise', 'counterclockwise', 'ccw']
P_CW_WORDS = ['clockwise', 'cw']
P_TURNV = ['turn', 'rotate', 'spin', 'pivot', 'swivel', 'yaw', 'turning', 'rotating', 'spinning']
P_AROUND = ['around', 'round', 'uturn']
P_DIAG = ['diagonal', 'diagonally']
P_SMALL = ['little', 'bit', 'touch', 'tad', 'smidge', 'slightly', 'tiny', 'wee', 'hair']
P_STOPW = ['stop', 'halt', 'freeze', 'stay']
P_MOVEV = ['go', 'move', 'drive', 'roll', 'head', 'travel', 'advance', 'proceed', 'come', 'shift', 'slide',
           'scoot', 'edge', 'nudge', 'creep', 'shuffle', 'ease', 'step', 'walk', 'moving', 'going', 'driving',
           'rolling', 'zoom']
P_STATE = ['is', 'are', 'am', 'im', 'its', 'were', 'theyre', 'hes', 'shes', 'standing', 'sitting', 'waiting',
           'parked', 'located']
P_MISREC = {'write': 'right', 'rite': 'right', 'wright': 'right', 'feat': 'feet', 'too': 'two', 'tree': 'three',
            'degrease': 'degrees', 'foreword': 'forward', 'tern': 'turn', 'won': 'one', 'ate': 'eight'}
P_OTHER = ['left', 'right', 'a', 'an', 'and', 'of', 'anti', 'counter', 'u', 'hold', 'position', 'still', 'dont',
           'not', 'stand']
P_KNOWN = (list(P_UNITS) + P_NUMWORDS + P_FWD + P_BACK + P_BEHIND + P_CCW_WORDS + P_CW_WORDS + P_TURNV + P_AROUND
           + P_DIAG + P_SMALL + P_STOPW + P_MOVEV + P_STATE + P_OTHER)
# words that must never appear in framing, filler or connectors
P_FORBID = (list(P_UNITS) + P_NUMWORDS + P_FWD + P_BACK + P_BEHIND + P_CCW_WORDS + P_CW_WORDS + P_TURNV
            + P_AROUND + P_DIAG + P_SMALL + P_STOPW + P_MOVEV + ['left', 'right', 'anti', 'u', 'hold', 'still']
            + list(P_MISREC))
# targets of nearest-word repair, with the meaning group of each
P_FUZZY = [('forward', 'fwd'), ('forwards', 'fwd'), ('backward', 'bwd'), ('backwards', 'bwd'), ('ahead', 'ahead'),
           ('straight', 'straight'), ('reverse', 'reverse'), ('behind', 'behind'), ('left', 'left'),
           ('right', 'right'), ('clockwise', 'cw'), ('anticlockwise', 'ccw'), ('counterclockwise', 'ccw'),
           ('turn', 'turn'), ('rotate', 'rotate'), ('around', 'around'), ('diagonal', 'diag'),
           ('diagonally', 'diag'), ('metre', 'metre'), ('metres', 'metre'), ('meter', 'metre'),
           ('meters', 'metre'), ('centimetre', 'cm'), ('centimetres', 'cm'), ('centimeter', 'cm'),
           ('centimeters', 'cm'), ('feet', 'feet'), ('foot', 'foot'), ('inch', 'inch'), ('inches', 'inch'),
           ('yard', 'yard'), ('yards', 'yard'), ('degree', 'degree'), ('degrees', 'degree'), ('three', '3'),
           ('four', '4'), ('five', '5'), ('seven', '7'), ('eight', '8'), ('nine', '9'), ('eleven', '11'),
           ('twelve', '12'), ('thirteen', '13'), ('fifteen', '15'), ('twenty', '20'), ('thirty', '30'),
           ('forty', '40'), ('fifty', '50'), ('sixty', '60'), ('seventy', '70'), ('eighty', '80'),
           ('ninety', '90'), ('hundred', '100'), ('half', 'half'), ('quarter', 'quarter'),
           ('quarters', 'quarter'), ('couple', 'couple'), ('slightly', 'slightly'), ('little', 'little'),
           ('stop', 'stop')]
# ordinary words that happen to lie one letter from a motion word: never repaired
P_PLAIN = ['there', 'your', 'fire', 'fine', 'even', 'more', 'tour', 'hear', 'light', 'night', 'seen', 'lift',
           'nice', 'line', 'mine', 'hour', 'pour', 'step', 'shop', 'lightly', 'tight', 'bright', 'ground',
           'fight', 'sight', 'might', 'hall', 'calf', 'tent', 'meet', 'feel', 'hard', 'food', 'boot', 'none',
           'wine', 'fort', 'forth', 'fifth', 'thirsty', 'sever', 'heave', 'leave', 'stow', 'stoop', 'spot',
           'sofa', 'gate', 'cake', 'mate', 'dave', 'site', 'live']


def p_osa(a, b):
    """Optimal string alignment distance (Damerau-Levenshtein with adjacent transpositions)."""
    la = len(a)
    lb = len(b)
    d = [[0] * (lb + 1) for _ in range(la + 1)]
    for i in range(la + 1):
        d[i][0] = i
    for j in range(lb + 1):
        d[0][j] = j
    for i in range(1, la + 1):
        for j in range(1, lb + 1):
            cost = 0 if a[i - 1] == b[j - 1] else 1
            d[i][j] = min(d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost)
            if i > 1 and j > 1 and a[i - 1] == b[j - 2] and a[i - 2] == b[j - 1]:
                d[i][j] = min(d[i][j], d[i - 2][j - 2] + 1)
    return d[la][lb]


def p_is_digits(tok):
    return re.fullmatch(r'\d+(?:\.\d+)?', tok) is not None


def p_tokens(text):
    s = text.lower().replace('\u2019', "'").replace("'", '')
    return re.findall(r'\d+(?:\.\d+)?|[a-z]+', s)


def p_fuzzy(tok):
    if len(tok) < 4 or tok in P_KNOWN or tok in P_PLAIN or p_is_digits(tok):
        return None
    hits = [(w, g) for (w, g) in P_FUZZY if p_osa(tok, w) <= 1]
    if not hits:
        return None
    groups = []
    for _, g in hits:
        if g not in groups:
            groups.append(g)
    if len(groups) > 1:
        raise PErr('misspelling %r is close to several words' % tok)
    return hits[0][0]


def p_normalise(tokens):
    out = []
    typos = 0
    mis = 0
    for tok in tokens:
        if tok in P_MISREC:
            out.append(P_MISREC[tok])
            mis += 1
            continue
        rep = p_fuzzy(tok)
        if rep is not None:
            out.append(rep)
            typos += 1
        else:
            out.append(tok)
    return out, typos, mis


def p_sub100(t, i):
    n = len(t)
    if i < n and t[i] in P_TENSNUM:
        v = P_TENSNUM[t[i]]
        if i + 1 < n and t[i + 1] in P_SMALLNUM and 1 <= P_SMALLNUM[t[i + 1]] <= 9:
            return v + P_SMALLNUM[t[i + 1]], i + 2
        return v, i + 1
    if i < n and t[i] in P_SMALLNUM:
        return P_SMALLNUM[t[i]], i + 1
    return None


def p_cardinal(t, i):
    n = len(t)
    h = None
    if i + 1 < n and t[i + 1] == 'hundred':
        if t[i] in ('a', 'an'):
            h = 100
        elif t[i] in P_SMALLNUM and 1 <= P_SMALLNUM[t[i]] <= 9:
            h = 100 * P_SMALLNUM[t[i]]
    if h is not None:
        j = i + 2
        k = j
        if k < n and t[k] == 'and' and k + 1 < n and (t[k + 1] in P_SMALLNUM or t[k + 1] in P_TENSNUM):
            k += 1
        r = p_sub100(t, k)
        if r is not None:
            return h + r[0], r[1]
        return h, j
    return p_sub100(t, i)


def p_quantity(t, i):
    """Parse a quantity starting at token i: (count, unit word, end) or None; raises on a bare number."""
    n = len(t)
    tok = t[i]
    a_style = False
    nxt = t[i + 1] if i + 1 < n else None
    if tok in ('a', 'an'):
        if nxt == 'couple':
            val, j = 2.0, i + 2
            if j < n and t[j] == 'of':
                j += 1
        elif nxt == 'few':
            val, j = 3.0, i + 2
        elif nxt == 'hundred':
            val, j = p_cardinal(t, i)
            val = float(val)
        elif nxt == 'quarter':
            if t[i + 2:i + 4] not in (['of', 'a'], ['of', 'an']):
                raise PErr('a quarter without "of a"')
            val, j = 0.25, i + 4
        elif nxt in P_UNITS:
            val, j, a_style = 1.0, i + 1, True
        else:
            return None
    elif tok == 'half':
        if nxt not in ('a', 'an'):
            raise PErr('"half" without "a"')
        val, j = 0.5, i + 2
    elif p_is_digits(tok):
        val, j = float(tok), i + 1
    elif tok in P_SMALLNUM or tok in P_TENSNUM:
        val, j = p_cardinal(t, i)
        val = float(val)
        if j < n and t[j] == 'point':
            digs = []
            k = j + 1
            while k < n and t[k] in P_SMALLNUM and P_SMALLNUM[t[k]] <= 9:
                digs.append(str(P_SMALLNUM[t[k]]))
                k += 1
            if not digs:
                raise PErr('"point" without digits')
            val = float(str(int(val)) + '.' + ''.join(digs))
            j = k
        elif t[j:j + 3] == ['and', 'a', 'half']:
            val += 0.5
            j += 3
        elif t[j:j + 3] == ['and', 'a', 'quarter']:
            val += 0.25
            j += 3
        elif t[j:j + 3] == ['and', 'three', 'quarters']:
            val += 0.75
            j += 3
        elif j < n and t[j] in ('quarter', 'quarters'):
            val = val / 4.0
            j += 1
            if t[j:j + 2] in (['of', 'a'], ['of', 'an']):
                j += 2
    else:
        return None
    if j >= n or t[j] not in P_UNITS:
        raise PErr('number without a unit')
    unit = t[j]
    j += 1
    if a_style and t[j:j + 3] == ['and', 'a', 'half']:
        val += 0.5
        j += 3
    return val, unit, j


def p_extract(t):
    qs = []
    used = [False] * len(t)
    i = 0
    while i < len(t):
        tok = t[i]
        if tok in ('a', 'an', 'half') or p_is_digits(tok) or tok in P_SMALLNUM or tok in P_TENSNUM:
            r = p_quantity(t, i)
            if r is not None:
                val, unit, j = r
                dim, fac = P_UNITS[unit]
                if qs and qs[-1]['end'] == i and qs[-1]['dim'] == 'L' and dim == 'L':
                    qs[-1]['val'] += val * fac
                    qs[-1]['end'] = j
                else:
                    qs.append({'start': i, 'end': j, 'dim': dim, 'val': val * fac})
                for k in range(i, j):
                    used[k] = True
                i = j
                continue
        i += 1
    for k, tok in enumerate(t):
        if not used[k]:
            if tok in P_UNITS:
                raise PErr('unit without a number')
            if tok in P_NUMWORDS or p_is_digits(tok):
                raise PErr('number without a unit')
    return qs


def p_sides(t):
    sides = []
    for i, tok in enumerate(t):
        if tok == 'left':
            sides.append('L')
        elif tok == 'right':
            sides.append('R')
        elif tok in P_CCW_WORDS:
            sides.append('L')
        elif tok in P_CW_WORDS:
            sides.append('L' if (i > 0 and t[i - 1] in ('anti', 'counter')) else 'R')
    if 'L' in sides and 'R' in sides:
        raise PErr('both left and right in one part')
    return sides[0] if sides else None


def p_flags(t):
    f = {}
    f['fwd'] = any(x in P_FWD for x in t)
    f['back'] = any(x in P_BACK for x in t)
    f['behind'] = 'behind' in t
    f['turnv'] = any(x in P_TURNV for x in t)
    f['around'] = any(x in P_AROUND for x in t) or any(t[i] == 'u' and t[i + 1] == 'turn'
                                                       for i in range(len(t) - 1))
    f['diag'] = any(x in P_DIAG for x in t)
    f['small'] = any(x in P_SMALL for x in t)
    f['state'] = any(x in P_STATE for x in t)
    f['stop'] = (any(x in P_STOPW for x in t) or ('hold' in t and 'position' in t) or
                 ('stand' in t and 'still' in t) or
                 (('dont' in t or 'not' in t) and any(x in P_MOVEV for x in t)))
    f['side'] = p_sides(t)
    if f['fwd'] and f['back']:
        raise PErr('both forward and backward in one part')
    return f


def p_blank(cls):
    return {'cls': cls, 'side': None, 'dist': None, 'angle': None, 'dirn': None, 'dir_word': None, 'vec': None}


def p_implicit(t, qs):
    if any(q['dim'] == 'A' for q in qs):
        raise PErr('angle in an implicit goal')
    axis_of = {}
    for w in ['ahead', 'front', 'forward', 'forwards', 'straight']:
        axis_of[w] = 'F'
    axis_of['behind'] = 'B'
    axis_of['left'] = 'L'
    axis_of['right'] = 'R'

    def axes_in(lo, hi):
        out = []
        for k in range(lo, hi):
            a = axis_of.get(t[k])
            if a is not None and a not in out:
                out.append(a)
        return out

    def add(vec, axis, d):
        x, y = vec
        if axis == 'F':
            return (x + d, y)
        if axis == 'B':
            return (x - d, y)
        if axis == 'L':
            return (x, y + d)
        return (x, y - d)

    if len(qs) == 1:
        ax = axes_in(0, len(t))
        if len(ax) != 1:
            raise PErr('implicit goal needs exactly one direction for one distance')
        vec = add((0.0, 0.0), ax[0], qs[0]['val'])
    elif len(qs) == 2:
        inside = [False] * len(t)
        for q in qs:
            for k in range(q['start'], q['end']):
                inside[k] = True
        ands = [k for k in range(len(t)) if t[k] == 'and' and not inside[k]]
        if len(ands) != 1:
            raise PErr('implicit goal with two distances needs one "and"')
        cut = ands[0]
        vec = (0.0, 0.0)
        used_axes = []
        for lo, hi in ((0, cut), (cut + 1, len(t))):
            cq = [q for q in qs if lo <= q['start'] and q['end'] <= hi]
            ax = axes_in(lo, hi)
            if len(cq) != 1 or len(ax) != 1:
                raise PErr('implicit clause needs one distance and one direction')
            used_axes.append(ax[0])
            vec = add(vec, ax[0], cq[0]['val'])
        fb = [a for a in used_axes if a in ('F', 'B')]
        lr = [a for a in used_axes if a in ('L', 'R')]
        if len(fb) != 1 or len(lr) != 1:
            raise PErr('implicit goal needs one fore/aft and one side offset')
    else:
        raise PErr('implicit goal needs one or two distances')
    r = p_blank('implicit')
    r['vec'] = (vec[0], vec[1], len(qs))
    return r


def p_classify(t, qs, f):
    dq = [q for q in qs if q['dim'] == 'L']
    aq = [q for q in qs if q['dim'] == 'A']
    if len(dq) > 1 and not f['state']:
        raise PErr('several distances in one part')
    if len(aq) > 1:
        raise PErr('several angles in one part')
    dist = dq[0]['val'] if dq else None
    ang = aq[0]['val'] if aq else None
    side = f['side']
    if f['stop']:
        if qs or side or f['fwd'] or f['back']:
            raise PErr('stop with a motion')
        return p_blank('stop')
    if f['state']:
        return p_implicit(t, qs)
    if f['behind']:
        raise PErr('"behind" outside an implicit goal')
    if f['around']:
        if qs or side:
            raise PErr('turn around with an amount or a side')
        return p_blank('turn_around')
    if f['turnv']:
        if dist is not None:
            raise PErr('turn with a distance')
        if side is None:
            raise PErr('turn without a side')
        if ang is not None:
            r = p_blank('turn')
            r['side'] = side
            r['angle'] = ang
            return r
        if f['small']:
            r = p_blank('slight_turn')
            r['side'] = side
            return r
        r = p_blank('turn')
        r['side'] = side
        r['angle'] = 90.0
        return r
    if f['diag'] or (f['fwd'] and side) or ang is not None:
        if f['back']:
            raise PErr('backward diagonal')
        if side is None:
            raise PErr('diagonal without a side')
        r = p_blank('diagonal')
        r['side'] = side
        r['dist'] = 1.0 if dist is None else dist
        r['angle'] = 45.0 if ang is None else ang
        return r
    if f['small'] and not qs:
        if side is not None:
            r = p_blank('side_amount')
            r['side'] = side
            return r
        if f['fwd'] or f['back']:
            r = p_blank('small_move')
            r['dirn'] = 'F' if f['fwd'] else 'B'
            return r
        raise PErr('small amount with no direction')
    if f['small']:
        raise PErr('small amount with a number')
    if f['fwd']:
        r = p_blank('forward')
        r['dist'] = 1.0 if dist is None else dist
        r['dir_word'] = True
        return r
    if f['back']:
        r = p_blank('backward')
        r['dist'] = 1.0 if dist is None else dist
        return r
    if side is not None:
        r = p_blank('left' if side == 'L' else 'right')
        r['side'] = side
        r['dist'] = 1.0 if dist is None else dist
        return r
    if dist is not None:
        r = p_blank('forward')
        r['dist'] = dist
        r['dir_word'] = False
        return r
    raise PErr('no motion in a part')


def p_analyse(text):
    t, typos, mis = p_normalise(p_tokens(text))
    qs = p_extract(t)
    f = p_flags(t)
    return t, qs, f, typos, mis


def p_part(text):
    t, qs, f, typos, mis = p_analyse(text)
    r = p_classify(t, qs, f)
    p_ranges(r)
    return r, typos, mis


def p_fragment(text, abandoned):
    """A correction's final words: read alone if they carry a directive word, else inherit."""
    t, qs, f, typos, mis = p_analyse(text)
    cue = f['stop'] or f['state'] or f['around'] or f['turnv'] or f['diag'] or f['fwd'] or f['back'] or f['small']
    if cue:
        r = p_classify(t, qs, f)
    else:
        r = dict(abandoned)
        changed = False
        if f['side'] is not None:
            if r['side'] is None:
                raise PErr('side correction of a directive without a side')
            r['side'] = f['side']
            if r['cls'] in ('left', 'right'):
                r['cls'] = 'left' if f['side'] == 'L' else 'right'
            changed = True
        for q in qs:
            if q['dim'] == 'L':
                if r['dist'] is None:
                    raise PErr('distance correction of a directive without a distance')
                r['dist'] = q['val']
            else:
                if r['cls'] not in ('turn', 'diagonal'):
                    raise PErr('angle correction of a directive without an angle')
                r['angle'] = q['val']
            changed = True
        if not changed:
            raise PErr('correction says nothing')
    p_ranges(r)
    return r, typos, mis


def p_ranges(r):
    if r['dist'] is not None and not (0.1 - 1e-12 <= r['dist'] <= 12.0 + 1e-12):
        raise PErr('parsed distance out of range')
    if r['angle'] is not None and not (0.0 < r['angle'] <= 180.0):
        raise PErr('parsed angle out of range')
    if r['vec'] is not None and math.hypot(r['vec'][0], r['vec'][1]) > 12.0 + 1e-12:
        raise PErr('parsed goal too far')


def p_local(r):
    """Local displacement (complex) and rotation (degrees) of one parsed part."""
    c = r['cls']
    sgn = 1.0 if r['side'] == 'L' else -1.0
    if c == 'forward':
        return complex(r['dist'], 0.0), 0.0
    if c == 'backward':
        return complex(-r['dist'], 0.0), 0.0
    if c == 'left':
        return 1j * r['dist'], 90.0
    if c == 'right':
        return -1j * r['dist'], -90.0
    if c == 'diagonal':
        a = sgn * r['angle']
        return r['dist'] * cmath.exp(1j * math.radians(a)), a
    if c == 'turn':
        return 0j, sgn * r['angle']
    if c == 'turn_around':
        return 0j, 180.0
    if c in ('slight_turn', 'side_amount'):
        return 0j, sgn * 15.0
    if c == 'small_move':
        return complex(0.5 if r['dirn'] == 'F' else -0.5, 0.0), 0.0
    if c == 'stop':
        return 0j, 0.0
    if c == 'implicit':
        v = complex(r['vec'][0], r['vec'][1])
        return v, math.degrees(cmath.phase(v))
    raise PErr('no local motion for ' + c)


def p_replay(parsed):
    pos = 0j
    head = 0.0
    for r in parsed:
        disp, rot = p_local(r)
        pos += cmath.exp(1j * math.radians(head)) * disp
        head += rot
    return pos.real, pos.imag, head


def p_kind(roles, parsed):
    if 'final' in roles:
        return 'correction'
    n = roles.count('part')
    if n == 2:
        return 'sequence2'
    if n == 3:
        return 'sequence3'
    r = parsed[0]
    if r['cls'] in ('forward', 'backward', 'left', 'right'):
        return 'long_move' if r['dist'] >= 6.0 else r['cls']
    if r['cls'] == 'implicit':
        return 'implicit_goal'
    return r['cls']


def p_check_frame(text):
    for tok in p_tokens(text):
        if p_is_digits(tok):
            raise PErr('digit in framing')
        if tok in P_FORBID:
            raise PErr('motion/number/direction word %r in framing' % tok)
        if len(tok) >= 4 and tok not in P_PLAIN and tok not in P_KNOWN:
            if any(p_osa(tok, w) <= 1 for (w, _) in P_FUZZY):
                raise PErr('near-motion word %r in framing' % tok)


def parse_row(segs):
    """Returns (pose, parsed parts, parsed abandoned or None, kind, typos, misrecognitions)."""
    roles = [r for r, _ in segs]
    parsed = []
    abandoned = None
    typos = 0
    mis = 0
    for role, text in segs:
        if role in ('frame', 'conn'):
            p_check_frame(text)
        elif role == 'part':
            r, ty, mi = p_part(text)
            parsed.append(r)
            typos += ty
            mis += mi
        elif role == 'abandoned':
            abandoned, ty, mi = p_part(text)
            typos += ty
            mis += mi
        elif role == 'final':
            if abandoned is None:
                raise PErr('correction without an abandoned part')
            r, ty, mi = p_fragment(text, abandoned)
            parsed.append(r)
            typos += ty
            mis += mi
        else:
            raise PErr('unknown role ' + role)
    return p_replay(parsed), parsed, abandoned, p_kind(roles, parsed), typos, mis


# =====================================================================================
# Formatting and checks
# =====================================================================================

def wrap_deg(a):
    t = math.fmod(a, 360.0)
    if t <= -180.0:
        t += 360.0
    elif t > 180.0:
        t -= 360.0
    return t


def fmt4(v):
    s = '%.4f' % v
    if s == '-0.0000':
        s = '0.0000'
    return s


def fmt_theta(a):
    s = fmt4(wrap_deg(a))
    if s == '-180.0000':
        s = '180.0000'
    return s


def norm_key(text):
    s = re.sub(r'[^a-z0-9 ]', ' ', text.lower())
    return re.sub(r' +', ' ', s).strip()


def same_norm(a, b):
    for key in ('cls', 'side', 'dirn', 'dir_word'):
        if a[key] != b[key]:
            return False
    for key in ('dist', 'angle'):
        if (a[key] is None) != (b[key] is None):
            return False
        if a[key] is not None and abs(a[key] - b[key]) > TOL:
            return False
    if (a['vec'] is None) != (b['vec'] is None):
        return False
    if a['vec'] is not None:
        if a['vec'][2] != b['vec'][2] or abs(a['vec'][0] - b['vec'][0]) > TOL or abs(a['vec'][1] - b['vec'][1]) > TOL:
            return False
    return True


def check_whitespace(text):
    if text != text.strip(' '):
        refuse('leading or trailing space')
    if '  ' in text:
        refuse('double space')
    if re.search(r'[^\S ]', text):
        refuse('tab, newline or other whitespace')
    if re.search(r' [,.;:!?]', text):
        refuse('space before punctuation')
    if not text:
        refuse('empty text')


TRANSCRIPT_RE = re.compile(r'[a-z]+( [a-z]+)*')


def check_row(row):
    st = row['st']
    segs = row['segs']
    text = row['text']
    if join_segments(segs) != text:
        refuse('segments do not join to the text')
    check_whitespace(text)
    if '\t' in text:
        refuse('tab in text')
    # kind and parts from the structure
    kind = struct_kind(st)
    if kind != row['kind']:
        refuse('planned kind %s but structure gives %s' % (row['kind'], kind))
    nparts = len(st['parts'])
    if kind in ('sequence2', 'sequence3'):
        if nparts != int(kind[-1]):
            refuse('wrong parts count')
        for d in st['parts']:
            if d['d'] in ('stop', 'implicit'):
                refuse('stop or implicit goal inside a sequence')
        rot = ['turn', 'turn_around', 'slight_turn', 'side_amount']
        ps = st['parts']
        for i in range(1, nparts):
            same = ps[i]['d'] == ps[i - 1]['d']
            if same or (ps[i]['d'] in rot and ps[i - 1]['d'] in rot):
                refuse('sequence with a repeated type or two rotations in a row')
        for i, d in enumerate(ps):
            if d['d'] in ('forward', 'backward', 'left', 'right') and d['q'] is None:
                for j in (i - 1, i + 1):
                    if 0 <= j < nparts and ps[j]['d'] not in rot:
                        refuse('a move without a distance next to another move in a sequence')
    elif nparts != 1:
        refuse('non-sequence with several parts')
    struct_magnitudes(st)
    # transcript form
    if row['tr']:
        if not TRANSCRIPT_RE.fullmatch(text):
            refuse('transcript row with capitals, digits or punctuation')
    else:
        if TRANSCRIPT_RE.fullmatch(text):
            refuse('typed row that looks like a transcript')
    if row['tr'] and re.search(r'\d', text):
        refuse('digits in a transcript row')
    # parse the wording
    try:
        (px, py, pth), parsed, p_ab, pkind, typos, mis = parse_row(segs)
    except PErr as e:
        refuse('parser refused (%s)' % e)
    if pkind != kind:
        refuse('parser kind %s != structure kind %s' % (pkind, kind))
    if [r for r, _ in segs].count('part') + [r for r, _ in segs].count('final') != nparts:
        refuse('segment parts count differs from structure')
    for d, r in zip(st['parts'], parsed):
        if not same_norm(struct_norm(d), r):
            refuse('parsed part differs from structure: %r vs %r' % (struct_norm(d), r))
    if st['abandoned'] is not None:
        if p_ab is None or not same_norm(struct_norm(st['abandoned']), p_ab):
            refuse('abandoned part parses differently')
        ab_pose = struct_directive_pose(st['abandoned'])
        fin_pose = struct_directive_pose(st['parts'][0])
        if (abs(ab_pose[0] - fin_pose[0]) < 1e-6 and abs(ab_pose[1] - fin_pose[1]) < 1e-6 and
                abs(wrap_deg(ab_pose[2] - fin_pose[2])) < 1e-6):
            refuse('correction that changes nothing')
    if typos != (1 if row['typo'] else 0):
        refuse('typo count %d, planned %d' % (typos, 1 if row['typo'] else 0))
    if mis != (1 if row['misrec'] else 0):
        refuse('misrecognition count %d, planned %d' % (mis, 1 if row['misrec'] else 0))
    # the two poses
    sx, sy, sth = struct_pose(st)
    if abs(sx - px) > TOL or abs(sy - py) > TOL or abs(wrap_deg(sth - pth)) > TOL:
        refuse('pose mismatch: structure (%r, %r, %r) vs wording (%r, %r, %r)' % (sx, sy, sth, px, py, pth))
    if math.hypot(sx, sy) > 12.0 + 1e-12:
        refuse('final position more than 12 m from the start')
    row['pose'] = (sx, sy, sth)
    row['parts'] = nparts


# =====================================================================================
# Plan, generate, check, write
# =====================================================================================

def make_plan(rng):
    plan = []
    for kind, n, ntr, ntypo, nmis, variants in PLAN:
        vs = []
        for v, c in variants:
            vs += [v] * c
        if len(vs) != n:
            refuse('variant counts for %s do not add up' % kind)
        rng.shuffle(vs)
        idx = list(range(n))
        rng.shuffle(idx)
        tr_idx = idx[:ntr]
        typed_idx = idx[ntr:]
        mis_idx = tr_idx[:nmis]
        typo_idx = typed_idx[:ntypo]
        for i in range(n):
            plan.append({'kind': kind, 'variant': vs[i], 'tr': i in tr_idx, 'typo': i in typo_idx,
                         'misrec': i in mis_idx})
    return plan


def generate():
    rng = random.Random(SEED)
    plan = make_plan(rng)
    spk_cycle = []
    while len(spk_cycle) < len(plan):
        block = list(range(len(SPEAKERS)))
        rng.shuffle(block)
        spk_cycle += block
    set_cycle = []
    while len(set_cycle) < len(plan):
        block = list(range(len(SETTINGS)))
        rng.shuffle(block)
        set_cycle += block
    rows = []
    seen_exact = []
    seen_norm = []
    for pi, p in enumerate(plan):
        sp = SPEAKERS[spk_cycle[pi]]
        setting = SETTINGS[set_cycle[pi]]
        for attempt in range(400):
            ctx = Ctx(rng, sp, setting, p['tr'])
            st = build_structure(p['kind'], p['variant'], rng, sp, p['tr'])
            segs = render_row(st, p['kind'], ctx)
            if p['misrec'] and not apply_misrec(segs, rng):
                continue
            if p['typo'] and not apply_typo(segs, rng):
                continue
            text = join_segments(segs)
            sx, sy, _ = struct_pose(st)
            if math.hypot(sx, sy) > 12.0:
                continue
            if text in seen_exact or norm_key(text) in seen_norm:
                continue
            row = {'kind': p['kind'], 'variant': p['variant'], 'tr': p['tr'], 'typo': p['typo'],
                   'misrec': p['misrec'], 'st': st, 'segs': segs, 'text': text, 'speaker': sp['key'],
                   'setting': setting['key']}
            check_row(row)
            rows.append(row)
            seen_exact.append(text)
            seen_norm.append(norm_key(text))
            break
        else:
            refuse('could not generate a row for %r' % (p,))
    rng.shuffle(rows)
    return rows


def check_mix(rows):
    if len(rows) != N_ROWS:
        refuse('row count %d' % len(rows))
    for kind, n, ntr, ntypo, nmis, variants in PLAN:
        rk = [r for r in rows if r['kind'] == kind]
        if len(rk) != n:
            refuse('kind %s: %d rows, quota %d' % (kind, len(rk), n))
        if sum(1 for r in rk if r['tr']) != ntr:
            refuse('kind %s: transcript quota' % kind)
        if sum(1 for r in rk if r['typo']) != ntypo or sum(1 for r in rk if r['misrec']) != nmis:
            refuse('kind %s: typo or misrecognition quota' % kind)
        for v, c in variants:
            if sum(1 for r in rk if r['variant'] == v) != c:
                refuse('kind %s variant %s quota' % (kind, v))
    if sorted(set(r['kind'] for r in rows)) != sorted(KINDS):
        refuse('kinds differ from the list')
    if sum(1 for r in rows if r['tr']) != QUOTA_TRANSCRIPT:
        refuse('transcript total')
    if sum(1 for r in rows if r['typo']) != QUOTA_TYPO:
        refuse('typo total')
    if sum(1 for r in rows if r['misrec']) != QUOTA_MISREC:
        refuse('misrecognition total')
    for parts, n in QUOTA_PARTS:
        if sum(1 for r in rows if r['parts'] == parts) != n:
            refuse('parts %d quota' % parts)
    texts = [r['text'] for r in rows]
    if len(set(texts)) != len(texts) or len(set(norm_key(t) for t in texts)) != len(texts):
        refuse('duplicate texts')
    for r in rows:
        if r['tr'] and r['typo']:
            refuse('typo in a transcript row')
        if r['misrec'] and not r['tr']:
            refuse('misrecognition in a typed row')
    spk = [r['speaker'] for r in rows]
    for sp in SPEAKERS:
        if spk.count(sp['key']) < 20:
            refuse('speaker %s under-used' % sp['key'])
    sets = [r['setting'] for r in rows]
    for s in SETTINGS:
        if sets.count(s['key']) < 35:
            refuse('setting %s under-used' % s['key'])


def render_tsv(rows):
    lines = [HEADER]
    for r in rows:
        x, y, th = r['pose']
        lines.append('\t'.join([r['text'], fmt4(x), fmt4(y), fmt_theta(th), str(r['parts']), r['kind']]))
    return ('\n'.join(lines) + '\n').encode('utf-8')


def check_file(data):
    text = data.decode('utf-8')
    if '\r' in text or not text.endswith('\n'):
        refuse('line endings')
    lines = text.split('\n')[:-1]
    if lines[0] != HEADER or len(lines) != N_ROWS + 1:
        refuse('header or line count')
    num = re.compile(r'-?\d+\.\d{4}')
    for ln in lines[1:]:
        cols = ln.split('\t')
        if len(cols) != 6:
            refuse('column count')
        for c in cols[1:4]:
            if not num.fullmatch(c) or c == '-0.0000':
                refuse('number format')
        th = float(cols[3])
        if not (-180.0 < th <= 180.0):
            refuse('theta out of (-180, 180]')
        if cols[4] not in ('1', '2', '3') or cols[5] not in KINDS:
            refuse('parts or kind column')
        if (cols[5] in ('sequence2', 'sequence3')) != (cols[4] != '1') or \
                (cols[5] in ('sequence2', 'sequence3') and cols[4] != cols[5][-1]):
            refuse('parts column does not follow the kind')


def main():
    try:
        rows = generate()
        check_mix(rows)
        data = render_tsv(rows)
        check_file(data)
    except Refuse as e:
        sys.stderr.write('REFUSED, nothing written: %s\n' % e)
        return 1
    with open(OUT_PATH, 'wb') as fh:
        fh.write(data)
    with open(OUT_PATH, 'rb') as fh:
        if fh.read() != data:
            sys.stderr.write('file read back differs\n')
            return 1
    counts = {}
    for k in KINDS:
        counts[k] = sum(1 for r in rows if r['kind'] == k)
    print('rows: %d' % len(rows))
    print('kinds: ' + ', '.join('%s=%d' % (k, counts[k]) for k in KINDS))
    print('parts: ' + ', '.join('%d=%d' % (p, sum(1 for r in rows if r['parts'] == p)) for p in (1, 2, 3)))
    print('transcript rows: %d (with a misrecognition: %d); typed rows with a typo: %d' % (
        sum(1 for r in rows if r['tr']), sum(1 for r in rows if r['misrec']), sum(1 for r in rows if r['typo'])))
    print('speakers: ' + ', '.join('%s=%d' % (s['key'], sum(1 for r in rows if r['speaker'] == s['key']))
                                   for s in SPEAKERS))
    print('settings: ' + ', '.join('%s=%d' % (s['key'], sum(1 for r in rows if r['setting'] == s['key']))
                                   for s in SETTINGS))
    print('sha256 %s  %s' % (hashlib.sha256(data).hexdigest(), os.path.basename(OUT_PATH)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
