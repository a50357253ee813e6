"""keyed_between's clamp is np.clip's, bit for bit (issue 11: written without np.clip's
Python wrappers for speed, it must not change one pose: signed zeros, NaN and inf too)."""

from __future__ import annotations

import itertools

import numpy as np

from doodles.motion.synth.interp import catmull_rom, keyed_between

VALUES = (-0.0, 0.0, 1.0, -1.0, 0.5, 2.0, np.nan, np.inf, -np.inf)


def test_keyed_between_clamps_exactly_as_np_clip():
    for p1, p2, key in itertools.product(VALUES, repeat=3):
        for n in (1, 18):                       # one number, and a pose's worth
            a, b = np.full(n, p1), np.full(n, p2)
            p0 = p3 = np.full(n, key)             # a neighbour that puts the spline at `key`
            with np.errstate(invalid="ignore"):     # (inf - inf in the spline: NaN)
                raw = catmull_rom(p0, a, b, p3, 0.0)
                got = keyed_between(p0, a, b, p3, 0.0)
                want = np.clip(raw, np.minimum(a, b), np.maximum(a, b))
            assert got.tobytes() == want.tobytes(), (p1, p2, key, got, want)


def test_keyed_between_on_random_poses_is_np_clip():
    rng = np.random.default_rng(11)
    for _ in range(200):
        p0, p1, p2, p3 = (rng.normal(0, 90, 18) for _ in range(4))
        for s in (0.0, 0.3, 1.0, rng.uniform(0, 1, 18)):
            want = np.clip(catmull_rom(p0, p1, p2, p3, s), np.minimum(p1, p2),
                           np.maximum(p1, p2))
            assert keyed_between(p0, p1, p2, p3, s).tobytes() == want.tobytes()
