# settle: after the last move of a stroke, with the feet together (a jump's follow-through,
# a moonwalk's raised heel), the body eases into its standing pose: heels down, knees and
# arms as `stand` (thesis Figure A.6: it ends at rest). No doodle makes it (no trigger).
motion: settle
params:
  end_still: 1             # the body comes to rest, not to its pose at speed
  settle_weight: 1         # its CoM goes straight to over the feet, never back and forth
states:
  - {name: SETTLE, keyframe: stand, fraction: 1.0, behaviours: [plant_feet]}
