#!/usr/bin/env python3
"""Probe set G: 300 natural-language robot commands with their ground-truth final poses.

What it is
    A generator for ``probe_g_commands.tsv``, an independent test set of commands that people
    would say or type to a small mobile robot (hotel lobby, farm and barn, construction site,
    train platform, theatre stage, sports hall), spoken by an old man, a small child, a stage
    director, a foreman shouting over noise, a British speaker, an American using feet and
    inches, a speaker of Indian English, a shy person who hedges, a person giving directions
    by landmarks, and a speech recogniser (lowercase, no punctuation, numbers as words,
    fillers).  Each row gives the final pose the command must reach: x metres forward, y metres
    to the robot's left, theta degrees counter-clockwise, in the robot's start frame.

Who wrote it, from what
    Written by a helper session that read only /work/shared/COMMANDS.md (the definition of what
    every command means) and no other file of the project: no code, data, tests, docs or other
    probe sets.  Python 3 standard library only.

How it works
    Every command is a structured description (a list of parts, each a directive of
    COMMANDS.md with its parameters) plus a wording.  The pose is computed from the structure
    by composing the parts in SE(2): each part starts where the previous one ended; its local
    displacement is rotated by the current heading and added, and headings add.  No pose is
    typed by hand.  Before writing, the script checks every row and refuses to write on a
    duplicate text, a tab or newline in a text, a parts count that disagrees with the
    structure (the kind fixes the count: sequence2 = 2, sequence3 = 3, anything else = 1),
    numbers in the wording that do not match the numbers of the structure, a left/right or
    backward word missing or contradicting the structure, a unit word missing, a
    speech-recogniser row with capitals, digits or punctuation, or a pose that a second,
    independent computation (complex numbers) does not reproduce.  It also checks the mix.

Conventions (COMMANDS.md's table, plus the brief's rules where it is silent)
    forward D (D,0,0); backward D (-D,0,0), heading kept ("go back", "back up", "reverse");
    left D (0,D,+90); right D (0,-D,-90); diagonal D at bearing a (D cos a, D sin a, a),
    forward diagonals a = +-45 unless an angle is said, backward diagonals a = +-135 (facing
    along the motion); turn (0,0,+-90) when no angle is said, turn A (0,0,+-A), clockwise =
    right = negative; turn around / u-turn / about turn / half turn / a one-eighty (0,0,180);
    slight turn (0,0,+-15); a side said with only an amount and no distance ("a bit to the
    left", whatever the verb) is the slight turn (0,0,+-15); small move (amount words, no
    number) 0.5 m forward or backward; no distance 1 m; no direction forward; "a couple" 2 m,
    "a few" 3 m; a bare number is metres (degrees for a turn); hedges ("about", "roughly",
    "or so") mean the number said; feet 0.3048 m, inches 0.0254 m, yards 0.9144 m;
    "a quarter turn" 90 degrees; "stop"/"stay"/"hold" is the empty motion and counts as a part
    of a sequence; implicit goal (someone or something is at a place): go there and face the
    way travelled, i.e. final pose (x, y, atan2(y, x)): ahead D (D,0,0), behind D (-D,0,180),
    left D (0,D,90), right D (0,-D,-90), two offsets (x, y, atan2(y,x)), a diagonal place
    (ahead/behind and to a side, D) D along the +-45 / +-135 bearing, facing along it;
    "turn to face X, X is on your left" is a plain turn.  Theta is wrapped to (-180, 180].

How to run
    cd /work/main/tests/dlm/dev && python3 make_probe_g.py
    It writes probe_g_commands.tsv (UTF-8, '\\n' line endings, same bytes every run) and prints
    the mix counts.
"""

import cmath
import math
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "probe_g_commands.tsv")
HEADER = "command\tx_m\ty_m\ttheta_deg\tparts\tkind"

UNIT_M = {"m": 1.0, "cm": 0.01, "ft": 0.3048, "in": 0.0254, "yd": 0.9144}
DEFAULT_TURN = 90.0
SLIGHT = 15.0
SMALL = 0.5
NO_DISTANCE = 1.0

ROWS = []


def C(style, kind, text, *parts, said=None):
    """One command: speaker style, kind label, wording, its parts; said = numbers spoken."""
    ROWS.append({"style": style, "kind": kind, "text": text, "parts": list(parts),
                 "said": said})


# ---------------------------------------------------------------------------
# Quantities.  A distance spec is a string: "2", "2.5", "80cm", "6ft", "5ft6in", "10yd",
# a sign in front for goal offsets ("-3", "+4ft"), or a word: "def" (no distance, 1 m),
# "couple" (2 m), "few" (3 m), "small" (amount word, 0.5 m), "a" ("a metre", 1 m),
# "half" ("half a metre", 0.5 m).  It returns (metres, numbers spoken, units used).
# ---------------------------------------------------------------------------
def dist(spec):
    words = {"def": (NO_DISTANCE, [], set()), "couple": (2.0, [2.0], set()),
             "few": (3.0, [3.0], set()), "small": (SMALL, [], set()),
             "a": (1.0, [1.0], set()), "half": (0.5, [0.5], set())}
    if spec in words:
        return words[spec]
    sign = 1.0
    s = spec
    if s[:1] in "+-":
        sign = -1.0 if s[0] == "-" else 1.0
        s = s[1:]
    pieces = re.findall(r"(\d+(?:\.\d+)?)(cm|ft|in|yd|m)?", s)
    if not pieces or "".join(a + b for a, b in pieces) != s:
        raise ValueError("bad distance spec %r" % spec)
    total, said, units = 0.0, [], set()
    for num, unit in pieces:
        unit = unit or "m"
        total += float(num) * UNIT_M[unit]
        said.append(float(num))
        units.add(unit)
    return sign * total, said, units


def angle(spec):
    """Turn angle spec: "def" (90, nothing said), "quarter" (90, said as a quarter), "45"."""
    if spec == "def":
        return DEFAULT_TURN, []
    if spec == "quarter":
        return 90.0, [0.25]
    return float(spec), [float(spec)]


# ---------------------------------------------------------------------------
# Directive -> local displacement (dx, dy, dtheta_deg), numbers said, units, lateral signs,
# whether it moves backward.  This is the primary computation.
# ---------------------------------------------------------------------------
def local(part):
    op = part[0]
    if op in ("F", "B", "L", "R"):
        d, said, units = dist(part[1])
        pose = {"F": (d, 0.0, 0.0), "B": (-d, 0.0, 0.0),
                "L": (0.0, d, 90.0), "R": (0.0, -d, -90.0)}[op]
        lat = {"L": [1], "R": [-1]}.get(op, [])
        return pose, said, units, lat, op == "B", d
    if op == "D":
        d, said, units = dist(part[1])
        a = float(part[2])
        r = math.radians(a)
        lat = [1 if a > 0 else -1] if a not in (0.0, 180.0) else []
        return (d * math.cos(r), d * math.sin(r), a), said, units, lat, abs(a) > 90, d
    if op in ("TL", "TR"):
        a, said = angle(part[1] if len(part) > 1 else "def")
        s = 1.0 if op == "TL" else -1.0
        lat = [int(s)]
        return (0.0, 0.0, s * a), said, set(), lat, False, 0.0
    if op == "TA":
        said = []
        if len(part) > 1:
            said = [0.5] if part[1] == "half" else [float(part[1])]
        return (0.0, 0.0, 180.0), said, set(), [], False, 0.0
    if op in ("SL", "SR"):
        s = 1.0 if op == "SL" else -1.0
        return (0.0, 0.0, s * SLIGHT), [], set(), [int(s)], False, 0.0
    if op == "STOP":
        return (0.0, 0.0, 0.0), [], set(), [], False, 0.0
    if op == "G":
        x, sx, ux = dist(part[1])
        y, sy, uy = dist(part[2])
        if x == 0.0 and y == 0.0:
            raise ValueError("goal at the start")
        th = math.degrees(math.atan2(y, x))
        lat = [1] if y > 0 else ([-1] if y < 0 else [])
        said = (sx if x != 0.0 else []) + (sy if y != 0.0 else [])
        return (x, y, th), said, ux | uy, lat, x < 0, math.hypot(x, y)
    if op == "GB":
        d, said, units = dist(part[1])
        a = float(part[2])
        r = math.radians(a)
        lat = [1 if a > 0 else -1]
        return (d * math.cos(r), d * math.sin(r), a), said, units, lat, abs(a) > 90, d
    raise ValueError("unknown directive %r" % (op,))


def compose(parts):
    """SE(2) composition, heading kept in degrees as an exact running sum."""
    x = y = 0.0
    th = 0.0
    for p in parts:
        (dx, dy, dth) = local(p)[0]
        r = math.radians(th)
        x += math.cos(r) * dx - math.sin(r) * dy
        y += math.sin(r) * dx + math.cos(r) * dy
        th += dth
    return x, y, th


def wrap(deg):
    w = math.fmod(deg, 360.0)
    if w <= -180.0:
        w += 360.0
    if w > 180.0:
        w -= 360.0
    return w


def fmt(v):
    s = "%.4f" % v
    return "0.0000" if s == "-0.0000" else s


def fmt_theta(deg):
    v = round(wrap(deg), 4)
    if v <= -180.0:
        v += 360.0
    if v > 180.0:
        v -= 360.0
    return fmt(v)


# ---------------------------------------------------------------------------
# Second, independent computation (complex numbers; bearings and lengths per directive).
# ---------------------------------------------------------------------------
def check_pose(parts):
    z = 0j
    h = 0.0
    for p in parts:
        op = p[0]
        if op in ("F", "B", "L", "R"):
            d = dist(p[1])[0]
            bearing = {"F": 0.0, "B": 180.0, "L": 90.0, "R": -90.0}[op]
            dz, dh = cmath.rect(d, math.radians(bearing)), {"F": 0, "B": 0, "L": 90, "R": -90}[op]
        elif op in ("D", "GB"):
            d = dist(p[1])[0]
            dz, dh = cmath.rect(d, math.radians(float(p[2]))), float(p[2])
        elif op in ("TL", "TR"):
            spec = p[1] if len(p) > 1 else "def"
            a = 90.0 if spec in ("def", "quarter") else float(spec)
            dz, dh = 0j, (a if op == "TL" else -a)
        elif op == "TA":
            dz, dh = 0j, 180.0
        elif op in ("SL", "SR"):
            dz, dh = 0j, (15.0 if op == "SL" else -15.0)
        elif op == "STOP":
            dz, dh = 0j, 0.0
        elif op == "G":
            dz = complex(dist(p[1])[0], dist(p[2])[0])
            dh = math.degrees(cmath.phase(dz))
        else:
            raise ValueError(op)
        z += dz * cmath.rect(1.0, math.radians(h))
        h += dh
    return z.real, z.imag, h


# ---------------------------------------------------------------------------
# Numbers heard in a wording (digits and words), to compare with the structure.
# ---------------------------------------------------------------------------
ONES = {"zero": 0, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6,
        "seven": 7, "eight": 8, "nine": 9}
TEENS = {"ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13, "fourteen": 14,
         "fifteen": 15, "sixteen": 16, "seventeen": 17, "eighteen": 18, "nineteen": 19}
TENS = {"twenty": 20, "thirty": 30, "forty": 40, "fifty": 50, "sixty": 60, "seventy": 70,
        "eighty": 80, "ninety": 90}
UNIT_WORDS = {"metre", "meter", "foot", "yard"}


def numbers_in(text):
    t = text.lower().replace("\u00b0", " degrees ").replace("-", " ")
    toks = re.findall(r"\d+(?:\.\d+)?|[a-z]+|[^\sa-z\d]", t)
    out = []
    i, n = 0, len(toks)

    def nxt(k):
        return toks[k] if k < n else ""

    while i < n:
        w = toks[i]
        if toks[i:i + 3] == ["and", "a", "half"] and out:
            out[-1] += 0.5
            i += 3
            continue
        if re.fullmatch(r"\d+(?:\.\d+)?", w):
            out.append(float(w))
            i += 1
            continue
        if w in ONES or w in TEENS or w in TENS or (w == "a" and nxt(i + 1) == "hundred"):
            cur, last, j = None, None, i
            while j < n:
                u = toks[j]
                if u == "a" and cur is None and nxt(j + 1) == "hundred":
                    cur, last = 1, "ones"
                elif u in ONES or u in TEENS:
                    v = ONES.get(u, TEENS.get(u))
                    if cur is None:
                        cur, last = v, ("ones" if u in ONES else "teens")
                    elif (last == "tens" and u in ONES and v > 0) or last == "hundred":
                        cur, last = cur + v, ("ones" if u in ONES else "teens")
                    else:
                        break
                elif u in TENS:
                    v = TENS[u]
                    if cur is None:
                        cur, last = v, "tens"
                    elif last == "hundred":
                        cur, last = cur + v, "tens"
                    elif last == "ones" and cur < 10:
                        cur, last = cur * 100 + v, "tens"
                    else:
                        break
                elif u == "hundred" and cur is not None and cur < 10 and last == "ones":
                    cur, last = cur * 100, "hundred"
                elif (u == "and" and last == "hundred"
                      and (nxt(j + 1) in ONES or nxt(j + 1) in TEENS or nxt(j + 1) in TENS)):
                    pass
                elif u == "point" and cur is not None and nxt(j + 1) in ONES:
                    digits = ""
                    k = j + 1
                    while k < n and toks[k] in ONES:
                        digits += str(ONES[toks[k]])
                        k += 1
                    cur = float("%d.%s" % (cur, digits))
                    j = k
                    break
                else:
                    break
                j += 1
            out.append(float(cur))
            i = j
            continue
        if w == "half":
            out.append(0.5)
            i += 3 if (nxt(i + 1) == "a" and nxt(i + 2) in UNIT_WORDS) else 1
            continue
        if w == "quarter":
            out.append(0.25)
        elif w == "a" and nxt(i + 1) in UNIT_WORDS:
            out.append(1.0)
        elif w == "couple":
            out.append(2.0)
        elif w == "few":
            out.append(3.0)
        i += 1
    return out


UNIT_PATTERNS = {"cm": r"\b(cm|centimet(re|er)s?)\b", "ft": r"\b(ft|foot|feet)\b",
                 "in": r"\b(inch|inches)\b", "yd": r"\b(yards?|yd)\b"}
BACK_WORDS = r"\b(back|backs|backward|backwards|behind|reverse|rear)\b"
AROUND_WORDS = r"(around|round|u turn|u-turn|one-eighty|one eighty|180|half turn|about turn)"
ONE_PART_KINDS = {"forward", "backward", "left", "right", "turn", "turn_around", "diagonal",
                  "implicit_goal", "small_move", "slight_turn", "stop", "long"}
PARTS_OF_KIND = {"sequence2": 2, "sequence3": 3}


def lateral_words(text):
    t = text.lower()
    left = bool(re.search(r"\bleft\b", t)) or bool(re.search(r"\b(counter|anti)[- ]?clockwise\b", t))
    t2 = re.sub(r"\b(counter|anti)[- ]?clockwise\b", " ", t)
    right = bool(re.search(r"\bright\b", t2)) or bool(re.search(r"\bclockwise\b", t2))
    return left, right


def kind_ok(kind, parts):
    """The kind label must agree with the structure."""
    ops = [p[0] for p in parts]
    if kind in PARTS_OF_KIND:
        return len(parts) == PARTS_OF_KIND[kind]
    if kind not in ONE_PART_KINDS or len(parts) != 1:
        return False
    op, p = ops[0], parts[0]
    d = local(p)[5]
    if kind == "stop":
        return op == "STOP"
    if kind == "small_move":
        return op in ("F", "B") and p[1] == "small"
    if kind == "slight_turn":
        return op in ("SL", "SR")
    if kind == "turn":
        return op in ("TL", "TR") and abs(local(p)[0][2]) < 180.0
    if kind == "turn_around":
        return op == "TA" or (op in ("TL", "TR") and abs(local(p)[0][2]) == 180.0)
    if kind == "implicit_goal":
        return op in ("G", "GB")
    if kind == "long":
        return op in ("F", "B", "L", "R", "D") and 6.0 <= d <= 12.0
    if kind == "diagonal":
        return op == "D" and d < 6.0
    want = {"forward": "F", "backward": "B", "left": "L", "right": "R"}[kind]
    return op == want and d < 6.0 and p[1] != "small"


def validate(rows):
    errors = []
    seen, seen_norm = set(), set()
    for k, r in enumerate(rows, 1):
        text, parts, kind = r["text"], r["parts"], r["kind"]
        tag = "row %d (%s)" % (k, kind)
        if "\t" in text or "\n" in text or "\r" in text:
            errors.append(tag + ": tab or newline in text")
        if text != text.strip() or "  " in text:
            errors.append(tag + ": stray spaces")
        if text in seen:
            errors.append(tag + ": duplicate text")
        norm = " ".join(re.findall(r"[a-z0-9]+", text.lower()))
        if norm in seen_norm:
            errors.append(tag + ": duplicate text up to case and punctuation")
        seen.add(text)
        seen_norm.add(norm)
        expected_parts = PARTS_OF_KIND.get(kind, 1)
        if len(parts) < 1 or len(parts) != expected_parts:
            errors.append(tag + ": parts count %d disagrees with kind" % len(parts))
        if not kind_ok(kind, parts):
            errors.append(tag + ": kind disagrees with the structure")
        said, units, lat, backward = [], set(), [], False
        for p in parts:
            _, s, u, l, b, d = local(p)
            said += s
            units |= u
            lat += l
            backward = backward or b
            if p[0] in ("F", "B", "L", "R", "D", "G", "GB") and not (0.1 <= d <= 12.0 + 1e-9):
                errors.append(tag + ": distance %.3f out of range" % d)
            if p[0] == "G":
                for q in (p[1], p[2]):
                    if q != "0" and not 0.1 <= abs(dist(q)[0]) <= 12.0:
                        errors.append(tag + ": goal offset out of range")
            if p[0] in ("TL", "TR") and not 0 < abs(local(p)[0][2]) <= 180:
                errors.append(tag + ": turn out of range")
        if r["said"] is not None:
            said = [float(v) for v in r["said"]]
        heard = numbers_in(text)
        if len(heard) != len(said) or any(abs(a - b) > 1e-9 for a, b in zip(heard, said)):
            errors.append(tag + ": numbers heard %r but structure says %r" % (heard, said))
        for u, pat in UNIT_PATTERNS.items():
            if (u in units) != bool(re.search(pat, text.lower())):
                errors.append(tag + ": unit %s word and structure disagree" % u)
        left, right = lateral_words(text)
        if left and not right and any(s < 0 for s in lat):
            errors.append(tag + ": says left, structure goes right")
        if right and not left and any(s > 0 for s in lat):
            errors.append(tag + ": says right, structure goes left")
        if lat and not (left or right):
            errors.append(tag + ": lateral motion with no side word")
        if (left or right) and not lat:
            errors.append(tag + ": side word with no lateral part")
        if backward and not re.search(BACK_WORDS, text.lower()):
            errors.append(tag + ": backward motion with no backward word")
        if any(p[0] == "TA" for p in parts) and not re.search(AROUND_WORDS, text.lower()):
            errors.append(tag + ": turn around with no turn-around word")
        if r["style"] == "asr" and not re.fullmatch(r"[a-z]+( [a-z]+)*", text):
            errors.append(tag + ": speech-recogniser row has capitals, digits or punctuation")
        x1, y1, t1 = compose(parts)
        x2, y2, t2 = check_pose(parts)
        if abs(x1 - x2) > 1e-9 or abs(y1 - y2) > 1e-9 or abs(wrap(t1) - wrap(t2)) > 1e-9 and \
                abs(abs(wrap(t1) - wrap(t2)) - 360.0) > 1e-9:
            errors.append(tag + ": second computation disagrees")
        if (fmt(x1), fmt(y1), fmt_theta(t1)) != (fmt(x2), fmt(y2), fmt_theta(t2)):
            errors.append(tag + ": second computation formats differently")
    return errors


MINIMUMS = {"implicit_goal": 60, "sequence2": 60, "sequence3": 20, "turn": 30,
            "diagonal": 20, "long": 30, "small_move": 15, "slight_turn": 15}


# ===========================================================================
# The commands.  Part ops: F/B/L/R dist, D dist bearing, TL/TR angle, TA, SL/SR, STOP,
# G x y (implicit goal at offsets), GB dist bearing (implicit goal at a diagonal place).
# ===========================================================================

# --- forward ---------------------------------------------------------------
C("old", "forward", "Now then, would you mind going forward two metres for me, there's a good lad.", ("F", "2"))
C("indian", "forward", "Kindly go straight, one and a half metre only.", ("F", "1.5"))
C("child", "forward", "Go forward, robot!", ("F", "def"))
C("shy", "forward", "Could you, um, maybe move two metres? If that's alright?", ("F", "2"))
C("american", "forward", "Go forward five feet six inches.", ("F", "5ft6in"))
C("asr", "forward", "um go forward three meters", ("F", "3"))
C("asr", "forward", "move ahead like two point five meters please", ("F", "2.5"))

# --- backward --------------------------------------------------------------
C("american", "backward", "Back up about three feet.", ("B", "3ft"))
C("foreman", "backward", "REVERSE! TWO METRES! MIND THE TRENCH!", ("B", "2"))
C("child", "backward", "Robot go backwards one metre!", ("B", "1"))
C("british", "backward", "Could you reverse a couple of metres, please?", ("B", "couple"))
C("director", "backward", "Back it up for me, one point two metres, keep facing the house.", ("B", "1.2"))
C("asr", "backward", "uh back up like one meter", ("B", "1"))
C("asr", "backward", "reverse please", ("B", "def"))

# --- left / right ----------------------------------------------------------
C("british", "left", "Shift yourself three metres to the left, love.", ("L", "3"))
C("indian", "left", "Go left side two metres.", ("L", "2"))
C("american", "left", "Head left five feet.", ("L", "5ft"))
C("old", "left", "Off you go to the left now.", ("L", "def"))
C("asr", "left", "go left one point five meters", ("L", "1.5"))
C("asr", "left", "um move to the left two meters", ("L", "2"))
C("foreman", "right", "RIGHT! THREE METRES RIGHT!", ("R", "3"))
C("american", "right", "Move right two and a half feet.", ("R", "2.5ft"))
C("shy", "right", "Sorry, could you perhaps go right about a metre? Maybe?", ("R", "a"))
C("director", "right", "Cross to your right, four metres.", ("R", "4"))
C("asr", "right", "go right three meters", ("R", "3"))
C("asr", "right", "move right uh sixty centimeters", ("R", "60cm"))

# --- turns -----------------------------------------------------------------
C("director", "turn", "Turn to your left, ninety degrees.", ("TL", "90"))
C("foreman", "turn", "ROTATE CLOCKWISE NINETY!", ("TR", "90"))
C("british", "turn", "Rotate anticlockwise by forty-five degrees, please.", ("TL", "45"))
C("american", "turn", "Turn right 30\u00b0.", ("TR", "30"))
C("indian", "turn", "Please take a right turn of ninety degrees.", ("TR", "90"))
C("old", "turn", "Oh, just turn yourself left, sixty degrees or so.", ("TL", "60"))
C("child", "turn", "Spin to the right!", ("TR", "def"))
C("shy", "turn", "Um, would it be okay to turn right, maybe about a hundred and twenty degrees?", ("TR", "120"))
C("director", "turn", "Give me a quarter turn to the left.", ("TL", "quarter"))
C("foreman", "turn", "TURN LEFT! ONE THIRTY-FIVE!", ("TL", "135"))
C("british", "turn", "Face right.", ("TR", "def"))
C("indian", "turn", "Rotate towards left side by seventy-five degrees.", ("TL", "75"))
C("landmark", "turn", "Turn so you're facing the reception desk \u2014 it's directly to your right.", ("TR", "def"))
C("old", "turn", "Turn clockwise, oh, say a hundred and fifty degrees.", ("TR", "150"))
C("child", "turn", "Look left, robot! Turn left!", ("TL", "def"))
C("director", "turn", "Pivot right, twenty degrees. Small, clean.", ("TR", "20"))
C("shy", "turn", "If you could, uh, rotate to the left by about forty degrees... sorry.", ("TL", "40"))
C("foreman", "turn", "SWING HER ROUND TO THE RIGHT, FORTY-FIVE!", ("TR", "45"))
C("american", "turn", "Rotate counterclockwise 100 degrees.", ("TL", "100"))
C("landmark", "turn", "The hay bales are on your left, turn to face them.", ("TL", "def"))
C("indian", "turn", "Turn right side by 10 degrees only.", ("TR", "10"))
C("asr", "turn", "turn left ninety degrees", ("TL", "90"))
C("asr", "turn", "um rotate right forty five degrees", ("TR", "45"))
C("asr", "turn", "turn clockwise sixty degrees", ("TR", "60"))
C("asr", "turn", "rotate counterclockwise thirty", ("TL", "30"))
C("asr", "turn", "uh can you turn to the right", ("TR", "def"))
C("asr", "turn", "turn left a hundred and twenty", ("TL", "120"))
C("asr", "turn", "okay turn your right seventy degrees", ("TR", "70"))
C("asr", "turn", "rotate left twenty five degrees", ("TL", "25"))
C("asr", "turn", "turn right um one thirty five", ("TR", "135"))
C("asr", "turn", "face left please", ("TL", "def"))
C("asr", "turn", "spin right fifty degrees", ("TR", "50"))

# --- turn around -----------------------------------------------------------
C("child", "turn_around", "Turn all the way around!", ("TA",))
C("british", "turn_around", "About turn!", ("TA",))
C("american", "turn_around", "Do a one-eighty.", ("TA", "180"))
C("director", "turn_around", "Half turn, please \u2014 face the other way.", ("TA", "half"))
C("asr", "turn_around", "um u turn please", ("TA",))
C("asr", "turn_around", "turn right one hundred and eighty degrees", ("TR", "180"))
C("asr", "turn_around", "okay turn around", ("TA",))

# --- stop ------------------------------------------------------------------
C("foreman", "stop", "STOP! HOLD IT THERE!", ("STOP",))
C("shy", "stop", "Oh \u2014 sorry, could you just... stay where you are?", ("STOP",))
C("asr", "stop", "no no dont move stay there", ("STOP",))

# --- small moves (amount words, no number) ---------------------------------
C("old", "small_move", "Just a touch further forward.", ("F", "small"))
C("child", "small_move", "Go a teeny tiny bit forward!", ("F", "small"))
C("british", "small_move", "Nudge forward a smidge.", ("F", "small"))
C("american", "small_move", "Scoot back just a hair.", ("B", "small"))
C("director", "small_move", "Ease forward, just a little.", ("F", "small"))
C("foreman", "small_move", "BACK A BIT! BACK!", ("B", "small"))
C("indian", "small_move", "Come forward a little bit only.", ("F", "small"))
C("shy", "small_move", "Maybe back up, um, just slightly?", ("B", "small"))
C("british", "small_move", "Could you shuffle back a tad?", ("B", "small"))
C("landmark", "small_move", "The barn door is just in front of you, get a bit closer to it.", ("F", "small"))
C("american", "small_move", "Creep up a little more.", ("F", "small"))
C("asr", "small_move", "um go forward a tiny bit", ("F", "small"))
C("asr", "small_move", "back up a little please", ("B", "small"))
C("asr", "small_move", "just a bit further ahead", ("F", "small"))
C("asr", "small_move", "uh reverse a touch", ("B", "small"))
C("asr", "small_move", "move a wee bit forward", ("F", "small"))

# --- slight turns (amount words, no number; a side with an amount only) ----
C("director", "slight_turn", "Angle yourself slightly to the left.", ("SL",))
C("old", "slight_turn", "Turn a wee bit to the right.", ("SR",))
C("british", "slight_turn", "Edge a touch to the right, would you.", ("SR",))
C("american", "slight_turn", "Turn just a hair left.", ("SL",))
C("foreman", "slight_turn", "LEFT A BIT! LEFT!", ("SL",))
C("child", "slight_turn", "Turn a little bit right!", ("SR",))
C("indian", "slight_turn", "Slightly turn right side.", ("SR",))
C("shy", "slight_turn", "Could you maybe turn, um, very slightly to the left?", ("SL",))
C("landmark", "slight_turn", "The bench is only a little to your right, turn slightly toward it.", ("SR",))
C("director", "slight_turn", "Drift a little to your left.", ("SL",))
C("old", "slight_turn", "Tilt to the left just a fraction.", ("SL",))
C("asr", "slight_turn", "turn a little to the right", ("SR",))
C("asr", "slight_turn", "um rotate left a tiny bit", ("SL",))
C("asr", "slight_turn", "uh move a bit to the right", ("SR",))
C("asr", "slight_turn", "veer slightly left", ("SL",))
C("asr", "slight_turn", "just a touch to the left", ("SL",))

# --- diagonals -------------------------------------------------------------
C("british", "diagonal", "Head forward-left two metres.", ("D", "2", 45))
C("american", "diagonal", "Go diagonally forward and to the right, six feet.", ("D", "6ft", -45))
C("indian", "diagonal", "Go cross towards front-right side, three metres.", ("D", "3", -45))
C("director", "diagonal", "Take a diagonal, front left, one point five metres.", ("D", "1.5", 45))
C("foreman", "diagonal", "DIAGONAL! BACK-LEFT! TWO METRES!", ("D", "2", 135))
C("shy", "diagonal", "Um, could you go, like, diagonally back and to the right? About one metre?", ("D", "1", -135))
C("old", "diagonal", "Go off at an angle, forward and to your right, about two and a half metres.", ("D", "2.5", -45))
C("child", "diagonal", "Go forward and left at the same time, two metres!", ("D", "2", 45))
C("american", "diagonal", "Head off at 30 degrees to your left for 4 feet.", ("D", "4ft", 30), said=[30, 4])
C("british", "diagonal", "Go two metres at sixty degrees to the right.", ("D", "2", -60), said=[2, 60])
C("indian", "diagonal", "Go backward diagonal left side, one metre.", ("D", "1", 135))
C("director", "diagonal", "On the diagonal, back right, a metre and a half.", ("D", "1.5", -135))
C("old", "diagonal", "Back off diagonally to your left, say, two metres.", ("D", "2", 135))
C("shy", "diagonal", "Would you mind going forward-right, maybe eighty centimetres?", ("D", "80cm", -45))
C("american", "diagonal", "Angle forward-left about 3 yards.", ("D", "3yd", 45))
C("asr", "diagonal", "go forward left two meters", ("D", "2", 45))
C("asr", "diagonal", "um go diagonally right one meter", ("D", "1", -45))
C("asr", "diagonal", "move forward and to the right at forty five degrees three meters", ("D", "3", -45), said=[45, 3])
C("asr", "diagonal", "go back left diagonally one point five meters", ("D", "1.5", 135))
C("asr", "diagonal", "uh head back and to the right diagonal two meters", ("D", "2", -135))
C("asr", "diagonal", "go twenty degrees to the left for two meters", ("D", "2", 20), said=[20, 2])
C("asr", "diagonal", "head diagonally forward left a couple of meters", ("D", "couple", 45))

# --- long moves (6 to 12 m) ------------------------------------------------
C("foreman", "long", "FORWARD TEN METRES! ALL THE WAY TO THE SKIP!", ("F", "10"))
C("american", "long", "Go straight ahead thirty feet.", ("F", "30ft"))
C("american", "long", "Back up twenty feet.", ("B", "20ft"))
C("british", "long", "Walk on down the platform, eight metres or so.", ("F", "8"))
C("indian", "long", "Go straight, twelve metres.", ("F", "12"))
C("director", "long", "Cross left, seven metres, all the way to the wings.", ("L", "7"))
C("old", "long", "Go on, go forward about nine metres, to the end of the hall.", ("F", "9"))
C("child", "long", "Go forward eleven metres! Really far!", ("F", "11"))
C("american", "long", "Go ten yards to the right.", ("R", "10yd"))
C("shy", "long", "Um, could you go forward, like, six metres? Maybe?", ("F", "6"))
C("foreman", "long", "REVERSE SIX METRES! NOW!", ("B", "6"))
C("british", "long", "Trundle forward eleven and a half metres, please.", ("F", "11.5"))
C("indian", "long", "Move towards right side, eight metres.", ("R", "8"))
C("director", "long", "Walk it forward, ten metres, slow.", ("F", "10"))
C("old", "long", "Go left, oh, about six and a half metres.", ("L", "6.5"))
C("foreman", "long", "DIAGONAL FORWARD-RIGHT, NINE METRES!", ("D", "9", -45))
C("american", "long", "Drive forward 13 yards.", ("F", "13yd"))
C("british", "long", "Reverse all the way back, seven metres, mind the trolleys.", ("B", "7"))
C("shy", "long", "Sorry, would you go right about nine metres?", ("R", "9"))
C("indian", "long", "Go back seven yards.", ("B", "7yd"))
C("child", "long", "Go forward twelve metres super fast!", ("F", "12"))
C("asr", "long", "go forward ten meters", ("F", "10"))
C("asr", "long", "um drive straight ahead eight meters", ("F", "8"))
C("asr", "long", "move forward twenty five feet", ("F", "25ft"))
C("asr", "long", "go back six meters", ("B", "6"))
C("asr", "long", "uh head left nine meters", ("L", "9"))
C("asr", "long", "go right seven point five meters", ("R", "7.5"))
C("asr", "long", "go straight for ten yards", ("F", "10yd"))
C("asr", "long", "reverse um eight meters", ("B", "8"))
C("asr", "long", "go forward left diagonally seven meters", ("D", "7", 45))
C("asr", "long", "drive forward thirty five feet", ("F", "35ft"))

# --- implicit goals --------------------------------------------------------
# ahead
C("landmark", "implicit_goal", "The bench is four metres straight ahead of you.", ("G", "4", "0"))
C("landmark", "implicit_goal", "Reception's about three metres in front of you \u2014 head there.", ("G", "3", "0"))
C("old", "implicit_goal", "I'm sat just here, two metres in front of you.", ("G", "2", "0"))
C("child", "implicit_goal", "I'm in front of you! Five metres! Come get me!", ("G", "5", "0"))
C("foreman", "implicit_goal", "THE MIXER'S SIX METRES DEAD AHEAD! GET OVER THERE!", ("G", "6", "0"))
C("american", "implicit_goal", "The ticket machine's twelve feet ahead of you.", ("G", "12ft", "0"))
C("indian", "implicit_goal", "The luggage trolley is there in front, one point five metres.", ("G", "1.5", "0"))
C("landmark", "implicit_goal", "You'll find the water trough about two and a half metres ahead.", ("G", "2.5", "0"))
# behind
C("old", "implicit_goal", "I'm behind you, son, about three metres back.", ("G", "-3", "0"))
C("child", "implicit_goal", "I'm behind you! Two metres!", ("G", "-2", "0"))
C("landmark", "implicit_goal", "The barn door is four metres behind you.", ("G", "-4", "0"))
C("shy", "implicit_goal", "Um, I'm, uh, kind of behind you? Maybe a metre and a half?", ("G", "-1.5", "0"))
C("american", "implicit_goal", "I'm standing about eight feet behind you, come here.", ("G", "-8ft", "0"))
C("british", "implicit_goal", "The lift is just behind you, two metres or thereabouts.", ("G", "-2", "0"))
C("director", "implicit_goal", "Your mark is behind you, one metre.", ("G", "-1", "0"))
C("foreman", "implicit_goal", "BEHIND YOU! THE LADDER! FIVE METRES! GO TO IT!", ("G", "-5", "0"))
# to a side
C("landmark", "implicit_goal", "The bleachers are to your left, four metres away.", ("G", "0", "4"))
C("old", "implicit_goal", "I'm over here on your right, about two metres.", ("G", "0", "-2"))
C("child", "implicit_goal", "I'm on your left! Come to me! Three metres!", ("G", "0", "3"))
C("indian", "implicit_goal", "I am standing on your right side, three metres distance.", ("G", "0", "-3"))
C("american", "implicit_goal", "The cooler's on your left, like six feet over.", ("G", "0", "6ft"))
C("director", "implicit_goal", "Your mark is two metres to your right.", ("G", "0", "-2"))
C("shy", "implicit_goal", "I think the, um, the coat rack is to your left... maybe one metre?", ("G", "0", "1"))
C("foreman", "implicit_goal", "SCAFFOLD'S TO YOUR RIGHT, FOUR METRES! GET OVER THERE!", ("G", "0", "-4"))
# ahead and to a side, two offsets
C("landmark", "implicit_goal", "The bench is three metres ahead and one metre to your left.", ("G", "3", "1"))
C("landmark", "implicit_goal", "The ticket barrier is two metres in front of you and two to your right.", ("G", "2", "-2"))
C("american", "implicit_goal", "I'm ten feet ahead of you and three feet to your right.", ("G", "10ft", "-3ft"))
C("old", "implicit_goal", "I'm up ahead of you four metres, and one metre over to your left.", ("G", "4", "1"))
C("british", "implicit_goal", "The concierge desk is five metres ahead, then two metres to the right of that.", ("G", "5", "-2"))
C("indian", "implicit_goal", "The gate is two metres ahead and one metre on right side.", ("G", "2", "-1"))
C("director", "implicit_goal", "Your spot is one and a half metres forward and half a metre to your left.", ("G", "1.5", "0.5"))
# ahead and to a side, a diagonal place
C("landmark", "implicit_goal", "The hose reel is ahead of you and to your left, about three metres away.", ("GB", "3", 45))
C("shy", "implicit_goal", "I'm, um, sort of ahead and to the right of you? Two metres, maybe?", ("GB", "2", -45))
C("child", "implicit_goal", "The ball is over there in front of you and to your right! Three metres!", ("GB", "3", -45))
# behind and to a side, two offsets
C("landmark", "implicit_goal", "The tractor is two metres behind you and one metre to your right.", ("G", "-2", "-1"))
C("american", "implicit_goal", "I'm six feet behind you and four feet to your left.", ("G", "-6ft", "4ft"))
C("british", "implicit_goal", "Your luggage is a metre behind you and a metre to your left.", ("G", "-1", "1"))
# behind and to a side, a diagonal place
C("landmark", "implicit_goal", "The wheelbarrow is behind you and to your left, three metres off.", ("GB", "3", 135))
C("foreman", "implicit_goal", "BEHIND YOU ON THE RIGHT! TWO METRES! THE PALLET! GET TO IT!", ("GB", "2", -135))
C("old", "implicit_goal", "I'm behind you and off to your left, about two metres away.", ("GB", "2", 135))
C("indian", "implicit_goal", "I am behind you and right side, one metre distance.", ("GB", "1", -135))
# speech recogniser
C("asr", "implicit_goal", "the bench is two meters in front of you", ("G", "2", "0"))
C("asr", "implicit_goal", "um im about four meters ahead of you come here", ("G", "4", "0"))
C("asr", "implicit_goal", "the exit is three meters ahead go there", ("G", "3", "0"))
C("asr", "implicit_goal", "uh the door is like one point five meters straight ahead", ("G", "1.5", "0"))
C("asr", "implicit_goal", "im behind you two meters", ("G", "-2", "0"))
C("asr", "implicit_goal", "im standing three meters behind you", ("G", "-3", "0"))
C("asr", "implicit_goal", "the trolley is behind you um one meter", ("G", "-1", "0"))
C("asr", "implicit_goal", "come to me im behind you like five meters back", ("G", "-5", "0"))
C("asr", "implicit_goal", "im on your left two meters away", ("G", "0", "2"))
C("asr", "implicit_goal", "the table is on your right three meters", ("G", "0", "-3"))
C("asr", "implicit_goal", "im standing to your right about one meter", ("G", "0", "-1"))
C("asr", "implicit_goal", "the hoop is uh four meters to your left", ("G", "0", "4"))
C("asr", "implicit_goal", "my bag is on your left side one point five meters", ("G", "0", "1.5"))
C("asr", "implicit_goal", "the ladder is to the right of you two and a half meters", ("G", "0", "-2.5"))
C("asr", "implicit_goal", "the bench is three meters ahead and two meters to your left", ("G", "3", "2"))
C("asr", "implicit_goal", "um the bin is two meters forward and one meter to the right", ("G", "2", "-1"))
C("asr", "implicit_goal", "im four meters in front of you and like three meters to your right", ("G", "4", "-3"))
C("asr", "implicit_goal", "the box is ahead of you and to the left about two meters", ("GB", "2", 45))
C("asr", "implicit_goal", "im in front and to your right three meters away", ("GB", "3", -45))
C("asr", "implicit_goal", "the bucket is two meters behind you and one meter to your left", ("G", "-2", "1"))
C("asr", "implicit_goal", "im behind you and to your right um two meters", ("GB", "2", -135))
C("asr", "implicit_goal", "the cart is behind you and to the left one meter", ("GB", "1", 135))

# --- two-part sequences ----------------------------------------------------
C("director", "sequence2", "Turn left, then walk forward two metres.", ("TL",), ("F", "2"))
C("british", "sequence2", "Go forward three metres and then turn right.", ("F", "3"), ("TR",))
C("american", "sequence2", "Go forward 6 feet, then head left 3 feet.", ("F", "6ft"), ("L", "3ft"))
C("foreman", "sequence2", "FORWARD THREE! THEN BACK ONE!", ("F", "3"), ("B", "1"))
C("child", "sequence2", "Turn around and go forward two metres!", ("TA",), ("F", "2"))
C("shy", "sequence2", "Um, go forward one metre and then, uh, stop there?", ("F", "1"), ("STOP",))
C("old", "sequence2", "Back up two metres, then turn to your left.", ("B", "2"), ("TL",))
C("indian", "sequence2", "Go right side two metres, then straight one metre.", ("R", "2"), ("F", "1"))
C("director", "sequence2", "Turn forty-five degrees to the right and walk four metres.", ("TR", "45"), ("F", "4"))
C("british", "sequence2", "Head forward-left two metres, then turn left ninety degrees.", ("D", "2", 45), ("TL", "90"))
C("american", "sequence2", "Walk forward ten feet and then turn around.", ("F", "10ft"), ("TA",))
C("foreman", "sequence2", "LEFT TWO METRES, THEN RIGHT TWO METRES!", ("L", "2"), ("R", "2"))
C("shy", "sequence2", "Maybe turn slightly left and, um, go forward a little?", ("SL",), ("F", "small"))
C("old", "sequence2", "Go forward a metre, then off to the right on a diagonal, two metres.", ("F", "a"), ("D", "2", -45))
C("director", "sequence2", "Rotate thirty degrees to your left, then back up one metre.", ("TL", "30"), ("B", "1"))
C("landmark", "sequence2", "The bench is three metres ahead. Go there, then turn left.", ("G", "3", "0"), ("TL",))
C("child", "sequence2", "Turn right and then turn right again!", ("TR",), ("TR",))
C("foreman", "sequence2", "BACK ONE METRE AND STOP!", ("B", "1"), ("STOP",))
C("british", "sequence2", "Pop forward two metres, then angle slightly to the right.", ("F", "2"), ("SR",))
C("indian", "sequence2", "First turn left, then go left side two metres.", ("TL",), ("L", "2"))
C("american", "sequence2", "Go right 4 feet, then turn left.", ("R", "4ft"), ("TL",))
C("old", "sequence2", "Turn right a hundred and twenty degrees, then go on forward a couple of metres.", ("TR", "120"), ("F", "couple"))
C("director", "sequence2", "Three metres forward, then two metres to your right.", ("F", "3"), ("R", "2"))
C("foreman", "sequence2", "BACK-RIGHT DIAGONAL TWO METRES, THEN TURN AROUND!", ("D", "2", -135), ("TA",))
C("shy", "sequence2", "Stop for a second... okay, now go forward one metre?", ("STOP",), ("F", "1"))
C("child", "sequence2", "Go forward a tiny bit and then turn right!", ("F", "small"), ("TR",))
C("british", "sequence2", "Turn left, then head forward-right a metre.", ("TL",), ("D", "a", -45))
C("american", "sequence2", "Go up 5 feet, then back off a hair.", ("F", "5ft"), ("B", "small"))
C("landmark", "sequence2", "The lift is two metres behind you. Go to it and then face right.", ("G", "-2", "0"), ("TR",))
C("old", "sequence2", "Go left a metre, then forward two metres.", ("L", "a"), ("F", "2"))
C("indian", "sequence2", "Turn right side and go back one metre.", ("TR",), ("B", "1"))
C("foreman", "sequence2", "FORWARD FIVE METRES THEN GO LEFT ONE!", ("F", "5"), ("L", "1"))
C("director", "sequence2", "Turn around, then back up one metre.", ("TA",), ("B", "1"))
C("british", "sequence2", "Turn a touch to the right and carry on forward three metres.", ("SR",), ("F", "3"))
C("shy", "sequence2", "Could you, um, go diagonally forward-left a metre, then straight on one more metre?", ("D", "a", 45), ("F", "1"))
C("american", "sequence2", "Go forward 2 yards, then turn left 45 degrees.", ("F", "2yd"), ("TL", "45"))
C("old", "sequence2", "Back up a metre and then go to your right two metres.", ("B", "a"), ("R", "2"))
C("child", "sequence2", "Turn left and then stop!", ("TL",), ("STOP",))
C("foreman", "sequence2", "RIGHT THREE METRES, THEN BACK TWO!", ("R", "3"), ("B", "2"))
C("landmark", "sequence2", "The pillar is two metres to your left. Go to it, then carry on forward a metre.", ("G", "0", "2"), ("F", "a"))
C("indian", "sequence2", "Rotate right sixty degrees, then move left one metre.", ("TR", "60"), ("L", "1"))
C("asr", "sequence2", "turn left then go straight three meters", ("TL",), ("F", "3"))
C("asr", "sequence2", "go forward two meters then turn right", ("F", "2"), ("TR",))
C("asr", "sequence2", "um turn around and go forward one meter", ("TA",), ("F", "1"))
C("asr", "sequence2", "go forward three meters and then go left two meters", ("F", "3"), ("L", "2"))
C("asr", "sequence2", "back up one meter then turn left", ("B", "1"), ("TL",))
C("asr", "sequence2", "turn right forty five degrees then go forward two meters", ("TR", "45"), ("F", "2"))
C("asr", "sequence2", "go left one meter then go forward one meter", ("L", "1"), ("F", "1"))
C("asr", "sequence2", "go forward four meters and stop", ("F", "4"), ("STOP",))
C("asr", "sequence2", "uh turn right and back up two meters", ("TR",), ("B", "2"))
C("asr", "sequence2", "move right two meters then turn around", ("R", "2"), ("TA",))
C("asr", "sequence2", "go diagonally forward right two meters then turn left", ("D", "2", -45), ("TL",))
C("asr", "sequence2", "turn left thirty degrees and move forward one point five meters", ("TL", "30"), ("F", "1.5"))
C("asr", "sequence2", "go forward a couple of meters then go right one meter", ("F", "couple"), ("R", "1"))
C("asr", "sequence2", "um turn slightly right then go forward two meters", ("SR",), ("F", "2"))
C("asr", "sequence2", "go back two meters then go left one meter", ("B", "2"), ("L", "1"))
C("asr", "sequence2", "turn left then turn left again", ("TL",), ("TL",))
C("asr", "sequence2", "go forward one meter and then go back half a meter", ("F", "1"), ("B", "half"))
C("asr", "sequence2", "the door is two meters ahead go there and turn right", ("G", "2", "0"), ("TR",))
C("asr", "sequence2", "move forward a little then turn left", ("F", "small"), ("TL",))
C("asr", "sequence2", "turn right ninety degrees then go left two meters", ("TR", "90"), ("L", "2"))
C("asr", "sequence2", "go forward five meters then go forward left diagonally two meters", ("F", "5"), ("D", "2", 45))

# --- three-part sequences --------------------------------------------------
C("director", "sequence3", "Walk forward two metres, turn right, then walk another metre.", ("F", "2"), ("TR",), ("F", "def"))
C("foreman", "sequence3", "FORWARD THREE, LEFT TWO, THEN STOP!", ("F", "3"), ("L", "2"), ("STOP",))
C("british", "sequence3", "Turn left, go forward two metres, then turn right.", ("TL",), ("F", "2"), ("TR",))
C("american", "sequence3", "Go forward 4 feet, turn around, then go forward 2 feet.", ("F", "4ft"), ("TA",), ("F", "2ft"))
C("indian", "sequence3", "First go straight two metres, then take right, then go straight one metre.", ("F", "2"), ("TR",), ("F", "1"))
C("old", "sequence3", "Back up a metre, turn to your right, and then go forward two metres.", ("B", "a"), ("TR",), ("F", "2"))
C("child", "sequence3", "Go forward! Then turn around! Then go forward again!", ("F", "def"), ("TA",), ("F", "def"))
C("shy", "sequence3", "Um, could you go left a metre, then maybe turn right, and, uh, go forward a bit?", ("L", "a"), ("TR",), ("F", "small"))
C("landmark", "sequence3", "The bench is two metres ahead. Go there, turn left, and go three more metres.", ("G", "2", "0"), ("TL",), ("F", "3"))
C("director", "sequence3", "Diagonal forward-left one metre, turn right forty-five, and hold.", ("D", "1", 45), ("TR", "45"), ("STOP",))
C("foreman", "sequence3", "RIGHT FOUR METRES! TURN AROUND! FORWARD ONE!", ("R", "4"), ("TA",), ("F", "1"))
C("british", "sequence3", "Reverse a metre, swing a touch left, then nip forward two metres.", ("B", "a"), ("SL",), ("F", "2"))
C("american", "sequence3", "Turn right 90, scoot forward 3 feet, then turn left 45.", ("TR", "90"), ("F", "3ft"), ("TL", "45"))
C("indian", "sequence3", "Go back two metres, then go left side one metre, then turn around.", ("B", "2"), ("L", "1"), ("TA",))
C("old", "sequence3", "Turn yourself around, go forward three metres, then turn left.", ("TA",), ("F", "3"), ("TL",))
C("child", "sequence3", "Turn left! Turn left! Turn left!", ("TL",), ("TL",), ("TL",))
C("asr", "sequence3", "go forward two meters turn right and go forward one meter", ("F", "2"), ("TR",), ("F", "1"))
C("asr", "sequence3", "um turn left go forward three meters then stop", ("TL",), ("F", "3"), ("STOP",))
C("asr", "sequence3", "back up one meter turn around and go forward two meters", ("B", "1"), ("TA",), ("F", "2"))
C("asr", "sequence3", "turn right thirty degrees go forward two meters then turn left thirty degrees", ("TR", "30"), ("F", "2"), ("TL", "30"))
C("asr", "sequence3", "go forward one point five meters then go left one meter then go back half a meter", ("F", "1.5"), ("L", "1"), ("B", "half"))
C("asr", "sequence3", "uh move forward a little turn slightly left then go forward one meter", ("F", "small"), ("SL",), ("F", "1"))


# ===========================================================================
def summary(rows):
    by = lambda key: sorted(
        ((v, sum(1 for r in rows if key(r) == v)) for v in {key(r) for r in rows}),
        key=lambda kv: str(kv[0]))
    lines = ["rows: %d" % len(rows)]
    lines.append("kind: " + ", ".join("%s=%d" % kv for kv in by(lambda r: r["kind"])))
    lines.append("parts: " + ", ".join("%s=%d" % kv for kv in by(lambda r: len(r["parts"]))))
    lines.append("style: " + ", ".join("%s=%d" % kv for kv in by(lambda r: r["style"])))
    return "\n".join(lines)


def main():
    errors = validate(ROWS)
    counts = {}
    for r in ROWS:
        counts[r["kind"]] = counts.get(r["kind"], 0) + 1
    for kind, least in MINIMUMS.items():
        if counts.get(kind, 0) < least:
            errors.append("mix: %s has %d, needs at least %d" % (kind, counts.get(kind, 0), least))
    if len(ROWS) != 300:
        errors.append("mix: %d rows, want 300" % len(ROWS))
    if errors:
        sys.stderr.write(summary(ROWS) + "\n")
        sys.stderr.write("refusing to write %s:\n  %s\n" % (OUT, "\n  ".join(errors)))
        return 1
    lines = [HEADER]
    for r in ROWS:
        x, y, th = compose(r["parts"])
        lines.append("\t".join([r["text"], fmt(x), fmt(y), fmt_theta(th),
                                str(len(r["parts"])), r["kind"]]))
    data = ("\n".join(lines) + "\n").encode("utf-8")
    with open(OUT, "wb") as f:
        f.write(data)
    print(summary(ROWS))
    return 0


if __name__ == "__main__":
    sys.exit(main())
