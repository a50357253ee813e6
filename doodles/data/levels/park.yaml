# A park with a puddle and a big box to flip onto. Keys: levels/README.md.
name: Park
width: 1280
height: 720
sky: [232, 246, 240]
ground_colour: [126, 178, 96]
ground: [[0, 620], [1280, 620]]
start_x: 150
props:
  - {kind: cloud, x: 420, y: 240}
  - {kind: tree, x: 1200, size: 1.2}
  - {kind: puddle, x: 420, width: 140}                # x is the middle of every prop
  - {kind: box, x: 850, width: 180, height: 50}     # solid: the ground goes over it
  - {kind: flag, x: 1080}
goal: {kind: flip_onto, from_x: 760, to_x: 940, loops: 2}   # a double flip onto the box
