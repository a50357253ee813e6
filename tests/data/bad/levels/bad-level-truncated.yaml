name: Bad
width: 1280
height: 720
sky: [236, 244, 252]
ground_colour: [120, 170, 90]
ground:
- [0, 