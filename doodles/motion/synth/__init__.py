"""Motion synthesis (thesis 4.3.2, Appendix A): keyframes, interpolation, IK, flight, FSM.

Everything here is in world coordinates (x right, y UP, px); see doodles.character.skeleton.
"""
