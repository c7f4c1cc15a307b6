"""Generate probe_b_commands.tsv: 400 commands of 20 imagined speakers, written sentence by
sentence by a helper that read only COMMANDS.md, with final poses computed from each
sentence's structured description (parts chained in SE(2))."""
import math, collections, os
def ft(x): return x*0.3048
def inch(x): return x*0.0254
def yd(x): return x*0.9144
def cm(x): return x*0.01
def F(d): return ('forward', d)
def B(d): return ('backward', d)
def L(d): return ('left', d)
def R(d): return ('right', d)
def D(a, d): return ('diagonal', a, d)   # direction a deg from forward (CCW+), heading becomes a
def T(a): return ('turn', a)              # CCW positive
def S(): return ('stop',)
IA, IL, IR = F, L, R                      # implicit ahead/left/right = same pose as directive
def IB(d): return ('behind', d)           # (-d, 0, 180)

def local(p):
    k = p[0]
    if k == 'forward': return (p[1], 0, 0)
    if k == 'backward': return (-p[1], 0, 0)
    if k == 'left': return (0, p[1], 90)
    if k == 'right': return (0, -p[1], -90)
    if k == 'diagonal':
        a = math.radians(p[1]); return (p[2]*math.cos(a), p[2]*math.sin(a), p[1])
    if k == 'turn': return (0, 0, p[1])
    if k == 'stop': return (0, 0, 0)
    if k == 'behind': return (-p[1], 0, 180)
    raise ValueError(k)

def pose(parts):
    x = y = th = 0.0
    for p in parts:
        dx, dy, dth = local(p)
        r = math.radians(th)
        x += math.cos(r)*dx - math.sin(r)*dy
        y += math.sin(r)*dx + math.cos(r)*dy
        th += dth
    th = math.fmod(th, 360.0)
    if th > 180: th -= 360
    if th <= -180: th += 360
    if abs(x) < 5e-9: x = 0.0
    if abs(y) < 5e-9: y = 0.0
    return x, y, th

P = {}
P['child'] = [
 ("Robot, go forward three meters!", 'forward', [F(3)]),
 ("Go backwards two meters please.", 'backward', [B(2)]),
 ("Turn around, robot!", 'turn_around', [T(180)]),
 ("Can you go left? Like, four meters.", 'left', [L(4)]),
 ("Go right a teeny bit.", 'slight_turn', [T(-15)]),
 ("Turn right, robot.", 'turn', [T(-90)]),
 ("I'm behind you! Three meters behind you!", 'implicit', [IB(3)]),
 ("Go super far forward, like ten meters!", 'forward', [F(10)]),
 ("Stop stop stop!", 'stop', [S()]),
 ("Move forward a little bit.", 'small_move', [F(0.5)]),
 ("Go to the left a whole lot, like eleven meters!", 'left', [L(11)]),
 ("Turn left and then go forward two meters.", 'sequence', [T(90), F(2)]),
 ("Go forward a lot, um, eight meters, and then turn around.", 'sequence', [F(8), T(180)]),
 ("Go forward one meter and then turn left and go forward one meter.", 'sequence', [F(1), T(90), F(1)]),
 ("Turn left a tiny bit.", 'slight_turn', [T(15)]),
 ("Go diagonal, forward and left, two meters.", 'diagonal', [D(45, 2)]),
 ("Go left five meters and then right five meters.", 'sequence', [L(5), R(5)]),
 ("Turn right forty-five degrees.", 'turn', [T(-45)]),
 ("My ball is four meters in front of you, go get it!", 'implicit', [IA(4)]),
 ("Go right three meters.", 'right', [R(3)]),
]
P['elderly'] = [
 ("Would you kindly move forward two metres, please.", 'forward', [F(2)]),
 ("Now, back up about a yard, there's a good fellow.", 'backward', [B(yd(1))]),
 ("Turn yourself round, would you.", 'turn_around', [T(180)]),
 ("Go to the left, oh, six feet or so.", 'left', [L(ft(6))]),
 ("Please move to the right by seven metres.", 'right', [R(7)]),
 ("Could you turn left ninety degrees for me?", 'turn', [T(90)]),
 ("Turn a little to the right, dear.", 'slight_turn', [T(-15)]),
 ("Come forward just a little.", 'small_move', [F(0.5)]),
 ("Now then, go to your right, about fifteen feet.", 'right', [R(ft(15))]),
 ("My chair is about four metres behind you, come to me.", 'implicit', [IB(4)]),
 ("The kitchen door is nine metres straight ahead of you.", 'implicit', [IA(9)]),
 ("Go forward three metres, then turn right.", 'sequence', [F(3), T(-90)]),
 ("Go back two metres and then turn round.", 'sequence', [B(2), T(180)]),
 ("Move forward ten feet.", 'forward', [F(ft(10))]),
 ("Head off diagonally to the front right, about three metres.", 'diagonal', [D(-45, 3)]),
 ("Turn left, then go forward four metres, then turn left again.", 'sequence', [T(90), F(4), T(90)]),
 ("Rotate anticlockwise by sixty degrees, please.", 'turn', [T(60)]),
 ("Would you go to the left a couple of metres?", 'left', [L(2)]),
 ("Go along to the left eleven metres.", 'left', [L(11)]),
 ("Go diagonally forward and to the left, about eight metres.", 'diagonal', [D(45, 8)]),
]
P['nonnative'] = [
 ("You go forward 4 meter.", 'forward', [F(4)]),
 ("Please go back 3 meter.", 'backward', [B(3)]),
 ("Go left side 2 meter.", 'left', [L(2)]),
 ("Go right side 6 meter.", 'right', [R(6)]),
 ("Turn to left.", 'turn', [T(90)]),
 ("Turn right 30 degree.", 'turn', [T(-30)]),
 ("You turn around, please.", 'turn_around', [T(180)]),
 ("Go little bit forward.", 'small_move', [F(0.5)]),
 ("Turn left small, only little.", 'slight_turn', [T(15)]),
 ("Go back 7 meter, please, more far.", 'backward', [B(7)]),
 ("I am at your back, 5 meter. Come.", 'implicit', [IB(5)]),
 ("Table is in front, 7 meter. Go there.", 'implicit', [IA(7)]),
 ("Go forward 2 meter, after turn left.", 'sequence', [F(2), T(90)]),
 ("First turn right, then go 5 meter.", 'sequence', [T(-90), F(5)]),
 ("Go front-left, 3 meter.", 'diagonal', [D(45, 3)]),
 ("Go back-left 2 meter.", 'diagonal', [D(135, 2)]),
 ("Go 9 meter.", 'forward', [F(9)]),
 ("Move right side 50 centimeter.", 'right', [R(cm(50))]),
 ("Go to left 4 meter.", 'left', [L(4)]),
 ("Go forward 3 meter, turn right, go forward 2 meter.", 'sequence', [F(3), T(-90), F(2)]),
]
P['gamer'] = [
 ("Push forward 6 meters.", 'forward', [F(6)]),
 ("Fall back 2 meters.", 'backward', [B(2)]),
 ("Do a 180.", 'turn_around', [T(180)]),
 ("Turn hard right, 90 degrees.", 'turn', [T(-90)]),
 ("Turn a bit left, just a little.", 'slight_turn', [T(15)]),
 ("Go left 8 meters, go go go!", 'left', [L(8)]),
 ("Move right 5 meters to flank them.", 'right', [R(5)]),
 ("Nudge your heading a bit to the right.", 'slight_turn', [T(-15)]),
 ("Rush forward 9 meters.", 'forward', [F(9)]),
 ("Hold position.", 'stop', [S()]),
 ("I'm right behind you, 4 meters back, regroup on me.", 'implicit', [IB(4)]),
 ("Objective is 11 meters dead ahead.", 'implicit', [IA(11)]),
 ("Go diagonal forward-right 7 meters.", 'diagonal', [D(-45, 7)]),
 ("Move up forward-left 1.5 meters.", 'diagonal', [D(45, 1.5)]),
 ("Turn left, then push 3 meters.", 'sequence', [T(90), F(3)]),
 ("Sprint forward 10 meters then do a 180.", 'sequence', [F(10), T(180)]),
 ("Back off 2 meters, turn right, then go forward 4.", 'sequence', [B(2), T(-90), F(4)]),
 ("Go right 3 then left 3.", 'sequence', [R(3), L(3)]),
 ("Ease back a touch.", 'small_move', [B(0.5)]),
 ("Rotate 120 clockwise.", 'turn', [T(-120)]),
]
P['engineer'] = [
 ("Forward 2.5 m.", 'forward', [F(2.5)]),
 ("Reverse 1.2 m.", 'backward', [B(1.2)]),
 ("Left 3.5 m.", 'left', [L(3.5)]),
 ("Right 0.8 m.", 'right', [R(0.8)]),
 ("Rotate 30 degrees counterclockwise.", 'turn', [T(30)]),
 ("Rotate 135 degrees clockwise.", 'turn', [T(-135)]),
 ("Forward-left diagonal, 45 degrees, 9.5 m.", 'diagonal', [D(45, 9.5)]),
 ("Translate 12 m forward.", 'forward', [F(12)]),
 ("Diagonal, 30 degrees left of forward, 4 m.", 'diagonal', [D(30, 4)]),
 ("Travel 2 m on a line 60 degrees right of forward.", 'diagonal', [D(-60, 2)]),
 ("Reverse 2 m, rotate 90 degrees clockwise, forward 6 m.", 'sequence', [B(2), T(-90), F(6)]),
 ("Target: 6 m ahead.", 'implicit', [IA(6)]),
 ("Target at 3 m to your right.", 'implicit', [IR(3)]),
 ("Forward 4 m, then rotate 90 degrees counterclockwise.", 'sequence', [F(4), T(90)]),
 ("Rotate 90 clockwise, forward 1.5 m, rotate 90 counterclockwise.", 'sequence', [T(-90), F(1.5), T(90)]),
 ("Back 0.3 m.", 'backward', [B(0.3)]),
 ("Forward 350 cm.", 'forward', [F(cm(350))]),
 ("Minor correction: turn slightly left.", 'slight_turn', [T(15)]),
 ("Advance slightly.", 'small_move', [F(0.5)]),
 ("Backward-right diagonal, 1 m.", 'diagonal', [D(-135, 1)]),
]
P['chatty'] = [
 ("Oh hey robot! So, um, I was wondering if you could go forward like five meters? That'd be great.", 'forward', [F(5)]),
 ("Okay so the thing is, I need you to back up, maybe two meters, because I'm trying to get past.", 'backward', [B(2)]),
 ("You know what, just turn around, I think you're facing the wrong way, haha.", 'turn_around', [T(180)]),
 ("Alright, so my sister is standing about three meters to your left, could you go over to her?", 'implicit', [IL(3)]),
 ("Right, so, could you head to the right, oh, I don't know, four meters?", 'right', [R(4)]),
 ("Ooh, actually, can you turn left just a smidge? Perfect.", 'slight_turn', [T(15)]),
 ("Sorry, could you go forward a tiny bit more? Just a little.", 'small_move', [F(0.5)]),
 ("Oh no no no, stop! Stop right there!", 'stop', [S()]),
 ("So I was thinking, go forward two meters and then turn right, and then we'll see.", 'sequence', [F(2), T(-90)]),
 ("Okay here's the plan: go left six meters, then go forward three, and then turn around. Got it?", 'sequence', [L(6), F(3), T(180)]),
 ("Um, could you turn to the right, like, forty-five degrees?", 'turn', [T(-45)]),
 ("Oh gosh, could you go backwards, um, like six meters? There's a cat in the way, sorry.", 'backward', [B(6)]),
 ("Can you go, like, diagonally forward and to the left? Maybe five meters?", 'diagonal', [D(45, 5)]),
 ("Oh, and then, er, go back about a meter and a half, please.", 'backward', [B(1.5)]),
 ("Would you mind turning left? Just a normal turn, ninety degrees.", 'turn', [T(90)]),
 ("Go right, like, a couple of meters, and then go forward a few meters.", 'sequence', [R(2), F(3)]),
 ("Could you go back and to the right diagonally, maybe a couple of meters?", 'diagonal', [D(-135, 2)]),
 ("So my dad is behind you, maybe eight meters back, can you go find him?", 'implicit', [IB(8)]),
 ("Could you roll on forward for, hmm, nine meters? Is that too far? No? Great.", 'forward', [F(9)]),
 ("Can you go to the left, like, ten meters? Into the big open bit over there.", 'left', [L(10)]),
]
P['phone'] = [
 ("Hang on, sorry, robot, go forward three meters. Yeah, I'm still here, Mum.", 'forward', [F(3)]),
 ("Robot, turn right. No, not you, Dave, the robot.", 'turn', [T(-90)]),
 ("Back up two meters. Sorry, I'll ring you later.", 'backward', [B(2)]),
 ("Go left, um, five meters. Yeah, five. Sorry, I'm talking to the robot.", 'left', [L(5)]),
 ("Robot, go right, um, eleven meters. No, the robot, sorry.", 'right', [R(11)]),
 ("Robot, um, go right seven meters while I finish this call.", 'right', [R(7)]),
 ("Turn around for me. Yes, I'll be there soon.", 'turn_around', [T(180)]),
 ("Robot, the package is, er, four meters ahead of you. Go get it. Sorry, go on.", 'implicit', [IA(4)]),
 ("Turn left thirty degrees. No, the robot, I'm steering the robot.", 'turn', [T(30)]),
 ("Go forward a bit. Yeah. Sorry, what did you say?", 'small_move', [F(0.5)]),
 ("Robot, go forward two meters and then turn left. Uh-huh. Uh-huh.", 'sequence', [F(2), T(90)]),
 ("Okay. Robot, go diagonally back and to the right, two meters. Okay, go on.", 'diagonal', [D(-135, 2)]),
 ("Come to me, robot, I'm about six meters to your right. Sorry, the robot's coming over.", 'implicit', [IR(6)]),
 ("Turn a little to the left. No, I'm listening.", 'slight_turn', [T(15)]),
 ("Robot, go forward eight meters, then turn right, then go forward two. Sorry, Jen, one sec.", 'sequence', [F(8), T(-90), F(2)]),
 ("Move forward-right three meters. Sorry, it's the robot again.", 'diagonal', [D(-45, 3)]),
 ("Robot, turn right sixty degrees and then go forward four meters. Yeah, I know.", 'sequence', [T(-60), F(4)]),
 ("Go left, er, two and a half meters. Yeah, I'm on my way.", 'left', [L(2.5)]),
 ("Robot, go forward ten meters. Okay, bye, love you.", 'forward', [F(10)]),
 ("Robot, go left three meters then back up one meter. Hang on, I'm nearly done.", 'sequence', [L(3), B(1)]),
]
P['warehouse'] = [
 ("Pull forward twelve meters to the end of the aisle.", 'forward', [F(12)]),
 ("Back it up three meters.", 'backward', [B(3)]),
 ("Hang a left, six meters.", 'left', [L(6)]),
 ("Swing right four meters.", 'right', [R(4)]),
 ("Turn around, you're facing the wrong racks.", 'turn_around', [T(180)]),
 ("Pallet's ten meters straight ahead, go on.", 'implicit', [IA(10)]),
 ("Loading bay is five meters behind you.", 'implicit', [IB(5)]),
 ("Go left ten meters to the next aisle.", 'left', [L(10)]),
 ("Go forward twenty feet.", 'forward', [F(ft(20))]),
 ("Back up ten feet.", 'backward', [B(ft(10))]),
 ("Ease forward a bit.", 'small_move', [F(0.5)]),
 ("Back up five meters, turn around, then pull forward two meters.", 'sequence', [B(5), T(180), F(2)]),
 ("Turn right ninety.", 'turn', [T(-90)]),
 ("Go down the aisle nine meters, then turn right and go three meters.", 'sequence', [F(9), T(-90), F(3)]),
 ("Take it diagonal, front-left, four meters.", 'diagonal', [D(45, 4)]),
 ("Back out three meters and turn left.", 'sequence', [B(3), T(90)]),
 ("Nudge right a bit.", 'slight_turn', [T(-15)]),
 ("Turn left forty-five degrees.", 'turn', [T(45)]),
 ("Go right eleven meters, then forward five meters.", 'sequence', [R(11), F(5)]),
 ("Drive forward thirty feet.", 'forward', [F(ft(30))]),
]
P['nurse'] = [
 ("Please move forward two meters, slowly.", 'forward', [F(2)]),
 ("Could you back away from the bed one meter, please?", 'backward', [B(1)]),
 ("Go to the left about one and a half meters, to the cabinet.", 'left', [L(1.5)]),
 ("Move to the right three meters, please, next to the window.", 'right', [R(3)]),
 ("Please turn around.", 'turn_around', [T(180)]),
 ("Turn right, please.", 'turn', [T(-90)]),
 ("Please go to the right eight meters, toward the lift.", 'right', [R(8)]),
 ("The patient's bed is four meters to your right.", 'implicit', [IR(4)]),
 ("Turn left, then go forward six meters.", 'sequence', [T(90), F(6)]),
 ("I'm two meters behind you, come here please.", 'implicit', [IB(2)]),
 ("Move forward a little, closer to the bed.", 'small_move', [F(0.5)]),
 ("Turn slightly to the right so the screen faces the patient.", 'slight_turn', [T(-15)]),
 ("Go forward five meters, then turn left.", 'sequence', [F(5), T(90)]),
 ("Please go back one meter and then go left two meters.", 'sequence', [B(1), L(2)]),
 ("Rotate left twenty degrees, please.", 'turn', [T(20)]),
 ("Go diagonally forward to the right, one meter.", 'diagonal', [D(-45, 1)]),
 ("Go forward seven meters down the corridor, then turn right and go forward three meters.", 'sequence', [F(7), T(-90), F(3)]),
 ("Move a bit to the left, please.", 'slight_turn', [T(15)]),
 ("Move forward eighty centimeters.", 'forward', [F(cm(80))]),
 ("Go back-left two meters, diagonally.", 'diagonal', [D(135, 2)]),
]
P['tourist'] = [
 ("Excuse me, could you go straight ahead about four meters?", 'forward', [F(4)]),
 ("Please go back ten meters, I think we passed the museum entrance.", 'backward', [B(10)]),
 ("Please turn left, the map says left.", 'turn', [T(90)]),
 ("Go right, please, maybe eight meters.", 'right', [R(8)]),
 ("Can you go left nine meters, towards the fountain?", 'left', [L(9)]),
 ("Our hotel is about eleven meters behind you.", 'implicit', [IB(11)]),
 ("Can you go diagonally back and to the left, about four meters?", 'diagonal', [D(135, 4)]),
 ("Turn around, please, we are lost.", 'turn_around', [T(180)]),
 ("Go forward a little please, I want a photo.", 'small_move', [F(0.5)]),
 ("Turn a bit to the left for the photo.", 'slight_turn', [T(15)]),
 ("Stay here, please.", 'stop', [S()]),
 ("Go forward six meters and then turn right, please.", 'sequence', [F(6), T(-90)]),
 ("Turn right and walk three meters.", 'sequence', [T(-90), F(3)]),
 ("Please go diagonally to the front left, ten meters.", 'diagonal', [D(45, 10)]),
 ("Go back three meters, turn left, and then go ahead five meters.", 'sequence', [B(3), T(90), F(5)]),
 ("Turn right about seventy degrees.", 'turn', [T(-70)]),
 ("Go forward ten yards, please.", 'forward', [F(yd(10))]),
 ("Could you go back a few meters?", 'backward', [B(3)]),
 ("The bus stop is twelve meters in front of you.", 'implicit', [IA(12)]),
 ("Please go right two meters, then forward two meters.", 'sequence', [R(2), F(2)]),
]
P['teacher'] = [
 ("Alright, robot, move forward seven meters, please.", 'forward', [F(7)]),
 ("Now reverse two and a half meters.", 'backward', [B(2.5)]),
 ("Turn left one hundred and twenty degrees.", 'turn', [T(120)]),
 ("Turn right a quarter turn.", 'turn', [T(-90)]),
 ("Now go to the left four meters.", 'left', [L(4)]),
 ("Go to the right twelve meters.", 'right', [R(12)]),
 ("Face the opposite direction.", 'turn_around', [T(180)]),
 ("Turn just slightly to the right.", 'slight_turn', [T(-15)]),
 ("Move forward a tiny bit.", 'small_move', [F(0.5)]),
 ("Freeze!", 'stop', [S()]),
 ("The whiteboard is six meters in front of you.", 'implicit', [IA(6)]),
 ("I'm at the back of the room, ten meters behind you. Come here.", 'implicit', [IB(10)]),
 ("Go forward three meters, turn left, then go forward three meters again.", 'sequence', [F(3), T(90), F(3)]),
 ("Turn left and then go back two meters.", 'sequence', [T(90), B(2)]),
 ("Move forward and to the left, thirty degrees off straight ahead, five meters.", 'diagonal', [D(30, 5)]),
 ("Go forward two meters, then go right two meters.", 'sequence', [F(2), R(2)]),
 ("Turn a little bit to the left.", 'slight_turn', [T(15)]),
 ("Please go left, then go left again.", 'sequence', [L(1), L(1)]),
 ("Go diagonally backward to the right, three meters.", 'diagonal', [D(-135, 3)]),
 ("Back up a little.", 'small_move', [B(0.5)]),
]
P['chef'] = [
 ("Coming through! Back up a meter!", 'backward', [B(1)]),
 ("Move forward two meters to the counter.", 'forward', [F(2)]),
 ("Go left half a meter, to the stove.", 'left', [L(0.5)]),
 ("Shift right eighty centimeters.", 'right', [R(cm(80))]),
 ("Turn around, I need you facing the pass.", 'turn_around', [T(180)]),
 ("Turn left, quick.", 'turn', [T(90)]),
 ("Move left three meters, out of the walkway.", 'left', [L(3)]),
 ("The walk-in fridge is six meters behind you, go.", 'implicit', [IB(6)]),
 ("Go forward-left five meters, toward the pass.", 'diagonal', [D(45, 5)]),
 ("Go forward a touch.", 'small_move', [F(0.5)]),
 ("Scoot a bit to the left.", 'slight_turn', [T(15)]),
 ("Forward three meters, then turn right, then forward one meter.", 'sequence', [F(3), T(-90), F(1)]),
 ("Go right two meters and then turn around.", 'sequence', [R(2), T(180)]),
 ("Go diagonal, back and to the left, a meter and a half.", 'diagonal', [D(135, 1.5)]),
 ("Turn right thirty degrees.", 'turn', [T(-30)]),
 ("Take the tray to the dining room door, it's eight meters straight ahead.", 'implicit', [IA(8)]),
 ("Forward four meters, then back one meter.", 'sequence', [F(4), B(1)]),
 ("Go forward-right two meters.", 'diagonal', [D(-45, 2)]),
 ("Back up a few meters, you're in the way.", 'backward', [B(3)]),
 ("Go right six meters along the line.", 'right', [R(6)]),
]
P['teen'] = [
 ("yo robot go forward like six meters", 'forward', [F(6)]),
 ("ok now go back four", 'backward', [B(4)]),
 ("turn left lol", 'turn', [T(90)]),
 ("go right, like, nine meters", 'right', [R(9)]),
 ("bro turn around", 'turn_around', [T(180)]),
 ("go left seven meters", 'left', [L(7)]),
 ("move forward a bit", 'small_move', [F(0.5)]),
 ("turn slightly left", 'slight_turn', [T(15)]),
 ("ok stop", 'stop', [S()]),
 ("my phone's like three meters behind you, go get it", 'implicit', [IB(3)]),
 ("my friend is five meters to your right, go say hi", 'implicit', [IR(5)]),
 ("go forward ten meters then turn right", 'sequence', [F(10), T(-90)]),
 ("turn right then go forward like eight meters", 'sequence', [T(-90), F(8)]),
 ("go diagonal forward-left like six meters", 'diagonal', [D(45, 6)]),
 ("turn right 100 degrees", 'turn', [T(-100)]),
 ("ok go right four meters", 'right', [R(4)]),
 ("go left two meters, then forward two, then turn left", 'sequence', [L(2), F(2), T(90)]),
 ("go straight ahead eight meters", 'forward', [F(8)]),
 ("go back-right like three meters", 'diagonal', [D(-135, 3)]),
 ("go forward twelve feet", 'forward', [F(ft(12))]),
]
P['farmer'] = [
 ("Go on ahead twelve yards.", 'forward', [F(yd(12))]),
 ("Back her up five feet.", 'backward', [B(ft(5))]),
 ("Go left about twenty feet, by the fence.", 'left', [L(ft(20))]),
 ("Go right thirty feet to the trough.", 'right', [R(ft(30))]),
 ("Turn on around.", 'turn_around', [T(180)]),
 ("Now turn right there.", 'turn', [T(-90)]),
 ("Back on up twelve yards.", 'backward', [B(yd(12))]),
 ("The gate's about eight yards behind you.", 'implicit', [IB(yd(8))]),
 ("Swing over to the left about four yards.", 'left', [L(yd(4))]),
 ("Roll forward a little.", 'small_move', [F(0.5)]),
 ("Turn a hair to the right.", 'slight_turn', [T(-15)]),
 ("Go forward ten feet, then turn left, then go forward ten feet.", 'sequence', [F(ft(10)), T(90), F(ft(10))]),
 ("Go back four yards and turn left.", 'sequence', [B(yd(4)), T(90)]),
 ("Head off forward-left about nine feet.", 'diagonal', [D(45, ft(9))]),
 ("Turn left about forty-five degrees.", 'turn', [T(45)]),
 ("Go forward nine yards.", 'forward', [F(yd(9))]),
 ("The barn door's about five yards in front of you.", 'implicit', [IA(yd(5))]),
 ("Back up just a bit.", 'small_move', [B(0.5)]),
 ("Go right two yards, then forward three yards.", 'sequence', [R(yd(2)), F(yd(3))]),
 ("Head diagonally back and to the left, six feet.", 'diagonal', [D(135, ft(6))]),
]
P['guard'] = [
 ("Proceed forward eight meters.", 'forward', [F(8)]),
 ("Reverse five meters.", 'backward', [B(5)]),
 ("Move left three meters, now.", 'left', [L(3)]),
 ("Move right ten meters.", 'right', [R(10)]),
 ("About face.", 'turn_around', [T(180)]),
 ("Rotate left ninety degrees.", 'turn', [T(90)]),
 ("Rotate right one hundred and eighty degrees.", 'turn_around', [T(-180)]),
 ("Halt. Hold your position.", 'stop', [S()]),
 ("Move right six meters, along the wall.", 'right', [R(6)]),
 ("Checkpoint is twelve meters directly ahead.", 'implicit', [IA(12)]),
 ("Advance a little.", 'small_move', [F(0.5)]),
 ("Adjust your heading slightly left.", 'slight_turn', [T(15)]),
 ("Proceed forward six meters, then rotate right ninety degrees.", 'sequence', [F(6), T(-90)]),
 ("Move forward five meters, turn left, proceed four meters.", 'sequence', [F(5), T(90), F(4)]),
 ("Proceed forward-right at forty-five degrees, eight meters.", 'diagonal', [D(-45, 8)]),
 ("Correct your heading a touch to the right.", 'slight_turn', [T(-15)]),
 ("Rotate seventy-five degrees counterclockwise.", 'turn', [T(75)]),
 ("The exit is nine meters behind you.", 'implicit', [IB(9)]),
 ("Go diagonally forward-left, eleven meters.", 'diagonal', [D(45, 11)]),
 ("Reverse three meters, then rotate left ninety degrees.", 'sequence', [B(3), T(90)]),
]
P['parent'] = [
 ("Okay robot, go forward a meter so she can follow you.", 'forward', [F(1)]),
 ("Back up two meters, she's trying to grab you.", 'backward', [B(2)]),
 ("Go to the left five meters, away from the stairs.", 'left', [L(5)]),
 ("Go to the right a couple of meters, please.", 'right', [R(2)]),
 ("Turn around, sweetie wants to see your face.", 'turn_around', [T(180)]),
 ("Turn left so she can see your lights.", 'turn', [T(90)]),
 ("No, stop! Stay still!", 'stop', [S()]),
 ("Her toy box is three meters to your right.", 'implicit', [IR(3)]),
 ("I'm over here, six meters behind you.", 'implicit', [IB(6)]),
 ("Move forward just a bit.", 'small_move', [F(0.5)]),
 ("Turn a little to the right.", 'slight_turn', [T(-15)]),
 ("Go forward four meters, then turn around.", 'sequence', [F(4), T(180)]),
 ("Turn right, go forward two meters, then turn right again.", 'sequence', [T(-90), F(2), T(-90)]),
 ("Go diagonally forward to the right, four meters, toward the rug.", 'diagonal', [D(-45, 4)]),
 ("Turn left sixty degrees.", 'turn', [T(60)]),
 ("Go back two meters, then turn left.", 'sequence', [B(2), T(90)]),
 ("Go left two meters and then go back a meter.", 'sequence', [L(2), B(1)]),
 ("Roll forward eleven meters to the end of the hallway.", 'forward', [F(11)]),
 ("Go left twelve feet, to the kitchen.", 'left', [L(ft(12))]),
 ("Go right nine meters to the playroom.", 'right', [R(9)]),
]
P['scientist'] = [
 ("Move forward 150 centimeters.", 'forward', [F(cm(150))]),
 ("Retreat 40 centimeters.", 'backward', [B(cm(40))]),
 ("Move 25 centimeters to the left.", 'left', [L(cm(25))]),
 ("Move 60 centimeters to the right.", 'right', [R(cm(60))]),
 ("Rotate 10 degrees clockwise.", 'turn', [T(-10)]),
 ("Rotate 90 degrees counterclockwise.", 'turn', [T(90)]),
 ("Perform a 180 degree rotation.", 'turn_around', [T(180)]),
 ("Move 5 meters along a line 70 degrees to the right of forward.", 'diagonal', [D(-70, 5)]),
 ("The sample rack is 2.2 meters ahead of you.", 'implicit', [IA(2.2)]),
 ("Move 4.5 meters to the right.", 'right', [R(4.5)]),
 ("Move forward 10 centimeters.", 'forward', [F(cm(10))]),
 ("Advance a little further.", 'small_move', [F(0.5)]),
 ("Turn slightly clockwise.", 'slight_turn', [T(-15)]),
 ("Move forward 1.2 meters, then rotate 45 degrees clockwise.", 'sequence', [F(1.2), T(-45)]),
 ("Rotate 90 degrees clockwise, then move forward 80 centimeters.", 'sequence', [T(-90), F(cm(80))]),
 ("Move diagonally, 20 degrees to the left of forward, 3 meters.", 'diagonal', [D(20, 3)]),
 ("Move 2 meters forward-left at 45 degrees.", 'diagonal', [D(45, 2)]),
 ("Back up 75 centimeters, then move left 50 centimeters.", 'sequence', [B(cm(75)), L(cm(50))]),
 ("I'm 90 centimeters behind you.", 'implicit', [IB(cm(90))]),
 ("Move backward 8 meters to the door.", 'backward', [B(8)]),
]
P['coach'] = [
 ("Run it forward ten yards!", 'forward', [F(yd(10))]),
 ("Backpedal five yards!", 'backward', [B(yd(5))]),
 ("Cut left, eight yards!", 'left', [L(yd(8))]),
 ("Cut right, twelve yards!", 'right', [R(yd(12))]),
 ("Turn around, face the goal!", 'turn_around', [T(180)]),
 ("Turn right!", 'turn', [T(-90)]),
 ("Cut left three yards, then forward five yards!", 'sequence', [L(yd(3)), F(yd(5))]),
 ("I'm on the sideline, ten yards to your left.", 'implicit', [IL(yd(10))]),
 ("The cone is seven yards behind you, get there!", 'implicit', [IB(yd(7))]),
 ("Get forward a bit!", 'small_move', [F(0.5)]),
 ("Turn a touch to the left.", 'slight_turn', [T(15)]),
 ("Forward five yards, then turn right.", 'sequence', [F(yd(5)), T(-90)]),
 ("Sprint forward six yards, turn left, sprint four yards.", 'sequence', [F(yd(6)), T(90), F(yd(4))]),
 ("Go diagonal forward-right, ten yards!", 'diagonal', [D(-45, yd(10))]),
 ("Drop back diagonally to the left, three yards.", 'diagonal', [D(135, yd(3))]),
 ("Turn left thirty-five degrees.", 'turn', [T(35)]),
 ("Back up two yards and turn around.", 'sequence', [B(yd(2)), T(180)]),
 ("Go forward thirteen yards.", 'forward', [F(yd(13))]),
 ("Back up a bit!", 'small_move', [B(0.5)]),
 ("Go left, two yards!", 'left', [L(yd(2))]),
]
P['librarian'] = [
 ("Would you be so good as to proceed forward four metres?", 'forward', [F(4)]),
 ("Kindly reverse one metre, if you please.", 'backward', [B(1)]),
 ("Please proceed to the left, five and a half metres.", 'left', [L(5.5)]),
 ("Please proceed to the right, two metres.", 'right', [R(2)]),
 ("Do turn around, please.", 'turn_around', [T(180)]),
 ("Would you turn to your left, please?", 'turn', [T(90)]),
 ("Quietly now, please stop.", 'stop', [S()]),
 ("Please proceed forward three metres, turn left, and proceed a further five metres.", 'sequence', [F(3), T(90), F(5)]),
 ("The reference desk is eleven metres behind you.", 'implicit', [IB(11)]),
 ("Move forward ever so slightly.", 'small_move', [F(0.5)]),
 ("Would you turn a fraction to the left?", 'slight_turn', [T(15)]),
 ("Proceed forward six metres, then turn right, please.", 'sequence', [F(6), T(-90)]),
 ("Please turn left, proceed two metres, then turn right.", 'sequence', [T(90), F(2), T(-90)]),
 ("Please move diagonally forward and to the left, two metres.", 'diagonal', [D(45, 2)]),
 ("Would you rotate forty degrees to your right?", 'turn', [T(-40)]),
 ("Would you go backwards ever so slightly?", 'small_move', [B(0.5)]),
 ("Please proceed forward nine and a half metres, along the shelves.", 'forward', [F(9.5)]),
 ("Please go to the right seven metres, and then forward one metre.", 'sequence', [R(7), F(1)]),
 ("The periodicals section is five metres to your right.", 'implicit', [IR(5)]),
 ("Please move diagonally back and to the right, one metre.", 'diagonal', [D(-135, 1)]),
]
P['carpenter'] = [
 ("Move forward eighteen inches.", 'forward', [F(inch(18))]),
 ("Back up six inches.", 'backward', [B(inch(6))]),
 ("Go left four feet.", 'left', [L(ft(4))]),
 ("Go right two feet.", 'right', [R(ft(2))]),
 ("Turn around, I need the other side.", 'turn_around', [T(180)]),
 ("Turn right forty-five.", 'turn', [T(-45)]),
 ("Hold it right there.", 'stop', [S()]),
 ("The sawhorse is ten feet in front of you.", 'implicit', [IA(ft(10))]),
 ("Go right ten feet.", 'right', [R(ft(10))]),
 ("Move forward a hair.", 'small_move', [F(0.5)]),
 ("Turn a hair to the left.", 'slight_turn', [T(15)]),
 ("Go forward three feet, then turn left.", 'sequence', [F(ft(3)), T(90)]),
 ("Go forward eight feet, turn right, then go forward four feet.", 'sequence', [F(ft(8)), T(-90), F(ft(4))]),
 ("Go diagonal forward-left, thirty inches.", 'diagonal', [D(45, inch(30))]),
 ("Go forward twenty-four feet.", 'forward', [F(ft(24))]),
 ("Back up thirty feet to the garage door.", 'backward', [B(ft(30))]),
 ("I'm standing about five feet behind you.", 'implicit', [IB(ft(5))]),
 ("Go left six feet, then back up two feet.", 'sequence', [L(ft(6)), B(ft(2))]),
 ("Rotate left twenty-five degrees.", 'turn', [T(25)]),
 ("Back up a smidge.", 'small_move', [B(0.5)]),
]

if __name__ == '__main__':
    import sys
    rows = []
    for who, lst in P.items():
        for s, kind, parts in lst:
            assert '\t' not in s
            if kind == 'sequence': assert len(parts) in (2, 3), s
            else: assert len(parts) == 1, s
            for p in parts:
                if p[0] in ('forward','backward','left','right','behind'): assert 0.1-1e-9 <= p[1] <= 12, s
                if p[0] == 'diagonal': assert 0.1-1e-9 <= p[2] <= 12, s
                if p[0] == 'turn': assert abs(p[1]) <= 180, s
            x, y, th = pose(parts)
            rows.append((s, x, y, th, len(parts), kind, who))
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), 'probe_b_commands.tsv'), 'w') as f:
        f.write('command\tx_m\ty_m\ttheta_deg\tparts\tkind\n')
        for s, x, y, th, n, k, _ in rows:
            f.write(f'{s}\t{x:.4f}\t{y:.4f}\t{th:.4f}\t{n}\t{k}\n')
    print(len(rows), {w: len(l) for w, l in P.items()})
    print(collections.Counter(r[5] for r in rows))
    if '-v' in sys.argv:
        for r in rows: print(f'{r[6]:10s} {r[5]:12s} {r[1]:8.4f} {r[2]:8.4f} {r[3]:9.4f}  {r[0]}')
