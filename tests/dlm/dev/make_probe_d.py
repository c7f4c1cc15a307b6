#!/usr/bin/env python3
"""Write probe_d_commands.tsv: 400 hand-written robot commands with their final poses.

Each command is described structurally, as a list of directive parts, and its final
pose is obtained by composing the parts in SE(2), each part relative to the pose the
previous one ended in (shared/COMMANDS.md).  Frame: x forward, y left, theta
counter-clockwise in degrees, wrapped to (-180, 180].

Conventions used for the parts (COMMANDS.md, plus the judgement calls of the brief):
  forward D        -> (D, 0, 0)
  backward D       -> (-D, 0, 0)            reverses, heading kept (also inside sequences)
  left D / right D -> (0, +-D, +-90)        turn to face that side, then go
  diagonal A, D    -> D along A, heading A  (forward-left 45, forward-right -45,
                                             back-left 135, back-right -135)
  turn A           -> (0, 0, A)             "turn" with no angle is 90
  turn around      -> (0, 0, 180)
  slight turn      -> (0, 0, +-15)
  small move       -> 0.5 m forward or backward (backward keeps the heading);
                      no direction = forward
  side amount      -> left/right with no distance, any verb = slight turn (0, 0, +-15)
  implicit goal    -> go to (px, py) and face the way travelled: heading atan2(py, px)
  stop             -> (0, 0, 0), counted as one directive part
Units: a bare number is metres; 1 ft = 0.3048 m, 1 in = 0.0254 m, 1 yd = 0.9144 m.

Deterministic: no randomness; rows are ordered by the MD5 of the sentence.
"""

import hashlib
import math
import os

# ---------------------------------------------------------------- units
FT = 0.3048
INCH = 0.0254
YD = 0.9144
CM = 0.01


def ft(v):
    return v * FT


def inch(v):
    return v * INCH


def yd(v):
    return v * YD


def cm(v):
    return v * CM


# ---------------------------------------------------------------- parts
LEFT, RIGHT = +1, -1
FWD, BACK = +1, -1


def fwd(d):
    return ("forward", d)


def back(d):
    return ("backward", d)


def left(d):
    return ("left", d)


def right(d):
    return ("right", d)


def diag(angle_deg, d):
    return ("diagonal", angle_deg, d)


def turn(angle_deg=90):
    return ("turn", angle_deg)


AROUND = ("turn_around",)
STOP = ("stop",)


def slight(sign):
    return ("slight_turn", sign)


def small(sign=FWD):
    return ("small_move", sign)


def side(sign):
    return ("side_amount", sign)


def goal(px, py):
    return ("implicit", px, py)


def goal_polar(angle_deg, d):
    a = math.radians(angle_deg)
    return ("implicit", d * math.cos(a), d * math.sin(a))


SLIGHT_DEG = 15.0
SMALL_M = 0.5


def check_dist(d):
    assert 0.1 - 1e-9 <= d <= 12.0 + 1e-9, d


def relative(part):
    """Final pose (dx, dy, dtheta_deg) of one part, in the frame where it starts."""
    k = part[0]
    if k == "forward":
        check_dist(part[1])
        return (part[1], 0.0, 0.0)
    if k == "backward":
        check_dist(part[1])
        return (-part[1], 0.0, 0.0)
    if k == "left":
        check_dist(part[1])
        return (0.0, part[1], 90.0)
    if k == "right":
        check_dist(part[1])
        return (0.0, -part[1], -90.0)
    if k == "diagonal":
        a, d = part[1], part[2]
        check_dist(d)
        assert -180 < a <= 180
        r = math.radians(a)
        return (d * math.cos(r), d * math.sin(r), float(a))
    if k == "turn":
        assert 0 < abs(part[1]) <= 180
        return (0.0, 0.0, float(part[1]))
    if k == "turn_around":
        return (0.0, 0.0, 180.0)
    if k in ("slight_turn", "side_amount"):
        assert part[1] in (LEFT, RIGHT)
        return (0.0, 0.0, SLIGHT_DEG * part[1])
    if k == "small_move":
        assert part[1] in (FWD, BACK)
        return (SMALL_M * part[1], 0.0, 0.0)
    if k == "implicit":
        px, py = part[1], part[2]
        check_dist(math.hypot(px, py))
        return (px, py, math.degrees(math.atan2(py, px)))
    if k == "stop":
        return (0.0, 0.0, 0.0)
    raise ValueError(part)


def compose(parts):
    x = y = th = 0.0
    for p in parts:
        dx, dy, dth = relative(p)
        r = math.radians(th)
        c, s = math.cos(r), math.sin(r)
        x, y = x + dx * c - dy * s, y + dx * s + dy * c
        th += dth
    return x, y, wrap(th)


def wrap(th):
    th = round(th, 6)
    th = math.fmod(th, 360.0)
    if th <= -180.0:
        th += 360.0
    if th > 180.0:
        th -= 360.0
    return th


def fmt(v):
    v = round(v, 4)
    if v == 0:
        v = 0.0  # no "-0.0000"
    return "%.4f" % v


# ---------------------------------------------------------------- commands
ROWS = []


def C(kind, sentence, *parts):
    ROWS.append((sentence, kind, list(parts)))


# ---- forward (12)
C("forward", "move forward 5 meters", fwd(5))
C("forward", "Go straight ahead.", fwd(1))
C("forward", "drive forward ten feet please", fwd(ft(10)))
C("forward", "roll ahead two and a half metres", fwd(2.5))
C("forward", "go 2 meters", fwd(2))
C("forward", "Advance 80 cm.", fwd(cm(80)))
C("forward", "keep going straight for 3 yards", fwd(yd(3)))
C("forward", "forwrd 4", fwd(4))
C("forward", "um, could you head forward a couple of meters?", fwd(2))
C("forward", "Robot, please to go front seven meter.", fwd(7))
C("forward", "straight on for twelve metres, don't dawdle", fwd(12))
C("forward", "Can you walk forward one point five meters for me", fwd(1.5))

# ---- backward (11)
C("backward", "go back three meters", back(3))
C("backward", "back up 2 feet", back(ft(2)))
C("backward", "Reverse 1.5 m.", back(1.5))
C("backward", "move backwards", back(1))
C("backward", "back off 50 cm, you're too close", back(cm(50)))
C("backward", "could you please back up a few meters", back(3))
C("backward", "bakc up four metres", back(4))
C("backward", "Roll backwards thirty inches.", back(inch(30)))
C("backward", "go in reverse for 6 yards", back(yd(6)))
C("backward", "move back of 2 meter please", back(2))
C("backward", "Reverse straight back, nine meters, slowly.", back(9))

# ---- left (11)
C("left", "move 4 meters to the left", left(4))
C("left", "go left", left(1))
C("left", "Head left two metres.", left(2))
C("left", "drive to the left 6 feet", left(ft(6)))
C("left", "3.5 m to the left", left(3.5))
C("left", "Could you move to your left by a meter and a half?", left(1.5))
C("left", "lfet 5m", left(5))
C("left", "go to the left side, eight meter", left(8))
C("left", "scoot left one yard", left(yd(1)))
C("left", "Take yourself 250 centimeters to the left.", left(cm(250)))
C("left", "please head over to your left a couple meters", left(2))

# ---- right (11)
C("right", "go right five meters", right(5))
C("right", "Move right.", right(1))
C("right", "rigth 3 meters", right(3))
C("right", "drive over to your right-hand side, ten feet", right(ft(10)))
C("right", "Head to the right for two and a half meters, please.", right(2.5))
C("right", "go to the right 70 centimetres", right(cm(70)))
C("right", "6 m to the right", right(6))
C("right", "could you go right a few feet", right(ft(3)))
C("right", "you go to right side four meter", right(4))
C("right", "Roll to your right eleven metres.", right(11))
C("right", "Let's go right by one point two meters", right(1.2))

# ---- diagonal (11)
C("diagonal", "go forward-left 2 m", diag(45, 2))
C("diagonal", "head diagonally to the front right for 3 meters", diag(-45, 3))
C("diagonal", "move 2 meters at 30 degrees to your left", diag(30, 2))
C("diagonal", "go back-left 1.5 m", diag(135, 1.5))
C("diagonal", "Drive diagonally backwards to the right, four meters.", diag(-135, 4))
C("diagonal", "go 5 meters heading 20 degrees off to the right", diag(-20, 5))
C("diagonal", "move diagonally forward and to the left, six feet", diag(45, ft(6)))
C("diagonal", "Could you go front-right diagonal one meter", diag(-45, 1))
C("diagonal", "diagonal left 3", diag(45, 3))
C("diagonal", "go towards your front left at sixty degrees, 2.5 metres", diag(60, 2.5))
C("diagonal", "head off to the rear left on a diagonal, 2 yards", diag(135, yd(2)))

# ---- turn (11)
C("turn", "turn left", turn(90))
C("turn", "turn right 30 degrees", turn(-30))
C("turn", "rotate clockwise 90", turn(-90))
C("turn", "Spin left 45 degrees.", turn(45))
C("turn", "pivot to the right", turn(-90))
C("turn", "rotate counterclockwise a hundred and twenty degrees", turn(120))
C("turn", "swing right sixty degrees please", turn(-60))
C("turn", "trun left 10 degress", turn(10))
C("turn", "Could you turn to face right?", turn(-90))
C("turn", "rotate anticlockwise by 135 deg", turn(135))
C("turn", "make a turn to the left side of seventy five degree", turn(75))

# ---- turn_around (11)
C("turn_around", "turn around", AROUND)
C("turn_around", "u-turn", AROUND)
C("turn_around", "Do a 180.", AROUND)
C("turn_around", "spin around please", AROUND)
C("turn_around", "face the other way", AROUND)
C("turn_around", "about face!", AROUND)
C("turn_around", "turn 180 degrees", AROUND)
C("turn_around", "could you turn yourself round so you face backwards", AROUND)
C("turn_around", "tunr around", AROUND)
C("turn_around", "make U turn", AROUND)
C("turn_around", "flip around and face behind you", AROUND)

# ---- implicit (11)
C("implicit", "I am standing on your left, three meters away.", goal(0, 3))
C("implicit", "the dock is 2 m ahead", goal(2, 0))
C("implicit", "I'm behind you, like 3 meters", goal(-3, 0))
C("implicit", "Come here, I'm four meters to your right.", goal(0, -4))
C("implicit", "The charging station is right in front of you, one and a half meters.",
  goal(1.5, 0))
C("implicit", "hey, the kitchen door is 6 feet behind you, go there", goal(-ft(6), 0))
C("implicit", "my desk is five metres to your right, please bring yourself over", goal(0, -5))
C("implicit", "The box you need to reach sits 2 meters ahead and 1 meter to the left of you.",
  goal(2, 1))
C("implicit", "I'm over here! Two meters diagonally to your front-right.", goal_polar(-45, 2))
C("implicit", "there's a red mark on the floor 80 cm in front of you, go stand on it",
  goal(cm(80), 0))
C("implicit", "Grandpa's chair is ten feet to the left of you, go to it please", goal(0, ft(10)))

# ---- stop (11)
C("stop", "stop", STOP)
C("stop", "Stay.", STOP)
C("stop", "don't move", STOP)
C("stop", "hold your position", STOP)
C("stop", "Freeze!", STOP)
C("stop", "stay right there please", STOP)
C("stop", "halt", STOP)
C("stop", "stay put, buddy", STOP)
C("stop", "no no no, stop stop", STOP)
C("stop", "Wait, don't go anywhere.", STOP)
C("stop", "please remain where you are", STOP)

# ---- small_move (60): 0.5 m; backward keeps heading; no direction = forward
C("small_move", "move forward a little", small(FWD))
C("small_move", "a bit further ahead", small(FWD))
C("small_move", "creep forward a bit", small(FWD))
C("small_move", "nudge forward", small(FWD))
C("small_move", "Go ahead just a tiny bit.", small(FWD))
C("small_move", "inch forward a little, please", small(FWD))
C("small_move", "scoot forward a smidge", small(FWD))
C("small_move", "edge forwards slightly", small(FWD))
C("small_move", "a little more forward", small(FWD))
C("small_move", "just a touch further forward", small(FWD))
C("small_move", "could you go forward a tad", small(FWD))
C("small_move", "um, forward a little bit more", small(FWD))
C("small_move", "step forward a little", small(FWD))
C("small_move", "roll ahead a little", small(FWD))
C("small_move", "Move forward slightly.", small(FWD))
C("small_move", "go a wee bit forward", small(FWD))
C("small_move", "pls go forward a lil bit", small(FWD))
C("small_move", "a smidgen ahead, please", small(FWD))
C("small_move", "forwad a bit", small(FWD))
C("small_move", "Advance slightly.", small(FWD))
C("small_move", "a bit more ahead", small(FWD))
C("small_move", "just a little further", small(FWD))
C("small_move", "drive forward a small amount", small(FWD))
C("small_move", "Ease forward a little bit.", small(FWD))
C("small_move", "budge forward a hair", small(FWD))
C("small_move", "move slightly to the front", small(FWD))
C("small_move", "go front little bit", small(FWD))
C("small_move", "you go forward, only small", small(FWD))
C("small_move", "Can you creep up a touch? Forward I mean.", small(FWD))
C("small_move", "shuffle forward a bit", small(FWD))
C("small_move", "just nudge ahead slightly", small(FWD))
C("small_move", "little bit forwards please", small(FWD))
C("small_move", "ok now forward a tiny bit", small(FWD))
C("small_move", "a little closer, straight ahead please", small(FWD))
C("small_move", "roll forward just a hair", small(FWD))
C("small_move", "edge ahead a little bit more", small(FWD))
C("small_move", "take a small step forward", small(FWD))
C("small_move", "go forward but only a little", small(FWD))
C("small_move", "head forward a teeny bit", small(FWD))
C("small_move", "back up a bit", small(BACK))
C("small_move", "move backward a little", small(BACK))
C("small_move", "reverse slightly", small(BACK))
C("small_move", "back up just a touch", small(BACK))
C("small_move", "scoot back a little", small(BACK))
C("small_move", "Go back a tiny bit, please.", small(BACK))
C("small_move", "ease back a bit", small(BACK))
C("small_move", "a little bit backwards", small(BACK))
C("small_move", "could you back up a smidge", small(BACK))
C("small_move", "creep backwards a little", small(BACK))
C("small_move", "move back little bit", small(BACK))
C("small_move", "bakc up a bit", small(BACK))
C("small_move", "roll back a tad", small(BACK))
C("small_move", "step back slightly", small(BACK))
C("small_move", "move a little", small(FWD))
C("small_move", "go a bit", small(FWD))
C("small_move", "just move a tiny bit", small(FWD))
C("small_move", "Scoot a little.", small(FWD))
C("small_move", "budge a bit, would you", small(FWD))
C("small_move", "roll a little", small(FWD))
C("small_move", "um, nudge a bit", small(FWD))

# ---- slight_turn (50): +-15 deg
C("slight_turn", "turn slightly right", slight(RIGHT))
C("slight_turn", "a bit to the left", slight(LEFT))
C("slight_turn", "turn a little to the left", slight(LEFT))
C("slight_turn", "rotate slightly clockwise", slight(RIGHT))
C("slight_turn", "angle yourself a bit to the right", slight(RIGHT))
C("slight_turn", "Turn left a tiny bit.", slight(LEFT))
C("slight_turn", "pivot a touch to the right", slight(RIGHT))
C("slight_turn", "swivel a hair to the left", slight(LEFT))
C("slight_turn", "veer slightly left", slight(LEFT))
C("slight_turn", "spin right just a little", slight(RIGHT))
C("slight_turn", "rotate a little counterclockwise", slight(LEFT))
C("slight_turn", "could you turn a smidge to your right", slight(RIGHT))
C("slight_turn", "face a bit more to the left", slight(LEFT))
C("slight_turn", "turn rigth slightly", slight(RIGHT))
C("slight_turn", "Just a little to the right.", slight(RIGHT))
C("slight_turn", "point yourself slightly to the left", slight(LEFT))
C("slight_turn", "turn a tad left", slight(LEFT))
C("slight_turn", "rotate a bit to the right, please", slight(RIGHT))
C("slight_turn", "turn a little more left", slight(LEFT))
C("slight_turn", "swing slightly to the right", slight(RIGHT))
C("slight_turn", "you turn small to left side", slight(LEFT))
C("slight_turn", "Turn just a bit clockwise.", slight(RIGHT))
C("slight_turn", "yaw left slightly", slight(LEFT))
C("slight_turn", "apply a small right yaw", slight(RIGHT))
C("slight_turn", "angle left a little", slight(LEFT))
C("slight_turn", "slightly turn to the right pls", slight(RIGHT))
C("slight_turn", "turn a wee bit to the left", slight(LEFT))
C("slight_turn", "steer a bit right", slight(RIGHT))
C("slight_turn", "veer right a touch", slight(RIGHT))
C("slight_turn", "rotate a little bit anticlockwise", slight(LEFT))
C("slight_turn", "Turn slightly, to the left.", slight(LEFT))
C("slight_turn", "turn left but just barely", slight(LEFT))
C("slight_turn", "um turn a bit... right", slight(RIGHT))
C("slight_turn", "could you rotate a tiny bit to your left", slight(LEFT))
C("slight_turn", "pivot left slightly", slight(LEFT))
C("slight_turn", "trun slightly left", slight(LEFT))
C("slight_turn", "nudge your heading to the right a bit", slight(RIGHT))
C("slight_turn", "a tiny bit to the right", slight(RIGHT))
C("slight_turn", "just slightly counter-clockwise", slight(LEFT))
C("slight_turn", "Turn a hair to the right.", slight(RIGHT))
C("slight_turn", "bear slightly left", slight(LEFT))
C("slight_turn", "bear right a little", slight(RIGHT))
C("slight_turn", "rotate yourself a little bit to the right", slight(RIGHT))
C("slight_turn", "turn a smidge to the left", slight(LEFT))
C("slight_turn", "swivel right slightly", slight(RIGHT))
C("slight_turn", "Please turn a little clockwise.", slight(RIGHT))
C("slight_turn", "turn a little bit on the left", slight(LEFT))
C("slight_turn", "angle slightly clockwise", slight(RIGHT))
C("slight_turn", "spin a tiny bit left", slight(LEFT))
C("slight_turn", "aim a little more to the right", slight(RIGHT))

# ---- side_amount (40): left/right, no distance, any verb -> +-15 deg turn
C("side_amount", "shift a smidge to the right", side(RIGHT))
C("side_amount", "move a bit to the left", side(LEFT))
C("side_amount", "scoot a little to the right", side(RIGHT))
C("side_amount", "slide over to the left a bit", side(LEFT))
C("side_amount", "go a little to the right", side(RIGHT))
C("side_amount", "step slightly left", side(LEFT))
C("side_amount", "budge over to the right a touch", side(RIGHT))
C("side_amount", "move slightly right", side(RIGHT))
C("side_amount", "move over a little more to the left", side(LEFT))
C("side_amount", "drift right a bit", side(RIGHT))
C("side_amount", "edge a bit to the left", side(LEFT))
C("side_amount", "go left a tiny bit", side(LEFT))
C("side_amount", "Shift slightly to your right.", side(RIGHT))
C("side_amount", "could you scoot left a little", side(LEFT))
C("side_amount", "nudge over to the right a hair", side(RIGHT))
C("side_amount", "roll a bit to the left", side(LEFT))
C("side_amount", "move to the rigth a little", side(RIGHT))
C("side_amount", "shuffle a little to the left", side(LEFT))
C("side_amount", "drive slightly to the right", side(RIGHT))
C("side_amount", "move little bit to left side", side(LEFT))
C("side_amount", "go a wee bit right", side(RIGHT))
C("side_amount", "slide a tad to the left", side(LEFT))
C("side_amount", "scooch over to the right a bit", side(RIGHT))
C("side_amount", "creep a little to the left", side(LEFT))
C("side_amount", "just move over a touch, to the right", side(RIGHT))
C("side_amount", "head a little bit left", side(LEFT))
C("side_amount", "Move a little left please.", side(LEFT))
C("side_amount", "step to the right a bit", side(RIGHT))
C("side_amount", "inch over to the left", side(LEFT))
C("side_amount", "shift left slightly", side(LEFT))
C("side_amount", "go a bit more right", side(RIGHT))
C("side_amount", "um, move over a little... to the left", side(LEFT))
C("side_amount", "edge right a tiny bit", side(RIGHT))
C("side_amount", "could you go slightly to your left", side(LEFT))
C("side_amount", "Move a smidgen right.", side(RIGHT))
C("side_amount", "scoot over left just a little", side(LEFT))
C("side_amount", "drift a little to the left", side(LEFT))
C("side_amount", "shift a bit rightwards", side(RIGHT))
C("side_amount", "roll slightly to the right", side(RIGHT))
C("side_amount", "move a hair to the left", side(LEFT))

# ---- sequence2 (100)
S2 = "sequence2"
C(S2, "turn left and go forward two meters", turn(90), fwd(2))
C(S2, "forward 2 m then left 2 m", fwd(2), left(2))
C(S2, "Go forward 3 meters, then turn right.", fwd(3), turn(-90))
C(S2, "back up one meter and then turn around", back(1), AROUND)
C(S2, "turn around and drive five meters", AROUND, fwd(5))
C(S2, "First rotate 45 degrees to the left, then move forward 2 meters.", turn(45), fwd(2))
C(S2, "move forward 10 feet. Then turn left 90 degrees.", fwd(ft(10)), turn(90))
C(S2, "once you've turned right, go straight for four metres", turn(-90), fwd(4))
C(S2, "before you turn left, go ahead 1.5 m", fwd(1.5), turn(90))
C(S2, "go right 3 meters followed by a left turn", right(3), turn(90))
C(S2, "1. forward 2 m 2. turn right 30 degrees", fwd(2), turn(-30))
C(S2, "um, go left 2 meters and, uh, then go right 2 meters", left(2), right(2))
C(S2, "reverse 2 m, then turn 90 degrees clockwise", back(2), turn(-90))
C(S2, "Turn right sixty degrees and head forward for 6 yards.", turn(-60), fwd(yd(6)))
C(S2, "spin around then back up three feet", AROUND, back(ft(3)))
C(S2, "go forward-left 2 m and then turn right 45 degrees", diag(45, 2), turn(-45))
C(S2, "drive 8 meters forward, after that turn around", fwd(8), AROUND)
C(S2, "turn left a bit and then go forward a couple of meters", slight(LEFT), fwd(2))
C(S2, "move forward a little then turn right", small(FWD), turn(-90))
C(S2, "Go forward five metres; the door is then two metres to your left.",
  fwd(5), goal(0, 2))
C(S2, "rotate clockwise 120 degrees, then roll forward 1 meter", turn(-120), fwd(1))
C(S2, "go straight 4 m and then veer slightly right", fwd(4), slight(RIGHT))
C(S2, "pivot left, then creep forward a bit", turn(90), small(FWD))
C(S2, "head back-right 2 m, then turn left 90", diag(-135, 2), turn(90))
C(S2, "Go forward 12 meters and then turn around.", fwd(12), AROUND)
C(S2, "turn right. go 3 meters.", turn(-90), fwd(3))
C(S2, "move two and a half meters to the right and turn left", right(2.5), turn(90))
C(S2, "could you please back up 50 centimeters and then turn slightly left",
  back(cm(50)), slight(LEFT))
C(S2, "First go left 1 m, then go forward 1 m.", left(1), fwd(1))
C(S2, "after turning around, move forward 3 yards", AROUND, fwd(yd(3)))
C(S2, "go forward 6 feet, followed by a 90 degree turn to the right", fwd(ft(6)), turn(-90))
C(S2, "turn left 30 degrees then go 2 meters", turn(30), fwd(2))
C(S2, "forwrd 3 m then trun left", fwd(3), turn(90))
C(S2, "you go front 2 meter, after you turn right side", fwd(2), turn(-90))
C(S2, "drive forward a few meters, then back up one", fwd(3), back(1))
C(S2, "Step 1: turn around. Step 2: move forward 4 meters.", AROUND, fwd(4))
C(S2, "go right 1 m and then go right 1 m again", right(1), right(1))
C(S2, "rotate 90 degrees counterclockwise, and drive 10 meters", turn(90), fwd(10))
C(S2, "swing right 45 then go forward a metre and a half", turn(-45), fwd(1.5))
C(S2, "turn around, then scoot forward a little", AROUND, small(FWD))
C(S2, "Back up 2 meters, then go forward-right 1 meter.", back(2), diag(-45, 1))
C(S2, "go left five meters then turn around", left(5), AROUND)
C(S2, "move ahead seven meters and then turn slightly to the left", fwd(7), slight(LEFT))
C(S2, "turn right 15 degrees and roll forward 3 m", turn(-15), fwd(3))
C(S2, "go 2 meters and turn left", fwd(2), turn(90))
C(S2, "head forward 1 meter, then the charger is 1 meter to your right",
  fwd(1), goal(0, -1))
C(S2, "Reverse 3 feet and then go left 2 feet.", back(ft(3)), left(ft(2)))
C(S2, "spin left ninety and then back up a bit", turn(90), small(BACK))
C(S2, "go forward one point two meters followed by turning left 60 degrees",
  fwd(1.2), turn(60))
C(S2, "turn to your right, then head diagonally forward-left for 3 meters",
  turn(-90), diag(45, 3))
C(S2, "drive forward 9 meters, then rotate 135 degrees clockwise", fwd(9), turn(-135))
C(S2, "please go backward 1 meter then turn right 45 degrees", back(1), turn(-45))
C(S2, "Move 40 cm forward and then 40 cm to the left.", fwd(cm(40)), left(cm(40)))
C(S2, "before going forward 2 metres, turn around", AROUND, fwd(2))
C(S2, "turn slightly right, then go forward 5 meters", slight(RIGHT), fwd(5))
C(S2, "go left a couple of metres, then forward a couple of metres", left(2), fwd(2))
C(S2, "once you're done backing up 2 meters, turn left", back(2), turn(90))
C(S2, "u-turn and then 3 m forward", AROUND, fwd(3))
C(S2, "pivot 30 degrees to the left. Then drive 4 yards.", turn(30), fwd(yd(4)))
C(S2, "go forward 2 m, then move a bit to the right", fwd(2), side(RIGHT))
C(S2, "Could you go right four meters and then turn around for me?", right(4), AROUND)
C(S2, "rotate left 180 degrees and go ahead 1 meter", turn(180), fwd(1))
C(S2, "head diagonally back-left 1.5 m then turn around", diag(135, 1.5), AROUND)
C(S2, "forward 5, left 3", fwd(5), left(3))
C(S2, "go straight on for eleven metres and then hang a right", fwd(11), turn(-90))
C(S2, "turn 90 to the right then back up 1.5 metres", turn(-90), back(1.5))
C(S2, "Hey robot, could you um, turn left 45 degrees and then go forward 3 meters please?",
  turn(45), fwd(3))
C(S2, "edge forward 30 cm and then turn right 10 degrees", fwd(cm(30)), turn(-10))
C(S2, "back up a few feet then swing left", back(ft(3)), turn(90))
C(S2, "move forward a meter. after that, move a meter to the right.", fwd(1), right(1))
C(S2, "first spin around, then head 2 m forward-right", AROUND, diag(-45, 2))
C(S2, "go left 4 feet, then forward 4 feet", left(ft(4)), fwd(ft(4)))
C(S2, "drive forward two meters, then turn a little bit right", fwd(2), slight(RIGHT))
C(S2, "roll back 2 yards and then roll forward 1 yard", back(yd(2)), fwd(yd(1)))
C(S2, "rotate clockwise 30 degrees, followed by moving forward 80 centimeters",
  turn(-30), fwd(cm(80)))
C(S2, "go right, then go forward", right(1), fwd(1))
C(S2, "Turn around; the exit is 4 meters straight ahead of you then.", AROUND, goal(4, 0))
C(S2, "move forward six and a half meters and then turn left 90 degrees",
  fwd(6.5), turn(90))
C(S2, "back up 1 m then go left 2 m", back(1), left(2))
C(S2, "please turn right by 75 degrees and move forward 2.5 meters", turn(-75), fwd(2.5))
C(S2, "go forward 2 meters, and after that go back 1 meter", fwd(2), back(1))
C(S2, "Turn around first. Then reverse 2 meters.", AROUND, back(2))
C(S2, "head forward-left 3 m, then forward-right 3 m", diag(45, 3), diag(-45, 3))
C(S2, "you move back 3 meter and then make turn to left", back(3), turn(90))
C(S2, "rotate 20 degrees counterclockwise then advance 10 feet", turn(20), fwd(ft(10)))
C(S2, "go forward twenty inches then turn right", fwd(inch(20)), turn(-90))
C(S2, "turn left 90, go 5", turn(90), fwd(5))
C(S2, "scoot right a bit and then go forward 2 m", side(RIGHT), fwd(2))
C(S2, "move to the left 3 meters followed by a u-turn", left(3), AROUND)
C(S2, "go forward a yard and a half, then turn left forty-five degrees",
  fwd(yd(1.5)), turn(45))
C(S2, "after you go forward 4 m, turn around", fwd(4), AROUND)
C(S2, "Drive 3 metres to your right. Then drive 3 metres to your right again.",
  right(3), right(3))
C(S2, "back up two meters and then move forward-left 1 meter", back(2), diag(45, 1))
C(S2, "ok so first turn right 90 degrees and then go like 2 meters forward",
  turn(-90), fwd(2))
C(S2, "go ahead a bit then turn slightly left", small(FWD), slight(LEFT))
C(S2, "walk forward 1 m, then walk backward 2 m", fwd(1), back(2))
C(S2, "turn left 150 degrees and move forward 1 meter", turn(150), fwd(1))
C(S2, "go rigth 2m and forwad 2m", right(2), fwd(2))
C(S2, "turn clockwise 90 deg and go 3 ft", turn(-90), fwd(ft(3)))
C(S2, "Move forward 4 meters, turn around.", fwd(4), AROUND)

# ---- sequence3 (50)
S3 = "sequence3"
C(S3, "go forward 2 m, turn left, then go forward 1 m", fwd(2), turn(90), fwd(1))
C(S3, "1) forward 3 meters 2) turn right 90 degrees 3) forward 2 meters",
  fwd(3), turn(-90), fwd(2))
C(S3, "Turn around, back up 1 meter, and then turn left.", AROUND, back(1), turn(90))
C(S3, "move left 2 m, then right 2 m, then forward 1 m", left(2), right(2), fwd(1))
C(S3, "first back up 50 cm, then turn right 45 degrees, then drive forward 3 meters",
  back(cm(50)), turn(-45), fwd(3))
C(S3, "go forward 5 meters, turn around, and go forward 2 meters", fwd(5), AROUND, fwd(2))
C(S3, "turn left 30 degrees, go 4 m, turn right 30 degrees", turn(30), fwd(4), turn(-30))
C(S3, "head forward-right 2 m, then forward-left 2 m, then turn around",
  diag(-45, 2), diag(45, 2), AROUND)
C(S3, "Go straight 10 feet. Turn right. Go straight 5 feet.",
  fwd(ft(10)), turn(-90), fwd(ft(5)))
C(S3, "scoot forward a little, turn slightly left, then go forward 1 meter",
  small(FWD), slight(LEFT), fwd(1))
C(S3, "reverse 2 meters, rotate 90 degrees counterclockwise, and move forward 3 meters",
  back(2), turn(90), fwd(3))
C(S3, "go right 1 m, go right 1 m, go right 1 m", right(1), right(1), right(1))
C(S3, "turn around, drive 6 meters, then turn around again", AROUND, fwd(6), AROUND)
C(S3, "um, go ahead two meters... then turn left... then, uh, ahead one more meter",
  fwd(2), turn(90), fwd(1))
C(S3, "First go forward 1.5 metres, after that turn right 60 degrees, "
      "and finally back up half a metre", fwd(1.5), turn(-60), back(0.5))
C(S3, "Step one, turn left. Step two, forward four meters. Step three, turn right.",
  turn(90), fwd(4), turn(-90))
C(S3, "go forward-left 3 m, turn right 90, then go forward 1 m",
  diag(45, 3), turn(-90), fwd(1))
C(S3, "move 2 yards forward, then 1 yard to the left, then turn around",
  fwd(yd(2)), left(yd(1)), AROUND)
C(S3, "back up a bit, turn around, and go forward three meters",
  small(BACK), AROUND, fwd(3))
C(S3, "turn right 45 degrees, move forward 2.5 m, then turn left 135 degrees",
  turn(-45), fwd(2.5), turn(135))
C(S3, "drive forward eight meters, turn left, and then you'll see the dock "
      "2 meters in front of you, go there", fwd(8), turn(90), goal(2, 0))
C(S3, "go left 3 feet, forward 3 feet, then right 3 feet",
  left(ft(3)), fwd(ft(3)), right(ft(3)))
C(S3, "Before you do anything else, turn around; then go forward 2 meters and turn left.",
  AROUND, fwd(2), turn(90))
C(S3, "rotate 90 degrees clockwise, then move forward a few meters, "
      "followed by a slight turn to the left", turn(-90), fwd(3), slight(LEFT))
C(S3, "forward 1, right 1, forward 1", fwd(1), right(1), fwd(1))
C(S3, "go backward 1 m, then go backward 1 m more, then turn right",
  back(1), back(1), turn(-90))
C(S3, "once you've gone forward 3 m and turned left, go another 2 m",
  fwd(3), turn(90), fwd(2))
C(S3, "you go straight four meter, then turn to right side, then go straight two meter",
  fwd(4), turn(-90), fwd(2))
C(S3, "spin left 60, spin left 60, spin left 60", turn(60), turn(60), turn(60))
C(S3, "go forward 12 m, turn around, go forward 12 m", fwd(12), AROUND, fwd(12))
C(S3, "turn a little to the right, go forward 2 metres, and then move a bit to the left",
  slight(RIGHT), fwd(2), side(LEFT))
C(S3, "move forward 150 cm, then turn right 90 degrees, then reverse 50 cm",
  fwd(cm(150)), turn(-90), back(cm(50)))
C(S3, "Head back-left 2 m, then turn right 45 degrees, then go forward 1 m.",
  diag(135, 2), turn(-45), fwd(1))
C(S3, "go right two and a half meters then left two and a half meters then turn around",
  right(2.5), left(2.5), AROUND)
C(S3, "first turn left 20 degrees, then go forward 5 m, then turn right 20 degrees",
  turn(20), fwd(5), turn(-20))
C(S3, "three steps: forward 1 m, left 90 degrees, forward 1 m", fwd(1), turn(90), fwd(1))
C(S3, "Please back up 2 feet, then turn around, then drive forward 10 feet.",
  back(ft(2)), AROUND, fwd(ft(10)))
C(S3, "drive forward-right 4 m, then turn left 45 degrees and go 2 m",
  diag(-45, 4), turn(45), fwd(2))
C(S3, "move forward a couple of meters, then turn right thirty degrees, "
      "then go forward a couple more", fwd(2), turn(-30), fwd(2))
C(S3, "go forward 1 m, stop, and then turn left", fwd(1), STOP, turn(90))
C(S3, "turn left, go forward a little, then turn left again", turn(90), small(FWD), turn(90))
C(S3, "Go 4 metres forwards. After that, turn 90 degrees to the left. Then reverse 1 metre.",
  fwd(4), turn(90), back(1))
C(S3, "rotate anti-clockwise 45 degrees, roll forward six feet, "
      "then rotate clockwise 45 degrees", turn(45), fwd(ft(6)), turn(-45))
C(S3, "first go left 2 m, then go left 2 m, then go left 2 m", left(2), left(2), left(2))
C(S3, "back up 1 meter, turn right, and go forward-left 1.5 meters",
  back(1), turn(-90), diag(45, 1.5))
C(S3, "go ahead 3 m, followed by a right turn, followed by 3 m more",
  fwd(3), turn(-90), fwd(3))
C(S3, "trun around, go forwrd 2 m, then trun rigth", AROUND, fwd(2), turn(-90))
C(S3, "forward half a meter, turn right a bit, forward half a meter",
  fwd(0.5), slight(RIGHT), fwd(0.5))
C(S3, "turn right 90 degrees, then drive 7 meters, then the charging pad is "
      "1 meter to your left", turn(-90), fwd(7), goal(0, 1))
C(S3, "Could you go forward 2 meters, then do a 180, and then back up one meter?",
  fwd(2), AROUND, back(1))


# ---------------------------------------------------------------- output
HEADER = "command\tx_m\ty_m\ttheta_deg\tparts\tkind"
KINDS = ("forward", "backward", "left", "right", "diagonal", "turn", "turn_around",
         "slight_turn", "small_move", "side_amount", "implicit", "stop",
         "sequence2", "sequence3")
EXPECTED = {"sequence2": 100, "sequence3": 50, "small_move": 60, "slight_turn": 50,
            "side_amount": 40, "forward": 12, "backward": 11, "left": 11, "right": 11,
            "diagonal": 11, "turn": 11, "turn_around": 11, "implicit": 11, "stop": 11}


def main():
    seen = set()
    counts = {}
    lines = []
    for sentence, kind, parts in ROWS:
        assert kind in KINDS, kind
        assert "\t" not in sentence and "\n" not in sentence and '"' not in sentence
        assert sentence.isascii(), sentence
        key = sentence.lower().strip()
        assert key not in seen, sentence
        seen.add(key)
        want = {"sequence2": 2, "sequence3": 3}.get(kind, 1)
        assert len(parts) == want, (sentence, parts)
        if want == 1:
            assert parts[0][0] == kind, (sentence, parts)
        x, y, th = compose(parts)
        counts[kind] = counts.get(kind, 0) + 1
        lines.append((hashlib.md5(sentence.encode("utf-8")).hexdigest(),
                      "\t".join([sentence, fmt(x), fmt(y), fmt(th), str(len(parts)), kind])))
    assert counts == EXPECTED, counts
    assert len(lines) == 400
    lines.sort()
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "probe_d_commands.tsv")
    with open(out, "w", encoding="utf-8", newline="\n") as f:
        f.write(HEADER + "\n")
        for _, line in lines:
            f.write(line + "\n")
    print("wrote %s (%d commands)" % (out, len(lines)))


if __name__ == "__main__":
    main()
