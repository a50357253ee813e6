"""The program as a user installs it: `pip install .` (not editable) into a fresh virtual
environment, then `motion-doodles` from an empty folder (issue 13, Deliver 5).

Slow (a venv and a pip install: ~30 s with a warm pip cache), so `.ci/run` runs it with
`python -m pytest -m slow`. It proves the wheel carries its data (settings, controllers,
levels, characters, demo sessions) and writes the child's files only into the user folder.
"""

from __future__ import annotations

import os
import subprocess
import venv
from pathlib import Path

import pytest
from conftest import REPO_ROOT

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def installed(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A fresh venv with the checkout installed from a copy of the source: its bin folder."""
    env_dir = tmp_path_factory.mktemp("venv")
    venv.create(env_dir, with_pip=True)
    python = env_dir / ("Scripts" if os.name == "nt" else "bin") / "python"
    done = subprocess.run([str(python), "-m", "pip", "install", "-q", str(REPO_ROOT)],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    return python.parent


def run_installed(bin_dir: Path, cwd: Path, home: Path, *args: str) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH",)}
    env.update(MOTION_DOODLES_HOME=str(home), SDL_VIDEODRIVER="dummy", SDL_AUDIODRIVER="dummy")
    env.pop("PYGAME_HIDE_SUPPORT_PROMPT", None)     # the program itself must keep stdout clean
    return subprocess.run([str(bin_dir / "motion-doodles"), *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=300)


def test_installed_wheel_renders_a_bundled_session_from_an_empty_folder(
        installed: Path, tmp_path: Path) -> None:
    from PIL import Image
    empty, home = tmp_path / "empty", tmp_path / "home"
    empty.mkdir()
    done = run_installed(installed, empty, home, "render", "demo", "--out", "demo.gif")
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()          # the one result line: no pygame banner
    assert len(lines) == 1 and lines[0].startswith("wrote demo.gif"), done.stdout
    with Image.open(empty / "demo.gif") as gif:
        assert gif.n_frames > 50
    assert sorted(p.name for p in empty.iterdir()) == ["demo.gif"]     # no temp files left


def test_installed_wheel_reads_its_own_data_not_the_checkout(installed: Path,
                                                             tmp_path: Path) -> None:
    python = installed / "python"
    code = ("import doodles, doodles.places as p, doodles.config as c; "
            "print(doodles.__file__); print(c.default_config().app.window_width_px); "
            "print(sorted(x.stem for x in p.BUNDLED_LEVELS.glob('*.yaml')))")
    done = subprocess.run([str(python), "-c", code], cwd=tmp_path, capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    location, width, levels = done.stdout.splitlines()
    assert str(REPO_ROOT) not in location and "site-packages" in location
    assert int(width) > 0 and "'default'" in levels
    scene = run_installed(installed, tmp_path, tmp_path / "home", "scene", "--json")
    assert scene.returncode == 0 and '"ground_y"' in scene.stdout, scene.stderr


def test_installed_wheel_saves_a_drawn_character_in_the_user_folder(installed: Path,
                                                                    tmp_path: Path) -> None:
    home = tmp_path / "home"
    drawing = REPO_ROOT / "doodles" / "data" / "sessions" / "characters" / "bobble-drawing.yaml"
    done = run_installed(installed, tmp_path, home, "character", "new", str(drawing),
                         "--name", "mine")
    assert done.returncode == 0, done.stderr
    assert (home / "characters" / "mine.yaml").is_file()
    site = subprocess.run([str(installed / "python"), "-c",
                           "import doodles.places as p; print(p.BUNDLED_CHARACTERS)"],
                          capture_output=True, text=True, timeout=60).stdout.strip()
    assert not (Path(site) / "mine.yaml").exists()
    again = run_installed(installed, tmp_path, home, "character", "new", str(drawing),
                          "--name", "bobble")       # a shipped name is never replaced
    assert again.returncode == 2 and len(again.stderr.splitlines()) == 1
