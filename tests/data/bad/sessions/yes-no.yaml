format: motion-doodles-session
version: 1
level: default
character: default
mode: 2d
strokes: [[[yes, no, 0], [260, 580, 0.2]]]
