"""Scene thresholds that follow the character's legs (thesis 4.3.1, Figure 4.7)."""

from __future__ import annotations

import math
from collections.abc import Mapping


def leg_length(links: Mapping[str, float]) -> float:
    """Hip to ankle with the leg straight: thigh + shin."""
    return float(links["thigh"]) + float(links["shin"])


def max_step_length(links: Mapping[str, float], legs_angle_deg: float = 70.0) -> float:
    """Distance between the heels with the legs forming legs_angle_deg (thesis 4.3.1)."""
    return 2.0 * leg_length(links) * math.sin(math.radians(legs_angle_deg / 2.0))


def jump_threshold(links: Mapping[str, float], leg_ratio: float = 0.75) -> float:
    """Height above the ground at which an arc's apex makes a jump, not a step."""
    return leg_ratio * leg_length(links)
