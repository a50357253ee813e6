"""`main.py render` of a 3D session draws it in 3D, through the session's camera."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from doodles.io.session import load_session
from doodles.places import BUNDLED_SESSIONS
from doodles.render.gif import render_gif

ROOT = Path(__file__).resolve().parents[1]


def _frames(path: Path) -> list[np.ndarray]:
    im = Image.open(path)
    out = []
    for k in range(im.n_frames):
        im.seek(k)
        out.append(np.asarray(im.convert("RGB"), dtype=int))
    return out


@pytest.mark.slow    # with the long checks: a sibling runs in the default one
def test_a_3d_session_renders_in_3d(tmp_path):
    session = load_session(BUNDLED_SESSIONS / "demo3d.yaml")
    from doodles.io.character import read_character as load
    from doodles.services.scene import scene_for
    from doodles.world.camera import Camera
    from doodles.world.perform3d import simulate_3d
    scene = scene_for(session.level, session.character)
    camera = Camera.from_json(session.camera, scene.width, scene.height)
    expected = len(simulate_3d(session.strokes, load(session.character), scene, camera,
                               10).frames)
    out3d, out2d = tmp_path / "a3d.gif", tmp_path / "a2d.gif"
    assert render_gif(session, out3d, fps=10, size=(480, 270)) == expected
    render_gif(dataclasses.replace(session, mode="2d"), out2d, fps=10, size=(480, 270))
    three, two = _frames(out3d), _frames(out2d)
    assert len(three) == expected
    # the character moves: frames differ from one another
    assert np.abs(three[0] - three[len(three) // 2]).sum(axis=2).astype(bool).mean() > 0.002
    # and it is another picture than the 2D one (perspective ground, not the meadow)
    assert np.abs(three[0] - two[0]).sum(axis=2).astype(bool).mean() > 0.2
