#!/usr/bin/env python3
"""Probe set E: first-contact commands in five settings, with exact final poses.

Run inside this folder:  python3 make_probe_e.py
Writes probe_e_commands.tsv next to this script (deterministic: no randomness).

Each command is described structurally as a list of directive parts; the final
pose is the SE(2) composition of the parts, each relative to the pose where the
previous one ended (COMMANDS.md).  Frame: x forward, y left, theta CCW degrees,
wrapped to (-180, 180].

Part constructors (distances in metres, angles in degrees, CCW positive):
  F(d)      forward d                -> (d, 0, 0)
  B(d)      backward d (reverse)     -> (-d, 0, 0), heading kept
  L(d)      left d                   -> (0, d, +90)
  R(d)      right d                  -> (0, -d, -90)
  D(a, d)   diagonal at bearing a    -> (d cos a, d sin a, a)
  T(a)      turn in place by a       -> (0, 0, a)
  U()       turn around              -> (0, 0, 180)
  S()       stop                     -> (0, 0, 0)
  G(a, d)   implicit goal at bearing a, distance d: go there, face the travel
            -> (d cos a, d sin a, a)
Units: cm(), ft(), inch(), yd() convert to metres; a bare number is metres.
"""

import math
import os
import sys
from collections import Counter

# ----------------------------------------------------------------- units
def cm(v):
    return v / 100.0


def ft(v):
    return v * 0.3048


def inch(v):
    return v * 0.0254


def yd(v):
    return v * 0.9144


# ----------------------------------------------------------------- parts
def F(d):
    return ("forward", float(d))


def B(d):
    return ("backward", float(d))


def L(d):
    return ("left", float(d))


def R(d):
    return ("right", float(d))


def D(a, d):
    return ("diagonal", float(a), float(d))


def T(a):
    return ("turn", float(a))


def U():
    return ("turn", 180.0)


def S():
    return ("stop",)


def G(a, d):
    return ("goal", float(a), float(d))


SMALL = 0.5    # small move, m
SLIGHT = 15.0  # slight turn / small amount to the side, deg


def part_delta(p):
    """Relative pose (dx, dy, dtheta_deg) of one part, and its distance."""
    k = p[0]
    if k == "forward":
        return (p[1], 0.0, 0.0), p[1]
    if k == "backward":
        return (-p[1], 0.0, 0.0), p[1]
    if k == "left":
        return (0.0, p[1], 90.0), p[1]
    if k == "right":
        return (0.0, -p[1], -90.0), p[1]
    if k in ("diagonal", "goal"):
        a, d = p[1], p[2]
        r = math.radians(a)
        return (d * math.cos(r), d * math.sin(r), a), d
    if k == "turn":
        return (0.0, 0.0, p[1]), None
    if k == "stop":
        return (0.0, 0.0, 0.0), None
    raise ValueError(p)


def wrap(t):
    t = t % 360.0
    if t > 180.0:
        t -= 360.0
    return t


def compose(parts):
    x = y = th = 0.0
    for p in parts:
        (dx, dy, dt), _ = part_delta(p)
        r = math.radians(th)
        c, s = math.cos(r), math.sin(r)
        x, y = x + c * dx - s * dy, y + s * dx + c * dy
        th = wrap(th + dt)
    return x, y, th


# ----------------------------------------------------------------- commands
CMDS = []


def add(kind, text, *parts):
    CMDS.append((text, kind, parts))


# ======================= forward (20) =======================
# hospital ward
add("forward", "Forward two metres, quick please.", F(2))
add("forward", "Go straight ahead 8 meters to the nurses' station, please.", F(8))
add("forward", "um, could you move forward... like one point five meters?", F(1.5))
# warehouse
add("forward", "Straight down the aisle, ten metres, go.", F(10))
add("forward", "Roll forward 25 feet.", F(ft(25)))
add("forward", "move forwrd 3 m", F(3))
# kitchen
add("forward", "Dear, would you go forward about a metre for me?", F(1))
add("forward", "yo go forward like 4 meters", F(4))
add("forward", "Move forward, please.", F(1))
# museum
add("forward", "Please proceed forward seven metres, everyone is waiting at the next painting.", F(7))
add("forward", "Robot, you go front 3 meter.", F(3))
add("forward", "Advance twelve meters along the gallery.", F(12))
# parking garage
add("forward", "Pull forward 9 yards.", F(yd(9)))
add("forward", "Drive straight ahead six and a half metres.", F(6.5))
add("forward", "Keep going forward for 80 cm.", F(cm(80)))
add("forward", "a few meters forward please", F(3))
add("forward", "Head forward thirty feet, the lift is right there.", F(ft(30)))
add("forward", "Move ahead two hundred centimetres.", F(cm(200)))
add("forward", "Forward 11 m.", F(11))
add("forward", "Could you go forward a couple of meters so I can get past with the cart?", F(2))

# ======================= backward (18) =======================
add("backward", "Back up two meters, you're blocking the bed.", B(2))
add("backward", "Reverse 1.5 m please.", B(1.5))
add("backward", "go backwards 3 feet", B(ft(3)))
add("backward", "Back it up eight metres, I need the aisle clear.", B(8))
add("backward", "Reverse fifteen feet, slowly now.", B(ft(15)))
add("backward", "bakc up one meter", B(1))
add("backward", "Oh, step back a little way, about half a metre, would you?", B(0.5))
add("backward", "move back like 60 cm, ur in the way of the fridge", B(cm(60)))
add("backward", "Move backwards please.", B(1))
add("backward", "Please step backward two and a half metres from the display.", B(2.5))
add("backward", "You go to back, four meter, please.", B(4))
add("backward", "Reverse seven metres so the group can gather here.", B(7))
add("backward", "Back out 10 yards.", B(yd(10)))
add("backward", "Roll backwards a few meters.", B(3))
add("backward", "Go backward 18 inches.", B(inch(18)))
add("backward", "backwards three metres, keep facing me", B(3))
add("backward", "Reverse about twenty feet.", B(ft(20)))
add("backward", "Could you move back a couple of metres, please?", B(2))

# ======================= left (19) =======================
add("left", "Go left three metres.", L(3))
add("left", "Left, 2 m, now!", L(2))
add("left", "Move to your left about six meters, toward the window.", L(6))
add("left", "Head left 9 metres into bay C.", L(9))
add("left", "go lft 4 m", L(4))
add("left", "Move 5 feet to the left.", L(ft(5)))
add("left", "Could you go over to the left, love? About two metres.", L(2))
add("left", "go left", L(1))
add("left", "Now please move to the left, eight metres, over to the sculpture.", L(8))
add("left", "Left side you go, one meter.", L(1))
add("left", "Travel left for 350 centimetres.", L(cm(350)))
add("left", "Go left 10 m, across the lane.", L(10))
add("left", "Take it left twenty-five feet.", L(ft(25)))
add("left", "Left 11 metres please", L(11))
add("left", "Um... to the left, a couple of meters?", L(2))
add("left", "Head to your left for three yards.", L(yd(3)))
add("left", "Please go left one point two metres.", L(1.2))
add("left", "Leftwards 6.5 m.", L(6.5))
add("left", "go to the left half a metre", L(0.5))

# ======================= right (19) =======================
add("right", "Go right five meters.", R(5))
add("right", "Right two metres, hurry.", R(2))
add("right", "move rigth 3 m", R(3))
add("right", "Go right 7 metres, the pallet's there.", R(7))
add("right", "Head to the right twelve metres.", R(12))
add("right", "Move right.", R(1))
add("right", "Would you move to the right, dear, one metre and a half?", R(1.5))
add("right", "right, like 4 feet", R(ft(4)))
add("right", "Move to the right nine metres, toward the exit.", R(9))
add("right", "Please you go right side, two meter.", R(2))
add("right", "Go 6 yards to the right.", R(yd(6)))
add("right", "Go right 30 feet down the row.", R(ft(30)))
add("right", "Right, eight and a half metres.", R(8.5))
add("right", "go to ur right 3 m", R(3))
add("right", "Okay, please move to your right by 70 centimetres.", R(cm(70)))
add("right", "Head right a few metres.", R(3))
add("right", "Rightwards, six metres.", R(6))
add("right", "Go right ten meters, that's where the loading bay is.", R(10))
add("right", "Move right 40 inches.", R(inch(40)))

# ======================= diagonal (20) =======================
add("diagonal", "go forward-left 2 m", D(45, 2))
add("diagonal", "Move diagonally forward and to the right, three metres.", D(-45, 3))
add("diagonal", "Diagonal front-left, 1.5 metres.", D(45, 1.5))
add("diagonal", "Cut diagonally ahead to the right, 8 metres.", D(-45, 8))
add("diagonal", "Go 30 degrees to the left for four meters.", D(30, 4))
add("diagonal", "Head off at 60 degrees to your right, 2 m.", D(-60, 2))
add("diagonal", "back up diagonally to the left, one metre", D(135, 1))
add("diagonal", "Go backwards and to the right diagonally, 2 metres.", D(-135, 2))
add("diagonal", "go diagnally forward right like 3 ft", D(-45, ft(3)))
add("diagonal", "Go forward and to the left at an angle, about two metres, dear.", D(45, 2))
add("diagonal", "Please move diagonally ahead-left ten metres toward the far corner.", D(45, 10))
add("diagonal", "You go front-right, diagonal, five meter.", D(-45, 5))
add("diagonal", "Head diagonally forward-left 25 feet.", D(45, ft(25)))
add("diagonal", "Go at forty-five degrees to the right, eleven metres.", D(-45, 11))
add("diagonal", "Move forward right diagonal 6 m.", D(-45, 6))
add("diagonal", "go 20 degrees left of straight ahead, 9 meters", D(20, 9))
add("diagonal", "Drive diagonally back-right, three yards.", D(-135, yd(3)))
add("diagonal", "Diagonally forward to the left, seven metres please.", D(45, 7))
add("diagonal", "Forward-right, 50 cm.", D(-45, cm(50)))
add("diagonal", "Go backward-left diagonally 4 m.", D(135, 4))

# ======================= turn (18) =======================
add("turn", "Turn left.", T(90))
add("turn", "Turn right.", T(-90))
add("turn", "turn left 30 degrees", T(30))
add("turn", "Rotate clockwise 90.", T(-90))
add("turn", "Turn right 45, quickly.", T(-45))
add("turn", "Rotate counter-clockwise a hundred and twenty degrees.", T(120))
add("turn", "trun left 60 degrees", T(60))
add("turn", "Could you turn to your right, sweetheart?", T(-90))
add("turn", "turn like 10 degrees right", T(-10))
add("turn", "Please rotate twenty degrees to the left to face the tapestry.", T(20))
add("turn", "Robot, you turn to left side, ninety degree.", T(90))
add("turn", "Turn right 135 degrees.", T(-135))
add("turn", "Rotate anticlockwise 75\u00b0.", T(75))
add("turn", "Do a quarter turn to the left.", T(90))
add("turn", "Spin clockwise 150 degrees.", T(-150))
add("turn", "Turn left by one hundred and seventy degrees.", T(170))
add("turn", "Uh, turn right, twenty-five degrees.", T(-25))
add("turn", "Face your left, please.", T(90))

# ======================= turn_around (17) =======================
add("turn_around", "Turn around.", U())
add("turn_around", "u-turn", U())
add("turn_around", "Turn round, quick.", U())
add("turn_around", "Spin around.", U())
add("turn_around", "Do a one-eighty.", U())
add("turn_around", "Turn yourself around, dear.", U())
add("turn_around", "turn aroud lol", U())
add("turn_around", "Please face the other way.", U())
add("turn_around", "You turn to back side, please.", U())
add("turn_around", "Make a U-turn.", U())
add("turn_around", "About face!", U())
add("turn_around", "Turn 180 degrees.", U())
add("turn_around", "Could you turn all the way around?", U())
add("turn_around", "Face the opposite direction.", U())
add("turn_around", "Do a half turn.", U())
add("turn_around", "um, turn around please", U())
add("turn_around", "Flip around and face behind you.", U())

# ======================= slight_turn (17) =======================
add("slight_turn", "Turn slightly right.", T(-SLIGHT))
add("slight_turn", "Turn a bit to the left.", T(SLIGHT))
add("slight_turn", "Angle slightly left.", T(SLIGHT))
add("slight_turn", "Rotate a touch clockwise.", T(-SLIGHT))
add("slight_turn", "turn a little left", T(SLIGHT))
add("slight_turn", "Just turn a wee bit to your right, dear.", T(-SLIGHT))
add("slight_turn", "turn like a tiny bit right", T(-SLIGHT))
add("slight_turn", "Please turn slightly to the left so you face the painting.", T(SLIGHT))
add("slight_turn", "Little turn to right, please.", T(-SLIGHT))
add("slight_turn", "Rotate a little bit counterclockwise.", T(SLIGHT))
add("slight_turn", "A bit to the left.", T(SLIGHT))
add("slight_turn", "Turn right just a little.", T(-SLIGHT))
add("slight_turn", "tilt ur heading slightly left", T(SLIGHT))
add("slight_turn", "Face slightly more to the right.", T(-SLIGHT))
add("slight_turn", "Turn slighty rigth", T(-SLIGHT))
add("slight_turn", "Adjust your heading a tad to the left.", T(SLIGHT))
add("slight_turn", "Rotate slightly anticlockwise, please.", T(SLIGHT))

# ======================= small_move (17) =======================
add("small_move", "Move forward a little.", F(SMALL))
add("small_move", "A bit further ahead.", F(SMALL))
add("small_move", "Just inch forward a bit.", F(SMALL))
add("small_move", "Back up a little.", B(SMALL))
add("small_move", "move a little", F(SMALL))
add("small_move", "Come forward just a tiny bit, dear.", F(SMALL))
add("small_move", "scoot forward a lil", F(SMALL))
add("small_move", "Please step back a little from the glass.", B(SMALL))
add("small_move", "Go front little bit.", F(SMALL))
add("small_move", "Pull forward a touch.", F(SMALL))
add("small_move", "Move a bit.", F(SMALL))
add("small_move", "Reverse a smidge.", B(SMALL))
add("small_move", "A little further forward, please.", F(SMALL))
add("small_move", "go backwards slightly", B(SMALL))
add("small_move", "Nudge ahead a tiny bit.", F(SMALL))
add("small_move", "Move just a little bit.", F(SMALL))
add("small_move", "A little more back.", B(SMALL))

# ======================= side_amount (17) =======================
add("side_amount", "Shift a smidge to the right.", T(-SLIGHT))
add("side_amount", "Move a bit to the left.", T(SLIGHT))
add("side_amount", "Scoot a little to your left.", T(SLIGHT))
add("side_amount", "Slide over a touch to the right.", T(-SLIGHT))
add("side_amount", "Move over to the left just a little, love.", T(SLIGHT))
add("side_amount", "step a tiny bit right", T(-SLIGHT))
add("side_amount", "Please shift slightly to the left.", T(SLIGHT))
add("side_amount", "You go right, little bit.", T(-SLIGHT))
add("side_amount", "Edge a bit to the right.", T(-SLIGHT))
add("side_amount", "move a lil left", T(SLIGHT))
add("side_amount", "Nudge over to the right a tad.", T(-SLIGHT))
add("side_amount", "Go a little to the left.", T(SLIGHT))
add("side_amount", "Shift right slightly.", T(-SLIGHT))
add("side_amount", "Could you move a bit to your right?", T(-SLIGHT))
add("side_amount", "Scooch left a touch.", T(SLIGHT))
add("side_amount", "Drift a little to the rigth", T(-SLIGHT))
add("side_amount", "Sidestep a bit to the left.", T(SLIGHT))

# ======================= stop (18) =======================
add("stop", "Stop.", S())
add("stop", "Stay.", S())
add("stop", "Don't move.", S())
add("stop", "Hold your position.", S())
add("stop", "Stop right there!", S())
add("stop", "Halt.", S())
add("stop", "Freeze!", S())
add("stop", "Just stay where you are, dear.", S())
add("stop", "bro stop", S())
add("stop", "Please remain where you are.", S())
add("stop", "No move, please.", S())
add("stop", "Hold it right there.", S())
add("stop", "Stay put.", S())
add("stop", "stpo", S())
add("stop", "Whoa, stop!", S())
add("stop", "Don't go anywhere.", S())
add("stop", "Remain stationary.", S())
add("stop", "Hold still.", S())

# ======================= implicit (40) =======================
# hospital ward
add("implicit", "The trolley is 4 m to your right.", G(-90, 4))
add("implicit", "I'm behind you, two metres.", G(180, 2))
add("implicit", "Come to me, I'm 3 m ahead and to the left.", G(45, 3))
add("implicit", "Bed 12 is nine metres to your left.", G(90, 9))
add("implicit", "The crash cart is about six metres straight ahead of you.", G(0, 6))
add("implicit", "Doctor Patel is standing behind you, maybe four meters away.", G(180, 4))
add("implicit", "The sink's a metre and a half on your right.", G(-90, 1.5))
add("implicit", "The patient who called is ahead of you and to your right, seven metres.", G(-45, 7))
add("implicit", "The linen cupboard is behind you and to your left, about 2 metres.", G(135, 2))
# warehouse
add("implicit", "Pallet's ten meters to your left.", G(90, 10))
add("implicit", "The charging dock is 2 m ahead.", G(0, 2))
add("implicit", "I'm over here, 8 metres behind you.", G(180, 8))
add("implicit", "Rack B is twenty-five feet ahead of you.", G(0, ft(25)))
add("implicit", "The loading bay door is to your right, eleven metres.", G(-90, 11))
add("implicit", "Forklift's parked 5 yards behind you, go to it.", G(180, yd(5)))
add("implicit", "The empty bin is ahead and to your left, three metres.", G(45, 3))
add("implicit", "the scanner station is like 12 m on ur right", G(-90, 12))
add("implicit", "My cart is behind you and to the right, six metres.", G(-135, 6))
# home kitchen
add("implicit", "The fridge is right behind you, about a metre.", G(180, 1))
add("implicit", "I am standing on your left, three meters away.", G(90, 3))
add("implicit", "Grandma's at the table, two metres to your right.", G(-90, 2))
add("implicit", "the dog bowl is like 3 feet in front of you", G(0, ft(3)))
add("implicit", "Come here, I'm behind you, six feet.", G(180, ft(6)))
add("implicit", "The back door is seven metres ahead of you.", G(0, 7))
add("implicit", "Oven's 4 feet to your left, honey.", G(90, ft(4)))
add("implicit", "The bin is ahead of you and to your right, about one metre.", G(-45, 1))
# museum
add("implicit", "The dinosaur skeleton is ahead of you and to your left, ten metres.", G(45, 10))
add("implicit", "Our group is waiting eight meters behind you.", G(180, 8))
add("implicit", "Excuse me, the exit is 9 m on your right side.", G(-90, 9))
add("implicit", "Toilet is at your left, 5 meter.", G(90, 5))
add("implicit", "The Monet is straight in front of you, four metres.", G(0, 4))
add("implicit", "The info desk is thirty feet behind you.", G(180, ft(30)))
add("implicit", "I'm the guide, I'm standing 2 m to your right, come here.", G(-90, 2))
# parking garage
add("implicit", "My car is about 20 feet to your right.", G(-90, ft(20)))
add("implicit", "The pay machine is behind you, three yards.", G(180, yd(3)))
add("implicit", "The lift is 11 metres ahead of you.", G(0, 11))
add("implicit", "Space 42 is on your left, six and a half metres.", G(90, 6.5))
add("implicit", "I'm parked behind you and to your left, about 4 metres.", G(135, 4))
add("implicit", "The ramp's 12 yards straight ahead.", G(0, yd(12)))
add("implicit", "Come to me, I'm five metres ahead and to your right.", G(-45, 5))

# ======================= sequence2 (40) =======================
add("sequence2", "Turn left and go forward two meters.", T(90), F(2))
add("sequence2", "Forward 2 m then left 2 m.", F(2), L(2))
add("sequence2", "Go forward three metres, then turn right.", F(3), T(-90))
add("sequence2", "Back up one metre and turn left.", B(1), T(90))
add("sequence2", "Turn around and go 3 m.", U(), F(3))
add("sequence2", "Straight ahead eight metres, then right four.", F(8), R(4))
add("sequence2", "Reverse two metres, then turn right 45 degrees.", B(2), T(-45))
add("sequence2", "Go left 10 m and then forward 2 m.", L(10), F(2))
add("sequence2", "Turn right 90 and drive forward seven metres.", T(-90), F(7))
add("sequence2", "Move forward twenty feet and then turn left.", F(ft(20)), T(90))
add("sequence2", "Turn around, dear, and then come forward one metre.", U(), F(1))
add("sequence2", "go forward 2 meters and then turn around", F(2), U())
add("sequence2", "turn right then go like 3 meters", T(-90), F(3))
add("sequence2", "Move right 1 m, then back up half a metre.", R(1), B(0.5))
add("sequence2", "Go forward 1.5 metres then turn slightly left.", F(1.5), T(SLIGHT))
add("sequence2", "Please turn left 30 degrees and then walk forward six metres.", T(30), F(6))
add("sequence2", "Go ahead nine metres and then turn to face right.", F(9), T(-90))
add("sequence2", "First you turn left, after go front two meter.", T(90), F(2))
add("sequence2", "Go back 3 feet then turn right.", B(ft(3)), T(-90))
add("sequence2", "Drive forward 10 metres, then left 3 metres.", F(10), L(3))
add("sequence2", "Reverse five metres and then turn around.", B(5), U())
add("sequence2", "Turn right 60 degrees, then move 4 m.", T(-60), F(4))
add("sequence2", "Move forward a little and then turn right.", F(SMALL), T(-90))
add("sequence2", "Go left two metres then right two metres.", L(2), R(2))
add("sequence2", "go forwrd 5 m and turn lft", F(5), T(90))
add("sequence2", "Turn left ninety degrees, then back up one metre.", T(90), B(1))
add("sequence2", "Head right eight metres, then forward 3 m.", R(8), F(3))
add("sequence2", "Go forward 6 yards and then turn left 45 degrees.", F(yd(6)), T(45))
add("sequence2", "Turn a bit to the right, then go forward 2 metres.", T(-SLIGHT), F(2))
add("sequence2", "Um, move back, like, two metres? and then turn left.", B(2), T(90))
add("sequence2", "Go diagonally forward-left 3 m, then turn right.", D(45, 3), T(-90))
add("sequence2", "Turn around and back up 2 metres.", U(), B(2))
add("sequence2", "Forward 11 metres, then turn left.", F(11), T(90))
add("sequence2", "Go left 4 metres, then turn around.", L(4), U())
add("sequence2", "Please go forward one and a half metres, then step back half a metre.", F(1.5), B(0.5))
add("sequence2", "Drive forward thirty feet, then go right ten feet.", F(ft(30)), R(ft(10)))
add("sequence2", "Rotate clockwise 90 then advance 12 metres.", T(-90), F(12))
add("sequence2", "Go right a couple of metres, then go forward a few metres.", R(2), F(3))
add("sequence2", "Walk forward 4 m and then go diagonally back-right 1 m.", F(4), D(-135, 1))
add("sequence2", "Go back six metres then turn left.", B(6), T(90))

# ======================= sequence3 (20) =======================
add("sequence3", "Go forward 5 m, turn left, go 2 m.", F(5), T(90), F(2))
add("sequence3", "Turn right, go forward three metres, then turn left.", T(-90), F(3), T(90))
add("sequence3", "Back up two metres, turn around, then go forward eight metres.", B(2), U(), F(8))
add("sequence3", "Forward 3 m, right 2 m, forward 1 m.", F(3), R(2), F(1))
add("sequence3", "Turn left, go forward a metre, and then turn around, dear.", T(90), F(1), U())
add("sequence3", "go right 2 m then forward 2 m then turn left", R(2), F(2), T(90))
add("sequence3", "Please walk forward seven metres, turn right, and go forward another two metres.", F(7), T(-90), F(2))
add("sequence3", "You go front 4 meter, after turn right, after go 1 meter.", F(4), T(-90), F(1))
add("sequence3", "Reverse 3 metres, turn left 90 degrees, then drive forward 10 metres.", B(3), T(90), F(10))
add("sequence3", "Left 2 m, left 2 m, left 2 m.", L(2), L(2), L(2))
add("sequence3", "Turn around, go forward 6 m, then turn around again.", U(), F(6), U())
add("sequence3", "Go forward twenty feet, turn right 45 degrees, and go forward ten feet.", F(ft(20)), T(-45), F(ft(10)))
add("sequence3", "forward 1m, turn right 30, forward 1m", F(1), T(-30), F(1))
add("sequence3", "Move left 3 m, then back 1 m, then turn right.", L(3), B(1), T(-90))
add("sequence3", "Turn slightly left, move forward four metres, then turn slightly right.", T(SLIGHT), F(4), T(-SLIGHT))
add("sequence3", "Go diagonally forward-right 2 m, then forward 2 m, then turn left.", D(-45, 2), F(2), T(90))
add("sequence3", "Um, okay, go back a bit, then turn right, then go forward one point five metres.", B(SMALL), T(-90), F(1.5))
add("sequence3", "Head forward 9 metres, go left 3 metres, then turn around.", F(9), L(3), U())
add("sequence3", "Turn left 45, forward 2 m, turn right 45.", T(45), F(2), T(-45))
add("sequence3", "Go forward a couple of metres, then right a few metres, then forward a metre.", F(2), R(3), F(1))


# ----------------------------------------------------------------- checks
EXPECTED = {
    "forward": 20, "backward": 18, "left": 19, "right": 19, "diagonal": 20,
    "turn": 18, "turn_around": 17, "slight_turn": 17, "small_move": 17,
    "side_amount": 17, "implicit": 40, "stop": 18, "sequence2": 40,
    "sequence3": 20,
}
LONG_MIN, LONG_MAX, LONG_NEEDED = 6.0, 12.0, 60


def check():
    errs = []
    counts = Counter(k for _, k, _ in CMDS)
    if dict(counts) != EXPECTED:
        errs.append("kind counts %s != %s" % (dict(counts), EXPECTED))
    if len(CMDS) != 300:
        errs.append("%d commands, want 300" % len(CMDS))
    texts = [t for t, _, _ in CMDS]
    dup = [t for t, c in Counter(texts).items() if c > 1]
    if dup:
        errs.append("duplicate commands: %r" % dup)
    n_long = 0
    for text, kind, parts in CMDS:
        if "\t" in text or "\n" in text:
            errs.append("tab/newline in %r" % text)
        want = {"sequence2": 2, "sequence3": 3}.get(kind, 1)
        if len(parts) != want:
            errs.append("%r: %d parts for %s" % (text, len(parts), kind))
        is_long = False
        for p in parts:
            (_, _, dt), d = part_delta(p)
            if d is not None:
                if not (0.1 - 1e-9 <= d <= 12.0 + 1e-9):
                    errs.append("%r: distance %.4f out of range" % (text, d))
                if LONG_MIN - 1e-9 <= d <= LONG_MAX + 1e-9:
                    is_long = True
            if abs(dt) > 180.0 + 1e-9:
                errs.append("%r: angle %.1f out of range" % (text, dt))
        n_long += is_long
    if n_long < LONG_NEEDED:
        errs.append("only %d long commands" % n_long)
    return errs, counts, n_long


def fmt(v):
    v = round(v, 4) + 0.0  # + 0.0 turns -0.0 into 0.0
    return "%.4f" % v


def main():
    errs, counts, n_long = check()
    if errs:
        for e in errs:
            print("ERROR:", e, file=sys.stderr)
        sys.exit(1)
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "probe_e_commands.tsv")
    lines = ["command\tx_m\ty_m\ttheta_deg\tparts\tkind"]
    for text, kind, parts in CMDS:
        x, y, th = compose(parts)
        lines.append("\t".join([text, fmt(x), fmt(y), fmt(th), str(len(parts)), kind]))
    with open(out, "w", encoding="utf-8", newline="\n") as f:
        f.write("\n".join(lines) + "\n")
    print("wrote %s: %d commands, %d long (6-12 m)" % (out, len(CMDS), n_long))
    for k in EXPECTED:
        print("  %-12s %d" % (k, counts[k]))


if __name__ == "__main__":
    main()
