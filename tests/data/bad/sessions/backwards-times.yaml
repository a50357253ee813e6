format: motion-doodles-session
version: 1
level: default
character: default
mode: 2d
strokes:
- - [200, 620, 1.0]
  - [230, 590, 0.9]
  - [260, 580, 0.8]
  - [290, 590, 0.7]
  - [320, 620, 0.6]
