format: motion-doodles-session
version: 1
level: default
character: default
mode: 2d
strokes:
- - [200, 620, 0]
  - [1000000000000.0, 620, 0.1]
  - [330, 620, 0.2]
