"""Drawing the scene, the doodle and the character onto a pygame Surface (no window).

Everything is given in scene pixels (screen, y down) and scaled by `scale` onto the
surface. The 2D character faces right: its right limbs are the far ones, drawn first and
paler (thesis 3.2, Figure 3.2).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import pygame

from doodles.character.model import Character
from doodles.render.props import draw_props
from doodles.world.scene import Scene

SKY = (236, 244, 252)            # the defaults; a level gives its own sky and ground
GROUND = (120, 170, 90)
GROUND_EDGE = (70, 120, 50)
INK = (230, 90, 60)
BONES_FAR = (("neck", "elbow_r"), ("elbow_r", "hand_r"), ("pelvis", "knee_r"),
             ("knee_r", "ankle_r"), ("ankle_r", "heel_r"), ("heel_r", "toe_r"))
BONES_NEAR = (("pelvis", "belly"), ("belly", "chest"), ("chest", "neck"),
              ("pelvis", "knee_l"), ("knee_l", "ankle_l"), ("ankle_l", "heel_l"),
              ("heel_l", "toe_l"), ("neck", "elbow_l"), ("elbow_l", "hand_l"))


def _pt(p: Sequence[float], scale: float) -> tuple[int, int]:
    return int(round(p[0] * scale)), int(round(p[1] * scale))


def edge_colour(ground: tuple[int, int, int]) -> tuple[int, int, int]:
    """The ground's edge line: its fill colour, darker."""
    if tuple(ground) == GROUND:
        return GROUND_EDGE
    return int(ground[0] * 0.6), int(ground[1] * 0.7), int(ground[2] * 0.6)


def draw_scene(surface: pygame.Surface, scene: Scene, scale: float = 1.0) -> None:
    """Sky, props behind, the ground polygon under the level's profile, props on it."""
    surface.fill(scene.sky)
    draw_props(surface, scene, scale, front=False)
    top = [_pt(p, scale) for p in scene.ground]
    h = surface.get_height()
    poly = [(0, top[0][1]), *top, (surface.get_width(), top[-1][1])]
    poly = [(0, h), *poly, (surface.get_width(), h)]
    pygame.draw.polygon(surface, scene.ground_colour, poly)
    draw_props(surface, scene, scale, front=True)
    pygame.draw.lines(surface, edge_colour(scene.ground_colour), False, top,
                      max(1, int(3 * scale)))


def draw_stroke(surface: pygame.Surface, points: Sequence[Sequence[float]], scale: float = 1.0,
                colour: tuple[int, int, int] = INK, width: int = 3) -> None:
    """The doodle as drawn (x, y[, t] points)."""
    if len(points) >= 2:
        pygame.draw.lines(surface, colour, False, [_pt(p, scale) for p in points],
                          max(1, int(width * scale)))


def draw_character(surface: pygame.Surface, joints: Mapping[str, Sequence[float]],
                   character: Character, scale: float = 1.0) -> None:
    """The stick figure of one frame: far limbs, near limbs, then the head."""
    style = character.drawing
    width = max(1, int(round(float(style["width_px"]) * scale)))
    if style.get("strokes"):
        draw_drawn_character(surface, joints, character, scale)
        return
    layers = ((BONES_FAR, tuple(style["far_colour"])), (BONES_NEAR, tuple(style["colour"])))
    for bones, colour in layers:
        for a, b in bones:
            pygame.draw.line(surface, colour, _pt(joints[a], scale), _pt(joints[b], scale), width)
            pygame.draw.circle(surface, colour, _pt(joints[b], scale), max(1, width // 2))
    neck, crown = joints["neck"], joints["head"]
    centre = ((neck[0] + crown[0]) / 2, (neck[1] + crown[1]) / 2)
    radius = character.skeleton.length("head") * float(style["head_radius_ratio"]) * scale
    pygame.draw.circle(surface, tuple(style["colour"]), _pt(centre, scale), max(2, int(radius)))
    # a nose on the facing side shows which way the face points (always right in 2D)
    nose = (centre[0] + (crown[1] - neck[1]) * -0.35, centre[1] + (crown[0] - neck[0]) * 0.35)
    pygame.draw.circle(surface, tuple(style["colour"]), _pt(nose, scale), max(1, width // 2 + 1))


# A drawn character (issue 5, thesis 3.2): each link is drawn with the child's own stroke,
# stored in the link's frame (doodles/character/sketch_links.py): far limbs, the body and
# head, then the near leg and arm in front.
DRAWN_ORDER = (
    ("far", (("upper_arm", "neck", "elbow_r"), ("lower_arm", "elbow_r", "hand_r"),
             ("thigh", "pelvis", "knee_r"), ("shin", "knee_r", "ankle_r"),
             ("heel", "ankle_r", "heel_r"), ("toe", "heel_r", "toe_r"))),
    ("near", (("pelvis", "pelvis", "belly"), ("belly", "belly", "chest"),
              ("chest", "chest", "neck"), ("head", "neck", "head"),
              ("thigh", "pelvis", "knee_l"), ("shin", "knee_l", "ankle_l"),
              ("heel", "ankle_l", "heel_l"), ("toe", "heel_l", "toe_l"),
              ("upper_arm", "neck", "elbow_l"), ("lower_arm", "elbow_l", "hand_l"))),
)


def drawn_link_points(line: Sequence[Sequence[float]], start: Sequence[float],
                      end: Sequence[float]) -> list[tuple[float, float]]:
    """A stored line (along, across in link lengths) placed on the bone start -> end."""
    ux, uy = end[0] - start[0], end[1] - start[1]        # u * length; v * length = (-uy, ux)
    return [(start[0] + a * ux - c * uy, start[1] + a * uy + c * ux) for a, c in line]


def draw_drawn_character(surface: pygame.Surface, joints: Mapping[str, Sequence[float]],
                         character: Character, scale: float = 1.0) -> None:
    """The child's strokes, each carried and turned by its bone; a plain line for a link
    that has no stroke."""
    style, strokes = character.drawing, character.drawing["strokes"]
    width = max(1, int(round(float(style["width_px"]) * scale)))
    for layer, links in DRAWN_ORDER:
        colour = tuple(style["far_colour"] if layer == "far" else style["colour"])
        for kind, a, b in links:
            lines = strokes.get(kind)
            if not lines:
                pygame.draw.line(surface, colour, _pt(joints[a], scale), _pt(joints[b], scale),
                                 width)
                continue
            for line in lines:
                pts = [_pt(p, scale) for p in drawn_link_points(line, joints[a], joints[b])]
                pygame.draw.lines(surface, colour, False, pts, width)
