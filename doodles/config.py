"""config.yaml, read once into frozen dataclasses.

Every key is checked: an unknown key, a missing key or a value of the wrong type is a
DataError naming the file and the key (STYLE habit 6). YAML is read with safe loading only.
"""

from __future__ import annotations

import dataclasses
import math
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
    feet_apart_after: tuple[str, ...]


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


def read_yaml(path: Path | str) -> Any:
    """Safe-load one YAML (or JSON) file; any failure is a DataError naming the file."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise DataError(str(path), "no such file") from None
    except IsADirectoryError:
        raise DataError(str(path), "is a directory, not a file") from None
    except UnicodeDecodeError:
        raise DataError(str(path), "is not UTF-8 text") from None
    except OSError as exc:
        raise DataError(str(path), f"cannot be read ({exc.strerror})") from None
    try:
        return yaml.load(text, Loader=SafeLoader)  # noqa: S506 - SafeLoader/CSafeLoader only
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        raise DataError(str(path), f"is not valid YAML/JSON{where}") from None


def _coerce(value: Any, typ: Any, where: str, path: str) -> Any:
    if typ is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise DataError(path, f"{where} must be a number, not {value!r}")
        if not math.isfinite(value):
            raise DataError(path, f"{where} must be a finite number")
        return float(value)
    if typ is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise DataError(path, f"{where} must be a whole number, not {value!r}")
        return value
    if typ == tuple[str, ...]:
        if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
            raise DataError(path, f"{where} must be a list of names")
        return tuple(value)
    raise TypeError(f"unsupported config type {typ}")  # a programming error, not a data error


def build_dataclass(cls: type, data: Any, where: str, path: str) -> Any:
    """Fill a frozen dataclass from a mapping, naming file and key on any mismatch."""
    if not isinstance(data, dict):
        raise DataError(path, f"{where} must be a mapping")
    hints = get_type_hints(cls)
    names = [f.name for f in dataclasses.fields(cls)]
    unknown = sorted(set(data) - set(names))
    if unknown:
        raise DataError(path, f"unknown key {where}.{unknown[0]}")
    values = {}
    for name in names:
        if name not in data:
            raise DataError(path, f"missing key {where}.{name}")
        typ = hints[name]
        if dataclasses.is_dataclass(typ):
            values[name] = build_dataclass(typ, data[name], f"{where}.{name}", path)
        else:
            values[name] = _coerce(data[name], typ, f"{where}.{name}", path)
    return cls(**values)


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
    return Config(
        sketch=build_dataclass(SketchParams, data["sketch"], "sketch", str(path)),
        motion=build_dataclass(MotionParams, data["motion"], "motion", str(path)),
        app=build_dataclass(AppParams, data["app"], "app", str(path)),
    )


@lru_cache(maxsize=1)
def default_config() -> Config:
    """The project's config.yaml, read once per process."""
    return load_config(CONFIG_PATH)
