format: motion-doodles-session
version: 1
level: default
character: default
mode: 2d
strokes:
- - [2.0e+307, 620, 0.0]
  - [2.3e+307, 590, 0.1]
  - [2.6e+307, 580, 0.2]
  - [2.9e+307, 590, 0.3]
  - [3.1999999999999996e+307, 620, 0.4]
