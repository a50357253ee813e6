"""The cheerful effect when a level's goal is reached: a burst of stars and confetti.

Pure pygame primitives, deterministic (a fixed seed per burst), stepped by the screen's
fixed-timestep update and only read by draw. Where it bursts is in window pixels.
"""

from __future__ import annotations

import math
import random

import pygame

from doodles.world.parts import Goal
from doodles.world.scene import Scene

COLOURS = ((255, 200, 40), (240, 80, 110), (80, 170, 250), (120, 210, 90), (190, 110, 230))
PIECES = 70               # stars and confetti in one burst
LIFE_S = 2.4              # how long a burst lasts
GRAVITY_PX_S2 = 500.0     # pieces fall back down, a bit slower than things really do


def goal_point(goal: Goal, scene: Scene) -> tuple[float, float]:
    """Scene point the burst comes from: above the flag or the middle of the target."""
    x = goal.x if goal.kind == "reach" else (goal.from_x + goal.to_x) / 2
    return x, scene.ground_at(x) - 140.0


class Cheer:
    """Bursts waiting (delay_s) or flying; nothing happens until burst() is called."""

    def __init__(self) -> None:
        self.wait_s: float | None = None
        self.at = (0.0, 0.0)
        self.pieces: list[list[float]] = []     # x, y, vx, vy, age, spin, colour, star
        self.count = 0

    @property
    def active(self) -> bool:
        return self.wait_s is not None or bool(self.pieces)

    def burst(self, at: tuple[float, float], delay_s: float = 0.0) -> None:
        self.at, self.wait_s = at, max(0.0, delay_s)

    def update(self, dt: float) -> bool:
        """Step the pieces; True on the step the burst starts (time for a sound)."""
        started = False
        if self.wait_s is not None:
            self.wait_s -= dt
            if self.wait_s <= 0:
                self.wait_s, started = None, True
                self._spawn()
        for p in self.pieces:
            p[0] += p[2] * dt
            p[1] += p[3] * dt
            p[3] += GRAVITY_PX_S2 * dt
            p[4] += dt
        self.pieces = [p for p in self.pieces if p[4] < LIFE_S]
        return started

    def _spawn(self) -> None:
        rng = random.Random(8 + self.count)
        self.count += 1
        for k in range(PIECES):
            angle = rng.uniform(-math.pi, 0.0)            # upwards, all round
            speed = rng.uniform(180.0, 520.0)
            self.pieces.append([self.at[0], self.at[1], speed * math.cos(angle),
                                speed * math.sin(angle), 0.0, rng.uniform(0, 6.28),
                                k % len(COLOURS), float(k % 3 == 0)])

    def draw(self, surface: pygame.Surface, scale: float) -> None:
        for x, y, _, _, age, spin, colour, star in self.pieces:
            size = max(2.0, 9.0 * scale * (1.0 - 0.4 * age / LIFE_S))
            rgb = COLOURS[int(colour)]
            if star:
                _star(surface, rgb, (x, y), size * 1.6, spin + age * 4)
            else:
                w = abs(math.cos(spin + age * 9)) * size + 1
                pygame.draw.rect(surface, rgb, (int(x - w / 2), int(y - size / 2),
                                                int(w), int(size)))


def _star(surface: pygame.Surface, rgb, centre, radius: float, turn: float) -> None:
    points = []
    for i in range(10):
        r = radius if i % 2 == 0 else radius * 0.45
        a = turn + i * math.pi / 5
        points.append((centre[0] + r * math.sin(a), centre[1] - r * math.cos(a)))
    pygame.draw.polygon(surface, rgb, points)
