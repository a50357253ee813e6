"""Why the parse analyser reads doodles wrong, by class, on the training side only (issue 14).

    python tools/parse_errors.py [--models DIR] [--only othergen ...] [--list]

For each --cv fold (train_analyser.cross_validate: a model trained without one training
generator and without a quarter of the train participants, scored on that generator's
training sets and on that quarter) every misread doodle is put in one class:

- recall: no choice of the proposed candidates reads the labels at all (the right cut is
  never proposed, or a loop's runs backwards do not give its loop count);
- grammar: some choice does, but only through a span outside its class's limits;
- span: the best reading of the labels loses to the best reading overall on the spans'
  scores (its boundaries score as well or better);
- boundary: ... loses on the boundaries' scores (its spans score as well or better);
- both: loses on both;
- live: the exact best parse reads the labels; the live decoder committed otherwise.

With each, how the reading differs from the labels (a gesture too many, too few, one
read as another). Only the training generators' sets and the train participants are
read here; nothing held out for the reported figures.
"""

from __future__ import annotations

import argparse
import sys
from collections import Counter
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
for p in (ROOT, ROOT / "tools"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

import train_analyser as ta  # noqa: E402

from doodles.config import default_config  # noqa: E402
from doodles.io.atomic import write_atomic  # noqa: E402
from doodles.sketch.clock import session_strokes  # noqa: E402
from doodles.sketch.model import SpanModel  # noqa: E402
from doodles.sketch.span_parse import parse_stroke  # noqa: E402


def fold_model(g: str, k: int, sets, touch, params, folder: Path | None) -> SpanModel:
    """The --cv fold's model for generator g (kept in folder, if given, to look again)."""
    path = folder / f"cv-{g}.yaml" if folder else None
    if path is not None and path.exists():
        return SpanModel.from_data(yaml.safe_load(path.read_text()), str(path))
    train_on = [d for name, ds in sets.items() if name != g for d in ds]
    train_on += [d for d in touch if ta.touch_fold(d) != k]
    model = ta.train(train_on, params, log=lambda *_: None)
    if path is not None:
        folder.mkdir(parents=True, exist_ok=True)
        write_atomic(path, yaml.safe_dump(model.to_data(), sort_keys=False, width=120).encode())
    return model


def weights_of(m: SpanModel) -> ta.Weights:
    return ta.Weights(m.weights, m.bias, m.loop_weights, m.boundary_weights,
                      np.array([m.boundary_bias]))


def path_parts(b: ta.Binned, w: ta.Weights, loop_edges, path) -> tuple[float, float]:
    """A path's score split into its spans' part and its boundaries' part."""
    span, bound = ta.scored(b, w, loop_edges)
    spans = sum(float(span[row, cls]) for row, cls, _ in path)
    bounds = sum(float(bound[int(b.table.starts[row])]) for row, _, _ in path
                 if int(b.table.starts[row]) > 0)
    return spans, bounds


def edit(want: list, got: list) -> str:
    """How got differs from want: one word per difference (a gesture too many, too few,
    read as another kind, direction or loop count), by a plain alignment."""
    n, m = len(want), len(got)
    cost = np.zeros((n + 1, m + 1), dtype=int)
    cost[:, 0] = np.arange(n + 1)
    cost[0, :] = np.arange(m + 1)
    for i in range(1, n + 1):
        for j in range(1, m + 1):
            cost[i, j] = min(cost[i - 1, j] + 1, cost[i, j - 1] + 1,
                             cost[i - 1, j - 1] + (want[i - 1] != got[j - 1]))
    ops = []
    i, j = n, m
    while i or j:
        if i and j and cost[i, j] == cost[i - 1, j - 1] + (want[i - 1] != got[j - 1]):
            if want[i - 1] != got[j - 1]:
                a, b = want[i - 1], got[j - 1]
                if a[0] != b[0]:
                    ops.append(f"{a[0]}->{b[0]}")
                elif a[1] != b[1]:
                    ops.append(f"{a[0]} direction")
                else:
                    ops.append(f"{a[0]} loops {a[2]}->{b[2]}")
            i, j = i - 1, j - 1
        elif i and cost[i, j] == cost[i - 1, j] + 1:
            ops.append(f"missing {want[i - 1][0]}")
            i -= 1
        else:
            ops.append(f"extra {got[j - 1][0]}")
            j -= 1
    return ", ".join(reversed(ops))


def diagnose(model: SpanModel, d: ta.Doodle, params) -> tuple[str, str, list] | None:
    """(class, how it differs, reading) of a misread doodle; None if read right."""
    strokes = session_strokes([d.points], params)
    got = parse_stroke(strokes[0] if strokes else [], params, model, params.parse_commit_margin)
    keys = [(g.kind, g.direction, g.loops) for g in got]
    if keys == d.labels:
        return None
    w = weights_of(model)
    t = ta.measured(d, params)
    b = ta.bin_table(t, model.edges, model.loop_edges, model.boundary_edges)
    how = edit(d.labels, keys)
    if ta.decode(b, w, model.loop_edges, d.labels) is None:
        return "recall", how, keys
    b.banned = ta.banned_by(b, model.limits or {}) if model.limits else None
    gold = ta.decode(b, w, model.loop_edges, d.labels)
    if gold is None:
        return "grammar", how, keys
    pred = ta.decode(b, w, model.loop_edges)
    if pred is None or ta.reading(b, pred) == d.labels:
        return "live", how, keys
    gs, gb = path_parts(b, w, model.loop_edges, gold)
    ps, pb = path_parts(b, w, model.loop_edges, pred)
    if ps > gs and pb > gb:
        return "both", how, keys
    return ("span" if ps > gs else "boundary"), how, keys


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--models", type=Path, default=None,
                    help="keep (and reuse) each fold's model here")
    ap.add_argument("--only", action="append", default=[], choices=ta.GENERATORS)
    ap.add_argument("--list", type=Path, default=None, metavar="DIR",
                    help="write each fold's misread doodles with their class there")
    args = ap.parse_args(argv)
    params = default_config().sketch
    sets = ta.training_sets()
    touch = ta.load_touch(test=False)
    classes: Counter = Counter()
    hows: Counter = Counter()
    for k, g in enumerate(ta.GENERATORS):
        if args.only and g not in args.only:
            continue
        model = fold_model(g, k, sets, touch, params, args.models)
        held = sets[g] + [d for d in touch if ta.touch_fold(d) == k]
        rows, fold = [], Counter()
        n = 0
        for d in held:
            if not d.labels:
                continue
            n += 1
            found = diagnose(model, d, params)
            if found is None:
                continue
            cls, how, keys = found
            fold[cls] += 1
            classes[cls] += 1
            for op in how.split(", "):
                hows[(cls, op)] += 1
            rows.append(f"{d.name}  {cls}  {how}  want {d.labels}  got {keys}\n")
        print(f"fold {g:10s}: {n - sum(fold.values())} of {n} right; wrong by class: "
              + ", ".join(f"{c} {v}" for c, v in fold.most_common()), flush=True)
        if args.list is not None:
            args.list.mkdir(parents=True, exist_ok=True)
            write_atomic(args.list / f"cv-{g}.txt", "".join(rows).encode())
    total = sum(classes.values())
    print("all folds, wrong by class: " + ", ".join(
        f"{c} {v} ({100 * v / max(1, total):.0f} %)" for c, v in classes.most_common()))
    print("how they differ (class: difference count), the most common:")
    for (c, op), v in hows.most_common(30):
        print(f"  {c:8s} {op:28s} {v}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
