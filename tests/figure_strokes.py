"""Synthetic seven-stroke characters (thesis 3.2, "Character Sketching"), for tests and tools.

A Figure is where a drawn character's joints are (screen px, y down, facing right); its
strokes() are what a child would draw for it: an ellipse for the head, a long loop for
the body, loops or wobbly lines for the limbs and a flat loop for the foot, each starting
anywhere, in either direction, with pen noise, and returned in a shuffled order together
with which part each one is. The true joints are what recognition must find again.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

PARTS = ("head", "body", "upper_arm", "lower_arm", "thigh", "shin", "foot")


@dataclass(frozen=True)
class Figure:
    """A drawn pose by its proportions (px) and angles (degrees from straight down, + forward)."""

    hip: tuple[float, float] = (400.0, 300.0)
    body: float = 90.0
    body_width: float = 34.0
    head_rx: float = 24.0
    head_ry: float = 28.0
    neck_gap: float = 2.0
    shoulder_drop: float = 8.0       # the arm starts this far below the neck...
    shoulder_out: float = 12.0       # ...and this far out to its side
    upper_arm: float = 45.0
    lower_arm: float = 42.0
    thigh: float = 58.0
    shin: float = 56.0
    foot: float = 30.0
    foot_height: float = 12.0
    arm_deg: float = 100.0           # upper arm from hanging straight down (90 = out to the side)
    elbow_deg: float = 20.0          # lower arm turned further
    thigh_deg: float = 20.0          # + forward (the foot's side)
    knee_deg: float = -10.0
    arm_side: float = -1.0           # -1: the arm is drawn on the left of the body

    def joints(self) -> dict[str, np.ndarray]:
        hip = np.array(self.hip)
        neck = hip + (0.0, -self.body)

        def along(start: np.ndarray, deg: float, length: float, side: float = 1.0) -> np.ndarray:
            r = math.radians(deg)
            return start + length * np.array([side * math.sin(r), math.cos(r)])

        shoulder = neck + (self.arm_side * self.shoulder_out, self.shoulder_drop)
        elbow = along(shoulder, self.arm_deg, self.upper_arm, self.arm_side)
        hand = along(elbow, self.arm_deg + self.elbow_deg, self.lower_arm, self.arm_side)
        knee = along(hip, self.thigh_deg, self.thigh)
        ankle = along(knee, self.thigh_deg + self.knee_deg, self.shin)
        sole = ankle[1] + self.foot_height * 0.8
        back = ankle[0] - 0.2 * self.foot
        crown = neck + (0.0, -self.neck_gap - 2 * self.head_ry)
        return {"neck": neck, "pelvis": hip, "head": crown, "shoulder": shoulder,
                "elbow": elbow, "hand": hand, "knee": knee, "ankle": ankle,
                "toe": np.array([back + self.foot, sole]), "heel_back": np.array([back, sole])}


def _loop(centre: np.ndarray, axis: np.ndarray, half_long: float, half_wide: float,
          rng: np.random.Generator, count: int = 60) -> np.ndarray:
    """A closed ellipse drawn from a random start, either way round."""
    phase = rng.uniform(0, 2 * math.pi)
    turn = rng.choice([-1.0, 1.0])
    a = phase + turn * np.linspace(0, 2 * math.pi * 1.03, count)
    normal = np.array([-axis[1], axis[0]])
    return centre + np.outer(half_long * np.cos(a), axis) + np.outer(half_wide * np.sin(a), normal)


def _limb(a: np.ndarray, b: np.ndarray, width: float, rng: np.random.Generator) -> np.ndarray:
    """A limb between two joints: a thin loop, or a wobbly line drawn either way."""
    axis = (b - a) / np.linalg.norm(b - a)
    if rng.random() < 0.5:
        return _loop((a + b) / 2, axis, np.linalg.norm(b - a) / 2, width, rng)
    s = np.linspace(0, 1, 40)
    wobble = 1.5 * np.sin(s * math.pi * rng.uniform(1, 3) + rng.uniform(0, 6))
    pts = a + np.outer(s, b - a) + np.outer(wobble, [-axis[1], axis[0]])
    return pts[::-1] if rng.random() < 0.5 else pts


def _pen_noise(rng: np.random.Generator, count: int, noise_px: float) -> np.ndarray:
    """A hand's wobble: jitter of about noise_px, smooth over a few points, plus tremor."""
    raw = rng.normal(0.0, noise_px, (count + 4, 2))
    smooth = (raw[:-4] + raw[1:-3] + raw[2:-2] + raw[3:-1] + raw[4:]) / math.sqrt(5.0)
    return smooth + rng.normal(0.0, noise_px * 0.25, (count, 2))


def strokes(figure: Figure, seed: int = 0, noise_px: float = 1.2,
            shuffle: bool = True) -> tuple[list[list[tuple[float, float, float]]], list[str]]:
    """The seven strokes (x, y, t) of figure, shuffled, and the part each one is."""
    rng = np.random.default_rng(seed)
    j = figure.joints()
    head_centre = j["neck"] + (0.0, -figure.neck_gap - figure.head_ry)
    foot_mid = (j["toe"] + j["heel_back"]) / 2 + (0.0, -figure.foot_height / 2)
    shapes = {
        "head": _loop(head_centre, np.array([0.0, 1.0]), figure.head_ry, figure.head_rx, rng),
        "body": _loop((j["neck"] + j["pelvis"]) / 2, np.array([0.0, 1.0]), figure.body / 2,
                      figure.body_width / 2, rng),
        "upper_arm": _limb(j["shoulder"], j["elbow"], 6.0, rng),
        "lower_arm": _limb(j["elbow"], j["hand"], 5.0, rng),
        "thigh": _limb(j["pelvis"], j["knee"], 8.0, rng),
        "shin": _limb(j["knee"], j["ankle"], 6.0, rng),
        "foot": _loop(foot_mid, np.array([1.0, 0.0]), figure.foot / 2, figure.foot_height / 2, rng),
    }
    order = list(rng.permutation(len(PARTS))) if shuffle else list(range(len(PARTS)))
    out, names, t = [], [], 0.0
    for i in order:
        part = PARTS[i]
        pts = shapes[part] + _pen_noise(rng, len(shapes[part]), noise_px)
        stroke = []
        for x, y in pts:
            stroke.append((round(float(x), 2), round(float(y), 2), round(t, 4)))
            t += 0.012
        t += 0.4
        out.append(stroke)
        names.append(part)
    return out, names


def posed(**changes: float) -> Figure:
    return replace(Figure(), **changes)


POSES = {
    "arms-out": posed(arm_deg=95, elbow_deg=10),
    "arms-down-ish": posed(arm_deg=40, elbow_deg=15),
    "arm-down-right": posed(arm_deg=45, elbow_deg=-10, arm_side=1.0),
    "arm-up-angled": posed(arm_deg=130, elbow_deg=15),
    "legs-apart": posed(thigh_deg=-30, knee_deg=5, arm_deg=70),
    "legs-forward": posed(thigh_deg=35, knee_deg=-25, arm_deg=110),
    "long-thighs": posed(thigh=110, shin=22, thigh_deg=15, knee_deg=-10),
    "big-head": posed(head_rx=48, head_ry=52, body=60, thigh=34, shin=32, upper_arm=30,
                      lower_arm=28),
    "long-arms": posed(upper_arm=80, lower_arm=78, arm_deg=70, elbow_deg=10, thigh=44, shin=40),
}
# The poses the thesis warns about (3.2): arms too close to the head, arms hanging straight down.
WARNED = {
    "arms-against-head": posed(arm_deg=170, elbow_deg=0, shoulder_drop=2,
                               shoulder_out=14, upper_arm=40, lower_arm=38),
    "arms-straight-down": posed(arm_deg=2, elbow_deg=0, shoulder_out=21),
}
