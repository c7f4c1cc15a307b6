#!/usr/bin/env python3
"""Build dev_commands.tsv from structured descriptions, composing parts in SE(2).

Primitives (all relative to the pose the previous part ended in):
  mv(direction_deg, distance_m, heading_change_deg)  translate then set heading
  rot(angle_deg)                                      turn in place
Conventions (COMMANDS.md): forward D -> (D,0,0); backward D -> (-D,0,0);
left D -> (0,D,90); right D -> (0,-D,-90); diagonal at angle a -> D along a,
heading a; implicit behind D -> (-D,0,180).
"""
import math, collections, os

FT, IN, YD, CM = 0.3048, 0.0254, 0.9144, 0.01

def F(d):  return ('mv', 0.0, d, 0.0)
def B(d):  return ('mv', 180.0, d, 0.0)      # reverse, heading unchanged
def L(d):  return ('mv', 90.0, d, 90.0)
def R(d):  return ('mv', -90.0, d, -90.0)
def DG(a, d): return ('mv', float(a), d, float(a))  # diagonal / implicit goal
def BEHIND(d): return DG(180, d)
def T(a):  return ('rot', float(a))

ROWS = []
def add(kind, text, *parts):
    ROWS.append((text, kind, list(parts)))

# ---------------- forward (30) ----------------
k = 'forward'
add(k, "move forward 5 meters", F(5))
add(k, "go straight ahead 12 meters", F(12))
add(k, "um, could you drive forward, like, two and a half meters?", F(2.5))
add(k, "advance 30 centimeters", F(0.30))
add(k, "walk forward ten feet", F(10*FT))
add(k, "roll ahead 1.5 m please", F(1.5))
add(k, "proceed forward", F(1))
add(k, "move 2 meters", F(2))
add(k, "go forwrd 4 meters", F(4))
add(k, "head straight on for eight metres", F(8))
add(k, "drive ahead a couple of meters", F(2))
add(k, "move forward a few meters", F(3))
add(k, "forward 7", F(7))
add(k, "step forward 10 cm", F(0.10))
add(k, "Hey robot, go forward six yards", F(6*YD))
add(k, "advance one hundred and fifty centimeters", F(1.5))
add(k, "travel 9.5 meters forward", F(9.5))
add(k, "go ahead half a meter", F(0.5))
add(k, "move forward 18 inches", F(18*IN))
add(k, "Please move ahead by eleven meters.", F(11))
add(k, "okay so I need you to go forward, um, three point five meters, thanks", F(3.5))
add(k, "drive forward 3 ft", F(3*FT))
add(k, "keep going straight for 6.25 meters", F(6.25))
add(k, "go 10 meters straight", F(10))
add(k, "forward 75cm", F(0.75))
add(k, "roll forward a meter", F(1))
add(k, "walk straight ahead for twenty feet", F(20*FT))
add(k, "Could you please advance forward by 4.2 metres", F(4.2))
add(k, "move forward five", F(5))
add(k, "get moving forward 2 and a half meters", F(2.5))

# ---------------- backward (20) ----------------
k = 'backward'
add(k, "go back three meters", B(3))
add(k, "back up 2 m", B(2))
add(k, "reverse 50 centimeters", B(0.5))
add(k, "move backward ten feet", B(10*FT))
add(k, "back up, uh, one and a half meters", B(1.5))
add(k, "reverse by 8 meters please", B(8))
add(k, "drive backwards 1 yard", B(YD))
add(k, "move back", B(1))
add(k, "back up a couple of meters", B(2))
add(k, "go backwards twelve meters", B(12))
add(k, "reverse straight back 4 meters", B(4))
add(k, "bakward 2.5 m", B(2.5))
add(k, "step back 20 cm", B(0.2))
add(k, "roll back six metres", B(6))
add(k, "back up 30 inches", B(30*IN))
add(k, "please reverse a few meters", B(3))
add(k, "move back by one hundred centimeters", B(1))
add(k, "go in reverse for 9 feet", B(9*FT))
add(k, "back it up seven meters", B(7))
add(k, "Could you back up about zero point eight meters?", B(0.8))

# ---------------- left (20) ----------------
k = 'left'
add(k, "move 4 meters to the left", L(4))
add(k, "go left", L(1))
add(k, "go left 3 m", L(3))
add(k, "travel to your left for 6 meters", L(6))
add(k, "move two meters left", L(2))
add(k, "shift left 50 cm", L(0.5))
add(k, "drive left ten feet", L(10*FT))
add(k, "travel to the left 7.5 meters", L(7.5))
add(k, "four meters to the left", L(4))
add(k, "go lfet 2 m", L(2))
add(k, "please move to your left by one and a half meters", L(1.5))
add(k, "roll left a couple meters", L(2))
add(k, "walk 12 yards to the left", L(12*YD))
add(k, "move over to the left 80 centimeters", L(0.8))
add(k, "go 9 metres to the left", L(9))
add(k, "move leftwards 1.2 m", L(1.2))
add(k, "left 5 meters", L(5))
add(k, "um, go to the left, uh, three feet", L(3*FT))
add(k, "could you move over to the left about 11 meters", L(11))
add(k, "step left 15 cm", L(0.15))

# ---------------- right (20) ----------------
k = 'right'
add(k, "go right five meters", R(5))
add(k, "move to the right 2 m", R(2))
add(k, "go right", R(1))
add(k, "drive right 10 feet", R(10*FT))
add(k, "move 3.5 meters to your right", R(3.5))
add(k, "shift right 40 cm", R(0.4))
add(k, "travel rightwards eight meters", R(8))
add(k, "um, move to the right, uh, about one meter", R(1))
add(k, "right 6 meters", R(6))
add(k, "go rigth 2 metres", R(2))
add(k, "Please move over to your right by twelve meters", R(12))
add(k, "walk a few meters to the right", R(3))
add(k, "roll to the right 4 yards", R(4*YD))
add(k, "move right, like two and a half meters", R(2.5))
add(k, "step right 25 centimeters", R(0.25))
add(k, "Would you kindly go 7 meters to the right", R(7))
add(k, "go to your right a hundred and twenty centimeters", R(1.2))
add(k, "go right 9", R(9))
add(k, "scoot right 1 foot", R(FT))
add(k, "get over to the right 10.5 m", R(10.5))

# ---------------- diagonal (25) ----------------
k = 'diagonal'
add(k, "go forward-left 2 m", DG(45, 2))
add(k, "move diagonally to the right 3 meters", DG(-45, 3))
add(k, "head front-right for 5 meters", DG(-45, 5))
add(k, "go forward and to the left, 4 meters", DG(45, 4))
add(k, "drive diagonally forward left ten feet", DG(45, 10*FT))
add(k, "move 3 m at 30 degrees to the left", DG(30, 3))
add(k, "go 2 meters at a 60 degree angle to your right", DG(-60, 2))
add(k, "travel six metres, 20 degrees to the left", DG(20, 6))
add(k, "go back-left 2 m", DG(135, 2))
add(k, "move diagonally back and to the right 1.5 meters", DG(-135, 1.5))
add(k, "go diagonally left 1 m", DG(45, 1))
add(k, "head off at 45 degrees to the left for 8 meters", DG(45, 8))
add(k, "move front left", DG(45, 1))
add(k, "drive 12 meters forward right", DG(-45, 12))
add(k, "go 75 degrees to the right for 2 m", DG(-75, 2))
add(k, "um go diagonally backwards to the left, like, 3 meters", DG(135, 3))
add(k, "diagonal forward-right, two and a half meters", DG(-45, 2.5))
add(k, "forward-left 7 yards", DG(45, 7*YD))
add(k, "go to the front right, 50 cm", DG(-45, 0.5))
add(k, "move at 30\u00b0 to your right for four meters", DG(-30, 4))
add(k, "head diagonally left, about 6 feet", DG(45, 6*FT))
add(k, "travel 11 m in a direction 15 degrees to the left", DG(15, 11))
add(k, "head forward and to the right at forty degrees for 9 metres", DG(-40, 9))
add(k, "drive rear-right 4 meters", DG(-135, 4))
add(k, "go diagnally forward to the right 70 centimeters", DG(-45, 0.7))

# ---------------- turn (30) ----------------
k = 'turn'
add(k, "turn left", T(90))
add(k, "turn right", T(-90))
add(k, "turn left 30 degrees", T(30))
add(k, "rotate clockwise 90", T(-90))
add(k, "rotate counter-clockwise 45 degrees", T(45))
add(k, "spin right by one hundred and twenty degrees", T(-120))
add(k, "pivot 60\u00b0 to the left", T(60))
add(k, "turn to the right 135 degrees", T(-135))
add(k, "swing left seventy five degrees", T(75))
add(k, "rotate cw 10 deg", T(-10))
add(k, "please turn left by ninety degrees", T(90))
add(k, "uh, turn right like 20 degrees", T(-20))
add(k, "face right", T(-90))
add(k, "rotate anticlockwise one hundred and fifty degrees", T(150))
add(k, "tunr left 45 degres", T(45))
add(k, "turn clockwize 30 degrees", T(-30))
add(k, "rotate to your left", T(90))
add(k, "turn rigth", T(-90))
add(k, "spin counterclockwise 100 degrees", T(100))
add(k, "could you rotate about 170 degrees to the right", T(-170))
add(k, "turn 45 degrees left", T(45))
add(k, "Pivot right, fifty degrees.", T(-50))
add(k, "rotate left 5 degrees", T(5))
add(k, "turn 90 degrees clockwise", T(-90))
add(k, "turn to face your left", T(90))
add(k, "rotate in place 60 degrees counterclockwise", T(60))
add(k, "rotate clockwise by a hundred and five degrees", T(-105))
add(k, "swivel to the right 80 degrees", T(-80))
add(k, "turn counter clockwise", T(90))
add(k, "spin left 25 degrees", T(25))

# ---------------- turn_around (12) ----------------
k = 'turn_around'
add(k, "turn around", T(180))
add(k, "u-turn", T(180))
add(k, "do a 180", T(180))
add(k, "spin around", T(180))
add(k, "about face", T(180))
add(k, "turn around please", T(180))
add(k, "make a U-turn", T(180))
add(k, "turn 180 degrees", T(180))
add(k, "rotate a hundred and eighty degrees to the right", T(-180))
add(k, "flip around and face the other way", T(180))
add(k, "turn to face behind you", T(180))
add(k, "um, turn yourself around", T(180))

# ---------------- slight_turn (12) ----------------
k = 'slight_turn'
add(k, "turn slightly right", T(-15))
add(k, "a bit to the left", T(15))
add(k, "shift a smidge to the right", T(-15))
add(k, "move a bit to the left", T(15))
add(k, "turn a little to the left", T(15))
add(k, "veer slightly right", T(-15))
add(k, "rotate a tiny bit to the left", T(15))
add(k, "just a little to the right", T(-15))
add(k, "scoot a tad to the left", T(15))
add(k, "nudge right a little", T(-15))
add(k, "angle yourself slightly to the left", T(15))
add(k, "ok now turn just slightly to the rigth", T(-15))

# ---------------- small_move (12) ----------------
k = 'small_move'
add(k, "move forward a little", F(0.5))
add(k, "a bit further ahead", F(0.5))
add(k, "inch forward", F(0.5))
add(k, "back up a bit", B(0.5))
add(k, "go a little further forward", F(0.5))
add(k, "creep forward a tad", F(0.5))
add(k, "reverse a little", B(0.5))
add(k, "roll ahead just a bit", F(0.5))
add(k, "move back slightly", B(0.5))
add(k, "scoot forward a smidge", F(0.5))
add(k, "come forward a little bit", F(0.5))
add(k, "back off a touch", B(0.5))

# ---------------- stop (10) ----------------
k = 'stop'
for t in ["stop", "stay", "don't move", "hold your position", "freeze!", "halt",
          "please stay right where you are", "stay put", "hold still for now",
          "stop, stop, stop"]:
    add(k, t)

# ---------------- implicit (40) ----------------
k = 'implicit'
add(k, "I am standing on your left, three meters away", L(3))
add(k, "the dock is 2 m ahead", F(2))
add(k, "I'm behind you 3 meters", BEHIND(3))
add(k, "Come to me, I'm about five meters to your right", R(5))
add(k, "There's a red box 4 feet in front of you, go to it", F(4*FT))
add(k, "The charging station is behind you, roughly 6 metres back", BEHIND(6))
add(k, "Follow me. I'm 1.5 m to your left.", L(1.5))
add(k, "the kitchen door is ten meters straight ahead, go there", F(10))
add(k, "go to the chair on your right, it's about 2 meters away", R(2))
add(k, "I'm right behind you, two and a half meters back, come here", BEHIND(2.5))
add(k, "your target is 7 meters to the left", L(7))
add(k, "drive up to the cone 80 centimeters in front of you", F(0.8))
add(k, "um, I'm over here, like, 12 feet behind you", BEHIND(12*FT))
add(k, "see the table? It's 3 yards to your right. Go to it.", R(3*YD))
add(k, "Head to the person standing 9 meters ahead of you", F(9))
add(k, "the ball is on your left side, 60 cm away, go to it", L(0.6))
add(k, "Come over to me, I'm 4 m to your right", R(4))
add(k, "There is a doorway eleven meters in front of you; drive to it", F(11))
add(k, "My position is 5 meters behind you", BEHIND(5))
add(k, "The trash can is to your left, four meters away. Please go there.", L(4))
add(k, "Meet me at the whiteboard, it's 2.2 m to your right", R(2.2))
add(k, "I'm in front of you, about 6 feet, come to me", F(6*FT))
add(k, "to your right, 8 meters, there's the exit, go to it", R(8))
add(k, "Behind you, 1 meter, is your charger. Go to it.", BEHIND(1))
add(k, "the leader is 3 meters to your left, go to them", L(3))
add(k, "Go to the box that's twenty centimetres ahead", F(0.2))
add(k, "I am behind you at a distance of seven meters", BEHIND(7))
add(k, "There's a plant a couple of meters to your left, go to it", L(2))
add(k, "Come here, I'm standing 10 feet to your right", R(10*FT))
add(k, "the elevator is about 12 meters ahead, go", F(12))
add(k, "Drive to the shelf, which is 3.5 meters behind you", BEHIND(3.5))
add(k, "hey, over here! Left of you, nine metres", L(9))
add(k, "Your destination is 50 inches to your right", R(50*IN))
add(k, "I'm ahead of you and to your left, 2 meters away, come here", DG(45, 2))
add(k, "the water cooler is in front of you to the right, about 4 meters off, go to it", DG(-45, 4))
add(k, "Go to my friend, she's standing 6.5 meters to your left", L(6.5))
add(k, "The goal marker lies 1.8 m behind you", BEHIND(1.8))
add(k, "could you come to where I am? I'm 3 feet on your right", R(3*FT))
add(k, "the printer's 5 yards straight ahead, head over to it", F(5*YD))
add(k, "I'm back here, four meters behind you", BEHIND(4))

# ---------------- sequence (70) ----------------
k = 'sequence'
add(k, "turn left and go forward two meters", T(90), F(2))
add(k, "forward 2 m then left 2 m", F(2), L(2))
add(k, "go forward 3 meters, turn right, then go forward 1 meter", F(3), T(-90), F(1))
add(k, "back up one meter and then turn around", B(1), T(180))
add(k, "turn around and drive 5 m", T(180), F(5))
add(k, "rotate 45 degrees clockwise then move forward 2 meters", T(-45), F(2))
add(k, "go right 2 m, then left 2 m", R(2), L(2))
add(k, "move forward ten feet and then turn left", F(10*FT), T(90))
add(k, "turn right 90 degrees, go straight 4 meters, then turn left 90 degrees", T(-90), F(4), T(90))
add(k, "drive forward 6 meters and then go right 3 meters", F(6), R(3))
add(k, "first go left one and a half meters, then go forward half a meter", L(1.5), F(0.5))
add(k, "uh, spin around and then go forward like eight meters", T(180), F(8))
add(k, "back up 2 feet, then turn right 30 degrees", B(2*FT), T(-30))
add(k, "go forward 1 m, turn left, go forward 1 m", F(1), T(90), F(1))
add(k, "Could you turn left 60 degrees and then roll forward 3.5 metres, please?", T(60), F(3.5))
add(k, "move 5 meters to the right and then 5 meters forward", R(5), F(5))
add(k, "Head forward 12 meters, then turn around", F(12), T(180))
add(k, "go forward-left 2 meters then turn right", DG(45, 2), T(-90))
add(k, "reverse 1.5 m, then go left 2 m", B(1.5), L(2))
add(k, "turn clockwise 120 degrees then advance 70 centimeters", T(-120), F(0.7))
add(k, "go left 3 meters, then left again 3 meters", L(3), L(3))
add(k, "walk forward twenty feet, turn right, and walk forward another ten feet", F(20*FT), T(-90), F(10*FT))
add(k, "make a u-turn and then go left 4 meters", T(180), L(4))
add(k, "go forward 2 m, then right 1 m, then forward 2 m", F(2), R(1), F(2))
add(k, "turn slightly left and then go forward 3 meters", T(15), F(3))
add(k, "move forward a little and then turn right", F(0.5), T(-90))
add(k, "rotate 90 degrees counterclockwise, then move back one meter", T(90), B(1))
add(k, "drive 4 yards forward then 2 yards to the left", F(4*YD), L(2*YD))
add(k, "go to the right 1 meter and then turn around", R(1), T(180))
add(k, "um okay so go straight for like, five meters, then turn right and go another two", F(5), T(-90), F(2))
add(k, "turn left 45 degrees, move forward 2 meters, then turn right 45 degrees", T(45), F(2), T(-45))
add(k, "back up three feet and turn left", B(3*FT), T(90))
add(k, "go diagonally forward right 3 m, then go forward 2 m", DG(-45, 3), F(2))
add(k, "step forward 50 centimeters then step right 50 centimeters", F(0.5), R(0.5))
add(k, "Turn right. Then go forward 7 meters.", T(-90), F(7))
add(k, "spin 180 degrees, roll 3 meters forward, then turn left", T(180), F(3), T(90))
add(k, "Move forward nine meters, and after that, move left two meters", F(9), L(2))
add(k, "go left a couple of meters and then forward a few meters", L(2), F(3))
add(k, "rotate right 30 degrees then go 10 meters", T(-30), F(10))
add(k, "forward 1, left 1, forward 1", F(1), L(1), F(1))
add(k, "reverse two meters then turn around", B(2), T(180))
add(k, "turn around, drive 6 m, and turn around again", T(180), F(6), T(180))
add(k, "go right 4 meters then back up 1 meter", R(4), B(1))
add(k, "Please turn to the left by 30 degrees and after that move 1.2 m forward", T(30), F(1.2))
add(k, "go forward 3 metres then go diagonally left 2 metres", F(3), DG(45, 2))
add(k, "turn right 60 and go forward 5", T(-60), F(5))
add(k, "walk 2 meters forward, then 3 meters to your right, and then turn around", F(2), R(3), T(180))
add(k, "go ahead 100 centimeters then rotate anticlockwise 90 degrees", F(1), T(90))
add(k, "move left 2 feet then right 2 feet", L(2*FT), R(2*FT))
add(k, "back up a bit then turn left", B(0.5), T(90))
add(k, "turn left then turn left again", T(90), T(90))
add(k, "drive forward eleven meters, turn right 90 degrees, then drive forward four meters", F(11), T(-90), F(4))
add(k, "go right 3 m then forward 3 m then left 3 m", R(3), F(3), L(3))
add(k, "rotate 135 degrees clockwise and then go 2.5 meters", T(-135), F(2.5))
add(k, "go forward 8 feet, then move 30 degrees to the left for 4 feet", F(8*FT), DG(30, 4*FT))
add(k, "uh turn right, uh, go forward one meter, and uh turn right again", T(-90), F(1), T(-90))
add(k, "go forward-right 2 meters, then turn left 45 degrees", DG(-45, 2), T(45))
add(k, "Make a left turn and then drive two and a half meters", T(90), F(2.5))
add(k, "move forward 150 cm, turn right 90 degrees, move forward 150 cm", F(1.5), T(-90), F(1.5))
add(k, "go left half a meter and then forward 6 meters", L(0.5), F(6))
add(k, "turn counterclockwise 20 degrees then go forward 12 meters", T(20), F(12))
add(k, "back up 4 meters, turn right, and go forward 2 meters", B(4), T(-90), F(2))
add(k, "travel 3.3 meters to the right, then travel 1.1 meters to the right", R(3.3), R(1.1))
add(k, "rotate left 90 degrees, then rotate left another 45 degrees, then go forward 1 meter", T(90), T(45), F(1))
add(k, "go 4 m forward then turn slightly right", F(4), T(-15))
add(k, "turn to your right and proceed forward for seven and a half meters", T(-90), F(7.5))
add(k, "first go forward 9 inches, then turn left 90 degrees", F(9*IN), T(90))
add(k, "drive 1 meter to the left, then 1 meter forward, then 1 meter to the right", L(1), F(1), R(1))
add(k, "move forward five metres and then back two metres", F(5), B(2))


def norm(a):
    a = math.fmod(a, 360.0)
    if a <= -180.0: a += 360.0
    if a > 180.0: a -= 360.0
    return a

def compose(parts):
    x = y = th = 0.0
    for p in parts:
        if p[0] == 'rot':
            assert abs(p[1]) <= 180
            th += p[1]
        else:
            _, direc, d, dh = p
            assert 0.1 - 1e-9 <= d <= 12 + 1e-9, (p,)
            a = math.radians(th + direc)
            x += d * math.cos(a); y += d * math.sin(a)
            th += dh
    return x, y, norm(th)

def fmt(v):
    s = f"{v:.4f}"
    return "0.0000" if s == "-0.0000" else s

def main():
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'dev_commands.tsv')
    counts = collections.Counter()
    seen = set()
    lines = ["command\tx_m\ty_m\ttheta_deg\tparts\tkind"]
    for text, kind, parts in ROWS:
        assert '\t' not in text and '\n' not in text
        assert text not in seen, text; seen.add(text)
        if kind == 'sequence': assert len(parts) in (2, 3), text
        elif kind == 'stop': assert not parts
        else: assert len(parts) == 1, text
        x, y, th = compose(parts)
        th_s = fmt(th)
        if th_s == "-180.0000": th_s = "180.0000"
        n = len(parts) if kind == 'sequence' else 1
        lines.append(f"{text}\t{fmt(x)}\t{fmt(y)}\t{th_s}\t{n}\t{kind}")
        counts[kind] += 1
    with open(out, 'w', encoding='utf-8') as f:
        f.write("\n".join(lines) + "\n")
    print(out, len(ROWS))
    for k_, v in counts.items(): print(f"  {k_}: {v}")

if __name__ == '__main__':
    main()
