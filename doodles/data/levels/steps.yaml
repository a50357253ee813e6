# Steps up to a platform, then a ledge down. Keys: levels/README.md.
name: Steps
width: 1280
height: 720
sky: [244, 236, 220]
ground_colour: [170, 140, 100]
ground: [[0, 630], [380, 630], [380, 605], [460, 605], [460, 580], [540, 580], [540, 555],
         [640, 555], [640, 500], [880, 500], [880, 630], [1280, 630]]
start_x: 150
props:
  - {kind: cloud, x: 200, y: 250}
  - {kind: cloud, x: 1050, y: 240, size: 1.3}
  - {kind: tree, x: 1180, size: 1.0}
  - {kind: flag, x: 820}
goal: {kind: reach, x: 820}       # climb the steps and jump up onto the platform
