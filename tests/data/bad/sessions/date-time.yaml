format: motion-doodles-session
version: 1
level: default
character: default
mode: 2d
strokes: [[[200, 620, 2024-01-01], [260, 580, 2024-01-02]]]
