# moonwalk: arc-line-arc, travelling backwards (thesis A.4, Table A.4). Steps 1-4 of A.4:
# LIFT: support heel up on its toe, legs by IK, no foot moves; DRAG: the flat foot is
# dragged backwards (kept straight), the other foot fixed; then the same, mirrored.
# The drag lines are the travel (A.4: a moonwalk only moves backwards): each arc is a heel
# lift in place, and each foot is dragged back by the line's length, whatever the arcs.
motion: moonwalk
priority: 60
trigger:                     # both arcs step-sized, the line drawn the other way
  pattern: [arc, line, arc]
  when: [{step-sized: [1, 3]}, {same-direction: [1, 3]}, {opposite-direction: [1, 2]}]
tags: [ground]
sound: tap
sample:
  parts:
    - {gesture: arc, from: 420, to: 360, height: 22}
    - {gesture: line, from: 360, to: 390, points: 8}
    - {gesture: arc, from: 390, to: 330, height: 22}
  moves: [[moonwalk, 1, 3]]
states:
  - {name: LIFT, side: support, keyframe: moon_lift, fraction: 0.2, behaviours: [plant_feet]}
  - {name: DRAG, side: swing, keyframe: moon_drag, fraction: 0.3,
     behaviours: [{slide_foot: {foot: swing, by: lines}}, plant_feet]}
  - {name: LIFT, side: swing, keyframe: moon_lift_b, fraction: 0.2, behaviours: [plant_feet]}
  - {name: DRAG, side: support, keyframe: moon_drag_b, fraction: 0.3,
     behaviours: [{slide_foot: {foot: support, by: lines}}, plant_feet]}
