"""The cheat sheet's promise: copy a card's doodle and you get the card's moves, whichever
character is chosen and whichever way it is drawn.

A card shows its doodle scaled to the chosen character's legs (doodles/app/samples.py
card_scale), because what a doodle means follows the legs (jump_threshold and
max_step_length, thesis 4.3.1). Drawn at the default character's size, bobble's walk card
read as two jumps and reach's and bobble's cartwheel as a back flip and a hop (the eighth
outside review, N1); the stomp card's late-apex arcs read as a line and a spike even for
the default character. Each card's stroke goes through the analyser here as the app reads
a child's stroke: the character's own thresholds (doodles.services.scene), both directions
(mirrored, a flip's loop turns the other way: SPEC 5's table).
"""

from __future__ import annotations

import dataclasses

import pytest

from doodles.app import samples
from doodles.character.model import character_from_dict
from doodles.io.character import load_character
from doodles.pipeline import analyze
from doodles.services.scene import scene_for

CHARACTERS = ("default", "bobble",       # the default run; the rest in the slow run
              *(pytest.param(name, marks=pytest.mark.slow)
                for name in ("reach", "stilts", "thighs")))
MIRRORED = {"front-flip": "back-flip", "back-flip": "front-flip"}


def _cards(name: str) -> tuple[object, list[samples.Sample]]:
    character = character_from_dict(load_character(name), f"characters/{name}.yaml")
    own = scene_for("default", name)
    scene = dataclasses.replace(samples.SCENE, jump_threshold=own.jump_threshold,
                                max_step_length=own.max_step_length)
    return scene, samples.all_samples(scale=samples.card_scale(character))


def _mirrored(parts):
    xs = [x for _, p in parts for x in p[:, 0]]
    mid = 0.5 * (min(xs) + max(xs))
    return tuple((g, p * [-1, 1, 1] + [2 * mid, 0, 0]) for g, p in parts)


@pytest.mark.parametrize("name", CHARACTERS)
def test_every_card_s_doodle_reads_as_its_moves_for_every_character(name):
    scene, cards = _cards(name)
    wrong = []
    for card in cards:
        for direction in ("right", "left"):
            parts = card.parts if direction == "right" else _mirrored(card.parts)
            want = [m.kind if direction == "right" else MIRRORED.get(m.kind, m.kind)
                    for m in card.motions]
            stroke = [tuple(q) for _, p in parts for q in p]
            got = [m["kind"] for m in analyze([stroke], scene).to_json()["motions"]]
            if got != want:
                wrong.append(f"{card.move} {direction}: {got}")
    assert not wrong, f"{name}: cards read otherwise: {wrong}"


def test_a_card_s_doodle_follows_the_character_s_legs():
    """bobble's legs are 0.59 of the default's, stilts' 1.61: their cards' doodles too."""
    _, default_cards = _cards("default")
    for name, leg_ratio in (("bobble", 66.6 / 112.0), ("stilts", 180.08 / 112.0)):
        _, cards = _cards(name)
        for mine, theirs in zip(cards, default_cards):
            tall = max(float(samples.GROUND_Y - p[:, 1].min()) for _, p in mine.parts)
            default_tall = max(float(samples.GROUND_Y - p[:, 1].min())
                               for _, p in theirs.parts)
            assert tall == pytest.approx(default_tall * leg_ratio, rel=1e-6), mine.move
