# leap: as jump, but starting with the feet apart (after a step).
# States, keyframes and timing from thesis Table A.1. Each state ends on its keyframe;
# 'fraction' is its share of the gesture's drawing time; DESCENT ends on ground contact
# (its fraction is the time planned for it). Behaviours: doodles/motion/synth/behaviours.py.
motion: leap
priority: 50
trigger: {pattern: [arc], when: [jump-sized, feet-apart]}
tags: [airborne]
sound: spring
sample:                      # a step first, so the feet are apart
  parts:
    - {gesture: arc, from: 200, to: 280, height: 30}
    - {gesture: arc, from: 280, to: 480, height: 150}
  moves: [[walk, 1], [leap, 2]]
params:
  apex_margin_px: 8        # thesis A.1: a too-low apex is raised this far above take-off
  catch_lift_px: 10        # a foot still in the air comes down on a low arc this high
  catch_by: 1.0            # ... over the whole landing: the trailing foot swings through to
                           # the lead foot, which landed on the end
  end_still: 1             # the follow-through arrives at rest (its spline aimed at the next
                           # wind-up's arms swung a hand 66 px a frame in its last moments)
  catch_keeps_share: 1     # ... and the landing keeps its share of the move when the flight
                           # borrows time from the ground (planning.borrowed)
# LANDING has 0.18 of the move (FOLLOWTHROUGH 0.06): the trailing foot swings through to
# the lead foot in it (catch_by), and in 0.12 it crossed 45-117 px a frame (issue 16's
# speed review; see leap_descent, where it already comes forward under the hips); a quick
# leap's flight borrowing time from the ground leaves it that share (catch_keeps_share)
states:
  - {name: ANTICIPATE, keyframe: leap_anticipate, backward: leap_back_anticipate, fraction: 0.20, behaviours: [{plant_feet: {feet: both}}]}
  - {name: LAUNCH, keyframe: leap_launch, backward: leap_back_launch, fraction: 0.14, behaviours: [{plant_feet: {feet: both}}]}
  - {name: ASCENT, keyframe: leap_ascent, backward: leap_back_ascent, fraction: 0.21, behaviours: [flight]}
  - {name: DESCENT, keyframe: leap_descent, backward: leap_back_descent, fraction: 0.21, until: contact,
     behaviours: [{flight: {lands_on: lead}}]}   # the foot down first lands on the end
  - {name: LANDING, keyframe: leap_landing, backward: leap_back_landing, fraction: 0.18, behaviours: [{plant_feet: {feet: both}}]}
  - {name: FOLLOWTHROUGH, keyframe: jump_landing_rise, backward: jump_back_landing_rise, fraction: 0.06, behaviours: [plant_feet]}
