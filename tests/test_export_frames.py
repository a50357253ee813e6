"""An MP4 frame's bytes (doodles/render/frames.py): the painter's surface holds them in R, G,
B order, so a frame is its memory copied, not converted pixel by pixel (pygame's
tobytes(surface, "RGB") cost 0.7 s of a 198-frame export's 3.8 s of CPU); and they are the
very bytes pygame's conversion gives, rows padded to 4 bytes or not."""

from __future__ import annotations

import pygame
import pytest

from doodles.io.character import default_character
from doodles.render.frames import FramePainter, rgb_bytes
from doodles.world.scene import flat_scene

STROKE = [(200.0 + 4 * i, 620.0 - (40 - abs(20 - i) * 2), 0.02 * i) for i in range(41)]


@pytest.mark.parametrize("size", [(960, 540), (962, 542), (321, 241)])   # 962 * 3, 321 * 3:
def test_a_frame_is_the_surface_s_memory_in_rgb_order(size):             # rows padded
    character = default_character()
    painter = FramePainter(character, flat_scene(), [STROKE], size)
    surface = painter.paint(_standing(character))
    want = pygame.image.tobytes(surface, "RGB")
    assert painter.tobytes() == want
    row, pitch = 3 * size[0], surface.get_pitch()
    memory = surface.get_buffer().raw
    assert all(memory[y * pitch:y * pitch + row] == want[y * row:(y + 1) * row]
               for y in range(size[1]))


def test_any_other_surface_is_converted_as_pygame_does():
    surface = pygame.Surface((7, 5), 0, 32)
    surface.fill((10, 200, 30))
    surface.set_at((3, 2), (250, 1, 2))
    assert rgb_bytes(surface) == pygame.image.tobytes(surface, "RGB")


def _standing(character):
    """The character standing at the scene's start (no motions: one frame, no synthesis)."""
    from doodles.motion.simulate import simulate_motions
    return simulate_motions([], character, flat_scene(), 60)[0].joints
