# shuffle: a short line (pen pauses separate the steps), forwards or backwards (thesis A.4).
# As the moonwalk but no heel leaves the ground and a foot slides in both states.
motion: shuffle
states:
  - {name: LIFT, side: swing, keyframe: shuffle_lift, fraction: 0.5,
     behaviours: [{slide_foot: {foot: swing}}, plant_feet]}
  - {name: DRAG, side: support, keyframe: shuffle_drag, fraction: 0.5,
     behaviours: [{slide_foot: {foot: support}}, plant_feet]}
