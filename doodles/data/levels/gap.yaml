# A gap to jump over: a pit between two cliffs. Keys: levels/README.md.
name: Gap
width: 1280
height: 720
sky: [226, 232, 250]
ground_colour: [150, 130, 110]
ground: [[0, 600], [560, 600], [560, 690], [740, 690], [740, 600], [1280, 600]]
start_x: 300
props:
  - {kind: cloud, x: 640, y: 250, size: 1.4}
  - {kind: tree, x: 90, size: 1.0}
  - {kind: flag, x: 1050}
goal: {kind: jump_over, from_x: 560, to_x: 740}   # one jump from one cliff to the other
