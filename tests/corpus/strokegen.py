"""Synthetic children's doodles with ground truth: a hand model and a scenario library.

Each doodle is ONE continuous stroke chaining gestures (SPEC 4) whose motions (SPEC 5) are
known by construction. The pipeline, per doodle:

1. scenario -> items (gesture specs, in drawing order, "fwd"/"back" relative to the chain)
2. items -> a geometric path in canonical coordinates (drawn left to right, viewer y up,
   ground at y = 0): smooth curves, real corners, loops that really cross
3. small hand variations: slant, sloped / drifting baseline (whole-path transforms)
4. the labels are CHECKED on that noise-free path (spans, apex heights and positions,
   straightness, crossings) and the doodle is redrawn with new numbers if any is not well
   clear of a threshold -- so every label is unambiguous
5. the path is traversed with a speed profile (2/3 power law v ~ curvature^(-1/3),
   slow-downs at corners, pen pauses, start/end ramps), sampled by a device (rate, jitter,
   dropped frames, mouse "nothing when still" vs touch/pen repeats), with low-pass tremor,
   mirrored for right-to-left doodles and quantised to whole pixels / milliseconds.

numpy + stdlib only. Screen coordinates of the output: px, y DOWN, t in seconds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

SCENE = {"width": 1280, "height": 720, "ground_y": 620.0, "start_x": 200.0,
         "jump_threshold": 84.0, "max_step_length": 128.5}

# Labels stay well clear of the thresholds (brief): steps are small, jumps are big.
STEP_MAX_SPAN = 0.8 * SCENE["max_step_length"]     # 102.8 px
STEP_MAX_APEX = 0.7 * SCENE["jump_threshold"]      # 58.8 px
JUMP_MIN_SPAN = 1.3 * SCENE["max_step_length"]     # 167.05 px
JUMP_MIN_APEX = 1.4 * SCENE["jump_threshold"]      # 117.6 px
# Apex position of a step (fraction of the span, in drawing direction): every point within
# APEX_BAND_PX of the top must lie in the style's window, so tremor cannot move the apex out.
APEX_WINDOWS = {"tiptoe": (0.0, 0.30), "walk": (0.36, 0.64), "stomp": (0.70, 1.0)}
APEX_BAND_PX = 1.0
APEX_PEAK = {"tiptoe": (0.0, 0.25), "walk": (0.42, 0.58), "stomp": (0.75, 1.0)}   # the top itself
MAX_CHAIN_WIDTH = SCENE["width"] - SCENE["start_x"] - 70.0
DENSE_STEP = 0.5          # px between points of the geometric path
FEET_APART = ("walk", "tiptoe", "stomp", "stiff-walk")   # an arc after these is a leap


class Rejected(Exception):
    """The random numbers drew a doodle whose label would not be clear: draw again."""


# ----------------------------------------------------------------------------------------
# Hand parameters: ranges per split, one sample per doodle
# ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class HandRanges:
    """Ranges the per-doodle hand is drawn from. Sizes in px, speeds px/s, times s."""

    name: str
    devices: tuple                  # ((device, weight, (rate_lo, rate_hi)), ...)
    speed: tuple                    # ((lo, hi), ...) cruise speed bands, one picked
    curve_radius_ref: tuple         # radius (px) above which the power law no longer slows
    tremor_px: tuple
    tremor_ms: tuple                # low-pass time constant of the tremor
    jitter_ms: tuple                # timestamp jitter (uniform +-)
    drop_prob: tuple                # probability a device frame is lost
    slant: tuple                    # shear x += slant * y  (+-)
    baseline_px: tuple              # baseline offset (+-)
    baseline_slope: tuple           # baseline slope dy/dx (+-)
    baseline_drift_px: tuple        # slow wobble of the baseline
    wobble_px: tuple                # slow wobble of curved shapes (normal offset)
    corner_slow: tuple              # speed fraction at a corner (slow corners)
    fast_corner_prob: float         # chance a cusp corner is drawn fast
    fast_corner: tuple              # speed fraction at a fast corner
    gesture_speed: tuple            # per-gesture speed factor
    isochrony: tuple                # speed ~ (gesture size / 150 px)^this: small doodles slower
    hook_prob: float
    hook_px: tuple
    pause_s: tuple
    # sizes
    step_span: tuple
    step_height: tuple
    jump_tall_height: tuple
    jump_tall_span: tuple
    jump_wide_span: tuple
    jump_wide_height: tuple
    loop_height: tuple
    spike_small_height: tuple
    spike_big_height: tuple
    hat_height: tuple
    hat_top: tuple
    shuffle_span: tuple
    slide_span: tuple


TUNING = HandRanges(
    name="tuning",
    devices=(("mouse", 0.6, (60.0, 125.0)), ("touch", 0.4, (60.0, 100.0))),
    speed=((350.0, 900.0),), curve_radius_ref=(120.0, 220.0),
    tremor_px=(0.5, 1.0), tremor_ms=(15.0, 35.0), jitter_ms=(0.5, 1.5), drop_prob=(0.0, 0.02),
    slant=(-0.12, 0.12), baseline_px=(-2.0, 2.0), baseline_slope=(-0.006, 0.006),
    baseline_drift_px=(0.0, 1.5), wobble_px=(0.3, 1.5),
    corner_slow=(0.05, 0.2), fast_corner_prob=0.1, fast_corner=(0.35, 0.55),
    gesture_speed=(0.85, 1.2), isochrony=(0.5, 0.7), hook_prob=0.25, hook_px=(2.0, 4.0),
    pause_s=(0.35, 0.7),
    step_span=(55.0, 95.0), step_height=(22.0, 50.0),
    jump_tall_height=(125.0, 240.0), jump_tall_span=(110.0, 200.0),
    jump_wide_span=(180.0, 340.0), jump_wide_height=(55.0, 110.0),
    loop_height=(70.0, 160.0), spike_small_height=(25.0, 52.0), spike_big_height=(125.0, 230.0),
    hat_height=(40.0, 100.0), hat_top=(35.0, 100.0),
    shuffle_span=(45.0, 95.0), slide_span=(180.0, 320.0),
)

HELDOUT = HandRanges(
    name="heldout",
    devices=(("touchpad", 0.4, (80.0, 133.0)), ("pen", 0.35, (125.0, 200.0)),
             ("mouse", 0.25, (125.0, 200.0))),
    speed=((200.0, 380.0), (800.0, 1500.0)), curve_radius_ref=(80.0, 300.0),
    tremor_px=(0.3, 1.5), tremor_ms=(10.0, 50.0), jitter_ms=(1.0, 3.0), drop_prob=(0.0, 0.05),
    slant=(-0.2, 0.2), baseline_px=(-3.0, 3.0), baseline_slope=(-0.012, 0.012),
    baseline_drift_px=(0.0, 2.5), wobble_px=(0.3, 2.5),
    corner_slow=(0.03, 0.25), fast_corner_prob=0.2, fast_corner=(0.35, 0.6),
    gesture_speed=(0.7, 1.4), isochrony=(0.35, 0.8), hook_prob=0.4, hook_px=(2.0, 5.0),
    pause_s=(0.3, 0.8),
    step_span=(50.0, 102.0), step_height=(22.0, 57.0),
    jump_tall_height=(120.0, 300.0), jump_tall_span=(90.0, 220.0),
    jump_wide_span=(170.0, 400.0), jump_wide_height=(45.0, 115.0),
    loop_height=(60.0, 200.0), spike_small_height=(24.0, 57.0), spike_big_height=(120.0, 280.0),
    hat_height=(30.0, 140.0), hat_top=(25.0, 140.0),
    shuffle_span=(40.0, 102.0), slide_span=(170.0, 420.0),
)

# A second tuning split at the extremes, beyond the held-out ranges on both sides (slower and
# faster, coarser and finer sampling, shakier), so that tuning on tuning + stress brackets
# the held-out hands without ever seeing them.
STRESS = HandRanges(
    name="stress",
    devices=(("mouse", 0.3, (40.0, 60.0)), ("pen", 0.25, (200.0, 240.0)),
             ("touch", 0.2, (55.0, 80.0)), ("touchpad", 0.25, (60.0, 78.0))),
    speed=((120.0, 200.0), (1500.0, 2200.0)), curve_radius_ref=(60.0, 350.0),
    tremor_px=(0.6, 1.4), tremor_ms=(20.0, 60.0), jitter_ms=(2.0, 4.0), drop_prob=(0.02, 0.08),
    slant=(-0.25, 0.25), baseline_px=(-4.0, 4.0), baseline_slope=(-0.015, 0.015),
    baseline_drift_px=(1.0, 3.0), wobble_px=(1.0, 2.8),
    corner_slow=(0.1, 0.35), fast_corner_prob=0.3, fast_corner=(0.4, 0.7),
    gesture_speed=(0.6, 1.5), isochrony=(0.3, 0.9), hook_prob=0.5, hook_px=(3.0, 7.0),
    pause_s=(0.3, 0.9),
    step_span=(45.0, 105.0), step_height=(20.0, 58.0),
    jump_tall_height=(120.0, 320.0), jump_tall_span=(80.0, 240.0),
    jump_wide_span=(170.0, 430.0), jump_wide_height=(40.0, 115.0),
    loop_height=(55.0, 220.0), spike_small_height=(22.0, 58.0), spike_big_height=(120.0, 300.0),
    hat_height=(28.0, 150.0), hat_top=(22.0, 150.0),
    shuffle_span=(38.0, 104.0), slide_span=(165.0, 450.0),
)

SPLITS = {"tuning": TUNING, "heldout": HELDOUT, "stress": STRESS}


@dataclass(frozen=True)
class Hand:
    """One child with one device, drawing one doodle."""

    ranges: HandRanges
    device: str
    rate_hz: float
    speed: float
    radius_ref: float
    tremor_px: float
    tremor_ms: float
    jitter_ms: float
    drop_prob: float
    slant: float
    baseline_px: float
    baseline_slope: float
    baseline_drift_px: float
    wobble_px: float
    isochrony: float

    @property
    def repeats_when_still(self) -> bool:
        """Touch screens and pens keep reporting; mice and touchpads send nothing."""
        return self.device in ("touch", "pen")


def _u(rng, lo_hi) -> float:
    return float(rng.uniform(lo_hi[0], lo_hi[1]))


def _pm(rng, lo_hi) -> float:
    """A symmetric range (-a, a) or an explicit one."""
    return _u(rng, lo_hi)


def sample_hand(rng: np.random.Generator, ranges: HandRanges) -> Hand:
    weights = np.array([d[1] for d in ranges.devices])
    device, _, rate = ranges.devices[int(rng.choice(len(weights), p=weights / weights.sum()))]
    band = ranges.speed[int(rng.integers(len(ranges.speed)))]
    return Hand(ranges=ranges, device=device, rate_hz=_u(rng, rate), speed=_u(rng, band),
                radius_ref=_u(rng, ranges.curve_radius_ref), tremor_px=_u(rng, ranges.tremor_px),
                tremor_ms=_u(rng, ranges.tremor_ms), jitter_ms=_u(rng, ranges.jitter_ms),
                drop_prob=_u(rng, ranges.drop_prob), slant=_pm(rng, ranges.slant),
                baseline_px=_pm(rng, ranges.baseline_px),
                baseline_slope=_pm(rng, ranges.baseline_slope),
                baseline_drift_px=_u(rng, ranges.baseline_drift_px),
                wobble_px=_u(rng, ranges.wobble_px), isochrony=_u(rng, ranges.isochrony))


# ----------------------------------------------------------------------------------------
# Geometry helpers (canonical: left to right, y up)
# ----------------------------------------------------------------------------------------
def bezier(p0, p1, p2, p3, n: int = 200) -> np.ndarray:
    u = np.linspace(0.0, 1.0, n)[:, None]
    p0, p1, p2, p3 = (np.asarray(p, float) for p in (p0, p1, p2, p3))
    return (((1 - u) ** 3) * p0 + 3 * ((1 - u) ** 2) * u * p1
            + 3 * (1 - u) * u * u * p2 + u ** 3 * p3)


def segment_line(p0, p1, bow: float = 0.0, n: int | None = None) -> np.ndarray:
    """A nearly straight stroke from p0 to p1, bowed sideways by `bow` px at the middle."""
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    length = float(np.hypot(*(p1 - p0)))
    n = n or max(8, int(length * 2))
    u = np.linspace(0.0, 1.0, n)[:, None]
    normal = np.array([-(p1 - p0)[1], (p1 - p0)[0]]) / max(length, 1e-9)
    return p0 + u * (p1 - p0) + bow * np.sin(np.pi * u) * normal


def arclength(pts: np.ndarray) -> np.ndarray:
    d = np.hypot(*np.diff(pts, axis=0).T)
    return np.concatenate([[0.0], np.cumsum(d)])


def resample(pts: np.ndarray, step: float) -> tuple[np.ndarray, np.ndarray]:
    """Points every `step` px along the polyline, and the new arclength positions."""
    s = arclength(pts)
    keep = np.concatenate([[True], np.diff(s) > 1e-9])
    pts, s = pts[keep], s[keep]
    n = max(2, int(math.ceil(s[-1] / step)) + 1)
    s_new = np.linspace(0.0, s[-1], n)
    return np.column_stack([np.interp(s_new, s, pts[:, 0]), np.interp(s_new, s, pts[:, 1])]), s_new


def smooth_noise(rng, n: int, sigma: float) -> np.ndarray:
    """Unit-std low-pass noise of n samples (Gaussian filter of `sigma` samples)."""
    sigma = max(sigma, 0.5)
    half = int(3 * sigma) + 1
    kernel = np.exp(-0.5 * (np.arange(-half, half + 1) / sigma) ** 2)
    kernel /= math.sqrt(float(np.sum(kernel ** 2)))      # unit std whatever the length
    white = rng.standard_normal(n + 2 * half)
    return np.convolve(white, kernel, mode="valid")[:n]


def gaussian_smooth(values: np.ndarray, sigma: float) -> np.ndarray:
    if sigma < 0.5 or len(values) < 3:
        return values
    half = min(int(3 * sigma) + 1, len(values) - 1)
    kernel = np.exp(-0.5 * (np.arange(-half, half + 1) / sigma) ** 2)
    kernel /= kernel.sum()
    padded = np.concatenate([np.full(half, values[0]), values, np.full(half, values[-1])])
    return np.convolve(padded, kernel, mode="valid")


def crossings(pts: np.ndarray, step: float = 2.0, skip: int = 3) -> int:
    """Proper self-intersections of a polyline (segments `skip` apart or more)."""
    if len(pts) < 4:
        return 0
    p, _ = resample(pts, step)
    a, b = p[:-1], p[1:]
    n = len(a)
    count = 0
    for i in range(n - skip - 1):
        j = np.arange(i + skip + 1, n)
        c, d = a[j], b[j]
        d1 = _cross(a[i], b[i], c)
        d2 = _cross(a[i], b[i], d)
        d3 = _cross2(c, d, a[i])
        d4 = _cross2(c, d, b[i])
        count += int(np.sum((d1 * d2 < 0) & (d3 * d4 < 0)))
    return count


def _cross(p, q, r):
    return (q[0] - p[0]) * (r[:, 1] - p[1]) - (q[1] - p[1]) * (r[:, 0] - p[0])


def _cross2(c, d, r):
    return (d[:, 0] - c[:, 0]) * (r[1] - c[:, 1]) - (d[:, 1] - c[:, 1]) * (r[0] - c[:, 0])


def straightness(pts: np.ndarray) -> float:
    chord = float(np.hypot(*(pts[-1] - pts[0])))
    return float(arclength(pts)[-1] / max(chord, 1e-9))


def wobble(pts: np.ndarray, rng, amp: float, wavelength: float = 90.0) -> np.ndarray:
    """Offset a curve along its normal by slow noise that vanishes at both ends."""
    if amp <= 0 or len(pts) < 8:
        return pts
    s = arclength(pts)
    n = len(pts)
    sigma = max(1.0, wavelength / 4 / max(s[-1] / n, 1e-6))
    offset = amp * smooth_noise(rng, n, sigma) * np.sin(np.pi * s / max(s[-1], 1e-9))
    tangent = np.gradient(pts, axis=0)
    tangent /= np.maximum(np.hypot(*tangent.T), 1e-9)[:, None]
    normal = np.column_stack([-tangent[:, 1], tangent[:, 0]])
    return pts + offset[:, None] * normal


# ----------------------------------------------------------------------------------------
# Gesture shapes. Each returns a Piece starting at (0, 0), drawn towards +x, ending on y=0.
# ----------------------------------------------------------------------------------------
@dataclass
class Piece:
    pts: np.ndarray
    corners: list = field(default_factory=list)      # (local index, kind)
    parts: list = field(default_factory=list)        # (local start, local end) sub-strokes
    meta: dict = field(default_factory=dict)


def arc_shape(rng, span: float, height: float, apex_frac: float, hand: Hand) -> Piece:
    """A bump: half an ellipse, warped sideways so its top sits at apex_frac of the span.

    x = (1 - cos th) / 2 is warped by a power (steep short side, long gentle side, smooth
    everywhere), blended with th / pi so the feet lean like a drawn arc's do; y = sin(th)^q
    (q < 1 boxier, q > 1 pointier). The top stays at th = pi / 2, i.e. at apex_frac.
    """
    lam = min(rng.uniform(0.0, 0.35), 1.6 * min(apex_frac, 1 - apex_frac))
    warped_apex = (apex_frac - lam / 2) / (1 - lam)
    q = rng.uniform(0.9, 1.6)
    th = np.linspace(0.0, np.pi, max(200, int(4 * (span + 2 * height))))
    X = (1 - np.cos(th)) / 2
    if warped_apex <= 0.5:
        xw = X ** (math.log(warped_apex) / math.log(0.5))
    else:
        xw = 1 - (1 - X) ** (math.log(1 - warped_apex) / math.log(0.5))
    x = span * ((1 - lam) * xw + lam * th / np.pi)
    y = height * np.sin(th) ** q
    pts = np.column_stack([x, y])
    pts = wobble(pts, rng, hand.wobble_px * min(1.0, height / 40.0))
    pts[0], pts[-1] = (0.0, 0.0), (span, 0.0)
    top = len(th) // 2
    return Piece(pts, parts=[(0, top), (top, len(pts) - 1)])


def up_loop_shape(rng, n_loops: int, height: float, hand: Hand) -> Piece:
    """Cursive l's: a trochoid turning counter-clockwise, loops at the top (y up)."""
    per_loop = max(240, int(height * 8))
    phi = np.linspace(0.0, 2 * np.pi * n_loops, per_loop * n_loops + 1)
    k = np.minimum((phi // (2 * np.pi)).astype(int), n_loops - 1)
    amp = 0.5 * height * rng.uniform(0.85, 1.15, size=n_loops)[k]
    radius = 0.5 * height * rng.uniform(0.35, 0.7) * rng.uniform(0.9, 1.1, size=n_loops)[k]
    advance = float(np.mean(radius)) / rng.uniform(1.8, 3.2)
    x = advance * phi + radius * np.sin(phi)
    y = amp * (1 - np.cos(phi))
    lean = rng.uniform(-0.15, 0.2)
    pts = np.column_stack([x + lean * y, y])
    pts = wobble(pts, rng, hand.wobble_px, wavelength=120.0)
    pts[0], pts[-1] = (0.0, 0.0), (pts[-1, 0], 0.0)
    return Piece(pts, meta={"loops": n_loops})


def down_loop_shape(rng, n_loops: int, height: float, hand: Hand) -> Piece:
    """A rolling wheel: trochoid turning clockwise, small loops at the bottom (y up)."""
    amp = 0.5 * height * rng.uniform(0.8, 0.95)
    lift = height - 2 * amp                       # the bottom loops float above the ground
    advance = height * rng.uniform(0.15, 0.24)     # one arch is 1-1.5 times as wide as tall
    radius = advance * rng.uniform(1.7, 2.6)
    alpha = max(rng.uniform(0.35, 0.55) * np.pi, math.acos(advance / radius) + 0.2)
    end = (2 * n_loops + 2) * np.pi - alpha
    phi = np.linspace(alpha, end, max(300, int(height * 6)) * (n_loops + 1))
    x = advance * phi - radius * np.sin(phi)
    base = amp * (1 - np.cos(phi)) + lift
    y0 = amp * (1 - math.cos(alpha)) + lift
    taper = np.zeros_like(phi)
    head = phi < np.pi
    tail = phi > end - (np.pi - alpha)
    taper[head] = 0.5 * (1 + np.cos(np.pi * (phi[head] - alpha) / (np.pi - alpha)))
    taper[tail] = 0.5 * (1 + np.cos(np.pi * (end - phi[tail]) / (np.pi - alpha)))
    y = base - y0 * taper
    pts = np.column_stack([x - x[0], y])
    pts[:, 0] += rng.uniform(-0.1, 0.15) * pts[:, 1]
    pts = wobble(pts, rng, hand.wobble_px, wavelength=120.0)
    pts[0], pts[-1] = (0.0, 0.0), (pts[-1, 0], 0.0)
    return Piece(pts, meta={"loops": n_loops})


def spike_shape(rng, height: float, angles_deg: tuple[float, float]) -> Piece:
    """^: two straight strokes meeting at a sharp apex."""
    w1 = height / math.tan(math.radians(angles_deg[0]))
    w2 = height / math.tan(math.radians(angles_deg[1]))
    up = segment_line((0, 0), (w1, height), bow=rng.uniform(-0.012, 0.012) * height)
    down = segment_line((w1, height), (w1 + w2, 0), bow=rng.uniform(-0.012, 0.012) * height)
    pts = np.vstack([up, down[1:]])
    return Piece(pts, corners=[(len(up) - 1, "cusp")],
                 parts=[(0, len(up) - 1), (len(up) - 1, len(pts) - 1)])


def hat_shape(rng, height: float, top: float) -> Piece:
    """A square bump: straight up, flat top, straight down; two real corners."""
    a1, a2 = math.radians(rng.uniform(72, 100)), math.radians(rng.uniform(72, 100))
    tilt = math.radians(rng.uniform(-4, 4))
    p1 = (height / math.tan(a1), height)
    p2 = (p1[0] + top, height + top * math.tan(tilt))
    p3 = (p2[0] + p2[1] / math.tan(a2), 0.0)
    up = segment_line((0, 0), p1, bow=rng.uniform(-0.01, 0.01) * height)
    flat = segment_line(p1, p2, bow=rng.uniform(-0.01, 0.01) * top)
    down = segment_line(p2, p3, bow=rng.uniform(-0.01, 0.01) * height)
    pts = np.vstack([up, flat[1:], down[1:]])
    c1, c2 = len(up) - 1, len(up) + len(flat) - 2
    return Piece(pts, corners=[(c1, "shape"), (c2, "shape")],
                 parts=[(0, c1), (c1, c2), (c2, len(pts) - 1)])


def line_shape(rng, length: float) -> Piece:
    """A stroke along the ground, a touch wavy and tilted."""
    rise = rng.uniform(-1.0, 1.0) * min(3.0, length * math.tan(math.radians(1.2)))
    pts = segment_line((0, 0), (length, rise), bow=rng.uniform(-0.8, 0.8))
    return Piece(pts, parts=[(0, len(pts) - 1)])


# ----------------------------------------------------------------------------------------
# Items (what the child meant) -> pieces with sampled sizes
# ----------------------------------------------------------------------------------------
# An item is a dict: {"g": "arc", "style": "walk"|"tiptoe"|"stomp"|"jump"},
# {"g": "up-loop"|"down-loop", "n": loops}, {"g": "spike", "size": "small"|"big"},
# {"g": "hat"}, {"g": "line", "size": "shuffle"|"slide", "pieces": k}, {"g": "moonwalk"}.
APEX_FRACS = {"tiptoe": (0.12, 0.24), "walk": (0.44, 0.56), "stomp": (0.76, 0.88)}


def _size(rng, lo_hi, shrink: float) -> float:
    """A size from the range; retries after a too-wide chain prefer the low end."""
    return lo_hi[0] + (lo_hi[1] - lo_hi[0]) * rng.uniform(0.0, shrink)


def make_arc(rng, hand: Hand, style: str, shrink: float) -> Piece:
    r = hand.ranges
    if style in APEX_FRACS:
        span, height = _size(rng, r.step_span, 1.0), _size(rng, r.step_height, 1.0)
        frac = rng.uniform(*APEX_FRACS[style])
    else:
        kind = rng.choice(["tall", "wide", "both"], p=[0.4, 0.35, 0.25])
        if kind == "tall":
            span, height = _size(rng, r.jump_tall_span, shrink), _size(rng, r.jump_tall_height, 1.0)
        elif kind == "wide":
            span, height = _size(rng, r.jump_wide_span, shrink), _size(rng, r.jump_wide_height, 1.0)
            height = max(height, 0.24 * span)      # a flatter arc reads as two straight lines
        else:
            span = _size(rng, r.jump_wide_span, shrink)
            height = _size(rng, r.jump_tall_height, 1.0)
        frac = rng.uniform(0.35, 0.65)
    piece = arc_shape(rng, span, height, frac, hand)
    piece.meta.update(check=("step", style) if style in APEX_FRACS else ("jump", None))
    return piece


def make_spike(rng, hand: Hand, size: str, shrink: float) -> Piece:
    r = hand.ranges
    if size == "small":
        height = _size(rng, r.spike_small_height, 1.0)
        angles = tuple(rng.uniform(45, 85, size=2))
    else:
        height = _size(rng, r.spike_big_height, 1.0)
        angles = tuple(rng.uniform(40, 84, size=2))
    piece = spike_shape(rng, height, angles)
    piece.meta.update(check=("step" if size == "small" else "jump", None))
    return piece


def make_pieces(rng, hand: Hand, item: dict, shrink: float) -> list[tuple[Piece, dict]]:
    """Pieces of one item, each already clear of the thresholds on its own (slanted like
    the hand will slant it), so that whole chains are rarely redrawn."""
    for _ in range(60):
        out = _make_pieces(rng, hand, item, shrink)
        try:
            for piece, rec in out:
                pts = piece.pts + np.column_stack([hand.slant * piece.pts[:, 1],
                                                   np.zeros(len(piece.pts))])
                check_gesture(pts, dict(rec, i0=0, i1=len(pts) - 1, parts=piece.parts,
                                        check=piece.meta.get("check"),
                                        loops=piece.meta.get("loops", 0)))
        except Rejected:
            continue
        return out
    return out


def _make_pieces(rng, hand: Hand, item: dict, shrink: float) -> list[tuple[Piece, dict]]:
    """Pieces of one item with their gesture records (rel: fwd/back to the chain)."""
    g, r = item["g"], hand.ranges
    if g == "arc":
        return [(make_arc(rng, hand, item["style"], shrink), {"kind": "arc", "rel": "fwd"})]
    if g in ("up-loop", "down-loop"):
        height = _size(rng, r.loop_height, shrink)
        make = up_loop_shape if g == "up-loop" else down_loop_shape
        piece = make(rng, item["n"], height, hand)
        return [(piece, {"kind": g, "rel": "fwd", "loops": item["n"]})]
    if g == "spike":
        return [(make_spike(rng, hand, item["size"], shrink), {"kind": "spike", "rel": "fwd"})]
    if g == "hat":
        piece = hat_shape(rng, _size(rng, r.hat_height, 1.0), _size(rng, r.hat_top, shrink))
        return [(piece, {"kind": "hat", "rel": "fwd"})]
    if g == "line":
        lo_hi = r.shuffle_span if item["size"] == "shuffle" else r.slide_span
        out = []
        for _ in range(item.get("pieces", 1)):
            piece = line_shape(rng, _size(rng, lo_hi, shrink))
            piece.meta.update(check=("line", item["size"]), pause=True)
            out.append((piece, {"kind": "line", "rel": item.get("rel", "fwd")}))
        out[0][0].meta["pause"] = False          # pauses go BETWEEN the pieces
        return out
    if g == "moonwalk":
        first = make_arc(rng, hand, "walk", 1.0)
        back = line_shape(rng, rng.uniform(0.3, 0.7) * first.pts[-1, 0])
        back.meta.update(check=("line", "back"))
        second = make_arc(rng, hand, "walk", 1.0)
        return [(first, {"kind": "arc", "rel": "fwd"}), (back, {"kind": "line", "rel": "back"}),
                (second, {"kind": "arc", "rel": "fwd"})]
    raise ValueError(f"unknown item {item!r}")


# ----------------------------------------------------------------------------------------
# Labels (ground truth) from items, independent of the geometry
# ----------------------------------------------------------------------------------------
def labels_for(items: list[dict], direction: str) -> dict:
    other = "left" if direction == "right" else "right"
    gestures, motions = [], []

    def gest(kind, rel="fwd", loops=0):
        gestures.append({"kind": kind, "direction": direction if rel == "fwd" else other,
                         "loops": loops})

    for item in items:
        g = item["g"]
        if g == "arc":
            gest("arc")
            if item["style"] in APEX_FRACS:
                kind = item["style"]
            else:
                kind = "leap" if motions and motions[-1]["kind"] in FEET_APART else "jump"
            motions.append({"kind": kind, "loops": 0})
        elif g in ("up-loop", "down-loop"):
            gest(g, loops=item["n"])
            back = (g == "up-loop") == (direction == "right")   # SPEC 5 (with its erratum)
            motions.append({"kind": "back-flip" if back else "front-flip", "loops": item["n"]})
        elif g == "spike":
            gest("spike")
            motions.append({"kind": "stiff-walk" if item["size"] == "small" else "jump-stomp",
                            "loops": 0})
        elif g == "hat":
            gest("hat")
            motions.append({"kind": "hop", "loops": 0})
        elif g == "line":
            for _ in range(item.get("pieces", 1)):
                gest("line", item.get("rel", "fwd"))
                motions.append({"kind": item["size"], "loops": 0})
        elif g == "moonwalk":
            gest("arc"), gest("line", "back"), gest("arc")
            motions.append({"kind": "moonwalk", "loops": 0})
    return {"gestures": gestures, "motions": motions}


# ----------------------------------------------------------------------------------------
# Assembly: pieces -> one canonical path with marks; whole-path hand transforms
# ----------------------------------------------------------------------------------------
@dataclass
class Path:
    pts: np.ndarray
    corners: list            # (index, kind) kind: junction | cusp | shape
    pauses: list             # index
    gestures: list           # dicts: kind, rel, i0, i1, parts, check, loops
    speed_factor: list       # (i0, i1, factor)


def assemble(rng, hand: Hand, items: list[dict], shrink: float) -> Path:
    chunks = [np.zeros((1, 2))]
    n = 1
    path = Path(np.zeros((0, 2)), [], [], [], [])
    pen = np.zeros(2)
    for item in items:
        for piece, rec in make_pieces(rng, hand, item, shrink):
            if piece.meta.get("pause"):
                path.pauses.append(n - 1)
            elif n > 1:
                path.corners.append((n - 1, "junction"))
            sign = -1.0 if rec["rel"] == "back" else 1.0
            local = piece.pts * np.array([sign, 1.0]) + pen
            base = n - 1
            chunks.append(local[1:])
            n += len(local) - 1
            pen = local[-1].copy()
            rec.update(i0=base, i1=n - 1, check=piece.meta.get("check"),
                       loops=piece.meta.get("loops", 0), sign=sign,
                       parts=[(base + a, base + b) for a, b in piece.parts])
            path.corners += [(base + i, kind) for i, kind in piece.corners]
            path.gestures.append(rec)
            size = max(float(np.ptp(local[:, 0])), float(np.ptp(local[:, 1])), 10.0)
            factor = _u(rng, hand.ranges.gesture_speed) * (size / 150.0) ** hand.isochrony
            path.speed_factor.append((base, n - 1, float(np.clip(factor, 0.3, 1.6))))
        if item["g"] not in ("line",) and rng.random() < 0.3:
            gap = rng.uniform(1.0, 4.0)       # a tiny drag along the ground between doodles
            chunks.append(segment_line(pen, pen + (gap, 0.0), n=int(gap * 2) + 2)[1:])
            n += len(chunks[-1])
            pen = chunks[-1][-1].copy()
    path.pts = np.vstack(chunks)
    return path


def hand_transform(rng, hand: Hand, pts: np.ndarray) -> np.ndarray:
    """Slant, baseline offset, slope and slow drift: the same for the whole doodle."""
    x, y = pts[:, 0], pts[:, 1]
    x2 = x + hand.slant * y
    grid = np.arange(-50.0, max(x2.max(), 0) + 250.0, 10.0)
    drift = hand.baseline_drift_px * smooth_noise(rng, len(grid), sigma=12.0)
    y2 = y + hand.baseline_px + hand.baseline_slope * x2 + np.interp(x2, grid, drift)
    return np.column_stack([x2, y2])


# ----------------------------------------------------------------------------------------
# Checks: every label well clear of every threshold, on the noise-free path
# ----------------------------------------------------------------------------------------
def _angle_deg(seg: np.ndarray) -> float:
    d = seg[-1] - seg[0]
    return abs(math.degrees(math.atan2(d[1], d[0])))        # 0..180


def check_gesture(pts: np.ndarray, rec: dict) -> None:
    seg = pts[rec["i0"]:rec["i1"] + 1]
    kind, check = rec["kind"], rec.get("check")
    span = abs(seg[-1, 0] - seg[0, 0])
    top = float(seg[:, 1].max())
    low_end, high_end = min(seg[0, 1], seg[-1, 1]), max(seg[0, 1], seg[-1, 1])
    step_size = span <= STEP_MAX_SPAN and top <= STEP_MAX_APEX and top - low_end <= STEP_MAX_APEX
    jump_size = span >= JUMP_MIN_SPAN or (top >= JUMP_MIN_APEX and top - high_end >= JUMP_MIN_APEX)
    parts = [pts[a:b + 1] for a, b in rec["parts"]]
    if check and check[0] == "step" and not step_size:
        raise Rejected(f"{kind} not step-sized: span {span:.0f} apex {top:.0f}")
    if check and check[0] == "jump" and not jump_size:
        raise Rejected(f"{kind} not jump-sized: span {span:.0f} apex {top:.0f}")
    if kind == "arc":
        if max(straightness(p) for p in parts) < 1.06:    # one curved half makes an arc
            raise Rejected("arc too straight")
        if check[1] in APEX_WINDOWS:
            near_top = seg[seg[:, 1] >= top - APEX_BAND_PX, 0]
            frac = (near_top - seg[0, 0]) / (seg[-1, 0] - seg[0, 0])
            lo, hi = APEX_WINDOWS[check[1]]
            peak = (seg[int(np.argmax(seg[:, 1])), 0] - seg[0, 0]) / (seg[-1, 0] - seg[0, 0])
            plo, phi = APEX_PEAK[check[1]]
            if frac.min() < lo or frac.max() > hi or not plo <= peak <= phi:
                raise Rejected(f"apex of {check[1]} at {frac.min():.2f}-{frac.max():.2f}")
    elif kind == "spike":
        if max(straightness(p) for p in parts) > 1.01:
            raise Rejected("spike stroke not straight")
        if not all(35 <= _angle_deg(p) <= 145 for p in parts):
            raise Rejected("spike stroke too flat")
    elif kind == "hat":
        up, flat, down = parts
        if max(straightness(p) for p in parts) > 1.01:
            raise Rejected("hat stroke not straight")
        if not (62 <= _angle_deg(up) <= 118 and 62 <= _angle_deg(down) <= 118):
            raise Rejected("hat side not upright")
        if min(_angle_deg(flat), 180 - _angle_deg(flat)) > 10:
            raise Rejected("hat top not flat")
    elif kind == "line":
        if straightness(seg) > 1.005 or min(_angle_deg(seg), 180 - _angle_deg(seg)) > 4:
            raise Rejected("line not straight and level")
        if check[1] == "shuffle" and span > STEP_MAX_SPAN:
            raise Rejected("shuffle too long")
        if check[1] == "slide" and span < JUMP_MIN_SPAN:
            raise Rejected("slide too short")
    elif kind in ("up-loop", "down-loop"):
        if crossings(seg) != rec["loops"]:
            raise Rejected(f"{kind} crosses itself {crossings(seg)} times, not {rec['loops']}")


def check_path(pts: np.ndarray, path: Path) -> None:
    for rec in path.gestures:
        check_gesture(pts, rec)
    loops = sum(r["loops"] for r in path.gestures)
    moon = sum(1 for r in path.gestures if r["kind"] == "line" and r["rel"] == "back")
    if crossings(pts) != loops + moon:
        raise Rejected(f"path crosses itself {crossings(pts)} times, expected {loops + moon}")
    if pts[:, 0].max() - pts[:, 0].min() > MAX_CHAIN_WIDTH:
        raise Rejected("too wide for the screen")


# ----------------------------------------------------------------------------------------
# Traversal: speed profile along the path, pauses, time stamps
# ----------------------------------------------------------------------------------------
def _heading(pts: np.ndarray) -> np.ndarray:
    d = np.diff(pts, axis=0)
    return np.arctan2(d[:, 1], d[:, 0])


def _turn_at(pts: np.ndarray, i: int, reach: int) -> tuple[float, float, float]:
    """Turning angle (rad) at vertex i, and the vertical motion before / after it."""
    a, b = pts[max(0, i - reach)], pts[min(len(pts) - 1, i + reach)]
    h1 = math.atan2(pts[i, 1] - a[1], pts[i, 0] - a[0])
    h2 = math.atan2(b[1] - pts[i, 1], b[0] - pts[i, 0])
    turn = abs((h2 - h1 + math.pi) % (2 * math.pi) - math.pi)
    return turn, pts[i, 1] - a[1], b[1] - pts[i, 1]


def add_hooks(rng, hand: Hand, pts: np.ndarray) -> tuple[np.ndarray, int]:
    """Tiny pen-down / pen-up hooks; returns the points and how many were prepended."""
    lead = 0
    if rng.random() < hand.ranges.hook_prob:
        ang, size = rng.uniform(0, 2 * np.pi), _u(rng, hand.ranges.hook_px)
        start = pts[0] + size * np.array([math.cos(ang), math.sin(ang)])
        mid = 0.5 * (start + pts[0]) + rng.uniform(-1, 1, size=2) * size * 0.4
        hook = bezier(start, mid, mid, pts[0], n=int(size * 4) + 4)[:-1]
        pts, lead = np.vstack([hook, pts]), len(hook)
    if rng.random() < hand.ranges.hook_prob:
        ang, size = rng.uniform(0, 2 * np.pi), _u(rng, hand.ranges.hook_px)
        end = pts[-1] + size * np.array([math.cos(ang), math.sin(ang)])
        mid = 0.5 * (end + pts[-1]) + rng.uniform(-1, 1, size=2) * size * 0.4
        pts = np.vstack([pts, bezier(pts[-1], mid, mid, end, n=int(size * 4) + 4)[1:]])
    return pts, lead


@dataclass
class Timed:
    """The path resampled every DENSE_STEP px with the time the pen reaches each point."""

    pts: np.ndarray
    t: np.ndarray            # strictly increasing, pauses included
    pauses: list             # (t_start, t_end)


def traverse(rng, hand: Hand, raw: np.ndarray, corners: list, pauses: list,
             factors: list) -> Timed:
    pts, s = resample(raw, DENSE_STEP)
    s_raw = arclength(raw)

    def dense_index(i):
        return int(round(s_raw[i] / DENSE_STEP))

    n = len(pts)
    # 2/3 power law: v = K * curvature^(-1/3), capped at the cruise speed on flat parts
    turn = np.abs((np.diff(_heading(pts)) + np.pi) % (2 * np.pi) - np.pi)
    turn = np.concatenate([[0.0], turn, [0.0]])
    marks = [dense_index(i) for i, _ in corners] + [dense_index(i) for i in pauses]
    for m in marks:
        turn[max(0, m - 3):m + 4] = 0.0                      # corners are handled below
    kappa = gaussian_smooth(turn, 3.0 / DENSE_STEP) / DENSE_STEP
    radius = 1.0 / np.maximum(kappa, 1e-6)
    v = hand.speed * np.clip((radius / hand.radius_ref) ** (1 / 3), 0.22, 1.0)
    factor = np.ones(n)
    for i0, i1, f in factors:
        factor[dense_index(i0):dense_index(i1) + 1] = f
    v = gaussian_smooth(v, 6.0 / DENSE_STEP) * gaussian_smooth(factor, 15.0 / DENSE_STEP)
    v *= 1.0 + 0.08 * smooth_noise(rng, n, 60.0 / DENSE_STEP)
    r = hand.ranges
    for i, kind in corners:
        m = dense_index(i)
        ang, dy_in, dy_out = _turn_at(pts, m, int(4 / DENSE_STEP))
        if ang < math.radians(25):
            continue
        cusp = kind == "cusp" or (kind == "junction" and dy_in * dy_out < 0)
        if cusp and rng.random() < r.fast_corner_prob:
            frac = _u(rng, r.fast_corner)
        else:
            frac = 1 - (1 - _u(rng, r.corner_slow)) * min(1.0, ang / math.radians(100))
        v *= _dip(s, s[m], rng.uniform(4.0, 12.0), frac)
    for i in pauses:
        v *= _dip(s, s[dense_index(i)], rng.uniform(5.0, 12.0), 0.1)
    ramp_in, ramp_out = rng.uniform(8, 30), rng.uniform(6, 25)
    v *= 0.25 + 0.75 * _smoothstep(s / ramp_in)
    v *= 0.3 + 0.7 * _smoothstep((s[-1] - s) / ramp_out)
    dt = np.diff(s) / (0.5 * (v[1:] + v[:-1]))
    t = np.concatenate([[0.0], np.cumsum(dt)])
    intervals = []
    for i in sorted(dense_index(i) for i in pauses):
        dwell = _u(rng, r.pause_s)
        intervals.append((t[i], t[i] + dwell))
        t[i + 1:] += dwell
    # a pause is the pen held still at point i for `dwell`: duplicate that point in time
    for t0, t1 in intervals:
        i = int(np.searchsorted(t, t0))
        pts = np.insert(pts, i + 1, pts[i], axis=0)
        t = np.insert(t, i + 1, t1)
    return Timed(pts, t, intervals)


def _dip(s: np.ndarray, at: float, width: float, floor: float) -> np.ndarray:
    return 1.0 - (1.0 - floor) * np.exp(-0.5 * ((s - at) / width) ** 2)


def _smoothstep(x: np.ndarray) -> np.ndarray:
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3 - 2 * x)


# ----------------------------------------------------------------------------------------
# Device: sampling clock, tremor, quantisation, mirror
# ----------------------------------------------------------------------------------------
def sample_device(rng, hand: Hand, timed: Timed, direction: str,
                  origin_x: float) -> list[list]:
    duration = float(timed.t[-1])
    period = 1.0 / hand.rate_hz
    clock = np.arange(0.0, duration, period)
    if duration - clock[-1] > 0.5 * period:           # the pen-up sample ends the stroke
        clock = np.append(clock, duration)
    else:
        clock[-1] = max(duration, clock[0])
    keep = rng.random(len(clock)) >= hand.drop_prob
    keep[0] = keep[-1] = True
    clock = clock[keep]
    x = np.interp(clock, timed.t, timed.pts[:, 0])
    y = np.interp(clock, timed.t, timed.pts[:, 1])
    # tremor runs on "moving time": it freezes while the pen rests
    paused = np.zeros(len(clock), bool)
    moving = clock.copy()
    for t0, t1 in timed.pauses:
        inside = (clock >= t0) & (clock <= t1)
        paused |= inside
        moving = np.where(clock > t1, moving - (t1 - t0),
                          np.where(inside, moving - (clock - t0), moving))
    grid_n = int(duration * 1000) + 2
    tx = hand.tremor_px * smooth_noise(rng, grid_n, hand.tremor_ms)
    ty = hand.tremor_px * smooth_noise(rng, grid_n, hand.tremor_ms)
    grid = np.arange(grid_n) / 1000.0
    x = x + np.interp(moving, grid, tx)
    y = y + np.interp(moving, grid, ty)
    if hand.repeats_when_still:                 # a finger or pen at rest flickers by 1 px
        for axis in (x, y):
            flick = rng.choice([-1.0, 0.0, 1.0], size=int(paused.sum()), p=[0.05, 0.9, 0.05])
            axis[paused] = np.round(axis[paused]) + flick
    sx = origin_x + x
    if direction == "left":
        sx = SCENE["width"] - sx
    sy = SCENE["ground_y"] - y
    if hand.device == "touchpad":               # coarse finger resolution: 1-2 px steps
        q = 1.35
        sx, sy = np.round(sx / q) * q, np.round(sy / q) * q
    px, py = np.round(sx).astype(int), np.round(sy).astype(int)
    stamps = clock + rng.uniform(-1, 1, len(clock)) * hand.jitter_ms / 1000.0
    stamps[0] = 0.0
    out = []
    last_t = -1.0
    for X, Y, T in zip(px.tolist(), py.tolist(), stamps.tolist()):
        if not hand.repeats_when_still and out and out[-1][0] == X and out[-1][1] == Y:
            continue                             # a mouse sends nothing when it does not move
        T = round(max(T, last_t + 0.001), 3)
        out.append([X, Y, T])
        last_t = T
    return out


# ----------------------------------------------------------------------------------------
# Doodles
# ----------------------------------------------------------------------------------------
@dataclass
class Doodle:
    points: list             # [[x, y, t], ...] screen px (y down), seconds
    labels: dict             # gestures, motions (or unlabelled)
    hand: Hand
    canonical: np.ndarray    # noise-free path (for tests): canonical coordinates
    gesture_ranges: list     # (i0, i1) into `canonical` per gesture


def make_doodle(rng: np.random.Generator, ranges: HandRanges, items: list[dict],
                direction: str, scenario: str, tries: int = 200) -> Doodle:
    """One labelled doodle; the geometry is redrawn until every label is unambiguous."""
    hand = sample_hand(rng, ranges)
    last = None
    for attempt in range(tries):
        shrink = max(0.15, 1.0 - attempt / 40.0)
        path = assemble(rng, hand, items, shrink)
        pts = hand_transform(rng, hand, path.pts)
        try:
            check_path(pts, path)
        except Rejected as why:
            last = why
            continue
        return _finish(rng, hand, pts, path, items, direction, scenario)
    raise RuntimeError(f"{scenario}: no clear doodle in {tries} tries ({last})")


def _finish(rng, hand, pts, path, items, direction, scenario) -> Doodle:
    full, lead = add_hooks(rng, hand, pts)
    shift = lambda i: i + lead                                     # noqa: E731
    corners = [(shift(i), k) for i, k in path.corners]
    pauses = [shift(i) for i in path.pauses]
    factors = [(shift(a), shift(b), f) for a, b, f in path.speed_factor]
    timed = traverse(rng, hand, full, corners, pauses, factors)
    origin = SCENE["start_x"] + rng.uniform(-15, 25) - pts[0, 0]
    points = sample_device(rng, hand, timed, direction, origin)
    labels = labels_for(items, direction)
    labels["scenario"] = scenario
    ranges = [(r["i0"], r["i1"]) for r in path.gestures]
    return Doodle(points, labels, hand, pts, ranges)


def hand_summary(hand: Hand) -> dict:
    return {"device": hand.device, "rate_hz": round(hand.rate_hz, 1),
            "speed_px_s": round(hand.speed), "tremor_px": round(hand.tremor_px, 2)}


# ----------------------------------------------------------------------------------------
# Scenario library
# ----------------------------------------------------------------------------------------
def A(style):                                   # noqa: N802 - short item constructors
    return {"g": "arc", "style": style}


def L(size, pieces=1):                          # noqa: N802
    return {"g": "line", "size": size, "pieces": pieces}


UP = lambda n: {"g": "up-loop", "n": n}          # noqa: E731
DOWN = lambda n: {"g": "down-loop", "n": n}      # noqa: E731
SPIKE = lambda size: {"g": "spike", "size": size}  # noqa: E731
HAT = {"g": "hat"}
MOON = {"g": "moonwalk"}

# name -> items; every one is drawn in both directions
SINGLES = {
    "walk": [A("walk")], "tiptoe": [A("tiptoe")], "stomp": [A("stomp")], "jump": [A("jump")],
    "up-loop-1": [UP(1)], "up-loop-2": [UP(2)], "up-loop-3": [UP(3)],
    "down-loop-1": [DOWN(1)], "down-loop-2": [DOWN(2)], "down-loop-3": [DOWN(3)],
    "stiff-walk": [SPIKE("small")], "jump-stomp": [SPIKE("big")], "hop": [HAT],
    "shuffle": [L("shuffle")], "slide": [L("slide")],
    "shuffle-paused-2": [L("shuffle", 2)], "shuffle-paused-3": [L("shuffle", 3)],
    "slide-paused-2": [L("slide", 2)], "moonwalk": [MOON],
}
CHAINS = {
    "walks": [A("walk")] * 3, "tiptoes": [A("tiptoe")] * 3, "stomps": [A("stomp")] * 2,
    "walk-styles": [A("tiptoe"), A("walk"), A("stomp")],
    "stiff-walks": [SPIKE("small")] * 3, "jump-jump": [A("jump"), A("jump")],
    "step-leap": [A("walk"), A("jump")], "tiptoe-leap": [A("tiptoe"), A("jump")],
    "stomp-leap": [A("stomp"), A("jump")], "stiff-walk-leap": [SPIKE("small"), A("jump")],
    "shuffle-jump": [L("shuffle"), A("jump")], "hops": [HAT, HAT],
    "fig6.16-step-shuffle": [A("walk"), L("shuffle"), A("walk"), L("shuffle")],
    "fig6.17-stiff-step": [SPIKE("small"), A("walk"), SPIKE("small"), A("walk")],
    "fig6.18-step-leap-flip-shuffle-hop": [A("walk"), A("jump"), DOWN(1), L("shuffle"), HAT],
    "fig6.19-steps-moonwalk-flip": [A("walk"), A("walk"), MOON, UP(1)],
    "jump-flip-steps": [A("jump"), DOWN(1), A("walk"), A("walk")],
    "backflip2-jump-steps-leap": [UP(2), A("jump"), A("walk"), A("walk"), A("jump")],
}
PALETTE = ([A(s) for s in ("walk", "tiptoe", "stomp", "jump", "jump")]
           + [UP(1), UP(2), DOWN(1), DOWN(2), SPIKE("small"), SPIKE("big"), HAT,
              L("shuffle"), L("slide"), L("shuffle", 2), MOON])
NEGATIVES = ("scribble", "scribble", "tap", "pen-still", "jiggle", "zigzag", "off-screen")


def random_chain(rng) -> list[dict]:
    """2-6 gestures; no neighbours that would merge into one gesture."""
    items: list[dict] = []
    length = int(rng.integers(2, 7))
    while len(items) < length:
        item = PALETTE[int(rng.integers(len(PALETTE)))]
        prev = items[-1]["g"] if items else None
        if prev and (prev == item["g"] and prev in ("up-loop", "down-loop", "line")):
            continue
        items.append(item)
    return items


def chain_name(items: list[dict]) -> str:
    short = {"arc": lambda i: i["style"], "up-loop": lambda i: f"ul{i['n']}",
             "down-loop": lambda i: f"dl{i['n']}", "spike": lambda i: f"spike-{i['size']}",
             "hat": lambda i: "hat", "line": lambda i: i["size"] + (f"x{i['pieces']:d}"
                                                                   if i["pieces"] > 1 else ""),
             "moonwalk": lambda i: "moonwalk"}
    return "+".join(short[i["g"]](i) for i in items)


# ----------------------------------------------------------------------------------------
# Odd strokes with no label (robustness only)
# ----------------------------------------------------------------------------------------
def make_negative(rng: np.random.Generator, ranges: HandRanges, kind: str) -> Doodle:
    hand = sample_hand(rng, ranges)
    cx, cy = rng.uniform(300, 900), rng.uniform(80, 250)      # canonical (y up from ground)
    if kind in ("tap", "pen-still"):
        duration = rng.uniform(0.03, 0.12) if kind == "tap" else rng.uniform(0.6, 1.6)
        return _still(rng, hand, cx, cy, duration, kind)
    if kind == "scribble":
        u = np.linspace(0, 1, 3000)
        x = sum(rng.uniform(20, 120) * np.sin(2 * np.pi * (rng.uniform(1, 6) * u + rng.random()))
                for _ in range(3))
        y = sum(rng.uniform(20, 100) * np.sin(2 * np.pi * (rng.uniform(1, 6) * u + rng.random()))
                for _ in range(3))
        pts = np.column_stack([cx + x, cy + 120 + y])
    elif kind == "jiggle":
        u = np.linspace(0, 1, 400)
        pts = np.column_stack([cx + 2.5 * np.sin(2 * np.pi * 7 * u),
                               cy + 2 * np.sin(2 * np.pi * 5 * u)])
    elif kind == "zigzag":
        corners = np.column_stack([cx + rng.uniform(-200, 200, 9), cy + rng.uniform(-60, 300, 9)])
        pts = np.vstack([segment_line(a, b) for a, b in zip(corners[:-1], corners[1:])])
    else:                                                       # off-screen: wild sweep
        u = np.linspace(0, 1, 800)
        pts = np.column_stack([-150 + 1700 * u, 200 + 700 * np.sin(np.pi * u)])
    timed = traverse(rng, hand, pts, [], [], [])
    points = sample_device(rng, hand, timed, "right", 0.0)
    return Doodle(points, {"unlabelled": True, "scenario": kind}, hand, pts, [])


def _still(rng, hand, cx, cy, duration, kind) -> Doodle:
    X, Y = int(round(cx)), int(round(SCENE["ground_y"] - cy))
    if not hand.repeats_when_still:
        points = [[X, Y, 0.0]]
        if kind == "pen-still" and rng.random() < 0.5:
            points.append([X + 1, Y, round(duration, 3)])      # one nudge at the end
    else:
        n = max(1, int(duration * hand.rate_hz))
        points = [[X + int(round(rng.normal(0, 0.25))), Y + int(round(rng.normal(0, 0.25))),
                   round(k / hand.rate_hz, 3)] for k in range(n)]
    return Doodle(points, {"unlabelled": True, "scenario": kind}, hand,
                  np.array([[cx, cy]]), [])
