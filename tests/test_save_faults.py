"""kill -9 during saves (issue 13): the file is always one whole version, never torn, and
the temporary files a kill leaves are ours and are cleaned (bench/faults.py, fewer kills).

The bench kills at random moments 100 times per writer and also fills a tmpfs and makes it
read-only (as root); here a few kills of each in-process writer, and one kill made
certainly mid-write, keep the promise guarded in the default run.
"""

from __future__ import annotations

import importlib.util
import random
import sys

import pytest
from conftest import REPO_ROOT

from doodles.io.atomic import TEMP_SUFFIX, clean_stale_temps


def load_faults():
    spec = importlib.util.spec_from_file_location("bench_faults",
                                                  REPO_ROOT / "bench" / "faults.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module       # dataclasses look their module up by name
    spec.loader.exec_module(module)
    return module


faults = load_faults()


@pytest.mark.slow   # ~3 s each (process starts); the mid-write kill below stays in the default run
@pytest.mark.parametrize("kind", ["session", "autosave"])
def test_random_kills_leave_one_whole_version(kind: str, tmp_path) -> None:
    stats = faults.kill_writer(kind, tmp_path, kills=5, rng=random.Random(13), max_delay_s=0.25)
    assert stats.torn == []
    assert stats.whole == stats.kills == 5
    assert stats.temps_kept == 0, "clean_stale_temps left a dead writer's temporary file"


def test_kill_mid_write_keeps_the_old_file_and_its_temp_is_cleaned(tmp_path) -> None:
    target = tmp_path / "a.yaml"
    faults.save_session(faults.version_session(3), target)
    old = target.read_bytes()
    left = faults.kill_inside_write(target)
    assert target.read_bytes() == old, "the old version survives a kill mid-write"
    assert faults.version_of(target) == 3
    assert len(left) == 1 and left[0].startswith(".a.yaml.") and TEMP_SUFFIX in left[0]
    assert clean_stale_temps(tmp_path) == 1
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.yaml"]
