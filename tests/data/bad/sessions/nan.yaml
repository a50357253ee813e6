format: motion-doodles-session
version: 1
level: default
character: default
mode: 2d
strokes: [[[200, .nan, 0], [260, 580, 0.2]]]
