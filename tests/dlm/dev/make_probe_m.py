#!/usr/bin/env python3
"""Build probe set M: 300 natural-language robot motion commands with ground-truth final poses.

Writes probe_m_commands.tsv next to this script (Python 3 standard library only).
Columns: command, x_m, y_m, theta_deg, parts, kind.  The pose is the final pose in the robot's
start frame (REP-103: x forward, y left, theta counter-clockwise), following
/work/shared/COMMANDS.md.  4 decimals, theta wrapped to (-180, 180] (-180 printed 180.0000),
negative zero printed 0.0000.

How a row is made
-----------------
A fixed list of 300 row specs (kind + sub-type, quotas below) is shuffled with ONE
random.Random(SEED).  Row i gets speaker SPEAKERS[i % 12] and setting SETTINGS[i % 7] (round
robin).  Each row is first a STRUCTURE (a list of COMMANDS.md directives with parameters, plus
the abandoned directive for a correction) and is then worded FROM that structure (many
templates, units, number styles, framing from speaker and setting, connectors, correction
markers).  Exactly 100 rows are speech-recogniser transcripts (lower case letters and single
spaces, numbers in words, no digits or punctuation, apostrophes dropped); exactly 30 of those
carry one recogniser mishearing a person still understands; exactly 12 typed rows carry one
typo in a motion word.

Checks (any failure raises and nothing is written)
-------------------------------------------------
* pose (a): from the structure, 3x3 SE(2) matrices composed part by part;
  pose (b): each part's WORDING re-parsed by a separate small parser (own unit table,
  number-word grammar, side lexicon, mishearing and typo tables) and replayed with complex
  numbers; (a) and (b) must agree within 1e-9 (angles compared modulo 360);
* kind follows from the structure (and the parser derives the same kind);
* no exact or case/punctuation-insensitive duplicate commands; whitespace clean;
* no number without a unit, no unit without a number;
* side words present where needed and never contradicting;
* framing, filler, connectors and correction markers carry no motion/number/unit/direction word;
* transcript rows only lower case letters and single spaces; typed rows never look like one;
* each part's wording occurs verbatim, in order, in the command;
* translations 0.1-12 m, plain moves < 6 m, long moves 6-12 m, end point within 12 m;
* quotas and sub-quotas met; the whole build is run twice in-process and must be
  byte-identical (no set iteration feeds the output; one random.Random per build).

Judgement calls (where COMMANDS.md is silent, or to make a reading explicit)
---------------------------------------------------------------------------
 1. forward D -> (D,0,0); backward D -> (-D,0,0) heading kept ("reverse", "back up",
    "retreat", "back away", "... without turning" all mean backward); left D -> (0,D,+90);
    right D -> (0,-D,-90), whatever the verb ("shift", "slide", "head", "take ... to the left").
 2. No distance -> 1 m ("go left" = (0,1,+90), "move to the right" = (0,-1,-90)).
    No direction -> forward ("move 2 metres", "travel 3 feet", "move up a little").
 3. turn left/right with no angle -> 90 deg; "face left/right", "make a left turn",
    "swing left" are plain 90-degree turns in place.  turn A with a side -> +-A;
    clockwise = right = negative; anticlockwise / counter-clockwise = left = positive.
    A right turn of 180 degrees ends at theta = 180 (printed 180.0000).
 4. turn around / turn round / u-turn / about-face / "face the opposite direction" /
    "turn to face the other way" / "flip around" / "swing round" -> (0,0,180).
 5. slight turn (turn verb + small word, no angle) -> (0,0,+-15).  A small amount to a side
    with no distance (any non-turning verb: shift, scoot, edge, slide, step, sidle ...)
    -> also (0,0,+-15), as COMMANDS.md says.
 6. small move (small word + forward/backward or no direction, no distance) -> 0.5 m that way.
 7. Vague counts: "a couple (of)" = 2, "a few" = 3 of the unit said; "a metre" = 1 m;
    "half a metre/foot/yard" = 0.5 of it; "a metre/foot/yard and a half" = 1.5 of it;
    "three quarters of a metre" = 0.75 m; hedges like "about", "roughly" are ignored
    (the nominal value is the ground truth).
 8. Units: m 1, cm 0.01, ft 0.3048, inch 0.0254, yard 0.9144 (COMMANDS.md values).
 9. Diagonal: default 45 deg from straight ahead towards the side said, forward only;
    an angle said with a diagonal ("2 m at 30 degrees to your left") is measured from
    straight ahead toward that side; the heading ends along the motion:
    (D cos a, D sin a, a).
10. Implicit goal: "ahead / in front / straight ahead" = +x, "behind / to your rear" = -x,
    "(to/on) your left" = +y, "your right" = -y, always the ROBOT's sides (the speaker says
    "your left").  One axis as COMMANDS.md (left 3 m = (0,3,+90), behind 3 m = (-3,0,180),
    ahead 3 m = (3,0,0)).  Two offsets: go to the point and face the direction of travel,
    theta = atan2(y, x) (so behind + side gives |theta| > 90).
11. Sequences: each part relative to the pose the previous part ended in.  A part with no
    direction after a turn goes forward along the new heading; reversing keeps the heading;
    a sideways move leaves the robot facing that side (COMMANDS.md), so, to avoid rows whose
    reading people dispute, a sideways move inside a sequence is only ever followed by a
    turn (or is the last part).  Plain moves inside sequences are < 6 m; end point <= 12 m.
12. Corrections: only the final intention counts; it is always restated in full (direction
    and amount), the abandoned directive is ignored; parts = 1.
13. Mishearings and typos mean the intended word.  Number homophones ("to/too" = two,
    "for/fore" = four, "ate" = eight, "won" = one) are read as numbers only right before a
    unit; "a head" = ahead, "a round" = around, "back words" = backwards, "write/rite" =
    right, "tern" = turn, "feat" = feet, "strait" = straight, "decrees" = degrees,
    "foreword(s)" = forward(s).
14. Stop words ("stop", "halt", "freeze", "stay put", "hold your position", "don't move",
    "stand still", "remain where you are" ...) -> (0,0,0).
15. Filler, framing, politeness, remarks about the setting and phone asides carry no motion.
16. Typed rows of the teenage speaker are all lower case (typing style), but always keep some
    punctuation or digits so that they never look like a recogniser transcript.
17. Non-native casual speaker sometimes uses a singular unit after a plural number
    ("3 meter"): same meaning.
18. An implicit goal means driving to the stated point itself (the speaker's or the object's
    position), not stopping short of it; "come to me" / "go there" / "park next to it" add
    no offset.
19. Elliptical later parts of a sequence ("..., then 30 inches", "then do 0.8 metre",
    "cover 2 m", "carry on for 1 yard") are forward moves along the current heading; a
    no-direction first part is forward too.
20. "advance", "push on ... ahead", "carry on forward", "keep going forward" are forward;
    "cross N to the right" is right N; "on the spot" with a turn changes nothing (in place).
21. "first ..., second ..., third ..." and "..., once that is done, ..." are sequence
    connectors in the order spoken; a turn followed by a sideways move composes like any
    other two parts (e.g. "face left, then go right 25 cm" ends at (0.25, 0, 0)).
22. A correction may change only the unit ("2 feet ... I mean 2 metres"): the final unit counts.
"""

import cmath
import hashlib
import math
import os
import random
import re
import sys

SEED = 20250611
N_ROWS = 300
OUT_PATH = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'probe_m_commands.tsv')

KINDS = ['forward', 'backward', 'left', 'right', 'diagonal', 'turn', 'slight_turn',
         'turn_around', 'small_move', 'side_amount', 'long_move', 'implicit_goal', 'stop',
         'sequence2', 'sequence3', 'correction']

QUOTA = {'sequence2': 40, 'sequence3': 20, 'implicit_goal': 35, 'long_move': 30, 'turn': 28,
         'diagonal': 15, 'small_move': 15, 'slight_turn': 15, 'side_amount': 15,
         'correction': 15, 'stop': 6, 'forward': 18, 'backward': 14, 'left': 14, 'right': 14,
         'turn_around': 6}

N_TRANSCRIPT = 100
N_MISHEAR = 30
N_TYPO = 12


class CheckError(Exception):
    pass


def fail(msg):
    raise CheckError(msg)


# =====================================================================================
# Speakers and settings
# =====================================================================================

SPEAKERS = [
    dict(name='terse site technician (native, terse)',
         pre=['Robot:', 'Bot.', 'Task:', 'Next:', 'Okay.'],
         post=['Now.', 'Execute.', 'Confirm.', 'Thanks.'],
         p_pre=0.35, p_post=0.2, wrap=0.0, end=['.', '', '.'], lower=False, plural_err=False),
    dict(name='chatty grandmother (elderly, chatty)',
         pre=['Oh, hello there, dear.', 'Now then, my darling machine,',
              'Goodness me, where did I put my glasses? Anyway, dear,',
              'Bless you for helping an old lady.',
              'When I was a girl we did all this by hand. Now,', "You're such a clever thing."],
         post=["There's a good robot.", "Thank you, love, you're a treasure.",
               'My late husband would have adored you.',
               "Take your time, dear, there's no rush.", "Isn't that marvellous?"],
         p_pre=0.8, p_post=0.6, wrap=0.25, end=['.'], lower=False, plural_err=False),
    dict(name='child of about six (native, excitable)',
         pre=['Robot robot robot!', 'Hey Mister Robot,', 'Mummy says I can boss you today.',
              "Guess what? I'm the captain now!", 'Okay okay okay,'],
         post=['Wheee!', "That's so cool!", 'Do it do it do it!', 'Pleeease!',
               'Can we play hide and seek later?'],
         p_pre=0.6, p_post=0.5, wrap=0.1, end=['!', '.', '!'], lower=False, plural_err=False),
    dict(name='formal non-native speaker (learner English, polite)',
         pre=['Good morning, robot. Please,', 'Excuse me. I have a request:',
              'Hello, robot, please listen to me.', 'Robot, please, I need your help.',
              'Dear robot, I would like to ask you something.'],
         post=['Thank you very much for this.', 'Is it possible? Thank you.',
               'I hope I say it correctly.', 'Many thanks, robot.'],
         p_pre=0.7, p_post=0.5, wrap=0.3, end=['.'], lower=False, plural_err=False),
    dict(name='casual non-native speaker (drops articles, singular units)',
         pre=['Hello robot, listen,', 'Okay robot, now is important:', 'So, robot, I explain you:',
              'Hey, you robot,', 'Robot, for me please,'],
         post=['Is okay?', 'You understand?', 'Thank you, my friend.', 'Like this, yes?'],
         p_pre=0.6, p_post=0.5, wrap=0.1, end=['.', '.', ''], lower=False, plural_err=True),
    dict(name='person on the phone (asides to the caller)',
         pre=["Sorry, I'm on the phone. Robot,", "Yeah, yeah, I'll call you later, Sam. Robot,",
              "Hang on, Priya, I'm just telling the robot something.",
              '(phone wedged against my shoulder) Robot,', 'Mm-hm, mm-hm. Sorry, robot,'],
         post=['Sorry, Sam, where were we?', 'No, not you, Mum, I was talking to the robot.',
               'Anyway, Priya, as I was saying.', 'Sorry, bad signal in here.'],
         p_pre=0.75, p_post=0.6, wrap=0.1, end=['.'], lower=False, plural_err=False),
    dict(name='hesitant speaker who changes their mind (hedges a lot)',
         pre=['Um, let me think... okay,', 'Er, so, hmm,', 'Hmm. Okay. Yes.', 'Uh, I suppose,',
              'Hmm, what did I want? Oh yes,'],
         post=['I think. Yes.', 'Probably. Yes, that.', 'Yeah, that should do it, I reckon.',
               'Hmm, yes, good.'],
         p_pre=0.7, p_post=0.5, wrap=0.2, end=['.', '...'], lower=False, plural_err=False),
    dict(name='very polite formal native speaker',
         pre=['Excuse me, robot.', 'Pardon the interruption,', 'Good afternoon.',
              'If you would be so good,', 'I do apologise for the bother.'],
         post=['Thank you ever so much.', 'Much obliged.', 'Many thanks for your help.',
               "If it's no trouble."],
         p_pre=0.6, p_post=0.5, wrap=0.55, end=['.'], lower=False, plural_err=False),
    dict(name='impatient foreman (terse, bossy)',
         pre=['Oi!', 'Quick, quick,', 'Hurry up, you lump of tin.', 'Chop chop!',
              "I haven't got all day."],
         post=['Now!', 'Today, please.', 'Snappy!', "And don't dawdle.", 'Faster than last time.'],
         p_pre=0.55, p_post=0.45, wrap=0.05, end=['!', '.'], lower=False, plural_err=False),
    dict(name='remark-adder (small talk before and after)',
         pre=["Lovely weather today, isn't it? Anyway,",
              'You know, I read about robots like you in the paper. So,',
              'Funny story, my cat hates you. Anyway,',
              'Before I forget, your battery light is on. So,',
              'I had the strangest dream last night. Anyhow,'],
         post=['By the way, your wheels squeak.', 'Oh, and nice work yesterday.',
               'Remind me to oil your joints later.', "Isn't technology wonderful?",
               'Anyway, lunch soon.'],
         p_pre=0.9, p_post=0.8, wrap=0.15, end=['.'], lower=False, plural_err=False),
    dict(name='robotics engineer (technical vocabulary)',
         pre=['Test sequence start.', 'Command follows:', 'Okay, odometry reset.',
              'Robot, acknowledge and execute:', 'Logging this trial.'],
         post=['End of command.', 'Report pose when done.', 'Log the final pose.',
               'Confirm completion.'],
         p_pre=0.6, p_post=0.5, wrap=0.1, end=['.'], lower=False, plural_err=False),
    dict(name='teenager (slang, types in lower case)',
         pre=['yo robot,', 'okay so like,', 'bro,', 'ugh, fine.', 'lowkey,'],
         post=['lol', "ngl that's kinda sick", 'cool cool cool', 'whatever', 'no cap'],
         p_pre=0.6, p_post=0.5, wrap=0.15, end=['.', '!', '...'], lower=True, plural_err=False),
]

SETTINGS = [
    dict(name='textile mill',
         remarks=['The looms are loud today.', 'Mind the cotton bales.',
                  "Careful, there's lint everywhere.", "Don't snag the threads."],
         objects=[('spool rack', 'is'), ('dye vats', 'are'), ('bale of cotton', 'is'),
                  ('old loom', 'is')]),
    dict(name='sawmill',
         remarks=['Watch out for the sawdust.', 'The big saw is switched off for now.',
                  'It smells of fresh pine in here.', 'Keep clear of the log carriage.'],
         objects=[('log pile', 'is'), ('sharpening bench', 'is'), ('stack of planks', 'is'),
                  ('sawdust bin', 'is')]),
    dict(name='cheese cellar',
         remarks=["It's chilly down here.", 'Careful with the wheels of cheddar.',
                  'The humidity is high today.', 'Mind the brine puddles.'],
         objects=[('brine tank', 'is'), ('cheese shelves', 'are'), ('wax pot', 'is'),
                  ('tasting table', 'is')]),
    dict(name='circus tent',
         remarks=['The acrobats are rehearsing.', 'Try not to spook the ponies.',
                  'Sawdust and popcorn everywhere, sorry.', 'The clowns have scattered their props.'],
         objects=[('juggling clubs', 'are'), ("ringmaster's podium", 'is'), ('trampoline', 'is'),
                  ('costume trunk', 'is')]),
    dict(name='orchard',
         remarks=['The apples are nearly ripe.', 'Mind the ladders.',
                  'The grass is wet this morning.', 'Watch for fallen pears.'],
         objects=[('apple crates', 'are'), ('wheelbarrow', 'is'), ('cider press', 'is'),
                  ('beehive', 'is')]),
    dict(name='fish market',
         remarks=['The floor is slippery with ice.', 'It smells of mackerel in here.',
                  'The auction starts soon.', 'Mind the crates of crab.'],
         objects=[('ice chest', 'is'), ('scales', 'are'), ('lobster tank', 'is'),
                  ('filleting table', 'is')]),
    dict(name='printing works',
         remarks=['The presses are running the Sunday edition.', 'Watch the ink on the floor.',
                  "It's noisy near the folder.", 'Careful, the paper rolls are heavy.'],
         objects=[('paper stack', 'is'), ('ink drums', 'are'), ('guillotine', 'is'),
                  ('bundling table', 'is')]),
]

# =====================================================================================
# Generator side: units, numbers, pools
# =====================================================================================

G_FACTOR = {'m': 1.0, 'cm': 0.01, 'ft': 0.3048, 'in': 0.0254, 'yd': 0.9144}

G_UNIT_NAMES = {
    'm': {'uk': ('metre', 'metres'), 'us': ('meter', 'meters'), 'abbr': 'm'},
    'cm': {'uk': ('centimetre', 'centimetres'), 'us': ('centimeter', 'centimeters'), 'abbr': 'cm'},
    'ft': {'uk': ('foot', 'feet'), 'us': ('foot', 'feet'), 'abbr': 'ft'},
    'in': {'uk': ('inch', 'inches'), 'us': ('inch', 'inches'), 'abbr': None},
    'yd': {'uk': ('yard', 'yards'), 'us': ('yard', 'yards'), 'abbr': 'yd'},
    'deg': {'uk': ('degree', 'degrees'), 'us': ('degree', 'degrees'), 'abbr': 'deg'},
}

PLAIN_POOL = {
    'm': [0.3, 0.4, 0.5, 0.6, 0.75, 0.8, 1, 1.2, 1.25, 1.5, 1.75, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5],
    'cm': [10, 20, 25, 30, 40, 50, 60, 75, 80, 90, 120, 150, 200, 250, 300],
    'ft': [1, 1.5, 2, 3, 4, 5, 6, 8, 10, 12, 15],
    'in': [6, 8, 10, 12, 18, 24, 30, 36, 48],
    'yd': [0.5, 1, 1.5, 2, 3, 4, 5, 6],
}
LONG_POOL = {
    'm': [6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12],
    'cm': [600, 650, 700, 750, 800, 900],
    'ft': [20, 22, 25, 30, 35, 38],
    'yd': [7, 8, 9, 10, 11, 12, 13],
}
UNIT_W_PLAIN = [('m', 50), ('cm', 11), ('ft', 18), ('in', 8), ('yd', 13)]
UNIT_W_LONG = [('m', 55), ('cm', 10), ('ft', 18), ('yd', 17)]
TURN_ANGLES = [5, 10, 20, 25, 30, 35, 40, 45, 50, 60, 70, 75, 80, 90, 100, 110, 120, 135, 150,
               160, 170]
DIAG_ANGLES = [20, 25, 30, 35, 40, 50, 55, 60, 70]

G_ONES = ('zero one two three four five six seven eight nine ten eleven twelve thirteen '
          'fourteen fifteen sixteen seventeen eighteen nineteen').split()
G_TENS = '_ _ twenty thirty forty fifty sixty seventy eighty ninety'.split()


def wchoice(rng, pairs):
    total = sum(w for _, w in pairs)
    r = rng.random() * total
    acc = 0.0
    for item, w in pairs:
        acc += w
        if r < acc:
            return item
    return pairs[-1][0]


def g_int_words(n, rng):
    if n < 20:
        return G_ONES[n]
    if n < 100:
        t, o = divmod(n, 10)
        if o == 0:
            return G_TENS[t]
        return G_TENS[t] + rng.choice(['-', ' ']) + G_ONES[o]
    h, r = divmod(n, 100)
    head = rng.choice(['a hundred', 'one hundred']) if h == 1 else G_ONES[h] + ' hundred'
    if r == 0:
        return head
    return head + rng.choice([' and ', ' and ', ' ']) + g_int_words(r, rng)


def g_split(v):
    n = int(math.floor(v + 1e-9))
    f = round(v - n, 6)
    return n, f


def g_value_words(v, rng):
    n, f = g_split(v)
    if f == 0:
        return g_int_words(n, rng)
    digits = ('%.6f' % f)[2:].rstrip('0')
    ip = g_int_words(n, rng) if n > 0 else rng.choice(['zero', 'nought', ''])
    pt = (ip + ' point ' if ip else 'point ') + ' '.join(G_ONES[int(c)] for c in digits)
    opts = [pt]
    fr = {0.5: 'a half', 0.25: 'a quarter', 0.75: 'three quarters'}
    if n > 0 and f in fr:
        opts += [ip + ' and ' + fr[f]] * 2
    return rng.choice(opts)


def g_digits(v):
    s = '%.4f' % v
    s = s.rstrip('0').rstrip('.')
    return s


def g_unit_name(u, plural, ctx):
    names = G_UNIT_NAMES[u][ctx.spell]
    if plural and ctx.plural_err and u in ('m', 'cm', 'yd') and ctx.rng.random() < 0.5:
        plural = False
    return names[1] if plural else names[0]


def q_text(q, ctx, adj=False):
    """Word a quantity (value, unit).  adj=True gives '30-degree' style (angles only)."""
    v, u = q
    rng = ctx.rng
    tr = ctx.tr
    n, f = g_split(v)
    is_int = f == 0
    if adj:
        if tr or rng.random() < 0.4:
            return g_value_words(v, rng) + ' degree'
        return g_digits(v) + rng.choice(['-degree', ' degree', '°'])
    styles = []
    if not tr:
        styles.append(('digits', 6))
    styles.append(('words', 4 if not tr else 10))
    if u != 'deg':
        if is_int and n in (2, 3):
            styles.append(('vague', 5))
        if is_int and n == 1:
            styles.append(('article', 3))
        if abs(v - 0.5) < 1e-9 and u in ('m', 'ft', 'yd'):
            styles.append(('half', 4))
        if abs(v - 0.75) < 1e-9 and u == 'm':
            styles.append(('quarters', 2))
        if abs(v - 1.5) < 1e-9 and u in ('m', 'ft', 'yd'):
            styles.append(('a_and_half', 2))
        if not tr and f in (0.5, 0.25, 0.75):
            styles.append(('digitfrac', 1.5))
        if not tr and f == 0.5 and v > 1:
            styles.append(('mixed', 1))
    style = wchoice(rng, styles)
    plural = abs(v - 1) > 1e-9
    if style == 'digits':
        num = g_digits(v)
        abbr = G_UNIT_NAMES[u]['abbr']
        if u == 'deg':
            r = rng.random()
            if r < 0.25:
                return num + '°'
            if r < 0.35:
                return num + ' deg'
            return num + ' ' + g_unit_name(u, plural, ctx)
        if abbr and rng.random() < 0.45:
            return num + (abbr if (u in ('m', 'cm', 'ft') and rng.random() < 0.4) else ' ' + abbr)
        return num + ' ' + g_unit_name(u, plural, ctx)
    if style == 'words':
        return g_value_words(v, rng) + ' ' + g_unit_name(u, plural, ctx)
    if style == 'vague':
        lead = ('a couple of' if rng.random() < 0.75 else 'a couple') if n == 2 else 'a few'
        return lead + ' ' + g_unit_name(u, True, ctx)
    if style == 'article':
        return 'a ' + g_unit_name(u, False, ctx)
    if style == 'half':
        return 'half a ' + g_unit_name(u, False, ctx)
    if style == 'quarters':
        return rng.choice(['three quarters of a ', 'three-quarters of a ']) + g_unit_name(u, False, ctx)
    if style == 'a_and_half':
        return 'a ' + g_unit_name(u, False, ctx) + ' and a half'
    if style == 'digitfrac':
        fr = {0.5: '1/2', 0.25: '1/4', 0.75: '3/4'}[f]
        num = (str(n) + ' ' + fr) if n > 0 else fr
        return num + ' ' + g_unit_name(u, True, ctx)
    if style == 'mixed':
        return str(n) + ' and a half ' + g_unit_name(u, True, ctx)
    raise AssertionError(style)


def pick_dist(rng, long=False):
    if long:
        u = wchoice(rng, UNIT_W_LONG)
        return (rng.choice(LONG_POOL[u]), u)
    u = wchoice(rng, UNIT_W_PLAIN)
    return (rng.choice(PLAIN_POOL[u]), u)


def metres(q):
    return q[0] * G_FACTOR[q[1]]


# =====================================================================================
# Structures
# =====================================================================================

def mv(direction, q=None, amt='said', nodir=False):
    return {'op': 'move', 'dir': direction, 'q': q, 'amt': amt if q is not None or amt != 'said' else 'none',
            'nodir': nodir}


def d_turn(side, ang=None):
    return {'op': 'turn', 'side': side, 'ang': ang}


def d_diag(side, q, ang=None):
    return {'op': 'diag', 'side': side, 'q': q, 'ang': ang}


def local_motion(d):
    """Generator-side local transform (dx, dy, dtheta_deg) of one directive."""
    op = d['op']
    if op == 'move':
        if d['amt'] == 'said':
            D = metres(d['q'])
        elif d['amt'] == 'small':
            D = 0.5
        else:
            D = 1.0
        return {'fwd': (D, 0.0, 0.0), 'back': (-D, 0.0, 0.0), 'left': (0.0, D, 90.0),
                'right': (0.0, -D, -90.0)}[d['dir']]
    if op == 'diag':
        D = metres(d['q'])
        a = 45.0 if d['ang'] is None else float(d['ang'])
        if d['side'] == 'R':
            a = -a
        r = math.radians(a)
        return (D * math.cos(r), D * math.sin(r), a)
    if op == 'turn':
        a = 90.0 if d['ang'] is None else float(d['ang'])
        return (0.0, 0.0, a if d['side'] == 'L' else -a)
    if op == 'around':
        return (0.0, 0.0, 180.0)
    if op == 'slight':
        return (0.0, 0.0, 15.0 if d['side'] == 'L' else -15.0)
    if op == 'stop':
        return (0.0, 0.0, 0.0)
    if op == 'goal':
        x = 0.0 if d['ax'] is None else d['ax'][2] * metres(d['ax'][:2])
        y = 0.0 if d['sd'] is None else d['sd'][2] * metres(d['sd'][:2])
        return (x, y, math.degrees(math.atan2(y, x)))
    raise AssertionError(op)


def mat(dx, dy, th_deg):
    c = math.cos(math.radians(th_deg))
    s = math.sin(math.radians(th_deg))
    return [[c, -s, dx], [s, c, dy], [0.0, 0.0, 1.0]]


def matmul(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def pose_from_structure(st):
    M = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    for d in st['parts']:
        M = matmul(M, mat(*local_motion(d)))
    return (M[0][2], M[1][2], math.degrees(math.atan2(M[1][0], M[0][0])))


def kind_of(st):
    if st.get('abandoned') is not None:
        return 'correction'
    if len(st['parts']) == 2:
        return 'sequence2'
    if len(st['parts']) == 3:
        return 'sequence3'
    d = st['parts'][0]
    op = d['op']
    if op == 'move':
        if d['amt'] == 'small':
            return 'small_move'
        if d['amt'] == 'said' and metres(d['q']) >= 6:
            return 'long_move'
        return {'fwd': 'forward', 'back': 'backward', 'left': 'left', 'right': 'right'}[d['dir']]
    return {'diag': 'diagonal', 'turn': 'turn', 'around': 'turn_around', 'stop': 'stop',
            'goal': 'implicit_goal',
            'slight': 'slight_turn' if d.get('via') == 'turn' else 'side_amount'}[op]


def row_specs():
    specs = []

    def add(kind, sub, n):
        specs.extend([(kind, sub)] * n)
    add('forward', 'dist', 14); add('forward', 'nodist', 2); add('forward', 'nodir', 2)
    add('backward', 'dist', 12); add('backward', 'nodist', 2)
    add('left', 'dist', 12); add('left', 'nodist', 2)
    add('right', 'dist', 12); add('right', 'nodist', 2)
    add('long_move', 'fwd', 9); add('long_move', 'back', 7)
    add('long_move', 'left', 7); add('long_move', 'right', 7)
    add('turn', 'angle', 24); add('turn', 'angle180R', 1); add('turn', 'plain', 3)
    add('diagonal', 'default', 10); add('diagonal', 'angle', 5)
    add('small_move', 'fwd', 9); add('small_move', 'back', 6)
    add('slight_turn', 'L', 8); add('slight_turn', 'R', 7)
    add('side_amount', 'L', 7); add('side_amount', 'R', 8)
    add('correction', '-', 15)
    add('stop', '-', 6)
    add('turn_around', '-', 6)
    add('implicit_goal', 'ahead', 3); add('implicit_goal', 'behind', 3)
    add('implicit_goal', 'left', 2); add('implicit_goal', 'right', 2)
    add('implicit_goal', 'ahead_side', 15); add('implicit_goal', 'behind_side', 10)
    add('sequence2', '-', 40); add('sequence3', '-', 20)
    return specs


def side_r(rng):
    return rng.choice(['L', 'R'])


def turn_r(rng):
    if rng.random() < 0.45:
        return d_turn(side_r(rng))
    return d_turn(side_r(rng), rng.choice(TURN_ANGLES))


SEQ2 = [('turn_go', 8), ('go_turn', 6), ('go_side', 5), ('back_turn', 3), ('around_go', 3),
        ('go_around', 3), ('side_turn', 3), ('diag_turn', 2), ('slight_go', 2), ('turn_back', 2),
        ('go_back', 2), ('turn_side', 2)]
SEQ3 = [('go_turn_go', 5), ('turn_go_turn', 3), ('go_around_go', 2), ('back_turn_go', 2),
        ('go_side_turn', 2), ('go_turn_back', 2), ('turn_go_side', 2), ('diag_turn_go', 1),
        ('slight_go_turn', 1)]


def seq_parts(pat, rng):
    fwd = lambda nd=0.0: mv('fwd', pick_dist(rng), nodir=rng.random() < nd)
    lat = lambda: mv(rng.choice(['left', 'right']), pick_dist(rng))
    back = lambda: mv('back', pick_dist(rng))
    tn = lambda: turn_r(rng)
    ar = lambda: {'op': 'around'}
    dg = lambda: d_diag(side_r(rng), pick_dist(rng))
    sl = lambda: {'op': 'slight', 'side': side_r(rng), 'via': 'turn'}
    table = {
        'turn_go': lambda: [tn(), fwd(0.6)],
        'go_turn': lambda: [fwd(0.3), tn()],
        'go_side': lambda: [fwd(0.2), lat()],
        'back_turn': lambda: [back(), tn()],
        'around_go': lambda: [ar(), fwd(0.5)],
        'go_around': lambda: [fwd(0.2), ar()],
        'side_turn': lambda: [lat(), tn()],
        'diag_turn': lambda: [dg(), tn()],
        'slight_go': lambda: [sl(), fwd(0.5)],
        'turn_back': lambda: [tn(), back()],
        'go_back': lambda: [fwd(0.0), back()],
        'turn_side': lambda: [tn(), lat()],
        'go_turn_go': lambda: [fwd(0.2), tn(), fwd(0.6)],
        'turn_go_turn': lambda: [tn(), fwd(0.6), tn()],
        'go_around_go': lambda: [fwd(0.2), ar(), fwd(0.5)],
        'back_turn_go': lambda: [back(), tn(), fwd(0.6)],
        'go_side_turn': lambda: [fwd(0.2), lat(), tn()],
        'go_turn_back': lambda: [fwd(0.2), tn(), back()],
        'turn_go_side': lambda: [tn(), fwd(0.5), lat()],
        'diag_turn_go': lambda: [dg(), tn(), fwd(0.6)],
        'slight_go_turn': lambda: [sl(), fwd(0.5), tn()],
    }
    return table[pat]()


def make_structure(kind, sub, rng):
    st = {'parts': None, 'abandoned': None, 'sub': sub}
    if kind in ('forward', 'backward', 'left', 'right'):
        dr = {'forward': 'fwd', 'backward': 'back', 'left': 'left', 'right': 'right'}[kind]
        if sub == 'nodist':
            st['parts'] = [mv(dr, None, amt='none')]
        else:
            st['parts'] = [mv(dr, pick_dist(rng), nodir=(sub == 'nodir'))]
    elif kind == 'long_move':
        st['parts'] = [mv(sub, pick_dist(rng, long=True))]
    elif kind == 'turn':
        if sub == 'plain':
            st['parts'] = [d_turn(side_r(rng))]
        elif sub == 'angle180R':
            st['parts'] = [d_turn('R', 180)]
        else:
            st['parts'] = [d_turn(side_r(rng), rng.choice(TURN_ANGLES))]
    elif kind == 'diagonal':
        st['parts'] = [d_diag(side_r(rng), pick_dist(rng),
                              rng.choice(DIAG_ANGLES) if sub == 'angle' else None)]
    elif kind == 'small_move':
        st['parts'] = [mv(sub, None, amt='small')]
    elif kind in ('slight_turn', 'side_amount'):
        st['parts'] = [{'op': 'slight', 'side': sub, 'via': 'turn' if kind == 'slight_turn' else 'side'}]
    elif kind == 'stop':
        st['parts'] = [{'op': 'stop'}]
    elif kind == 'turn_around':
        st['parts'] = [{'op': 'around'}]
    elif kind == 'implicit_goal':
        q1 = pick_dist(rng)
        q2 = pick_dist(rng)
        who = 'me' if rng.random() < 0.55 else 'obj'
        ax = sd = None
        if sub == 'ahead':
            ax = (q1[0], q1[1], 1)
        elif sub == 'behind':
            ax = (q1[0], q1[1], -1)
        elif sub == 'left':
            sd = (q1[0], q1[1], 1)
        elif sub == 'right':
            sd = (q1[0], q1[1], -1)
        else:
            ax = (q1[0], q1[1], 1 if sub == 'ahead_side' else -1)
            sd = (q2[0], q2[1], rng.choice([1, -1]))
        st['parts'] = [{'op': 'goal', 'ax': ax, 'sd': sd, 'who': who}]
    elif kind in ('sequence2', 'sequence3'):
        pats = SEQ2 if kind == 'sequence2' else SEQ3
        for _ in range(100):
            pat = wchoice(rng, pats)
            parts = seq_parts(pat, rng)
            if pat == 'go_back' and metres(parts[1]['q']) >= metres(parts[0]['q']) - 0.25:
                continue
            st['parts'] = parts
            st['sub'] = pat
            x, y, _ = pose_from_structure(st)
            if math.hypot(x, y) <= 12.0:
                break
        else:
            raise AssertionError('no sequence found')
    elif kind == 'correction':
        st['parts'], st['abandoned'] = make_correction(rng)
    else:
        raise AssertionError(kind)
    return st


def make_correction(rng):
    other = {'L': 'R', 'R': 'L', 'left': 'right', 'right': 'left', 'fwd': 'back', 'back': 'fwd'}
    typ = wchoice(rng, [('move', 50), ('turn_angle', 25), ('turn_plain', 8), ('around', 6),
                        ('diag', 11)])
    for _ in range(100):
        if typ == 'move':
            dr = rng.choice(['fwd', 'back', 'left', 'right', 'fwd', 'left', 'right'])
            q = pick_dist(rng)
            fin = mv(dr, q)
            how = rng.choice(['flip', 'amount', 'unit'])
            if how == 'flip':
                ab = mv(other[dr], q)
            elif how == 'amount':
                ab = mv(dr, pick_dist(rng))
            else:
                units = [u for u in ('m', 'ft', 'yd') if u != q[1]]
                ab = mv(dr, (q[0], rng.choice(units)) if q[0] in PLAIN_POOL['ft'] else pick_dist(rng))
            if ab['q'][1] in G_FACTOR and metres(ab['q']) >= 6:
                continue
        elif typ == 'turn_angle':
            side = side_r(rng)
            a = rng.choice(TURN_ANGLES)
            fin = d_turn(side, a)
            ab = d_turn(other[side], a) if rng.random() < 0.5 else d_turn(side, rng.choice(TURN_ANGLES))
        elif typ == 'turn_plain':
            side = side_r(rng)
            fin = d_turn(side)
            ab = d_turn(other[side])
        elif typ == 'around':
            fin = {'op': 'around'}
            ab = d_turn(side_r(rng))
        else:
            side = side_r(rng)
            q = pick_dist(rng)
            fin = d_diag(side, q)
            ab = d_diag(other[side], q)
        if local_motion(ab) != local_motion(fin) and (ab.get('q') is None or metres(ab['q']) < 6):
            return [fin], ab
    raise AssertionError('no correction')


# =====================================================================================
# Wording (generator side)
# =====================================================================================

class Ctx:
    def __init__(self, rng, tr, spell, plural_err, setting, in_seq=False):
        self.rng = rng
        self.tr = tr
        self.spell = spell
        self.plural_err = plural_err
        self.setting = setting
        self.in_seq = in_seq


# Templates: a leading '*' marks a template that does not start with a verb (no wrap allowed).
T_FWD = ['move forward {q}', 'go forward {q}', 'go {q} forward', 'drive forward {q}',
         'drive {q} forwards', 'roll ahead {q}', 'head straight on for {q}',
         'go straight ahead for {q}', 'advance {q}', 'move ahead by {q}', 'travel {q} forward',
         '*forward {q}', '*{q} forward', '*{q} straight ahead', 'push on {q} ahead',
         'carry on forward for {q}', 'keep going forward for {q}', 'translate forward {q}',
         'scoot forward {q}', 'trundle forward {q}', 'move {q} forwards', 'roll {q} straight ahead',
         'advance straight ahead by {q}', 'go on ahead {q}']
T_FWD_NODIST = ['move forward', 'go forward', 'drive on ahead', 'roll forwards', 'go straight ahead',
                'head forward', 'move ahead', 'advance forward', 'keep going straight on']
T_NODIR = ['move {q}', 'go {q}', 'travel {q}', 'drive {q}', 'roll {q}', 'cover {q}']
T_NODIR_SEQ = ['go {q}', 'move {q}', 'drive {q}', 'travel {q}', 'carry on for {q}',
               'keep going for {q}', 'roll {q}', 'do {q}', '*{q}', 'cover {q}', 'go on for {q}']
T_BACK = ['move back {q}', 'go back {q}', 'back up {q}', 'reverse {q}', 'go backwards {q}',
          'move {q} backwards', 'reverse by {q}', 'back off {q}', 'retreat {q}', 'roll back {q}',
          'drive {q} in reverse', 'move backward {q}', 'back away {q}', '*{q} backwards',
          '*{q} back', 'reverse {q} without turning', 'back up by {q}', 'go {q} back',
          'roll backwards {q}', 'scoot back {q}']
T_BACK_NODIST = ['back up', 'go backwards', 'reverse', 'move back', 'roll backwards', 'back away',
                 'go back', 'reverse without turning']
T_LAT = ['move {q} to the {s}', 'go {s} {q}', 'head {s} for {q}', 'go {q} to your {s}',
         'move {s} {q}', 'drive {q} {s}', 'travel {q} to the {s}', 'shift {q} to the {s}',
         'go {q} {s}wards', '*{s} {q}', '*{q} to the {s}', 'make your way {q} to the {s}',
         'head over to your {s}, {q}', 'go {q} over to the {s}', 'slide over {q} to the {s}',
         'move to your {s} by {q}', 'step {q} to the {s}', 'roll {q} to your {s}',
         'take yourself {q} to the {s}', 'cross {q} to the {s}']
T_LAT_NODIST = ['go {s}', 'move to the {s}', 'head {s}', 'move over to your {s}', 'go to your {s}',
                'drive {s}', 'roll to the {s}']
T_DIAG = ['go {f}-{s} {q}', 'move diagonally {s} {q}', 'go diagonally forward and to the {s} for {q}',
          'head diagonally to the front {s}, {q}', 'cut across diagonally to your {s} for {q}',
          'take a diagonal {q} to the front {s}', 'move {q} diagonally, forward and {s}',
          'go {q} on the diagonal towards the front {s}', 'drift diagonally ahead and {s}, {q}',
          'move {f}-{s} by {q}', '*{q} diagonally {f}-{s}', 'travel diagonally {f} {s} for {q}']
T_DIAG_ANG = ['move {q} at {a} to your {s}', 'head {a} {s} of straight ahead for {q}',
              'go {q} diagonally {s}, {a} off straight ahead',
              'travel {q} on a line {a} to the {s} of dead ahead',
              'drive {q} at an angle of {a} to your {s}',
              'go diagonally at {a} towards the {s}, {q}',
              'set off at {a} to the {s} of straight ahead and cover {q}',
              'move diagonally {s} at {aa} angle for {q}']
T_TURN_ANG = ['turn {s} {a}', 'turn {a} to the {s}', 'rotate {a} {cw}', 'rotate {s} by {a}',
              'turn to your {s} by {a}', 'swivel {a} to the {s}', 'pivot {s} {a}', 'spin {a} {s}',
              'yaw {s} {a}', 'give me {aa} turn to the {s}', 'do {aa} turn {cw}',
              'turn {cw} {a}', 'rotate on the spot, {a} to the {s}', 'turn {s}, about {a}',
              'make {aa} {s} turn', 'rotate {cw} by {a}', 'turn {a} {cw}',
              'swing {s} by {a}', 'pivot {a} {cw} on the spot']
T_TURN_PLAIN = ['turn {s}', 'turn to the {s}', 'turn to your {s}', 'face {s}', 'face your {s}',
                'rotate to the {s}', 'make a {s} turn', 'do a {s} turn', 'swing {s}',
                'pivot to your {s}', 'turn {s} on the spot', 'rotate {cw}']
T_SLIGHT = ['turn slightly {s}', 'turn a bit to the {s}', 'rotate a little to the {s}',
            'turn just a touch {s}', 'veer a little {s}', 'turn {s} a tad',
            'swivel a smidge to the {s}', 'pivot ever so slightly {s}', 'turn a hair to your {s}',
            'rotate {s} a fraction', 'turn a little bit {s}', 'rotate slightly {cw}',
            'turn your nose a touch to the {s}', 'veer slightly to your {s}']
T_SIDE_AMT = ['shift a smidge to the {s}', 'move a bit to the {s}', 'scoot over a little to the {s}',
              'edge a little {s}', 'slide slightly {s}', 'go a touch to the {s}',
              'step a bit to your {s}', 'nudge over to the {s} a tad', 'shuffle a little {s}',
              'sidle a bit to the {s}', 'lean a little to your {s}', 'drift slightly {s}',
              '*a bit more to the {s}', '*just a tad {s}', 'ease a little to the {s}',
              'squeeze over a smidge to your {s}']
T_SMALL_F = ['move forward a little', 'go a bit further ahead', 'creep forward a touch',
             'edge ahead slightly', 'nudge forward a smidge', 'roll forward just a bit',
             '*a bit further forward', 'scoot forward a tad', 'move up a little bit',
             'ease forward a fraction', 'go forward ever so slightly', '*just a touch further ahead']
T_SMALL_B = ['back up a little', 'reverse a bit', 'go back a tad', 'scoot back just a bit',
             'move back slightly', 'ease backwards a touch', 'back off a smidge',
             'roll back a fraction', '*a little bit backwards']
T_AROUND = ['turn around', 'turn round', 'do a u-turn', 'make a U-turn', 'spin around', 'about-face',
            'turn to face the other way', 'face the opposite direction', 'turn yourself around',
            'flip around', 'swing round', 'spin round on the spot']
T_STOP = ['stop', 'stop there', 'halt', 'freeze', 'stay put', 'stay where you are',
          'hold your position', "don't move", 'do not move', 'stand still', 'stop moving',
          'hold it', 'stay exactly where you are', 'keep still', "don't budge",
          'remain where you are', '*stop, stop, stop', 'hold still']

G_OFF = {
    'ahead': ['{q} ahead', '{q} ahead of you', '{q} in front of you', '{q} straight ahead',
              '{q} out in front', 'in front of you by {q}', '{q} forward of you'],
    'behind': ['{q} behind you', '{q} behind', '{q} to your rear', 'behind you by {q}',
               '{q} back from you', '{q} behind your back'],
    'left': ['{q} to your left', '{q} to the left', '{q} on your left', '{q} off to your left',
             '{q} left of you', '{q} to your left-hand side', 'to your left by {q}',
             'on your left, {q} away'],
    'right': ['{q} to your right', '{q} to the right', '{q} on your right', '{q} off to your right',
              '{q} right of you', '{q} to your right-hand side', 'to your right by {q}',
              'on your right, {q} away'],
}
G_GOAL1_ME = ["I'm {P}", "I'm standing {P}, come to me", "come to me, I'm {P}", "you'll find me {P}",
              'meet me {P}', 'I am {P}, over here', "I'm sitting {P}, come over",
              "over here, I'm {P}", "I'm waiting for you {P}", "I'm just {P}, come and join me",
              'my voice is coming from {P}']
G_GOAL1_OBJ = ['the {obj} {is} {P}, go there', 'the {obj} {is} {P}', 'the {obj} {is} about {P}; head there',
               "you'll find the {obj} {P}", 'drive up to the {obj}, which {is} {P}',
               'the {obj} {is} {P}, go and wait by {it}']
G_GOAL2_ME = ["I'm {P1} and {P2}", "I'm standing {P1} and {P2}, come to me",
              "come find me: I'm {P1}, {P2}", 'meet me {P1} and {P2}', 'I am roughly {P1} and {P2}',
              "over here! I'm {P1} and {P2}", "I'm waiting {P1} and {P2}",
              "get yourself over to me, I'm {P1} and {P2}", 'my spot is {P1}, {P2}',
              "I'm {P1}, and {P2}, so come to me", "you'll find me {P1} and {P2}",
              'I am sitting {P1} and {P2}; come here']
G_GOAL2_OBJ = ['the {obj} {is} {P1} and {P2}, go there', "you'll find the {obj} {P1} and {P2}",
               "head for the {obj}; {its} {P1} and {P2}", 'the {obj} {is} located {P1} and {P2}',
               'the {obj} {is} about {P1} and {P2}; park next to {it}',
               'drive over to the {obj}, which {is} {P1} and {P2}']


USAGE = {}


def pick_balanced(rng, options):
    """Choose among the least-used options so far (ties broken by rng): more variety."""
    counts = [USAGE.get(o, 0) for o in options]
    low = min(counts)
    cands = [o for o, c in zip(options, counts) if c == low]
    o = rng.choice(cands)
    USAGE[o] = USAGE.get(o, 0) + 1
    return o


def pick_t(rng, templates):
    t = pick_balanced(rng, templates)
    vi = not t.startswith('*')
    return t.lstrip('*'), vi


def with_article(s):
    if s.startswith('a '):
        return s
    an = re.match(r'(eigh|eleven|8|11(?!\d)|18(?!\d))', s)
    return ('an ' if an else 'a ') + s


def cw_word(side, rng):
    if side == 'R':
        return 'clockwise'
    return rng.choice(['anticlockwise', 'counterclockwise', 'counter-clockwise', 'anti-clockwise'])


def fill(t, ctx, **kw):
    out = t
    for k, v in kw.items():
        if '{' + k + '}' in out:
            out = out.replace('{' + k + '}', v() if callable(v) else v)
    if '{' in out:
        raise AssertionError('unfilled ' + out)
    return out


def word_part(d, ctx, pos=0, after_turn=False):
    """Word one directive.  Returns (text, verb_initial)."""
    rng = ctx.rng
    op = d['op']
    sw = lambda side: 'left' if side in ('L', 'left') else 'right'
    if op == 'move':
        q = (lambda: q_text(d['q'], ctx)) if d['q'] is not None else None
        if d['amt'] == 'small':
            t, vi = pick_t(rng, T_SMALL_F if d['dir'] == 'fwd' else T_SMALL_B)
            return fill(t, ctx), vi
        if d['dir'] == 'fwd':
            if d['amt'] == 'none':
                t, vi = pick_t(rng, T_FWD_NODIST)
            elif d['nodir']:
                t, vi = pick_t(rng, T_NODIR_SEQ if (ctx.in_seq and pos > 0) else T_NODIR)
            else:
                t, vi = pick_t(rng, T_FWD)
            return fill(t, ctx, q=q), vi
        if d['dir'] == 'back':
            t, vi = pick_t(rng, T_BACK_NODIST if d['amt'] == 'none' else T_BACK)
            return fill(t, ctx, q=q), vi
        t, vi = pick_t(rng, T_LAT_NODIST if d['amt'] == 'none' else T_LAT)
        return fill(t, ctx, q=q, s=sw(d['dir'])), vi
    if op == 'diag':
        if d['ang'] is None:
            t, vi = pick_t(rng, T_DIAG)
            return fill(t, ctx, q=lambda: q_text(d['q'], ctx), s=sw(d['side']),
                        f=lambda: rng.choice(['forward', 'front', 'forward'])), vi
        t, vi = pick_t(rng, T_DIAG_ANG)
        aa = with_article(q_text((d['ang'], 'deg'), ctx, adj=True))
        return fill(t, ctx, q=lambda: q_text(d['q'], ctx), s=sw(d['side']),
                    a=lambda: q_text((d['ang'], 'deg'), ctx), aa=aa), vi
    if op == 'turn':
        if d['ang'] is None:
            t, vi = pick_t(rng, T_TURN_PLAIN)
        else:
            t, vi = pick_t(rng, T_TURN_ANG)
        aa = with_article(q_text((d['ang'], 'deg'), ctx, adj=True)) if d['ang'] is not None else ''
        txt = fill(t, ctx, s=sw(d['side']), cw=lambda: cw_word(d['side'], rng),
                   a=lambda: q_text((d['ang'], 'deg'), ctx), aa=aa)
        return txt, vi
    if op == 'around':
        t, vi = pick_t(rng, T_AROUND)
        return t, vi
    if op == 'slight':
        t, vi = pick_t(rng, T_SLIGHT if d['via'] == 'turn' else T_SIDE_AMT)
        return fill(t, ctx, s=sw(d['side']), cw=lambda: cw_word(d['side'], rng)), vi
    if op == 'stop':
        t, vi = pick_t(rng, T_STOP)
        return t, vi
    if op == 'goal':
        two = d['ax'] is not None and d['sd'] is not None
        if two:
            t = pick_balanced(rng, G_GOAL2_ME if d['who'] == 'me' else G_GOAL2_OBJ)
        else:
            t = pick_balanced(rng, G_GOAL1_ME if d['who'] == 'me' else G_GOAL1_OBJ)
        hedge_ok = 'roughly {P' not in t and 'about {P' not in t

        def off(axis, qq):
            offs = G_OFF[axis] if hedge_ok else [o for o in G_OFF[axis] if o.startswith('{q}')]
            tpl = pick_balanced(rng, offs)
            qt = q_text(qq, ctx)
            if hedge_ok and rng.random() < 0.2 and tpl.startswith('{q}'):
                qt = rng.choice(['about ', 'roughly ', 'maybe ']) + qt
            return tpl.replace('{q}', qt)
        obj, is_ = rng.choice(ctx.setting['objects'])
        parts = []
        if d['ax'] is not None:
            parts.append(off('ahead' if d['ax'][2] > 0 else 'behind', d['ax'][:2]))
        if d['sd'] is not None:
            parts.append(off('left' if d['sd'][2] > 0 else 'right', d['sd'][:2]))
        if two and rng.random() < 0.4:
            parts.reverse()
        if not two:
            txt = t.replace('{P}', parts[0])
        else:
            txt = t.replace('{P1}', parts[0]).replace('{P2}', parts[1])
        txt = txt.replace('{obj}', obj).replace('{is}', is_)
        txt = txt.replace('{it}', 'it' if is_ == 'is' else 'them')
        txt = txt.replace('{its}', "it's" if is_ == 'is' else "they're")
        vi = txt.split()[0] in ('come', 'meet', 'get', 'head', 'drive')
        return txt, vi
    raise AssertionError(op)


CONN2 = [(['', ', then '], 5), (['', ' and then '], 4), (['', ' and '], 4), (['', ', and after that '], 2),
         (['', '. Then '], 2), (['first ', ', then '], 3), (['', '; next, '], 1), (['', ' — then '], 1),
         (['', ", and when you've done that, "], 1), (['', '. After that, '], 2),
         (['', ' and, once that is done, '], 1), (['first ', ' and then '], 1), (['', ', and immediately '], 1)]
CONN3 = [(['', ', then ', ', then '], 3), (['first ', ', then ', ', and finally '], 3),
         (['', ', ', ', and then '], 2), (['', '. Next, ', '. Finally, '], 2),
         (['', ', after that ', ', and to finish '], 1), (['', ' and ', ', then '], 2),
         (['first ', '; second, ', '; third, '], 1), (['', ', then ', ' and '], 2),
         (['', ' and then ', ', and lastly '], 1)]

MARK_MID = [' — no, wait,', ', no wait,', '. Sorry, I meant', '... actually, no.', ', no no no,',
            '. Scratch that,', ' — hmm, on reflection,', ', or rather,', '. Correction:', ', I mean,',
            '. Wait, I got that wrong.', '. No, my mistake.', '? Ugh, no.',
            ". Hang on, that's not what I want.", '. Let me rephrase:', '. Oops, sorry.',
            ' — nope, change of plan:', '. Forget that.', '. Hmm, no, better idea:',
            ". Actually, I've changed my mind:", '. Cancel that,', '... no, silly me,']
MARK_PRE = [('I was going to say', ', but actually'), ('my first thought was to', ', but no,'),
            ('I nearly said', '; what I really want is:'), ('hmm, so', '... no, hold on, I mean')]

WRAPS = [('please', ''), ('', ', please'), ('could you', '?'), ('can you', '?'), ('I need you to', ''),
         ("I'd like you to", ''), ('would you', '?'), ('just', ''), ('kindly', ''), ('you should', ''),
         ('try and', ''), ('now', '')]


def word_core(st, ctx):
    """Returns (segments, verb_initial, single_sentence).  segments: list of [text, role]."""
    rng = ctx.rng
    parts = st['parts']
    if st['abandoned'] is not None:
        ab, _ = word_part(st['abandoned'], ctx)
        fin, _ = word_part(parts[0], ctx)
        if rng.random() < 0.2:
            a, b = rng.choice(MARK_PRE)
            segs = [[a, 'marker'], [ab, 'abandoned'], [b, 'marker'], [fin, 'part0']]
        else:
            segs = [[ab, 'abandoned'], [rng.choice(MARK_MID).strip(), 'marker'], [fin, 'part0']]
        if rng.random() < 0.3:
            segs.append(['instead', 'marker'])
        return segs, False, False
    if len(parts) == 1:
        t, vi = word_part(parts[0], ctx)
        return [[t, 'part0']], vi, True
    ctx.in_seq = True
    texts = []
    vis = []
    for k, d in enumerate(parts):
        t, vi = word_part(d, ctx, pos=k, after_turn=(k > 0 and parts[k - 1]['op'] == 'turn'))
        texts.append(t)
        vis.append(vi)
    ctx.in_seq = False
    for _ in range(50):
        conns = wchoice(rng, CONN2 if len(parts) == 2 else CONN3)
        # 'first ...' needs a verb-initial first part; every later part needs to be verb-initial
        # unless the connector is a plain comma list
        if conns[0] and not vis[0]:
            continue
        if not all(vis[1:]) and any(c.strip() in ('and', 'and then') for c in conns[1:]):
            continue
        break
    segs = []
    if conns[0]:
        segs.append([conns[0].strip(), 'conn'])
        vis[0] = False
    for k, t in enumerate(texts):
        if k > 0:
            segs.append([conns[k].strip() if not conns[k].startswith((',', '.', ';')) else conns[k].rstrip(), 'conn'])
        segs.append([t, 'part%d' % k])
    single = not any('.' in c for c in conns)
    return segs, vis[0], single


def cap_first(s):
    for i, ch in enumerate(s):
        if ch.isalpha():
            return s[:i] + ch.upper() + s[i + 1:]
        if ch.isdigit():
            return s
    return s


def join_segs(segs):
    out = ''
    for seg in segs:
        text = seg[0]
        if not text:
            continue
        sep = '' if (out == '' or text[0] in ',.;:!?') else ' '
        out += sep + text
    return out


def assemble(segs, lower=False):
    """Capitalise sentence starts (or lower-case everything) in place, then join."""
    out = ''
    for seg in segs:
        text = seg[0]
        if not text:
            continue
        if lower:
            text = text.lower()
        elif out == '' or out.rstrip()[-1] in '.!?':
            text = cap_first(text)
        seg[0] = text
        out = join_segs([[out, 'x'], [text, 'x']])
    return join_segs(segs)


def transcript_text(s):
    s = s.lower().replace("'", '').replace('\u2019', '')
    s = re.sub(r'[^a-z]+', ' ', s)
    return ' '.join(s.split())


def frame_row(core_segs, vi, single, speaker, setting, ctx):
    rng = ctx.rng
    segs = []
    pre_sp = rng.random() < speaker['p_pre']
    post_sp = rng.random() < speaker['p_post']
    set_r = rng.random()
    set_pre = set_r < 0.2
    set_post = 0.2 <= set_r < 0.38
    if set_pre:
        segs.append([rng.choice(setting['remarks']), 'frame'])
    if pre_sp:
        segs.append([rng.choice(speaker['pre']), 'frame'])
    wrap = None
    if vi and single and rng.random() < speaker['wrap']:
        wrap = rng.choice(WRAPS)
    if wrap and wrap[0]:
        segs.append([wrap[0], 'frame'])
    segs.extend(core_segs)
    end = rng.choice(speaker['end'])
    if wrap and wrap[1]:
        if wrap[1] == '?':
            end = '?'
        else:
            segs.append([wrap[1], 'frame'])
    posts = []
    if post_sp:
        posts.append([rng.choice(speaker['post']), 'frame'])
    if set_post:
        posts.append([rng.choice(setting['remarks']), 'frame'])
    if len(posts) == 2 and rng.random() < 0.5:
        posts.reverse()
    if posts and end == '' and not speaker['lower']:
        end = '.'
    if end:
        segs.append([end, 'punct'])
    segs.extend(posts)
    return segs


# =====================================================================================
# Mishearings and typos (generator side)
# =====================================================================================

G_MISHEAR = {'right': ['write', 'rite'], 'forward': ['foreword'], 'forwards': ['forewords'],
             'turn': ['tern'], 'feet': ['feat'], 'straight': ['strait'], 'ahead': ['a head'],
             'around': ['a round'], 'degrees': ['decrees'], 'backwards': ['back words']}
G_MISHEAR_NUM = {'two': ['to', 'too'], 'four': ['for', 'fore'], 'eight': ['ate'], 'one': ['won']}
G_UNIT_WORDS = ['metre', 'metres', 'meter', 'meters', 'centimetre', 'centimetres', 'centimeter',
                'centimeters', 'foot', 'feet', 'inch', 'inches', 'yard', 'yards', 'degree', 'degrees']
G_NUMBERISH = set(G_ONES + G_TENS[2:] + ['hundred', 'and', 'point', 'a'])

G_TYPOS = {'forward': ['forwrd', 'foward', 'froward', 'forwad'], 'forwards': ['forwrads', 'fowards'],
           'right': ['rigth', 'rihgt', 'rgiht'], 'left': ['lfet', 'letf', 'lefft'],
           'turn': ['trun', 'tunr', 'turm'], 'back': ['bakc', 'bcak'],
           'backwards': ['backwrds', 'bakcwards'], 'backward': ['backwrd'],
           'rotate': ['roatte', 'rotae', 'rotat'], 'around': ['aroudn', 'arund', 'arond'],
           'ahead': ['ahaed', 'ahed'], 'behind': ['behnid', 'bheind'],
           'diagonally': ['diagonaly', 'diagnoally'], 'move': ['mvoe', 'moev'],
           'reverse': ['revrse', 'revesre'], 'clockwise': ['clcokwise', 'clockwsie']}


def mishear_candidates(text):
    toks = text.split(' ')
    cands = []
    for i, t in enumerate(toks):
        if t in G_MISHEAR:
            for r in G_MISHEAR[t]:
                cands.append((i, r))
        if t in G_MISHEAR_NUM and i + 1 < len(toks) and toks[i + 1] in G_UNIT_WORDS:
            if i == 0 or toks[i - 1] not in G_NUMBERISH:
                for r in G_MISHEAR_NUM[t]:
                    cands.append((i, r))
    return cands


def typo_candidates(text):
    cands = []
    for m in re.finditer(r"[A-Za-z]+", text):
        w = m.group(0)
        if w.lower() in G_TYPOS:
            for r in G_TYPOS[w.lower()]:
                if w[0].isupper():
                    r = r[0].upper() + r[1:]
                cands.append((m.start(), m.end(), r))
    return cands


# =====================================================================================
# Independent parser (pose (b)); own tables
# =====================================================================================

P_ONES = {'zero': 0, 'nought': 0, 'one': 1, 'two': 2, 'three': 3, 'four': 4, 'five': 5, 'six': 6,
          'seven': 7, 'eight': 8, 'nine': 9, 'ten': 10, 'eleven': 11, 'twelve': 12, 'thirteen': 13,
          'fourteen': 14, 'fifteen': 15, 'sixteen': 16, 'seventeen': 17, 'eighteen': 18,
          'nineteen': 19}
P_TENS = {'twenty': 20, 'thirty': 30, 'forty': 40, 'fifty': 50, 'sixty': 60, 'seventy': 70,
          'eighty': 80, 'ninety': 90}
P_DIST_UNIT = {'m': 1.0, 'metre': 1.0, 'metres': 1.0, 'meter': 1.0, 'meters': 1.0,
               'cm': 0.01, 'centimetre': 0.01, 'centimetres': 0.01, 'centimeter': 0.01,
               'centimeters': 0.01, 'ft': 0.3048, 'foot': 0.3048, 'feet': 0.3048,
               'inch': 0.0254, 'inches': 0.0254, 'yard': 0.9144, 'yards': 0.9144, 'yd': 0.9144,
               'yds': 0.9144}
P_ANGLE_UNIT = {'degree': 1.0, 'degrees': 1.0, 'deg': 1.0, '°': 1.0}
P_ANY_UNIT = dict(P_DIST_UNIT, **P_ANGLE_UNIT)

P_FWD = {'forward', 'forwards', 'ahead', 'front', 'straight', 'onward', 'onwards', 'advance'}
P_BACK = {'back', 'backward', 'backwards', 'reverse', 'retreat', 'behind', 'rear'}
P_LEFTW = {'left', 'leftward', 'leftwards', 'anticlockwise', 'counterclockwise'}
P_RIGHTW = {'right', 'rightward', 'rightwards'}
P_TURNV = {'turn', 'rotate', 'swivel', 'pivot', 'veer', 'yaw', 'spin', 'swing', 'face'}
P_SMALL = {'slightly', 'bit', 'little', 'touch', 'tad', 'smidge', 'hair', 'fraction', 'marginally'}
P_STOPW = {'stop', 'halt', 'freeze', 'stay', 'hold', 'still', 'remain', 'budge'}
P_DIAGW = {'diagonal', 'diagonally'}
P_LOCW = {"i'm", 'im', 'am', 'is', 'are', "it's", 'its', "they're", 'theyre', 'meet', 'find'}

P_MISHEAR = {'write': 'right', 'rite': 'right', 'wright': 'right', 'foreword': 'forward',
             'forewords': 'forwards', 'tern': 'turn', 'feat': 'feet', 'strait': 'straight',
             'decrees': 'degrees'}
P_MISHEAR_PAIRS = [(('a', 'head'), 'ahead'), (('a', 'round'), 'around'), (('back', 'words'), 'backwards')]
P_MISHEAR_NUMS = {'to': 'two', 'too': 'two', 'for': 'four', 'fore': 'four', 'ate': 'eight', 'won': 'one'}
P_TYPO = {'forwrd': 'forward', 'foward': 'forward', 'froward': 'forward', 'forwad': 'forward',
          'forwrads': 'forwards', 'fowards': 'forwards', 'rigth': 'right', 'rihgt': 'right',
          'rgiht': 'right', 'lfet': 'left', 'letf': 'left', 'lefft': 'left', 'trun': 'turn',
          'tunr': 'turn', 'turm': 'turn', 'bakc': 'back', 'bcak': 'back', 'backwrds': 'backwards',
          'bakcwards': 'backwards', 'backwrd': 'backward', 'roatte': 'rotate', 'rotae': 'rotate',
          'rotat': 'rotate', 'aroudn': 'around', 'arund': 'around', 'arond': 'around',
          'ahaed': 'ahead', 'ahed': 'ahead', 'behnid': 'behind', 'bheind': 'behind',
          'diagonaly': 'diagonally', 'diagnoally': 'diagonally', 'mvoe': 'move', 'moev': 'move',
          'revrse': 'reverse', 'revesre': 'reverse', 'clcokwise': 'clockwise',
          'clockwsie': 'clockwise'}

P_TOKEN_RE = re.compile(r"\d+(?:\.\d+)?|[a-z]+(?:'[a-z]+)*|[°/]")


def p_tokens(text):
    return P_TOKEN_RE.findall(text.lower().replace('\u2019', "'"))


def p_is_numtok(t):
    return t is not None and (t[0].isdigit() or t in P_ONES or t in P_TENS or t == 'hundred')


def p_normalise(text):
    toks = [P_TYPO.get(t, t) for t in p_tokens(text)]
    toks = [P_MISHEAR.get(t, t) for t in toks]
    out = []
    i = 0
    while i < len(toks):
        for pair, rep in P_MISHEAR_PAIRS:
            if tuple(toks[i:i + 2]) == pair:
                out.append(rep)
                i += 2
                break
        else:
            out.append(toks[i])
            i += 1
    for i, t in enumerate(out):
        if t in P_MISHEAR_NUMS and i + 1 < len(out) and out[i + 1] in P_ANY_UNIT:
            prev = out[i - 1] if i > 0 else None
            if not p_is_numtok(prev) and prev not in ('and', 'point'):
                out[i] = P_MISHEAR_NUMS[t]
    return out


def p_number(T, i):
    """Parse a number expression starting at T[i]; returns (value, next_index) or None."""
    n = len(T)

    def at(k):
        return T[k] if 0 <= k < n else None
    t = at(i)
    if t is None:
        return None
    if t in ('a', 'an'):
        if at(i + 1) == 'couple':
            return (2.0, i + 3 if at(i + 2) == 'of' else i + 2)
        if at(i + 1) == 'few':
            return (3.0, i + 2)
        if at(i + 1) == 'quarter' and at(i + 2) == 'of' and at(i + 3) in ('a', 'an'):
            return (0.25, i + 4)
        if at(i + 1) == 'hundred':
            return p_words(T, i)
        if at(i + 1) in P_ANY_UNIT:
            return (1.0, i + 1)
        return None
    if t == 'couple':
        return (2.0, i + 2 if at(i + 1) == 'of' else i + 1)
    if t == 'half' and at(i + 1) in ('a', 'an'):
        return (0.5, i + 2)
    if t == 'point' and at(i + 1) in P_ONES and P_ONES[at(i + 1)] < 10:
        return p_point(T, i + 1, 0.0)
    if t[0].isdigit():
        v = float(t)
        j = i + 1
        if at(j) == '/' and at(j + 1) and at(j + 1)[0].isdigit():
            return (v / float(at(j + 1)), j + 2)
        if at(j) and at(j)[0].isdigit() and at(j + 1) == '/' and at(j + 2) and at(j + 2)[0].isdigit():
            return (v + float(at(j)) / float(at(j + 2)), j + 3)
        if at(j) == 'and' and at(j + 1) == 'a' and at(j + 2) == 'half':
            return (v + 0.5, j + 3)
        return (v, j)
    if t in P_ONES or t in P_TENS:
        return p_words(T, i)
    return None


def p_point(T, j, base):
    digs = ''
    while j < len(T) and T[j] in P_ONES and P_ONES[T[j]] < 10:
        digs += str(P_ONES[T[j]])
        j += 1
    return (base + float('0.' + digs), j)


def p_words(T, i):
    n = len(T)

    def at(k):
        return T[k] if 0 <= k < n else None
    j = i
    v = 0
    if at(j + 1) == 'hundred' and (at(j) in ('a', 'one') or (at(j) in P_ONES and P_ONES[at(j)] < 10)):
        v = 100 * (1 if at(j) == 'a' else P_ONES[at(j)])
        j += 2
        if at(j) == 'and' and (at(j + 1) in P_ONES or at(j + 1) in P_TENS):
            j += 1
    if at(j) in P_TENS:
        v += P_TENS[at(j)]
        j += 1
        if at(j) in P_ONES and 1 <= P_ONES[at(j)] <= 9:
            v += P_ONES[at(j)]
            j += 1
    elif at(j) in P_ONES:
        v += P_ONES[at(j)]
        j += 1
    if j == i:
        return None
    v = float(v)
    if at(j) == 'point' and at(j + 1) in P_ONES and P_ONES[at(j + 1)] < 10:
        return p_point(T, j + 1, v)
    if at(j) == 'and' and at(j + 1) == 'a' and at(j + 2) in ('half', 'quarter'):
        return (v + (0.5 if at(j + 2) == 'half' else 0.25), j + 3)
    if at(j) == 'and' and at(j + 1) == 'three' and at(j + 2) == 'quarters':
        return (v + 0.75, j + 3)
    if at(j) == 'quarters' and at(j + 1) == 'of' and at(j + 2) in ('a', 'an'):
        return (v / 4.0, j + 3)
    return (v, j)


def p_measures(T):
    """All (type, value, start, end) measurements; type 'd' (metres) or 'a' (degrees).
    Also returns a list of problems (number without unit, unit without number)."""
    out = []
    problems = []
    i = 0
    while i < len(T):
        r = p_number(T, i)
        if r is not None:
            v, j = r
            u = T[j] if j < len(T) else None
            if u in P_ANY_UNIT:
                if u in P_DIST_UNIT:
                    val = v * P_DIST_UNIT[u]
                    typ = 'd'
                else:
                    val = v
                    typ = 'a'
                k = j + 1
                if T[k:k + 3] == ['and', 'a', 'half']:
                    val += 0.5 * (P_DIST_UNIT[u] if typ == 'd' else 1.0)
                    k += 3
                out.append((typ, val, i, k))
                i = k
                continue
            problems.append('number without unit at %r' % ' '.join(T[i:j + 1]))
            i = j
            continue
        if T[i] in P_ANY_UNIT:
            problems.append('unit without number: %r' % T[i])
        if T[i] in ('half', 'quarter', 'quarters', 'couple', 'few', 'dozen') or T[i][0].isdigit():
            problems.append('stray number word %r' % T[i])
        i += 1
    return out, problems


def p_sides(T):
    out = []
    for i, t in enumerate(T):
        if t in P_LEFTW:
            out.append('L')
        elif t in P_RIGHTW:
            out.append('R')
        elif t == 'clockwise':
            out.append('L' if i > 0 and T[i - 1] in ('counter', 'anti') else 'R')
    return out


def p_axis_words(T):
    ax = []
    for i, t in enumerate(T):
        a = None
        if t in P_FWD:
            a = 'x+'
        elif t in P_BACK:
            a = 'x-'
        elif t in P_LEFTW:
            a = 'y+'
        elif t in P_RIGHTW:
            a = 'y-'
        if a is not None and (not ax or ax[-1] != a):
            ax.append(a)
    return ax


def p_parse_part(text):
    """Parse one part's wording -> (kind_hint, (dx, dy, dtheta_deg), info)."""
    T = p_normalise(text)
    meas, probs = p_measures(T)
    if probs:
        fail('parser: %s in %r' % (probs, text))
    dists = [m[1] for m in meas if m[0] == 'd']
    angs = [m[1] for m in meas if m[0] == 'a']
    has = lambda S: any(t in S for t in T)
    sides = p_sides(T)
    uniq = []
    for s in sides:
        if s not in uniq:
            uniq.append(s)
    if len(uniq) > 1:
        fail('parser: contradicting sides in %r' % text)
    side = uniq[0] if uniq else None
    sgn = 1.0 if side == 'L' else -1.0
    joined = ' ' + ' '.join(T) + ' '
    dont_move = (" don't move " in joined or ' dont move ' in joined or ' do not move ' in joined)
    if not meas and (has(P_STOPW) or dont_move):
        return 'stop', (0.0, 0.0, 0.0), {}
    if has(P_LOCW):
        ax = p_axis_words(T)
        if len(dists) != len(ax) or not dists or len(dists) > 2 or angs:
            fail('parser: goal pairing failed in %r (%s / %s)' % (text, dists, ax))
        x = y = 0.0
        for dv, a in zip(dists, ax):
            if a[0] == 'x':
                x += dv if a[1] == '+' else -dv
            else:
                y += dv if a[1] == '+' else -dv
        z = complex(x, y)
        return 'implicit_goal', (x, y, math.degrees(cmath.phase(z))), {'axes': len(ax)}
    around = (has({'around', 'round', 'opposite'}) or ' u turn ' in joined or ' about face ' in joined
              or ' other way ' in joined)
    if around:
        if meas or side:
            fail('parser: turn around with extras in %r' % text)
        return 'turn_around', (0.0, 0.0, 180.0), {}
    diag_adj = any(T[i] in P_FWD and T[i + 1] in (P_LEFTW | P_RIGHTW) for i in range(len(T) - 1))
    if has(P_DIAGW) or diag_adj or (dists and angs):
        if side is None or len(dists) > 1 or len(angs) > 1:
            fail('parser: bad diagonal %r' % text)
        D = dists[0] if dists else 1.0
        a = angs[0] if angs else 45.0
        z = cmath.rect(D, math.radians(sgn * a))
        return 'diagonal', (z.real, z.imag, sgn * a), {'angle_said': bool(angs)}
    if has(P_TURNV):
        if side is None or dists:
            fail('parser: bad turn %r' % text)
        if has(P_SMALL):
            if angs:
                fail('parser: slight turn with angle %r' % text)
            return 'slight_turn', (0.0, 0.0, sgn * 15.0), {}
        if angs:
            return 'turn', (0.0, 0.0, sgn * angs[0]), {'angle_said': True}
        return 'turn', (0.0, 0.0, sgn * 90.0), {'angle_said': False}
    if angs:
        fail('parser: angle without turn %r' % text)
    if has(P_SMALL):
        if dists:
            fail('parser: small word with distance %r' % text)
        if side is not None:
            return 'side_amount', (0.0, 0.0, sgn * 15.0), {}
        if has(P_BACK):
            return 'small_move', (-0.5, 0.0, 0.0), {}
        return 'small_move', (0.5, 0.0, 0.0), {}
    if len(dists) > 1:
        fail('parser: two distances in %r' % text)
    D = dists[0] if dists else 1.0
    info = {'dist_said': bool(dists), 'dir_said': has(P_FWD) or has(P_BACK) or side is not None}
    big = D >= 6.0
    if side is not None:
        if has(P_FWD) or has(P_BACK):
            fail('parser: mixed direction %r' % text)
        return ('long_move' if big else ('left' if side == 'L' else 'right')), (0.0, sgn * D, sgn * 90.0), info
    if has(P_BACK):
        if has(P_FWD):
            fail('parser: forward and back in %r' % text)
        return ('long_move' if big else 'backward'), (-D, 0.0, 0.0), info
    return ('long_move' if big else 'forward'), (D, 0.0, 0.0), info


def p_replay(motions):
    p = 0j
    h = 1 + 0j
    for dx, dy, dth in motions:
        p += h * complex(dx, dy)
        h *= cmath.rect(1.0, math.radians(dth))
    return p.real, p.imag, math.degrees(cmath.phase(h))


# =====================================================================================
# Checks
# =====================================================================================

FORBIDDEN = (P_FWD | P_BACK | P_LEFTW | P_RIGHTW | P_TURNV | P_SMALL | P_STOPW | P_DIAGW |
             set(P_ANY_UNIT) | set(P_ONES) | set(P_TENS) |
             {'clockwise', 'around', 'round', 'opposite', 'hundred', 'half', 'quarter', 'quarters',
              'couple', 'few', 'point', 'dozen', 'go', 'goes', 'going', 'move', 'moving', 'come',
              'head', 'drive', 'roll', 'walk', 'step', 'shift', 'slide', 'scoot', 'edge', 'creep',
              'nudge', 'advance', 'travel', 'proceed', 'continue', 'sidle', 'shuffle', 'drift',
              'lean', 'ease', 'turning', 'turned', 'turns', 'cross', 'steer', 'trundle', 'push',
              'carry', 'further', 'farther', 'closer', 'away', 'sideways', 'side', 'towards',
              'toward', 'wait', 'position', 'distance', 'write', 'rite', 'tern', 'feat', 'strait',
              'decrees', 'foreword', 'lift', 'translate', 'cover', 'u', 'steps'}
             | set(P_MISHEAR_NUMS) - {'to', 'for', 'too'} | set(P_TYPO))
MARKER_OK = {'wait', 'hold', 'going'}


def wrap_deg(a):
    a = math.fmod(a, 360.0)
    if a <= -180.0:
        a += 360.0
    if a > 180.0:
        a -= 360.0
    return a


def ang_diff(a, b):
    return abs(wrap_deg(a - b))


def fmt4(v):
    s = '%.4f' % v
    if s == '-0.0000':
        s = '0.0000'
    return s


def fmt_theta(t):
    t = wrap_deg(t)
    s = '%.4f' % t
    if s == '-180.0000':
        s = '180.0000'
    if s == '-0.0000':
        s = '0.0000'
    return s


def expected_sides(d):
    op = d['op']
    if op == 'move':
        return {'left': ['L'], 'right': ['R']}.get(d['dir'], []) if d['amt'] != 'small' else []
    if op in ('diag', 'turn', 'slight'):
        return [d['side']]
    if op == 'goal':
        if d['sd'] is None:
            return []
        return ['L' if d['sd'][2] > 0 else 'R']
    return []


def check_rows(rows):
    # quotas
    counts = {}
    for r in rows:
        counts[r['kind']] = counts.get(r['kind'], 0) + 1
    if counts != QUOTA:
        fail('quota mismatch: %r' % counts)
    if len(rows) != N_ROWS:
        fail('row count')
    sub = {}
    for r in rows:
        key = (r['kind'], r['st']['sub'])
        sub[key] = sub.get(key, 0) + 1
    need = {('turn', 'angle'): 24, ('turn', 'angle180R'): 1, ('turn', 'plain'): 3,
            ('diagonal', 'angle'): 5, ('diagonal', 'default'): 10,
            ('implicit_goal', 'ahead_side'): 15, ('implicit_goal', 'behind_side'): 10,
            ('forward', 'nodist'): 2, ('backward', 'nodist'): 2, ('left', 'nodist'): 2,
            ('right', 'nodist'): 2}
    for k, v in need.items():
        if sub.get(k, 0) != v:
            fail('sub-quota %r: %r' % (k, sub.get(k, 0)))
    one_axis = sum(sub.get(('implicit_goal', s), 0) for s in ('ahead', 'behind', 'left', 'right'))
    if one_axis != 10:
        fail('one-axis goals %d' % one_axis)
    n_tr = sum(1 for r in rows if r['tr'])
    n_mh = sum(1 for r in rows if r['mishear'])
    n_ty = sum(1 for r in rows if r['typo'])
    if (n_tr, n_mh, n_ty) != (N_TRANSCRIPT, N_MISHEAR, N_TYPO):
        fail('flag counts %r' % ((n_tr, n_mh, n_ty),))
    seen_exact = {}
    seen_norm = {}
    for idx, r in enumerate(rows):
        cmd = r['command']
        st = r['st']
        where = 'row %d (%s): ' % (idx, r['kind'])
        # whitespace
        if cmd != cmd.strip() or '  ' in cmd or re.search(r'[\t\n\r\x0b\x0c]', cmd) or not cmd:
            fail(where + 'whitespace')
        # duplicates
        if cmd in seen_exact:
            fail(where + 'exact duplicate')
        seen_exact[cmd] = idx
        norm = ' '.join(re.sub(r'[^a-z0-9]+', ' ', cmd.lower()).split())
        if norm in seen_norm:
            fail(where + 'normalised duplicate of row %d' % seen_norm[norm])
        seen_norm[norm] = idx
        # transcript shape
        if r['tr']:
            if not re.fullmatch(r'[a-z]+( [a-z]+)*', cmd):
                fail(where + 'transcript shape: %r' % cmd)
        else:
            if re.fullmatch(r'[a-z ]+', cmd):
                fail(where + 'typed row looks like a transcript')
            if r['mishear']:
                fail(where + 'mishearing on typed row')
        if r['tr'] and r['typo']:
            fail(where + 'typo on transcript row')
        # kind from structure
        if kind_of(st) != r['kind']:
            fail(where + 'kind does not follow from structure')
        exp_parts = {'sequence2': 2, 'sequence3': 3}.get(r['kind'], 1)
        if r['parts'] != exp_parts:
            fail(where + 'parts column')
        # verbatim, in order
        pos = 0
        spans = []
        for w in r['wordings']:
            k = cmd.find(w, pos)
            if k < 0 or not w:
                fail(where + 'wording %r not found in order in %r' % (w, cmd))
            spans.append((k, k + len(w)))
            pos = k + len(w)
        # pose (a) structure
        xa, ya, ta = pose_from_structure(st)
        # pose (b) parse each part's wording, replay with complex numbers
        part_words = r['part_wordings']
        parsed = [p_parse_part(w) for w in part_words]
        xb, yb, tb = p_replay([p[1] for p in parsed])
        if abs(xa - xb) > 1e-9 or abs(ya - yb) > 1e-9 or ang_diff(ta, tb) > 1e-9:
            fail(where + 'pose mismatch %r vs %r for %r' % ((xa, ya, ta), (xb, yb, tb), cmd))
        # parser-side kind
        if st['abandoned'] is not None:
            pk = 'correction'
            ab_k = p_parse_part(r['abandoned_wording'])
            if ab_k[1] == parsed[0][1]:
                fail(where + 'correction changes nothing')
        elif len(parsed) > 1:
            pk = 'sequence%d' % len(parsed)
        else:
            pk = parsed[0][0]
        if pk != r['kind']:
            fail(where + 'parser kind %s' % pk)
        if r['kind'] == 'turn':
            if parsed[0][2]['angle_said'] != (st['sub'] != 'plain'):
                fail(where + 'turn angle said mismatch')
        if r['kind'] == 'diagonal':
            if parsed[0][2]['angle_said'] != (st['sub'] == 'angle'):
                fail(where + 'diagonal angle said mismatch')
        if r['kind'] in ('forward', 'backward', 'left', 'right'):
            info = parsed[0][2]
            if info['dist_said'] != (st['sub'] != 'nodist'):
                fail(where + 'distance said mismatch')
            if info['dir_said'] != (st['sub'] != 'nodir'):
                fail(where + 'direction said mismatch')
        if r['kind'] == 'implicit_goal':
            axes = 2 if st['sub'] in ('ahead_side', 'behind_side') else 1
            if parsed[0][2]['axes'] != axes:
                fail(where + 'goal axes mismatch')
        # side words per part (and the abandoned part)
        checks = list(zip(part_words, st['parts']))
        if st['abandoned'] is not None:
            checks.append((r['abandoned_wording'], st['abandoned']))
        for w, d in checks:
            found = []
            for s in p_sides(p_normalise(w)):
                if s not in found:
                    found.append(s)
            if found != expected_sides(d):
                fail(where + 'side words %r vs expected %r in %r' % (found, expected_sides(d), w))
        # number/unit pairing over the whole command
        T = p_normalise(cmd)
        _, probs = p_measures(T)
        if probs:
            fail(where + 'number/unit: %r in %r' % (probs, cmd))
        # framing, filler, connectors, markers: residual after removing the directive wordings
        residual = ''
        last = 0
        for a, b in spans:
            residual += cmd[last:a] + ' | '
            last = b
        residual += cmd[last:]
        for t in p_tokens(residual):
            if t in FORBIDDEN and t not in MARKER_OK:
                fail(where + 'motion/number/unit word %r in framing of %r' % (t, cmd))
            if t[0].isdigit():
                fail(where + 'digit in framing of %r' % cmd)
        for seg in r['segs']:
            if seg[1] == 'frame':
                for t in p_tokens(seg[0]):
                    if t in FORBIDDEN:
                        fail(where + 'forbidden %r in frame %r' % (t, seg[0]))
        # magnitudes
        for d in st['parts'] + ([st['abandoned']] if st['abandoned'] else []):
            if d['op'] in ('move', 'diag'):
                D = abs(complex(*local_motion(d)[:2]))
                if not (0.1 - 1e-12 <= D <= 12 + 1e-12):
                    fail(where + 'translation out of range')
                if r['kind'] == 'long_move':
                    if not (6 <= D <= 12):
                        fail(where + 'long move out of range')
                elif D >= 6:
                    fail(where + 'plain move not < 6 m')
            if d['op'] == 'goal':
                for o in (d['ax'], d['sd']):
                    if o is not None and not (0.1 <= metres(o[:2]) < 6):
                        fail(where + 'goal offset out of range')
            if d['op'] == 'turn' and d['ang'] is not None and not (0 < d['ang'] <= 180):
                fail(where + 'turn angle')
        if math.hypot(xa, ya) > 12 + 1e-9:
            fail(where + 'end point beyond 12 m')
        if r['kind'] in ('sequence2', 'sequence3'):
            for k in range(1, len(st['parts'])):
                prev = st['parts'][k - 1]
                if prev['op'] == 'move' and prev['dir'] in ('left', 'right') and \
                        st['parts'][k]['op'] not in ('turn', 'around'):
                    fail(where + 'sideways move followed by a non-turn')


# =====================================================================================
# Build
# =====================================================================================

def build():
    USAGE.clear()
    rng = random.Random(SEED)
    specs = row_specs()
    if len(specs) != N_ROWS:
        raise AssertionError(len(specs))
    rng.shuffle(specs)
    tr_rows = sorted(rng.sample(range(N_ROWS), N_TRANSCRIPT))
    tr_set = {i: True for i in tr_rows}
    rows = []
    seen = {}
    for i, (kind, sub) in enumerate(specs):
        speaker = SPEAKERS[i % len(SPEAKERS)]
        setting = SETTINGS[i % len(SETTINGS)]
        tr = i in tr_set
        st = make_structure(kind, sub, rng)
        for attempt in range(40):
            ctx = Ctx(rng, tr, rng.choice(['uk', 'us']), speaker['plural_err'], setting)
            core, vi, single = word_core(st, ctx)
            segs = frame_row(core, vi, single, speaker, setting, ctx)
            if tr:
                segs = [[transcript_text(s[0]), s[1]] for s in segs]
                segs = [s for s in segs if s[0]]
                cmd = ' '.join(s[0] for s in segs)
            else:
                cmd = assemble(segs, lower=speaker['lower'])
                if re.fullmatch(r'[a-z ]+', cmd):
                    continue
            norm = ' '.join(re.sub(r'[^a-z0-9]+', ' ', cmd.lower()).split())
            if norm not in seen:
                seen[norm] = i
                break
        else:
            raise AssertionError('could not word row %d uniquely' % i)
        rows.append({'kind': kind, 'st': st, 'tr': tr, 'segs': segs, 'command': cmd,
                     'speaker': speaker['name'], 'setting': setting['name'],
                     'mishear': False, 'typo': False,
                     'parts': {'sequence2': 2, 'sequence3': 3}.get(kind, 1)})
    # mishearings: exactly N_MISHEAR transcript rows
    cand_rows = [i for i in tr_rows
                 if any(mishear_candidates(s[0]) for s in rows[i]['segs'] if s[1].startswith('part'))]
    for i in sorted(rng.sample(cand_rows, N_MISHEAR)):
        r = rows[i]
        opts = []
        for si, s in enumerate(r['segs']):
            if s[1].startswith('part'):
                for c in mishear_candidates(s[0]):
                    opts.append((si, c))
        si, (ti, rep) = rng.choice(opts)
        toks = r['segs'][si][0].split(' ')
        toks[ti] = rep
        r['segs'][si][0] = ' '.join(toks)
        r['command'] = ' '.join(s[0] for s in r['segs'])
        r['mishear'] = True
    # typos: exactly N_TYPO typed rows
    typed = [i for i in range(N_ROWS) if not rows[i]['tr']
             and any(typo_candidates(s[0]) for s in rows[i]['segs'] if s[1].startswith('part'))]
    for i in sorted(rng.sample(typed, N_TYPO)):
        r = rows[i]
        opts = []
        for si, s in enumerate(r['segs']):
            if s[1].startswith('part'):
                for c in typo_candidates(s[0]):
                    opts.append((si, c))
        si, (a, b, rep) = rng.choice(opts)
        txt = r['segs'][si][0]
        r['segs'][si][0] = txt[:a] + rep + txt[b:]
        r['command'] = join_segs(r['segs'])
        r['typo'] = True
    for r in rows:
        r['part_wordings'] = [s[0] for s in r['segs'] if s[1].startswith('part')]
        r['wordings'] = [s[0] for s in r['segs'] if s[1].startswith('part') or s[1] == 'abandoned']
        ab = [s[0] for s in r['segs'] if s[1] == 'abandoned']
        r['abandoned_wording'] = ab[0] if ab else None
    check_rows(rows)
    lines = ['command\tx_m\ty_m\ttheta_deg\tparts\tkind']
    for r in rows:
        x, y, t = pose_from_structure(r['st'])
        lines.append('\t'.join([r['command'], fmt4(x), fmt4(y), fmt_theta(t), str(r['parts']), r['kind']]))
    data = ('\n'.join(lines) + '\n').encode('utf-8')
    return data, rows


def summary(rows):
    out = []
    kinds = {}
    for r in rows:
        kinds[r['kind']] = kinds.get(r['kind'], 0) + 1
    out.append('kinds: ' + ', '.join('%s %d' % (k, kinds[k]) for k in KINDS))
    out.append('transcript %d, mishearing %d, typo %d' % (
        sum(r['tr'] for r in rows), sum(r['mishear'] for r in rows), sum(r['typo'] for r in rows)))
    return '\n'.join(out)


def main():
    try:
        data1, rows = build()
        data2, _ = build()
    except CheckError as e:
        sys.stderr.write('CHECK FAILED, nothing written: %s\n' % e)
        return 1
    if data1 != data2:
        sys.stderr.write('CHECK FAILED, nothing written: build not deterministic\n')
        return 1
    with open(OUT_PATH, 'wb') as f:
        f.write(data1)
    print(summary(rows))
    print('wrote %s sha256 %s' % (OUT_PATH, hashlib.sha256(data1).hexdigest()))
    return 0


if __name__ == '__main__':
    sys.exit(main())
