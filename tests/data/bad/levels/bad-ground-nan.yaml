name: Bad
width: 1280
height: 720
sky: [236, 244, 252]
ground_colour: [120, 170, 90]
ground:
- [0, .nan]
- [1280, 620]
start_x: 200
props:
- {kind: tree, x: 60}
goal: {kind: reach, x: 1100}
