"""Write the synthetic doodle corpus: tests/corpus/{tuning,heldout}/*.json + labels.json.

    python tests/corpus/build.py            # both splits
    python tests/corpus/build.py --split heldout

Deterministic: every doodle's random numbers come from (split seed, scenario, direction,
repetition), so rebuilding gives byte-identical files. The two splits use different seeds
AND different hand parameters (strokegen.TUNING / strokegen.HELDOUT).
"""

from __future__ import annotations

import argparse
import json
import sys
import zlib
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1]))

from tests.corpus import strokegen as sg  # noqa: E402

SPLIT_SEEDS = {"tuning": 1_000_003, "heldout": 2_000_029, "stress": 3_000_017}
REPS = {"singles": 3, "chains": 3, "random": 24, "negatives": 2}
DIRECTIONS = ("right", "left")


def _rng(split: str, *key) -> np.random.Generator:
    words = [SPLIT_SEEDS[split]] + [zlib.crc32(str(k).encode()) for k in key]
    return np.random.default_rng(words)


def doodles(split: str):
    """(file stem, Doodle) for every doodle of a split, in a fixed order."""
    ranges = sg.SPLITS[split]
    for group in ("singles", "chains"):
        table = sg.SINGLES if group == "singles" else sg.CHAINS
        for name, items in table.items():
            for direction in DIRECTIONS:
                for rep in range(REPS[group]):
                    rng = _rng(split, name, direction, rep)
                    yield f"{name}_{direction}_{rep}", sg.make_doodle(rng, ranges, items,
                                                                      direction, name)
    for rep in range(REPS["random"]):
        rng = _rng(split, "random-chain", rep)
        direction = DIRECTIONS[rep % 2]
        while True:
            items = sg.random_chain(rng)
            try:
                doodle = sg.make_doodle(rng, ranges, items, direction, "random-chain")
            except RuntimeError:
                continue                          # e.g. too many wide jumps for the screen
            doodle.labels["description"] = sg.chain_name(items)
            yield f"random-chain_{direction}_{rep:02d}", doodle
            break
    for kind in sorted(set(sg.NEGATIVES)):
        for rep in range(REPS["negatives"] * sg.NEGATIVES.count(kind)):
            rng = _rng(split, "negative", kind, rep)
            yield f"odd-{kind}_{rep}", sg.make_negative(rng, ranges, kind)


def session_json(points: list) -> str:
    body = {"format": "motion-doodles-session", "version": 1, "level": "default",
            "character": "default", "mode": "2d", "strokes": [points]}
    return json.dumps(body, separators=(",", ":")) + "\n"


def build(split: str, out_root: Path = HERE) -> dict:
    folder = out_root / split
    folder.mkdir(parents=True, exist_ok=True)
    for old in folder.glob("*.json"):
        old.unlink()
    labels = {}
    for index, (stem, doodle) in enumerate(doodles(split)):
        name = f"{index:03d}_{stem}.json"
        (folder / name).write_text(session_json(doodle.points))
        labels[name] = dict(doodle.labels, hand=sg.hand_summary(doodle.hand))
    (folder / "labels.json").write_text(json.dumps(labels, indent=1, sort_keys=True) + "\n")
    return labels


SPLIT_SETS = {"both": ["tuning", "heldout"], "all": ["tuning", "stress", "heldout"]}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--split", choices=["tuning", "stress", "heldout", "both", "all"],
                        default="both")
    args = parser.parse_args(argv)
    for split in SPLIT_SETS.get(args.split, [args.split]):
        labels = build(split)
        size = sum(p.stat().st_size for p in (HERE / split).glob("*.json"))
        odd = sum(1 for v in labels.values() if v.get("unlabelled"))
        print(f"{split}: {len(labels)} doodles ({odd} unlabelled), {size / 1e6:.2f} MB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
