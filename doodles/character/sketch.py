"""Draw your own character: seven strokes become a 16-link character (thesis 3.2).

"The user sketches a character by sketching seven links, one for the head, body, upper
and lower arm, upper and lower leg and foot ... The links can be drawn in any order and in
any of a wide range of initial poses" (thesis 3.2, "Character Sketching"). This module is
the front end's analysis, without pygame:

    result = recognise_parts(strokes)     # which stroke is which part, what is missing,
    result.ok, result.problems            # and friendly problems (the app shows them)
    mapping = build_character(strokes, "Zed")   # the validated character file's mapping
    doodles.io.character.save_character(mapping, path)   # atomic

Strokes are sequences of (x, y[, t]) points in screen pixels, y down (Session.strokes).
Joints come from the major axes of the strokes' oriented bounding boxes (strokebox.py);
the parts from the humanoid topology (sketch_parts.py); the links and the child's strokes
in each link's frame from sketch_links.py.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from doodles.character.sketch_parts import PARENT_ROLE, ROLES, Fit, search
from doodles.character.strokebox import StrokeBox, oriented_box

PART_LABELS = {"head": "head", "body": "body", "upper_arm": "upper arm",
               "lower_arm": "lower arm", "thigh": "upper leg", "shin": "lower leg",
               "foot": "foot"}
PARTS_TEXT = "a head, a body, an upper arm, a lower arm, an upper leg, a lower leg and a foot"
MIN_PART_RATIO = 0.03      # a stroke shorter than this share of the drawing's height is a dot
MAX_GAP_RATIO = 0.10       # parts further apart than this share of the height do not join
SCRIBBLE_GAPS = 3          # this many parts not joining: it is not a body at all
HEAD_CLEARANCE_RATIO = 0.04  # thesis 3.2: arms "too close to the head" cause problems
ARM_DOWN_DEG = 20.0        # thesis 3.2: arms "hanging straight down at the sides" do too
DRAWN_JOINTS = ("neck", "pelvis", "shoulder", "elbow", "hand", "knee", "ankle")

Strokes = Sequence[Sequence[Sequence[float]]]


class SketchProblem(ValueError):
    """A drawing that cannot become a character; str() is one friendly sentence."""


@dataclass(frozen=True)
class PartsResult:
    """What recognise_parts found in a drawing.

    parts maps each recognised part ("head", "body", "upper_arm", "lower_arm", "thigh",
    "shin", "foot") to the index of its stroke; missing lists the parts not drawn yet;
    problems are friendly sentences (empty when the drawing can become a character);
    joints are the drawn joints (screen px), e.g. "neck", "pelvis", "elbow", "ankle".
    """

    parts: dict[str, int] = field(default_factory=dict)
    missing: tuple[str, ...] = ROLES
    problems: tuple[str, ...] = ()
    joints: dict[str, tuple[float, float]] = field(default_factory=dict)
    boxes: tuple[StrokeBox, ...] = ()

    @property
    def ok(self) -> bool:
        return not self.missing and not self.problems

    def part_of(self, stroke_index: int) -> str | None:
        """The part a stroke was recognised as, or None."""
        return next((p for p, i in self.parts.items() if i == stroke_index), None)

    def describe(self) -> str:
        """'stroke 1 head, stroke 2 foot, ...' in stroke order."""
        found = sorted((i, p) for p, i in self.parts.items())
        return ", ".join(f"stroke {i + 1} {PART_LABELS[p]}" for i, p in found) or "no parts"


def drawing_height(boxes: Sequence[StrokeBox]) -> float:
    """The height of the whole drawing (px, at least 1): the unit of every tolerance."""
    ys = np.concatenate([b.points[:, 1] for b in boxes])
    return max(float(np.ptp(ys)), 1.0)


def recognise_parts(strokes: Strokes) -> PartsResult:
    """Which stroke is which part (thesis 3.2), what is still missing, what is wrong.

    Never raises for any list of strokes; with more than seven there are no parts.
    """
    strokes = [s for s in strokes if len(s) > 0]
    if len(strokes) > len(ROLES):
        return PartsResult(problems=(f"There are {len(strokes)} strokes, but a character has "
                                     f"seven parts ({PARTS_TEXT}): take one away.",))
    if not strokes:
        return PartsResult(problems=(f"Draw your character in seven strokes: {PARTS_TEXT}.",))
    boxes = tuple(oriented_box(s) for s in strokes)
    scale = drawing_height(boxes)
    dots = [i for i, b in enumerate(boxes) if b.length < MIN_PART_RATIO * scale]
    if dots:
        return PartsResult(boxes=boxes, missing=ROLES, problems=(
            f"Stroke {dots[0] + 1} is only a dot: draw each part as a line or a shape.",))
    fits = search(boxes, scale)
    best = fits[0]
    missing = tuple(r for r in ROLES if r not in best.roles)
    problems = _problems(best, fits, boxes, scale) if not missing else (
        f"Still to draw: {', '.join(PART_LABELS[r] for r in missing)}.",)
    joints = {k: (float(v[0]), float(v[1])) for k, v in best.joints.items() if k in DRAWN_JOINTS}
    return PartsResult(dict(best.roles), missing, problems, joints, boxes)


def _problems(best: Fit, fits: Sequence[Fit], boxes: Sequence[StrokeBox],
              scale: float) -> tuple[str, ...]:
    """Friendly sentences for a complete drawing that cannot be trusted, worst first."""
    apart = [r for r, gap in best.gaps.items() if gap > MAX_GAP_RATIO]
    if len(apart) >= SCRIBBLE_GAPS:
        return ("That doesn't look like a body yet: draw " + PARTS_TEXT +
                ", each part touching the one it hangs from.",)
    if apart:
        return tuple(f"The {PART_LABELS[r]} doesn't touch the {PART_LABELS[PARENT_ROLE[r]]}: "
                     "draw it so they join." for r in apart)
    pose = _pose_problems(best, boxes, scale)
    if pose:
        return pose
    if len(fits) > 1:
        rival = fits[1].roles
        unsure = [PART_LABELS[r] for r in ROLES if rival.get(r) != best.roles.get(r)]
        return (f"I can't tell the {' from the '.join(unsure[:2])}: draw the parts a bit "
                "further apart, each one touching the part it hangs from.",)
    return ()


def _pose_problems(best: Fit, boxes: Sequence[StrokeBox], scale: float) -> tuple[str, ...]:
    """The poses thesis 3.2 warns about: arms close to the head or straight down the sides."""
    roles, joints = best.roles, best.joints
    head = boxes[roles["head"]]
    lower = boxes[roles["lower_arm"]]     # the upper arm starts under the head: not counted
    near = min(head.distance_to(p) for p in lower.points) / scale
    if near < HEAD_CLEARANCE_RATIO:
        return ("The arm is too close to the head: draw it further away, "
                "for example stretched out to the side.",)
    arm = np.subtract(joints["hand"], joints["shoulder"])
    down = np.subtract(joints["pelvis"], joints["neck"])
    cos = float(arm @ down) / max(float(np.linalg.norm(arm) * np.linalg.norm(down)), 1e-9)
    if math.degrees(math.acos(max(-1.0, min(1.0, cos)))) < ARM_DOWN_DEG:
        return ("The arm hangs straight down along the body, where it is hard to see: "
                "draw it a little out to the side.",)
    return ()


def build_character(strokes: Strokes, name: str) -> dict:
    """The character file's mapping (validated) for a drawing; SketchProblem if it can't be.

    thesis 3.2: the body is split into three links, the foot into heel and toes, and the
    arm and leg are mirrored; each link carries the child's own stroke.
    """
    from doodles.character.sketch_links import character_mapping
    result = recognise_parts(strokes)
    if not result.ok:
        raise SketchProblem(result.problems[0] if result.problems else "the drawing is incomplete")
    return character_mapping(strokes, result, name)

