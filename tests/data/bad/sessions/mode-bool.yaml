format: motion-doodles-session
version: 1
level: default
character: default
mode: true
strokes:
- - [200, 620, 0.0]
  - [230, 590, 0.1]
  - [260, 580, 0.2]
  - [290, 590, 0.3]
  - [320, 620, 0.4]
