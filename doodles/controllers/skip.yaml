# skip: a little hat, then a little spike: a hop on one foot and a step down onto the
# other, the knee driven high and the opposite arm swung forward, as a child skips. Made
# of data only (doodles/controllers/README.md, "Adding a motion"): the hop's behaviours,
# poses of its own. The flight lands the support foot where the hat ends (lands_at:
# first); the other foot then steps onto the spike's end (STEP, the swing arc), low, and
# the body goes on between the feet (issue 16: the hop landed on the spike's end and the
# other foot came down beside it, so the spike was no step).
motion: skip
priority: 140
trigger:                     # both small: a big hat stays a hop, a big spike a jump-stomp
  pattern: [hat, spike]
  when: [{step-sized: [1, 2]}]
tags: [airborne]
sound: spring
sample:
  parts:
    - {gesture: hat, corners: [[200, 620], [206, 570], [262, 570], [268, 620]]}
    - {gesture: spike, corners: [[268, 620], [306, 575], [344, 620]]}
  moves: [[skip, 1, 2]]
params:
  apex_margin_px: 8        # thesis A.1: a too-low apex is raised this far above take-off
  catch_lift_px: 10        # a foot still in the air comes down on a low arc this high
  catch_by: 0.6            # ... and is down by this share of the state (then it settles)
  lift_scale: 0.5          # the step onto the spike's end lifts the foot half as high as drawn
keyframes:
  skip_gather: {base: hop_anticipate, pelvis: 14, upper_arm_l: -35, upper_arm_r: 45,
                thigh_l: 30, shin_l: 70}
  skip_drive: {pelvis: 6, head: -4, upper_arm_l: -40, upper_arm_r: 80, lower_arm_l: 30,
               lower_arm_r: 70, thigh_r: -4, shin_r: 4, heel_r: 45, thigh_l: 95, shin_l: 95,
               heel_l: 20}
  skip_float: {base: skip_drive, thigh_r: 10, shin_r: 25, heel_r: 20}
  # landing on the hat's end, the free knee stays up and its foot tucked (thigh 50, shin 75):
  # it swings on through to step onto the spike's end (STEP) clear of the ground (at 40
  # and 60 it swung through 3-5 px up, skating)
  skip_land: {pelvis: 16, upper_arm_l: 10, upper_arm_r: 30, lower_arm_l: 40, lower_arm_r: 50,
              thigh_r: 35, shin_r: 50, thigh_l: 50, shin_l: 75, heel_l: 10}
  # skipping backwards (leftwards, facing right; issue 16: the forward skip reversed threw
  # the knee forward while the body went back): the weight back (the trunk upright, a
  # little into the travel), the free knee lifted only a little, its foot tucked up behind
  # under the seat, toes pointed; the support foot reaches back and lands toe first, the
  # hips over the heel
  skip_back_gather: {base: skip_gather, pelvis: -2, head: -4, thigh_r: 38, shin_r: 75, thigh_l: 0,
                     shin_l: 80, heel_l: 30, upper_arm_l: -25, upper_arm_r: 35}
  skip_back_drive: {base: skip_drive, pelvis: -5, head: -6, upper_arm_l: -20, upper_arm_r: 55,
                    lower_arm_r: 60, thigh_r: -2, shin_r: 4, heel_r: 45, thigh_l: 25, shin_l: 110,
                    heel_l: 30}
  skip_back_float: {base: skip_back_drive, thigh_r: 12, shin_r: 25, heel_r: 25}
  skip_back_descent: {base: hop_descent, pelvis: -4, head: -4, upper_arm_l: 10, upper_arm_r: 45,
                      thigh_r: -10, shin_r: 12, heel_r: 25, thigh_l: 15, shin_l: 100, heel_l: 25}
  skip_back_land: {base: skip_land, pelvis: -4, upper_arm_l: 20, upper_arm_r: 10, thigh_r: 25, shin_r: 50,
                   thigh_l: 40, shin_l: 60}
states:
  - {name: GATHER, keyframe: skip_gather, backward: skip_back_gather, fraction: 0.12, behaviours: [{plant_feet: {feet: support}}]}
  - {name: DRIVE, keyframe: skip_drive, backward: skip_back_drive, fraction: 0.10, behaviours: [{plant_feet: {feet: support}}, tuck]}
  - {name: FLOAT, keyframe: skip_float, backward: skip_back_float, fraction: 0.20, behaviours: [flight, tuck]}
  - {name: DESCENT, keyframe: hop_descent, backward: skip_back_descent, fraction: 0.20, until: contact,
     behaviours: [{flight: {lands_on: support, lands_at: first}}, tuck]}
  - {name: LAND, keyframe: skip_land, backward: skip_back_land, fraction: 0.10, behaviours: [{plant_feet: {feet: support}}]}
  - {name: STEP, keyframe: stand, fraction: 0.28, behaviours: [support_leg, swing_arc, hips_over_feet]}
