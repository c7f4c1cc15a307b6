"""Probe set F: 300 natural-language robot commands with their final poses.

What it is
    A generator for ``probe_f_commands.tsv``, a held-out probe of phrasings for
    the team's planner. Each command is written as a structured description
    (a list of parts, each one directive of COMMANDS.md with its parameters)
    plus a wording chosen by hand. The final pose is computed here from the
    structure alone, by composing the parts in SE(2); no pose is typed by hand.

Who wrote it, from what
    A helper session that read only /work/shared/COMMANDS.md (the motion
    conventions: frames, units, directives and their final poses). It opened
    no other file of the project (no code, data, tests, docs, or other probe
    sets), so the wordings are independent of any rule the team wrote.

Frame and composition
    Pose (x, y, theta) in the robot's start frame (REP-103): x metres forward,
    y metres to the left, theta degrees counter-clockwise. Each part runs from
    where the previous one ended: its local displacement is rotated by the
    current heading and added; headings add. Theta is written wrapped to
    (-180, 180]; x, y, theta with 4 decimals.

Directive poses (COMMANDS.md)
    forward D (D,0,0); backward D (-D,0,0), heading kept; left D (0,D,+90);
    right D (0,-D,-90); diagonal D at angle a: (D cos a, D sin a, a), a = +-45
    unless another angle is said; turn (0,0,+-90); turn A (0,0,+-A), clockwise
    = right = negative; turn around (0,0,180); slight turn (0,0,+-15); small
    move 0.5 m in that direction; a small amount to the side with no distance
    (whatever the verb) is a slight turn (0,0,+-15); "a couple" = 2 m, "a few"
    = 3 m; no distance = 1 m; no direction = forward; stop (0,0,0); implicit
    goal: go to the place and face the way travelled.
    Units: m, cm, feet (0.3048 m), inches (0.0254 m), yards (0.9144 m).

Conventions used where COMMANDS.md is silent (shared with the team's sets)
    * A bare number with no unit is metres.
    * "go back" / "back up" / "reverse" N m keeps the heading and moves backward.
    * Backward diagonals end facing along the motion (+-135 degrees).
    * An implicit goal of two offsets ("two metres ahead and one to your
      left") ends facing the way travelled, atan2(y, x); a single offset is the
      same rule (left 3 -> (0, 3, 90), behind 3 -> (-3, 0, 180)).
    * "stop" counts as a part of a sequence (an empty motion).
    * A side said with an amount and no distance ("a bit to the left") is the
      slight-turn pose (0, 0, +-15).
    * Defaults are exactly COMMANDS.md's values (1 m, 90 deg, 15 deg, 0.5 m).
    * A correction's pose is that of what the person finally meant; its
      ``parts`` is the number of directives in the meant command.

Columns
    command, x_m, y_m, theta_deg, parts (number of directives), kind.
    The speaker style of each row is kept in the structure below (not written
    to the TSV); half of the rows (150) are in the speech-recogniser style:
    lowercase, no punctuation, numbers spelled out, fillers.

How to run
    cd /work/main/tests/dlm/dev && python3 make_probe_f.py
    Writes probe_f_commands.tsv next to this script (UTF-8, '\\n' endings),
    byte-identical on every run (no randomness is used), and prints counts.
    Python 3 standard library only.
"""

import math
import os
import re
from collections import Counter

# ----------------------------------------------------------------------------
# Units
FOOT = 0.3048
YARD = 0.9144


def ft(n):
    return n * FOOT


def yd(n):
    return n * YARD


# ----------------------------------------------------------------------------
# Directives: each returns (name, local dx, local dy, dtheta in degrees)

def F(d):
    """forward D"""
    return ("forward", d, 0.0, 0.0)


def B(d):
    """backward D: reverse, heading kept"""
    return ("backward", -d, 0.0, 0.0)


def L(d):
    """left D: face left and go"""
    return ("left", 0.0, d, 90.0)


def R(d):
    """right D: face right and go"""
    return ("right", 0.0, -d, -90.0)


def D(d, ang):
    """diagonal D along angle ang (deg), ending facing along the motion"""
    a = math.radians(ang)
    return ("diagonal", d * math.cos(a), d * math.sin(a), float(ang))


def T(a):
    """turn in place by a degrees (ccw positive)"""
    return ("turn", 0.0, 0.0, float(a))


def A():
    """turn around"""
    return ("turn_around", 0.0, 0.0, 180.0)


def S():
    """stop: an empty motion"""
    return ("stop", 0.0, 0.0, 0.0)


def G(x, y):
    """implicit goal at (x, y): go there, face the way travelled"""
    return ("goal", float(x), float(y), math.degrees(math.atan2(y, x)))


SMALL = 0.5     # small move, metres
SLIGHT = 15.0   # slight turn, degrees

# ----------------------------------------------------------------------------
# The commands: (kind, style, text, [parts])
# styles: asr (speech recogniser), chat, grand (grandparent), teen, teacher,
#         night (tired night-shift worker), nonnative, impatient, polite
E = []


def e(kind, style, text, *parts):
    E.append((kind, style, text, list(parts)))


# ---------------------------------------------------------------- single moves
# forward
e("forward", "asr", "um go forward three meters", F(3))
e("forward", "asr", "move ahead two and a half metres", F(2.5))
e("forward", "asr", "uh roll forward one point two meters please", F(1.2))
e("forward", "chat", "fwd 2m pls", F(2))
e("forward", "grand", "Now then, dear, go on forward about a metre and a half.", F(1.5))
# backward
e("backward", "asr", "back up two meters", B(2))
e("backward", "asr", "um reverse one and a half meters", B(1.5))
e("backward", "asr", "go backwards eighty centimeters", B(0.8))
e("backward", "teen", "ugh just back up like 2 metres", B(2))
e("backward", "teacher", "Reverse one metre, please, so the children can get past.", B(1))
e("backward", "chat", "go bck 1.5 m", B(1.5))
# sideways with a distance
e("side", "asr", "go to the left four meters", L(4))
e("side", "asr", "uh move right two meters", R(2))
e("side", "asr", "slide over to your right one point five metres", R(1.5))
e("side", "polite", "Would you be so kind as to move three metres to your left, "
  "if it isn't too much trouble?", L(3))
e("side", "night", "go right... two metres. yeah.", R(2))
e("side", "nonnative", "Please to go on the right side 1 meter.", R(1))
# turns, degrees and words
e("turn", "asr", "turn left forty five degrees", T(45))
e("turn", "asr", "um rotate clockwise ninety", T(-90))
e("turn", "asr", "give me a quarter turn to the right", T(-90))
e("turn", "asr", "turn counter clockwise thirty degrees", T(30))
e("turn", "asr", "uh spin to your left a hundred and twenty degrees", T(120))
e("turn", "chat", "turn r 45 deg", T(-45))
e("turn", "grand", "Turn yourself round to the left a quarter of the way.", T(90))
e("turn", "teacher", "Rotate a right angle clockwise.", T(-90))
e("turn", "teen", "spin like 60 degrees to the right", T(-60))
e("turn", "night", "turn left... an eighth of a turn, I guess", T(45))
# turn around
e("turn_around", "asr", "turn around", A())
e("turn_around", "asr", "um do a u turn", A())
e("turn_around", "asr", "spin half way round", A())
e("turn_around", "impatient", "Turn around. Come on.", A())
e("turn_around", "polite", "Could you please face the other way?", A())
# diagonals
e("diagonal", "asr", "go forward left two meters", D(2, 45))
e("diagonal", "asr", "um head diagonally forward and to the right three meters", D(3, -45))
e("diagonal", "asr", "move back and to the left at an angle one meter", D(1, 135))
e("diagonal", "chat", "fwd-left 2m", D(2, 45))
e("diagonal", "teacher", "Move diagonally forward to the right, 1.5 metres.", D(1.5, -45))
e("diagonal", "grand", "Go forward and to the left at thirty degrees, two metres.", D(2, 30))
# stop
e("stop", "asr", "stop", S())
e("stop", "asr", "uh hold on do not move", S())
e("stop", "impatient", "STOP!", S())
e("stop", "polite", "Please just stay where you are for now, thank you.", S())

# ---------------------------------------------------------------- small moves
e("small_move", "asr", "go forward a little", F(SMALL))
e("small_move", "asr", "um scoot ahead a tiny bit", F(SMALL))
e("small_move", "asr", "back up a little bit", B(SMALL))
e("small_move", "asr", "move a bit further ahead", F(SMALL))
e("small_move", "asr", "uh just creep forward a touch", F(SMALL))
e("small_move", "asr", "reverse just a little", B(SMALL))
e("small_move", "asr", "come forward a smidge", F(SMALL))
e("small_move", "asr", "nudge back a tad", B(SMALL))
e("small_move", "asr", "roll forward slightly", F(SMALL))
e("small_move", "asr", "um edge a little closer to the bookshelf in front of you", F(SMALL))
e("small_move", "chat", "fwd a lil pls", F(SMALL))
e("small_move", "grand", "Go forward just a little bit, sweetheart.", F(SMALL))
e("small_move", "teen", "back up a tiny bit, ur on my foot", B(SMALL))
e("small_move", "teacher", "Move a bit further ahead so everyone can see the screen.", F(SMALL))
e("small_move", "night", "scooch forward a touch", F(SMALL))
e("small_move", "nonnative", "Go little bit forward please.", F(SMALL))
e("small_move", "impatient", "Back. A little. Quick.", B(SMALL))
e("small_move", "polite", "If you wouldn't mind, could you roll forward ever so slightly?", F(SMALL))
e("small_move", "chat", "back up a litle", B(SMALL))
e("small_move", "grand", "Come a bit closer to me, pet, I'm right in front of you.", F(SMALL))
e("small_move", "night", "inch forward a bit", F(SMALL))

# ---------------------------------------------------------------- slight turns
e("slight_turn", "asr", "turn slightly right", T(-SLIGHT))
e("slight_turn", "asr", "um a bit to the left", T(SLIGHT))
e("slight_turn", "asr", "angle yourself a touch to the right", T(-SLIGHT))
e("slight_turn", "asr", "shift a smidge to the left", T(SLIGHT))
e("slight_turn", "asr", "uh turn just a little bit left", T(SLIGHT))
e("slight_turn", "asr", "move a bit to the right", T(-SLIGHT))
e("slight_turn", "asr", "rotate a tiny bit clockwise", T(-SLIGHT))
e("slight_turn", "asr", "nudge a hair to the left", T(SLIGHT))
e("slight_turn", "asr", "uh veer a little right", T(-SLIGHT))
e("slight_turn", "asr", "scoot a little to your left", T(SLIGHT))
e("slight_turn", "chat", "turn slghtly left", T(SLIGHT))
e("slight_turn", "grand", "Just a wee bit to the right, dear.", T(-SLIGHT))
e("slight_turn", "teen", "tilt a lil to the left lol", T(SLIGHT))
e("slight_turn", "teacher", "Angle yourself slightly towards the board on your left.", T(SLIGHT))
e("slight_turn", "night", "a bit right... yeah", T(-SLIGHT))
e("slight_turn", "nonnative", "Turn small to right side.", T(-SLIGHT))
e("slight_turn", "impatient", "Bit left. Now.", T(SLIGHT))
e("slight_turn", "polite", "Might you perhaps turn just a fraction to your right? "
  "Thank you ever so much.", T(-SLIGHT))
e("slight_turn", "chat", "shift a smidge to the rigt", T(-SLIGHT))
e("slight_turn", "teacher", "Rotate just a touch counter-clockwise.", T(SLIGHT))
e("slight_turn", "night", "nudge slightly to the right", T(-SLIGHT))

# ---------------------------------------------------------------- implicit goals
e("implicit_goal", "asr", "i am two meters behind you", G(-2, 0))
e("implicit_goal", "asr", "um come to me i am to your right about three meters", G(0, -3))
e("implicit_goal", "asr", "the fridge is two meters ahead of you", G(2, 0))
e("implicit_goal", "asr", "i am standing on your left four meters away", G(0, 4))
e("implicit_goal", "asr", "uh come here i am behind you one and a half meters", G(-1.5, 0))
e("implicit_goal", "asr", "the charging dock is three meters in front of you", G(3, 0))
e("implicit_goal", "asr", "my desk is two meters ahead and one to your left", G(2, 1))
e("implicit_goal", "asr", "the teacher is at the whiteboard about five meters in front of you",
  G(5, 0))
e("implicit_goal", "asr", "um the gate desk is four meters ahead and two meters to your right",
  G(4, -2))
e("implicit_goal", "asr", "i am right behind you like two meters back", G(-2, 0))
e("implicit_goal", "asr", "the toy box is one meter to your left", G(0, 1))
e("implicit_goal", "asr", "uh the recycling bin is about two meters to your right", G(0, -2))
e("implicit_goal", "asr", "i am sitting three meters ahead and three meters to the left of you",
  G(3, 3))
e("implicit_goal", "asr", "my car is two meters behind you and one meter to your left", G(-2, 1))
e("implicit_goal", "asr", "um the return shelf is half a meter in front of you", G(0.5, 0))
e("implicit_goal", "asr", "the garden tap is six meters ahead of you", G(6, 0))
e("implicit_goal", "grand", "I'm on the sofa, 2 metres behind you, love.", G(-2, 0))
e("implicit_goal", "polite", "come to me, I'm to your right about three metres", G(0, -3))
e("implicit_goal", "teen", "im behind u like 4m", G(-4, 0))
e("implicit_goal", "grand", "The sink is one and a half metres in front of you.", G(1.5, 0))
e("implicit_goal", "teacher", "Children, the robot's parking spot is two metres to its left.",
  G(0, 2))
e("implicit_goal", "chat", "im at the printer, 3m ahead and 1m to ur right", G(3, -1))
e("implicit_goal", "nonnative", "Me, I am behind of you, 1 meter.", G(-1, 0))
e("implicit_goal", "impatient", "I'm over here! Left side, two metres. Hurry.", G(0, 2))
e("implicit_goal", "polite", "The gate agent's desk is approximately five metres directly ahead "
  "of you; would you kindly make your way there?", G(5, 0))
e("implicit_goal", "night", "bin's on your right, a metre or so", G(0, -1))
e("implicit_goal", "grand", "My chair is 2 m behind you and 2 m to your right.", G(-2, -2))
e("implicit_goal", "teacher", "The lab bench is 3 metres ahead and 2 metres to your left.",
  G(3, 2))
e("implicit_goal", "polite", "The reference desk is about eight metres in front of you, "
  "if you would be good enough to go there.", G(8, 0))
e("implicit_goal", "nonnative", "I am at your left side, 2.5 meter away.", G(0, 2.5))
e("implicit_goal", "chat", "the car is 10 ft behind you", G(-ft(10), 0))
e("implicit_goal", "teacher", "I'm in the doorway, about 1 metre ahead and half a metre to your "
  "left.", G(1, 0.5))

# ---------------------------------------------------------------- long moves
e("long", "asr", "go forward eight meters", F(8))
e("long", "asr", "um drive ahead ten metres down the path", F(10))
e("long", "asr", "move forward twenty feet", F(ft(20)))
e("long", "asr", "back up seven meters", B(7))
e("long", "asr", "go left nine meters", L(9))
e("long", "asr", "uh head right eleven meters", R(11))
e("long", "asr", "roll forward ten yards", F(yd(10)))
e("long", "asr", "go straight ahead twelve meters to the end of the car park", F(12))
e("long", "asr", "reverse six and a half meters", B(6.5))
e("long", "asr", "move forward thirty feet please", F(ft(30)))
e("long", "asr", "go to your right seven and a half meters", R(7.5))
e("long", "asr", "um go forward left eight meters", D(8, 45))
e("long", "asr", "travel forward six meters", F(6))
e("long", "asr", "go backwards twenty five feet", B(ft(25)))
e("long", "asr", "move left eight yards", L(yd(8)))
e("long", "asr", "uh go forward nine point five meters", F(9.5))
e("long", "asr", "head down the gym eleven meters straight ahead", F(11))
e("long", "asr", "go diagonally forward and right ten meters", D(10, -45))
e("long", "asr", "move forward thirty five feet", F(ft(35)))
e("long", "asr", "back up eight meters slowly", B(8))
e("long", "asr", "go right six meters along the hedge", R(6))
e("long", "chat", "fwd 8m", F(8))
e("long", "grand", "Go straight on ten metres, down to the end of the garden path.", F(10))
e("long", "teen", "go like 7 metres forward", F(7))
e("long", "teacher", "Travel twelve metres forward to the far wall of the gym.", F(12))
e("long", "night", "back up... six metres", B(6))
e("long", "nonnative", "Go forward 9 meter, please.", F(9))
e("long", "impatient", "Forward eleven metres. Now.", F(11))
e("long", "polite", "Would you mind terribly going forward roughly 20 feet, towards the "
  "window seats?", F(ft(20)))
e("long", "chat", "go left 6.5m", L(6.5))
e("long", "grand", "Back up seven yards, love, the car's coming through.", B(yd(7)))
e("long", "teen", "go right like 8 m to the vending machine", R(8))
e("long", "teacher", "Move nine metres to your left, towards the cubbies.", L(9))
e("long", "chat", "go fwd 30 ft", F(ft(30)))
e("long", "nonnative", "You go back 10 meter.", B(10))
e("long", "impatient", "Twelve yards forward. Go.", F(yd(12)))
e("long", "polite", "Could you please travel diagonally forward-left, about 7 metres, to the "
  "corner?", D(7, 45))
e("long", "chat", "go rigt 10m", R(10))
e("long", "grand", "Right then, go forward ten metres.", F(10))
e("long", "teacher", "Move back 8 metres towards the entrance.", B(8))
e("long", "chat", "diag fwd right 6m", D(6, -45))
e("long", "nonnative", "Go back 25 feet, the bus is coming.", B(ft(25)))

# ---------------------------------------------------------------- corrections
e("correction", "asr", "go left no right two meters", R(2))
e("correction", "asr", "move forward three um sorry four meters", F(4))
e("correction", "asr", "turn right no wait left", T(90))
e("correction", "asr", "back up two meters no make that one", B(1))
e("correction", "asr", "turn left thirty degrees uh i mean sixty", T(60))
e("correction", "asr", "go forward two meters actually no go back two meters", B(2))
e("correction", "asr", "go right uh no forward three meters", F(3))
e("correction", "asr", "turn around no sorry just turn left", T(90))
e("correction", "asr", "forward five meters then left no then right two meters", F(5), R(2))
e("correction", "polite", "go left, no, right, two metres", R(2))
e("correction", "chat", "fwd 3m, wait no, 2m", F(2))
e("correction", "teacher", "Turn left\u2014sorry, I meant right\u2014ninety degrees.", T(-90))
e("correction", "grand", "Go back four... no, three metres.", B(3))
e("correction", "night", "Turn right 45, no, make it 30 degrees.", T(-30))
e("correction", "teen", "go left 2 m. actually no, go forward 2 m", F(2))
e("correction", "nonnative", "Move forward 1 metre, er, no, backward 1 metre.", B(1))
e("correction", "impatient", "Turn around, then go forward, sorry, go right, one metre.",
  A(), R(1))
e("correction", "polite", "Go to the right, I mean left, three metres.", L(3))

# ---------------------------------------------------------------- sequences of two
# speech recogniser
e("sequence2", "asr", "turn left and go forward two meters", T(90), F(2))
e("sequence2", "asr", "go forward three meters then turn right", F(3), T(-90))
e("sequence2", "asr", "um move ahead two meters and then turn around", F(2), A())
e("sequence2", "asr", "go forward one meter then go left one meter", F(1), L(1))
e("sequence2", "asr", "back up one meter and turn left", B(1), T(90))
e("sequence2", "asr", "turn right and go three meters", T(-90), F(3))
e("sequence2", "asr", "go forward four meters and stop", F(4), S())
e("sequence2", "asr", "turn around and come forward two meters", A(), F(2))
e("sequence2", "asr", "uh go right two meters then back up one meter", R(2), B(1))
e("sequence2", "asr", "move forward two meters then go forward left one meter", F(2), D(1, 45))
e("sequence2", "asr", "turn left ninety degrees then move forward one point five meters",
  T(90), F(1.5))
e("sequence2", "asr", "go forward two meters then turn left forty five degrees", F(2), T(45))
e("sequence2", "asr", "back up two meters then turn around", B(2), A())
e("sequence2", "asr", "go left three meters and then forward two meters", L(3), F(2))
e("sequence2", "asr", "um rotate clockwise forty five degrees and then go forward three meters",
  T(-45), F(3))
e("sequence2", "asr", "drive forward five meters and then go right two meters", F(5), R(2))
e("sequence2", "asr", "go forward a couple of meters then turn right", F(2), T(-90))
e("sequence2", "asr", "move forward a few meters and then turn around", F(3), A())
e("sequence2", "asr", "turn right thirty degrees and move forward one meter", T(-30), F(1))
e("sequence2", "asr", "go forward then turn left", F(1), T(90))
e("sequence2", "asr", "turn left and then go back one meter", T(90), B(1))
e("sequence2", "asr", "uh go forward one meter then turn slightly left", F(1), T(SLIGHT))
e("sequence2", "asr", "go right one meter then turn around", R(1), A())
e("sequence2", "asr", "move back half a meter then turn right", B(0.5), T(-90))
e("sequence2", "asr", "go forward two and a half meters and turn left sixty degrees",
  F(2.5), T(60))
e("sequence2", "asr", "turn around then go left two meters", A(), L(2))
e("sequence2", "asr", "go forward three meters then go back one meter", F(3), B(1))
e("sequence2", "asr", "um face right and go forward two meters", T(-90), F(2))
e("sequence2", "asr", "go forward four meters then head diagonally right two meters",
  F(4), D(2, -45))
e("sequence2", "asr", "turn left a hundred and thirty five degrees then move forward one meter",
  T(135), F(1))
e("sequence2", "asr", "stop and then turn around", S(), A())
e("sequence2", "asr", "make a quarter turn left then go two meters forward", T(90), F(2))
e("sequence2", "asr", "uh go forward fifty centimeters then turn right", F(0.5), T(-90))
e("sequence2", "asr", "go right three meters then turn left", R(3), T(90))
e("sequence2", "asr", "go left two meters then go right two meters", L(2), R(2))
e("sequence2", "asr", "move forward one meter then turn right forty five degrees", F(1), T(-45))
e("sequence2", "asr", "turn right then back up two meters", T(-90), B(2))
e("sequence2", "asr", "go forward two meters then move a little bit further", F(2), F(SMALL))
e("sequence2", "asr", "turn left twenty degrees and go forward four meters", T(20), F(4))
e("sequence2", "asr", "um go backwards one meter then go forward left one meter",
  B(1), D(1, 45))
e("sequence2", "asr", "go forward two meters then back and to the right one meter",
  F(2), D(1, -135))
e("sequence2", "asr", "spin around and then go forward four meters", A(), F(4))
e("sequence2", "asr", "turn clockwise sixty degrees then go forward two meters", T(-60), F(2))
e("sequence2", "asr", "move forward two meters and then turn a little to the right",
  F(2), T(-SLIGHT))
e("sequence2", "asr", "uh turn left seventy five degrees then go forward three meters",
  T(75), F(3))
e("sequence2", "asr", "drive ahead three meters then go diagonally back left one meter",
  F(3), D(1, 135))
# chat
e("sequence2", "chat", "fwd 2m then turn l", F(2), T(90))
e("sequence2", "chat", "go 2 m fwd, then 1 m left", F(2), L(1))
e("sequence2", "chat", "rotate 90 deg ccw then fwd 1.5m", T(90), F(1.5))
e("sequence2", "chat", "foward 3m then stop", F(3), S())
e("sequence2", "chat", "go left 2m then back 1m", L(2), B(1))
e("sequence2", "chat", "turn around & go 2m", A(), F(2))
e("sequence2", "chat", "fwd 4m, then diag right 1m", F(4), D(1, -45))
e("sequence2", "chat", "go 1m rght then turn left", R(1), T(90))
e("sequence2", "chat", "go back 2m then turn rigt", B(2), T(-90))
e("sequence2", "chat", "fwd 1m, rotate cw 45deg", F(1), T(-45))
# grandparent
e("sequence2", "grand", "Go forward two metres, dear, and then turn to your left.", F(2), T(90))
e("sequence2", "grand", "Back up a couple of metres and then turn around, would you.",
  B(2), A())
e("sequence2", "grand", "Turn left a bit and then go forward two metres.", T(SLIGHT), F(2))
e("sequence2", "grand", "Go forward four feet, then turn to the left.", F(ft(4)), T(90))
e("sequence2", "grand", "Come forward 2 metres, and then turn half way round.", F(2), A())
# teenager
e("sequence2", "teen", "go forward like 3 metres then spin around", F(3), A())
e("sequence2", "teen", "back up 1 metre and then go right 2 metres", B(1), R(2))
e("sequence2", "teen", "go right like 1 m then turn left 45", R(1), T(45))
e("sequence2", "teen", "go forward 2 m and then like go forward left 1 m", F(2), D(1, 45))
# teacher
e("sequence2", "teacher", "Move forward two metres, then turn right to face the class.",
  F(2), T(-90))
e("sequence2", "teacher", "Go left two metres, then forward one metre.", L(2), F(1))
e("sequence2", "teacher", "Move forward 1.5 metres and then turn 45 degrees to the left.",
  F(1.5), T(45))
e("sequence2", "teacher", "Turn to your left, then move back one metre.", T(90), B(1))
e("sequence2", "teacher", "Move forward 3 metres, then move diagonally back to the left 1 metre.",
  F(3), D(1, 135))
e("sequence2", "teacher", "Make a quarter turn to the right, then move forward 2 metres.",
  T(-90), F(2))
# night-shift worker
e("sequence2", "night", "back up a metre, then stop, I guess", B(1), S())
e("sequence2", "night", "go forward 2, turn around", F(2), A())
e("sequence2", "night", "uh, left 1 metre, then forward 1", L(1), F(1))
e("sequence2", "night", "turn left 120 then go 1 metre", T(120), F(1))
e("sequence2", "night", "go right 2 metres... then left 2 metres", R(2), L(2))
e("sequence2", "night", "back up 3 feet then turn left", B(ft(3)), T(90))
# non-native speaker
e("sequence2", "nonnative", "First turn right, after go 4 meter.", T(-90), F(4))
e("sequence2", "nonnative", "Go to left 3 meter, after go forward 1 meter.", L(3), F(1))
e("sequence2", "nonnative", "Forward 2 meter, then go diagonal left 1 meter.", F(2), D(1, 45))
e("sequence2", "nonnative", "Turn little bit right, after go forward 2 meter.",
  T(-SLIGHT), F(2))
# impatient
e("sequence2", "impatient", "Forward two, then turn left. Quickly.", F(2), T(90))
e("sequence2", "impatient", "Back one metre, then right one metre. Go.", B(1), R(1))
e("sequence2", "impatient", "Right two metres then stop. Now!", R(2), S())
e("sequence2", "impatient", "Just go forward 4 metres and turn right already.", F(4), T(-90))
e("sequence2", "impatient", "Left 2 metres, then turn around. Move!", L(2), A())
# polite
e("sequence2", "polite", "If it's no bother, could you turn left sixty degrees and then proceed "
  "forward one metre?", T(60), F(1))
e("sequence2", "polite", "I'd be most grateful if you would back up one metre and then rotate "
  "ninety degrees clockwise.", B(1), T(-90))
e("sequence2", "polite", "Could you please move three metres forward and then go a little "
  "further?", F(3), F(SMALL))
e("sequence2", "polite", "Perhaps you might go to your left one metre and then forward two "
  "metres, if that's alright?", L(1), F(2))
e("sequence2", "polite", "Please, when you have a moment, go forward one and a half metres and "
  "then turn around.", F(1.5), A())
e("sequence2", "polite", "Could you go forward two metres and then back up half a metre, please?",
  F(2), B(0.5))

# ---------------------------------------------------------------- sequences of three
e("sequence3", "asr", "go forward two meters turn left and go forward one meter",
  F(2), T(90), F(1))
e("sequence3", "asr", "turn right go three meters then turn around", T(-90), F(3), A())
e("sequence3", "asr", "um back up one meter turn left then go forward two meters",
  B(1), T(90), F(2))
e("sequence3", "asr", "go forward one meter then left one meter then right one meter",
  F(1), L(1), R(1))
e("sequence3", "asr", "turn around go forward two meters and turn around again", A(), F(2), A())
e("sequence3", "asr", "go forward three meters turn right forty five degrees and move two meters",
  F(3), T(-45), F(2))
e("sequence3", "asr", "go left two meters then forward one meter and then stop",
  L(2), F(1), S())
e("sequence3", "asr", "move ahead four meters turn left and back up half a meter",
  F(4), T(90), B(0.5))
e("sequence3", "asr", "uh go right one meter go forward two meters then turn left",
  R(1), F(2), T(90))
e("sequence3", "asr", "turn left thirty degrees go forward two meters then turn right thirty "
  "degrees", T(30), F(2), T(-30))
e("sequence3", "asr", "go forward one meter turn around and go forward one meter",
  F(1), A(), F(1))
e("sequence3", "asr", "go forward five meters then go forward right two meters then turn left",
  F(5), D(2, -45), T(90))
e("sequence3", "asr", "back up two meters turn right and go forward three meters",
  B(2), T(-90), F(3))
e("sequence3", "asr", "go forward a couple of meters turn left then go a few meters",
  F(2), T(90), F(3))
e("sequence3", "asr", "um turn right go forward one point five meters and turn right again",
  T(-90), F(1.5), T(-90))
e("sequence3", "asr", "go forward two meters turn slightly left then go one more meter",
  F(2), T(SLIGHT), F(1))
e("sequence3", "chat", "fwd 2m, turn l, fwd 1m", F(2), T(90), F(1))
e("sequence3", "chat", "back 1m then rotate 180 then fwd 2m", B(1), T(180), F(2))
e("sequence3", "grand", "Go forward a metre, turn to your right, and go forward another metre.",
  F(1), T(-90), F(1))
e("sequence3", "grand", "Back up two metres, turn around, and then stop.", B(2), A(), S())
e("sequence3", "teen", "go left 2 m then forward 2 m then turn around", L(2), F(2), A())
e("sequence3", "teen", "turn right, go like 3 m, then turn left", T(-90), F(3), T(90))
e("sequence3", "teacher", "Move forward three metres, turn left 90 degrees, and move back one "
  "metre.", F(3), T(90), B(1))
e("sequence3", "teacher", "Turn right 45 degrees, go forward 2 metres, then turn left 45 degrees.",
  T(-45), F(2), T(45))
e("sequence3", "night", "forward 2, right 1, then stop", F(2), R(1), S())
e("sequence3", "night", "turn around, go 2 metres, turn around again", A(), F(2), A())
e("sequence3", "nonnative", "First go forward 1 meter, after turn left, after go 2 meter.",
  F(1), T(90), F(2))
e("sequence3", "nonnative", "Go right 2 meter, then go forward 1 meter, then turn right.",
  R(2), F(1), T(-90))
e("sequence3", "impatient", "Forward 3, left 2, back 1. Go.", F(3), L(2), B(1))
e("sequence3", "impatient", "Turn left, forward two metres, stop.", T(90), F(2), S())
e("sequence3", "polite", "Could you please go forward one metre, then diagonally forward-right "
  "one metre, and then turn left?", F(1), D(1, -45), T(90))
e("sequence3", "polite", "Would you mind moving back half a metre, turning right thirty degrees, "
  "and then going forward one metre?", B(0.5), T(-30), F(1))


# ----------------------------------------------------------------------------
# SE(2) composition

def compose(parts):
    x = y = 0.0
    th = 0.0  # degrees, summed exactly
    for _name, dx, dy, dth in parts:
        c = math.cos(math.radians(th))
        s = math.sin(math.radians(th))
        x += c * dx - s * dy
        y += s * dx + c * dy
        th += dth
    return x, y, th


def fmt(v):
    r = round(v, 4)
    if r == 0:
        r = 0.0  # no "-0.0000"
    return "%.4f" % r


def wrap_deg(t):
    """wrap to (-180, 180], after rounding to 4 decimals"""
    t = round(t, 4)
    t = math.fmod(t, 360.0)
    if t > 180.0:
        t -= 360.0
    if t <= -180.0:
        t += 360.0
    return t


ASR_BAD = re.compile(r"[0-9A-Z.,;:!?'\"\-\u2014&()/]")
SEQ_PARTS = {"sequence2": 2, "sequence3": 3}


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = os.path.join(here, "probe_f_commands.tsv")
    seen = set()
    lines = ["command\tx_m\ty_m\ttheta_deg\tparts\tkind"]
    for kind, style, text, parts in E:
        assert "\t" not in text and "\n" not in text, text
        assert text not in seen, "duplicate: " + text
        seen.add(text)
        assert parts, text
        if kind in SEQ_PARTS:
            assert len(parts) == SEQ_PARTS[kind], text
        elif kind != "correction":
            assert len(parts) == 1, text
        if style == "asr":
            assert not ASR_BAD.search(text), "asr style broken: " + text
        x, y, th = compose(parts)
        lines.append("\t".join([text, fmt(x), fmt(y), fmt(wrap_deg(th)),
                                str(len(parts)), kind]))
    with open(out, "w", encoding="utf-8", newline="\n") as f:
        f.write("\n".join(lines) + "\n")

    kinds = Counter(k for k, _, _, _ in E)
    styles = Counter(s for _, s, _, _ in E)
    nparts = Counter(len(p) for _, _, _, p in E)
    print("wrote %d commands to %s" % (len(E), out))
    print("kinds:", dict(sorted(kinds.items())))
    print("parts:", dict(sorted(nparts.items())))
    print("styles:", dict(sorted(styles.items())))


if __name__ == "__main__":
    main()
