"""The Scene for a level and a character: the ground from one, the thresholds from the other.

A service (tests/test_layers.py): it reads the two files (doodles/io/) and builds the 3D
layer's Scene (doodles/world/scene.py) from them.

jump_threshold and max_step_length follow the character's legs (thesis 4.3.1, Figure
4.7), with the two factors from config.yaml's motion section.
"""

from __future__ import annotations

from doodles.character import proportions
from doodles.config import Config, default_config
from doodles.io.character import load_character
from doodles.io.level import load_level
from doodles.world.scene import Scene


def scene_for(level_name: str = "default", character_name: str = "default",
              config: Config | None = None) -> Scene:
    """Build the Scene of levels/<level_name>.yaml with characters/<character_name>.yaml."""
    config = config or default_config()
    level = load_level(level_name)
    links = load_character(character_name)["links"]
    return Scene(
        width=level.width,
        height=level.height,
        ground=level.solid_ground,
        start_x=level.start_x,
        jump_threshold=proportions.jump_threshold(links, config.motion.jump_threshold_leg_ratio),
        max_step_length=proportions.max_step_length(links, config.motion.step_legs_angle_deg),
        sky=level.sky,
        ground_colour=level.ground_colour,
        props=level.props,
        goal=level.goal,
    )
