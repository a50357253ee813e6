name: Bad
width: 1280
height: 720
sky: [236, 244, 252]
ground_colour: [120, 170, 90]
ground:
- [0, 620]
- [1280, 620]
start_x: 200
props:
- {kind: box, x: 640, width: 1000000000.0, height: 1000000000.0}
goal: {kind: reach, x: 1100}
