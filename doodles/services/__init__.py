"""Services (tests/test_layers.py): whole jobs on a session, above io and 3D, below render.

doodles/services/simulate.py performs a session (one character or several) and gives its
frames; doodles/services/scene.py builds the Scene of a level and a character file; the
analysis of strokes is doodles/pipeline.py (the same layer).
"""
