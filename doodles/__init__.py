"""Motion Doodles: one stroke in; the doodles it is made of, and the moves they mean, out.

Thorne, van de Panne and Burke, "Motion Doodles" (UBC 2003). The packages below `app/` and
`render/` never import pygame, so analysis and synthesis run (and are tested) headless.
"""
