#!/usr/bin/env python3
"""Build probe N: 300 independent plain-English motion commands with ground-truth poses.

Written only from /work/shared/COMMANDS.md (no other project file was read).
Output: probe_n_commands.tsv next to this script, columns
    command  x_m  y_m  theta_deg  parts  kind
Poses are the final pose in the robot's start frame (REP-103: x forward, y left,
theta counter-clockwise, degrees, wrapped to (-180, 180], -180 printed as 180).

Settings (round robin over rows, framing and remarks only, they carry no motion):
    brewery, ice rink, fire station, bowling alley, laundromat, aquarium,
    theatre wings (backstage).
Speakers (round robin over rows, independent of the setting cycle):
    terse operator, elderly person, child, non-native speaker, caller on the phone,
    mind-changer, impatient person, remark-adder, engineer, teenager, rambler,
    very polite person.

Conventions taken from COMMANDS.md: forward D = (D,0,0); backward D = (-D,0,0);
left D = (0,D,+90); right D = (0,-D,-90); diagonal = D along the angle, heading along
the motion; turn without angle = 90; turn around = 180; slight turn = 15; small move
= 0.5 m; a vague amount to the side = slight turn of 15 degrees whatever the verb;
"a couple" = 2, "a few" = 3; no distance = 1 m; no direction = forward; stop = no
motion; implicit goals go to the place and face the way travelled (behind = turn
around and go, (-D,0,180)); sequences compose in SE(2), each part relative to the
pose the previous part ended in. 1 ft = 0.3048 m, 1 in = 0.0254 m, 1 yd = 0.9144 m.

Judgement calls (where COMMANDS.md is silent):
  * Correction ("X, no wait, Y"): only the corrected directive is executed and the
    row counts as 1 part.  If the correction gives only an amount, the original
    direction and motion type are kept; if it gives only a direction, the original
    amount and motion type are kept; if it gives a direction together with a verb or
    an amount, it replaces the directive entirely.  Direction-only corrections only
    swap left/right or forward/backward.
  * "a couple of feet/yards" = 2 of that unit; "a few" is only used with metres.
    "a dozen inches" = 12 in.  "half a metre" = 0.5 m, "three quarters of a metre"
    = 0.75 m, "1/2", "3/4", "1 1/2" read as fractions.
  * "X, but first Y" / "X; but before that, Y" run Y then X (2 parts).
  * Goals "ahead", "in front of you", "dead ahead" = forward D; "behind you", "to your
    rear" = turn around and go; "to/on/off to your left/right", "left-hand side" =
    left/right D.  "away" and "come/meet me/go there" add nothing.
  * Only forward diagonals are used (forward-left/right, 45 degrees unless an angle
    "N degrees to the left/right of straight ahead" is said), never backward ones.
  * "turn left/right 180 degrees" = turn around (theta 180).
  * No-distance side moves ("go left") are only used as single directives with the
    verbs go/move (1 m, per COMMANDS.md), never inside sequences where "then left"
    could be heard as a turn.  No-distance moves are not used in sequences at all.
  * Small moves ("a bit further ahead") are only forward/backward; vague left/right
    amounts are the side_amount kind (15 degree turn), including "veer"/"shift".
  * "stop right there", "hold it right there": "right" is not a direction there.
  * "reverse X, heading unchanged", "keep facing this way", "facing the direction of
    travel" only restate the convention.
  * Mishearings are real sound-alike words: right->write/rite, forward->foreword,
    ahead->"a head", clockwise->"clock wise", turn->tern/term, face->phase,
    feet->feat, degrees->decrees, meters->meteors, and a single number word directly
    before a unit: two->to/too, four->for, one->won, eight->ate.
  * Typos (typed rows only) are one edit (swap, drop, or an adjacent key in words of six
    letters or more) of a direction or verb of four letters or more, closest to
    exactly one motion word and not itself a word used anywhere in the set.
  * Speech-recogniser transcripts spell units in full ("meters"/"metres"), say
    "counter clockwise" as two words and drop the hyphen of "u turn".

Checks (any failure raises, nothing is written): pose from structure (SE(2)
composition) equals the pose from an independent re-parse of each part's wording
(replayed with complex numbers) within 1e-9; no duplicates (case/punctuation
insensitive); every number has a unit and every unit a number; no side
contradictions within a part; filler/framing/remarks/connectors carry no motion,
number, unit or direction word; quotas; translation ranges and end point; transcript
format and counts, mishearing and typo counts as re-detected by the parser; the
whole build run twice in-process is byte-identical.
"""

import cmath
import math
import os
import random
import re
import sys

SEED = 7130419
HERE = os.path.dirname(os.path.abspath(__file__))
OUT_PATH = os.path.join(HERE, 'probe_n_commands.tsv')
HEADER = 'command\tx_m\ty_m\ttheta_deg\tparts\tkind'

QUOTAS = [('sequence2', 40), ('sequence3', 20), ('implicit_goal', 35), ('long_move', 30),
          ('turn', 28), ('forward', 18), ('diagonal', 15), ('small_move', 15),
          ('slight_turn', 15), ('side_amount', 15), ('correction', 15), ('backward', 14),
          ('left', 14), ('right', 14), ('turn_around', 6), ('stop', 6)]
N_ROWS = 300
N_TRANSCRIPT = 100
N_MISHEAR = 30
N_TYPO = 12


class BuildError(Exception):
    pass


# =====================================================================================
# Settings and speakers (framing / remarks only)
# =====================================================================================

SETTINGS = [
    dict(name='brewery',
         frames=['Here in the brewery,', 'Brewery job:', 'Between the fermenting tanks,'],
         remarks=['— the floor is sticky with malt.', '(mind the hoses by the tanks)',
                  '— it smells like hops in here.', '— the brewers are on their lunch break.'],
         objects=['the keg rack', 'the bottling table', 'the malt sacks', 'the grain hopper']),
    dict(name='ice rink',
         frames=['At the ice rink,', 'Quick job at the rink:', 'Between skating sessions,'],
         remarks=['— the rubber mats are dry.', '— careful, the ice crew is resurfacing.',
                  "— it's freezing in here.", '(the hockey kids have gone home)'],
         objects=['the skate rental desk', 'the penalty box', 'the zamboni gate',
                  'the skate sharpener']),
    dict(name='fire station',
         frames=['In the fire station,', 'Fire station, apparatus bay:',
                 'While the crew is out on a call,'],
         remarks=['— watch out, the hoses are coiled everywhere.', '— the alarm bell might ring any minute.',
                  '(the crew just washed the engine)', '— the floor drains are open.'],
         objects=['the hose reel', 'the boot rack', 'the helmet lockers',
                  'the hydrant wrench cabinet']),
    dict(name='bowling alley',
         frames=['At the bowling alley,', 'The lanes are closed now,', 'Bowling alley, closing time:'],
         remarks=['— the approach is freshly oiled.', '(somebody spilled soda by the lanes)',
                  '— league night starts soon.', '— those pins crash so loudly.'],
         objects=['the ball rack', 'the shoe rental desk', 'the pin machine', 'the scoring screen']),
    dict(name='laundromat',
         frames=['In the laundromat,', 'Laundromat job:', 'While the dryers are running,'],
         remarks=['— the floor is covered in lint.', '(somebody abandoned socks everywhere)',
                  '— the detergent spill is slippery.', '— the washers are loud today.'],
         objects=['the folding table', 'the coin changer', 'the dryer stack',
                  'the lost-sock basket']),
    dict(name='aquarium',
         frames=['At the aquarium,', 'Aquarium service corridor:', 'At opening time,'],
         remarks=['— the floor by the tanks is wet.', '— the penguins are watching you.',
                  '(keep it quiet near the jellyfish)', '— feeding time is soon.'],
         objects=['the jellyfish tank', 'the feeding cart', 'the otter viewing window',
                  'the coral exhibit']),
    dict(name='theatre wings',
         frames=['In the wings of the theatre,', 'During the interval,', 'Stage crew here:'],
         remarks=['— quiet, the show has started.', '(mind the sandbags)',
                  '— the actors are warming their voices.', '— the dimmer racks are humming.'],
         objects=['the prop table', 'the costume rail', "the stage manager's desk", 'the fly rail']),
]

GENERIC_REMARKS = ['— nice job earlier, honestly.', '(lovely weather today)',
                   '— I had pasta at lunch.', '— the new paint smells awful.']

# pre fillers: (text, flag) flag '' = free, 'v' = needs an imperative verb, 'vq' = verb + '?'
SPEAKERS = [
    dict(name='terse operator', digits=0.9, p_pre=0.25, p_post=0.2, low=0.3,
         pre=[('Robot:', ''), ('Rover:', ''), ('Bot,', '')],
         post=[('Out.', ''), ('Over.', ''), ('Now.', '')]),
    dict(name='elderly person', digits=0.25, p_pre=0.6, p_post=0.45, low=0.0,
         pre=[('Now, dear,', ''), ('Excuse me, young machine,', ''),
              ("If you'd be so kind,", ''), ('Oh, hello, dear. Would you', 'vq'),
              ('Be a dear and', 'v'), ('Goodness me, my hip. Would you', 'vq')],
         post=[('Thank you, dear.', ''), ("There's a good machine.", ''),
               ("My knees aren't what they were.", ''), ('Lovely.', ''), ('Careful now.', '')]),
    dict(name='child', digits=0.2, p_pre=0.6, p_post=0.5, low=0.0,
         pre=[('Robot robot!', ''), ('Hey robot, guess what?', ''), ('Mister Robot,', ''),
              ('Pleeease,', ''), ('Robot, can you', 'vq')],
         post=[('Wheee!', ''), ('Yay!', ''), ("You're the best robot ever!", ''),
               ('Do it super fast!', ''), ('Hee hee.', '')]),
    dict(name='non-native speaker', digits=0.5, p_pre=0.55, p_post=0.45, low=0.0,
         pre=[('Please,', ''), ('Hello robot, please you', 'v'), ('Robot, is possible you', 'vq'),
              ('Excuse, robot,', ''), ('Please, robot, you must', 'v')],
         post=[('Thank you very much.', ''), ('Is okay?', ''), ('Thanks, my friend.', ''),
               ('Is correct like this?', '')]),
    dict(name='caller on the phone', digits=0.5, p_pre=0.7, p_post=0.4, low=0.0,
         pre=[("Hang on, I'm on a call. Okay, robot,", ''),
              ("Yes, yes, I'll call you later. Robot:", ''),
              ('(on the phone) Uh-huh... robot,', ''), ('Dave, give me a sec. Robot,', ''),
              ('Hello? Robot? Can you', 'vq')],
         post=[("— yes, I'm listening, Dave.", ''), ("(I'm talking with the robot, Mum)", ''),
               ('Hello? Can you hear me?', ''), ('— okay, bye, bye.', '')]),
    dict(name='mind-changer', digits=0.5, p_pre=0.65, p_post=0.45, low=0.0,
         pre=[('Hmm, let me think... okay:', ''), ('Er, yes, decided:', ''),
              ("Okay, okay, I've decided:", ''), ('Ooh, tricky. Fine:', '')],
         post=[("Yes. That's it.", ''), ('Final answer.', ''), ("I'm sure this time.", ''),
               ('Yes, good.', '')]),
    dict(name='impatient person', digits=0.6, p_pre=0.55, p_post=0.5, low=0.0,
         pre=[('Quick!', ''), ('Hurry,', ''), ('Ugh, about time,', ''), ('Today, please:', ''),
              ('Chop chop:', '')],
         post=[('Now!', ''), ('Quickly!', ''), ("I haven't got all day.", ''), ('Hurry!', '')]),
    dict(name='remark-adder', digits=0.5, p_pre=0.3, p_post=0.0, low=0.0,
         pre=[('So,', ''), ('Okay,', ''), ('Alright,', '')],
         post=[]),
    dict(name='engineer', digits=0.9, p_pre=0.5, p_post=0.4, low=0.0,
         pre=[('Command:', ''), ('Motion request:', ''), ('Execute:', ''), ('Test case:', ''),
              ('Log entry:', '')],
         post=[('Log it.', ''), ('Confirm when done.', ''), ('Report odometry when finished.', ''),
               ('Timestamp this.', '')]),
    dict(name='teenager', digits=0.6, p_pre=0.6, p_post=0.5, low=1.0,
         pre=[('yo,', ''), ('ok so like,', ''), ('bruh,', ''), ('lol ok,', ''), ('ugh fine,', '')],
         post=[('lol', ''), ('ngl', ''), ('thx', ''), ('k?', ''), ('fr', '')]),
    dict(name='rambler', digits=0.3, p_pre=0.8, p_post=0.5, low=0.0,
         pre=[('So I was telling Marcus about the weekend, anyway, where was I, oh yes,', ''),
              ("You know, it's been such a long day and the coffee machine is broken, but anyway,", ''),
              ("Okay, so, where was I? Ah, yes, well,", ''),
              ('Where do I even start, honestly, it has been chaos, but okay,', '')],
         post=[("— and honestly, that's about it.", ''), ('— anyway, I will leave you in peace.', ''),
               ("— and don't tell Marcus I said so.", ''), ('— you know how it is.', '')]),
    dict(name='very polite person', digits=0.4, p_pre=0.75, p_post=0.6, low=0.0,
         pre=[('Would you kindly', 'vq'), ('Excuse me, could you please', 'vq'),
              ("If it isn't any trouble, please", 'v'), ('Pardon me, would you', 'vq'),
              ('Good morning! If you would be so kind, please', 'v')],
         post=[('Thank you so much!', ''), ('Many thanks.', ''), ('Much appreciated.', ''),
               ('Thank you kindly.', '')]),
]

# =====================================================================================
# Numbers and units (generator side)
# =====================================================================================

UNIT_M = {'m': 1.0, 'cm': 0.01, 'ft': 0.3048, 'in': 0.0254, 'yd': 0.9144}
UNIT_NAMES = {
    'm': dict(pl=['metres', 'meters'], sg=['metre', 'meter'], ab=['m']),
    'cm': dict(pl=['centimetres', 'centimeters'], sg=['centimetre', 'centimeter'], ab=['cm']),
    'ft': dict(pl=['feet'], sg=['foot'], ab=['ft']),
    'in': dict(pl=['inches'], sg=['inch'], ab=[]),
    'yd': dict(pl=['yards'], sg=['yard'], ab=['yd', 'yds']),
}
PLAIN_Q = {'m': [0.25, 0.5, 0.75, 1, 1.2, 1.5, 2, 2, 2.5, 3, 3, 3.5, 4, 4.5, 5, 5.5],
           'cm': [15, 20, 25, 30, 40, 45, 50, 60, 75, 80, 90, 120, 150, 200, 250, 300],
           'ft': [1, 2, 2, 3, 4, 5, 6, 7, 8, 10, 12, 15, 18],
           'in': [6, 8, 10, 12, 18, 24, 30, 36, 40],
           'yd': [1, 1.5, 2, 3, 4, 5, 6]}
PLAIN_W = [('m', 50), ('cm', 15), ('ft', 17), ('in', 8), ('yd', 10)]
LONG_Q = {'m': [6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 11, 12],
          'cm': [650, 700, 750, 800, 900],
          'ft': [20, 22, 25, 28, 30, 35, 38],
          'yd': [7, 8, 9, 10, 11, 12, 13]}
LONG_W = [('m', 55), ('ft', 20), ('yd', 15), ('cm', 10)]
TURN_ANGLES = [10, 15, 20, 25, 30, 40, 45, 60, 70, 75, 80, 90, 90, 100, 110, 120, 135, 150, 160, 170, 180]
DIAG_SAID = [20, 30, 35, 60]

ONES = ('zero one two three four five six seven eight nine ten eleven twelve thirteen '
        'fourteen fifteen sixteen seventeen eighteen nineteen').split()
TENS = ['', '', 'twenty', 'thirty', 'forty', 'fifty', 'sixty', 'seventy', 'eighty', 'ninety']
HSTYLES = ['a_and', 'one_and', 'us']


def say_int(n, hy=True, hstyle='one_and'):
    if n < 20:
        return ONES[n]
    if n < 100:
        t, o = divmod(n, 10)
        return TENS[t] + ((('-' if hy else ' ') + ONES[o]) if o else '')
    h, r = divmod(n, 100)
    head = 'a hundred' if (hstyle == 'a_and' and h == 1) else ONES[h] + ' hundred'
    if not r:
        return head
    return head + (' and ' if hstyle in ('a_and', 'one_and') else ' ') + say_int(r, hy)


def fmt_num(q):
    if abs(q - round(q)) < 1e-9:
        return str(int(round(q)))
    return ('%.2f' % q).rstrip('0').rstrip('.')


def wchoice(rng, pairs):
    tot = sum(w for _, w in pairs)
    r = rng.random() * tot
    for v, w in pairs:
        r -= w
        if r < 0:
            return v
    return pairs[-1][0]


def len_phrase(rng, q, u, mode, dp):
    N = UNIT_NAMES[u]
    k = rng.randrange(len(N['pl']))
    pl, sg = N['pl'][k], N['sg'][k]
    hy = mode == 't'
    hs = rng.choice(HSTYLES)
    n = int(math.floor(q + 1e-9))
    fr = round(q - n, 4)

    def W(v):
        return say_int(v, hy, hs)
    words = []
    if fr == 0:
        if n == 1:
            words += ['a ' + sg, 'one ' + sg]
        else:
            words.append(W(n) + ' ' + pl)
        if n == 2 and u in ('m', 'ft', 'yd'):
            words += ['a couple of ' + pl, 'a couple of ' + pl, 'a couple ' + pl]
        if n == 3 and u == 'm':
            words += ['a few ' + pl, 'a few ' + pl]
        if n == 12 and u == 'in':
            words += ['a dozen inches']
    elif fr == 0.5:
        if n == 0:
            words += ['half a ' + sg, 'half a ' + sg, 'a half ' + sg, 'zero point five ' + pl]
        else:
            words += [W(n) + ' and a half ' + pl, W(n) + ' point five ' + pl]
            if n == 1:
                words += ['a ' + sg + ' and a half']
    elif fr == 0.25:
        words += ['a quarter of a ' + sg] if n == 0 else [W(n) + ' and a quarter ' + pl]
    elif fr == 0.75:
        words += (['three quarters of a ' + sg, 'zero point seven five ' + pl] if n == 0
                  else [W(n) + ' and three quarters ' + pl])
    else:
        ds = ('%.3f' % fr)[2:].rstrip('0')
        words.append(W(n) + ' point ' + ' '.join(ONES[int(ch)] for ch in ds) + ' ' + pl)
    if mode == 's' or rng.random() >= dp:
        return rng.choice(words)
    s = fmt_num(q)
    digits = [s + ' ' + (sg if q == 1 else pl)]
    for a in N['ab']:
        if q == 1 and a == 'yds':
            continue
        digits.append(s + ' ' + a)
        if u in ('m', 'cm', 'ft'):
            digits.append(s + a)
    if fr == 0.5 and n > 0:
        digits += ['%d and a half %s' % (n, pl), '%d 1/2 %s' % (n, pl)]
    if fr == 0.5 and n == 0:
        digits += ['1/2 a ' + sg]
    if fr == 0.75 and n == 0:
        digits += ['3/4 of a ' + sg]
    return rng.choice(digits)


def deg_phrase(rng, a, mode, dp):
    w = say_int(a, mode == 't', rng.choice(HSTYLES)) + ' degrees'
    if mode == 's' or rng.random() >= dp:
        return w
    return rng.choice(['%d°' % a, '%d degrees' % a, '%d deg' % a, '%d degrees' % a])


def deg_adj(rng, a, mode, dp):
    hs = rng.choice(['one_and', 'us'])
    if mode == 's':
        return say_int(a, False, hs) + ' degree'
    if rng.random() < dp:
        return rng.choice(['%d-degree' % a, '%d°' % a])
    return say_int(a, True, hs) + '-degree'


# =====================================================================================
# Templates (generator side).  'T|' = typed only.
# =====================================================================================

VF = ['go', 'move', 'drive', 'roll', 'head', 'travel', 'trundle', 'scoot', 'cruise']
VB = ['go', 'move', 'roll', 'drive', 'scoot', 'ease']
VS = ['go', 'move', 'head', 'drive', 'roll', 'travel']

T_F = ['{v} forward {Q}', '{v} {Q} forward', '{v} forwards {Q}', '{v} ahead {Q}', '{v} {Q} ahead',
       '{v} straight ahead {Q}', '{v} {Q} straight ahead', '{v} straight on for {Q}', 'forward {Q}',
       '{Q} forward', '{v} forward by {Q}', 'take yourself {Q} forward', '{Q} straight ahead',
       'push on {Q} straight ahead', '{v} {Q} further forward', 'nose forward {Q}',
       '{v} on ahead for {Q}', 'carry straight on for {Q}', '{v} {Q} in a straight line ahead']
T_F_NODIR = ['move {Q}', 'go {Q}', 'travel {Q}', 'advance {Q}', 'drive {Q}']
T_F_NODIST = ['{v} forward', '{v} straight ahead', '{v} forwards']
T_B = ['back up {Q}', 'reverse {Q}', 'go backwards {Q}', '{v} back {Q}', '{v} {Q} backwards',
       '{v} backward {Q}', 'back {Q}', '{Q} back', 'reverse by {Q}', 'retreat {Q}', 'ease back {Q}',
       'back yourself up {Q}', 'S|reverse {Q}, keep facing this way', 'roll {Q} in reverse',
       'back off {Q}', 'scoot back {Q}']
T_B_NODIST = ['back up', 'reverse', 'go backwards', 'move backward']
T_S = ['{v} {Q} to the {S}', '{v} {S} {Q}', '{v} {Q} {S}', '{v} to your {S} {Q}', '{Q} to the {S}',
       '{S} {Q}', '{v} {Q} over to the {S}', '{v} off to your {S} for {Q}', '{v} {Q} to your {S}',
       '{v} {Q} in the {S} direction', '{v} {Q} towards your {S}-hand side', '{v} {S}wards {Q}',
       'make your way {Q} to the {S}', '{Q} over to your {S}']
T_S_NODIST = ['go {S}', 'move {S}', 'go to the {S}', 'move over to your {S}', 'move to your {S}']
T_DG = ['{v} diagonally forward-{S} {Q}', '{v} {Q} diagonally forward and to the {S}',
        '{v} {Q} on the front-{S} diagonal', '{v} diagonally to your front {S} for {Q}',
        'head {Q} forward-{S}, on the diagonal', '{v} {Q} at {A45} to your {S}',
        '{Q} diagonally ahead and to the {S}', '{v} forward-{S} {Q}',
        '{v} {Q} toward the front {S}, diagonally', 'cut {Q} diagonally across, forward and {S}']
T_DG_SAID = ['{v} {Q} at {A} to the {S} of straight ahead', '{v} {Q} diagonally, {A} {S} of dead ahead',
             'head off {Q} on a line {A} to your {S} of straight ahead',
             '{v} {Q} forward on a diagonal, {A} off to the {S}']
T_TA = ['turn {S} {A}', 'turn {A} to the {S}', 'turn {A} {S}', 'rotate {A} {CW}', 'rotate {CW} {A}',
        'rotate {CW} by {A}', 'spin {A} to your {S}', 'pivot {S} by {A}', 'swivel {A} to the {S}',
        'make a {AA} turn to the {S}', 'make a {AA} {S} turn', 'turn on the spot {A} {CW}',
        'rotate in place {A} to the {S}', 'turn yourself {A} {S}', 'give me a {AA} turn {CW}',
        'twist {A} to your {S}', 'turn to the {S} by {A}', 'turn {S}, {A}']
T_TN = ['turn {S}', 'turn to your {S}', 'face {S}', 'face to your {S}', 'turn to the {S}',
        'make a {S} turn', 'rotate to face {S}', 'turn {S} on the spot', 'pivot to your {S}',
        'swivel to face your {S}']
T_SL = ['turn slightly {S}', 'turn a little to the {S}', 'veer a touch {S}', 'rotate a tad {CW}',
        'swivel just a hair to the {S}', 'turn {S} a smidge', 'make a slight turn to the {S}',
        'give it a slight {S} turn', 'pivot a little bit {S}', 'angle yourself a bit to the {S}',
        'turn ever so slightly {CW}', 'rotate a wee bit to your {S}', 'turn a tiny bit {S}',
        'veer slightly to your {S}', 'nudge your heading a touch {S}']
T_SD = ['shift a smidge to the {S}', 'move a bit to the {S}', 'scoot over a little to the {S}',
        'edge a tad {S}', 'a little to your {S}', 'go slightly {S}', 'budge a touch to the {S}',
        'just a hair to the {S}', 'a bit more to the {S}', 'slide a little to your {S}',
        'ease a tad to your {S}', 'a wee bit {S}', 'drift slightly to the {S}',
        'move over to the {S} a bit', 'a touch further {S}', 'get a little further to the {S}']
T_SM_F = ['move forward a little', 'a bit further ahead', 'creep forward a touch', 'scoot ahead a tad',
          'roll forward just a hair', 'edge forward slightly', 'go a little further',
          'a smidge further forward', 'ease forward a wee bit', 'nose ahead slightly',
          'a touch more forward', 'trundle forward a tiny bit', 'drive ahead ever so slightly']
T_SM_B = ['back up a little', 'reverse a tad', 'ease back a touch', 'move back slightly',
          'scoot backwards a bit', 'back off just a hair', 'creep backward a smidge',
          'roll back a wee bit', 'reverse a tiny bit']
T_AR = ['turn around', 'turn round', 'do a U-turn', 'U-turn', 'about face', 'spin around',
        'turn all the way around', 'face the opposite way', 'face the other way', 'flip around',
        'turn yourself around', 'spin round to face the opposite direction', 'pull a U-turn on the spot']
T_ST = ['stop', 'stop right there', 'stay where you are', "don't move", 'hold your position',
        'freeze', 'halt', 'stay put', 'hold it right there', 'stay exactly where you are',
        'stop moving', 'remain where you are', 'keep still', 'hold still', "don't budge", 'stop, stop',
        'whoa, stop']
P_GOAL = {
    'F': ['{Q} ahead', '{Q} straight ahead', '{Q} in front of you', '{Q} dead ahead',
          'straight ahead of you, {Q} away', '{Q} away, directly in front of you'],
    'B': ['{Q} behind you', '{Q} to your rear', 'behind you, {Q} away', '{Q} away, directly behind you'],
    'S': ['{Q} to your {S}', '{Q} on your {S}', 'on your {S}, {Q} away', '{Q} off to your {S}',
          '{Q} to the {S} of you', '{Q} away on your {S}-hand side', 'over on your {S}, {Q} away'],
}
T_GL = ["I'm standing {P}", "I'm {P}, come to me", '{O} is {P}', '{O} is {P}; go there',
        'meet me at {o}, {P}', "there's {o} {P}. Go to it", 'head for {o}; it is {P}',
        "come here, I'm {P}", '{O}, {P}: that is where I need you', 'your charging pad is {P}',
        'I need you at {o}, which is {P}', '{O} sits {P}; make your way over', "I'm waiting {P}",
        "can you see me? I'm {P}", 'the spot I want you in is {P}', 'park yourself at {o}, {P}']

EXTRA = {
    'engineer': {
        'F': ['advance {Q} along your current heading', 'translate {Q} along the heading you have now'],
        'B': ['S|reverse {Q}, heading unchanged', 'S|drive {Q} in reverse without rotating'],
        'S': ['S|go {Q} to the {S}, facing the direction of travel'],
        'TA': ['yaw {A} {CW}', 'rotate in place by {A} {CW}', 'T|yaw {CWAB} {A}'],
        'GL': ['target waypoint: {o}, {P}', 'goal: {o}, located {P}'],
    },
    'non-native speaker': {
        'F': ['go to forward {Q}', '{Q} you go forward', 'you move {Q} to front'],
        'B': ['you go to backward {Q}', 'you go backward {Q} please'],
        'S': ['go to {S} side {Q}', 'you go {Q} to {S}', 'to the {S} you go, {Q}'],
        'TA': ['turn to {S} side {A}', 'please turn {A} in direction {S}'],
        'GL': ['I am {P}, you come', '{O} is {P}, you go there please'],
    },
    'terse operator': {
        'F': ['T|fwd {Q}', 'T|{Q} fwd', 'ahead {Q}'],
        'B': ['back {Q}', 'reverse {Q}'],
        'S': ['{S} {Q}', '{Q} {S}'],
        'TA': ['T|{S} {A}', 'T|rotate {A} {CWAB}'],
    },
    'child': {
        'F': ['zoom forward {Q}', 'drive like a race car {Q} forward'],
        'TA': ['spin {A} to the {S} like a ballerina'],
        'GL': ['my teddy is {P}! go to him', 'I hid my ball {P}! find it'],
    },
    'teenager': {
        'F': ['scoot {Q} ahead real quick'],
        'S': ['just slide {Q} to your {S} real quick'],
    },
    'caller on the phone': {
        'GL': ["I'm on the phone {P}, come over", "can you hear me? I'm {P}"],
    },
}

SEQ2_CONN = [', then', 'and', 'and then', ', after that', '; then', 'then', ', and once that is done,',
             '. Then', '— then', ', next', ', and when you are done,', '& then', ', and after that,']
REV_CONN = [', but first', '; but before that,']
SEQ3_PAT = [('First', ', then', ', and finally'), ('', ', then', ', then'), ('', 'and', ', and then'),
            ('', ',', 'and'), ('', ';', ';'), ('', 'then', 'then'), ('', 'then', ', then'),
            ('To begin,', '. After that,', '. Finally,'), ('', ', after that', 'and to finish,'),
            ('First', ';', '; and last of all,'), ('', ', and then', ', and after that,'),
            ('First of all,', ', next', ', and lastly')]

CT_DIR = ['{A}, no wait, {B}', '{A} — sorry, I mean {B}', '{A}, oops, {B}, not {X}', '{A}. No, {B}!',
          '{A} — actually, {B}', '{A}, er, I meant {B}', '{A}... no, no, {B}']
CT_AMT = ['{A}, sorry, make that {Q2}', '{A}... actually, {Q2}', '{A} — no, {Q2}', '{A}, I mean {Q2}',
          '{A}, or rather {Q2}', '{A}. Correction: {Q2}', '{A}, no no, {Q2}', '{A}; make it {Q2}, sorry']
CT_FULL = ['{A}. Actually, scratch that: {B}', '{A} — no wait, {B} instead', '{A}, oops, I meant {B}',
           '{A}. Hmm, no. {B}', '{A}, sorry, {B}']

IMPERATIVE = set('go move drive roll head travel trundle scoot cruise proceed advance back reverse '
                 'retreat ease turn rotate spin pivot swivel make face veer shift edge creep nose push '
                 'carry take cut do flip give angle budge slide drift get zoom yaw twist pull translate '
                 'just meet come park nudge'.split())

GEN_MOTION = ['forward', 'forwards', 'backwards', 'backward', 'reverse', 'left', 'right', 'turn',
              'rotate', 'straight', 'ahead', 'diagonally', 'around', 'clockwise', 'counterclockwise',
              'anticlockwise', 'move', 'drive', 'spin', 'pivot', 'swivel', 'travel', 'advance',
              'retreat', 'behind', 'roll', 'scoot', 'head', 'face']
KEYNB = {'a': 'qsz', 'b': 'vn', 'c': 'xv', 'd': 'sf', 'e': 'wr', 'f': 'dg', 'g': 'fh', 'h': 'gj',
         'i': 'uo', 'j': 'hk', 'k': 'jl', 'l': 'k', 'm': 'n', 'n': 'bm', 'o': 'ip', 'p': 'o',
         'r': 'et', 's': 'ad', 't': 'ry', 'u': 'yi', 'v': 'cb', 'w': 'qe', 'x': 'zc', 'y': 'tu', 'z': 'x'}

# words a filler / frame / remark / connector must never contain
BANNED_FILLER = set('''
left right forward forwards backward backwards back ahead behind front around round clockwise
counterclockwise anticlockwise counter anti cw ccw straight diagonal diagonally diag leftward leftwards
rightward rightwards sideways up down onward onwards opposite reverse north south east west fwd rear
u uturn go going move moving turn turning rotate spin pivot swivel yaw face facing veer swing twist drive
roll head travel proceed advance scoot step walk come shift slide creep edge nudge budge trundle cruise
retreat stop stay halt freeze hold remain still park run wheel drift ease nose push carry angle
m cm metre metres meter meters centimetre centimetres centimeter centimeters ft foot feet inch inches
yd yds yard yards degree degrees deg km mm
zero nought one two three four five six seven eight nine ten eleven twelve thirteen fourteen fifteen
sixteen seventeen eighteen nineteen twenty thirty forty fifty sixty seventy eighty ninety hundred
thousand half quarter quarters couple few dozen several point
bit little touch tad smidge smidgen hair slightly slight tiny wee marginally fraction
write rite wright tern term moo feat decrees meteors foreword phase won ate clock wise too to for
wait sorry actually mean meant scratch oops instead rather correction make no nope not second
then first next after finally afterwards before once last lastly further farther more again another
away way there distance
'''.split())
CONN_ALLOWED = {'then', 'first', 'next', 'after', 'finally', 'before', 'once', 'last', 'lastly', 'to',
                'not'}
BANNED_CONN = BANNED_FILLER - CONN_ALLOWED


# =====================================================================================
# Directive structure and SE(2) poses (check a)
# =====================================================================================

def sgn(side):
    return 1 if side == 'L' else -1


def metres(q):
    return q[0] * UNIT_M[q[1]]


def prim_of(d):
    t = d['t']
    if t == 'mv':
        m = 1.0 if d['q'] is None else metres(d['q'])
        return (d['dir'], m)
    if t == 'dg':
        return ('DG', metres(d['q']), sgn(d['side']) * d['ang'])
    if t == 'tn':
        return ('T', sgn(d['side']) * (d['deg'] if d['deg'] else 90))
    if t in ('sl', 'sd'):
        return ('T', sgn(d['side']) * 15)
    if t == 'sm':
        return (d['dir'], 0.5)
    if t == 'ar':
        return ('T', 180)
    if t == 'st':
        return ('S',)
    if t == 'gl':
        m = metres(d['q'])
        return ('GB', m) if d['dir'] == 'B' else (d['dir'], m)
    raise BuildError('unknown directive %r' % (d,))


def rel_pose(p):
    k = p[0]
    if k == 'F':
        return (p[1], 0.0, 0.0)
    if k == 'B':
        return (-p[1], 0.0, 0.0)
    if k == 'L':
        return (0.0, p[1], 90.0)
    if k == 'R':
        return (0.0, -p[1], -90.0)
    if k == 'DG':
        a = math.radians(p[2])
        return (p[1] * math.cos(a), p[1] * math.sin(a), float(p[2]))
    if k == 'T':
        return (0.0, 0.0, float(p[1]))
    if k == 'GB':
        return (-p[1], 0.0, 180.0)
    if k == 'S':
        return (0.0, 0.0, 0.0)
    raise BuildError('bad primitive %r' % (p,))


def compose(a, b):
    x1, y1, t1 = a
    x2, y2, t2 = b
    c, s = math.cos(math.radians(t1)), math.sin(math.radians(t1))
    return (x1 + c * x2 - s * y2, y1 + s * x2 + c * y2, t1 + t2)


def wrap_deg(t):
    t = math.fmod(t, 360.0)
    if t <= -180.0:
        t += 360.0
    if t > 180.0:
        t -= 360.0
    return t


def pose_from_structure(dirs):
    pose = (0.0, 0.0, 0.0)
    for d in dirs:
        pose = compose(pose, rel_pose(prim_of(d)))
    return (pose[0], pose[1], wrap_deg(pose[2]))


# =====================================================================================
# Independent parser (check b): re-reads each part's wording, replays with complex numbers
# =====================================================================================

class PErr(Exception):
    pass


PW_NUM = {w: i for i, w in enumerate(('zero one two three four five six seven eight nine ten eleven '
                                      'twelve thirteen fourteen fifteen sixteen seventeen eighteen '
                                      'nineteen').split())}
PW_NUM.update({'nought': 0, 'twenty': 20, 'thirty': 30, 'forty': 40, 'fifty': 50, 'sixty': 60,
               'seventy': 70, 'eighty': 80, 'ninety': 90})
P_LEN = {'m': 1.0, 'metre': 1.0, 'metres': 1.0, 'meter': 1.0, 'meters': 1.0, 'cm': 0.01,
         'centimetre': 0.01, 'centimetres': 0.01, 'centimeter': 0.01, 'centimeters': 0.01,
         'ft': 0.3048, 'foot': 0.3048, 'feet': 0.3048, 'inch': 0.0254, 'inches': 0.0254,
         'yd': 0.9144, 'yds': 0.9144, 'yard': 0.9144, 'yards': 0.9144}
P_DEG = {'degree', 'degrees', 'deg', '°'}
P_NUMWORDS = set(PW_NUM) | {'hundred', 'half', 'quarter', 'quarters', 'couple', 'few', 'dozen'}
P_NUMISH = P_NUMWORDS | {'point', 'and', 'a', 'an', 'of'}
P_SOUND_NUM = {'to': 2, 'too': 2, 'for': 4, 'won': 1, 'ate': 8}
P_SOUND_WORD = {'write': 'right', 'rite': 'right', 'wright': 'right', 'foreword': 'forward',
                'tern': 'turn', 'term': 'turn', 'phase': 'face', 'feat': 'feet',
                'decrees': 'degrees', 'meteors': 'meters'}
P_SOUND_BI = {('a', 'head'): 'ahead', ('clock', 'wise'): 'clockwise'}
P_F = {'forward', 'forwards', 'ahead', 'straight', 'front', 'fwd', 'onward', 'onwards'}
P_B = {'back', 'backward', 'backwards', 'reverse', 'retreat', 'rearward', 'rearwards'}
P_L = {'left', 'leftward', 'leftwards', 'counterclockwise', 'anticlockwise', 'ccw'}
P_R = {'right', 'rightward', 'rightwards', 'clockwise', 'cw'}
P_AROUND = {'around', 'round', 'opposite', 'uturn'}
P_BEHIND = {'behind', 'rear'}
P_DIAG = {'diagonal', 'diagonally', 'diag'}
P_TURNV = {'turn', 'rotate', 'spin', 'pivot', 'swivel', 'yaw', 'face', 'veer', 'twist', 'angle'}
P_MOVEV = {'go', 'move', 'drive', 'roll', 'head', 'travel', 'advance', 'proceed', 'scoot', 'creep',
           'edge', 'budge', 'trundle', 'cruise', 'shift', 'slide', 'drift', 'ease', 'nose', 'push',
           'carry', 'zoom', 'translate'}
P_SLIGHT = {'slightly', 'slight', 'bit', 'little', 'touch', 'tad', 'smidge', 'smidgen', 'hair', 'tiny',
            'wee', 'marginally'}
P_STOP = {'stop', 'halt', 'freeze', 'stay', 'remain', 'hold', 'still', 'stopx'}
P_MARK = {'no', 'wait', 'sorry', 'actually', 'oops', 'scratch', 'correction', 'rather', 'instead',
          'nope', 'mean', 'meant'}
P_DIRWORDS = P_F | P_B | P_L | P_R | P_AROUND | P_BEHIND | P_DIAG
P_FUZZY_TARGETS = sorted(w for w in (P_DIRWORDS | P_TURNV | P_MOVEV | P_STOP) if len(w) >= 4)
P_KEYWORDS = (P_DIRWORDS | P_TURNV | P_MOVEV | P_STOP | P_SLIGHT | P_MARK | set(P_LEN) | P_DEG
              | P_NUMISH | set(P_SOUND_WORD))
# ordinary words the parser knows are not misspelt motion words
P_KNOWN = set('''
the your you yourself this that there here where which what with without from into onto over along
across toward towards line heading current have now keep facing direction travel unchanged rotating
place spot side hand ending same please just real quick like race ballerina teddy find ball hid
standing waiting come meet sits make way which need spot want park calling voice located target
waypoint goal charging pad dead more further little nudge rack reel rail table desk cart tank box gate
sharpener hopper sacks malt keg bottling grain skate rental penalty zamboni hose boot helmet lockers
hydrant wrench cabinet shoe machine scoring screen folding coin changer dryer stack lost sock basket
jellyfish feeding otter viewing window coral exhibit prop costume stage managers fly pin line diagonal
take give pull cut flip about counter anti other ever all exactly moving budge whoa get over
'''.split())


def p_osa(a, b):
    la, lb = len(a), len(b)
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


def p_is_digit(t):
    return re.fullmatch(r'\d+(?:\.\d+)?(?:/\d+)?', t) is not None


def p_tokens(text):
    t = text.lower().replace("'", '').replace('’', '')
    return re.findall(r'\d+(?:\.\d+)?(?:/\d+)?|[a-z]+|°', t)


def p_sound(toks):
    out, n, i = [], 0, 0
    while i < len(toks):
        if i + 1 < len(toks) and (toks[i], toks[i + 1]) in P_SOUND_BI and not (
                toks[i + 1] == 'wise' and i > 0 and toks[i - 1] in ('counter', 'anti')):
            out.append(P_SOUND_BI[(toks[i], toks[i + 1])])
            n += 1
            i += 2
            continue
        if toks[i] in P_SOUND_WORD:
            out.append(P_SOUND_WORD[toks[i]])
            n += 1
        else:
            out.append(toks[i])
        i += 1
    return out, n


def p_fuzzy(toks):
    out, n = [], 0
    for t in toks:
        if t.isalpha() and len(t) >= 4 and t not in P_KEYWORDS and t not in P_KNOWN:
            cands = [w for w in P_FUZZY_TARGETS if p_osa(t, w) == 1]
            if len(cands) == 1:
                out.append(cands[0])
                n += 1
                continue
        out.append(t)
    return out, n


def p_merge(toks):
    out, i = [], 0
    while i < len(toks):
        t = toks[i]
        nx = toks[i + 1] if i + 1 < len(toks) else None
        if t in ('counter', 'anti') and nx == 'clockwise':
            out.append('counterclockwise')
            i += 2
        elif t == 'u' and nx == 'turn':
            out.append('uturn')
            i += 2
        elif t == 'about' and nx == 'face':
            out.append('uturn')
            i += 2
        elif t == 'other' and nx == 'way':
            out.append('uturn')
            i += 2
        elif t == 'dont' and nx in ('move', 'budge', 'go'):
            out.append('stopx')
            i += 2
        elif t == 'do' and nx == 'not' and i + 2 < len(toks) and toks[i + 2] == 'move':
            out.append('stopx')
            i += 3
        else:
            out.append(t)
            i += 1
    return out


def p_card(s):
    if not s:
        raise PErr('empty number')
    if len(s) == 1 and p_is_digit(s[0]):
        if '/' in s[0]:
            a, b = s[0].split('/')
            return float(a) / float(b)
        return float(s[0])
    if 'point' in s:
        i = s.index('point')
        whole = p_card(s[:i]) if i else 0.0
        digs = ''.join(str(PW_NUM[w]) for w in s[i + 1:])
        if not digs:
            raise PErr('point without digits')
        return whole + float('0.' + digs)
    cur = 0
    for w in s:
        if w in ('a', 'an'):
            cur = 1
        elif w == 'and':
            continue
        elif w == 'hundred':
            cur = (cur or 1) * 100
        elif w in PW_NUM:
            cur += PW_NUM[w]
        else:
            raise PErr('bad number word %r in %r' % (w, s))
    return float(cur)


def p_value(seg):
    s = list(seg)
    if len(s) >= 2 and s[-1] in ('a', 'an'):
        s = s[:-1]
    if s and s[-1] == 'of':
        s = s[:-1]
    if s in (['a'], ['an']):
        return 1.0
    if len(s) > 1 and s[0] in ('a', 'an') and s[1] not in ('hundred', 'couple', 'few', 'dozen', 'half',
                                                           'quarter'):
        s = s[1:]
    if s in (['a', 'couple'], ['couple']):
        return 2.0
    if s == ['a', 'few']:
        return 3.0
    if s == ['a', 'dozen']:
        return 12.0
    if s in (['half'], ['a', 'half']):
        return 0.5
    if s == ['a', 'quarter']:
        return 0.25
    if len(s) >= 2 and s[-1] in ('quarters', 'quarter') and s[-2] != 'and':
        return p_card(s[:-1]) / 4.0
    suffix = 0.0
    if s[-3:] == ['and', 'a', 'half']:
        suffix, s = 0.5, s[:-3]
    elif s[-3:] == ['and', 'a', 'quarter']:
        suffix, s = 0.25, s[:-3]
    elif s[-3:] == ['and', 'three', 'quarters']:
        suffix, s = 0.75, s[:-3]
    elif len(s) >= 2 and '/' in s[-1] and p_is_digit(s[-2]):
        suffix, s = p_card([s[-1]]), s[:-1]
    return p_card(s) + suffix


def p_quantities(toks, transcript):
    used, lens, degs, ns = set(), [], [], 0
    for u, t in enumerate(toks):
        if t not in P_LEN and t not in P_DEG:
            continue
        j = u - 1
        if transcript and j >= 0 and toks[j] in P_SOUND_NUM:
            val = float(P_SOUND_NUM[toks[j]])
            seg_idx = [j]
            ns += 1
        else:
            while j >= 0 and (toks[j] in P_NUMISH or p_is_digit(toks[j])) and j not in used:
                j -= 1
            seg_idx = list(range(j + 1, u))
            while seg_idx and toks[seg_idx[0]] in ('and', 'of'):
                seg_idx.pop(0)
            if not seg_idx:
                raise PErr('unit %r without a number' % t)
            val = p_value([toks[k] for k in seg_idx])
        after = []
        tail = toks[u + 1:u + 4]
        if tail == ['and', 'a', 'half']:
            val += 0.5
            after = [u + 1, u + 2, u + 3]
        elif tail == ['and', 'a', 'quarter']:
            val += 0.25
            after = [u + 1, u + 2, u + 3]
        used |= set(seg_idx) | set(after) | {u}
        if t in P_LEN:
            lens.append(val * P_LEN[t])
        else:
            degs.append(val)
    for i, t in enumerate(toks):
        if i not in used and (t in P_NUMWORDS or p_is_digit(t)):
            raise PErr('number %r without a unit' % t)
    return lens, degs, used, ns


def p_fields(toks, transcript):
    out, i = [], 0
    while i < len(toks):
        if toks[i] == 'not' and i + 1 < len(toks) and toks[i + 1] in P_DIRWORDS:
            i += 2
            continue
        out.append(toks[i])
        i += 1
    toks = out
    lens, degs, used, ns = p_quantities(toks, transcript)
    rest = [t for i, t in enumerate(toks) if i not in used]
    dirs = set()
    for t in rest:
        if t in P_F:
            dirs.add('F')
        if t in P_B:
            dirs.add('B')
        if t in P_L:
            dirs.add('L')
        if t in P_R:
            dirs.add('R')
        if t in P_AROUND:
            dirs.add('AROUND')
        if t in P_BEHIND:
            dirs.add('BEHIND')
        if t in P_DIAG:
            dirs.add('DIAG')
    f = dict(stop=any(t in P_STOP for t in rest), lens=lens, degs=degs, dirs=dirs,
             turnverb=any(t in P_TURNV for t in rest), slight=any(t in P_SLIGHT for t in rest),
             verb=any(t in P_TURNV or t in P_MOVEV for t in rest))
    if f['stop']:
        dirs.discard('R')   # "stop right there"
    if 'L' in dirs and 'R' in dirs:
        raise PErr('sides contradict')
    if 'F' in dirs and 'B' in dirs:
        raise PErr('forward and backward together')
    if len(lens) > 1 or len(degs) > 1:
        raise PErr('more than one amount in one part')
    return f, ns


def p_resolve(f):
    """-> (turn before, distance along the new heading, turn after) in degrees / metres."""
    dirs = f['dirs']
    side = 1 if 'L' in dirs else (-1 if 'R' in dirs else 0)
    if f['stop']:
        if f['lens'] or f['degs']:
            raise PErr('stop with an amount')
        return (0.0, 0.0, 0.0)
    if 'AROUND' in dirs:
        if f['lens'] or f['degs']:
            raise PErr('turn around with an amount')
        return (180.0, 0.0, 0.0)
    if f['lens']:
        d = f['lens'][0]
        if 'BEHIND' in dirs:
            return (180.0, d, 0.0)
        if f['degs']:
            if not side:
                raise PErr('diagonal angle without side')
            return (side * f['degs'][0], d, 0.0)
        if 'DIAG' in dirs or ('F' in dirs and side):
            if not side:
                raise PErr('diagonal without side')
            return (side * 45.0, d, 0.0)
        if side:
            return (side * 90.0, d, 0.0)
        if 'B' in dirs:
            return (0.0, -d, 0.0)
        return (0.0, d, 0.0)
    if f['degs']:
        if not side:
            raise PErr('angle without side')
        return (side * f['degs'][0], 0.0, 0.0)
    if f['slight']:
        if side:
            return (side * 15.0, 0.0, 0.0)
        if 'B' in dirs:
            return (0.0, -0.5, 0.0)
        return (0.0, 0.5, 0.0)
    if f['turnverb']:
        if not side:
            raise PErr('turn without side')
        return (side * 90.0, 0.0, 0.0)
    if side:
        return (side * 90.0, 1.0, 0.0)
    if 'B' in dirs:
        return (0.0, -1.0, 0.0)
    if 'F' in dirs:
        return (0.0, 1.0, 0.0)
    raise PErr('no motion found')


def p_marker_index(toks):
    for i, t in enumerate(toks):
        if t in P_MARK:
            return i
        if t == 'make' and i + 1 < len(toks) and toks[i + 1] in ('that', 'it'):
            return i
    return None


def p_merge_correction(fa, fb):
    b_dir = bool(fb['dirs'])
    b_amt = bool(fb['lens'] or fb['degs'])
    b_verb = fb['verb'] or fb['slight'] or fb['stop']
    if b_dir and (b_amt or b_verb):
        return fb
    if b_amt and not b_dir:
        g = dict(fa)
        if fb['lens'] and not fa['lens']:
            raise PErr('length correction of a non-translation')
        if fb['degs'] and not (fa['degs'] or fa['turnverb']):
            raise PErr('angle correction of a non-turn')
        g['lens'], g['degs'] = fb['lens'], fb['degs']
        return g
    if b_dir and not b_amt:
        g = dict(fa)
        g['dirs'] = set(fb['dirs'])
        return g
    raise PErr('correction with no content')


def parse_row(parts, conns, whole):
    """Re-read each part's wording; returns (pose, n_soundalikes, n_typos, triples).

    Whether the row is a speech-recogniser transcript is read off the whole command
    (lower-case letters and single spaces only)."""
    transcript = re.fullmatch(r'[a-z]+( [a-z]+)*', whole) is not None
    triples, ns, nf = [], 0, 0
    for part in parts:
        toks = p_tokens(part)
        if transcript:
            toks, n = p_sound(toks)
            ns += n
        else:
            toks, n = p_fuzzy(toks)
            nf += n
        toks = p_merge(toks)
        k = p_marker_index(toks)
        if k is None:
            f, n = p_fields(toks, transcript)
            ns += n
        else:
            a_toks = toks[:k]
            b_toks = [t for t in toks[k:] if t not in P_MARK and t not in ('i', 'that', 'it', 'or', 'make')]
            fa, n1 = p_fields(a_toks, transcript)
            fb, n2 = p_fields(b_toks, transcript)
            ns += n1 + n2
            p_resolve(fa)
            f = p_merge_correction(fa, fb)
        triples.append(p_resolve(f))
    order = list(range(len(parts)))
    for i, c in enumerate(conns):
        ct = p_tokens(c)
        if 'but' in ct and ('first' in ct or 'before' in ct):
            order[i], order[i + 1] = order[i + 1], order[i]
    pos, head = 0j, 0.0
    for i in order:
        t1, dist, t2 = triples[i]
        head += t1
        pos += dist * cmath.exp(1j * math.radians(head))
        head += t2
    h = math.fmod(head, 360.0)
    if h <= -180.0:
        h += 360.0
    if h > 180.0:
        h -= 360.0
    return (pos.real, pos.imag, h), ns, nf, [triples[i] for i in order]


# =====================================================================================
# Rendering
# =====================================================================================

def to_transcript(s):
    if re.search(r'[0-9°/&]', s):
        raise BuildError('digit or symbol in spoken text: %r' % s)
    s = s.lower().replace("'", '').replace('’', '')
    s = re.sub(r'[^a-z]+', ' ', s)
    return ' '.join(s.split())


class Ctx:
    def __init__(self, rng, mode, sp, st):
        self.rng, self.mode, self.sp, self.st = rng, mode, sp, st
        self.dp = sp['digits'] if mode == 't' else 0.0
        self.inner = False      # True inside sequences and corrections

    def ch(self, seq):
        return self.rng.choice(seq)

    def Q(self, q):
        return len_phrase(self.rng, q[0], q[1], self.mode, self.dp)

    def A(self, a):
        return deg_phrase(self.rng, a, self.mode, self.dp)

    def AA(self, a):
        return deg_adj(self.rng, a, self.mode, self.dp)

    def cw(self, side):
        if side == 'R':
            return 'clockwise'
        if self.mode == 't':
            return self.ch(['counterclockwise', 'counter-clockwise', 'anticlockwise', 'anti-clockwise'])
        return self.ch(['counterclockwise', 'counter clockwise', 'anticlockwise', 'anti clockwise'])

    def ok(self, t):
        if t.startswith('T|'):
            return self.mode == 't'
        if t.startswith('S|'):
            return not self.inner
        return True

    def pick(self, pool, key=None, extra_p=0.45):
        ex = EXTRA.get(self.sp['name'], {}).get(key, []) if key else []
        ex = [t for t in ex if self.ok(t)]
        if ex and self.rng.random() < extra_p:
            pool = ex
        return self.ch([t for t in pool if self.ok(t)])


def fill(tpl, prov):
    tpl = tpl[2:] if tpl[:2] in ('T|', 'S|') else tpl
    keys = re.findall(r'\{(\w+)\}', tpl)
    vals = {}
    for k in keys:
        if k not in vals:
            vals[k] = prov[k]()
    return tpl.format(**vals)


def sidew(side):
    return 'left' if side == 'L' else 'right'


def fix_articles(text):
    return re.sub(r"\b([Aa]) (?=[aeiAEI]|o(?!ne)|8|11\b|11-|18\b|18-)", r'\1n ', text)


def render(d, c):
    return fix_articles(render_raw(d, c))


def render_raw(d, c):
    t = d['t']
    S = sidew(d['side']) if 'side' in d else (sidew(d['dir']) if d.get('dir') in ('L', 'R') else '')
    prov = {
        'Q': lambda: c.Q(d['q']),
        'S': lambda: S,
        'CW': lambda: c.cw(d['side'] if 'side' in d else d['dir']),
        'CWAB': lambda: 'CW' if (d.get('side') or d.get('dir')) == 'R' else 'CCW',
        'A': lambda: c.A(d['deg'] if t == 'tn' else d['ang']),
        'A45': lambda: c.A(45),
        'AA': lambda: c.AA(d['deg']),
    }
    if t == 'mv':
        dr = d['dir']
        if dr == 'F':
            prov['v'] = lambda: c.ch(VF)
            if d['q'] is None:
                tpl = c.pick(T_F_NODIST)
            elif d.get('nodir'):
                tpl = c.pick(T_F_NODIR)
            else:
                tpl = c.pick(T_F, 'F')
        elif dr == 'B':
            prov['v'] = lambda: c.ch(VB)
            tpl = c.pick(T_B_NODIST) if d['q'] is None else c.pick(T_B, 'B')
        else:
            prov['v'] = lambda: c.ch(VS)
            tpl = c.pick(T_S_NODIST) if d['q'] is None else c.pick(T_S, 'S')
        return fill(tpl, prov)
    if t == 'dg':
        prov['v'] = lambda: c.ch(['go', 'move', 'drive', 'head', 'roll', 'travel'])
        tpl = c.pick(T_DG_SAID) if d['ang'] != 45 else c.pick(T_DG)
        return fill(tpl, prov)
    if t == 'tn':
        tpl = c.pick(T_TA, 'TA') if d['deg'] else c.pick(T_TN)
        return fill(tpl, prov)
    if t == 'sl':
        return fill(c.pick(T_SL), prov)
    if t == 'sd':
        return fill(c.pick(T_SD), prov)
    if t == 'sm':
        return fill(c.pick(T_SM_F if d['dir'] == 'F' else T_SM_B), prov)
    if t == 'ar':
        return fill(c.pick(T_AR), prov)
    if t == 'st':
        return fill(c.pick(T_ST), prov)
    if t == 'gl':
        key = 'S' if d['dir'] in ('L', 'R') else d['dir']
        obj = d['obj']
        prov['P'] = lambda: fill(c.ch(P_GOAL[key]), prov)
        prov['o'] = lambda: obj
        prov['O'] = lambda: obj[0].upper() + obj[1:]
        return fill(c.pick(T_GL, 'GL'), prov)
    raise BuildError('cannot render %r' % (d,))


# =====================================================================================
# Row specifications
# =====================================================================================

GOAL_Q = {'m': [1, 1.5, 2, 2, 2.5, 3, 3, 3.5, 4, 4.5, 5, 5.5], 'ft': [4, 5, 6, 8, 10, 12, 15],
          'yd': [2, 3, 4, 5, 6]}
GOAL_W = [('m', 60), ('ft', 25), ('yd', 15)]


def pick_q(rng, long=False, goal=False):
    if goal:
        u = wchoice(rng, GOAL_W)
        return (rng.choice(GOAL_Q[u]), u)
    u = wchoice(rng, LONG_W if long else PLAIN_W)
    return (rng.choice((LONG_Q if long else PLAIN_Q)[u]), u)


def rand_simple(rng, kinds):
    k = rng.choice(kinds)
    if k == 'mvF':
        return dict(t='mv', dir='F', q=pick_q(rng))
    if k == 'mvB':
        return dict(t='mv', dir='B', q=pick_q(rng))
    if k == 'mvL':
        return dict(t='mv', dir='L', q=pick_q(rng))
    if k == 'mvR':
        return dict(t='mv', dir='R', q=pick_q(rng))
    if k == 'mvN':
        return dict(t='mv', dir='F', q=pick_q(rng), nodir=True)
    if k == 'tnA':
        return dict(t='tn', side=rng.choice('LR'), deg=rng.choice(TURN_ANGLES))
    if k == 'tnN':
        return dict(t='tn', side=rng.choice('LR'), deg=None)
    if k == 'ar':
        return dict(t='ar')
    if k == 'sl':
        return dict(t='sl', side=rng.choice('LR'))
    if k == 'sm':
        return dict(t='sm', dir=rng.choice('FFB'))
    if k == 'dg':
        return dict(t='dg', side=rng.choice('LR'), q=pick_q(rng), ang=45)
    raise BuildError(k)


SEQ_KINDS = [('mvF', 22), ('mvB', 7), ('mvL', 10), ('mvR', 10), ('mvN', 4), ('tnA', 16), ('tnN', 14),
             ('ar', 6), ('sl', 5), ('sm', 4), ('dg', 5)]
TURNISH = {'tnA', 'tnN', 'ar', 'sl'}


def seq_dirs(rng, n):
    while True:
        ks = [wchoice(rng, SEQ_KINDS) for _ in range(n)]
        if any(ks[i] == ks[i + 1] for i in range(n - 1)):
            continue
        if any(ks[i] in TURNISH and ks[i + 1] in TURNISH for i in range(n - 1)):
            continue
        if all(k in TURNISH for k in ks):
            continue
        ds = [rand_simple(rng, [k]) for k in ks]
        x, y, _ = pose_from_structure(ds)
        if math.hypot(x, y) <= 12.0:
            return ds


def make_specs(rng):
    specs = []
    for i in range(18):
        if i < 2:
            specs.append(('forward', [dict(t='mv', dir='F', q=None)], None))
        elif i < 4:
            specs.append(('forward', [dict(t='mv', dir='F', q=pick_q(rng), nodir=True)], None))
        else:
            specs.append(('forward', [dict(t='mv', dir='F', q=pick_q(rng))], None))
    for i in range(14):
        specs.append(('backward', [dict(t='mv', dir='B', q=None if i < 1 else pick_q(rng))], None))
    for kind, dr in (('left', 'L'), ('right', 'R')):
        for i in range(14):
            specs.append((kind, [dict(t='mv', dir=dr, q=None if i < 2 else pick_q(rng))], None))
    for i in range(15):
        specs.append(('diagonal', [dict(t='dg', side='LR'[i % 2], q=pick_q(rng),
                                        ang=DIAG_SAID[i] if i < 4 else 45)], None))
    for i in range(28):
        specs.append(('turn', [dict(t='tn', side='LR'[i % 2],
                                    deg=None if i < 8 else rng.choice(TURN_ANGLES))], None))
    for i in range(15):
        specs.append(('slight_turn', [dict(t='sl', side='LR'[i % 2])], None))
    for i in range(15):
        specs.append(('side_amount', [dict(t='sd', side='RL'[i % 2])], None))
    for i in range(15):
        specs.append(('small_move', [dict(t='sm', dir='F' if i < 10 else 'B')], None))
    for i in range(6):
        specs.append(('turn_around', [dict(t='ar')], None))
    for i in range(6):
        specs.append(('stop', [dict(t='st')], None))
    long_dirs = ['F'] * 10 + ['B'] * 5 + ['L'] * 5 + ['R'] * 5 + ['DG'] * 5
    for i, dr in enumerate(long_dirs):
        if dr == 'DG':
            specs.append(('long_move', [dict(t='dg', side='LR'[i % 2], q=pick_q(rng, True), ang=45)], None))
        else:
            specs.append(('long_move', [dict(t='mv', dir=dr, q=pick_q(rng, True))], None))
    goal_dirs = ['F'] * 9 + ['B'] * 9 + ['L'] * 9 + ['R'] * 8
    for dr in goal_dirs:
        specs.append(('implicit_goal', [dict(t='gl', dir=dr, q=pick_q(rng, goal=True), obj=None)], None))
    ctypes = ['dir'] * 5 + ['amt'] * 5 + ['full'] * 5
    for ct in ctypes:
        specs.append(('correction', None, ct))
    for _ in range(40):
        specs.append(('sequence2', None, 2))
    for _ in range(20):
        specs.append(('sequence3', None, 3))
    return specs


def make_correction(rng, ctype):
    """-> (final directive, original directive); the correction must change the pose."""
    while True:
        fin, a = make_correction1(rng, ctype)
        pf, pa = pose_from_structure([fin]), pose_from_structure([a])
        if max(abs(pf[0] - pa[0]), abs(pf[1] - pa[1]), abs(wrap_deg(pf[2] - pa[2]))) > 0.05:
            return fin, a


def make_correction1(rng, ctype):
    if ctype == 'dir':
        k = rng.choice(['mvL', 'mvR', 'mvL', 'mvR', 'mvF', 'tnA', 'tnA', 'tnN'])
        a = rand_simple(rng, [k])
        fin = dict(a)
        if a['t'] == 'mv':
            fin['dir'] = {'L': 'R', 'R': 'L', 'F': 'B', 'B': 'F'}[a['dir']]
        else:
            fin['side'] = 'R' if a['side'] == 'L' else 'L'
        return fin, a
    if ctype == 'amt':
        k = rng.choice(['mvF', 'mvF', 'mvB', 'mvL', 'mvR', 'tnA', 'tnA'])
        a = rand_simple(rng, [k])
        fin = dict(a)
        if a['t'] == 'mv':
            while True:
                q2 = (rng.choice(PLAIN_Q[a['q'][1]]), a['q'][1])
                if q2[0] != a['q'][0]:
                    break
            fin['q'] = q2
        else:
            while True:
                d2 = rng.choice(TURN_ANGLES)
                if d2 != a['deg']:
                    break
            fin['deg'] = d2
        return fin, a
    while True:
        a = rand_simple(rng, ['mvF', 'mvL', 'mvR', 'tnA', 'tnN', 'mvB'])
        fin = rand_simple(rng, ['mvF', 'mvL', 'mvR', 'tnA', 'tnN', 'mvB', 'ar'])
        if (a['t'], a.get('dir'), a.get('side')) != (fin['t'], fin.get('dir'), fin.get('side')):
            return fin, a


# =====================================================================================
# Assembly
# =====================================================================================

END_RE = re.compile(r'[.!?)]$')
TRANSCRIPT_RE = re.compile(r'[a-z]+( [a-z]+)*')


def assemble(segs, transcript):
    out, spans = '', []
    for role, text in segs:
        if transcript:
            text = to_transcript(text)
        if not text:
            continue
        if not transcript and out:
            if out[-1] in '.!?':
                text = text[0].upper() + text[1:]
            elif out[-1] == ',' and not re.match(r"I\b|I'", text):
                text = text[0].lower() + text[1:]
        if out and text[0] not in ',.;:!?':
            out += ' '
        start = len(out)
        out += text
        spans.append((role, start, len(out)))
    return out, spans


def word_set_of_generator():
    words = set()

    def add(s):
        for w in re.findall(r'[a-z]+', s.lower().replace("'", '')):
            words.add(w)
    for pool in (T_F, T_F_NODIR, T_F_NODIST, T_B, T_B_NODIST, T_S, T_S_NODIST, T_DG, T_DG_SAID, T_TA,
                 T_TN, T_SL, T_SD, T_SM_F, T_SM_B, T_AR, T_ST, T_GL, SEQ2_CONN, REV_CONN, CT_DIR,
                 CT_AMT, CT_FULL, GENERIC_REMARKS, VF, VB, VS):
        for s in pool:
            add(s)
    for v in P_GOAL.values():
        for s in v:
            add(s)
    for sp in EXTRA.values():
        for v in sp.values():
            for s in v:
                add(s)
    for st in SETTINGS:
        for s in st['frames'] + st['remarks'] + st['objects']:
            add(s)
    for sp in SPEAKERS:
        for s, _ in sp['pre'] + sp['post']:
            add(s)
    for pat in SEQ3_PAT:
        for s in pat:
            add(s)
    for ud in UNIT_NAMES.values():
        for v in ud.values():
            for s in v:
                add(s)
    for w in ONES + TENS:
        add(w)
    add('hundred couple few dozen half quarter quarters point and a of clockwise counterclockwise '
        'anticlockwise lift lefts rights turns moves spins face fact lest loft rift rigs rite write '
        'tern turf torn burn tun tour town tuna mode mote more love mine dive drove rove')
    return words


GEN_WORDS = word_set_of_generator()


def gen_osa(a, b):
    # generator-side edit distance (optimal string alignment)
    prev2 = None
    prev = list(range(len(b) + 1))
    for i in range(1, len(a) + 1):
        cur = [i] + [0] * len(b)
        for j in range(1, len(b) + 1):
            c = 0 if a[i - 1] == b[j - 1] else 1
            cur[j] = min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + c)
            if prev2 is not None and i > 1 and j > 1 and a[i - 1] == b[j - 2] and a[i - 2] == b[j - 1]:
                cur[j] = min(cur[j], prev2[j - 2] + 1)
        prev2, prev = prev, cur
    return prev[len(b)]


def typo_variants(w):
    vs = []
    for i in range(1, len(w) - 1):
        if w[i] != w[i + 1]:
            vs.append(w[:i] + w[i + 1] + w[i] + w[i + 2:])
    for i in range(1, len(w)):
        vs.append(w[:i] + w[i + 1:])
    if len(w) >= 6:
        for i in range(1, len(w)):
            for nb in KEYNB.get(w[i], ''):
                vs.append(w[:i] + nb + w[i + 1:])
    out = []
    for v in vs:
        if v in out or v == w or len(v) < 4 or v in GEN_WORDS:
            continue
        if gen_osa(v, w) != 1:
            continue
        if any(gen_osa(v, x) <= 1 for x in GEN_MOTION if x != w):
            continue
        out.append(v)
    return out


def apply_typo(rng, text):
    cands = []
    for m in re.finditer(r'[A-Za-z]+', text):
        w = m.group(0).lower()
        if w in GEN_MOTION and len(w) >= 4:
            cands.append((m.start(), m.end(), w))
    rng.shuffle(cands)
    for s, e, w in cands:
        vs = typo_variants(w)
        if vs:
            v = rng.choice(vs)
            if text[s].isupper():
                v = v[0].upper() + v[1:]
            return text[:s] + v + text[e:]
    return None


MISHEAR_WORD = {'right': ['write', 'rite'], 'forward': ['foreword'], 'turn': ['tern', 'term'],
                'face': ['phase'], 'feet': ['feat'], 'degrees': ['decrees'], 'meters': ['meteors'],
                'metres': ['meteors']}
MISHEAR_NUM = {'two': ['to', 'too'], 'four': ['for'], 'one': ['won'], 'eight': ['ate']}
SPOKEN_UNITS = {'meters', 'metres', 'meter', 'metre', 'feet', 'foot', 'inches', 'inch', 'yards', 'yard',
                'centimeters', 'centimetres', 'centimeter', 'centimetre', 'degrees', 'degree'}
NUMBERISH = set(ONES) | set(TENS) | {'hundred', 'and', 'point'}


def apply_mishear(rng, text):
    toks = text.split()
    cands = []
    for i, w in enumerate(toks):
        prev = toks[i - 1] if i else ''
        nxt = toks[i + 1] if i + 1 < len(toks) else ''
        if w in MISHEAR_WORD:
            if w == 'turn' and prev == 'u':
                continue
            for r in MISHEAR_WORD[w]:
                cands.append((i, [r]))
        if w == 'ahead':
            cands.append((i, ['a', 'head']))
        if w == 'clockwise' and prev not in ('counter', 'anti'):
            cands.append((i, ['clock', 'wise']))
        if w in MISHEAR_NUM and nxt in SPOKEN_UNITS and prev not in NUMBERISH:
            for r in MISHEAR_NUM[w]:
                cands.append((i, [r]))
    if not cands:
        return None
    groups = sorted(set(' '.join(rep) for _, rep in cands))
    g = rng.choice(groups)
    i, rep = rng.choice([cd for cd in cands if ' '.join(cd[1]) == g])
    return ' '.join(toks[:i] + rep + toks[i + 1:])


def starts_with_verb(text):
    m = re.match(r'[A-Za-z]+', text)
    return bool(m) and m.group(0).lower() in IMPERATIVE


def render_row(rng, idx, kind, dirs, extra, mode, flaw):
    sp = SPEAKERS[idx % len(SPEAKERS)]
    st = SETTINGS[idx % len(SETTINGS)]
    c = Ctx(rng, mode, sp, st)
    spoken = mode == 's'
    body = []           # list of (role, text)
    meta = {}
    c.inner = kind in ('correction', 'sequence2', 'sequence3')
    if kind == 'correction':
        fin, a = dirs[0], extra
        a_txt = render(a, c)
        ctype = dirs[1]
        if ctype == 'dir':
            if fin['t'] == 'mv' and fin['dir'] in ('F', 'B'):
                b = {'F': c.ch(['forwards', 'forward']), 'B': c.ch(['backwards', 'in reverse', 'backward'])}[fin['dir']]
                x = 'forwards' if a['dir'] == 'F' else 'backwards'
            else:
                sd = fin['dir'] if fin['t'] == 'mv' else fin['side']
                b = c.ch(['{S}', 'to the {S}', 'the {S}', '{S}']).format(S=sidew(sd))
                x = sidew('L' if sd == 'R' else 'R')
            tpl = c.ch(CT_DIR)
            txt = tpl.format(A=a_txt, B=b, X=x)
        elif ctype == 'amt':
            q2 = c.Q(fin['q']) if fin['t'] == 'mv' else c.A(fin['deg'])
            txt = c.ch(CT_AMT).format(A=a_txt, Q2=q2)
        else:
            txt = c.ch(CT_FULL).format(A=a_txt, B=render(fin, c))
        body.append(('part0', txt))
        dirs = [fin]
    elif kind in ('sequence2', 'sequence3'):
        texts = [render(d, c) for d in dirs]
        if kind == 'sequence2':
            if extra == 'rev':
                # text order: second executed first
                body = [('part0', texts[1]), ('conn0', c.ch(REV_CONN)), ('part1', texts[0])]
            else:
                body = [('part0', texts[0]), ('conn0', c.ch(SEQ2_CONN)), ('part1', texts[1])]
        else:
            pats = [p for p in SEQ3_PAT if not spoken or (re.search('[a-z]', p[1]) and re.search('[a-z]', p[2]))]
            lead, c1, c2 = c.ch(pats)
            body = [('lead', lead), ('part0', texts[0]), ('conn0', c1), ('part1', texts[1]),
                    ('conn1', c2), ('part2', texts[2])]
    else:
        if kind == 'implicit_goal':
            dirs[0]['obj'] = c.ch(st['objects'])
        body.append(('part0', render(dirs[0], c)))

    # flaws (on one part)
    part_roles = [r for r, _ in body if r.startswith('part')]
    if spoken:
        body = [(r, to_transcript(t)) for r, t in body]
    else:
        body = [(r, fix_articles(re.sub(r'([.!?] )([a-z])', lambda m: m.group(1) + m.group(2).upper(), t)))
                for r, t in body]
    if flaw:
        order = list(part_roles)
        rng.shuffle(order)
        done = False
        for role in order:
            k = [r for r, _ in body].index(role)
            new = apply_mishear(rng, body[k][1]) if flaw == 'mishear' else apply_typo(rng, body[k][1])
            if new is not None:
                body[k] = (role, new)
                done = True
                break
        if not done:
            return None

    # fillers
    segs = []
    framed = rng.random() < 0.3
    if framed:
        segs.append(('frame', c.ch(st['frames'])))
    first_part_text = [t for r, t in body if r != 'lead' and t][0]
    has_lead = any(r == 'lead' and t for r, t in body)
    question = False
    if rng.random() < sp['p_pre'] * (0.5 if framed else 1.0):
        opts = [p for p in sp['pre'] if p[1] == '' or (
            not has_lead and kind != 'correction' and starts_with_verb(first_part_text)
            and kind not in ('implicit_goal', 'stop'))]
        if opts:
            pre, flag = c.ch(opts)
            segs.append(('pre', pre))
            question = flag == 'vq'
    segs += body
    if question and not spoken:
        segs.append(('punct', '?'))
    remark = None
    if sp['name'] == 'remark-adder':
        remark = c.ch(st['remarks'] + GENERIC_REMARKS)
    elif rng.random() < 0.22:
        remark = c.ch(st['remarks'])
    if remark:
        segs.append(('remark', remark))
    if sp['post'] and rng.random() < sp['p_post']:
        post = c.ch(sp['post'])[0]
        last = segs[-1][1]
        if not spoken and post[0].isupper() and last[-1] not in '.!?':
            segs.append(('punct', '!' if sp['name'] in ('child', 'impatient person') else '.'))
        segs.append(('post', post))
    text, spans = assemble(segs, spoken)
    if not spoken:
        if rng.random() < sp['low']:
            text = text[0].lower() + text[1:]
        else:
            text = text[0].upper() + text[1:]
        if not END_RE.search(text) and sp['name'] not in ('teenager', 'terse operator'):
            text += '!' if sp['name'] in ('child', 'impatient person') else '.'
        if TRANSCRIPT_RE.fullmatch(text):
            text += '.'
    return dict(text=text, spans=spans, kind=kind, dirs=dirs, spoken=spoken, flaw=flaw,
                speaker=sp['name'], setting=st['name'])


# =====================================================================================
# Checks
# =====================================================================================

def check_tokens(s):
    return re.findall(r'[a-z]+|\d+|°', s.lower().replace("'", '').replace('’', ''))


def fmt4(v):
    s = '%.4f' % v
    return '0.0000' if s == '-0.0000' else s


def fmt_theta(t):
    s = fmt4(wrap_deg(t))
    return '180.0000' if s == '-180.0000' else s


def check_row(r):
    text, spans = r['text'], r['spans']
    parts = [text[a:b] for role, a, b in spans if role.startswith('part')]
    conn_by = {role: text[a:b] for role, a, b in spans if role.startswith('conn')}
    conns = [conn_by.get('conn%d' % i, '') for i in range(len(parts) - 1)]
    nparts = len(r['dirs'])
    expect = {'sequence2': 2, 'sequence3': 3}.get(r['kind'], 1)
    if nparts != expect or len(parts) != expect:
        raise BuildError('parts mismatch: %s' % r['kind'])
    # coverage: spans tile the text
    pos = 0
    for role, a, b in spans:
        if text[pos:a].strip():
            raise BuildError('uncovered text %r' % text[pos:a])
        pos = b
    tail = text[pos:]
    if tail.strip(' .!?'):
        raise BuildError('uncovered tail %r' % tail)
    # filler / framing / remarks / connectors carry nothing
    for role, a, b in spans:
        if role.startswith('part'):
            continue
        toks = check_tokens(text[a:b])
        banned = BANNED_CONN if role in ('conn0', 'conn1', 'lead') else BANNED_FILLER
        bad = [t for t in toks if t in banned or t.isdigit()]
        if bad:
            raise BuildError('filler %r carries %r in %r' % (role, bad, text))
    # pose (a) from structure
    pa = pose_from_structure(r['dirs'])
    # pose (b) from wording
    try:
        pb, ns, nf, triples = parse_row(parts, conns, text)
    except PErr as e:
        raise BuildError('parser failed (%s) on %r' % (e, text))
    dth = wrap_deg(pa[2] - pb[2])
    if abs(pa[0] - pb[0]) > 1e-9 or abs(pa[1] - pb[1]) > 1e-9 or abs(dth) > 1e-9:
        raise BuildError('pose mismatch %r vs %r for %r (%s)' % (pa, pb, text, r['kind']))
    if r['spoken']:
        if not TRANSCRIPT_RE.fullmatch(text):
            raise BuildError('bad transcript %r' % text)
        if ns != (1 if r['flaw'] == 'mishear' else 0):
            raise BuildError('mishearing count %d for %r' % (ns, text))
    else:
        if TRANSCRIPT_RE.fullmatch(text):
            raise BuildError('typed row looks like a transcript %r' % text)
        if nf != (1 if r['flaw'] == 'typo' else 0):
            raise BuildError('typo count %d for %r' % (nf, text))
    # translation ranges
    for d in r['dirs']:
        p = prim_of(d)
        if p[0] in ('F', 'B', 'L', 'R', 'DG', 'GB'):
            m = p[1]
            if not (0.1 - 1e-12 <= m <= 12 + 1e-12):
                raise BuildError('translation out of range %r' % text)
            if r['kind'] == 'long_move':
                if not (6 - 1e-12 <= m <= 12 + 1e-12):
                    raise BuildError('long move not 6-12 m: %r' % text)
            elif m >= 6:
                raise BuildError('plain move >= 6 m: %r' % text)
    if math.hypot(pa[0], pa[1]) > 12 + 1e-9:
        raise BuildError('end point beyond 12 m: %r' % text)
    return pa


def norm_key(s):
    return ' '.join(re.sub(r'[^a-z0-9°]+', ' ', s.lower().replace("'", '')).split())


# =====================================================================================
# Build
# =====================================================================================

def build():
    rng = random.Random(SEED)
    specs = make_specs(rng)
    rng.shuffle(specs)
    n = len(specs)
    if n != N_ROWS:
        raise BuildError('spec count %d' % n)
    transcript_idx = set(rng.sample(range(n), N_TRANSCRIPT))
    t_list = sorted(i for i in transcript_idx if specs[i][0] != 'stop')
    mishear_idx = set(rng.sample(t_list, N_MISHEAR))
    typed_list = sorted(i for i in range(n) if i not in transcript_idx and specs[i][0] != 'stop')
    typo_idx = set(rng.sample(typed_list, N_TYPO))
    rev_budget = 5
    rows, seen = [], set()
    for i, (kind, dirs0, extra0) in enumerate(specs):
        mode = 's' if i in transcript_idx else 't'
        flaw = 'mishear' if i in mishear_idx else ('typo' if i in typo_idx else None)
        for attempt in range(400):
            if kind == 'correction':
                fin, a = make_correction(rng, extra0)
                dirs, extra = [fin, extra0], a
            elif kind in ('sequence2', 'sequence3'):
                dirs = seq_dirs(rng, extra0)
                extra = None
                if kind == 'sequence2' and rev_budget > 0 and rng.random() < 0.15:
                    extra = 'rev'
            else:
                dirs = [dict(d) for d in dirs0]
                extra = None
                if attempt >= 30 and dirs[0].get('q') is not None:
                    # the drawn amount offers no place for the flaw: draw another
                    dirs[0]['q'] = pick_q(rng, long=kind == 'long_move', goal=kind == 'implicit_goal')
            r = render_row(rng, i, kind, dirs, extra, mode, flaw)
            if r is None:
                continue
            key = norm_key(r['text'])
            if key in seen:
                continue
            seen.add(key)
            if extra == 'rev':
                rev_budget -= 1
            break
        else:
            raise BuildError('could not render row %d (%s)' % (i, kind))
        rows.append(r)

    # ---- checks ----
    counts = {}
    for r in rows:
        counts[r['kind']] = counts.get(r['kind'], 0) + 1
    for k, q in QUOTAS:
        if counts.get(k, 0) != q:
            raise BuildError('quota %s: %d != %d' % (k, counts.get(k, 0), q))
    if sum(q for _, q in QUOTAS) != N_ROWS or len(rows) != N_ROWS:
        raise BuildError('row count')
    keys = [norm_key(r['text']) for r in rows]
    if len(set(keys)) != len(keys):
        raise BuildError('duplicate commands')
    if sum(r['spoken'] for r in rows) != N_TRANSCRIPT:
        raise BuildError('transcript count')
    if sum(r['flaw'] == 'mishear' for r in rows) != N_MISHEAR:
        raise BuildError('mishearing count')
    if sum(r['flaw'] == 'typo' for r in rows) != N_TYPO:
        raise BuildError('typo count')
    if any(r['flaw'] == 'mishear' and not r['spoken'] for r in rows):
        raise BuildError('mishearing on a typed row')
    if any(r['flaw'] == 'typo' and r['spoken'] for r in rows):
        raise BuildError('typo on a transcript')
    for st in SETTINGS:
        for o in st['objects']:
            bad = [t for t in check_tokens(o) if t in BANNED_FILLER]
            if bad:
                raise BuildError('object %r carries %r' % (o, bad))
    lines = [HEADER]
    debug = os.environ.get('PROBE_N_DEBUG')
    errors = []
    for r in rows:
        if '\t' in r['text'] or '\n' in r['text']:
            raise BuildError('tab/newline in command')
        if debug:
            try:
                pa = check_row(r)
            except BuildError as e:
                print('ERR', e)
                errors.append(e)
                continue
        else:
            pa = check_row(r)
        lines.append('\t'.join([r['text'], fmt4(pa[0]), fmt4(pa[1]), fmt_theta(pa[2]),
                                str(len(r['dirs'])), r['kind']]))
    if errors:
        raise BuildError('%d rows failed the checks' % len(errors))
    return ('\n'.join(lines) + '\n').encode('utf-8'), rows


def main():
    data1, rows = build()
    data2, _ = build()
    if data1 != data2:
        raise BuildError('build is not deterministic')
    with open(OUT_PATH, 'wb') as fh:
        fh.write(data1)
    kinds = {}
    for r in rows:
        kinds[r['kind']] = kinds.get(r['kind'], 0) + 1
    print('wrote %s: %d rows' % (OUT_PATH, len(rows)))
    print('kinds:', ', '.join('%s=%d' % (k, kinds[k]) for k, _ in QUOTAS))
    print('transcripts=%d mishearings=%d typos=%d' % (
        sum(r['spoken'] for r in rows), sum(r['flaw'] == 'mishear' for r in rows),
        sum(r['flaw'] == 'typo' for r in rows)))
    sp = {}
    for r in rows:
        sp[r['speaker']] = sp.get(r['speaker'], 0) + 1
    print('speakers:', ', '.join('%s=%d' % (s['name'], sp.get(s['name'], 0)) for s in SPEAKERS))
    print('settings:', ', '.join(s['name'] for s in SETTINGS))


if __name__ == '__main__':
    try:
        main()
    except BuildError as e:
        print('BUILD FAILED: %s' % e, file=sys.stderr)
        sys.exit(1)
