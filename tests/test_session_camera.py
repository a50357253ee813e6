"""A 3D session's camera is checked when the file is read: one line naming the file."""

from __future__ import annotations

import pytest
import yaml
from conftest import good_session_data

from doodles.errors import DataError
from doodles.io.session import load_session


@pytest.mark.parametrize("camera,problem", [
    ({"eye": [0, 1, 0], "target": [0, 1, 0]}, "camera"),
    ({"eye": [0, "x", 0]}, "camera"),
    ({"fov_y_deg": 400}, "fov_y_deg"),
])
def test_a_bad_camera_is_a_one_line_data_error(tmp_path, camera, problem):
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(good_session_data(mode="3d", camera=camera)))
    with pytest.raises(DataError) as caught:
        load_session(str(path))
    message = str(caught.value)
    assert message.startswith(f"{path}: ") and problem in message and "\n" not in message


def test_a_good_camera_loads(tmp_path):
    path = tmp_path / "good.yaml"
    camera = {"eye": [0, 2.5, 9], "target": [0, 0.6, 0], "up": [0, 1, 0], "fov_y_deg": 40}
    path.write_text(yaml.safe_dump(good_session_data(mode="3d", camera=camera)))
    assert load_session(str(path)).camera == camera
