# The keyframe database (thesis 4.3.2): one pose per controller state, the pose at the END
# of that state. Degrees. Conventions (doodles/character/skeleton.py, doodles/motion/synth/keyframes.py):
#   pelvis: torso lean from upright, + forward     belly, chest, head: + bends forward
#   upper_arm_*: + swung forward from hanging       lower_arm_*: + elbow bent (forearm forward)
#   thigh_*: + swung forward (hip flexion)           shin_*: + knee bent (shin goes back)
#   heel_*: the foot's pitch: 0 flat, + heel raised (on the toes), - toes raised (heel strike)
#   toe_*: toe bend (0)                              base: start from that keyframe; mirror: swap l/r
# Asymmetric keyframes are authored with the SWING foot on the LEFT (_l); the runner
# mirrors them when the right foot swings (thesis A.3: each leg mirrors the other).
# Sources of the poses: [Wil2001] (walk, tiptoe, jump), [Muy1955] (flips).

stand: {upper_arm_l: 6, upper_arm_r: 6, lower_arm_l: 12, lower_arm_r: 12, thigh_l: 2, thigh_r: 2, shin_l: 3, shin_r: 3}

# --- jump, leap, hop, jump-stomp (thesis A.1) ---
jump_anticipate: {pelvis: 38, belly: 6, chest: 6, head: -22, upper_arm_l: -45, upper_arm_r: -45,
                  lower_arm_l: 25, lower_arm_r: 25, thigh_l: 85, thigh_r: 85, shin_l: 105, shin_r: 105}
jump_launch: {pelvis: 8, head: -5, upper_arm_l: 105, upper_arm_r: 105, lower_arm_l: 30, lower_arm_r: 30,
              thigh_l: -2, thigh_r: -2, shin_l: 2, shin_r: 2, heel_l: 50, heel_r: 50}
jump_ascent: {pelvis: 8, upper_arm_l: 170, upper_arm_r: 170, lower_arm_l: 20, lower_arm_r: 20,
              thigh_l: 70, thigh_r: 70, shin_l: 100, shin_r: 100, heel_l: 25, heel_r: 25}
# coming down the arms stay raised (125) and swing down in the landing, as the body brakes:
# swinging down as it fell, the hands went 4-8 px a frame faster than the hips (issue 16);
# the knees come down bent (55): near straight, the fall carried on at touch-down folded
# them 60-120 px a frame for a few milliseconds (issue 16's speed review: fast backward
# jumps slowed x1.35-1.48 for it)
jump_descent: {pelvis: 10, upper_arm_l: 125, upper_arm_r: 125, lower_arm_l: 30, lower_arm_r: 30,
               thigh_l: 40, thigh_r: 40, shin_l: 55, shin_r: 55}
jump_landing: {pelvis: 34, belly: 6, head: -18, upper_arm_l: 45, upper_arm_r: 45, lower_arm_l: 35,
               lower_arm_r: 35, thigh_l: 80, thigh_r: 80, shin_l: 100, shin_r: 100}
# jumping backwards (leftwards; the character faces right; issue 16: it took off with the
# forward jump's upper body, leaning 18-30 degrees away from the travel, arms flung 79 px
# forward): the wind-up sits back with the trunk upright, the hips over the heels and the
# arms reaching forward (the counter-swing); the push-off leans the whole body into the
# travel as the arms swing down and back the way it goes; the flight keeps the trunk
# upright with the arms behind, and the legs reach back for the ground
jump_back_anticipate: {pelvis: -4, belly: 2, chest: 2, head: -8, upper_arm_l: 45, upper_arm_r: 45,
                       lower_arm_l: 30, lower_arm_r: 30, thigh_l: 74, thigh_r: 74, shin_l: 105, shin_r: 105}
jump_back_launch: {pelvis: -14, head: -4, upper_arm_l: -40, upper_arm_r: -40, lower_arm_l: 20,
                   lower_arm_r: 20, thigh_l: 6, thigh_r: 6, shin_l: 2, shin_r: 2, heel_l: 50, heel_r: 50}
jump_back_ascent: {pelvis: -8, head: -4, upper_arm_l: -45, upper_arm_r: -45, lower_arm_l: 25, lower_arm_r: 25,
                   thigh_l: 62, thigh_r: 62, shin_l: 100, shin_r: 100, heel_l: 25, heel_r: 25}
# (its knees bent as the forward jump's: jump_descent)
jump_back_descent: {pelvis: -5, head: -4, upper_arm_l: 0, upper_arm_r: 0, lower_arm_l: 25, lower_arm_r: 25,
                    thigh_l: 20, thigh_r: 20, shin_l: 55, shin_r: 55}
# landing travelling backwards (leftwards; the character faces right): weight back, the
# trunk upright and the hips straight over the heels, knees forward (thigh half the knee
# bend), arms forward for balance (issue 16: the forward lean lurched it the wrong way, and
# rising from a crouch with the hips behind the feet they sprang back 20-30 px)
jump_back_landing: {base: jump_landing, pelvis: -8, belly: 0, head: -8, upper_arm_l: 45, upper_arm_r: 45,
                    lower_arm_l: 20, lower_arm_r: 20, thigh_l: 50, thigh_r: 50, shin_l: 100, shin_r: 100}
# rising out of the landing (FOLLOWTHROUGH's end; issue 16: it stood straight up out of
# the crouch in 0.07 s, a spring): the knees still half bent, the CoM 14 px below standing
# and, as standing, over the feet (so nothing goes back as it straightens); the rest of the
# rise is the next move's, or after a stroke's last move the recovery's (rest/settle.yaml,
# 0.5 s): the body straightens slowly, as after a real landing. Its hips are near over
# the CoM too, so the straightening hardly moves them along the ground; travelling backwards
# (leftwards, facing right) the weight is back, the trunk leaning into the travel, the
# knees less forward (the forward one's hips, 9 px behind the CoM, crept 8 px back
# against the travel as the body straightened)
jump_landing_rise: {head: -4, upper_arm_l: 25, upper_arm_r: 25, lower_arm_l: 25, lower_arm_r: 25,
                    thigh_l: 38, thigh_r: 38, shin_l: 65, shin_r: 65}
jump_back_landing_rise: {pelvis: -12, head: -1, upper_arm_l: 45, upper_arm_r: 45, lower_arm_l: 25,
                         lower_arm_r: 25, thigh_l: 21, thigh_r: 21, shin_l: 65, shin_r: 65}
# the landing crouch held a beat (a jump's and a jump-stomp's FOLLOWTHROUGH; issue 16: it
# rose 2-5 px a frame at once, held, and the recovery stood up after): the legs as the
# landing left them, the head coming up and the arms settling a little (a moving hold);
# the next move, or the recovery to standing, rises out of it once
jump_landing_hold: {base: jump_landing, head: -12, upper_arm_l: 35, upper_arm_r: 35, lower_arm_l: 30,
                    lower_arm_r: 30}
jump_back_landing_hold: {base: jump_back_landing, head: -4, upper_arm_l: 38, upper_arm_r: 38}

leap_anticipate: {base: jump_anticipate, thigh_l: 40, shin_l: 90, heel_l: 30, thigh_r: 80, shin_r: 80,
                  upper_arm_l: 40, upper_arm_r: -60}
leap_launch: {base: jump_launch, thigh_l: -25, shin_l: 15, heel_l: 60, thigh_r: 30, shin_r: 40, heel_r: 20,
              upper_arm_l: 110, upper_arm_r: 30}
leap_ascent: {pelvis: 14, upper_arm_l: -40, upper_arm_r: 130, lower_arm_l: 10, lower_arm_r: 10,
              thigh_l: 85, shin_l: 10, heel_l: 10, thigh_r: -45, shin_r: 60, heel_r: 40}
# coming down the trailing leg swings forward under the hips (issue 16's speed review: left
# 80 px behind, it crossed to the lead foot in the landing's 1-2 frames, 75-117 px a frame),
# its knee forward and its foot tucked up under them, the lead leg reaching less far
# (the feet 57-78 px apart at touch-down, where they were 93-109: a quick leap's landing
# catches it in 3-4 frames)
leap_descent: {pelvis: 10, upper_arm_l: -20, upper_arm_r: 90, lower_arm_l: 20, lower_arm_r: 20,
               thigh_l: 30, shin_l: 15, heel_l: 0, thigh_r: 40, shin_r: 90, heel_r: 30}
leap_landing: {pelvis: 25, upper_arm_l: 10, upper_arm_r: 50, lower_arm_l: 30, lower_arm_r: 30,
               thigh_l: 70, shin_l: 75, thigh_r: 0, shin_r: 60, heel_r: 35}
# leaping backwards (leftwards; the character faces right; issue 16: it landed on its
# front leg with the other thrown past the end): the leg reaching back, into the travel,
# leads and lands first, on the end; the front leg trails and comes down after. The legs
# open in the air as wide as the forward leap's (issue 16: they barely parted): the lead
# leg stretched back, toes pointed, the other stretched forward
# ... and its wind-up (issue 16: it crouched into the forward lunge, the trunk 27 degrees
# away from the travel, and the CoM stood still 0.42 s): the weight sits back onto the
# leg behind, the trunk upright, the arms reaching forward; the push-off leans the body
# into the travel as the arms swing back; in the air the arm on the lead leg's side
# stays forward, the other swings back the way it goes (the arms oppose the legs)
leap_back_anticipate: {pelvis: -4, head: -6, upper_arm_l: 30, upper_arm_r: 35, lower_arm_l: 30, lower_arm_r: 30,
                       thigh_r: 50, shin_r: 95, heel_r: 0, thigh_l: 20, shin_l: 40, heel_l: 15}
leap_back_launch: {pelvis: -12, head: -4, upper_arm_l: 10, upper_arm_r: -40, lower_arm_l: 20, lower_arm_r: 20,
                   thigh_r: 14, shin_r: 20, heel_r: 40, thigh_l: 10, shin_l: 5, heel_l: 30}
leap_back_ascent: {pelvis: -4, upper_arm_l: 0, upper_arm_r: -60, lower_arm_l: 20, lower_arm_r: 20,
                   thigh_l: -60, shin_l: 8, heel_l: 30, thigh_r: 75, shin_r: 25, heel_r: 20}
leap_back_descent: {pelvis: -4, upper_arm_l: 15, upper_arm_r: -30, lower_arm_l: 20, lower_arm_r: 20,
                    thigh_l: -25, shin_l: 8, heel_l: 4, thigh_r: 45, shin_r: 60, heel_r: 15}
leap_back_landing: {pelvis: -6, upper_arm_l: 60, upper_arm_r: 45, lower_arm_l: 30, lower_arm_r: 30,
                    thigh_l: 20, shin_l: 55, heel_l: 0, thigh_r: 45, shin_r: 50, heel_r: 10}

hop_anticipate: {pelvis: 25, head: -12, upper_arm_l: 40, upper_arm_r: -40, lower_arm_l: 40, lower_arm_r: 30,
                 thigh_r: 60, shin_r: 75, thigh_l: 5, shin_l: 95, heel_l: 30}
hop_launch: {pelvis: 8, upper_arm_l: 120, upper_arm_r: 100, lower_arm_l: 20, lower_arm_r: 20,
             thigh_r: 0, shin_r: 3, heel_r: 50, thigh_l: 20, shin_l: 95, heel_l: 35}
hop_ascent: {base: hop_launch, thigh_r: 35, shin_r: 55, heel_r: 25}
hop_descent: {base: hop_launch, upper_arm_l: 80, upper_arm_r: 70, thigh_r: 25, shin_r: 30, heel_r: 0}
# the hop's DESCENT (hop_descent, the free foot still tucked behind, is the skip's): coming
# down the free knee swings forward, the foot from tucked behind to under the hips, so that
# it lands already near beside the other and only steps down in FOLLOWTHROUGH (issue 16:
# left tucked 80 px behind and 40 px up, it came down in the follow-through's three frames
# at 19-38 px a frame); in the landing's crouch it is held clear of the ground (the absorb
# carries the hips 20-30 px lower than keyed: a foot under 5 cm moving with them skates),
# knee up, toes not pointed down. The free knee comes up to 70 degrees (55 before), its
# foot ahead of the hips, not under them: the body comes down onto the hat's end with its
# hips over the bar's last quarter, and a foot under them went 25-37 px through the bar
# (issue 16); further forward (80-85) clears more but the landing leg, reaching further
# for the moved CoM, goes faster at touch-down and the governor slows more hops
hop_coming_down: {base: hop_descent, thigh_l: 70, shin_l: 95, heel_l: 20}
hop_landing: {base: hop_anticipate, thigh_l: 75, shin_l: 110, heel_l: 10}
# hopping backwards (issue 16: the forward hop's lean, 21 degrees away from the travel,
# and arms 75-80 px forward): the trunk upright, the hips over the heel, the arms reach
# forward in the wind-up and swing back the way it goes; the free foot tucked up behind
hop_back_anticipate: {pelvis: -2, head: -4, upper_arm_l: 15, upper_arm_r: 10, lower_arm_l: 35, lower_arm_r: 30,
                      thigh_r: 50, shin_r: 80, thigh_l: 10, shin_l: 90, heel_l: 30}
hop_back_launch: {pelvis: -10, head: -4, upper_arm_l: -30, upper_arm_r: -20, lower_arm_l: 20, lower_arm_r: 20,
                  thigh_r: 10, shin_r: 3, heel_r: 50, thigh_l: 20, shin_l: 95, heel_l: 35}
# going up backwards the hopping foot is tucked under the hips, towards the travel (thesis
# A.1: the landing leg reaches for the end as it comes down; issue 16: keyed trailing behind
# them, thigh 30 / shin 50, over the bar, it swung 40 px to its landing reach in the
# descent's last frames and came down through the bar's far end as it went)
hop_back_ascent: {base: hop_back_launch, pelvis: -8, thigh_r: 10, shin_r: 45, heel_r: 25}
hop_back_descent: {base: hop_back_launch, pelvis: -6, upper_arm_l: 5, upper_arm_r: 5, thigh_r: 8, shin_r: 30,
                   heel_r: 0, thigh_l: 35, shin_l: 95}
hop_back_landing: {base: hop_landing, pelvis: -6, head: -4, upper_arm_l: 40, upper_arm_r: 20,   # backwards:
                   thigh_r: 40, shin_r: 80, thigh_l: 50, shin_l: 110, heel_l: 10}  # upright, the
                   # hips over the heel, the free foot up clear of the ground as it crouches,
                   # under the hips (as forwards: it only steps down in FOLLOWTHROUGH)

# angry (thesis Figure 6.3; issue 16: it read as a happy jump): the head down, glaring,
# from the wind-up on, fists pulled up to the chest on the way up (not arms flung up),
# then, coming down, the arms driven down hard, straight, the fists just ahead of the
# shoulders' plumb line (tests/test_motion_looks.py), the
# trunk hunched and both legs stamped straight down together, the feet slammed flat, the
# body dropping low (review 5 F5: the arms came down to hang half forward, 40 degrees,
# and stayed there limp in the crouch, the head as the jump's: it read as a big jump)
# Coming down the elbows are pulled in by the ribs (the upper arm just behind the trunk,
# the forearm still bent: the fists in front of the chest, then the belly) and the landing
# drives the fists down, the forearm only near straight (20: straightened in the landing's
# fast-first absorb as the body still fell, the hands went 41-55 px a frame): keyed
# straight at the descent's end, the elbow opened as the upper arm went down and swung the
# fists out to horizontal, 78-82 px ahead of the hips (sixth outside review F5)
jumpstomp_anticipate: {base: jump_anticipate, head: 12, upper_arm_l: 30, upper_arm_r: 30,
                       lower_arm_l: 110, lower_arm_r: 110}
jumpstomp_launch: {base: jump_launch, head: 18, upper_arm_l: 70, upper_arm_r: 70, lower_arm_l: 120,
                   lower_arm_r: 120}
jumpstomp_ascent: {pelvis: 12, head: 20, upper_arm_l: 60, upper_arm_r: 60, lower_arm_l: 125,
                   lower_arm_r: 125, thigh_l: 105, thigh_r: 105, shin_l: 120, shin_r: 120}
jumpstomp_descent: {pelvis: 15, chest: 8, head: 28, upper_arm_l: -5, upper_arm_r: -5, lower_arm_l: 75,
                    lower_arm_r: 75, thigh_l: 6, thigh_r: 6, shin_l: 2, shin_r: 2, heel_l: 0, heel_r: 0}
jumpstomp_landing: {pelvis: 30, belly: 6, chest: 8, head: 28, upper_arm_l: 18, upper_arm_r: 18,
                    lower_arm_l: 20, lower_arm_r: 20, thigh_l: 85, thigh_r: 85, shin_l: 100,
                    shin_r: 100, heel_l: 0, heel_r: 0}
# ... jump-stomping backwards (issue 16: the forward lean, 25-27 degrees away from the
# travel): still angry (head down, fists to the chest, arms driven down, legs stamped
# straight down), the wind-up sitting back and the push-off leaning into the travel (see
# jump_back_launch)
jumpstomp_back_anticipate: {base: jump_back_anticipate, head: 14, upper_arm_l: 30, upper_arm_r: 30,
                            lower_arm_l: 110, lower_arm_r: 110}
jumpstomp_back_launch: {base: jump_back_launch, head: 18, upper_arm_l: -20, upper_arm_r: -20, lower_arm_l: 120,
                        lower_arm_r: 120}
jumpstomp_back_ascent: {pelvis: -6, head: 20, upper_arm_l: -20, upper_arm_r: -20, lower_arm_l: 125,
                        lower_arm_r: 125, thigh_l: 94, thigh_r: 94, shin_l: 120, shin_r: 120}
jumpstomp_back_descent: {pelvis: -4, chest: 6, head: 28, upper_arm_l: 10, upper_arm_r: 10, lower_arm_l: 4,
                         lower_arm_r: 4, thigh_l: 2, thigh_r: 2, shin_l: 2, shin_r: 2, heel_l: 0, heel_r: 0}
# ... landing backwards the trunk stays over the heels (see jump_back_landing), still angry
jumpstomp_back_landing: {base: jumpstomp_landing, pelvis: -6, belly: 0, chest: 6, head: 24, thigh_l: 50,
                         thigh_r: 50, upper_arm_l: 6, upper_arm_r: 6, lower_arm_l: 4, lower_arm_r: 4}
# ... held a beat, as the jump's (jump_landing_hold): the slam's weight stays down, the
# fists still driven down
jumpstomp_landing_hold: {base: jumpstomp_landing, head: 24, upper_arm_l: 20, upper_arm_r: 20,
                         lower_arm_l: 8, lower_arm_r: 8}
jumpstomp_back_landing_hold: {base: jumpstomp_back_landing, head: 22, upper_arm_l: 8,
                              upper_arm_r: 8, lower_arm_l: 8, lower_arm_r: 8}

# --- the travel's bounds (controllers/travel/: the way to a far stroke's start) ---
# A jump's crouch, push, tuck, reach and landing, flown two to three times as fast as a
# drawn jump (a whole travel in about a second: sixth outside review, F4), so the limbs
# move less about the CoM: every joint's speed is the CoM's plus its own, and a bound's
# CoM already uses 60 % of the joint-speed limit (config.yaml app.travel_flight_share). The arms
# swing forward and up, not overhead (the jump's 215 degree swing in a 0.04 s push: hands
# 22-28 px a frame about the CoM); tucked, the knees come up less; coming down backwards
# the thighs stay forward and the shins reach back a little (jump_back_descent's thighs,
# swinging back with the travel, took the knees 46 px a frame; shins at 65, 43 px just
# before touch-down)
bound_anticipate: {base: jump_anticipate, upper_arm_l: -20, upper_arm_r: -20}
bound_launch: {base: jump_launch, upper_arm_l: 70, upper_arm_r: 70}
bound_ascent: {base: jump_ascent, upper_arm_l: 100, upper_arm_r: 100, thigh_l: 50, thigh_r: 50,
               shin_l: 80, shin_r: 80}
# a rebound's flight (travel/rebound.yaml) tucks deeper: it leaves a brief contact half-
# pushed, not from the standing bound's straight push, and keyed as the bound it changed its
# shape half as much (1.6-2.0 px a frame, bench/travel_check.py shape/f; a bound from
# standing 3.0): the knees come up into a bounding tuck before the legs reach to land
rebound_ascent: {base: bound_ascent, upper_arm_l: 115, upper_arm_r: 115, thigh_l: 70, thigh_r: 70,
                 shin_l: 105, shin_r: 105}
bound_descent: {base: jump_descent, upper_arm_l: 75, upper_arm_r: 75}
bound_landing: {base: jump_landing, upper_arm_l: 45, upper_arm_r: 45}
bound_back_ascent: {base: jump_back_ascent, thigh_l: 50, thigh_r: 50, shin_l: 90, shin_r: 90}
bound_back_descent: {base: jump_back_descent, upper_arm_l: -20, upper_arm_r: -20, thigh_l: 45,
                     thigh_r: 45, shin_l: 75, shin_r: 75}

# --- flips (thesis A.2, [Muy1955]) ---
flip_crouch: {base: jump_anticipate, upper_arm_l: -50, upper_arm_r: -50}
flip_launch: {base: jump_launch, upper_arm_l: 120, upper_arm_r: 120}
# the knees come up as the feet leave (issue 16: they skated 33-90 px on their toes before)
flip_ascent: {pelvis: 5, upper_arm_l: 175, upper_arm_r: 175, thigh_l: 95, thigh_r: 95, shin_l: 115, shin_r: 115,
              heel_l: 20, heel_r: 20}
# the tucked ball of thesis A.2 (issue 16: it was a loose sprawl): the back rounded, the
# knees pulled up to the chest, the heels to the seat, the hands holding the shins
flip_curl: {pelvis: 10, belly: 30, chest: 30, head: 35, upper_arm_l: 40, upper_arm_r: 40, lower_arm_l: 35,
            lower_arm_r: 35, thigh_l: 155, thigh_r: 155, shin_l: 155, shin_r: 155, heel_l: 20, heel_r: 20}
flip_spin: {base: flip_curl}
flip_uncurl: {pelvis: 8, upper_arm_l: 120, upper_arm_r: 120, lower_arm_l: 20, lower_arm_r: 20,
              thigh_l: 35, thigh_r: 35, shin_l: 40, shin_r: 40}
flip_landing: {base: jump_landing}
flip_back_landing: {base: jump_back_landing}     # travelling backwards (see jump_back_landing)

# --- walk, tiptoe, stomp, stiff-walk (thesis A.3, [Wil2001]); swing foot = left ---
walk_down: {pelvis: 6, upper_arm_l: 28, upper_arm_r: -28, lower_arm_l: 25, lower_arm_r: 15,
            thigh_r: 22, shin_r: 28, heel_r: 0, thigh_l: -22, shin_l: 32, heel_l: 35}
walk_passing: {pelvis: 4, upper_arm_l: 5, upper_arm_r: -5, lower_arm_l: 15, lower_arm_r: 15,
               thigh_r: 2, shin_r: 6, heel_r: 0, thigh_l: 40, shin_l: 75, heel_l: 10}
walk_up: {pelvis: 5, upper_arm_l: -22, upper_arm_r: 22, lower_arm_l: 10, lower_arm_r: 25,
          thigh_r: -18, shin_r: 6, heel_r: 25, thigh_l: 42, shin_l: 30, heel_l: 0}
walk_contact: {pelvis: 5, upper_arm_l: -30, upper_arm_r: 30, lower_arm_l: 10, lower_arm_r: 28,
               thigh_r: -24, shin_r: 10, heel_r: 18, thigh_l: 28, shin_l: 3, heel_l: -15}
# walking backwards (travelling leftwards; the character faces right; issue 16: not the
# forward cycle reversed): weight back (the trunk leans into the travel), the foot reaching
# back lands toe first, then the heel; the one in front leaves heel last, toes up
walk_back_down: {base: walk_down, pelvis: -5, head: -3, heel_l: -15, heel_r: 0}
walk_back_passing: {base: walk_passing, pelvis: -6, head: -3, heel_l: 15}
walk_back_up: {base: walk_up, pelvis: -6, head: -3, heel_l: 25, heel_r: -8}
walk_back_contact: {base: walk_contact, pelvis: -5, head: -3, heel_l: 28, heel_r: -12}

# an airy tiptoe (issue 16: it read as a crouched sneak): up on the toes, the trunk
# upright and the chest lifted, the knees only soft, the hands floating in front (the
# leading upper arm 22 degrees forward in DOWN, not 32: coming up from standing the hands
# swung out past their pose, fifth review F9)
tiptoe_down: {pelvis: 2, chest: -3, head: -5, upper_arm_l: 22, upper_arm_r: 10, lower_arm_l: 112,
              lower_arm_r: 105, thigh_r: 10, shin_r: 14, heel_r: 40, thigh_l: -14, shin_l: 22, heel_l: 55}
tiptoe_passing: {base: tiptoe_down, thigh_r: 4, shin_r: 6, heel_r: 55, thigh_l: 30, shin_l: 55, heel_l: 45,
                 upper_arm_l: 20, upper_arm_r: 20}
tiptoe_up: {base: tiptoe_down, thigh_r: -6, shin_r: 6, heel_r: 55, thigh_l: 35, shin_l: 30, heel_l: 45,
            upper_arm_l: 15, upper_arm_r: 25}
tiptoe_contact: {base: tiptoe_down, thigh_r: -12, shin_r: 12, heel_r: 55, thigh_l: 22, shin_l: 12, heel_l: 40,
                 upper_arm_l: 15, upper_arm_r: 25}
# tiptoeing backwards (leftwards, facing right): the weight back (the trunk leans into the
# travel), the support leg straighter, the foot reaching back lands on its toes. In DOWN
# the foot in front, about to reach back, stays flat and the support foot rolls up a
# little less (issue 16: rising onto the toes carries the ankles, and the hips over them,
# forwards, which leftwards is against the travel: the first step from standing lurched
# that way 8-12 px in 0.08 s; now 1-5)
# The hands come up close in front (upper arms at 0 and -4 degrees, then forwards in
# PASSING): from the forward DOWN's 32 the forearm passed level 40 px ahead and the hands
# folded back 10 px as the body went back (fifth review F9)
tiptoe_back_down: {base: tiptoe_down, pelvis: -4, chest: -2, head: -4, thigh_r: 6, shin_r: 8, heel_r: 35, heel_l: 0,
                   upper_arm_l: 0, upper_arm_r: -4}
tiptoe_back_passing: {base: tiptoe_passing, pelvis: -5, chest: -2, head: -4, thigh_r: 2, shin_r: 3}
tiptoe_back_up: {base: tiptoe_up, pelvis: -5, chest: -2, head: -4, thigh_r: -2, shin_r: 3, heel_l: 55}
tiptoe_back_contact: {base: tiptoe_contact, pelvis: -4, chest: -2, head: -4, thigh_r: -6, shin_r: 8, heel_l: 55}

# a heavy stomp (issue 16): the body rises as the knee is hauled up high (DOWN, PASSING,
# UP: no squat before the lift), the foot is slammed down flat (CONTACT) and the body
# drops INTO the footfall (IMPACT: the knees give, the trunk and head sag, the arms hang),
# held there a moment (HOLD) before the next step rises out of it: the trunk stays bowed
# and the foot behind rolls on up onto its toes as the step sets off (DOWN), and comes
# upright as the body goes on over the support foot (PASSING, UP). Straightening first,
# over still feet, drew the CoM 12 px back against the travel (fourth review F9)
stomp_down: {pelvis: 24, belly: 8, head: 12, upper_arm_l: 20, upper_arm_r: -12, lower_arm_l: 40,
             lower_arm_r: 40, thigh_r: 20, shin_r: 26, heel_r: 0, thigh_l: -20, shin_l: 34, heel_l: 40}
stomp_passing: {base: stomp_down, pelvis: 18, thigh_r: 4, shin_r: 8, thigh_l: 85, shin_l: 90, heel_l: 0,
                upper_arm_l: 10, upper_arm_r: 0}
stomp_up: {base: stomp_down, pelvis: 8, thigh_r: 0, shin_r: 4, heel_r: 12, thigh_l: 80, shin_l: 60, heel_l: 0,
           upper_arm_l: -30, upper_arm_r: 40}
stomp_contact: {base: stomp_down, pelvis: 14, thigh_r: -2, shin_r: 22, heel_r: 20, thigh_l: 35, shin_l: 30,
                heel_l: 0, upper_arm_l: -40, upper_arm_r: 45}
stomp_impact: {pelvis: 24, belly: 8, head: 12, upper_arm_l: -15, upper_arm_r: 20, lower_arm_l: 45,
               lower_arm_r: 45, thigh_r: 6, shin_r: 37, heel_r: 30, thigh_l: 50, shin_l: 60, heel_l: 0}
stomp_hold: {base: stomp_impact, head: 14, upper_arm_l: -10, upper_arm_r: 15}
# stomping backwards (leftwards, facing right): the weight back (the trunk upright, leaning
# into the travel), the foot reaching back pointed down, toe first, then slammed flat; the
# drop sags the chest and head, not the hips forward
stomp_back_down: {base: stomp_down, pelvis: -6, belly: 2, head: 4, heel_l: -10, thigh_r: 14, shin_r: 18}
stomp_back_passing: {base: stomp_passing, pelvis: -8, belly: 2, head: 4, heel_l: 20}
stomp_back_up: {base: stomp_up, pelvis: -8, belly: 2, head: 4, heel_l: 30}
stomp_back_contact: {base: stomp_contact, pelvis: -8, belly: 2, head: 4, heel_l: 12, heel_r: 0,
                     thigh_r: 16, shin_r: 22, upper_arm_l: 30, upper_arm_r: 10}
# ... and the weight settles back onto the foot that stamped: the drop bends the support
# knee (its shin and thigh go forward), so the trunk leans back a little more and the arms
# are driven down rather than forward, the head still bowed (review 5 F6: bowing the belly
# and swinging the arms forward over still feet drew the CoM 2-3 px back against the travel)
stomp_back_impact: {base: stomp_impact, pelvis: -14, belly: 2, chest: 0, head: 12, thigh_r: 34, shin_r: 70,
                    heel_r: 0, upper_arm_l: -6, upper_arm_r: -10}
stomp_back_hold: {base: stomp_back_impact, pelvis: -15, head: 14}

stiff_down: {pelvis: 0, upper_arm_l: 40, upper_arm_r: -40, thigh_r: 15, thigh_l: -15, heel_l: 8}
stiff_passing: {pelvis: 0, upper_arm_l: 5, upper_arm_r: -5, heel_r: 35}
stiff_up: {pelvis: 0, upper_arm_l: -35, upper_arm_r: 35, thigh_r: -15, thigh_l: 25, heel_r: 35}
stiff_contact: {pelvis: 0, upper_arm_l: -45, upper_arm_r: 45, thigh_r: -18, thigh_l: 18, heel_r: 15, heel_l: -10}
# stiff-walking backwards (leftwards, facing right): the weight a little back, the foot in
# front rocks back onto its heel as the body leaves it, the one reaching back lands toe first
# the stamp that ends a stiff step (its foot held down): the arms swing on through, so
# the body is never still between steps (issue 16's seams: 0.2 s frozen before a leap)
stiff_stamp: {base: stiff_contact, upper_arm_l: -58, upper_arm_r: 58}
stiff_back_stamp: {base: stiff_back_contact, upper_arm_l: -58, upper_arm_r: 58}
stiff_back_down: {base: stiff_down, pelvis: -3, heel_l: -8}
stiff_back_passing: {base: stiff_passing, pelvis: -3}
stiff_back_up: {base: stiff_up, pelvis: -3}
stiff_back_contact: {base: stiff_contact, pelvis: -3, heel_l: 12}

# --- moonwalk and shuffle (thesis A.4); the first dragged foot = left ---
moon_lift: {pelvis: -4, head: 5, upper_arm_l: 15, upper_arm_r: -10, lower_arm_l: 45, lower_arm_r: 30,
            thigh_r: 28, shin_r: 50, heel_r: 45, thigh_l: -2, shin_l: 2, heel_l: 0}
moon_drag: {base: moon_lift, upper_arm_l: -10, upper_arm_r: 15}
moon_lift_b: {mirror: moon_lift}
moon_drag_b: {mirror: moon_drag}

shuffle_lift: {pelvis: 8, upper_arm_l: 10, upper_arm_r: -10, lower_arm_l: 40, lower_arm_r: 40,
               thigh_l: 23, shin_l: 24, thigh_r: 23, shin_r: 24}
shuffle_drag: {mirror: shuffle_lift}

# --- slide (thesis A.5): support = right, the left leg rises behind ---
slide_prep: {pelvis: 22, upper_arm_l: 40, upper_arm_r: -30, lower_arm_l: 30, lower_arm_r: 30,
             thigh_r: 45, shin_r: 55, thigh_l: 10, shin_l: 40, heel_l: 25}
# the glide balances over its one foot: the CoM ends over the gliding foot (a trunk leaned
# 30 degrees put it 27 px past, and the recovery pulled it back: issue 16's second review)
slide_push: {pelvis: 10, head: -10, upper_arm_l: 95, upper_arm_r: -50, lower_arm_l: 15, lower_arm_r: 15,
             thigh_r: 45, shin_r: 70, thigh_l: -50, shin_l: 60, heel_l: 40}
slide_glide: {base: slide_push, upper_arm_l: 100, upper_arm_r: -55}
# sliding backwards: sitting back into the travel, the free leg raised in front, toes
# pointed, arms forward for balance (issue 16: it leaned away from the travel)
slide_back_prep: {pelvis: -4, upper_arm_l: 40, upper_arm_r: 30, lower_arm_l: 30, lower_arm_r: 30,
                  thigh_r: 50, shin_r: 60, thigh_l: 25, shin_l: 35, heel_l: 15}
# (its support leg more upright: the CoM 33 px past the foot came back as far after it)
slide_back_push: {pelvis: -10, head: 5, upper_arm_l: 80, upper_arm_r: 70, lower_arm_l: 15, lower_arm_r: 15,
                  thigh_r: 25, shin_r: 55, thigh_l: 60, shin_l: 15, heel_l: 35}
slide_back_glide: {base: slide_back_push, upper_arm_l: 85, upper_arm_r: 75}
