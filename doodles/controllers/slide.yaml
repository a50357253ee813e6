# slide: a long line; skating on one foot, the other raised behind (thesis A.5, Table A.5).
# PREP shifts the weight onto the support foot, PUSH starts the glide as the other leg
# rises, GLIDE keeps the pose for the rest of the line. The support foot glides to the line's end.
motion: slide
priority: 90
trigger: {pattern: [line], when: [long]}
tags: [ground]
sound: swish
sample:
  parts:
    - {gesture: line, from: 200, to: 460, points: 40}
states:
  - {name: PREP, side: support, keyframe: slide_prep, backward: slide_back_prep, fraction: 0.2, behaviours: [plant_feet]}
  - {name: PUSH, side: support, keyframe: slide_push, backward: slide_back_push, fraction: 0.25,
     behaviours: [{slide_foot: {foot: support, share: 0.3, ease: in, to_end: true}}, {plant_feet: {feet: support}}]}
  - {name: GLIDE, side: support, keyframe: slide_glide, backward: slide_back_glide, fraction: 0.55,
     behaviours: [{slide_foot: {foot: support, share: 0.7, ease: out, to_end: true}}, {plant_feet: {feet: support}}]}
