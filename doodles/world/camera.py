"""A perspective camera over the ground plane of the 3D mode (SPEC section 7; issue 6).

World units are METRES, right-handed, y UP; the ground is the plane y = 0. Screen points
are pixels with the origin at the top left, x right and y DOWN (as the drawing canvas).
The camera looks from `eye` at `target`; `up` picks the roll; `fov_y_deg` is the full
vertical field of view. No pygame here.

project(p) -> screen px; ray(sx, sy) -> (origin, unit direction) from the eye through the
image plane; ground_point(sx, sy) -> where that ray meets the ground. A ray that misses the
ground (at or above the horizon) is clamped to MAX_GROUND_DISTANCE metres from the eye,
measured along the ground, so every doodle point has somewhere to go.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from doodles.sketch.clock import DRAWING_RANGE_PX

MAX_GROUND_DISTANCE = 60.0        # metres, for rays at or above the horizon
# A camera's eye, target and up lie within this many metres of the origin (issue 13): the
# scene is ~10 m across, and 1e308 would overflow the view's arithmetic into "zero length".
CAMERA_RANGE_M = 1000.0
_MIN_DOWN = 1e-6


def _unit(v: np.ndarray) -> np.ndarray:
    n = float(np.linalg.norm(v))
    if n < 1e-12:
        raise ValueError("camera: zero-length vector")
    return v / n


def camera_usable(camera: Camera) -> bool:
    """Is this camera (one made at run time, say) within CAMERA_RANGE_M and not looking
    along its up vector? Session cameras are checked at load (Camera.from_json)."""
    points = (camera.eye, camera.target)
    if not all(np.isfinite(p).all() and float(np.linalg.norm(p)) <= CAMERA_RANGE_M
               for p in points):
        return False
    try:
        camera.basis()
    except ValueError:
        return False
    return True


@dataclass(frozen=True)
class Camera:
    eye: tuple[float, float, float] = (0.0, 2.5, 9.0)
    target: tuple[float, float, float] = (0.0, 0.6, 0.0)
    up: tuple[float, float, float] = (0.0, 1.0, 0.0)
    fov_y_deg: float = 40.0
    width: int = 1280
    height: int = 720

    @classmethod
    def from_json(cls, data: Mapping | None, width: int = 1280, height: int = 720) -> Camera:
        """A camera from a session's / scene's "camera" mapping (missing keys: defaults)."""
        data = dict(data or {})
        base = cls(width=width, height=height)
        cam = cls(eye=_vec(data.get("eye", base.eye), "eye"),
                  target=_vec(data.get("target", base.target), "target"),
                  up=_vec(data.get("up", base.up), "up"),
                  fov_y_deg=_number(data.get("fov_y_deg", base.fov_y_deg), "fov_y_deg",
                                    180.0, "degrees"),
                  width=width, height=height)
        if not 1.0 <= cam.fov_y_deg <= 170.0:
            raise ValueError("camera: fov_y_deg must be between 1 and 170")
        cam.basis()                       # refuses a degenerate eye/target/up
        return cam

    def to_json(self) -> dict:
        return {"eye": [round(v, 6) for v in self.eye],
                "target": [round(v, 6) for v in self.target],
                "up": [round(v, 6) for v in self.up], "fov_y_deg": round(self.fov_y_deg, 6)}

    # --- geometry -----------------------------------------------------------------------

    def basis(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(right, true up, forward) unit vectors of the view (read-only, made once)."""
        cached = self.__dict__.get("_basis")
        if cached is None:
            forward = _unit(np.subtract(self.target, self.eye, dtype=float))
            right = _unit(_cross(forward, np.asarray(self.up, dtype=float)))
            cached = (right, _cross(right, forward), forward)
            for v in cached:
                v.flags.writeable = False
            object.__setattr__(self, "_basis", cached)   # frozen: a cache, not a field
        return cached

    @property
    def focal_px(self) -> float:
        return (self.height / 2.0) / math.tan(math.radians(self.fov_y_deg) / 2.0)

    def project(self, point: Sequence[float]) -> tuple[float, float, float]:
        """World point -> (screen x, screen y, depth in metres along the view direction)."""
        right, up, forward = self.basis()
        rel = np.asarray(point, dtype=float) - np.asarray(self.eye, dtype=float)
        depth = float(rel @ forward)
        d = depth if abs(depth) > 1e-9 else 1e-9
        f = self.focal_px
        return (self.width / 2.0 + f * float(rel @ right) / d,
                self.height / 2.0 - f * float(rel @ up) / d, depth)

    def ray(self, sx: float, sy: float) -> tuple[np.ndarray, np.ndarray]:
        """The ray from the eye through screen point (sx, sy): (origin, unit direction)."""
        right, up, forward = self.basis()
        # a point beyond the drawing range (one a caller did not check) is taken at the
        # range's edge: the arithmetic below never overflows (issue 13)
        sx = min(max(float(sx), -DRAWING_RANGE_PX), DRAWING_RANGE_PX)
        sy = min(max(float(sy), -DRAWING_RANGE_PX), DRAWING_RANGE_PX)
        direction = (forward * self.focal_px + right * (sx - self.width / 2.0)
                     - up * (sy - self.height / 2.0))
        return np.asarray(self.eye, dtype=float), _unit(direction)

    def ground_point(self, sx: float, sy: float) -> np.ndarray:
        """Where the ray through (sx, sy) meets the ground y = 0 (clamped far away)."""
        origin, direction = self.ray(sx, sy)
        flat = np.array([direction[0], 0.0, direction[2]])
        flat_len = float(np.linalg.norm(flat))
        if direction[1] < -_MIN_DOWN:
            t = -origin[1] / direction[1]
            hit = origin + t * direction
            if flat_len < 1e-12 or math.hypot(hit[0] - origin[0], hit[2] - origin[2]) \
                    <= MAX_GROUND_DISTANCE:
                return np.array([hit[0], 0.0, hit[2]])
        if flat_len < 1e-12:
            return np.array([origin[0], 0.0, origin[2]])
        far = origin + flat / flat_len * MAX_GROUND_DISTANCE
        return np.array([far[0], 0.0, far[2]])


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]])


def _number(value, where: str, limit: float = CAMERA_RANGE_M, unit: str = "m") -> float:
    """A finite int or float (not true/false, not text) within ±limit."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"camera: {where} must be a number")
    try:
        number = float(value)
    except OverflowError:          # an integer with hundreds of digits
        raise ValueError(f"camera: {where} is too large") from None
    if not abs(number) <= limit:
        raise ValueError(f"camera: {where} is {number:g}, outside ±{limit:g} {unit}")
    return number


def _vec(value, where: str = "vector") -> tuple[float, float, float]:
    if not isinstance(value, (list, tuple)) or len(value) != 3:
        raise ValueError("camera: vectors are [x, y, z] finite numbers")
    return tuple(_number(v, f"{where}[{i}]") for i, v in enumerate(value))  # type: ignore
