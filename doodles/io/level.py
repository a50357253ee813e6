"""Levels: levels/NAME.yaml read into a Level (keys documented in levels/README.md).

Screen pixels, y down. Colours, props and the goal are read by doodles/io/level_parts.py.
Every number is checked for its kind and a sane range (LEVEL_LIMITS here, PROP_LIMITS and
GOAL_LIMITS there; doodles.config.Limits): a level 1e9 px wide or a box 1e9 px tall would
freeze the app. Keys this reader does not know are kept in Level.extra, so a level
written for a later version still loads.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from doodles.config import Limits, check_colour, check_number, check_text, read_yaml
from doodles.errors import DataError
from doodles.io import level_parts
from doodles.io.checks import mapping, require_keys, type_name
from doodles.io.names import Folders, level_file
from doodles.world.ground import Profile, with_box
from doodles.world.parts import GROUND_COLOUR, SKY, Colour, Goal, Prop

REQUIRED_KEYS = ("width", "height", "ground", "start_x")
KNOWN_KEYS = ("name", *REQUIRED_KEYS, "starts", "sky", "ground_colour", "props", "goal")
MAX_STARTS = 4           # a scene's characters (doodles.io.session.MAX_CHARACTERS)
START_GAP_RATIO = 0.2    # characters a level gives no start of their own: this much of its
                         # width apart (at least START_GAP_MIN_PX), beside the first
START_GAP_MIN_PX = 160.0
START_MARGIN_PX = 60.0
# Each number's kind and range (levels/README.md); "width" and "height" are the level's own.
LEVEL_LIMITS = {
    "width": Limits(320, 8000, "px", whole=True),     # a window's width, up to 8K
    "height": Limits(240, 4000, "px", whole=True),
    "start_x": Limits(0, "width", "px"),
    "ground.x": Limits(0, "width", "px"),
    "ground.y": Limits(0, "height", "px"),
}
MAX_GROUND_POINTS = 2000     # a polyline drawn by hand has tens; thousands is a broken file


@dataclass(frozen=True)
class Level:
    """One scene: its size, the ground profile and where the character starts."""

    key: str                                  # the plain name sessions use ("default")
    name: str                                 # the title shown to the child ("Meadow")
    width: int
    height: int
    ground: tuple[tuple[float, float], ...]   # polyline, screen px, x never decreasing
    start_x: float
    sky: Colour = SKY
    ground_colour: Colour = GROUND_COLOUR
    props: tuple[Prop, ...] = ()
    goal: Goal | None = None
    extra: dict = field(default_factory=dict, compare=False)   # keys for later issues
    starts: tuple[float, ...] = ()            # where a scene's 2nd, 3rd, 4th... character
                                              # stands (issue 18); start_x is the first's

    def cast_starts(self, count: int) -> tuple[float, ...]:
        """Where each of `count` characters stands at first: start_x, then the level's
        `starts`, then places START_GAP_RATIO of the width apart that are on the level
        (right of the first, then left of it) and not taken."""
        xs = [self.start_x, *self.starts][:count]
        gap = max(START_GAP_MIN_PX, START_GAP_RATIO * self.width)
        k = 1
        while len(xs) < count and k <= 4 * MAX_STARTS:
            for x in (self.start_x + k * gap, self.start_x - k * gap):
                inside = START_MARGIN_PX <= x <= self.width - START_MARGIN_PX
                if len(xs) < count and inside and all(abs(x - o) >= gap / 2 for o in xs):
                    xs.append(x)
            k += 1
        while len(xs) < count:    # a level too narrow for them apart: side by side
            xs.append(min(self.width - START_MARGIN_PX, xs[-1] + START_MARGIN_PX))
        return tuple(xs)

    @property
    def solid_ground(self) -> Profile:
        """The ground the character stands on: the profile with every box raised on it."""
        profile = self.ground
        for box in sorted((p for p in self.props if p.kind == "box"), key=lambda p: p.x):
            profile = with_box(profile, *box.span, box.height)
        return profile


def load_level(name: str = "default", directory: Folders = None) -> Level:
    """Read and validate levels/<name>.yaml; problems are DataErrors naming file and key.

    directory None: the shipped levels, then the child's own (names.level_dirs), as the
    level sheet lists them.
    """
    path = level_file(name, "level", directory)
    return level_from_data(read_yaml(path), name, str(path))


def level_from_data(data: Any, key: str, path: str) -> Level:
    data = mapping(data, "the level", path)
    require_keys(data, REQUIRED_KEYS, path)
    title = check_text(data.get("name", key), "name", path)
    width = check_number(data["width"], LEVEL_LIMITS["width"], "width", path)
    height = check_number(data["height"], LEVEL_LIMITS["height"], "height", path)
    size = {"width": width, "height": height}
    ground = _ground(data["ground"], size, path)
    start_x = check_number(data["start_x"], LEVEL_LIMITS["start_x"], "start_x", path, size)
    sky = check_colour(data.get("sky", list(SKY)), "sky", path)
    ground_colour = check_colour(data.get("ground_colour", list(GROUND_COLOUR)),
                                 "ground_colour", path)
    props = level_parts.props(data.get("props", []), size, path)
    goal = level_parts.goal(data.get("goal"), size, path)
    starts = _starts(data.get("starts", []), size, path)
    extra = {k: v for k, v in data.items() if k not in KNOWN_KEYS}
    return Level(key, title, width, height, ground, start_x, sky, ground_colour, props, goal,
                 extra, starts)


def _starts(value: Any, size: dict[str, int], path: str) -> tuple[float, ...]:
    """`starts: [x, ...]`: the other characters' places, at most MAX_STARTS - 1."""
    if not isinstance(value, list) or len(value) > MAX_STARTS - 1:
        raise DataError(path, f"starts must be a list of at most {MAX_STARTS - 1} x "
                              "positions (the characters after the first)")
    return tuple(check_number(x, LEVEL_LIMITS["start_x"], f"starts[{i}]", path, size)
                 for i, x in enumerate(value))


def _ground(value: Any, size: dict[str, int], path: str) -> tuple[tuple[float, float], ...]:
    if not isinstance(value, list) or not 2 <= len(value) <= MAX_GROUND_POINTS:
        raise DataError(path, f"ground must be a list of at least two and at most "
                              f"{MAX_GROUND_POINTS} [x, y] points")
    points: list[tuple[float, float]] = []
    for i, point in enumerate(value):
        if not isinstance(point, list) or len(point) != 2:
            raise DataError(path, f"ground[{i}] must be a point [x, y], not {type_name(point)}")
        x = check_number(point[0], LEVEL_LIMITS["ground.x"], f"ground[{i}][0]", path, size)
        y = check_number(point[1], LEVEL_LIMITS["ground.y"], f"ground[{i}][1]", path, size)
        if points and x < points[-1][0]:
            raise DataError(path, f"ground[{i}] goes back to x={x:g}: ground x must run "
                                  "left to right")
        points.append((x, y))
    if points[-1][0] <= points[0][0]:
        raise DataError(path, "ground must span some width (its x values are all the same)")
    return tuple(points)
