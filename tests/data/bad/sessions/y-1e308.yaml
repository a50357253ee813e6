format: motion-doodles-session
version: 1
level: default
character: default
mode: 2d
strokes:
- - [200, 620, 0]
  - [260, -1.0e+308, 0.2]
  - [320, 1.0e+308, 0.4]
