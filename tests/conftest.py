"""Test set-up: no window and no sound device, and the repository importable.

SDL reads these variables when pygame initialises, so they are set here, before any test
module imports pygame (STYLE: tests run headless).
"""

from __future__ import annotations

import atexit
import os
import shutil
import sys
import tempfile
from pathlib import Path

os.environ["SDL_VIDEODRIVER"] = "dummy"
os.environ["SDL_AUDIODRIVER"] = "dummy"
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
# The child's files (doodles/places.py) go to a folder of the test run's own, never to the
# real home: subprocesses inherit it too.
TEST_HOME = tempfile.mkdtemp(prefix="doodles-test-home-")
os.environ["MOTION_DOODLES_HOME"] = TEST_HOME
atexit.register(shutil.rmtree, TEST_HOME, True)

REPO_ROOT = Path(__file__).resolve().parent.parent
if str(REPO_ROOT) not in sys.path:
    sys.path.insert(0, str(REPO_ROOT))


import pytest  # noqa: E402

# The performances tests share (tests/synth_helpers.performed): one folder for the whole run,
# made by the first process (pytest-xdist's workers inherit it from the controller), removed
# by it at the end.
PERFORMED_ENV = "DOODLES_TEST_PERFORMED_DIR"
# The processes this run starts (pytest-xdist's workers, every `python main.py ...` child of
# test_cli, test_bad_input_table and the others) compile the checkout's modules once, into a
# folder of the run's (PYTHONPYCACHEPREFIX, removed at the end), and read them back after:
# with PYTHONDONTWRITEBYTECODE=1 (.ci/run sets it: nothing written into the checkout) each
# child compiled all of doodles from source, ~0.25 s of the CPU test_bad_input_table bounds
# per command (0.6 s of imports, 0.37 s read back), which no user's run pays twice.
# Nothing is written into the checkout either way; a prefix of the caller's own is kept.
# The folder is the checkout's own and outlives the run (as a checkout's __pycache__ does):
# both workers compiled all of doodles and rewrote every test module's asserts afresh in
# each run, 11.5 s of CPU to collect in one process against 3.8 s with the folder kept
# (issue 11: the default run under 90 s). Python and pytest check each compiled file
# against its source's mtime and size, so an edited module is compiled again.
PYCACHE_ENV = "PYTHONPYCACHEPREFIX"


def _kept_pycache() -> str | None:
    """This checkout's bytecode folder in the temp dir (made for this user only), or None
    where it cannot be had as ours (then the run makes one of its own)."""
    import hashlib
    if not hasattr(os, "getuid"):
        return None
    key = hashlib.sha256(str(REPO_ROOT).encode()).hexdigest()[:16]
    folder = Path(tempfile.gettempdir()) / f"doodles-test-pycache-{os.getuid()}-{key}"
    try:
        folder.mkdir(mode=0o700, exist_ok=True)
        st = folder.lstat()
    except OSError:
        return None
    if folder.is_symlink() or st.st_uid != os.getuid() or st.st_mode & 0o077:
        return None                  # not ours alone: never read bytecode others can write
    return str(folder)


def pytest_configure(config: pytest.Config) -> None:
    if not os.environ.get(PERFORMED_ENV):
        folder = tempfile.mkdtemp(prefix="doodles-test-performed-")
        os.environ[PERFORMED_ENV] = folder
        config.stash[_MADE_PERFORMED] = folder
        if not os.environ.get(PYCACHE_ENV):
            kept = _kept_pycache()
            cache = kept or tempfile.mkdtemp(prefix="doodles-test-pycache-")
            config.stash[_MADE_PYCACHE] = (None if kept else cache,
                                           os.environ.pop("PYTHONDONTWRITEBYTECODE", None))
            os.environ[PYCACHE_ENV] = cache


def pytest_unconfigure(config: pytest.Config) -> None:
    folder = config.stash.get(_MADE_PERFORMED, None)
    if folder is not None:
        shutil.rmtree(folder, True)
        os.environ.pop(PERFORMED_ENV, None)
    made = config.stash.get(_MADE_PYCACHE, None)
    if made is not None:
        if made[0] is not None:            # (the checkout's kept folder stays)
            shutil.rmtree(made[0], True)
        os.environ.pop(PYCACHE_ENV, None)
        if made[1] is not None:
            os.environ["PYTHONDONTWRITEBYTECODE"] = made[1]


_MADE_PERFORMED = pytest.StashKey[str]()
_MADE_PYCACHE = pytest.StashKey[tuple]()


@pytest.hookimpl(tryfirst=True)
def pytest_cmdline_main(config: pytest.Config) -> None:
    """The whole run (`python -m pytest`, no files named) uses every core: pytest-xdist,
    one test file per worker (module fixtures and the order within a file hold). Named
    files (`python -m pytest tests/test_x.py`) stay in one process, as does `-n 0`,
    `-p no:xdist`, `--pdb` and --collect-only."""
    if (config.pluginmanager.hasplugin("xdist") and not hasattr(config, "workerinput")
            and "PYTEST_XDIST_WORKER" not in os.environ
            and config.args_source == pytest.Config.ArgsSource.TESTPATHS
            and config.getoption("numprocesses", None) is None
            and not config.getoption("collectonly") and not config.getoption("usepdb")):
        config.option.numprocesses = "auto"
        config.option.dist = "loadfile"


@pytest.fixture
def app(tmp_path):
    """A headless app on a virtual clock, saving into tmp_path (tests/app_helpers.py);
    a test module may define its own."""
    from app_helpers import make_app
    app = make_app(tmp_path)
    yield app
    app.close()


def good_session_data(**changes: object) -> dict:
    """A small valid session (one step-sized arc), with some keys changed or removed.

    A change to None removes the key.
    """
    data = {"format": "motion-doodles-session", "version": 1, "level": "default",
            "character": "default", "mode": "2d",
            "strokes": [[[200, 620, 0.0], [230, 590, 0.1], [260, 580, 0.2], [290, 590, 0.3],
                         [320, 620, 0.4]]]}
    for key, value in changes.items():
        if value is None:
            data.pop(key, None)
        else:
            data[key] = value
    return data
