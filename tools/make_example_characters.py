"""Draw the bundled example characters the way a child would, in seven strokes (thesis 3.2).

    python tools/make_example_characters.py

For each example: its seven strokes (tests/figure_strokes.py, shuffled and noisy) are saved
as a session file sessions/characters/NAME-drawing.yaml, built into characters/NAME.yaml
exactly as `python main.py character new` does, and a demo session
sessions/NAME-walk-jump.yaml (a jump and two steps sized to the character's legs) names
it with `character: NAME`, for `python main.py render`. Deterministic: same files each run.
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT), str(ROOT / "tests")]

from figure_strokes import posed, strokes  # noqa: E402
from shapes import arc_path, stroke  # noqa: E402

from doodles.character.sketch import build_character  # noqa: E402
from doodles.io.character import new_character_path, save_character  # noqa: E402
from doodles.io.session import Session, save_session  # noqa: E402
from doodles.services.scene import scene_for  # noqa: E402

# name -> (display name, the drawn figure); very different proportions on purpose
EXAMPLES = {
    "stilts": ("Stilts", posed(thigh=92, shin=88, body=70, head_rx=20, head_ry=22,
                               arm_deg=80, elbow_deg=20, foot=26)),
    "thighs": ("Thighs", posed(thigh=112, shin=22, body=80, thigh_deg=12, knee_deg=-8,
                               arm_deg=110, elbow_deg=-15)),       # thesis Figure 6.27
    "bobble": ("Bobble", posed(head_rx=50, head_ry=54, body=58, body_width=40, thigh=32,
                               shin=30, upper_arm=30, lower_arm=28, foot=26, arm_deg=60,
                               thigh_deg=-15, knee_deg=10)),
    "reach": ("Reach", posed(upper_arm=84, lower_arm=80, arm_deg=70, elbow_deg=12, thigh=48,
                             shin=44, body=84, arm_side=1.0)),
}


def demo_strokes(step_px: float, step_h: float, jump_px: float, jump_h: float) -> list:
    """A jump then two steps from x = 200 on the default level's flat ground, in one stroke."""
    x, paths = 200.0, []
    for width, height in ((jump_px, jump_h), (step_px, step_h), (step_px, step_h)):
        paths.append(arc_path(x, width, height))
        x += width
    return [stroke(*paths)]


def main() -> None:
    for seed, (name, (title, figure)) in enumerate(EXAMPLES.items()):
        drawn, _ = strokes(figure, seed=seed + 11)
        save_session(Session(strokes=tuple(tuple(map(tuple, s)) for s in drawn)),
                     ROOT / "doodles" / "data" / "sessions" / "characters" / f"{name}-drawing.yaml")
        save_character(build_character(drawn, title), new_character_path(name))
        scene = scene_for("default", name)
        doodle = demo_strokes(0.7 * scene.max_step_length, 0.3 * scene.jump_threshold,
                              220.0, min(1.5 * scene.jump_threshold, 300.0))
        save_session(Session(character=name, strokes=tuple(tuple(map(tuple, s)) for s in doodle)),
                     ROOT / "doodles" / "data" / "sessions" / f"{name}-walk-jump.yaml")
        print(f"{name}: step {scene.max_step_length:.0f} px, jump threshold "
              f"{scene.jump_threshold:.0f} px")


if __name__ == "__main__":
    main()
