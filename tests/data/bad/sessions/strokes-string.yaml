{format: motion-doodles-session, version: 1, level: default, character: default, mode: 2d, strokes: lots}
