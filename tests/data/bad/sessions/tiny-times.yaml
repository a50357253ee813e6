format: motion-doodles-session
version: 1
level: default
character: default
mode: 2d
strokes:
- - [200, 620, 0.0]
  - [230, 590, 5.0e-324]
  - [260, 580, 1.0e-323]
  - [290, 590, 1.5e-323]
  - [320, 620, 2.0e-323]
