#!/usr/bin/env python3
"""Probe set L: 300 natural-language robot motion commands with ground-truth final poses.

Writes probe_l_commands.tsv next to this script (UTF-8, '\\n' line endings):
    command<TAB>x_m<TAB>y_m<TAB>theta_deg<TAB>parts<TAB>kind
x forward, y to the robot's left (metres), theta counter-clockwise (degrees), all in the
robot's start frame (REP-103); 4 decimals; theta wrapped to (-180, 180] (-180 is printed
180.0000, negative zero 0.0000).  Python 3 standard library only.

How it is built
---------------
A fixed list of 300 row specs (kind + sub-type, with the quotas below) is shuffled with
random.Random(SEED); the same Random draws everything else.  Every row gets a speaker
(round robin over 12) and a setting (round robin over 7).  Exactly 100 rows are speech-
recogniser transcripts (lower case letters and single spaces, numbers in words, no
punctuation, apostrophes dropped); exactly 30 of them carry one recogniser mishearing
(a homophone / near-homophone of a direction word, a verb, a unit, or of a number word
right before a unit).  Exactly 12 typed rows carry one typo in a motion word.
Each row is first a STRUCTURE (a list of parts, each a COMMANDS.md directive with its
parameters; a correction also keeps the abandoned directive) and is then worded from the
structure with many templates; framing and filler come from the speaker and the setting.

Settings: greenhouse, recording studio, post office sorting room, planetarium, bakery,
marina, pottery studio.

Quotas: sequence2 40, sequence3 20, implicit_goal 35 (10 one-axis, 15 ahead+side,
10 behind+side), long_move 30, turn 28 (25 with an angle, 3 plain), diagonal 15 (5 with
the angle said), small_move 15, slight_turn 15, side_amount 15, correction 15, stop 6,
forward 18, backward 14, left 14, right 14 (2 of each of those four without distance),
turn_around 6.

Checks (the script raises and writes nothing if any fails)
---------------------------------------------------------
* every pose computed twice: (a) from the structure by composing 3x3 SE(2) matrices part
  by part, (b) by re-parsing each part's WORDING with a separate small parser (own unit
  table, number-word grammar, side lexicon, mishearing/typo table) and replaying it with
  complex numbers; agreement within 1e-9; the parser's reading of each part must also have
  the structure's category and side;
* corrections: the abandoned wording parses too and leads somewhere else;
* no exact or case/punctuation-insensitive duplicate commands;
* whitespace clean (no double/leading/trailing spaces, no tabs, no space before , . ! ? ;);
* kind follows from the structure; parts column follows from it;
* no number without unit and no unit without number anywhere in a command;
* side words present where needed, absent where not, never contradicting;
* framing, filler, connectors and correction markers carry no motion/number/unit/
  direction word (nor any word of the parser's lexicons);
* transcript rows only lower case letters and single spaces;
* each part's wording occurs verbatim and in order in the command;
* quotas and sub-quotas; transcript/mishearing/typo counts; ranges (translations
  0.1-12 m, plain moves < 6 m, long moves 6-12 m, sequence end point within 12 m);
* the whole build is run twice in-process and must be byte-identical (one random.Random,
  no set iteration).

Judgement calls (where COMMANDS.md is silent; every one used by this set)
------------------------------------------------------------------------
 1. forward D -> (D,0,0); backward D -> (-D,0,0), heading kept ("reverse", "back up",
    "retreat", "in reverse" all mean backward).
 2. left D -> (0,D,+90); right D -> (0,-D,-90), whatever the verb ("shift", "slide",
    "hop over" with a distance are still left/right D).
 3. turn left/right with no angle -> +-90; "face left", "make a left turn", "hang a left",
    "rotate clockwise" (no angle) are plain 90-degree turns.
 4. turn A with a side; clockwise / CW = right = negative, anticlockwise /
    counterclockwise / counter-clockwise / CCW = left = positive.  Angles are always said
    with "degrees"/"degree"/"deg"/"°"; angles from 10 to 180; a 180-degree turn to the
    right ends at 180.0000 like a left one.
 5. turn around / U-turn / about face / about turn / face the other (opposite) way ->
    (0,0,180).
 6. slight turn (turn verb + a small amount, or a verbless "a bit to the left") -> +-15.
    Small amount to a side with a movement verb and no distance ("shift a smidge to the
    right", "move a bit to the left") -> +-15 as COMMANDS.md says (kind side_amount).
 7. small move ("a little", "a bit", "a tad", "a touch", "a smidge", "a hair", "slightly"
    with forward/back or no direction, no distance) -> 0.5 m forward or backward.
 8. no distance -> 1 m in that direction; no direction -> forward ("advance", "proceed",
    "drive on", "keep going straight", "carry on", "scoot up", "straight on" included).
 9. "a couple of X" = 2 X, "a few X" = 3 X, "a dozen X" = 12 X, "half a X" = 0.5 X,
    "a quarter of a X" = 0.25 X, "three quarters of a X" = 0.75 X, "a X and a half" =
    1.5 X; "six foot" (colloquial singular) = 6 feet; a non-native "two meter" = 2 m.
10. hedges ("about", "roughly" style words) do not change the number: it is exact.
11. diagonal without angle: 45 degrees from straight ahead towards the side, forward only;
    an angle said with a diagonal is measured from straight ahead towards that side
    (always between 20 and 70 degrees here); heading ends along the motion:
    (D cos a, D sin a, a).
12. implicit goal (a person "I'm ..." or an object "the kiln is ..."): go to that point and
    face the direction of travel atan2(y, x).  One axis: ahead D -> (D,0,0), behind D ->
    (-D,0,180), left D -> (0,D,90), right D -> (0,-D,-90).  Inside an implicit goal
    "back" means behind and "forward" means ahead.
13. sequences: each part relative to the pose the previous part ended in; a part with no
    direction after a turn goes forward along the new heading; reversing keeps the
    heading; left/right parts turn to face that side and go; sequence end point within
    12 m of the start; no two turn-type parts in a row; every sequence translates.
14. corrections: an abandoned directive stated in full, a correction marker, then the
    final directive restated in full; only the final one counts (parts = 1); the final
    one may be "stop" (then the pose is (0,0,0)).
15. stop / stay / freeze / halt / hold (still, position) / don't move / don't go anywhere
    -> (0,0,0).
16. mishearings and typos mean the intended word; number homophones ("to", "for", "ate",
    "won", "free") are only used right before a unit, where they can only be a number.
17. a transcript writes units in full ("meters", "centimeters", "feet", "degrees"), numbers
    in words, "U-turn" as "u turn", and drops all punctuation.
18. "up" as in "scoot up"/"move up a touch" means forward; "straight" alone is no
    direction (so forward by rule 8).
19. slight_turn rows use a turning verb (turn, rotate, veer, swivel, pivot, tilt, twist,
    "ease your heading", "nudge your nose") or no verb at all; side_amount rows use a
    movement verb (shift, move, scoot, slide, step, drift, edge, shuffle, budge, sidle,
    scooch, go); both end at +-15 degrees in place.
20. a mishearing or typo may fall in the abandoned part of a correction; it changes
    nothing.  Speaker and setting framing of a transcript row is transcribed too.
21. a part of a sequence with no distance moves 1 m (rule 8); "drive on ahead",
    "like that", "from there", "that way" after a turn mean forward along the new heading.
"""

import hashlib
import math
import os
import re
import sys
from fractions import Fraction as Fr
import random

SEED = 31415027
HERE = os.path.dirname(os.path.abspath(__file__))
OUT_PATH = os.path.join(HERE, 'probe_l_commands.tsv')
HEADER = 'command\tx_m\ty_m\ttheta_deg\tparts\tkind'
N_ROWS = 300
N_TRANSCRIPT = 100
N_MISHEAR = 30
N_TYPO = 12


class ProbeError(Exception):
    pass


def need(cond, msg):
    if not cond:
        raise ProbeError(msg)


def wchoice(r, pairs):
    tot = sum(w for _, w in pairs)
    x = r.random() * tot
    for v, w in pairs:
        x -= w
        if x < 0:
            return v
    return pairs[-1][0]


# =====================================================================================
# 1. SPECS AND QUOTAS
# =====================================================================================

QUOTAS = [('sequence2', 40), ('sequence3', 20), ('implicit_goal', 35), ('long_move', 30),
          ('turn', 28), ('diagonal', 15), ('small_move', 15), ('slight_turn', 15),
          ('side_amount', 15), ('correction', 15), ('stop', 6), ('forward', 18),
          ('backward', 14), ('left', 14), ('right', 14), ('turn_around', 6)]


def make_specs():
    specs = []

    def add(kind, sub, n, sides=False):
        for i in range(n):
            d = {'kind': kind, 'sub': sub}
            if sides:
                d['side'] = 'L' if i % 2 == 0 else 'R'
            specs.append(d)

    add('sequence2', '-', 40)
    add('sequence3', '-', 20)
    for sub, n in (('ahead', 3), ('behind', 3), ('left', 2), ('right', 2)):
        add('implicit_goal', sub, n)
    add('implicit_goal', 'ahead_side', 15, True)
    add('implicit_goal', 'behind_side', 10, True)
    for sub, n in (('forward', 9), ('backward', 7), ('left', 7), ('right', 7)):
        add('long_move', sub, n)
    add('turn', 'angle', 25, True)
    add('turn', 'plain', 3, True)
    add('diagonal', 'default', 10, True)
    add('diagonal', 'angle', 5, True)
    add('small_move', 'forward', 10)
    add('small_move', 'backward', 5)
    add('slight_turn', '-', 15, True)
    add('side_amount', '-', 15, True)
    add('correction', '-', 15)
    add('stop', '-', 6)
    add('forward', 'dist', 12)
    add('forward', 'nodist', 2)
    add('forward', 'nodir', 2)
    add('forward', 'vague', 2)
    for k in ('backward', 'left', 'right'):
        add(k, 'dist', 10)
        add(k, 'nodist', 2)
        add(k, 'vague', 2)
    add('turn_around', '-', 6)
    return specs


# =====================================================================================
# 2. GENERATOR: units, numbers, values
# =====================================================================================

G_UNITS = {
    'm': {'factor': Fr(1), 'sg': ['metre', 'meter'], 'pl': ['metres', 'meters'], 'ab': ['m']},
    'cm': {'factor': Fr(1, 100), 'sg': ['centimetre', 'centimeter'],
           'pl': ['centimetres', 'centimeters'], 'ab': ['cm']},
    'ft': {'factor': Fr(3048, 10000), 'sg': ['foot'], 'pl': ['feet'], 'ab': ['ft']},
    'in': {'factor': Fr(254, 10000), 'sg': ['inch'], 'pl': ['inches'], 'ab': []},
    'yd': {'factor': Fr(9144, 10000), 'sg': ['yard'], 'pl': ['yards'], 'ab': []},
}
G_UNIT_WORDS = []
for _u in G_UNITS.values():
    G_UNIT_WORDS += _u['sg'] + _u['pl'] + _u['ab']
G_UNIT_WORDS += ['degree', 'degrees', 'deg']

PLAIN = {
    'm': [Fr(1, 4), Fr(3, 10), Fr(1, 2), Fr(3, 4), Fr(4, 5), Fr(1), Fr(6, 5), Fr(3, 2), Fr(7, 4),
          Fr(2), Fr(9, 4), Fr(5, 2), Fr(3), Fr(7, 2), Fr(4), Fr(9, 2), Fr(5), Fr(11, 2)],
    'cm': [Fr(x) for x in (20, 25, 30, 40, 50, 60, 75, 80, 90, 120, 150)],
    'ft': [Fr(1), Fr(3, 2), Fr(2), Fr(5, 2), Fr(3), Fr(4), Fr(5), Fr(6), Fr(8), Fr(10), Fr(12),
           Fr(15)],
    'in': [Fr(x) for x in (6, 8, 10, 12, 18, 24, 30, 36)],
    'yd': [Fr(1, 2), Fr(1), Fr(3, 2), Fr(2), Fr(3), Fr(4), Fr(5)],
}
UNIT_W = [('m', 10), ('cm', 2), ('ft', 4), ('in', 1), ('yd', 2)]
LONG = {'m': [Fr(x) for x in (6, 7, 8, 9, 10, 11, 12)] + [Fr(13, 2), Fr(15, 2), Fr(17, 2),
                                                           Fr(21, 2)],
        'ft': [Fr(x) for x in (20, 25, 30, 35, 39)],
        'yd': [Fr(x) for x in (7, 8, 10, 11, 12, 13)]}
TURN_ANGLES = [10, 20, 25, 30, 40, 45, 60, 70, 75, 80, 90, 100, 110, 120, 135, 145, 150, 160,
               170, 180]
DIAG_ANGLES = [20, 25, 30, 35, 40, 50, 55, 60, 65, 70]

G_ONES = ('zero one two three four five six seven eight nine ten eleven twelve thirteen '
          'fourteen fifteen sixteen seventeen eighteen nineteen').split()
G_TENS = {2: 'twenty', 3: 'thirty', 4: 'forty', 5: 'fifty', 6: 'sixty', 7: 'seventy',
          8: 'eighty', 9: 'ninety'}
G_NUMBER_WORDS = set(G_ONES) | set(G_TENS.values()) | {'hundred', 'nought'}


def g_words(n, r, hy=True, no_a=False):
    if n < 20:
        return G_ONES[n]
    if n < 100:
        t, u = divmod(n, 10)
        return G_TENS[t] if u == 0 else G_TENS[t] + ('-' if hy else ' ') + G_ONES[u]
    h, rest = divmod(n, 100)
    if h == 1:
        head = 'one hundred' if no_a else r.choice(['a hundred', 'one hundred'])
    else:
        head = G_ONES[h] + ' hundred'
    if rest == 0:
        return head
    return head + r.choice([' and ', ' ']) + g_words(rest, r, hy)


def g_dec(amt):
    for k in range(6):
        v = amt * 10 ** k
        if v.denominator == 1:
            s = str(v.numerator)
            if k == 0:
                return s
            s = s.rjust(k + 1, '0')
            return s[:-k] + '.' + s[-k:]
    raise ProbeError('no short decimal for %r' % amt)


def g_metres(q):
    return float(Fr(q[0]) * G_UNITS[q[1]]['factor'])


def g_qty(ctx, q):
    """Words for a distance q = (amount, unit, vague)."""
    amt, unit, vague = q
    r, tr = ctx.rng, ctx.tr
    U = G_UNITS[unit]
    sg = r.choice(U['sg'])
    pl = r.choice(U['pl'])
    art = 'an' if sg[0] in 'aeiou' else 'a'
    if vague == 'couple':
        return r.choice(['a couple of %s' % pl, 'a couple %s' % pl])
    if vague == 'few':
        return 'a few %s' % pl
    if vague == 'dozen':
        return 'a dozen %s' % pl
    ab = (not tr) and bool(U['ab'])
    abw = U['ab'][0] if U['ab'] else None
    nn = 'nn' in ctx.sp['tags']

    def W(k):
        return g_words(k, r, hy=not tr)

    n = amt.numerator // amt.denominator
    f = amt - n
    opts = []
    if f == 0:
        if n == 1:
            opts += ['%s %s' % (art, sg), 'one %s' % sg]
            if not tr:
                opts += ['1 %s' % sg]
                if ab:
                    opts += ['1 %s' % abw]
        else:
            opts += ['%s %s' % (W(n), pl)]
            if not tr:
                opts += ['%d %s' % (n, pl), '%d %s' % (n, pl)]
                if ab:
                    opts += ['%d%s' % (n, abw), '%d %s' % (n, abw)]
            if nn:
                opts += ['%s %s' % (W(n), sg)] if tr else ['%d %s' % (n, sg), '%s %s' % (W(n), sg)]
            if unit == 'ft' and n < 20 and r.random() < 0.3:
                opts += ['%s foot' % W(n)]
    elif f == Fr(1, 2):
        if n == 0:
            opts += ['half %s %s' % (art, sg), 'zero point five %s' % pl]
            if not tr:
                opts += ['0.5 %s' % pl] + (['0.5 %s' % abw] if ab else [])
        elif n == 1:
            opts += ['%s %s and a half' % (art, sg), 'one and a half %s' % pl,
                     'one point five %s' % pl]
            if not tr:
                opts += ['1.5 %s' % pl, '1 and a half %s' % pl] + (['1.5%s' % abw] if ab else [])
        else:
            opts += ['%s and a half %s' % (W(n), pl), '%s point five %s' % (W(n), pl)]
            if not tr:
                opts += ['%d and a half %s' % (n, pl), '%s %s' % (g_dec(amt), pl)]
                if ab:
                    opts += ['%s%s' % (g_dec(amt), abw)]
    elif f in (Fr(1, 4), Fr(3, 4)):
        fw = 'a quarter' if f == Fr(1, 4) else 'three quarters'
        dw = 'two five' if f == Fr(1, 4) else 'seven five'
        if n == 0:
            opts += ['%s of %s %s' % (fw, art, sg), 'zero point %s %s' % (dw, pl)]
            if not tr:
                opts += ['%s %s' % (g_dec(amt), pl)]
        else:
            opts += ['%s and %s %s' % (W(n), fw, pl), '%s point %s %s' % (W(n), dw, pl)]
            if not tr:
                opts += ['%s %s' % (g_dec(amt), pl), '%d and %s %s' % (n, fw, pl)]
    else:
        ds = g_dec(amt)
        ip, fp = ds.split('.')
        dws = ' '.join(G_ONES[int(c)] for c in fp)
        if int(ip) == 0:
            opts += ['%s point %s %s' % (r.choice(['zero', 'nought']), dws, pl),
                     'point %s %s' % (dws, pl)]
        else:
            opts += ['%s point %s %s' % (W(int(ip)), dws, pl)]
        if not tr:
            opts += ['%s %s' % (ds, pl)] + (['%s%s' % (ds, abw)] if ab else [])
    return r.choice(opts)


def g_ang(ctx, a):
    r = ctx.rng
    if ctx.tr:
        return '%s degrees' % g_words(a, r, hy=False)
    opts = ['%d degrees' % a, '%d°' % a, '%s degrees' % g_words(a, r)]
    if 'tech' in ctx.sp['tags']:
        opts.append('%d deg' % a)
    return r.choice(opts)


def g_ang_adj(ctx, a):
    """'a 45-degree' / 'an eighty degree' (article included)."""
    r = ctx.rng
    if ctx.tr:
        w = '%s degree' % g_words(a, r, hy=False, no_a=True)
    else:
        w = r.choice(['%d-degree' % a, '%d degree' % a, '%s-degree' % g_words(a, r, no_a=True)])
    art = 'an' if w.startswith(('8', '11', '18', 'eight', 'eleven')) else 'a'
    return art + ' ' + w


# =====================================================================================
# 3. GENERATOR: speakers, settings
# =====================================================================================

SPEAKERS = [
    {'name': 'terse operator (native, terse, technical)', 'tags': ['tech', 'terse'],
     'p_pre': 0.2, 'p_post': 0.1,
     'pre': ['Robot: ', 'Unit, ', 'Okay. '],
     'post': [('. ', 'Now.'), ('. ', 'Done.')],
     'ends': ['', '', '.']},
    {'name': 'chatty grandmother (elderly, native, chatty)', 'tags': [],
     'p_pre': 0.7, 'p_post': 0.6,
     'pre': ['Oh hello there, sweetheart, now, ', 'Well, I never know how these gadgets '
             'work, but let us try: ', 'Now, dear, my grandson installed you, so listen '
             'carefully. ', 'Ooh, isn\'t this clever! '],
     'post': [('. ', 'Thank you, love, you\'re a treasure.'), (', ', 'there\'s a good robot.'),
              ('. ', 'My late husband would have loved you.'), ('. ', 'Lovely.')],
     'ends': ['.']},
    {'name': 'child of about seven (native)', 'tags': ['kid'],
     'p_pre': 0.6, 'p_post': 0.5,
     'pre': ['Robot! Robot! ', 'Hey Mister Robot, ', 'Robot, pleeease ', 'Ooh ooh, robot, ',
             'Can I try? Okay: '],
     'post': [('! ', 'Yay!'), ('! ', 'That\'s so cool!'), (', ', 'pretty please!'),
              ('! ', 'Now you\'re it!')],
     'ends': ['!', '!', '']},
    {'name': 'learner (non-native, polite, grammar slips)', 'tags': ['nn'],
     'p_pre': 0.5, 'p_post': 0.45,
     'pre': ['Excuse me, robot, ', 'Hello, robot. Please, ', 'Robot, is possible? ',
             'Sorry, my English is not so good. '],
     'post': [(', ', 'thank you very much.'), ('. ', 'Is correct?'),
              (', ', 'please, thank you.')],
     'ends': ['.', '']},
    {'name': 'formal visitor (non-native, formal)', 'tags': ['nn'],
     'p_pre': 0.55, 'p_post': 0.45,
     'pre': ['Good day, robot. ', 'Attention, please. ', 'Robot, I have an instruction. ',
             'Dear robot, '],
     'post': [('. ', 'I thank you.'), ('. ', 'This is all.'), ('. ', 'Please confirm.')],
     'ends': ['.']},
    {'name': 'person on the phone (native, distracted)', 'tags': ['casual'],
     'p_pre': 0.65, 'p_post': 0.5,
     'pre': ['Sorry, I\'m on the phone. Robot, ', 'Sorry, Sam, I\'m talking to the robot. ',
             'Yeah, yeah, I know, I\'m sorting it. Robot: ',
             'Can you hear me? Not you, the robot. Robot, '],
     'post': [('. ', 'Sorry, Sam, carry on.'), ('. ', 'Not you, Sam, the robot.'),
              ('... ', 'yeah, I\'m listening.'), ('. ', 'Anyway, where was I?')],
     'ends': ['.', '']},
    {'name': 'mind-changer (native, hesitant, changes mind)', 'tags': [],
     'p_pre': 0.6, 'p_post': 0.4,
     'pre': ['Hmm, let me think. Okay, ', 'Ooh, decisions. Fine: ', 'Er, yes, I\'ve decided: ',
             'Let me see... okay, '],
     'post': [('. ', 'Yes, that\'s what I want.'), ('. ', 'I think.'),
              ('... ', 'yes, definitely.')],
     'ends': ['.', '...']},
    {'name': 'remark-maker (native, remarks before and after)', 'tags': [],
     'p_pre': 0.75, 'p_post': 0.7,
     'pre': ['The visitors arrive soon, so: ', 'You know, I was just thinking about lunch. '
             'Anyway, ', 'Funny, the last robot never listened. ',
             'Between you and me, this place needs a tidy. '],
     'post': [('. ', 'That should keep the path clear.'), ('. ', 'Honestly, what a day.'),
              ('. ', 'We can all have a cup of tea soon.'), ('. ', 'Not that anyone asked me.')],
     'ends': ['.']},
    {'name': 'hesitant novice (non-technical)', 'tags': [],
     'p_pre': 0.7, 'p_post': 0.4,
     'pre': ['Um, ', 'Er, okay, so, ', 'Uh, hi? ', 'Um, is it listening? Okay. '],
     'post': [('. ', 'Is that how this works?'), (', ', 'I think?'),
              ('... ', 'sorry, I\'m new at this.')],
     'ends': ['.', '?', '...']},
    {'name': 'robotics engineer (native, technical)', 'tags': ['tech'],
     'p_pre': 0.5, 'p_post': 0.35,
     'pre': ['Test sequence, ', 'Command: ', 'Next waypoint: ', 'Okay, logging this: '],
     'post': [('. ', 'Confirm when done.'), ('. ', 'Log the pose afterwards.'),
              ('. ', 'End of command.')],
     'ends': ['.', '']},
    {'name': 'teenager (native, casual slang)', 'tags': ['casual'],
     'p_pre': 0.55, 'p_post': 0.4,
     'pre': ['Yo, bot, ', 'Okay so like, ', 'Bro, ', 'Ugh, fine. '],
     'post': [(', ', 'lol.'), ('. ', 'Easy.'), (', ', 'thx.'), ('. ', 'Whatever.')],
     'ends': ['', '.']},
    {'name': 'brusque foreman (native, orders)', 'tags': [],
     'p_pre': 0.5, 'p_post': 0.45,
     'pre': ['Oi, robot. ', 'Listen, robot. ', 'Robot, quick, '],
     'post': [('. ', 'Chop chop.'), ('. ', 'Don\'t dawdle.'), ('! ', 'Today, please!')],
     'ends': ['!', '.']},
]

SETTINGS = [
    {'name': 'greenhouse',
     'remarks': ['It\'s humid in this greenhouse.', 'Mind the seedlings.',
                 'Careful of the hose.'],
     'objects': ['seed tray', 'watering can', 'potting bench', 'tomato bed', 'orchid shelf']},
    {'name': 'recording studio',
     'remarks': ['Quietly, we\'re recording.', 'The mics are live.', 'Careful of the cables.'],
     'objects': ['mixing desk', 'mic stand', 'drum kit', 'vocal booth', 'guitar amp']},
    {'name': 'post office sorting room',
     'remarks': ['The parcels keep arriving.', 'Mind the mail bags.',
                 'The franking machine is loud.'],
     'objects': ['parcel cage', 'sorting bin', 'mail trolley', 'franking machine',
                 'stack of sacks']},
    {'name': 'planetarium',
     'remarks': ['The show starts soon.', 'It\'s dark under the dome.',
                 'Careful, the projector is on.'],
     'objects': ['star projector', 'ticket desk', 'dome console', 'exit door', 'telescope']},
    {'name': 'bakery',
     'remarks': ['The ovens are hot.', 'Watch the flour on the floor.',
                 'The croissants are nearly ready.'],
     'objects': ['proving rack', 'flour bin', 'bread oven', 'cooling shelf', 'dough mixer']},
    {'name': 'marina',
     'remarks': ['The pontoon is slippery.', 'Mind the ropes.', 'The gulls are noisy today.'],
     'objects': ['fuel pump', 'mooring post', 'life ring', 'chandlery door', 'bait fridge']},
    {'name': 'pottery studio',
     'remarks': ['Mind the wet clay.', 'The kiln is firing.', 'Don\'t knock the pots.'],
     'objects': ['kiln', 'glaze shelf', 'clay bin', 'pottery wheel', 'drying rack']},
]


class Ctx:
    def __init__(self, rng, tr, sp, st):
        self.rng = rng
        self.tr = tr
        self.sp = sp
        self.st = st
        self.in_seq = False


# =====================================================================================
# 4. GENERATOR: wording templates
# =====================================================================================
# tags: 'T' typed only, 'S' not inside a sequence, 'nn'/'kid'/'tech'/'casual' style

MOVE_V = ['go', 'move', 'drive', 'roll', 'head', 'travel', 'scoot', 'make your way', 'trundle',
          'glide']
NODIR_V = ['go', 'move', 'drive', 'roll', 'travel', 'trundle', 'proceed']
LAT_V = ['go', 'move', 'head', 'drive', 'roll', 'scoot', 'shift', 'slide', 'travel',
         'make your way']
LAT_NODIST_V = ['go', 'move', 'head', 'drive', 'roll', 'travel']
BACK_V = ['back up', 'reverse', 'go back', 'move back', 'roll back', 'drive back', 'back off',
          'scoot back', 'ease back', 'retreat']

FWD_Q = [
    '{v} forward {q}', '{v} {q} forward', '{v} forwards {q}', '{v} {q} straight ahead',
    '{v} straight ahead for {q}', '{v} ahead {q}', '{v} ahead by {q}', 'forward {q}',
    '{q} forward', ('S', '{q} straight ahead, please'), ('S', 'please {v} forward {q}'),
    '{v} {q} straight on', 'keep going straight for {q}', 'advance {q}', 'drive on for {q}',
    ('S', 'could you {v} forward {q}'), ('S', 'I need you to {v} forward about {q}'),
    '{v} {q} in the direction you\'re facing', '{v} {q} further forward', 'creep forward {q}',
    ('S', 'forward by {q}, please'), ('S', 'let\'s {v} forward {q}'), '{v} forward, {q}',
    '{v} forward for {q}', 'straight ahead, {q}', 'push on ahead {q}', '{v} on ahead for {q}',
    '{v} {q} towards the front', 'nose forward {q}', ('S', 'would you mind going forward {q}'),
    ('nn', 'please you go to forward {q}'), ('nn', 'go in front {q}'),
    ('nn', 'make {q} to forward'), ('nn', 'you go {q} to the front'),
    ('kid', 'zoom forward {q}'), ('kid', 'go go go, forward {q}'), ('kid', 'race ahead {q}'),
    ('tech', 'advance {q} along your current heading'), ('tech', 'translate forward {q}'),
    (('tech', 'T'), 'fwd {q}'), ('tech', 'forward {q}, constant heading'),
    ('casual', 'scoot up {q}'), ('casual', 'just send it forward {q}'),
]
FWD_NODIST = ['go forward', 'move forward', ('S', 'forward, please'), 'drive ahead', 'advance',
              'roll forward', 'go straight ahead', 'move ahead', 'head forward',
              'proceed forward', 'keep going forward', 'trundle forward', 'nose ahead']
FWD_NODIR = ['{nv} {q}', 'just {nv} {q}', '{nv} about {q}', ('S', '{q}, please'), 'cover {q}',
             '{nv} a distance of {q}', 'carry on for {q}', '{nv} for {q}']
SEQ_NODIR = ['{nv} {q}', '{nv} {q} that way', '{nv} {q} in that direction',
             '{nv} {q} from there', 'carry on for {q}', '{nv} on for {q}', '{nv} {q} like that']
BACK_Q = [
    '{bv} {q}', '{bv} by {q}', '{v} backwards {q}', '{v} backward {q}', '{v} {q} backwards',
    '{v} back {q}', '{v} {q} back', '{q} back', ('S', 'back {q}, please'), '{q} in reverse',
    'drive in reverse for {q}', 'reverse {q}, keep facing this way', 'back yourself up {q}',
    'reverse straight back {q}', ('S', 'could you back up {q}'), 'retreat {q}',
    'give me {q} of reverse', '{bv} about {q}', '{v} {q} in reverse',
    'reverse for {q} without changing your heading',
    ('nn', 'go to back {q}'), ('nn', 'you make {q} to back'), ('nn', 'please go in reverse {q}'),
    ('kid', 'back back back, {q}'), ('kid', 'wiggle backwards {q}'),
    ('tech', 'reverse {q} along the current heading'),
    ('tech', 'translate backward {q}, heading unchanged'),
    ('casual', 'back it up {q}'),
]
BACK_NODIST = ['back up', 'go back', 'reverse', 'move backwards', 'back off',
               ('S', 'reverse, please'), 'drive backwards', 'roll back', ('S', 'back up for me'),
               'step back', 'go in reverse', 'ease backwards']
LAT_Q = [
    '{lv} {s} {q}', '{lv} {q} to the {s}', '{lv} {q} to your {s}', '{lv} to the {s} {q}',
    '{lv} over to the {s}, {q}', '{q} to the {s}', '{s} {q}', '{lv} {q} {s}',
    '{lv} {s}wards {q}', 'head {q} over to your {s}', '{lv} {q} towards your {s}',
    '{lv} {s} by {q}', 'take yourself {q} to the {s}', '{lv} {q} off to the {s}',
    ('S', '{q} to your {s}, please'), ('S', 'could you {lv} {q} to the {s}'),
    '{lv} {s} for {q}', '{s}, {q}', '{lv} to your {s}-hand side, {q}',
    ('nn', 'go to {s} side {q}'), ('nn', 'you go {q} for the {s}'),
    ('nn', 'make {q} in the {s} direction'),
    ('kid', 'zoom {q} to the {s}'), ('kid', 'hop {q} to the {s}'),
    ('tech', 'relocate {q} to your {s}'), ('casual', 'hop over {q} to the {s}'),
    ('casual', 'slide on over {q} {s}'),
]
LAT_NODIST = ['{lnv} {s}', '{lnv} to the {s}', '{lnv} to your {s}', '{lnv} over to the {s}',
              ('S', '{s}, please'), '{lnv} {s}wards', 'head off to the {s}',
              '{lnv} off to your {s}']
DIAG_Q = [
    '{v} forward-{s} {q}', '{v} {q} forward-{s}', '{v} diagonally to the {s} {q}',
    '{v} {q} diagonally {s}', '{v} diagonally forward and to the {s} for {q}',
    '{v} {q} ahead and to the {s}, diagonally', 'head off diagonally {s}, {q}',
    'cut diagonally across to the front {s}, {q}', '{q} diagonally, forward and {s}',
    '{v} {q} on a diagonal to your front {s}', '{v} front-{s} {q}',
    '{v} {q} towards the front {s} corner', 'angle off forward-{s} for {q}',
    '{v} {q} forward and to the {s} at the same time',
    ('S', 'could you {v} diagonally {s} {q}'),
    ('nn', 'go in diagonal to {s} {q}'), ('tech', 'translate {q} along the forward-{s} diagonal'),
    ('kid', 'zoom diagonally {s} {q}'), ('casual', 'cut the corner {s}, {q} ahead'),
]
DIAG_A = [
    '{v} {q} at {a} to the {s} of straight ahead', '{v} diagonally {s} {q}, at an angle of {a}',
    '{v} forward-{s} at {a}, {q}', '{v} {q} on {an_a} diagonal to your {s}',
    'head {q} forward and {a} off to the {s}',
    '{v} {q} at {an_a} angle to the {s}, measured from straight ahead',
    '{v} {q}, bearing {a} {s} of dead ahead', '{v} forward-{s}, {a} off centre, for {q}',
    ('tech', 'translate {q} on a heading {a} {s} of current'),
]
TURN_A = [
    'turn {s} {a}', 'turn {a} {s}', 'turn {a} to the {s}', 'turn to the {s} by {a}',
    'turn {s} by {a}', 'rotate {a} {cw}', 'rotate {cw} {a}', 'rotate {cw} by {a}',
    'spin {a} to your {s}', 'pivot {a} {s}', 'pivot {s} by {a}', 'swivel {a} to the {s}',
    'turn yourself {a} to the {s}', 'give me {an_a} turn to the {s}', 'do {an_a} turn {s}',
    'make {an_a} rotation {cw}', 'turn {a} towards your {s}', '{a} to the {s}, turning on the spot',
    'turn {s}, about {a}', 'turn {a} {cw}', 'rotate on the spot {a} to the {s}', 'swing {a} {s}',
    'rotate in place, {a} {cw}', '{s} {a}',
    ('tech', 'yaw {s} {a}'), (('tech', 'T'), 'rotate {a} {cwab}'), ('tech', 'heading change {a} {cw}'),
    ('nn', 'please turn in {s} {a}'), ('nn', 'make turn of {a} to {s}'),
    ('kid', 'spin spin {a} to the {s}'), ('casual', 'twist {a} to your {s}'),
]
TURN_P = ['turn {s}', 'turn to your {s}', 'turn to the {s}', 'rotate {s}', 'make {ar_s} turn',
          'face {s}', 'turn {s} on the spot', 'pivot to the {s}', 'spin to face {s}', 'rotate {cw}',
          'turn {cw}', 'swivel {s}', ('casual', 'hang a {s}'), ('nn', 'do turn to {s}'),
          ('tech', 'rotate {cw} in place')]
SLIGHT = [
    'turn slightly {s}', 'turn slightly to the {s}', 'turn a bit to the {s}', 'turn a little {s}',
    'turn {s} a little', 'rotate a touch to the {s}', 'rotate slightly {cw}',
    'angle yourself slightly to the {s}', 'turn just a hair to your {s}', 'a bit to the {s}',
    'a little more to the {s}', 'veer slightly {s}', 'swivel a tad {s}',
    'pivot a smidge to the {s}', 'ease your heading a bit {s}', 'tilt a little to the {s}',
    'just a touch {s}', 'turn a tiny bit {s}wards', 'nudge your nose a little to the {s}',
    'twist a wee bit {s}', ('kid', 'wiggle a teeny bit to the {s}'),
    ('tech', 'adjust heading slightly {cw}'), ('nn', 'turn a little bit in {s}'),
]
SIDEAMT = [
    'shift a smidge to the {s}', 'move a bit to the {s}', 'scoot over a little to the {s}',
    'slide a tad {s}', 'go a little to your {s}', 'step a touch to the {s}',
    'drift a bit {s}wards', 'edge a little to the {s}', 'shuffle a bit to the {s}',
    'budge over a little {s}', 'move over slightly to the {s}', 'shift {s} a tiny bit',
    'scooch a little {s}', 'sidle a smidge to your {s}', 'move just a hair to the {s}',
    'shift over a touch {s}', ('kid', 'wiggle over a bit to the {s}'),
    ('nn', 'go little bit to {s}'), ('casual', 'scooch over a tad {s}'),
    ('tech', 'offset a little to the {s}'),
]
SMALL_F = ['move forward a little', 'a bit further ahead', 'creep forward a touch',
           'go forward a tiny bit', 'just a smidge further', 'edge forward slightly',
           'roll ahead a little bit', 'nudge forward a tad', 'a little more forward',
           'forward a hair', 'scoot up a bit', 'go a little further', 'move up a touch',
           ('S', 'a tiny bit more ahead, please'), 'ease forward a little',
           ('nn', 'go little bit forward'), ('kid', 'a teeny bit more forward'),
           ('tech', 'advance slightly')]
SMALL_B = ['back up a bit', 'go back a little', 'reverse a touch', 'ease back slightly',
           'scoot backwards a smidge', 'back off a tad', 'move back a little bit',
           'roll back just a hair', 'a little bit back', 'reverse slightly',
           ('nn', 'go little bit back'), ('kid', 'back a teeny bit')]
AROUND = ['turn around', 'do a U-turn', 'make a u-turn', 'turn round', 'spin around',
          'about face', 'about-face', 'face the other way', 'turn to face the opposite way',
          'flip around', 'turn all the way around', 'pull a U-turn', 'turn yourself around',
          'face the opposite direction', 'about turn', 'spin round to face the other way',
          ('kid', 'spin all the way round'), ('tech', 'execute a U-turn in place'),
          ('casual', 'whip around')]
STOP = ['stop', 'stay', 'don\'t move', 'hold your position', 'freeze', 'stay put', 'halt',
        'stay where you are', 'hold still', 'stop moving', 'don\'t go anywhere', 'stop, stop',
        'stand still', 'hold it there', 'keep still', 'stop there', 'halt, please',
        'stay exactly where you are', ('kid', 'freeze like a statue'), ('tech', 'hold position')]
GOAL_SIDE = ['I\'m standing on your {s}, {q} away', 'I am {q} to your {s}',
             'I\'m over here, {q} to the {s} of you', 'come to me, I\'m {q} off to your {s}',
             'the {objn} is {q} to your {s}', 'there\'s {aobj} {q} to the {s}, go to it',
             'your {objn} sits {q} away on your {s}', 'I\'m waiting {q} to your {s}',
             'the {objn} is on your {s}, about {q} away']
GOAL_AHEAD = ['the {objn} is {q} ahead of you', 'I\'m {q} in front of you',
              'there\'s {aobj} {q} straight ahead', 'I am standing {q} ahead',
              'come to me, I\'m {q} in front of you', 'the {objn} sits {q} in front of you']
GOAL_BEHIND = ['I\'m behind you, {q}', 'I\'m {q} behind you', 'the {objn} is {q} behind you',
               'I\'m standing behind you, about {q} back',
               'there\'s {aobj} {q} behind you, go to it', 'the {objn} is behind you, {q} back']
GOAL_AS = ['I\'m {fq} ahead and {lq} to your {s}',
           'the {objn} is {fq} in front of you and {lq} to the {s}',
           'there\'s {aobj} {lq} to your {s} and {fq} ahead',
           'I am standing {fq} forward and {lq} off to your {s}',
           'come here: I\'m {fq} in front of you, {lq} over to the {s}',
           'go to the {objn}, it\'s {fq} ahead and {lq} {s}',
           'the {objn} is ahead of you on the {s}: {fq} ahead, {lq} to the {s}',
           'I\'m {lq} to your {s} and about {fq} further ahead',
           'I\'m sitting {fq} ahead of you, {lq} to your {s}',
           'the {objn} is up ahead, {fq} forward and {lq} to the {s}']
GOAL_BS = ['I\'m {fq} behind you and {lq} to your {s}',
           'the {objn} is {lq} to the {s} and {fq} behind you',
           'I\'m behind you on the {s}: {fq} back, {lq} to the {s}',
           'there\'s {aobj} {fq} back and {lq} over to your {s}',
           'come to me, I\'m standing {fq} behind you and {lq} to the {s}',
           'the {objn} is {fq} behind and {lq} to the {s} of you',
           'I\'m waiting {lq} to your {s}, {fq} behind you']

CONN2_T = [' and ', ', then ', ' and then ', ', and then ', ' then ', '. Then ', ', after that ',
           '; then ', ', and after that ', '. After that, ', ', and when you\'re done, ',
           '. Once you\'ve done that, ', ', next ', ' and afterwards ']
CONN_FIRST_T = [', then ', ' and then ', '. Then ', ', after that ', ', and then ']
LAST3_T = [', and finally ', ', then finally ', ' and then ', ', and lastly ', '. Finally, ']
CONN_TR = ['and', 'then', 'and then', 'after that', 'and after that', 'next',
           'and when youre done', 'once youve done that']
LAST3_TR = ['and finally', 'and lastly', 'then finally', 'and then']
MARK_T = [', no wait, ', ' - no, sorry, ', '... actually no, ', '. Sorry, I mean ', ', no no, ',
          '. Scratch that. ', ', or rather ', '. Oops, I meant ', '. Correction: ',
          '... hmm, no, make that ', '. Wait, no. ', '. Hmm, let me start again: ', ', I mean, ',
          ' \u2014 no, forget that, ', '. No! ']
MARK_TR = ['no wait', 'no sorry', 'actually no', 'sorry i mean', 'no no', 'scratch that',
           'or rather', 'oops i meant', 'correction', 'hmm no make that', 'wait no',
           'hmm let me start again', 'i mean', 'no forget that']


def asr_norm(s):
    s = s.lower().replace('\u2019', '').replace("'", '')
    s = re.sub(r'[^a-z]+', ' ', s)
    return ' '.join(s.split())


def tpick(ctx, entries):
    ok = []
    for e in entries:
        if isinstance(e, str):
            tags, s = (), e
        else:
            tags, s = e
            if isinstance(tags, str):
                tags = (tags,)
        if 'T' in tags and ctx.tr:
            continue
        if 'S' in tags and ctx.in_seq:
            continue
        style = [t for t in tags if t in ('nn', 'kid', 'tech', 'casual')]
        if style:
            if not any(t in ctx.sp['tags'] for t in style):
                continue
            ok.append(s)          # styled templates count double for their speakers
        ok.append(s)
    return ctx.rng.choice(ok)


def fill(tpl, getters):
    vals = {}
    for k in re.findall(r'\{(\w+)\}', tpl):
        if k not in vals:
            vals[k] = getters[k]()
    return tpl.format(**vals)


def w_part(ctx, p, after_turn=False):
    """Word one directive of the structure."""
    r = ctx.rng
    t = p['type']
    side = p.get('side')
    if t == 'implicit':
        side = p.get('ys')
    s = {'L': 'left', 'R': 'right', None: None}[side]

    def obj_noun():
        return r.choice(ctx.st['objects'])

    def obj_art():
        o = r.choice(ctx.st['objects'])
        return ('an ' if o[0] in 'aeiou' else 'a ') + o

    G = {
        'v': lambda: r.choice(MOVE_V), 'nv': lambda: r.choice(NODIR_V),
        'lv': lambda: r.choice(LAT_V), 'lnv': lambda: r.choice(LAT_NODIST_V),
        'bv': lambda: r.choice(BACK_V), 's': lambda: s,
        'cw': lambda: ('clockwise' if side == 'R' else
                       r.choice(['anticlockwise', 'counterclockwise', 'counter-clockwise'])),
        'cwab': lambda: 'CW' if side == 'R' else 'CCW',
        'ar_s': lambda: 'a ' + s,
        'q': lambda: g_qty(ctx, p.get('q') or p.get('xq') or p.get('yq')),
        'a': lambda: g_ang(ctx, p['ang']), 'an_a': lambda: g_ang_adj(ctx, p['ang']),
        'objn': obj_noun, 'aobj': obj_art,
        'fq': lambda: g_qty(ctx, p['xq']), 'lq': lambda: g_qty(ctx, p['yq']),
    }
    if t == 'forward':
        if p['q'] is None:
            lst = FWD_NODIST
        elif p.get('nodir'):
            lst = SEQ_NODIR if after_turn else FWD_NODIR
        else:
            lst = FWD_Q
    elif t == 'backward':
        lst = BACK_NODIST if p['q'] is None else BACK_Q
    elif t in ('left', 'right'):
        s = 'left' if t == 'left' else 'right'
        lst = LAT_NODIST if p['q'] is None else LAT_Q
    elif t == 'diagonal':
        lst = DIAG_A if p['ang'] is not None else DIAG_Q
    elif t == 'turn':
        lst = TURN_A if p['ang'] is not None else TURN_P
    elif t == 'slight_turn':
        lst = SLIGHT
    elif t == 'side_amount':
        lst = SIDEAMT
    elif t == 'small_move':
        lst = SMALL_F if p['dir'] == 'F' else SMALL_B
    elif t == 'turn_around':
        lst = AROUND
    elif t == 'stop':
        lst = STOP
    elif t == 'implicit':
        if p['xq'] is not None and p['yq'] is not None:
            lst = GOAL_AS if p['xs'] > 0 else GOAL_BS
        elif p['yq'] is not None:
            lst = GOAL_SIDE
        else:
            lst = GOAL_AHEAD if p['xs'] > 0 else GOAL_BEHIND
    else:
        raise ProbeError('unknown part type ' + t)
    raw = fill(tpick(ctx, lst), G)
    return asr_norm(raw) if ctx.tr else raw


# =====================================================================================
# 5. GENERATOR: structures
# =====================================================================================

def q_plain(r, min_m=0.1, max_m=5.99, units=None):
    uw = UNIT_W if units is None else [(u, w) for u, w in UNIT_W if u in units]
    while True:
        unit = wchoice(r, uw)
        q = (r.choice(PLAIN[unit]), unit, None)
        if min_m <= g_metres(q) <= max_m:
            return q


def q_vague(r):
    unit = wchoice(r, [('m', 5), ('ft', 3), ('yd', 2)])
    v = r.choice(['couple', 'few'])
    return (Fr(2 if v == 'couple' else 3), unit, v)


def q_long(r):
    if r.random() < 0.08:
        return (Fr(12), r.choice(['m', 'yd']), 'dozen')
    unit = wchoice(r, [('m', 6), ('ft', 2), ('yd', 2)])
    return (r.choice(LONG[unit]), unit, None)


def mk(r, t, side=None):
    if side is None:
        side = r.choice(['L', 'R'])
    if t in ('forward', 'backward', 'left', 'right'):
        q = q_vague(r) if r.random() < 0.08 else q_plain(r)
        return {'type': t, 'q': q, 'nodir': False}
    if t == 'turn_a':
        return {'type': 'turn', 'side': side, 'ang': r.choice(TURN_ANGLES)}
    if t == 'turn_p':
        return {'type': 'turn', 'side': side, 'ang': None}
    if t == 'diagonal':
        ang = r.choice(DIAG_ANGLES) if r.random() < 0.3 else None
        return {'type': 'diagonal', 'side': side, 'q': q_plain(r, min_m=0.5), 'ang': ang}
    if t in ('slight_turn', 'side_amount'):
        return {'type': t, 'side': side}
    if t == 'small_move':
        return {'type': 'small_move', 'dir': r.choice(['F', 'F', 'B'])}
    if t in ('turn_around', 'stop'):
        return {'type': t}
    raise ProbeError('mk ' + t)


SEQ_TYPES = [('forward', 30), ('backward', 8), ('left', 12), ('right', 12), ('turn_a', 14),
             ('turn_p', 14), ('turn_around', 5), ('diagonal', 5), ('small_move', 3),
             ('slight_turn', 3)]
TURNISH_GEN = ('turn_a', 'turn_p', 'turn_around', 'slight_turn')
TURNISH_TYPES = ('turn', 'turn_around', 'slight_turn')


def gen_structure(r, spec):
    kind, sub = spec['kind'], spec['sub']
    side = spec.get('side')
    if kind in ('forward', 'backward', 'left', 'right'):
        p = {'type': kind, 'q': None, 'nodir': False}
        if sub == 'dist':
            p['q'] = q_plain(r)
        elif sub == 'vague':
            p['q'] = q_vague(r)
        elif sub == 'nodir':
            p['q'] = q_plain(r, min_m=0.5)
            p['nodir'] = True
        return {'parts': [p], 'abandoned': None}
    if kind == 'long_move':
        return {'parts': [{'type': sub, 'q': q_long(r), 'nodir': False}], 'abandoned': None}
    if kind == 'turn':
        ang = r.choice(TURN_ANGLES) if sub == 'angle' else None
        return {'parts': [{'type': 'turn', 'side': side, 'ang': ang}], 'abandoned': None}
    if kind == 'diagonal':
        ang = r.choice(DIAG_ANGLES) if sub == 'angle' else None
        return {'parts': [{'type': 'diagonal', 'side': side, 'q': q_plain(r, min_m=0.5),
                           'ang': ang}], 'abandoned': None}
    if kind in ('slight_turn', 'side_amount'):
        return {'parts': [{'type': kind, 'side': side}], 'abandoned': None}
    if kind == 'small_move':
        return {'parts': [{'type': 'small_move', 'dir': 'F' if sub == 'forward' else 'B'}],
                'abandoned': None}
    if kind in ('turn_around', 'stop'):
        return {'parts': [{'type': kind}], 'abandoned': None}
    if kind == 'implicit_goal':
        p = {'type': 'implicit', 'xq': None, 'xs': None, 'yq': None, 'ys': None}
        if sub in ('ahead', 'behind'):
            p['xq'] = q_plain(r, min_m=0.5)
            p['xs'] = 1 if sub == 'ahead' else -1
        elif sub in ('left', 'right'):
            p['yq'] = q_plain(r, min_m=0.5)
            p['ys'] = 'L' if sub == 'left' else 'R'
        else:
            while True:
                if r.random() < 0.7:
                    u = wchoice(r, UNIT_W)
                    xq, yq = q_plain(r, 0.5, units=[u]), q_plain(r, 0.3, units=[u])
                else:
                    xq, yq = q_plain(r, 0.5), q_plain(r, 0.3)
                if 0.6 <= math.hypot(g_metres(xq), g_metres(yq)) <= 8.0:
                    break
            p['xq'], p['yq'], p['ys'] = xq, yq, side
            p['xs'] = 1 if sub == 'ahead_side' else -1
        return {'parts': [p], 'abandoned': None}
    if kind in ('sequence2', 'sequence3'):
        n = 2 if kind == 'sequence2' else 3
        while True:
            types = []
            for _ in range(n):
                while True:
                    t = wchoice(r, SEQ_TYPES)
                    if types and types[-1] in TURNISH_GEN and t in TURNISH_GEN:
                        continue
                    if types and types[-1] == t and t in ('left', 'right', 'backward', 'diagonal'):
                        continue
                    break
                types.append(t)
            parts = []
            prev_turn = False
            for t in types:
                p = mk(r, t)
                if p['type'] == 'forward' and p['q'][2] is None:
                    if prev_turn and r.random() < 0.6:
                        p['nodir'] = True
                if p['type'] in ('forward', 'backward', 'left', 'right') and r.random() < 0.07:
                    p['q'] = None
                    p['nodir'] = False
                parts.append(p)
                prev_turn = p['type'] in TURNISH_TYPES
            x, y, _ = pose_a(parts)
            if 0.1 <= math.hypot(x, y) <= 12.0:
                return {'parts': parts, 'abandoned': None}
    if kind == 'correction':
        while True:
            ft = wchoice(r, [('forward', 4), ('backward', 2), ('left', 3), ('right', 3),
                             ('turn_a', 3), ('turn_p', 1), ('diagonal', 1), ('turn_around', 1),
                             ('stop', 1)])
            fin = mk(r, ft)
            if fin['type'] in ('forward', 'backward', 'left', 'right') and fin['q'] is None:
                continue
            ways = ['other_type']
            if fin.get('side'):
                ways += ['swap_side', 'swap_side']
            if fin.get('q') is not None and fin['q'][2] is None:
                ways += ['change_dist', 'change_unit']
            if fin['type'] in ('left', 'right'):
                ways += ['swap_lr', 'swap_lr']
            if fin['type'] in ('forward', 'backward'):
                ways += ['swap_fb', 'swap_fb']
            if fin['type'] == 'turn' and fin['ang'] is not None:
                ways += ['change_angle']
            way = r.choice(ways)
            ab = dict(fin)
            if way == 'swap_side':
                ab['side'] = 'L' if fin['side'] == 'R' else 'R'
            elif way == 'swap_lr':
                ab['type'] = 'left' if fin['type'] == 'right' else 'right'
            elif way == 'swap_fb':
                ab['type'] = 'forward' if fin['type'] == 'backward' else 'backward'
            elif way == 'change_dist':
                ab['q'] = q_plain(r, units=[fin['q'][1]])
            elif way == 'change_unit':
                u = r.choice([u for u in ('m', 'ft', 'yd', 'cm') if u != fin['q'][1]])
                ab['q'] = (fin['q'][0], u, None)
                if not 0.1 <= g_metres(ab['q']) <= 5.99:
                    continue
            elif way == 'change_angle':
                ab['ang'] = r.choice([a for a in TURN_ANGLES if a != fin['ang']])
            else:
                ot = wchoice(r, [('forward', 3), ('backward', 2), ('left', 2), ('right', 2),
                                 ('turn_a', 2), ('turn_p', 1), ('turn_around', 1)])
                ab = mk(r, ot)
                if ab['type'] in ('forward', 'backward', 'left', 'right') and ab['q'] is None:
                    continue
            if ab.get('q') is not None and ab['q'][2] is not None and way != 'other_type':
                continue
            xa, ya, ta = pose_a([ab])
            xf, yf, tf = pose_a([fin])
            dth = abs((ta - tf + 180.0) % 360.0 - 180.0)
            if math.hypot(xa - xf, ya - yf) > 0.05 or dth > 1.0:
                return {'parts': [fin], 'abandoned': ab}
    raise ProbeError('unknown kind ' + kind)


# =====================================================================================
# 6. (a) POSE FROM STRUCTURE: 3x3 SE(2) matrices
# =====================================================================================

def a_len(q, default):
    if q is None:
        return default
    return float(Fr(q[0]) * G_UNITS[q[1]]['factor'])


def a_local(p):
    t = p['type']
    sg = 1.0 if p.get('side') == 'L' else -1.0
    if t == 'forward':
        return a_len(p['q'], 1.0), 0.0, 0.0
    if t == 'backward':
        return -a_len(p['q'], 1.0), 0.0, 0.0
    if t == 'left':
        return 0.0, a_len(p['q'], 1.0), math.pi / 2
    if t == 'right':
        return 0.0, -a_len(p['q'], 1.0), -math.pi / 2
    if t == 'diagonal':
        a = sg * math.radians(p['ang'] if p['ang'] is not None else 45)
        d = a_len(p['q'], None)
        return d * math.cos(a), d * math.sin(a), a
    if t == 'turn':
        return 0.0, 0.0, sg * math.radians(p['ang'] if p['ang'] is not None else 90)
    if t in ('slight_turn', 'side_amount'):
        return 0.0, 0.0, sg * math.radians(15)
    if t == 'turn_around':
        return 0.0, 0.0, math.pi
    if t == 'small_move':
        return (0.5 if p['dir'] == 'F' else -0.5), 0.0, 0.0
    if t == 'stop':
        return 0.0, 0.0, 0.0
    if t == 'implicit':
        x = 0.0 if p['xq'] is None else p['xs'] * a_len(p['xq'], None)
        y = 0.0 if p['yq'] is None else (1.0 if p['ys'] == 'L' else -1.0) * a_len(p['yq'], None)
        return x, y, math.atan2(y, x)
    raise ProbeError('a_local ' + t)


def se2(dx, dy, th):
    c, s = math.cos(th), math.sin(th)
    return [[c, -s, dx], [s, c, dy], [0.0, 0.0, 1.0]]


def matmul(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def pose_a(parts):
    T = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    for p in parts:
        T = matmul(T, se2(*a_local(p)))
    return T[0][2], T[1][2], math.degrees(math.atan2(T[1][0], T[0][0]))


def kind_of(struct):
    if struct['abandoned'] is not None:
        return 'correction'
    parts = struct['parts']
    if len(parts) == 2:
        return 'sequence2'
    if len(parts) == 3:
        return 'sequence3'
    need(len(parts) == 1, 'bad part count')
    p = parts[0]
    t = p['type']
    if t in ('forward', 'backward', 'left', 'right') and p['q'] is not None \
            and a_len(p['q'], 0) >= 6.0:
        return 'long_move'
    return {'implicit': 'implicit_goal'}.get(t, t)


# =====================================================================================
# 7. (b) SEPARATE PARSER: re-reads the wording, replays with complex numbers
# =====================================================================================

P_UNIT = {}
for _w in ('m', 'metre', 'metres', 'meter', 'meters'):
    P_UNIT[_w] = ('L', 1.0)
for _w in ('cm', 'centimetre', 'centimetres', 'centimeter', 'centimeters'):
    P_UNIT[_w] = ('L', 0.01)
for _w in ('ft', 'foot', 'feet'):
    P_UNIT[_w] = ('L', 0.3048)
for _w in ('inch', 'inches'):
    P_UNIT[_w] = ('L', 0.0254)
for _w in ('yard', 'yards'):
    P_UNIT[_w] = ('L', 0.9144)
for _w in ('degree', 'degrees', 'deg', '\u00b0'):
    P_UNIT[_w] = ('A', 1.0)

P_SMALLNUM = {'zero': 0, 'nought': 0, 'one': 1, 'two': 2, 'three': 3, 'four': 4, 'five': 5,
              'six': 6, 'seven': 7, 'eight': 8, 'nine': 9, 'ten': 10, 'eleven': 11,
              'twelve': 12, 'thirteen': 13, 'fourteen': 14, 'fifteen': 15, 'sixteen': 16,
              'seventeen': 17, 'eighteen': 18, 'nineteen': 19}
P_TENSNUM = {'twenty': 20, 'thirty': 30, 'forty': 40, 'fifty': 50, 'sixty': 60, 'seventy': 70,
             'eighty': 80, 'ninety': 90}
P_DIGITW = {'zero': '0', 'nought': '0', 'one': '1', 'two': '2', 'three': '3', 'four': '4',
            'five': '5', 'six': '6', 'seven': '7', 'eight': '8', 'nine': '9'}

P_LEFTW = ('left', 'leftward', 'leftwards', 'anticlockwise', 'counterclockwise', 'ccw')
P_RIGHTW = ('right', 'rightward', 'rightwards', 'clockwise', 'cw')
P_FWDW = ('forward', 'forwards', 'ahead', 'front', 'fwd', 'onward', 'onwards')
P_BACKW = ('back', 'backward', 'backwards', 'reverse', 'retreat', 'behind')
P_DIAGW = ('diagonal', 'diagonally')
P_TURNV = ('turn', 'rotate', 'spin', 'pivot', 'swivel', 'face', 'hang', 'yaw', 'twist',
           'swing')
P_SMALLW = ('little', 'bit', 'tad', 'touch', 'smidge', 'smidgen', 'slightly', 'hair', 'tiny',
            'teeny', 'wee', 'notch')
P_STOPW = ('stop', 'stay', 'halt', 'freeze', 'still', 'hold')
P_AROUNDW = ('around', 'round', 'opposite', 'uturn')
P_LOCW = ('im', 'am', 'is', 'theres', 'its', 'sits', 'sitting', 'standing', 'waiting',
          'located', 'parked', 'lies')
P_GOALDIR = {'ahead': ('x', 1.0), 'front': ('x', 1.0), 'forward': ('x', 1.0),
             'forwards': ('x', 1.0), 'behind': ('x', -1.0), 'back': ('x', -1.0),
             'left': ('y', 1.0), 'right': ('y', -1.0)}
P_CORR_MARK = ('wait', 'sorry', 'actually', 'mean', 'meant', 'scratch', 'rather', 'correction',
               'again', 'forget', 'no')

# recogniser mishearings and typos, read back to the intended word
P_BIGRAM_FIX = {('for', 'word'): ['forward'], ('for', 'words'): ['forwards'],
                ('back', 'word'): ['backward'], ('back', 'words'): ['backwards'],
                ('a', 'head'): ['ahead'], ('a', 'round'): ['around'],
                ('in', 'chess'): ['inches']}
P_WORD_FIX = {
    'write': ['right'], 'rite': ['right'], 'lift': ['left'], 'tern': ['turn'], 'role': ['roll'],
    'steppe': ['step'], 'backup': ['back', 'up'], 'matters': ['meters'], 'feat': ['feet'],
    'decrees': ['degrees'], 'yarns': ['yards'],
    'foward': ['forward'], 'forwrd': ['forward'], 'forwad': ['forward'], 'fowards': ['forwards'],
    'rigth': ['right'], 'rihgt': ['right'], 'rigt': ['right'], 'lfet': ['left'],
    'letf': ['left'], 'lefy': ['left'], 'bakc': ['back'], 'bcak': ['back'],
    'backwrds': ['backwards'], 'bakcwards': ['backwards'], 'trun': ['turn'], 'tunr': ['turn'],
    'aroud': ['around'], 'arund': ['around'], 'metrse': ['metres'], 'meteres': ['meters'],
    'meetrs': ['meters'], 'fet': ['feet'], 'inchs': ['inches'], 'degress': ['degrees'],
    'degres': ['degrees'], 'clockwsie': ['clockwise'], 'clokwise': ['clockwise'],
    'diagnoally': ['diagonally'], 'diagonaly': ['diagonally'], 'revrese': ['reverse'],
    'reverce': ['reverse'], 'roatate': ['rotate'], 'rotae': ['rotate'], 'mvoe': ['move'],
    'ahaed': ['ahead'], 'yrads': ['yards'],
}
P_NUM_HOMOPHONE = {'to': 'two', 'too': 'two', 'for': 'four', 'fore': 'four', 'ate': 'eight',
                   'won': 'one', 'free': 'three'}


def p_tokenize(s):
    s = s.lower().replace('\u2019', '').replace("'", '')
    s = s.replace('\u00b0', ' \u00b0 ')
    s = re.sub(r'(\d)([a-z])', r'\1 \2', s)
    s = re.sub(r'([a-z])(\d)', r'\1 \2', s)
    return re.findall(r'\d+(?:\.\d+)?|[a-z]+|\u00b0', s)


def p_normalize(toks):
    out = []
    i = 0
    while i < len(toks):
        if i + 1 < len(toks) and (toks[i], toks[i + 1]) in P_BIGRAM_FIX:
            out += P_BIGRAM_FIX[(toks[i], toks[i + 1])]
            i += 2
            continue
        out += P_WORD_FIX.get(toks[i], [toks[i]])
        i += 1
    for i in range(len(out) - 1):
        if out[i] in P_NUM_HOMOPHONE and out[i + 1] in P_UNIT:
            out[i] = P_NUM_HOMOPHONE[out[i]]
    return out


def p_int_words(t, i):
    n = len(t)
    j = i
    val = None
    if j + 1 < n and t[j + 1] == 'hundred' and (t[j] in ('a', 'one') or
                                                 (t[j] in P_SMALLNUM and
                                                  1 <= P_SMALLNUM[t[j]] <= 9)):
        val = 100 * (1 if t[j] == 'a' else P_SMALLNUM[t[j]])
        j += 2
        if j + 1 < n and t[j] == 'and' and (t[j + 1] in P_SMALLNUM or t[j + 1] in P_TENSNUM):
            j += 1
        elif not (j < n and (t[j] in P_SMALLNUM or t[j] in P_TENSNUM)):
            return val, j
    rest = None
    if j < n and t[j] in P_TENSNUM:
        rest = P_TENSNUM[t[j]]
        j += 1
        if j < n and t[j] in P_SMALLNUM and 1 <= P_SMALLNUM[t[j]] <= 9:
            rest += P_SMALLNUM[t[j]]
            j += 1
    elif j < n and t[j] in P_SMALLNUM:
        rest = P_SMALLNUM[t[j]]
        j += 1
    if val is None and rest is None:
        return None
    return (val or 0) + (rest or 0), j


def p_number(t, i):
    """A number phrase starting at token i: (value, next index) or None."""
    n = len(t)
    w = t[i]
    nxt = t[i + 1] if i + 1 < n else None
    if w in ('a', 'an'):
        if nxt == 'couple':
            j = i + 2
            if j < n and t[j] == 'of':
                j += 1
            return 2.0, j
        if nxt == 'few':
            return 3.0, i + 2
        if nxt == 'dozen':
            return 12.0, i + 2
        if nxt == 'half':
            return 0.5, i + 2
        if nxt == 'quarter' and t[i + 2:i + 3] == ['of'] and i + 3 < n and t[i + 3] in ('a', 'an'):
            return 0.25, i + 4
        if nxt in P_UNIT:
            return 1.0, i + 1
        if nxt != 'hundred':
            return None
    if w == 'half' and nxt in ('a', 'an'):
        return 0.5, i + 2
    if w == 'point' and nxt in P_DIGITW:
        j = i + 1
        ds = ''
        while j < n and t[j] in P_DIGITW:
            ds += P_DIGITW[t[j]]
            j += 1
        return float('0.' + ds), j
    words = False
    if re.fullmatch(r'\d+(?:\.\d+)?', w):
        v, j = float(w), i + 1
    else:
        got = p_int_words(t, i)
        if got is None:
            return None
        v, j = got
        words = True
    if words and j + 1 < n and t[j] == 'point' and t[j + 1] in P_DIGITW:
        ds = ''
        j += 1
        while j < n and t[j] in P_DIGITW:
            ds += P_DIGITW[t[j]]
            j += 1
        v = float('%d.%s' % (int(v), ds))
    if t[j:j + 2] in (['quarters', 'of'], ['quarter', 'of']) and j + 2 < n and \
            t[j + 2] in ('a', 'an'):
        return v / 4.0, j + 3
    if t[j:j + 3] == ['and', 'a', 'half']:
        v += 0.5
        j += 3
    elif t[j:j + 3] == ['and', 'a', 'quarter']:
        v += 0.25
        j += 3
    elif t[j:j + 3] == ['and', 'three', 'quarters']:
        v += 0.75
        j += 3
    return v, j


def p_quantities(t):
    """All number+unit quantities; orphan numbers / units are reported."""
    quants, orphans = [], []
    i = 0
    while i < len(t):
        if t[i] in P_UNIT:
            orphans.append(('unit', t[i]))
            i += 1
            continue
        got = p_number(t, i)
        if got is None:
            i += 1
            continue
        v, j = got
        if j < len(t) and t[j] in P_UNIT:
            kind, factor = P_UNIT[t[j]]
            k = j + 1
            if t[k:k + 3] == ['and', 'a', 'half']:
                v += 0.5
                k += 3
            quants.append({'kind': kind, 'v': v * factor, 'start': i, 'end': k})
            i = k
        else:
            orphans.append(('number', ' '.join(t[i:j])))
            i = max(j, i + 1)
    return quants, orphans


def p_sides(free):
    sides = []
    k = 0
    while k < len(free):
        w = free[k]
        if w in ('counter', 'anti') and k + 1 < len(free) and free[k + 1] == 'clockwise':
            sides.append(1)
            k += 2
            continue
        if w in P_LEFTW:
            sides.append(1)
        elif w in P_RIGHTW:
            sides.append(-1)
        k += 1
    return sides


def p_interpret(text):
    """Read one directive's wording: dict(label, local=(dx, dy, dth), sides, dirwords)."""
    t = p_normalize(p_tokenize(text))
    quants, orphans = p_quantities(t)
    need(not orphans, 'orphan number/unit %r in %r' % (orphans, text))
    covered = set()
    for q in quants:
        covered.update(range(q['start'], q['end']))
    free = [w for i, w in enumerate(t) if i not in covered]
    sides = p_sides(free)
    L = [q for q in quants if q['kind'] == 'L']
    A = [q for q in quants if q['kind'] == 'A']

    def has(words):
        return any(w in words for w in free)

    def bigram(a, bs):
        return any(t[k] == a and t[k + 1] in bs for k in range(len(t) - 1))

    dirwords = has(P_FWDW) or has(P_BACKW)
    res = {'sides': sides, 'dirwords': dirwords}
    if has(P_LOCW):
        need(not A, 'angle in a goal: %r' % text)
        need(L, 'goal without distance: %r' % text)
        dirs = {}
        for i, w in enumerate(t):
            if i not in covered and w in P_GOALDIR:
                dirs[i] = P_GOALDIR[w]
        x = y = None
        for q in L:
            found = None
            for j in range(q['end'], min(q['end'] + 5, len(t))):
                if j in dirs:
                    found = dirs[j]
                    break
            if found is None:
                for j in range(q['start'] - 1, max(q['start'] - 7, -1), -1):
                    if j in dirs:
                        found = dirs[j]
                        break
            need(found is not None, 'goal quantity without direction: %r' % text)
            axis, sgn = found
            if axis == 'x':
                need(x is None, 'two ahead/behind offsets: %r' % text)
                x = sgn * q['v']
            else:
                need(y is None, 'two side offsets: %r' % text)
                y = sgn * q['v']
        x = x or 0.0
        y = y or 0.0
        res.update(label='goal', local=(x, y, math.atan2(y, x)))
        return res
    if has(P_STOPW) or bigram('dont', ('move', 'go')):
        need(not quants, 'stop with a quantity: %r' % text)
        res.update(label='stop', local=(0.0, 0.0, 0.0))
        return res
    if has(P_AROUNDW) or bigram('u', ('turn',)) or bigram('about', ('face', 'turn')) or \
            bigram('other', ('way',)):
        need(not quants and not sides, 'turn around with extras: %r' % text)
        res.update(label='around', local=(0.0, 0.0, math.pi))
        return res
    if L:
        need(len(L) == 1, 'several distances in one part: %r' % text)
        d = L[0]['v']
        if sides:
            need(len(set(sides)) == 1, 'contradicting sides: %r' % text)
            need(not has(P_BACKW), 'backward diagonal: %r' % text)
            sg = sides[0]
            if has(P_FWDW) or has(P_DIAGW) or A:
                need(len(A) <= 1, 'two angles: %r' % text)
                a = A[0]['v'] if A else 45.0
                need(0 < a < 90, 'diagonal angle: %r' % text)
                ar = sg * math.radians(a)
                res.update(label='diag', local=(d * math.cos(ar), d * math.sin(ar), ar))
            else:
                res.update(label='lat', local=(0.0, sg * d, sg * math.pi / 2))
            return res
        need(not A, 'angle with a straight move: %r' % text)
        if has(P_BACKW):
            need(not has(P_FWDW), 'forward and back: %r' % text)
            res.update(label='back', local=(-d, 0.0, 0.0))
        else:
            res.update(label='fwd', local=(d, 0.0, 0.0))
        return res
    if A:
        need(len(A) == 1 and len(set(sides)) == 1, 'turn needs one angle and one side: %r' % text)
        res.update(label='turn', local=(0.0, 0.0, sides[0] * math.radians(A[0]['v'])))
        return res
    if has(P_SMALLW):
        if sides:
            need(len(set(sides)) == 1, 'contradicting sides: %r' % text)
            res.update(label='slight', local=(0.0, 0.0, sides[0] * math.radians(15.0)))
        elif has(P_BACKW):
            res.update(label='small', local=(-0.5, 0.0, 0.0))
        else:
            res.update(label='small', local=(0.5, 0.0, 0.0))
        return res
    if has(P_TURNV):
        need(len(set(sides)) == 1, 'plain turn needs one side: %r' % text)
        res.update(label='turn', local=(0.0, 0.0, sides[0] * math.pi / 2))
        return res
    if sides:
        need(len(set(sides)) == 1, 'contradicting sides: %r' % text)
        res.update(label='lat', local=(0.0, float(sides[0]), sides[0] * math.pi / 2))
        return res
    if has(P_BACKW):
        res.update(label='back', local=(-1.0, 0.0, 0.0))
    else:
        res.update(label='fwd', local=(1.0, 0.0, 0.0))
    return res


def pose_b(wordings):
    pos = 0j
    th = 0.0
    for w in wordings:
        dx, dy, dth = p_interpret(w)['local']
        pos += complex(math.cos(th), math.sin(th)) * complex(dx, dy)
        th += dth
    return pos.real, pos.imag, th


def p_lexicon():
    words = set(P_UNIT) | set(P_SMALLNUM) | set(P_TENSNUM) | set(P_LEFTW) | set(P_RIGHTW) | \
        set(P_FWDW) | set(P_BACKW) | set(P_DIAGW) | set(P_TURNV) | set(P_SMALLW) | \
        set(P_STOPW) | set(P_AROUNDW) | set(P_GOALDIR) | set(P_WORD_FIX) | \
        {'hundred', 'half', 'quarter', 'quarters', 'couple', 'few', 'dozen', 'point'}
    return words


# =====================================================================================
# 8. MISHEARINGS AND TYPOS (generator side)
# =====================================================================================

G_MISHEAR = {
    'direction': {'right': ['write', 'rite'], 'left': ['lift'], 'forward': ['for word'],
                  'forwards': ['for words'], 'ahead': ['a head'], 'backwards': ['back words'],
                  'backward': ['back word'], 'around': ['a round']},
    'verb': {'turn': ['tern'], 'roll': ['role'], 'step': ['steppe']},
    'unit': {'meters': ['matters'], 'metres': ['matters'], 'feet': ['feat'],
             'inches': ['in chess'], 'degrees': ['decrees'], 'yards': ['yarns']},
    'number': {'two': ['to', 'too'], 'four': ['for', 'fore'], 'eight': ['ate'], 'one': ['won'],
               'three': ['free']},
}
MIS_CYCLE = ['direction', 'verb', 'unit', 'number']
G_TYPO = {'forward': ['foward', 'forwrd', 'forwad'], 'forwards': ['fowards'],
          'right': ['rigth', 'rihgt', 'rigt'], 'left': ['lfet', 'letf', 'lefy'],
          'back': ['bakc', 'bcak'], 'backwards': ['backwrds', 'bakcwards'],
          'turn': ['trun', 'tunr'], 'around': ['aroud', 'arund'], 'metres': ['metrse'],
          'meters': ['meteres', 'meetrs'], 'feet': ['fet'], 'inches': ['inchs'],
          'degrees': ['degress', 'degres'], 'clockwise': ['clockwsie', 'clokwise'],
          'diagonally': ['diagnoally', 'diagonaly'], 'reverse': ['revrese', 'reverce'],
          'rotate': ['roatate', 'rotae'], 'move': ['mvoe'], 'ahead': ['ahaed'],
          'yards': ['yrads']}


def mishear_candidates(texts):
    cands = []
    for wi, text in enumerate(texts):
        toks = text.split(' ')
        for ti, tok in enumerate(toks):
            for cat in ('direction', 'verb', 'unit', 'number'):
                if tok not in G_MISHEAR[cat]:
                    continue
                if cat == 'number':
                    if ti + 1 >= len(toks) or toks[ti + 1] not in G_UNIT_WORDS:
                        continue
                    if ti > 0 and (toks[ti - 1] in G_NUMBER_WORDS or toks[ti - 1] in
                                   ('point', 'and', 'a')):
                        continue
                cands.append((cat, wi, ti, tok))
            if tok == 'back' and ti + 1 < len(toks) and toks[ti + 1] == 'up':
                cands.append(('verb', wi, ti, 'back up'))
    return cands


def apply_mishear(r, texts, prefer=None):
    cands = mishear_candidates(texts)
    if not cands:
        return None
    cats = [c for c in ('direction', 'verb', 'unit', 'number') if any(x[0] == c for x in cands)]
    if prefer is not None:
        if prefer not in cats:
            return None
        cats = [prefer]
    cat = r.choice(cats)
    cat_c = [x for x in cands if x[0] == cat]
    _, wi, ti, tok = r.choice(cat_c)
    toks = texts[wi].split(' ')
    if tok == 'back up':
        new = 'backup'
        toks[ti:ti + 2] = [new]
    else:
        new = r.choice(G_MISHEAR[cat][tok])
        toks[ti] = new
    texts[wi] = ' '.join(toks)
    return {'cat': cat, 'orig': tok, 'new': new, 'part': wi}


def apply_typo(r, texts):
    cands = []
    for wi, text in enumerate(texts):
        for word in G_TYPO:
            for m in re.finditer(r'(?<![A-Za-z])%s(?![A-Za-z])' % word, text):
                cands.append((wi, m.start(), m.end(), word))
    if not cands:
        return None
    wi, a, b, word = r.choice(cands)
    new = r.choice(G_TYPO[word])
    texts[wi] = texts[wi][:a] + new + texts[wi][b:]
    return {'orig': word, 'new': new, 'part': wi}


# =====================================================================================
# 9. ROW ASSEMBLY
# =====================================================================================

def cap_first(s):
    for i, ch in enumerate(s):
        if ch.isalpha():
            return s[:i] + ch.upper() + s[i + 1:] if ch.islower() else s
        if not ch.isspace():
            return s
    return s


def gen_row(r, spec, sp, st, tr, want_mis, want_typo, prefer=None):
    ctx = Ctx(r, tr, sp, st)
    struct = gen_structure(r, spec)
    parts = struct['parts']
    body = []                       # (role, text)
    part_texts = []
    if struct['abandoned'] is not None:
        wa = w_part(ctx, struct['abandoned'])
        wf = w_part(ctx, parts[0])
        part_texts = [wa, wf]
        roles = ['abandoned', 'part']
        marks = [m for m in (MARK_TR if tr else MARK_T)
                 if not (m.rstrip().endswith('make that') and wf.lower().startswith('make'))]
        glue = [r.choice(marks)]
        lead = ''
    else:
        ctx.in_seq = len(parts) > 1
        prev_turn = False
        for p in parts:
            part_texts.append(w_part(ctx, p, after_turn=prev_turn))
            prev_turn = p['type'] in TURNISH_TYPES
        roles = ['part'] * len(parts)
        lead = ''
        glue = []
        if len(parts) == 2:
            if tr:
                lead = 'first' if r.random() < 0.2 else ''
                glue = [r.choice(CONN_TR)]
            else:
                lead = wchoice(r, [('', 7), ('first, ', 2), ('first ', 1)])
                glue = [r.choice(CONN_FIRST_T if lead else CONN2_T)]
        elif len(parts) == 3:
            if tr:
                lead = 'first' if r.random() < 0.25 else ''
                mid = '' if r.random() < 0.15 else r.choice(CONN_TR)
                glue = [mid, r.choice(LAST3_TR)]
            else:
                style = r.choice(['first', 'plain', 'list', 'semi'])
                if style == 'first':
                    lead, glue = 'first, ', [', then ', r.choice(LAST3_T)]
                elif style == 'plain':
                    glue = [r.choice(CONN2_T), r.choice(LAST3_T)]
                elif style == 'list':
                    glue = [', ', r.choice([', and then ', ', then ', ', and finally '])]
                else:
                    glue = ['; ', r.choice(['; ', '; then '])]
    mis = typo = None
    if want_mis:
        mis = apply_mishear(r, part_texts, prefer)
        if mis is None:
            return None
    if want_typo:
        typo = apply_typo(r, part_texts)
        if typo is None:
            return None
    if lead:
        body.append(('conn', lead))
    for k, txt in enumerate(part_texts):
        if k > 0:
            body.append(('marker' if roles[k] == 'part' and struct['abandoned'] else 'conn',
                         glue[k - 1]))
        body.append((roles[k], txt))
    # framing
    pre, post = [], []
    remarks = list(st['remarks'])
    if r.random() < 0.18:
        rem = r.choice(remarks)
        remarks.remove(rem)
        pre.append(('frame', rem + ' '))
    if r.random() < sp['p_pre']:
        pre.append(('frame', r.choice(sp['pre'])))
    if r.random() < sp['p_post']:
        sep, txt = r.choice(sp['post'])
        post.append(('frame', sep + txt))
    if r.random() < 0.15:
        post.append(('frame', (' ' if post else '. ') + r.choice(remarks)))
    if not post:
        end = r.choice(sp['ends'])
        if not tr and body[0][1].lower().startswith(('could you', 'would you')):
            end = '?'
        post.append(('end', end))
    pieces = pre + body + post
    if tr:
        out = []
        fixed = []
        for role, txt in pieces:
            n = asr_norm(txt)
            if role in ('part', 'abandoned'):
                need(n == txt, 'transcript part not normalised: %r' % txt)
            fixed.append((role, n))
            if n:
                out.append(n)
        command = ' '.join(out)
        pieces = fixed
    else:
        command = ''
        fixed = []
        for role, txt in pieces:
            if txt and (command == '' or re.search(r'[.!?] $', command)):
                txt = cap_first(txt)
            fixed.append((role, txt))
            command += txt
        pieces = fixed
    final_texts = [txt for role, txt in pieces if role in ('part', 'abandoned')]
    return {'spec': spec, 'struct': struct, 'pieces': pieces, 'command': command,
            'texts': final_texts, 'roles': roles, 'tr': tr, 'mis': mis, 'typo': typo,
            'speaker': sp['name'], 'setting': st['name']}


def norm_key(s):
    return ' '.join(re.sub(r'[^a-z0-9]+', ' ', s.lower()).split())


def build():
    r = random.Random(SEED)
    specs = make_specs()
    need(len(specs) == N_ROWS, 'spec count %d' % len(specs))
    r.shuffle(specs)
    idx = list(range(N_ROWS))
    tr_rows = sorted(r.sample(idx, N_TRANSCRIPT))
    tr_set = {i: True for i in tr_rows}
    mis_pool = [i for i in tr_rows if specs[i]['kind'] != 'stop']
    mis_rows = {i: True for i in r.sample(mis_pool, N_MISHEAR)}
    typo_pool = [i for i in idx if i not in tr_set and specs[i]['kind'] != 'stop']
    typo_rows = {i: True for i in r.sample(typo_pool, N_TYPO)}
    rows = []
    seen = {}
    mis_used = {c: 0 for c in MIS_CYCLE}
    for i, spec in enumerate(specs):
        sp = SPEAKERS[i % len(SPEAKERS)]
        st = SETTINGS[i % len(SETTINGS)]
        prefer = None
        if i in mis_rows:
            if spec['kind'] in ('slight_turn', 'side_amount', 'small_move', 'turn_around'):
                okc = ['direction', 'verb']
            elif spec['kind'] == 'turn' and spec['sub'] == 'plain':
                okc = ['direction', 'verb']
            else:
                okc = MIS_CYCLE
            prefer = min(okc, key=lambda c: (mis_used[c], MIS_CYCLE.index(c)))
        for attempt in range(200):
            row = gen_row(r, spec, sp, st, i in tr_set, i in mis_rows, i in typo_rows,
                          prefer if attempt < 150 else None)
            if row is None:
                continue
            key = norm_key(row['command'])
            if key in seen:
                continue
            seen[key] = True
            break
        else:
            raise ProbeError('could not generate row %d (%s)' % (i, spec))
        if row['mis'] is not None:
            mis_used[row['mis']['cat']] += 1
        rows.append(row)
    check_all(rows)
    lines = [HEADER]
    for row in rows:
        lines.append('\t'.join([row['command'], row['x'], row['y'], row['th'],
                                str(row['parts']), row['kind']]))
    return '\n'.join(lines) + '\n', rows


# =====================================================================================
# 10. CHECKS
# =====================================================================================

def fmt(v):
    s = '%.4f' % v
    return '0.0000' if s == '-0.0000' else s


def fmt_theta(deg):
    d = math.fmod(deg, 360.0)
    if d <= -180.0:
        d += 360.0
    elif d > 180.0:
        d -= 360.0
    s = fmt(d)
    return '180.0000' if s == '-180.0000' else s


PARSER_LABEL = {'forward': 'fwd', 'backward': 'back', 'left': 'lat', 'right': 'lat',
                'diagonal': 'diag', 'turn': 'turn', 'slight_turn': 'slight',
                'side_amount': 'slight', 'small_move': 'small', 'turn_around': 'around',
                'stop': 'stop', 'implicit': 'goal'}


def struct_side(p):
    t = p['type']
    if t == 'left':
        return 1
    if t == 'right':
        return -1
    if t in ('diagonal', 'turn', 'slight_turn', 'side_amount'):
        return 1 if p['side'] == 'L' else -1
    if t == 'implicit' and p['yq'] is not None:
        return 1 if p['ys'] == 'L' else -1
    return None


def part_range_ok(p, long_ok):
    t = p['type']
    if t in ('forward', 'backward', 'left', 'right', 'diagonal'):
        d = a_len(p.get('q'), 1.0)
        if long_ok:
            return 6.0 <= d <= 12.0
        return 0.1 <= d < 6.0
    if t == 'implicit':
        x, y, _ = a_local(p)
        return 0.1 <= math.hypot(x, y) <= 12.0 and abs(x) < 6.0 and abs(y) < 6.0
    if t == 'turn' and p['ang'] is not None:
        return 0 < p['ang'] <= 180
    return True


def check_all(rows):
    need(len(rows) == N_ROWS, 'row count')
    lex = p_lexicon()
    frame_bad = lex | G_NUMBER_WORDS | {
        'go', 'goes', 'going', 'gone', 'went', 'move', 'moves', 'moving', 'moved', 'turns',
        'turning', 'turned', 'reversing', 'side', 'sideways', 'up', 'down', 'straight',
        'drive', 'driving', 'roll', 'rolling', 'head', 'heading', 'step', 'walk', 'run', 'come',
        'coming', 'shift', 'slide', 'scoot', 'facing', 'way', 'further', 'over', 'away',
        'toward', 'towards', 'here', 'distance', 'advance', 'proceed',
        'diagonal', 'clockwise', 'angle', 'corner', 'centre', 'edge', 'nudge', 'veer', 'bear',
        'hop', 'zoom', 'creep', 'trundle', 'glide', 'scooch', 'sidle', 'drift', 'budge',
        'shuffle', 'tilt', 'wiggle', 'ease', 'nose'}
    frame_only_bad = {'first', 'second', 'third', 'wait', 'scratch', 'cancel', 'ignore',
                      'forget', 'mean', 'meant', 'rather', 'no', 'then', 'finally'}
    # objects must not carry lexicon words
    for st in SETTINGS:
        for o in st['objects']:
            for w in o.split():
                need(w not in frame_bad and w not in P_LOCW, 'object word %r' % w)
    counts = {}
    for k, _ in QUOTAS:
        counts[k] = 0
    n_tr = n_mis = n_typo = 0
    keys = {}
    exact = {}
    sub_counts = {}
    for n, row in enumerate(rows):
        cmd = row['command']
        spec = row['spec']
        struct = row['struct']
        parts = struct['parts']
        where = 'row %d %r' % (n, cmd)
        # kind and parts column from the structure
        kind = kind_of(struct)
        need(kind == spec['kind'], 'kind mismatch ' + where)
        row['kind'] = kind
        row['parts'] = len(parts) if kind in ('sequence2', 'sequence3') else 1
        need(row['parts'] == {'sequence2': 2, 'sequence3': 3}.get(kind, 1), 'parts ' + where)
        counts[kind] += 1
        sk = (kind, spec['sub'])
        sub_counts[sk] = sub_counts.get(sk, 0) + 1
        # ranges
        for p in parts + ([struct['abandoned']] if struct['abandoned'] else []):
            need(part_range_ok(p, kind == 'long_move'), 'range ' + where)
        # (a) structure pose
        xa, ya, tha = pose_a(parts)
        need(math.hypot(xa, ya) <= 12.0 + 1e-12, 'end point beyond 12 m ' + where)
        # wording of the final parts
        texts = row['texts']
        if struct['abandoned'] is not None:
            need(len(texts) == 2 and row['roles'] == ['abandoned', 'part'], 'corr texts ' + where)
            final_texts = texts[1:]
        else:
            need(len(texts) == len(parts), 'text count ' + where)
            final_texts = texts
        # (b) parser pose
        xb, yb, thb = pose_b(final_texts)
        dth = (math.radians(tha) - thb + math.pi) % (2 * math.pi) - math.pi
        need(abs(xa - xb) < 1e-9 and abs(ya - yb) < 1e-9 and abs(dth) < 1e-9,
             'pose disagreement %s: a=(%r,%r,%r) b=(%r,%r,%r)' %
             (where, xa, ya, tha, xb, yb, math.degrees(thb)))
        # categories and sides, part by part
        for p, txt in zip(parts, final_texts):
            res = p_interpret(txt)
            need(res['label'] == PARSER_LABEL[p['type']],
                 'category %s vs %s in %s' % (res['label'], p['type'], where))
            want = struct_side(p)
            if want is None:
                need(not res['sides'], 'unexpected side word ' + where)
            else:
                need(res['sides'] and all(s == want for s in res['sides']),
                     'side missing/contradicting ' + where)
            if p['type'] == 'forward' and p.get('nodir'):
                need(not res['dirwords'], 'nodir part has a direction ' + where)
        if struct['abandoned'] is not None:
            ab = struct['abandoned']
            resa = p_interpret(texts[0])
            need(resa['label'] == PARSER_LABEL[ab['type']], 'abandoned category ' + where)
            xo, yo, to = pose_b(texts[:1])
            xq, yq, tq = pose_a([ab])
            dd = (math.radians(tq) - to + math.pi) % (2 * math.pi) - math.pi
            need(abs(xo - xq) < 1e-9 and abs(yo - yq) < 1e-9 and abs(dd) < 1e-9,
                 'abandoned pose disagreement ' + where)
            dfin = abs((tq - tha + 180.0) % 360.0 - 180.0)
            need(math.hypot(xq - xa, yq - ya) > 0.05 or dfin > 1.0, 'no real correction ' + where)
            marks = [txt for role, txt in row['pieces'] if role == 'marker']
            need(len(marks) == 1 and any(w in P_CORR_MARK for w in asr_norm(marks[0]).split()),
                 'correction marker ' + where)
        # whole command: numbers and units
        qs, orph = p_quantities(p_normalize(p_tokenize(cmd)))
        need(not orph, 'orphan number/unit %r %s' % (orph, where))
        # whitespace
        need(cmd == cmd.strip() and '  ' not in cmd and '\t' not in cmd and '\n' not in cmd
             and '\r' not in cmd, 'whitespace ' + where)
        need(not re.search(r' [,.!?;:]', cmd), 'space before punctuation ' + where)
        need(cmd != '', 'empty ' + where)
        # verbatim in order
        pos = 0
        for txt in texts:
            k = cmd.find(txt, pos)
            need(k >= 0 and txt != '', 'wording not verbatim ' + where)
            pos = k + len(txt)
        # framing / connectors / markers: no motion/number/unit/direction words
        for role, txt in row['pieces']:
            if role in ('frame', 'conn', 'marker', 'end'):
                need(not re.search(r'\d', txt), 'digit in framing ' + where)
                for w in p_tokenize(txt):
                    need(w not in frame_bad, 'framing word %r in %s' % (w, where))
                    need(role != 'frame' or w not in frame_only_bad,
                         'correction/ordinal word %r in framing %s' % (w, where))
        # transcript
        if row['tr']:
            n_tr += 1
            need(re.fullmatch(r'[a-z]+( [a-z]+)*', cmd) is not None, 'transcript chars ' + where)
            need(row['typo'] is None, 'typo in transcript ' + where)
        else:
            need(row['mis'] is None, 'mishearing in typed row ' + where)
        if row['mis'] is not None:
            n_mis += 1
            m = row['mis']
            need(re.search(r'(^| )%s( |$)' % re.escape(m['new']), cmd), 'mishearing absent ' + where)
        if row['typo'] is not None:
            n_typo += 1
            tword = row['typo']['new']
            need(re.search(r'(?<![A-Za-z])%s(?![A-Za-z])' % tword, cmd, re.I),
                 'typo absent ' + where)
            need(tword in P_WORD_FIX, 'typo unknown to parser ' + where)
        # duplicates
        need(cmd not in exact, 'exact duplicate ' + where)
        exact[cmd] = True
        key = norm_key(cmd)
        need(key not in keys, 'near duplicate ' + where)
        keys[key] = True
        row['x'], row['y'], row['th'] = fmt(xa), fmt(ya), fmt_theta(tha)
        need(row['th'] != '-180.0000' and not row['th'].startswith('-0.0000'), 'theta fmt ' + where)
    for k, q in QUOTAS:
        need(counts[k] == q, 'quota %s: %d != %d' % (k, counts[k], q))
    need(n_tr == N_TRANSCRIPT, 'transcripts %d' % n_tr)
    need(n_mis == N_MISHEAR, 'mishearings %d' % n_mis)
    need(n_typo == N_TYPO, 'typos %d' % n_typo)
    # sub-quotas
    one_axis = sum(sub_counts.get(('implicit_goal', s), 0) for s in ('ahead', 'behind', 'left', 'right'))
    need(one_axis == 10 and sub_counts.get(('implicit_goal', 'ahead_side')) == 15 and
         sub_counts.get(('implicit_goal', 'behind_side')) == 10, 'implicit sub-quotas')
    need(sub_counts.get(('turn', 'angle')) == 25 and sub_counts.get(('turn', 'plain')) == 3,
         'turn sub-quotas')
    need(sub_counts.get(('diagonal', 'angle')) == 5, 'diagonal sub-quota')
    for k in ('forward', 'backward', 'left', 'right'):
        need(sub_counts.get((k, 'nodist')) == 2, 'nodist ' + k)
        need(sub_counts.get(('long_move', k), 0) >= 1, 'long ' + k)
    # structural sub-checks
    for row in rows:
        p = row['struct']['parts'][0]
        if row['kind'] == 'implicit_goal':
            shape = ('x' if p['xq'] else '') + ('y' if p['yq'] else '')
            need(shape == {'ahead': 'x', 'behind': 'x', 'left': 'y', 'right': 'y',
                           'ahead_side': 'xy', 'behind_side': 'xy'}[row['spec']['sub']],
                 'implicit shape')
        if row['kind'] == 'turn':
            need((p['ang'] is not None) == (row['spec']['sub'] == 'angle'), 'turn shape')
        if row['kind'] == 'diagonal':
            need((p['ang'] is not None) == (row['spec']['sub'] == 'angle'), 'diag shape')


def main():
    text1, rows = build()
    text2, _ = build()
    need(text1 == text2, 'build is not deterministic')
    data = text1.encode('utf-8')
    with open(OUT_PATH, 'wb') as f:
        f.write(data)
    kinds = {}
    for row in rows:
        kinds[row['kind']] = kinds.get(row['kind'], 0) + 1
    cats = {}
    for row in rows:
        if row['mis']:
            cats[row['mis']['cat']] = cats.get(row['mis']['cat'], 0) + 1
    print('wrote %s: %d rows' % (OUT_PATH, len(rows)))
    print('kinds: ' + ', '.join('%s %d' % (k, kinds[k]) for k, _ in QUOTAS))
    print('transcripts %d, mishearings %d (%s), typos %d' % (
        sum(1 for r_ in rows if r_['tr']), sum(1 for r_ in rows if r_['mis']),
        ', '.join('%s %d' % (c, cats[c]) for c in sorted(cats)),
        sum(1 for r_ in rows if r_['typo'])))
    print('sha256 ' + hashlib.sha256(data).hexdigest())


if __name__ == '__main__':
    try:
        main()
    except ProbeError as e:
        sys.stderr.write('make_probe_l: check failed: %s\n' % e)
        sys.exit(1)
