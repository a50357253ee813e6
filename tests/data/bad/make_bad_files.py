"""Writes the broken and absurd files of tests/test_bad_input_table.py (issue 13, deliver 7).

Run it from anywhere (`python tests/data/bad/make_bad_files.py`); it rewrites sessions/,
levels/ and characters/ beside itself. Each file is small (well under 100 KB); the big
ones (a 100 MB YAML file, a million points) are made at test time. A file's comment here
says what it attacks. Levels and characters are found by plain name: the test copies them
into $MOTION_DOODLES_HOME/levels and .../characters, so their names avoid the shipped ones.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent
HEAD = ("format: motion-doodles-session\nversion: 1\nlevel: default\ncharacter: default\n"
        "mode: 2d\n")
ARC = [[200, 620, 0.0], [230, 590, 0.1], [260, 580, 0.2], [290, 590, 0.3], [320, 620, 0.4]]
BIG_5000 = "1" + "0" * 4999     # 10**4999: beyond Python's int-from-text limit (4300 digits)
CAMERA = {"eye": [0.0, 2.5, 9.0], "target": [0.0, 0.6, 0.0], "up": [0.0, 1.0, 0.0],
          "fov_y_deg": 40.0}


def session(strokes: object = None, **changes: object) -> dict:
    data = {"format": "motion-doodles-session", "version": 1, "level": "default",
            "character": "default", "mode": "2d", "strokes": [ARC] if strokes is None else strokes}
    data.update(changes)
    return {k: v for k, v in data.items() if v is not ...}


def edit(text: str, old: str, new: str) -> str:
    """text with old replaced by new; old must be there (so a file never silently stays good)."""
    assert old in text, f"{old!r} is not in the text"
    return text.replace(old, new)


def two_points_json() -> str:
    return json.dumps(session([[[200, 620, 0], [260, 580, 0.2]]]))


def dump(data: object) -> str:
    return yaml.safe_dump(data, default_flow_style=None, sort_keys=False, width=100)


def arc(x0: float = 200, t0: float = 0.0, dt: float = 0.1, scale: float = 1.0,
        height: float = 40) -> list:
    """A step-sized arc from x0 at time t0; scale stretches it sideways."""
    out = []
    for i, f in enumerate((0, 0.25, 0.5, 0.75, 1.0)):
        out.append([x0 + 120 * f * scale, 620 - height * (1 - (2 * f - 1) ** 2), t0 + i * dt])
    return out


def sessions() -> dict[str, str | bytes]:
    good = dump(session())
    files: dict[str, str | bytes] = {
        # controls: valid, odd but valid (README: not errors)
        "good.yaml": good,
        "one-point.yaml": dump(session([[[200, 620, 0]]])),
        "no-strokes.yaml": dump(session([])),
        "empty-stroke.yaml": dump(session([[]])),
        "pen-still.yaml": dump(session([[[300, 600, i * 0.01] for i in range(200)]])),
        "same-time.yaml": dump(session([[[200 + 10 * i, 620 - (i % 5) * 8, 0]
                                         for i in range(30)]])),
        "backwards-times.yaml": dump(session([[[p[0], p[1], 1 - p[2]] for p in ARC]])),
        "many-strokes.yaml": dump(session([[[200 + i % 800, 600, i * 0.01],
                                            [201 + i % 800, 601, i * 0.01 + 0.005]]
                                           for i in range(1500)])),
        # syntax, encoding, emptiness
        "truncated.yaml": good[: good.index("[260")] + "[26",
        "truncated.json": json.dumps(session())[:-25],
        "binary.yaml": bytes(range(256)) * 4 + b"\x00" * 64,
        "latin1.yaml": (edit(HEAD, "level: default", "level: caf\xe9") + "strokes: []\n"
                        ).encode("latin-1"),
        "utf16.json": json.dumps(session()).encode("utf-16"),
        "empty.yaml": b"",
        "empty.json": b"",
        "whitespace.yaml": "\n   \n\t\n",
        "comment-only.yaml": "# nothing here\n",
        "scalar.yaml": "42\n",
        "list.yaml": "[1, 2, 3]\n",
        "python-tag.yaml": "!!python/object/apply:os.system ['echo owned']\n",
        "python-tag-point.yaml": HEAD + "strokes: [[[!!python/object/apply:os.getpid [], 1, 0]]]\n",
        # deep nesting
        "deep.yaml": HEAD + "strokes: " + "[" * 20000 + "]" * 20000 + "\n",
        "deep-map.yaml": HEAD + "camera: " + "{a: " * 5000 + "1" + "}" * 5000 + "\nstrokes: []\n",
        "deep.json": json.dumps(session([]))[:-3] + "[" * 30000 + "]" * 30000 + "]}",
        "deep-point.yaml": HEAD + "strokes: [[[" + "[" * 300 + "1" + "]" * 300 + ", 2, 0]]]\n",
        # alias bombs: tiny files that expand into millions (or billions) of values
        "alias-bomb-points.yaml": HEAD + "p: &p [200, 620, 0]\ns: &s [" + ", ".join(["*p"] * 1000)
        + "]\nstrokes: [" + ", ".join(["*s"] * 3000) + "]\n",
        "alias-bomb-nested.yaml": HEAD + "".join(
            f"l{i}: &l{i} [" + ", ".join([f"*l{i - 1}"] * 10) + "]\n" for i in range(1, 10)
        ).replace("l1: &l1 [*l0", "l0: &l0 [200, 620, 0]\nl1: &l1 [*l0") + "strokes: *l9\n",
        "alias-bomb-extra.yaml": HEAD + "l0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n"
        + "".join(f"l{i}: &l{i} [" + ", ".join([f"*l{i - 1}"] * 10) + "]\n" for i in range(1, 10))
        + "notes: *l9\nstrokes: [[[200, 620, 0], [260, 580, 0.2], [320, 620, 0.4]]]\n",
        "recursive.yaml": HEAD + "strokes: &s [*s]\n",
        "recursive-extra.yaml": HEAD + "notes: &n [*n]\n"
        + "strokes: [[[200, 620, 0], [320, 620, 0.4]]]\n",
        # numbers: not finite, huge, tiny, too long to be a float
        "nan.yaml": HEAD + "strokes: [[[200, .nan, 0], [260, 580, 0.2]]]\n",
        "inf.yaml": HEAD + "strokes: [[[.inf, 620, 0], [260, 580, 0.2]]]\n",
        "neg-inf-time.yaml": HEAD + "strokes: [[[200, 620, -.Inf], [260, 580, 0.2]]]\n",
        "float-overflow.yaml": HEAD + "strokes: [[[1e999, 620, 0], [260, 580, 0.2]]]\n",
        "nan.json": edit(two_points_json(), "580", "NaN"),
        "infinity.json": edit(two_points_json(), "580", "-Infinity"),
        "float-overflow.json": edit(two_points_json(), "580", "1e999"),
        "x-1e308.yaml": dump(session([[[1e308, 620, 0], [-1e308, 580, 0.2], [1e308, 620, 0.4]]])),
        "x-1e308-arc.yaml": dump(session([[[p[0] * 1e305, p[1], p[2]] for p in ARC]])),
        "y-1e308.yaml": dump(session([[[200, 620, 0], [260, -1e308, 0.2], [320, 1e308, 0.4]]])),
        "max-float.yaml": dump(session([[[1.7976931348623157e308, 1.7976931348623157e308, 0],
                                         [-1.7976931348623157e308, 620, 0.2]]])),
        "tiny.yaml": dump(session([[[5e-324 * i, 5e-324 * (i % 2), 5e-324 * i]
                                    for i in range(20)]])),
        "tiny-times.yaml": dump(session([[[p[0], p[1], i * 5e-324] for i, p in enumerate(ARC)]])),
        "bigint-400.yaml": HEAD + f"strokes: [[[{10 ** 400}, 620, 0], [260, 580, 0.2]]]\n",
        "bigint-5000.yaml": HEAD + f"strokes: [[[{BIG_5000}, 620, 0], [260, 580, 0.2]]]\n",
        "bigint-5000.json": edit(two_points_json(), "580", BIG_5000),
        "bigint-version.yaml": edit(HEAD, "version: 1", f"version: {BIG_5000}")
        + "strokes: []\n",
        "far-point.yaml": dump(session([ARC + [[1e7, 620, 0.5], [1e7, -1e7, 0.6]]])),
        "far-point-1e12.yaml": dump(session([[[200, 620, 0], [1e12, 620, 0.1], [330, 620, 0.2]]])),
        # clocks: the work must follow the drawing, not the numbers in it
        "epoch.yaml": dump(session([[[p[0], p[1], 1.7e9 + p[2]] for p in arc()]
                                    + [[p[0], p[1], 1.7e9 + p[2]] for p in arc(320, 0.5)]])),
        "epoch-ms.yaml": dump(session([[[p[0], p[1], 1.7e12 + p[2] * 1000] for p in arc()]])),
        "times-1e300.yaml": dump(session([arc() + [[440, 620, 1e300]]])),
        "times-huge-steps.yaml": dump(session([[[p[0], p[1], i * 1e300] for i, p in
                                                enumerate(arc())]])),
        "times-negative-huge.yaml": dump(session([[[p[0], p[1], -1e300 + i] for i, p in
                                                   enumerate(arc())]])),
        "rest-hour.yaml": dump(session([arc() + [[320, 620, 3600.0]] + arc(320, 3600.1)])),
        "rest-month.yaml": dump(session([arc() + [[320, 620, 2.6e6]] + arc(320, 2.6e6 + 0.1)])),
        "strokes-a-day-apart.yaml": dump(session([arc(), arc(320, 86400.0)])),
        "tall-jump-5e9.yaml": dump(session([arc(height=5e9)])),
        "tall-jump-1e300.yaml": dump(session([arc(height=1e300)])),
        "wide-arc-1e9.yaml": dump(session([arc(scale=1e7)])),
        # wrong types
        "booleans.yaml": dump(session([[[True, False, 0], [260, 580, 0.2]]])),
        "bool-time.yaml": dump(session([[[200, 620, True], [260, 580, False]]])),
        "bool-version.yaml": dump(session(version=True)),
        "strings.yaml": dump(session([[["200", "620", "0"], [260, 580, 0.2]]])),
        "null-number.yaml": dump(session([[[None, 620, 0], [260, 580, 0.2]]])),
        "yes-no.yaml": HEAD + "strokes: [[[yes, no, 0], [260, 580, 0.2]]]\n",
        "version-string.yaml": dump(session(version="1")),
        "version-2.yaml": dump(session(version=2)),
        "format-wrong.yaml": dump(session(format="motion-doodles-character")),
        "missing-strokes.yaml": dump(session(strokes=...)),
        "strokes-dict.yaml": dump(session({"a": 1})),
        "strokes-string.yaml": dump(session("lots")),
        "stroke-string.yaml": dump(session(["abc"])),
        "point-dict.yaml": dump(session([[{"x": 1, "y": 2, "t": 0}]])),
        "point-short.yaml": dump(session([[[1, 2]]])),
        "point-long.yaml": dump(session([[[1, 2, 3, 4]]])),
        "level-number.yaml": dump(session(level=5)),
        "level-list.yaml": dump(session(level=["default"])),
        "character-null.yaml": dump(session(character=None)),
        "mode-4d.yaml": dump(session(mode="4d")),
        "mode-bool.yaml": dump(session(mode=True)),
        "date-time.yaml": HEAD + "strokes: [[[200, 620, 2024-01-01], [260, 580, 2024-01-02]]]\n",
        # names: unknown ones and paths
        "unknown-level.yaml": dump(session(level="no-such-level")),
        "unknown-character.yaml": dump(session(character="no-such-character")),
        "path-level.yaml": dump(session(level="../../../../etc/passwd")),
        "path-character.yaml": dump(session(character="/etc/passwd")),
        "path-level-home.yaml": dump(session(level="~/levels/default")),
        "name-too-long.yaml": dump(session(level="a" * 5000)),
        # 3D: a default camera (valid), absurd points, absurd cameras
        "3d-default-camera.yaml": dump(session(mode="3d")),
        "3d-good-camera.yaml": dump(session(mode="3d", camera=CAMERA)),
        "3d-1e308.yaml": dump(session([[[1e308, 620, 0], [-1e308, 580, 0.2], [1e308, 620, 0.4]]],
                                      mode="3d", camera=CAMERA)),
        "3d-y-1e308.yaml": dump(session([[[200, 1e308, 0], [260, -1e308, 0.2]]], mode="3d",
                                        camera=CAMERA)),
        "3d-epoch.yaml": dump(session([[[p[0], p[1] + 60, 1.7e9 + p[2]] for p in arc()]],
                                      mode="3d", camera=CAMERA)),
        "3d-rest-month.yaml": dump(session([arc() + [[320, 660, 2.6e6]] + arc(320, 2.6e6 + 0.1)],
                                           mode="3d", camera=CAMERA)),
        "camera-eye-1e308.yaml": dump(session(mode="3d", camera={**CAMERA,
                                                                 "eye": [0, 1e308, 1e308]})),
        "camera-target-1e300.yaml": dump(session(mode="3d", camera={**CAMERA,
                                                                    "target": [1e300, 0, -1e300]})),
        "camera-tiny.yaml": dump(session(mode="3d", camera={**CAMERA, "eye": [0, 5e-324, 5e-324],
                                                            "target": [0, 0, 0]})),
        "camera-fov-0.yaml": dump(session(mode="3d", camera={**CAMERA, "fov_y_deg": 0})),
        "camera-fov-1e308.yaml": dump(session(mode="3d", camera={**CAMERA, "fov_y_deg": 1e308})),
        "camera-fov-bool.yaml": dump(session(mode="3d", camera={**CAMERA, "fov_y_deg": True})),
        "camera-fov-string.yaml": dump(session(mode="3d", camera={**CAMERA, "fov_y_deg": "40"})),
        "camera-nan.yaml": edit(HEAD, "2d", "3d")
        + "camera: {eye: [.nan, 2.5, 9], target: [0, 0.6, 0], up: [0, 1, 0], fov_y_deg: 40}\n"
        + "strokes: [[[200, 620, 0], [260, 580, 0.2], [320, 620, 0.4]]]\n",
        "camera-eye-is-target.yaml": dump(session(mode="3d", camera={**CAMERA,
                                                                     "target": [0.0, 2.5, 9.0]})),
        "camera-up-along-view.yaml": dump(session(mode="3d", camera={**CAMERA, "eye": [0, 9, 0],
                                                                     "target": [0, 0, 0],
                                                                     "up": [0, 1, 0]})),
        "camera-up-zero.yaml": dump(session(mode="3d", camera={**CAMERA, "up": [0, 0, 0]})),
        "camera-looking-up.yaml": dump(session(mode="3d", camera={**CAMERA, "eye": [0, 1, 9],
                                                                  "target": [0, 50, 0]})),
        "camera-underground.yaml": dump(session(mode="3d", camera={**CAMERA,
                                                                   "eye": [0, -5, 9]})),
        "camera-short.yaml": dump(session(mode="3d", camera={**CAMERA, "eye": [1, 2]})),
        "camera-strings.yaml": dump(session(mode="3d", camera={**CAMERA,
                                                               "eye": ["0", "2.5", "9"]})),
        "camera-string.yaml": dump(session(mode="3d", camera="front")),
        "camera-bigint.yaml": edit(HEAD, "2d", "3d")
        + f"camera: {{eye: [0, {10 ** 400}, 9], target: [0, 0.6, 0]}}\n"
        + "strokes: [[[200, 620, 0], [260, 580, 0.2], [320, 620, 0.4]]]\n",
    }
    return files


def level(**changes: object) -> dict:
    data = {"name": "Bad", "width": 1280, "height": 720, "sky": [236, 244, 252],
            "ground_colour": [120, 170, 90], "ground": [[0, 620], [1280, 620]], "start_x": 200,
            "props": [{"kind": "tree", "x": 60}], "goal": {"kind": "reach", "x": 1100}}
    data.update(changes)
    return {k: v for k, v in data.items() if v is not ...}


LEVEL_TEXT = dump(level())


def levels() -> dict[str, str | bytes]:
    return {
        "bad-huge-box.yaml": dump(level(props=[{"kind": "box", "x": 640, "width": 1e9,
                                                "height": 1e9}])),
        "bad-box-1e308.yaml": dump(level(props=[{"kind": "box", "x": 640, "width": 100,
                                                 "height": 1e308}])),
        "bad-tree-huge.yaml": dump(level(props=[{"kind": "tree", "x": 640, "size": 1e9}])),
        "bad-cloud-far.yaml": dump(level(props=[{"kind": "cloud", "x": 640, "y": -1e308}])),
        "bad-many-props.yaml": dump(level(props=[{"kind": "cloud", "x": i % 1280, "y": 200}
                                                 for i in range(2000)])),
        "bad-ground-1e308.yaml": dump(level(ground=[[0, 620], [1e308, 620]])),
        "bad-ground-y-1e308.yaml": dump(level(ground=[[0, 620], [600, -1e308], [1280, 620]])),
        "bad-ground-nan.yaml": edit(LEVEL_TEXT, "- [0, 620]", "- [0, .nan]"),
        "bad-ground-one-point.yaml": dump(level(ground=[[0, 620]])),
        "bad-ground-strings.yaml": dump(level(ground=[["0", "620"], ["1280", "620"]])),
        "bad-width-1e9.yaml": dump(level(width=1_000_000_000, height=1_000_000_000)),
        "bad-width-string.yaml": dump(level(width="1280")),
        "bad-width-bool.yaml": dump(level(width=True)),
        "bad-width-float.yaml": dump(level(width=1e308)),
        "bad-height-bigint.yaml": edit(LEVEL_TEXT, "height: 720", f"height: {10 ** 400}"),
        "bad-height-5000.yaml": edit(LEVEL_TEXT, "height: 720", f"height: {BIG_5000}"),
        "bad-start-tiny.yaml": dump(level(start_x=5e-324)),
        "bad-start-inf.yaml": edit(LEVEL_TEXT, "start_x: 200", "start_x: .inf"),
        "bad-sky-string.yaml": dump(level(sky="blue")),
        "bad-colour-range.yaml": dump(level(ground_colour=[300, -1, 1e308])),
        "bad-goal-nan.yaml": edit(LEVEL_TEXT, "x: 1100", "x: .nan"),
        "bad-props-string.yaml": dump(level(props="trees")),
        "bad-level-truncated.yaml": LEVEL_TEXT[: LEVEL_TEXT.index("ground:") + 14],
        "bad-level-binary.yaml": bytes(range(256)),
        "bad-level-empty.yaml": b"",
        "bad-level-list.yaml": "[1, 2]\n",
        "bad-level-deep.yaml": "ground: " + "[" * 20000 + "]" * 20000 + "\n",
        "bad-level-alias.yaml": "l0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n"
        + "".join(f"l{i}: &l{i} [" + ", ".join([f"*l{i - 1}"] * 10) + "]\n" for i in range(1, 10))
        + edit(LEVEL_TEXT, "goal:", "notes: *l9\ngoal:"),
        "bad-level-alias-ground.yaml": "p: &p [0, 620]\n"
        + edit(LEVEL_TEXT, "ground:\n- [0, 620]\n- [1280, 620]",
               "ground: [" + ", ".join(["*p"] * 3000) + ", [1280, 620]]"),
    }


def character() -> dict:
    return yaml.safe_load((HERE.parents[2] / "doodles/data/characters/default.yaml")
                          .read_text(encoding="utf-8"))


def char_with(path: str, value: object) -> str:
    data = character()
    node = data
    *parents, last = path.split(".")
    for key in parents:
        node = node[key]
    if value is ...:
        node.pop(last)
    else:
        node[last] = value
    return dump(data)


def characters() -> dict[str, str | bytes]:
    text = dump(character())
    return {
        "bad-wide-line.yaml": char_with("drawing.width_px", 1e9),
        "bad-wide-line-1e308.yaml": char_with("drawing.width_px", 1e308),
        "bad-colour-string.yaml": char_with("drawing.colour", "red"),
        "bad-colour-short.yaml": char_with("drawing.colour", [1, 2]),
        "bad-colour-range.yaml": char_with("drawing.far_colour", [1e9, -5, 256]),
        "bad-head-ratio-huge.yaml": char_with("drawing.head_radius_ratio", 1e9),
        "bad-head-ratio-string.yaml": char_with("drawing.head_radius_ratio", "big"),
        "bad-drawing-list.yaml": char_with("drawing", [1, 2, 3]),
        "bad-strokes-far.yaml": char_with("drawing.strokes", {"head": [[[0, 0], [1e9, 1e9]]]}),
        "bad-strokes-nan.yaml": edit(text, "head_radius_ratio: 0.42",
                                             "head_radius_ratio: 0.42, strokes: {head: "
                                             "[[[0, .nan], [1, 0]]]}"),
        "bad-thigh-1e308.yaml": char_with("links.thigh", 1e308),
        "bad-thigh-1e9.yaml": char_with("links.thigh", 1e9),
        "bad-thigh-zero.yaml": char_with("links.thigh", 0),
        "bad-thigh-negative.yaml": char_with("links.thigh", -56),
        "bad-thigh-tiny.yaml": char_with("links.thigh", 5e-324),
        "bad-thigh-nan.yaml": edit(text, "thigh: 56", "thigh: .nan"),
        "bad-thigh-string.yaml": char_with("links.thigh", "56"),
        "bad-thigh-bool.yaml": char_with("links.thigh", True),
        "bad-thigh-bigint.yaml": edit(text, "thigh: 56", f"thigh: {10 ** 400}"),
        "bad-thigh-missing.yaml": char_with("links.thigh", ...),
        "bad-masses-zero.yaml": char_with("masses", {k: 0 for k in character()["masses"]}),
        "bad-mass-huge.yaml": char_with("masses.head", 1e308),
        "bad-char-truncated.yaml": text[: text.index("masses:") + 20],
        "bad-char-binary.yaml": bytes(range(256)),
        "bad-char-empty.yaml": b"",
        "bad-char-deep.yaml": "links: " + "{a: " * 5000 + "1" + "}" * 5000 + "\n",
    }


def write_all() -> None:
    for folder, files in (("sessions", sessions()), ("levels", levels()),
                          ("characters", characters())):
        target = HERE / folder
        shutil.rmtree(target, ignore_errors=True)
        target.mkdir()
        for name, content in files.items():
            path = target / name
            if isinstance(content, bytes):
                path.write_bytes(content)
            else:
                path.write_text(content, encoding="utf-8")
            assert path.stat().st_size < 100_000, name


if __name__ == "__main__":
    write_all()
