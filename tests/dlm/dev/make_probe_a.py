#!/usr/bin/env python3
"""Generate probe_a_commands.tsv: English robot commands with ground-truth final poses
computed (not typed) from a structured description, per COMMANDS.md."""
import math
import os
import random

R = random.Random(20240611)
OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "probe_a_commands.tsv")

UNIT_M = {"m": 1.0, "ft": 0.3048, "cm": 0.01, "in": 0.0254, "yd": 0.9144}

ONES = ["zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten",
        "eleven", "twelve", "thirteen", "fourteen", "fifteen", "sixteen", "seventeen",
        "eighteen", "nineteen"]
TENS = ["", "", "twenty", "thirty", "forty", "fifty", "sixty", "seventy", "eighty", "ninety"]


def int_words(n):
    assert 0 <= n < 1000 and n == int(n)
    n = int(n)
    if n < 20:
        return ONES[n]
    if n < 100:
        t, o = divmod(n, 10)
        if o == 0:
            return TENS[t]
        return TENS[t] + R.choice(["-", "-", " "]) + ONES[o]
    h, rest = divmod(n, 100)
    head = (R.choice(["a hundred", "one hundred"]) if h == 1 else ONES[h] + " hundred")
    if rest == 0:
        return head
    return head + R.choice([" and ", " and ", " "]) + int_words(rest)


def fmt_num(v):
    s = ("%.3f" % v).rstrip("0").rstrip(".")
    return s


UNIT_NAMES = {
    "m": (["meter", "metre"], ["meters", "metres"], ["m", "m", "m"]),
    "ft": (["foot"], ["feet"], ["ft", "feet", "foot"]),
    "cm": (["centimeter", "centimetre"], ["centimeters", "centimetres"], ["cm"]),
    "in": (["inch"], ["inches"], []),
    "yd": (["yard"], ["yards"], []),
}


def qty_words(v, unit):
    sing = R.choice(UNIT_NAMES[unit][0])
    plur = R.choice(UNIT_NAMES[unit][1])
    whole = int(math.floor(v + 1e-9))
    frac = round(v - whole, 3)
    if v == 1:
        return R.choice(["a ", "one "]) + sing
    if v == 0.5 and unit in ("m", "ft", "yd"):
        return "half a " + sing
    if v == 0.75 and unit == "m":
        return "three quarters of a " + sing
    if frac == 0:
        return int_words(whole) + " " + plur
    if frac == 0.5 and whole > 0:
        if R.random() < 0.7:
            return int_words(whole) + " and a half " + plur
        return int_words(whole) + " point five " + plur
    if frac == 0.25 and whole > 0:
        return int_words(whole) + " and a quarter " + plur
    digits = fmt_num(frac)[2:]
    spoken = " ".join(ONES[int(c)] for c in digits)
    w = int_words(whole) if whole > 0 else R.choice(["zero", ""])
    return (w + " point " + spoken).strip() + " " + plur


def qty_digits(v, unit, bare_ok):
    s = fmt_num(v)
    if bare_ok and unit == "m" and R.random() < 0.12:
        return s  # no unit = metres
    names = UNIT_NAMES[unit]
    if v == 1:
        u = R.choice(names[0] + [{"m": "m", "ft": "ft", "cm": "cm"}.get(unit, names[0][0])])
        if u in ("m", "cm") and R.random() < 0.4:
            return s + u
        return s + " " + u
    opts = names[1] + names[2]
    u = R.choice(opts)
    if u in ("m", "cm", "ft") and R.random() < 0.35:
        return s + u
    if u == "foot":
        u = "feet"
    return s + " " + u


M_POOL = [0.3, 0.4, 0.5, 0.6, 0.75, 0.8, 1, 1.2, 1.5, 1.8, 2, 2.25, 2.4, 2.5, 3, 3.5, 3.7, 4,
          4.2, 4.5, 5, 5.5, 6, 6.2, 6.5, 7, 7.3, 7.5, 8, 8.5, 8.8, 9, 9.25, 9.5, 10, 10.5, 11,
          11.5, 12, 0.2, 0.1, 1.25, 6.8, 7.8, 10.2, 11.2]
FT_POOL = list(range(1, 40)) + [1.5, 2.5, 10.5, 0.5]
CM_POOL = [10, 15, 20, 25, 30, 40, 45, 50, 60, 75, 80, 90, 100, 120, 150, 175, 200, 250, 300,
           350, 400, 650, 800]
IN_POOL = [4, 6, 8, 10, 12, 18, 20, 24, 30, 36, 40, 48, 60, 72, 100, 120]
YD_POOL = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 1.5, 2.5, 7.5]
POOLS = {"m": M_POOL, "ft": FT_POOL, "cm": CM_POOL, "in": IN_POOL, "yd": YD_POOL}


def distance(bare_ok=False, vague_ok=True, about_ok=True, min_m=0.1, max_m=12.0):
    """Return (text, metres)."""
    if vague_ok and R.random() < 0.05:
        v = R.choice([2, 3])
        u = R.choice(["meters", "metres"])
        t = ("a couple of " + u if R.random() < 0.6 else "a couple " + u) if v == 2 else "a few " + u
        return t, float(v)
    while True:
        unit = R.choices(["m", "ft", "cm", "in", "yd"], [52, 20, 10, 7, 11])[0]
        if unit == "m" and R.random() < 0.45:
            v = R.choice([x for x in M_POOL if x > 6])
        else:
            v = R.choice(POOLS[unit])
        metres = v * UNIT_M[unit]
        if min_m - 1e-9 <= metres <= max_m + 1e-9:
            break
    words = R.random() < 0.4
    t = qty_words(v, unit) if words else qty_digits(v, unit, bare_ok)
    if about_ok and R.random() < 0.07:
        t = R.choice(["roughly ", "approximately ", "roughly "]) + t
    return t, metres


def angle_text(a, unitless_ok=False, adj=False):
    words = R.random() < 0.4
    n = int_words(a) if words else str(a)
    if adj:
        return n + "-degree"
    if a == 90 and R.random() < 0.15:
        return "a quarter turn"
    if unitless_ok and not words and R.random() < 0.3:
        return n
    if words:
        return n + " degrees"
    return n + R.choice([" degrees", " degrees", " degrees", "\u00b0", " deg"])


TURN_ANGLES = [10, 15, 20, 25, 30, 35, 40, 45, 50, 60, 65, 70, 75, 80, 90, 100, 110, 120, 130,
               135, 140, 145, 150, 160, 170, 180]
DIAG_ANGLES = [10, 15, 20, 25, 30, 35, 40, 50, 55, 60, 70, 75, 80]

PREFIX = ["", "", "", "", "", "", "um, ", "uh, ", "okay, ", "ok ", "hey robot, ", "robot, ",
          "please ", "please ", "could you ", "can you ", "would you ", "I need you to ",
          "I'd like you to ", "alright, ", "so, ", "hmm, ", "er, ", "now ", "okay so um, ",
          "can you please ", "hey, ", "uh, could you ", "um, I want you to "]
SUFFIX = ["", "", "", "", ".", ".", "!", ", please", " please", " for me", ", thanks",
          ", thank you", " now", " when you're ready", ", okay?"]


VERBS_FIRST_OK = ("could you ", "can you ", "would you ", "I need you to ", "I'd like you to ",
                  "can you please ", "uh, could you ", "um, I want you to ", "please ")


def wrap(core, allow=True, suffixes=None):
    if not allow:
        return finish(core)
    first = core.split(" ")[0].strip(",").lower()
    verbless = first in ("forward", "backward", "backwards", "left", "right", "straight", "to",
                         "a", "just", "slight", "uh", "um", "i", "i'm", "there's", "your", "my",
                         "the", "come", "you'll") or first[:1].isdigit() or first in ONES \
        or first in TENS or core.lower().startswith(("half ", "twenty", "thirty", "forty", "fifty",
                                                     "sixty", "seventy", "eighty", "ninety"))
    while True:
        p = R.choice(PREFIX)
        s = R.choice(suffixes or SUFFIX)
        if verbless and p in VERBS_FIRST_OK:
            continue
        if ("um" in core or "uh" in core) and ("um" in p or "uh" in p):
            continue
        if "please" in core and ("please" in p or "please" in s):
            continue
        if p.strip().endswith(("could you", "can you", "would you", "can you please")):
            s = R.choice(["?", "?", " please?", ", please?", "?", ""])
        if "please" in p and "please" in s:
            continue
        if "now" in p and "now" in s:
            continue
        if p == "please " and first in ("please",):
            continue
        break
    return finish(p + core + s)


def finish(t):
    t = t.strip()
    if R.random() < 0.65:
        t = t[0].upper() + t[1:]
    return t


def norm_deg(d):
    d = math.fmod(d, 360.0)
    if d <= -180:
        d += 360
    if d > 180:
        d -= 360
    if abs(d - 180) < 1e-9 or abs(d + 180) < 1e-9:
        d = 180.0
    return d


# ---------------------------------------------------------------- primitive motions (local frame)
def mv_forward(d):
    return (d, 0.0, 0.0)


def mv_backward(d):
    return (-d, 0.0, 0.0)


def mv_left(d):
    return (0.0, d, 90.0)


def mv_right(d):
    return (0.0, -d, -90.0)


def mv_dir(d, ang):  # diagonal: along angle ang (deg, ccw), heading along motion
    a = math.radians(ang)
    return (d * math.cos(a), d * math.sin(a), ang)


def mv_turn(a):
    return (0.0, 0.0, a)


def compose(parts):
    x = y = th = 0.0
    for lx, ly, lth in parts:
        c, s = math.cos(math.radians(th)), math.sin(math.radians(th))
        x += c * lx - s * ly
        y += s * lx + c * ly
        th += lth
    return x, y, norm_deg(th)


# ---------------------------------------------------------------- single-directive generators
def gen_forward():
    if R.random() < 0.08:
        t = R.choice(["move forward", "go straight ahead", "drive forward", "roll forward",
                      "head straight", "go forward", "move ahead"])
        return wrap(t), [mv_forward(1.0)]
    tpl = R.choice([
        "move forward {d}", "go forward {d}", "drive forward {d}", "go straight {d}",
        "{d} forward", "forward {d}", "forward for {d}", "drive {d} straight ahead",
        "head forward {d}", "roll ahead {d}", "travel {d} forward", "proceed forward {d}",
        "proceed {d} ahead", "walk forward {d}", "go ahead, {d}", "move {d} ahead",
        "advance {d}", "keep going straight for {d}", "drive straight for {d}",
        "continue straight for {d}", "head straight ahead for {d}", "move straight ahead by {d}",
        "scoot forward {d}", "move {d}", "go {d} straight", "drive {d}", "travel {d}",
        "go forward, um, {d}", "move forward by {d}", "roll {d} forward",
        "just go straight for {d}", "creep forward {d}", "forward, {d}", "advance {d} forward",
        "go {d} forwards", "move forwards {d}", "drive ahead {d}", "carry on straight for {d}",
        "walk {d} straight ahead", "head {d} out in front of you", "uh, forward like {d}",
        "straight ahead {d}", "push ahead {d}", "move ahead by {d}"])
    text, d = distance(bare_ok=("forward" in tpl or "ahead" in tpl))
    return wrap(tpl.format(d=text)), [mv_forward(d)]


def gen_backward():
    if R.random() < 0.07:
        t = R.choice(["back up", "reverse", "move backward", "go backwards"])
        return wrap(t), [mv_backward(1.0)]
    tpl = R.choice([
        "go back {d}", "move backward {d}", "move backwards {d}", "back up {d}", "reverse {d}",
        "back off {d}", "drive in reverse for {d}", "back up by {d}", "{d} backward",
        "{d} back", "backwards {d}", "go backwards {d}", "roll back {d}", "move back {d}",
        "retreat {d}", "shuffle back {d}", "back it up {d}", "reverse straight back {d}",
        "drive backward {d}", "travel {d} in reverse", "back away {d}", "reverse by {d}",
        "um, back up, uh, {d}", "go in reverse {d}", "move {d} backwards",
        "reverse for {d}", "back straight up {d}", "creep backward {d}", "roll backwards {d}",
        "back up about {d}", "reverse back {d}", "ease back {d}"])
    text, d = distance(bare_ok=True, about_ok="about" not in tpl)
    return wrap(tpl.format(d=text)), [mv_backward(d)]


def gen_side(side):
    L = side == "left"
    if R.random() < 0.07:
        t = R.choice(["go {s}", "move to the {s}", "head {s}", "drive to your {s}"]).format(s=side)
        return wrap(t), [mv_left(1.0) if L else mv_right(1.0)]
    tpl = R.choice([
        "move {d} to the {s}", "go {s} {d}", "go {d} to your {s}", "head {s} {d}", "drive {d} {s}",
        "{d} to the {s}", "{s} {d}", "travel {d} to your {s}-hand side", "move to your {s} {d}",
        "go over to the {s} {d}", "head {d} off to the {s}", "move {s}wards {d}",
        "roll {d} to the {s}", "proceed {d} to the {s}", "go {d} {s}", "drive {s} for {d}",
        "walk {d} to your {s}", "move {d} to your {s}", "go to the {s}, {d}",
        "head over {d} to the {s}", "travel {s} {d}", "go {d} towards your {s}",
        "um, go {s}, like {d}", "move {s} by {d}", "drive {d} over to the {s}",
        "head {d} to the {s}-hand side", "go {d} on your {s}", "roll {s} {d}",
        "go {s} for {d}", "to the {s}, {d}"])
    text, d = distance(bare_ok=True)
    t = tpl.format(d=text, s=side)
    return wrap(t), [mv_left(d) if L else mv_right(d)]


def gen_diagonal():
    r = R.random()
    if r < 0.3:  # forward diagonal 45
        s = R.choice(["left", "right"])
        tpl = R.choice([
            "go forward-{s} {d}", "move diagonally forward and to the {s} {d}",
            "head {d} diagonally to your front {s}", "drive {d} toward the front-{s}",
            "go {d} diagonally {s}", "move {d} at a 45 degree angle to the {s}",
            "go diagonally forward {s} for {d}", "travel {d} diagonally ahead and to the {s}",
            "head {d} toward your front {s} corner", "move {d} diagonally to the front {s}",
            "go {d} forward and {s} at forty-five degrees", "drive diagonally {s}, {d}",
            "roll {d} on a diagonal to the front {s}"])
        text, d = distance()
        ang = 45 if s == "left" else -45
    elif r < 0.55:  # backward diagonal 135
        s = R.choice(["left", "right"])
        tpl = R.choice([
            "go back-{s} {d}", "move diagonally backward and to the {s} {d}",
            "head {d} toward your back {s}", "travel {d} diagonally behind you to the {s}",
            "go {d} to the rear {s}", "move {d} diagonally back and to the {s}",
            "head diagonally back-{s} for {d}", "go {d} toward the back {s} corner",
            "move {d} to your rear {s}, diagonally", "go diagonally backwards to the {s} {d}"])
        text, d = distance()
        ang = 135 if s == "left" else -135
    else:  # said angle
        s = R.choice(["left", "right"])
        a = R.choice(DIAG_ANGLES)
        tpl = R.choice([
            "move {d} at {a} to the {s}", "go {d} at an angle of {a} to your {s}",
            "head {a} {s} of straight ahead for {d}",
            "travel {d} in a direction {a} to the {s} of forward",
            "drive {d} at {a} off to your {s}", "move {d} along a line {a} to the {s} of straight ahead",
            "go {d} at a {aa} angle to the {s}", "head out {d} at {a} to your {s}",
            "drive {d} on a heading {a} {s} of where you're facing",
            "go {d}, angled {a} to the {s}", "roll {d} at {a} towards the {s}",
            "move at {a} to the {s} for {d}"])
        text, d = distance()
        at = angle_text(a)
        aa = angle_text(a, adj=True)
        tpl = tpl.replace("{a}", at).replace("{aa}", aa)
        ang = a if s == "left" else -a
    return wrap(tpl.format(d=text, s=s)), [mv_dir(d, ang)]


def gen_turn():
    r = R.random()
    if r < 0.25:
        opts = [("turn left", 90), ("turn right", -90), ("hang a left", 90), ("hang a right", -90),
                ("make a right turn", -90), ("make a left turn", 90), ("rotate left", 90),
                ("rotate right", -90), ("face left", 90), ("face right", -90),
                ("turn to your left", 90), ("turn to your right", -90),
                ("rotate clockwise", -90), ("rotate counterclockwise", 90),
                ("turn to face your right", -90), ("spin to the left", 90),
                ("turn left in place", 90), ("pivot right", -90)]
        t, a = R.choice(opts)
        return wrap(t), [mv_turn(a)]
    a = R.choice(TURN_ANGLES)
    tpl, sign = R.choice([
        ("turn left {a}", 1), ("turn right {a}", -1), ("turn {a} to the left", 1),
        ("turn {a} to the right", -1), ("rotate {a} clockwise", -1), ("rotate clockwise {u}", -1),
        ("spin {a} counterclockwise", 1), ("rotate counter-clockwise by {a}", 1),
        ("turn anticlockwise {a}", 1), ("pivot {a} to your right", -1), ("rotate to the right by {a}", -1),
        ("swing left {a}", 1), ("turn {a} right", -1), ("rotate {a} counterclockwise in place", 1),
        ("turn in place {a} to the left", 1), ("rotate left {u}", 1), ("turn right by {a}", -1),
        ("spin {a} to the right", -1), ("turn clockwise {a}", -1), ("um, turn left, uh, {a}", 1),
        ("rotate anti-clockwise {u}", 1), ("pivot left {a}", 1), ("turn yourself {a} to the right", -1),
        ("rotate {a} to your left", 1), ("rotate {a} to the right on the spot", -1)])
    t = tpl.replace("{a}", angle_text(a)).replace("{u}", angle_text(a, unitless_ok=True))
    return wrap(t), [mv_turn(sign * a)]


TURN_AROUND = ["turn around", "u-turn", "do a u-turn", "do a 180", "about face", "spin around",
               "flip around", "face the other way", "face the opposite direction",
               "turn yourself around", "make a U-turn", "pull a one-eighty",
               "turn to face behind you", "rotate 180 degrees", "do a half turn", "about-turn",
               "rotate half a turn", "spin one-eighty", "turn around in place",
               "swing around so you're facing backwards", "turn a hundred and eighty degrees",
               "turn 180", "spin round", "turn round", "face backwards"]


def gen_turn_around():
    return wrap(R.choice(TURN_AROUND)), [mv_turn(180)]


def gen_slight():
    s = R.choice(["left", "right"])
    tpl = R.choice([
        "turn slightly {s}", "a bit to the {s}", "shift a smidge to the {s}", "move a bit to the {s}",
        "turn a little to the {s}", "nudge {s} a little", "veer slightly {s}", "bear a little {s}",
        "angle yourself slightly to the {s}", "just a touch to the {s}", "rotate slightly {c}",
        "turn a tiny bit {s}", "adjust a little to your {s}", "ease a bit to the {s}",
        "scoot a little to the {s}", "go a little bit {s}", "tweak your heading slightly {s}",
        "a hair to the {s}", "slight {s}", "turn {s} just a little", "a little more to the {s}",
        "shift slightly {s}", "edge a bit to your {s}", "turn {s} a tad", "move a smidge {s}",
        "rotate a little bit {c}", "drift a touch to the {s}"])
    c = "counterclockwise" if s == "left" else "clockwise"
    return wrap(tpl.format(s=s, c=c)), [mv_turn(15 if s == "left" else -15)]


def gen_small():
    fwd = R.random() < 0.55
    if fwd:
        t = R.choice(["move forward a little", "a bit further ahead", "go forward a bit",
                      "scoot forward a little", "creep ahead a touch", "just a tad forward",
                      "roll forward slightly", "edge forward a bit", "a little further forward",
                      "nudge forward a little", "move ahead a smidge", "go a bit further forward",
                      "drive forward just a little", "forward a little bit",
                      "creep forward a tiny bit", "shuffle forward a bit"])
        return wrap(t), [mv_forward(0.5)]
    t = R.choice(["back up a bit", "go back a little", "move back slightly", "reverse a little bit",
                  "ease back a touch", "back off a little", "shuffle back a bit",
                  "scoot backward a little", "edge back a smidge", "back up just a tad",
                  "roll back a little", "move backwards a bit", "reverse slightly",
                  "creep back a touch"])
    return wrap(t), [mv_backward(0.5)]


STOP = ["stop", "stay", "don't move", "hold your position", "freeze", "stay put", "halt",
        "stop right there", "stay where you are", "hold still", "don't go anywhere",
        "stay right here", "stop moving", "remain where you are"]


def gen_stop():
    return wrap(R.choice(STOP)), []


OBJECTS = ["the dock", "the charger", "the charging station", "the table", "the door", "the box",
           "the cart", "the red cone", "my desk", "the shelf", "the trash can", "the bin",
           "the pallet", "the chair", "the workbench", "the toolbox", "the water cooler",
           "the sofa", "the printer", "the cabinet"]


def gen_implicit():
    where = R.choice(["left", "right", "ahead", "behind"])
    text, d = distance(vague_ok=False)
    o = R.choice(OBJECTS)
    O = o[0].upper() + o[1:]
    if where in ("left", "right"):
        s = where
        tpl = R.choice([
            "I am standing on your {s}, {d} away", "I'm {d} to your {s}, come here",
            "come over to me, I'm on your {s} about {d} away", "{o} is {d} to your {s}",
            "there's {o2} {d} on your {s}-hand side, go to it", "{o} is {d} to the {s} of you",
            "come to me, I'm {d} off to your {s}", "I'm over here on your {s}, {d} from you",
            "{o} is on your {s}, {d} away. Go there", "go to {o}, it's {d} to your {s}",
            "my position is {d} to your {s}, come here", "um, I'm standing {d} to your {s}",
            "drive to {o}, which is {d} on your {s}", "you'll find {o} {d} to your {s}; go to it",
            "I'm on your {s}-hand side, {d} away, come to me"])
        mv = mv_left(d) if s == "left" else mv_right(d)
    elif where == "ahead":
        tpl = R.choice([
            "{o} is {d} ahead", "I'm {d} in front of you", "go to {o}, it's {d} straight ahead",
            "{o} is {d} in front of you, go there", "there's {o2} {d} ahead of you; drive to it",
            "come to me, I'm {d} ahead of you", "I am standing {d} in front of you",
            "{o} is straight ahead, {d} away", "head to {o}, {d} dead ahead",
            "I'm right in front of you, {d} away, come here", "um, {o} is like {d} ahead of you"])
        mv = mv_forward(d)
    else:
        tpl = R.choice([
            "I'm behind you {d}", "I'm {d} behind you, come to me", "{o} is {d} behind you",
            "go to {o}, it's {d} behind you", "I am standing {d} behind you",
            "{o} is directly behind you, {d} away. Go to it", "come here, I'm {d} behind you",
            "there's {o2} {d} behind you, go there", "I'm right behind you, {d} back, come to me",
            "your target is {d} behind you", "uh, {o} is {d} back behind you, go get there"])
        mv = mv_turn(0)  # placeholder
        mv = (-d, 0.0, 180.0)
    o2 = "a" + o[o.index(" "):] if o.startswith(("the ", "my ")) else o
    t = tpl.format(d=text, s=where, o=o, O=O, o2=o2)
    return wrap(t, allow=R.random() < 0.45, suffixes=["", ".", ".", "!", ", thanks"]), [mv]


# ---------------------------------------------------------------- sequence parts
def part(kind):
    """Return dict(imp=..., ger=..., mv=(lx,ly,lth), trans=bool)."""
    if kind == "forward":
        text, d = distance(about_ok=False)
        i, g = R.choice([
            ("go forward {d}", "going forward {d}"), ("drive {d} forward", "driving {d} forward"),
            ("move ahead {d}", "moving ahead {d}"), ("head straight for {d}", "heading straight for {d}"),
            ("roll forward {d}", "rolling forward {d}"), ("continue {d} straight ahead", "continuing {d} straight ahead"),
            ("go straight {d}", "going straight {d}"), ("drive straight for {d}", "driving straight for {d}"),
            ("travel {d} forward", "traveling {d} forward"), ("walk {d} ahead", "walking {d} ahead"),
            ("proceed {d} forward", "proceeding {d} forward"), ("move {d} forward", "moving {d} forward"),
            ("go {d} straight ahead", "going {d} straight ahead"), ("advance {d}", "advancing {d}")])
        return dict(imp=i.format(d=text), ger=g.format(d=text), mv=mv_forward(d), trans=True, k=kind)
    if kind == "backward":
        text, d = distance(about_ok=False)
        i, g = R.choice([
            ("back up {d}", "backing up {d}"), ("reverse {d}", "reversing {d}"),
            ("go back {d}", "going back {d}"), ("move backward {d}", "moving backward {d}"),
            ("back off {d}", "backing off {d}"), ("drive {d} in reverse", "driving {d} in reverse"),
            ("roll back {d}", "rolling back {d}")])
        return dict(imp=i.format(d=text), ger=g.format(d=text), mv=mv_backward(d), trans=True, k=kind)
    if kind in ("left", "right"):
        text, d = distance(about_ok=False)
        i, g = R.choice([
            ("go {s} {d}", "going {s} {d}"), ("move {d} to the {s}", "moving {d} to the {s}"),
            ("head {d} to your {s}", "heading {d} to your {s}"), ("drive {s} for {d}", "driving {s} for {d}"),
            ("travel {d} to the {s}", "traveling {d} to the {s}"), ("go {d} to the {s}", "going {d} to the {s}")])
        mv = mv_left(d) if kind == "left" else mv_right(d)
        return dict(imp=i.format(d=text, s=kind), ger=g.format(d=text, s=kind), mv=mv, trans=True, k=kind)
    if kind == "turn":
        if R.random() < 0.4:
            i, g, a = R.choice([
                ("turn left", "turning left", 90), ("turn right", "turning right", -90),
                ("hang a left", "hanging a left", 90), ("hang a right", "hanging a right", -90),
                ("make a left turn", "making a left turn", 90), ("make a right turn", "making a right turn", -90),
                ("rotate left", "rotating left", 90), ("rotate clockwise", "rotating clockwise", -90),
                ("turn to your right", "turning to your right", -90),
                ("turn counterclockwise", "turning counterclockwise", 90)])
            return dict(imp=i, ger=g, mv=mv_turn(a), trans=False, k=kind)
        a = R.choice(TURN_ANGLES[:-1])
        at = angle_text(a)
        i, g, sg = R.choice([
            ("turn left {a}", "turning left {a}", 1), ("turn {a} to the right", "turning {a} to the right", -1),
            ("rotate {a} clockwise", "rotating {a} clockwise", -1),
            ("rotate counterclockwise {a}", "rotating counterclockwise {a}", 1),
            ("pivot {a} left", "pivoting {a} left", 1), ("spin {a} to the right", "spinning {a} to the right", -1),
            ("turn right {a}", "turning right {a}", -1), ("turn {a} to your left", "turning {a} to your left", 1)])
        return dict(imp=i.format(a=at), ger=g.format(a=at), mv=mv_turn(sg * a), trans=False, k=kind)
    if kind == "turn_around":
        i, g = R.choice([("turn around", "turning around"), ("do a u-turn", "doing a u-turn"),
                         ("spin around", "spinning around"), ("do a 180", "doing a 180"),
                         ("flip around", "flipping around"), ("turn around to face the other way",
                                                              "turning around to face the other way")])
        return dict(imp=i, ger=g, mv=mv_turn(180), trans=False, k=kind)
    if kind == "diagonal":
        text, d = distance(about_ok=False)
        s = R.choice(["left", "right"])
        if R.random() < 0.5:
            i, g = R.choice([("go diagonally forward-{s} {d}", "going diagonally forward-{s} {d}"),
                             ("head {d} toward your front {s}", "heading {d} toward your front {s}")])
            ang = 45 if s == "left" else -45
        else:
            a = R.choice(DIAG_ANGLES)
            at = angle_text(a)
            i, g = ("move {d} at %s to the {s}" % at, "moving {d} at %s to the {s}" % at)
            ang = a if s == "left" else -a
        return dict(imp=i.format(d=text, s=s), ger=g.format(d=text, s=s), mv=mv_dir(d, ang), trans=True, k=kind)
    if kind == "small":
        if R.random() < 0.6:
            i, g = R.choice([("move forward a little", "moving forward a little"),
                             ("scoot ahead a bit", "scooting ahead a bit"),
                             ("creep forward a touch", "creeping forward a touch")])
            return dict(imp=i, ger=g, mv=mv_forward(0.5), trans=True, k=kind)
        i, g = R.choice([("back up a bit", "backing up a bit"), ("reverse a little", "reversing a little")])
        return dict(imp=i, ger=g, mv=mv_backward(0.5), trans=True, k=kind)
    if kind == "slight":
        s = R.choice(["left", "right"])
        i, g = R.choice([("turn slightly {s}", "turning slightly {s}"),
                         ("turn a little to the {s}", "turning a little to the {s}")])
        return dict(imp=i.format(s=s), ger=g.format(s=s), mv=mv_turn(15 if s == "left" else -15),
                    trans=False, k=kind)
    raise ValueError(kind)


ROT = {"turn", "turn_around", "slight", "left", "right", "diagonal"}
SEQ_KINDS = ["forward", "backward", "left", "right", "turn", "turn_around", "diagonal", "small", "slight"]
SEQ_W = [30, 10, 12, 12, 24, 7, 5, 3, 3]


def pick_seq_kinds(n):
    while True:
        ks = R.choices(SEQ_KINDS, SEQ_W, k=n)
        ok = True
        for a, b in zip(ks, ks[1:]):
            if a == b:
                ok = False
            # avoid a turn immediately followed by another heading change
            if a in ("turn", "turn_around", "slight") and b in ROT:
                ok = False
        if not any(k in ("forward", "backward", "left", "right", "diagonal", "small") for k in ks):
            ok = False
        if ok:
            return ks


def gen_sequence(n):
    ks = pick_seq_kinds(n)
    ps = [part(k) for k in ks]
    I = [p["imp"] for p in ps]
    G = [p["ger"] for p in ps]
    if n == 2:
        shapes = ["{0} and {1}", "{0}, then {1}", "{0} and then {1}", "{0}. Then {1}",
                  "first {0}, then {1}", "{0}, after that {1}", "{0}; next, {1}",
                  "{0} before {g1}", "after {g0}, {1}", "{1} after {g0}",
                  "{0}, and once you're done, {1}", "{0}, then, um, {1}", "{0} then {1}",
                  "start by {g0}, then {1}", "{0}, and afterwards {1}", "{0} and, uh, {1}",
                  "{0}, followed by {g1}", "{0} - then {1}", "begin by {g0} and then {1}",
                  "{0}. Once that's done, {1}"]
        if ps[0]["trans"]:
            shapes += ["{0}, and when you get there, {1}", "{0}, and when you get there, {1}",
                       "{0}; when you've done that, {1}"]
    else:
        shapes = ["{0}, {1}, and then {2}", "first {0}, then {1}, and finally {2}",
                  "{0}, then {1}, then {2}", "{0}. After that, {1}. Finally, {2}",
                  "{0} and {1}, then {2}", "start by {g0}, then {1}, and finish by {g2}",
                  "{0}, then {1} and {2}", "{0}; {1}; {2}", "{0}, after that {1}, and lastly {2}",
                  "um, {0}, uh, then {1}, and then {2}", "{0} and then {1} and then {2}",
                  "first {0}. Next {1}. Then {2}", "{0}, next {1}, and to finish, {2}",
                  "after {g0}, {1} and then {2}", "{0}, {1}, {2}"]
    shape = R.choice(shapes)
    fmt = {str(i): I[i] for i in range(n)}
    fmt.update({"g%d" % i: G[i] for i in range(n)})
    t = shape
    for k, v in fmt.items():
        t = t.replace("{%s}" % k, v)
    # capitalise after sentence breaks
    out = []
    for j, ch in enumerate(t):
        if j >= 2 and t[j - 2:j] == ". ":
            ch = ch.upper()
        out.append(ch)
    t = "".join(out)
    return wrap(t, allow=R.random() < 0.5), [p["mv"] for p in ps]


# ---------------------------------------------------------------- assemble
PLAN = [("forward", 40, gen_forward), ("backward", 30, gen_backward),
        ("left", 30, lambda: gen_side("left")), ("right", 30, lambda: gen_side("right")),
        ("diagonal", 40, gen_diagonal), ("turn", 40, gen_turn), ("turn_around", 20, gen_turn_around),
        ("slight_turn", 25, gen_slight), ("small_move", 25, gen_small), ("stop", 10, gen_stop),
        ("implicit", 40, gen_implicit)]


def main():
    rows = []
    seen = set()

    def add(kind, text, mvs):
        key = text.lower().strip(" .!?")
        if key in seen:
            return False
        assert "\t" not in text and "\n" not in text
        seen.add(key)
        x, y, th = compose(mvs)
        # independent re-check with complex numbers
        p, h = 0j, 0.0
        for lx, ly, lth in mvs:
            p += complex(lx, ly) * complex(math.cos(math.radians(h)), math.sin(math.radians(h)))
            h += lth
        assert abs(p.real - x) < 1e-9 and abs(p.imag - y) < 1e-9
        assert abs(((h - th + 180) % 360) - 180) < 1e-9 and -180 < th <= 180
        parts = max(1, len(mvs))
        rows.append((text, x, y, th, parts, kind))
        return True

    for kind, n, g in PLAN:
        c = 0
        tries = 0
        while c < n:
            tries += 1
            assert tries < 5000, kind
            t, m = g()
            if add(kind, t, m):
                c += 1
    for n_parts, count in ((2, 40), (3, 30)):
        c = 0
        while c < count:
            t, m = gen_sequence(n_parts)
            assert len(m) == n_parts
            if add("sequence", t, m):
                c += 1
    R.shuffle(rows)

    def z(v):
        v = round(v, 4)
        return "%.4f" % (0.0 if v == 0 else v)

    with open(OUT, "w") as f:
        f.write("command\tx_m\ty_m\ttheta_deg\tparts\tkind\n")
        for t, x, y, th, p, k in rows:
            thr = round(th, 4)
            if thr == -180.0:
                thr = 180.0
            f.write("%s\t%s\t%s\t%s\t%d\t%s\n" % (t, z(x), z(y), z(thr), p, k))
    print(len(rows))


if __name__ == "__main__":
    main()
