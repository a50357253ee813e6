"""config.yaml, read once into frozen dataclasses; the reader and range checks of all data.

Every key is checked: an unknown key, a missing key, a value of the wrong type or out of
its range is a DataError naming the file and the key (STYLE habit 6). A setting's range
follows the unit its name ends in (UNIT_LIMITS), with the few exceptions in
SETTING_LIMITS. Limits and check_number are the one range mechanism the level and
character readers use too. YAML is read with safe loading only, and only files that
are small and shallow enough to read quickly (read_yaml).
"""

from __future__ import annotations

import dataclasses
import math
import os
import stat
from collections.abc import Mapping
from functools import lru_cache
from pathlib import Path
from typing import Any, get_type_hints

import yaml

from doodles.errors import DataError
from doodles.places import CONFIG_PATH

SafeLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


@dataclasses.dataclass(frozen=True)
class SketchParams:
    """Thresholds of the sketch analyser (thesis 4.2); see config.yaml for each."""

    analyser: str                 # "rules" or "parse" (issue 14: see config.yaml)
    parse_commit_margin: float
    min_point_distance_px: float
    resample_spacing_px: float
    vertical_hysteresis_px: float
    corner_d_min_px: float
    corner_d_max_px: float
    corner_d_max_ratio: float
    corner_alpha_max_deg: float
    corner_ruled_min_deg: float
    corner_cusp_deg: float
    corner_sharp_deg: float
    corner_speed_ratio: float
    corner_speed_window_px: float
    corner_min_part_px: float
    corner_footfall_min_deg: float
    corner_footfall_speed_ratio: float
    corner_footfall_low_px: float
    corner_footfall_drop_px: float
    hook_max_px: float
    hook_ratio: float
    hook_min_px: float
    hook_end_max_px: float
    hook_end_ratio: float
    hook_top_ratio: float
    hook_side_min_px: float
    line_min_px: float
    sweep_turn_max_deg: float
    sweep_min_px: float
    lead_min_deg: float
    lead_tail_max_px: float
    linear_ratio_max: float
    linear_offset_px: float
    linear_offset_ratio: float
    straight_turn_max_deg: float
    straight_turn_offset_ratio: float
    flat_offset_px: float
    flat_offset_ratio: float
    flat_merge_offset_px: float
    flat_merge_offset_ratio: float
    linearity_step_px: float
    linearity_pieces: float
    end_trim_px: float
    merge_angle_deg: float
    composite_turn_max_deg: float
    composite_line_min_px: float
    composite_head_min_px: float
    composite_head_ratio: float
    pause_s: float
    rest_radius_px: float
    rest_max_s: float
    bin_h_max_deg: float
    bin_g_min_deg: float
    loop_turn_min_deg: float
    cusp_deg: float
    loop_curl_min_deg: float
    loop_flat_max: float
    loop_aloft_min: float
    loop_aloft_flat_max: float
    loop_back_min_px: float
    loop_back_min_ratio: float
    loop_entry_slack_px: float
    flat_heading_deg: float
    spike_tip_arm_px: float
    spike_tip_arm_ratio: float
    spike_tip_min_deg: float
    spike_ruled_tip_min_deg: float
    spike_tip_share: float
    spike_tip_share_straight: float
    spike_steep_tip_deg: float
    spike_level_ratio: float
    spike_lopsided_ratio: float
    spike_steep_bulge_max: float
    spike_steep_side_bow: float
    spike_steep_point_share: float
    spike_big_side_px: float
    spike_dome_bulge_min: float
    spike_dome_tip_share: float
    spike_flat_bulge_max: float
    spike_side_bow_max: float
    spike_bowed_side_max: float
    spike_ruled_bow_max: float
    hat_top_min_px: float
    hat_top_min_ratio: float
    hat_side_min_deg: float
    hat_slant_min_deg: float
    hat_slant_bow_max: float
    hat_straight_side_bow: float
    hat_corner_arm_px: float
    hat_corner_min_deg: float
    arc_turn_min_deg: float
    arc_flat_climb_min_deg: float
    tiny_segment_px: float


@dataclasses.dataclass(frozen=True)
class MotionParams:
    """Rules of motion parsing (thesis 4.3.1, Table 4.2); see config.yaml for each."""

    tiptoe_apex_max: float
    stomp_apex_min: float
    apex_band: float
    step_legs_angle_deg: float
    jump_threshold_leg_ratio: float
    jump_apex: str


@dataclasses.dataclass(frozen=True)
class AppParams:
    """The window, the loop and the toy's timings (issue 4); see config.yaml for each."""

    window_width_px: int
    window_height_px: int
    update_hz: float
    max_catch_up_steps: int
    fps_cap: float
    button_px: int
    button_gap_px: int
    ink_width_px: int
    gesture_width_px: int
    marker_spacing_px: float
    idle_demo_s: float
    slow_motion: float
    trail_every_s: float
    trail_length: int
    parabola_count: int
    teleport_step_ratio: float
    travel_bound_legs: float
    travel_flight_share: float
    travel_bound_min_s: float
    travel_arrive_s: float
    stroke_gap_max_s: float
    stroke_gap_default_s: float
    undo_levels: int
    toast_s: float
    volume: float
    sample_rate_hz: int


@dataclasses.dataclass(frozen=True)
class Config:
    sketch: SketchParams
    motion: MotionParams
    app: AppParams


SECTIONS = ("sketch", "motion", "app")

# --- reading a data file ------------------------------------------------------------------
# Every data file (settings, sessions, levels, characters, controllers) is read here, and
# only if it can be read quickly: libyaml takes about a second per MB on a small laptop, so
# a file above MAX_FILE_BYTES is refused before parsing. A minute of drawing at 200 Hz is
# ~12,000 points, 0.4-0.6 MB; the limit is three to five times that (~2 s to load).
MAX_FILE_BYTES = 2_000_000
# libyaml's composer recurses once per nesting level in C: ~20,000 '[' crash the process.
# Our deepest real file is 6 levels (a character's drawing.strokes.KIND[line][point]).
MAX_DEPTH = 64
# Aliases let a few bytes stand for a huge tree ("billion laughs"): the values a file holds,
# aliases expanded, may not exceed what a file of MAX_FILE_BYTES could hold written out.
MAX_VALUES = 1_000_000


def read_yaml(path: Path | str) -> Any:
    """Safe-load one YAML (or JSON) file; any failure is a DataError naming the file."""
    path = Path(path)
    text = read_data_text(path)
    try:
        _check_shape(text, str(path))
        return yaml.load(text, Loader=SafeLoader)  # noqa: S506 - SafeLoader/CSafeLoader only
    except DataError:
        raise
    except yaml.YAMLError as exc:
        if "nesting depth" in str(exc):     # newer libyaml builds (PyYAML 6.0.5's wheels)
            raise DataError(str(path),      # have a limit of their own, met scanning ahead
                            f"is nested more than {MAX_DEPTH} levels deep") from None
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        raise DataError(str(path), f"is not valid YAML/JSON{where}") from None
    except ValueError as exc:    # an integer of over 4,300 digits, a date that does not exist
        problem = ("has a number too long to read (thousands of digits)" if "digits" in str(exc)
                   else f"has a value that cannot be read ({shown(str(exc))})")
        raise DataError(str(path), problem) from None
    except RecursionError:       # belt and braces: _check_shape bounds the depth first
        raise DataError(str(path), f"is nested more than {MAX_DEPTH} levels deep") from None


def read_data_text(path: Path | str, limit: int = MAX_FILE_BYTES) -> str:
    """The text of a data file of at most limit bytes; a DataError naming it otherwise.

    Only regular files are opened: a FIFO would block for ever, /dev/zero never ends.
    """
    name = str(path)
    try:
        info = os.stat(path)
        if stat.S_ISDIR(info.st_mode):
            raise DataError(name, "is a directory, not a file")
        if not stat.S_ISREG(info.st_mode):
            raise DataError(name, "is not a regular file")
        if info.st_size > limit:
            raise DataError(name, f"is too large ({info.st_size / 1e6:.1f} MB; data files "
                                  f"are read up to {limit / 1e6:g} MB)")
        with open(path, "rb") as handle:
            data = handle.read(limit + 1)
    except FileNotFoundError:
        raise DataError(name, "no such file") from None
    except OSError as exc:
        raise DataError(name, f"cannot be read ({exc.strerror or exc})") from None
    if len(data) > limit:        # it grew after the stat
        raise DataError(name, f"is too large (data files are read up to {limit / 1e6:g} MB)")
    try:
        return data.decode("utf-8-sig")      # a BOM (a Windows editor's) is no error
    except UnicodeDecodeError:
        raise DataError(name, "is not UTF-8 text") from None


def _check_shape(text: str, path: str) -> None:
    """Refuse nesting deeper than MAX_DEPTH and aliases expanding past MAX_VALUES.

    Walks libyaml's events (its parser keeps its own stack, so it never recurses) before
    anything is built; costs about a fifth of the load itself.
    """
    depth, values = 0, 0
    starts: list[tuple[str | None, int]] = []       # (anchor, values before) per open node
    sizes: dict[str, int] = {}                       # anchor -> values under it
    for event in yaml.parse(text, Loader=SafeLoader):
        if isinstance(event, yaml.CollectionStartEvent):
            depth += 1
            if depth > MAX_DEPTH:
                raise DataError(path, f"is nested more than {MAX_DEPTH} levels deep")
            starts.append((event.anchor, values))
            values += 1
        elif isinstance(event, yaml.CollectionEndEvent):
            depth -= 1
            anchor, before = starts.pop()
            if anchor is not None:
                sizes[anchor] = values - before
        elif isinstance(event, yaml.ScalarEvent):
            values += 1
            if event.anchor is not None:
                sizes[event.anchor] = 1
        elif isinstance(event, yaml.AliasEvent):
            values += sizes.get(event.anchor or "", 1)
        if values > MAX_VALUES:
            raise DataError(path, f"holds more than {MAX_VALUES:,} values (aliases expanded)")


# --- ranges ---------------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True)
class Limits:
    """A number's kind and sane range: low to high (in unit), whole numbers only if whole.

    low and high are numbers or the name of a value given to check_number in bounds (a
    level's x runs from 0 to its "width"). above_low refuses low itself (a spacing of 0
    divides by zero).
    """

    low: float | str
    high: float | str
    unit: str = ""
    whole: bool = False
    above_low: bool = False

    def span(self, bounds: Mapping[str, float]) -> str:
        unit = f" {self.unit}" if self.unit else ""
        low, high = (_named(b, bounds) for b in (self.low, self.high))
        if self.above_low:
            return f"more than {low} and at most {high}{unit}"
        return f"between {low} and {high}{unit}"


def _named(bound: float | str, bounds: Mapping[str, float]) -> str:
    if isinstance(bound, str):
        return f"{bound} ({shown(bounds[bound])})"
    return shown(bound)


def shown(value: Any) -> str:
    """A value as a message shows it: 1e9 not 1e+09, the digits of a huge int counted."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        digits = len(str(abs(value))) if abs(value) < 10**60 else None
        return str(value) if digits is not None and digits <= 15 else "a number too large"
    if isinstance(value, float):
        return f"{value:.6g}".replace("e+0", "e").replace("e+", "e").replace("e-0", "e-")
    if isinstance(value, str):
        text = repr(value)
        return text if len(text) <= 40 else text[:37] + "..."
    return {list: "a list", dict: "a mapping", type(None): "empty"}.get(type(value),
                                                                       type(value).__name__)


def check_number(value: Any, limits: Limits, where: str, path: str,
                 bounds: Mapping[str, float] | None = None) -> Any:
    """value as a float (an int if limits.whole) within limits; a one-line DataError else."""
    bounds = bounds or {}
    span = limits.span(bounds)
    kind = "a whole number" if limits.whole else "a number"
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise DataError(path, f"{where} must be {kind} {span}, not {shown(value)}")
    try:
        number = float(value)
    except OverflowError:          # an integer of hundreds of digits
        number = math.inf
    if not math.isfinite(number):
        raise DataError(path, f"{where} must be a finite number {span}, not {shown(value)}")
    if limits.whole and not isinstance(value, int):
        raise DataError(path, f"{where} must be {kind} {span}, not {shown(value)}")
    low, high = (bounds[b] if isinstance(b, str) else b for b in (limits.low, limits.high))
    if not (low < number if limits.above_low else low <= number) or number > high:
        raise DataError(path, f"{where} must be {span}, not {shown(value)}")
    return value if limits.whole else number


COLOUR_PART = Limits(0, 255, whole=True)


def check_colour(value: Any, where: str, path: str) -> tuple[int, int, int]:
    """[red, green, blue], each a whole number 0 to 255."""
    if not isinstance(value, list) or len(value) != 3:
        raise DataError(path, f"{where} must be a colour [red, green, blue], not "
                              f"{shown(value)}")
    red, green, blue = (check_number(c, COLOUR_PART, f"{where}[{i}]", path)
                        for i, c in enumerate(value))
    return red, green, blue


def check_text(value: Any, where: str, path: str, max_chars: int = 60) -> str:
    """A name shown to the child: text of 1 to max_chars characters."""
    if not isinstance(value, str):
        raise DataError(path, f"{where} must be text, not {shown(value)}")
    if not 1 <= len(value) <= max_chars:
        raise DataError(path, f"{where} must be 1 to {max_chars} characters long, "
                              f"not {len(value)}")
    return value


# A setting's range follows the unit its name ends in (STYLE habit 10: units in names).
SHARE = Limits(0, 1)                    # a share or fraction of something else
UNIT_LIMITS: dict[str, Limits] = {
    "px": Limits(0, 5000, "px", above_low=True),    # lengths: many divide, none is 0
    "deg": Limits(0, 180, "degrees"),               # an angle between two directions
    "s": Limits(0, 3600, "s", above_low=True),      # durations: 0 would never tick
    "hz": Limits(1, 1000, "Hz"),
    "ratio": SHARE, "share": SHARE, "bow": SHARE, "band": SHARE, "max": SHARE, "min": SHARE,
}
TURN = Limits(0, 720, "degrees")        # net turning: a loop turns past half a turn
MAY_BE_ZERO_PX = Limits(0, 5000, "px")  # slack and trims: 0 switches them off
SETTING_LIMITS: dict[str, Limits] = {
    **dict.fromkeys(("loop_turn_min_deg", "loop_curl_min_deg", "sweep_turn_max_deg",
                     "composite_turn_max_deg", "straight_turn_max_deg", "arc_turn_min_deg"),
                    TURN),
    **dict.fromkeys(("loop_entry_slack_px", "corner_footfall_low_px", "end_trim_px",
                     "lead_tail_max_px", "corner_min_part_px"), MAY_BE_ZERO_PX),
    "bin_h_max_deg": Limits(0, 90, "degrees"),      # undirected slope bins meet below 90
    "bin_g_min_deg": Limits(0, 90, "degrees"),
    "step_legs_angle_deg": Limits(0, 180, "degrees", above_low=True),
    "linear_ratio_max": Limits(1, 2),               # arclength / chord is at least 1
    "linearity_pieces": Limits(1, 100),             # a count of pieces (divides)
    "jump_threshold_leg_ratio": Limits(0, 5, above_low=True),   # of the leg's length
    "teleport_step_ratio": Limits(0, 10, above_low=True),       # of max_step_length
    "travel_bound_legs": Limits(0.5, 20),           # leg lengths: a bound reaches somewhere
    "travel_flight_share": Limits(0.1, 0.9),        # of the joint-speed limit (limbs need some)
    "travel_bound_min_s": Limits(0.1, 5, "s"),
    "stroke_gap_max_s": Limits(0, 3600, "s"),       # 0: strokes follow at once
    "stroke_gap_default_s": Limits(0, 3600, "s"),
    "window_width_px": Limits(320, 7680, "px", whole=True),
    "window_height_px": Limits(240, 4320, "px", whole=True),
    "button_px": Limits(24, 400, "px", whole=True),
    "button_gap_px": Limits(0, 200, "px", whole=True),
    "ink_width_px": Limits(1, 50, "px", whole=True),
    "gesture_width_px": Limits(1, 50, "px", whole=True),
    "fps_cap": Limits(1, 1000, "Hz"),               # frames per second
    "spike_tip_share_straight": SHARE,
    "sample_rate_hz": Limits(8000, 96000, "Hz", whole=True),
    "max_catch_up_steps": Limits(1, 60, whole=True),
    "trail_length": Limits(0, 100, whole=True),
    "parabola_count": Limits(0, 100, whole=True),
    "undo_levels": Limits(1, 1000, whole=True),
    "slow_motion": Limits(0, 1, above_low=True),    # a fraction of real speed
    "volume": Limits(0, 1),
    "parse_commit_margin": Limits(0, 10_000),       # model score units: 0 commits the best
}                                                   # reading at once
FALLBACK = Limits(0, 1_000_000)         # a name no rule knows (tests list them: none)
# pairs that must keep their order: (section, smaller, larger)
SETTING_ORDER = (("sketch", "bin_h_max_deg", "bin_g_min_deg"),
                 ("sketch", "corner_d_min_px", "corner_d_max_px"),
                 ("motion", "tiptoe_apex_max", "stomp_apex_min"))


def setting_limits(name: str, typ: Any) -> Limits:
    """The range of one setting: its own entry, else its unit suffix's, else FALLBACK."""
    limits = SETTING_LIMITS.get(name) or UNIT_LIMITS.get(name.rsplit("_", 1)[-1], FALLBACK)
    return dataclasses.replace(limits, whole=True) if typ is int else limits


# settings that name one of a few ways of doing something
SETTING_CHOICES: dict[str, tuple[str, ...]] = {
    "analyser": ("rules", "parse"),
    "jump_apex": ("feet", "com"),
}


def _coerce(value: Any, typ: Any, where: str, path: str) -> Any:
    if typ is str:
        choices = SETTING_CHOICES[where.rsplit(".", 1)[-1]]
        if value not in choices:
            raise DataError(path, f"{where} must be one of {', '.join(choices)}, not {value!r}")
        return value
    if typ in (float, int):
        return check_number(value, setting_limits(where.rsplit(".", 1)[-1], typ), where, path)
    raise TypeError(f"unsupported config type {typ}")  # a programming error, not a data error


def build_dataclass(cls: type, data: Any, where: str, path: str) -> Any:
    """Fill a frozen dataclass from a mapping, naming file and key on any mismatch."""
    if not isinstance(data, dict):
        raise DataError(path, f"{where} must be a mapping")
    hints = get_type_hints(cls)
    names = [f.name for f in dataclasses.fields(cls)]
    unknown = sorted(set(data) - set(names), key=str)
    if unknown:
        raise DataError(path, f"unknown key {where}.{unknown[0]}")
    values = {}
    for name in names:
        if name not in data:
            raise DataError(path, f"missing key {where}.{name}")
        typ = hints[name]
        if isinstance(typ, type) and dataclasses.is_dataclass(typ):
            values[name] = build_dataclass(typ, data[name], f"{where}.{name}", path)
        else:
            values[name] = _coerce(data[name], typ, f"{where}.{name}", path)
    return cls(**values)


def _check_order(config: Config, path: str) -> None:
    for section, smaller, larger in SETTING_ORDER:
        params = getattr(config, section)
        low, high = getattr(params, smaller), getattr(params, larger)
        if low > high:
            raise DataError(path, f"{section}.{smaller} ({shown(low)}) must not be more than "
                                  f"{section}.{larger} ({shown(high)})")


def load_config(path: Path | str = CONFIG_PATH) -> Config:
    data = read_yaml(path)
    if not isinstance(data, dict):
        raise DataError(str(path), "must be a mapping with 'sketch', 'motion' and 'app'")
    unknown = sorted(set(data) - set(SECTIONS))
    if unknown:
        raise DataError(str(path), f"unknown key {unknown[0]}")
    for key in SECTIONS:
        if key not in data:
            raise DataError(str(path), f"missing key {key}")
    config = Config(
        sketch=build_dataclass(SketchParams, data["sketch"], "sketch", str(path)),
        motion=build_dataclass(MotionParams, data["motion"], "motion", str(path)),
        app=build_dataclass(AppParams, data["app"], "app", str(path)),
    )
    _check_order(config, str(path))
    return config


@lru_cache(maxsize=1)
def default_config() -> Config:
    """The project's config.yaml, read once per process."""
    return load_config(CONFIG_PATH)
