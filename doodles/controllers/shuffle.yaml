# shuffle: a short line (pen pauses separate the steps), forwards or backwards (thesis A.4).
# As the moonwalk but no heel leaves the ground and a foot slides in both states.
motion: shuffle
priority: 80
trigger: {pattern: [line], when: [short]}
tags: [ground]
sound: swish
sample:                      # pen pauses separate the shuffle steps
  parts:
    - {gesture: line, from: 200, to: 260}
    - {gesture: line, from: 260, to: 320, pause: 0.25}
states:
  - {name: LIFT, side: swing, keyframe: shuffle_lift, fraction: 0.5,
     behaviours: [{slide_foot: {foot: swing}}, plant_feet]}
  - {name: DRAG, side: support, keyframe: shuffle_drag, fraction: 0.5,
     behaviours: [{slide_foot: {foot: support}}, plant_feet]}
