"""Motion Doodles: the command line, and the one place that wires the parts together.

`motion-doodles` when installed (pyproject's [project.scripts]), `python main.py` from a
checkout; the commands (shown as main.py):

    python main.py                      open the app (a demo plays until someone draws)
    python main.py play FILE [--headless] [--uncapped]
                                        replay a session in the app; headless: frame times
    python main.py scene [--json]       the scene's size, ground and thresholds
    python main.py analyze FILE...      tokens, gestures and motions of session files
    python main.py simulate FILE        the character's frames, as JSON
    python main.py render FILE --out anim.gif
    python main.py export FILE --out NAME.gif|NAME.mp4|NAME.bvh [--fps N] [--size WxH]
                          [--skeleton mixamo|native]
    python main.py character new STROKES_FILE --name NAME   a character from seven strokes

A bad input file is one line on stderr, "FILE: problem", and exit status 2; the other
files of the same call are still processed. So is a bad argument (argparse's usage and
error lines become one), a broken level or character a session names, and an output that
cannot be written; anything else is still one line ("internal error"), never a traceback.
Nothing here runs at import.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Callable, Sequence
from typing import Any

from doodles import pipeline
from doodles.config import Config, default_config
from doodles.errors import DataError
from doodles.io.atomic import WriteProblem
from doodles.io.level import load_level
from doodles.io.names import PLAIN_NAME
from doodles.io.session import Session, load_session
from doodles.places import BUNDLED_SESSIONS
from doodles.services.scene import scene_for

EXIT_OK = 0
EXIT_BAD_INPUT = 2
EXIT_INTERRUPTED = 130


class Problem(Exception):
    """One line for stderr; the command goes on with the next file and exits 2."""


def main(argv: Sequence[str] | None = None) -> int:
    # before anything imports pygame, in every command: stdout is for the result alone
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    try:
        args = build_parser().parse_args(argv)
    except UsageError as exc:
        return fail(str(exc))
    try:
        return args.run(args)
    except BrokenPipeError:          # `python main.py analyze ... | head`
        sys.stderr.close()
        return EXIT_OK
    except KeyboardInterrupt:
        fail("interrupted")
        return EXIT_INTERRUPTED
    except DataError as exc:         # a broken data file met anywhere: one line, exit 2
        return fail(str(exc))
    except Exception as exc:  # noqa: BLE001 - a bug must still be one line, not a trace
        return fail(internal_error(getattr(args, "file", args.run.__name__), exc))


class UsageError(Exception):
    """A bad command line, in one line: "main.py render: --fps: ... (see --help)"."""


class OneLineParser(argparse.ArgumentParser):
    """argparse, but a usage error is one line on stderr and exit 2, like a bad file."""

    def error(self, message: str):
        raise UsageError(f"{self.prog}: {message} (see {self.prog} --help)")


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineParser(
        description="Motion Doodles: draw a doodle, the character moves.")
    parser.set_defaults(run=run_app)
    sub = parser.add_subparsers(title="commands", metavar="COMMAND")

    scene = sub.add_parser("scene", help="print a level's size, ground and thresholds")
    scene.add_argument("--level", default="default", help="level name (levels/NAME.yaml)")
    scene.add_argument("--character", default="default",
                       help="character name (characters/NAME.yaml)")
    scene.add_argument("--json", action="store_true", help="print one JSON object")
    scene.set_defaults(run=cmd_scene)

    analyze = sub.add_parser("analyze", help="tokens, gestures and motions of session files")
    analyze.add_argument("files", nargs="+", metavar="FILE", help="session files")
    analyze.add_argument("--json", action="store_true", help="one JSON object per line")
    analyze.set_defaults(run=cmd_analyze)

    simulate = sub.add_parser("simulate", help="the character's frames for a session")
    simulate.add_argument("file", metavar="FILE", help="a session file")
    simulate.add_argument("--fps", type=positive_int, default=60, help="frames per second")
    simulate.add_argument("--json", action="store_true", help="print one JSON object")
    simulate.set_defaults(run=cmd_simulate)

    play = sub.add_parser("play", help="replay a session's strokes in the app")
    play.add_argument("file", metavar="FILE", help="a session file")
    play.add_argument("--headless", action="store_true",
                      help="no window; print {frames, frame_ms_p50, frame_ms_p99} as JSON")
    play.add_argument("--uncapped", action="store_true",
                      help="as fast as possible (simulated clock), not in real time")
    play.set_defaults(run=cmd_play)

    render = sub.add_parser("render", help="write an animated GIF of a session")
    render.add_argument("file", metavar="FILE", help="a session file")
    render.add_argument("--out", required=True, help="NAME.gif, the GIF to write")
    render.add_argument("--fps", type=positive_int, default=25,
                        help="frames per second: 10, 20 or 25 (a GIF's delays are 1/100 s)")
    render.add_argument("--size", type=size_arg, default=(960, 540), help="WIDTHxHEIGHT")
    render.set_defaults(run=cmd_render)

    export = sub.add_parser("export", help="write a session as a GIF, an MP4 or a BVH file")
    export.add_argument("file", metavar="FILE", help="a session file")
    export.add_argument("--out", required=True,
                        help="NAME.gif, NAME.mp4 or NAME.bvh: the suffix picks the format")
    export.add_argument("--fps", type=positive_int, default=None,
                        help="frames per second (GIF: 10, 20 or 25, default 25; MP4 and BVH: "
                             "default 30)")
    export.add_argument("--size", type=size_arg, default=(960, 540),
                        help="WIDTHxHEIGHT of a GIF or MP4")
    export.add_argument("--skeleton", choices=("mixamo", "native"), default="mixamo",
                        help="BVH joint names: mixamo (default; Mixamo/HumanIK names, T-pose "
                             "frame 0, Y up, facing +Z, cm) or native (our 16 links, 2D only)")
    export.set_defaults(run=cmd_export)

    character = sub.add_parser("character", help="characters drawn in seven strokes")
    character_sub = character.add_subparsers(title="character commands", metavar="ACTION",
                                             required=True)
    new = character_sub.add_parser("new", help="build characters/NAME.yaml from a drawing")
    new.add_argument("file", metavar="STROKES_FILE",
                     help="a session file whose strokes are the seven parts")
    new.add_argument("--name", required=True, help="the new character's plain name")
    new.add_argument("--replace", action="store_true",
                     help="replace a drawn character of that name (never a shipped one)")
    new.set_defaults(run=cmd_character_new)
    return parser


def positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if not 1 <= value <= 1000:
        raise argparse.ArgumentTypeError(f"{value} must be between 1 and 1000")
    return value


def size_arg(text: str) -> tuple[int, int]:
    parts = text.lower().split("x")
    if len(parts) != 2 or not all(p.isdigit() for p in parts):
        raise argparse.ArgumentTypeError(f"{text!r} is not WIDTHxHEIGHT, e.g. 960x540")
    width, height = int(parts[0]), int(parts[1])
    if not (16 <= width <= 4096 and 16 <= height <= 4096):
        raise argparse.ArgumentTypeError(f"{text!r}: each side must be 16 to 4096 pixels")
    return width, height


# --- the app --------------------------------------------------------------------------

def run_app(args: argparse.Namespace) -> int:
    """Open the drawing window (a demo plays until someone draws)."""
    from doodles.app.run import run_window
    return run_window(default_config())


def cmd_play(args: argparse.Namespace) -> int:
    """Replay a session's strokes with their timing, in the window or headless."""
    config = default_config()
    try:
        session = read_session(args.file)
        check_session_data(args.file, session, config)
    except Problem as exc:
        return fail(str(exc))
    from doodles.app.run import run_play
    return run_play(config, session, headless=args.headless, uncapped=args.uncapped)


# --- scene ----------------------------------------------------------------------------

def cmd_scene(args: argparse.Namespace) -> int:
    try:
        scene = scene_for(args.level, args.character, default_config())
        title = load_level(args.level).name
    except DataError as exc:       # a bad --level/--character name, or a broken data file
        flag = {"level": "--level", "character": "--character"}.get(exc.path)
        return fail(f"{flag}: {exc.problem}" if flag else str(exc))
    info = scene.to_json()
    try:            # Infinity or NaN is not JSON: a value out of range, never printed
        json.dumps(info, allow_nan=False)
    except ValueError:
        return fail(f"--level {args.level}, --character {args.character}: the scene has a "
                    "number that is not finite (a value in the level or character is out "
                    "of range)")
    if args.json:   # the 3D mode's default camera too (world metres, y up; issue 6)
        from doodles.world.camera import Camera
        camera = Camera(width=scene.width, height=scene.height).to_json()
        print(json.dumps({**info, "camera": camera}, allow_nan=False))
        return EXIT_OK
    print(f"{title} (level {args.level}, character {args.character}): "
          f"{info['width']}x{info['height']} px, ground y {info['ground_y']:g} at start "
          f"x {info['start_x']:g}, jump threshold {info['jump_threshold']:g} px above the "
          f"ground, max step length {info['max_step_length']:g} px")
    return EXIT_OK


# --- analyze --------------------------------------------------------------------------

def cmd_analyze(args: argparse.Namespace) -> int:
    config = default_config()
    status = EXIT_OK
    for file in args.files:
        try:
            result = {"file": file, **analyze_file(file, config, live=args.json)}
            text = json.dumps(result, allow_nan=False) if args.json else format_table(result)
        except Problem as exc:
            status = fail(str(exc))
            continue
        except Exception as exc:  # noqa: BLE001 - a bug must still be one line, not a trace
            status = fail(internal_error(file, exc))
            continue
        print(text, flush=True)
    return status


def analyze_file(file: str, config: Config, live: bool = False) -> dict:
    """The analysis of one session file as JSON-ready data; Problem if it cannot be had.
    live: each motion also says when the live reading handed the right motion to the
    character (committed_at: a likely move's time when it turned out right or grew into
    it, else the switch's, doodles/pipeline.py)."""
    session = read_session(file)
    try:
        scene = scene_for(session.level, session.character, config)
        analysis = pipeline.analyze(session.strokes, scene, config, live=live)
    except DataError as exc:          # the session's level or character file is broken
        raise Problem(f"{file}: {exc}") from None
    except NotImplementedError as exc:
        raise Problem(f"{file}: analysis is not available yet ({exc})") from None
    return analysis.to_json()


def format_table(result: dict) -> str:
    """A readable table: the tokens, then one row per gesture and one per motion."""
    lines = [result["file"], f"  tokens   {result['tokens'] or '(none)'}"]
    for g in result["gestures"]:
        lines.append(f"  gesture  {g['kind']:<10} {g['direction']:<5} loops {g['loops']:<2} "
                     f"points {g['start']}-{g['end']}")
    for m in result["motions"]:
        lines.append(f"  motion   {m['kind']:<10} loops {m['loops']:<2} "
                     f"{m['start_time']:8.3f}-{m['end_time']:.3f} s  "
                     f"{point(m['start'])} -> {point(m['end'])}  apex {point(m['apex'])}")
    if not result["gestures"] and not result["motions"]:
        lines.append("  (no gestures, no motions)")
    return "\n".join(lines)


def point(xy: Sequence[float]) -> str:
    return f"({xy[0]:.0f}, {xy[1]:.0f})"


# --- simulate and render (issue 3) ----------------------------------------------------

def cmd_simulate(args: argparse.Namespace) -> int:
    """The frames of the session (doodles/services/simulate.py); several characters
    (a version 2 session): one line, or one JSON entry, per character."""
    def run(simulate_session: Callable[..., dict], session: Session) -> str:
        result = simulate_session(session, args.fps)
        if args.json:
            return json.dumps(result, allow_nan=False)

        def line(part: dict, who: str) -> str:
            frames = part.get("frames", [])
            kinds = " ".join(m["kind"] for m in part.get("motions", [])) or "(no motions)"
            return (f"{args.file}{who}: {len(frames)} frames at "
                    f"{part.get('fps', args.fps)} fps; motions: {kinds}")
        if "characters" in result:
            return "\n".join(line(part, f" [{part['character']}]")
                             for part in result["characters"])
        return line(result, "")
    return run_optional(args.file, "doodles.services.simulate", "simulate_session",
                        "simulate", run)


def cmd_render(args: argparse.Namespace) -> int:
    """A GIF only: `render` has always written GIFs, and a name with another suffix (a
    session's .yaml, a .bvh) is far likelier a slip than a wish to overwrite it; `export`
    is the command that picks the format by the suffix. Both write GIFs by one path."""
    return export_command(args, only=".gif", done=lambda result: f"wrote {args.out}")


def cmd_export(args: argparse.Namespace) -> int:
    """GIF, MP4 or BVH by the suffix of --out; a text progress bar when stderr is a terminal."""
    return export_command(args, only=None, done=lambda result: exported_line(args.out, result))


def exported_line(out: str, result: Any) -> str:
    """'wrote NAME (N frames at F fps)'; every file of a scene of several characters."""
    several = len(result.paths) > 1
    names = ", ".join(str(p) for p in result.paths) if several else out
    return (f"wrote {names} ({'a T-pose and ' if result.tpose_frame else ''}"
            f"{'up to ' if several else ''}{result.frames} frames at {result.fps:g} fps)")


def export_command(args: argparse.Namespace, only: str | None,
                   done: Callable[[Any], str]) -> int:
    """Check everything that can be checked (format, rate, output), then do the work under
    a bar that covers all of it; a problem is one line on a line of its own."""
    from doodles.render.export import ExportProblem, export_format, export_session
    from doodles.render.progress import terminal_bar
    bar = None
    try:
        export_format(args.out, only)
        session = read_session(args.file)
        bar = terminal_bar(f"exporting {args.out}")
        result = export_session(session, args.out, args.fps, args.size, progress=bar,
                                only=only, skeleton=getattr(args, "skeleton", "mixamo"))
    except (Problem, ExportProblem) as exc:
        return fail(str(exc), bar)
    except DataError as exc:            # the output (WriteProblem), or a broken data file
        return fail(data_problem(args.file, exc), bar)
    except OSError as exc:
        return fail(f"{args.out}: cannot be written ({exc.strerror or exc})", bar)
    except Exception as exc:  # noqa: BLE001 - a bug must still be one line, not a trace
        return fail(internal_error(args.file, exc), bar)
    print(done(result), flush=True)
    return EXIT_OK


def run_optional(file: str, module: str, function: str, command: str,
                 run: Callable[[Callable[..., Any], Session], str]) -> int:
    """Load the session, import module.function lazily (it may not exist yet), run it."""
    try:
        session = read_session(file)
        implementation = import_optional(module, function, command)
        text = run(implementation, session)
    except Problem as exc:
        return fail(str(exc))
    except DataError as exc:          # the session's level or character file is broken
        return fail(data_problem(file, exc))
    except Exception as exc:  # noqa: BLE001 - a bug must still be one line, not a trace
        return fail(internal_error(file, exc))
    print(text, flush=True)
    return EXIT_OK


def import_optional(module: str, function: str, command: str) -> Callable[..., Any]:
    try:
        loaded = __import__(module, fromlist=[function])
        return getattr(loaded, function)
    except ModuleNotFoundError as exc:
        if exc.name == "PIL":
            raise Problem(f"{command} needs Pillow: python -m pip install -e '.[export]'") from None
        if exc.name and module.startswith(exc.name):   # the module itself is not written yet
            raise Problem(f"{command} is not available yet") from None
        raise
    except AttributeError:
        raise Problem(f"{command} is not available yet") from None


# --- character new (issue 5) ----------------------------------------------------------

def cmd_character_new(args: argparse.Namespace) -> int:
    """Seven strokes -> characters/NAME.yaml; print which stroke became which part."""
    from doodles.character.sketch import SketchProblem, build_character, recognise_parts
    from doodles.io.character import new_character_path, save_character
    try:
        target = new_character_path(args.name, replace=args.replace)
        strokes = read_session(args.file).strokes
        mapping = build_character(strokes, args.name)
        save_character(mapping, target)
        scene = scene_for("default", args.name, default_config())
    except SketchProblem as exc:
        return fail(f"{args.file}: {exc}")
    except DataError as exc:
        return fail(str(exc))
    except Problem as exc:
        return fail(str(exc))
    except Exception as exc:  # noqa: BLE001 - a bug must still be one line, not a trace
        return fail(internal_error(args.file, exc))
    print(f"{args.file}: {recognise_parts(strokes).describe()}")
    print("links (px): " + " ".join(f"{k} {v:g}" for k, v in mapping["links"].items()))
    print(f"wrote {target} (max step length {scene.max_step_length:.0f} px, "
          f"jump threshold {scene.jump_threshold:.0f} px)")
    return EXIT_OK


# --- shared ---------------------------------------------------------------------------

def read_session(file: str) -> Session:
    """The session in file; a plain name that is no file here is a bundled session's
    (`motion-doodles render demo --out demo.gif` works from any folder)."""
    bundled = BUNDLED_SESSIONS / f"{file}.yaml"
    if PLAIN_NAME.fullmatch(file) and not os.path.exists(file) and bundled.is_file():
        file = str(bundled)
    try:
        return load_session(file)
    except DataError as exc:
        raise Problem(str(exc) if exc.path == file else f"{file}: {exc}") from None


def check_session_data(file: str, session: Session, config: Config) -> None:
    """Problem if the level or a character the session names cannot be used (every
    character of a scene of several)."""
    from doodles.io.character import read_character as load
    try:
        for name in session.cast:
            scene_for(session.level, name, config)
            load(name)
    except DataError as exc:
        raise Problem(data_problem(file, exc)) from None


def data_problem(file: str, exc: DataError) -> str:
    """One line: the file at fault first (the output, the session, or "session: data file")."""
    if isinstance(exc, WriteProblem) or exc.path == file:
        return str(exc)
    return f"{file}: {exc}"


def internal_error(file: str, exc: BaseException) -> str:
    detail = " ".join(str(exc).split())[:200]
    return f"{file}: internal error (a bug, please report it): {type(exc).__name__}: {detail}"


def fail(message: str, bar: Any = None) -> int:
    """Print message as one line on stderr (after ending a progress bar's line); exit 2."""
    if bar is not None:
        bar.end()
    print(" ".join(message.split()), file=sys.stderr, flush=True)   # always one line
    return EXIT_BAD_INPUT

