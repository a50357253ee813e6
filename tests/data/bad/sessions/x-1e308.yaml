format: motion-doodles-session
version: 1
level: default
character: default
mode: 2d
strokes:
- - [1.0e+308, 620, 0]
  - [-1.0e+308, 580, 0.2]
  - [1.0e+308, 620, 0.4]
