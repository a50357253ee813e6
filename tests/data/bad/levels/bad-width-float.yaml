name: Bad
width: 1.0e+308
height: 720
sky: [236, 244, 252]
ground_colour: [120, 170, 90]
ground:
- [0, 620]
- [1280, 620]
start_x: 200
props:
- {kind: tree, x: 60}
goal: {kind: reach, x: 1100}
