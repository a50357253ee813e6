# jump-stomp: a high or long spike: a jump that lands with a stamp.
# States, keyframes and timing from thesis Table A.1. Each state ends on its keyframe;
# 'fraction' is its share of the gesture's drawing time; DESCENT ends on ground contact
# (its fraction is the time planned for it). Behaviours: doodles/motion/synth/behaviours.py.
# The flight has 0.48 of the move (ANTICIPATE 0.16, LANDING's stamp 0.16; issue 16's speed
# review: with 0.42 the hips and hands rose and fell 41-57 px a frame).
motion: jump-stomp
priority: 120
trigger: {pattern: [spike], when: [jump-sized]}
tags: [airborne]
sound: spring
sample:
  parts:
    - {gesture: spike, corners: [[200, 620], [280, 450], [360, 620]]}
params:
  apex_margin_px: 8        # thesis A.1: a too-low apex is raised this far above take-off
  landing_hold: 1          # FOLLOWTHROUGH holds the landing crouch a beat (its keyframe only
                           # moves the head and arms); the next move or the recovery rises out
  catch_lift_px: 10        # a foot still in the air comes down on a low arc this high
  catch_by: 0.6            # ... and is down by this share of the state (then it settles)
states:
  - {name: ANTICIPATE, keyframe: jumpstomp_anticipate, backward: jumpstomp_back_anticipate, fraction: 0.16, behaviours: [{plant_feet: {feet: both}}]}
  - {name: LAUNCH, keyframe: jumpstomp_launch, backward: jumpstomp_back_launch, fraction: 0.14, behaviours: [{plant_feet: {feet: both}}]}
  - {name: ASCENT, keyframe: jumpstomp_ascent, backward: jumpstomp_back_ascent, fraction: 0.24, behaviours: [flight]}
  - {name: DESCENT, keyframe: jumpstomp_descent, backward: jumpstomp_back_descent, fraction: 0.24, until: contact,
     behaviours: [{flight: {lands_on: both}}]}
  - {name: LANDING, keyframe: jumpstomp_landing, backward: jumpstomp_back_landing, fraction: 0.16, behaviours: [{plant_feet: {feet: both}}]}
  - {name: FOLLOWTHROUGH, keyframe: jumpstomp_landing_hold, backward: jumpstomp_back_landing_hold, fraction: 0.06, behaviours: [plant_feet]}
