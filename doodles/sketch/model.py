"""The span scorer's model: learned weights in a small, versioned, human-readable file.

Issue 14; thesis 7.1 ("a more principled approach ... would be to formulate the
segmentation and recognition as one optimisation"). A span's score for a class is a sum of
one number per feature, looked up by which bin the feature's value falls in (a
generalised additive model: each feature's effect can be read, and plotted, on its own),
plus the class's bias. Loop classes add one term for how far the span's winding is from
the loop count they claim. A boundary between two spans is scored the same way from the
candidate's features. `tools/train_analyser.py` learns the numbers (a latent structured
perceptron, deterministic); `doodles/data/analyser-model.yaml` holds them.
"""

from __future__ import annotations

from bisect import bisect_left
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from doodles.config import read_yaml
from doodles.errors import DataError
from doodles.places import DATA_DIR
from doodles.sketch.spans import FEATURE_NAMES

MODEL_PATH = DATA_DIR / "analyser-model.yaml"
MODEL_FORMAT = "motion-doodles-analyser-model"
MODEL_VERSION = 1
# the classes a span can be read as (SPEC section 4), "none" being no move: a lead-in, a
# hook, the pen running out at the end (issue 14)
CLASSES = ("none", "arc", "spike", "hat", "line", "up-loop", "down-loop")
LOOP_CLASSES = ("up-loop", "down-loop")
# how far a span is from the loop count a loop class claims: its winding (turns) minus the
# count, and its runs backwards minus the count (model.loop_residuals)
LOOP_RESIDUALS = ("winding", "back_runs")
BOUNDARY_FEATURES = (
    "low",          # a rough low turn (the pen came down and went up again): a footfall
    "high",         # a rough high turn
    "bend_small",   # bend with 9 px arms / 180
    "bend_wide",    # bend with 30 px arms / 180
    "rest",         # the pen rested here (s, capped at 1)
    "slow",         # log(local mean time per sample / time per sample here)
    "height",       # height above the lowest point so far / the stroke's height so far
)


@dataclass
class SpanModel:
    features: tuple[str, ...]
    edges: np.ndarray            # (F, B - 1) bin edges per span feature
    weights: np.ndarray          # (C, F, B)
    bias: np.ndarray             # (C,)
    loop_edges: np.ndarray       # (R, B - 1) edges of each loop residual
    loop_weights: np.ndarray     # (len(LOOP_CLASSES), R, B)
    boundary_edges: np.ndarray   # (G, B - 1)
    boundary_weights: np.ndarray  # (G, B)
    boundary_bias: float
    trained_on: str = ""
    # each class's place in the grammar (span_parse.span_counts): how many candidates a
    # span of it may hold inside, how many in a row without the pen setting off backwards
    # (a loop's every turn does), how many footfalls in a row without that (an arc has
    # none, a loop one per loop), how many pen rests (a pause splits a line) and runs
    # backwards (a loop each); learned from the training parses (None: no limit but
    # span_parse.MAX_SPAN)
    limits: dict[str, dict[str, int]] | None = None

    @property
    def bins(self) -> int:
        return self.weights.shape[2]

    def span_bins(self, values: np.ndarray) -> np.ndarray:
        return (values[:, None] > self.edges).sum(axis=1)

    def span_bins_many(self, values: np.ndarray) -> np.ndarray:
        """span_bins of each row."""
        return (values[:, :, None] > self.edges[None]).sum(axis=2)

    def class_scores(self, bins: np.ndarray) -> np.ndarray:
        """Score of each class (CLASSES order) for a span whose feature bins are given."""
        f = np.arange(len(bins))
        return self.weights[:, f, bins].sum(axis=1) + self.bias

    def class_scores_many(self, bins: np.ndarray) -> np.ndarray:
        """class_scores of each row of bins: (rows, classes)."""
        f = np.arange(bins.shape[1])
        return (self.weights[:, f[None, :], bins].sum(axis=2) + self.bias[:, None]).T.copy()

    def class_score_rows(self, values: np.ndarray) -> list[list[float]]:
        """class_scores_many(span_bins_many(values)) as plain lists, one per row: the
        same numbers (the same weights summed in the same order, over the last axis of a
        C-ordered (classes, rows, features) array), in fewer numpy calls: the weights
        flattened to (classes, features * bins) and gathered with one index array. The
        parse scores spans a few at a time (span_parse.SpanParser.spans_scores), where a
        numpy call's fixed cost, not the arithmetic, is what a span costs (issue 14,
        Deliver 6)."""
        flat = self.__dict__.get("_flat")
        if flat is None:
            flat = np.ascontiguousarray(self.weights.reshape(self.weights.shape[0], -1))
            offsets = np.arange(self.weights.shape[1]) * self.weights.shape[2]
            self.__dict__["_flat"] = flat = (flat, offsets, self.bias[:, None].copy())
        weights, offsets, bias = flat
        index = (values[:, :, None] > self.edges).sum(axis=2)
        index += offsets
        scores = weights[:, index].sum(axis=2)
        scores += bias
        return scores.T.tolist()

    def loop_score(self, loop_class: int, residuals) -> float:
        """The loop class's term for how far a span is from its loop count (residuals:
        one per LOOP_RESIDUALS). Plain floats: two numbers, looked up per span (a bin is
        the count of edges below the value: bisect_left in the sorted edges)."""
        table = self._loop_table
        total = 0.0
        for q, r in enumerate(residuals):
            edges, weights = table[q]
            total += weights[loop_class][bisect_left(edges, r) if edges is not None
                                         else sum(1 for e in table[q + 2] if r > e)]
        return total

    def loop_scores(self, residuals) -> list[float]:
        """loop_score of each loop class (LOOP_CLASSES order) for the same residuals: each
        residual's bin found once for both (the parse scores both loop classes of every
        span it measures), the same numbers (each class's terms added in the same order)."""
        table = self._loop_table
        totals = [0.0] * len(LOOP_CLASSES)
        for q, r in enumerate(residuals):
            edges, weights = table[q]
            b = bisect_left(edges, r) if edges is not None else \
                sum(1 for e in table[q + 2] if r > e)
            for k, w in enumerate(weights):
                totals[k] += w[b]
        return totals

    @property
    def _loop_table(self) -> list:
        """Per loop residual: its edges (None if not sorted: then counted one by one, the
        edges after the residuals) and per loop class its weights."""
        table = self.__dict__.get("_loop_lists")
        if table is None:
            table = []
            for q in range(len(LOOP_RESIDUALS)):
                edges = [float(e) for e in self.loop_edges[q]]
                ordered = all(u <= v for u, v in zip(edges, edges[1:]))
                table.append((edges if ordered else None,
                              [[float(w) for w in self.loop_weights[k, q]]
                               for k in range(len(LOOP_CLASSES))]))
            table += [[float(e) for e in self.loop_edges[q]] for q in range(len(LOOP_RESIDUALS))]
            self.__dict__["_loop_lists"] = table
        return table

    def boundary_bins(self, values: np.ndarray) -> np.ndarray:
        return (values[:, None] > self.boundary_edges).sum(axis=1)

    def boundary_score(self, bins: np.ndarray) -> float:
        g = np.arange(len(bins))
        return float(self.boundary_weights[g, bins].sum() + self.boundary_bias)

    def to_data(self) -> dict:
        """The model as plain YAML data: per feature its bin edges and, per class, one
        weight per bin (rounded: 4 decimals is far finer than the perceptron's steps)."""
        def r(a) -> list:
            return [round(float(v), 4) for v in np.ravel(a)]
        return {
            "format": MODEL_FORMAT, "version": MODEL_VERSION, "trained_on": self.trained_on,
            "classes": list(CLASSES), "bins": self.bins,
            "bias": dict(zip(CLASSES, r(self.bias))),
            "span_features": {name: {"edges": r(self.edges[f]),
                                     **{c: r(self.weights[k, f]) for k, c in enumerate(CLASSES)}}
                              for f, name in enumerate(self.features)},
            "loop_residuals": {name: {"edges": r(self.loop_edges[q]),
                                      **{c: r(self.loop_weights[k, q])
                                         for k, c in enumerate(LOOP_CLASSES)}}
                               for q, name in enumerate(LOOP_RESIDUALS)},
            "grammar": {c: {f"max_{k}": v for k, v in most.items()}
                        for c, most in (self.limits or {}).items()},
            "boundary": {"bias": round(float(self.boundary_bias), 4),
                         **{name: {"edges": r(self.boundary_edges[g]),
                                   "weights": r(self.boundary_weights[g])}
                            for g, name in enumerate(BOUNDARY_FEATURES)}},
        }

    @classmethod
    def from_data(cls, data: object, where: str) -> SpanModel:
        def bad(what: str) -> DataError:
            return DataError(where, what)
        if not isinstance(data, dict) or data.get("format") != MODEL_FORMAT:
            raise bad(f"not an analyser model (format: {MODEL_FORMAT})")
        if data.get("version") != MODEL_VERSION:
            raise bad(f"model version {data.get('version')!r}, this program reads {MODEL_VERSION}")
        try:
            nb = int(data["bins"])
            feats = data["span_features"]
            names = tuple(feats)
            edges = np.array([feats[n]["edges"] for n in names], dtype=float)
            weights = np.array([[feats[n][c] for n in names] for c in CLASSES], dtype=float)
            bias = np.array([data["bias"][c] for c in CLASSES], dtype=float)
            lr = data["loop_residuals"]
            loop_edges = np.array([lr[q]["edges"] for q in LOOP_RESIDUALS], dtype=float)
            loop_weights = np.array([[lr[q][c] for q in LOOP_RESIDUALS] for c in LOOP_CLASSES],
                                    dtype=float)
            bd = data["boundary"]
            b_edges = np.array([bd[n]["edges"] for n in BOUNDARY_FEATURES], dtype=float)
            b_weights = np.array([bd[n]["weights"] for n in BOUNDARY_FEATURES], dtype=float)
            b_bias = float(bd["bias"])
            gram = data.get("grammar") or {}
            limits = {c: {k.removeprefix("max_"): int(v) for k, v in gram[c].items()}
                      for c in CLASSES if c in gram} or None
        except (KeyError, TypeError, ValueError) as exc:
            raise bad(f"malformed model ({type(exc).__name__}: {exc})") from None
        if names != FEATURE_NAMES:
            raise bad("trained on other span features than this program measures "
                      "(retrain: python tools/train_analyser.py)")
        shapes_ok = (edges.shape == (len(names), nb - 1)
                     and weights.shape == (len(CLASSES), len(names), nb)
                     and loop_edges.shape == (len(LOOP_RESIDUALS), nb - 1)
                     and loop_weights.shape == (len(LOOP_CLASSES), len(LOOP_RESIDUALS), nb)
                     and b_edges.shape == (len(BOUNDARY_FEATURES), nb - 1)
                     and b_weights.shape == (len(BOUNDARY_FEATURES), nb))
        arrays = (edges, weights, bias, loop_edges, loop_weights, b_edges, b_weights)
        if not shapes_ok or not all(np.isfinite(a).all() for a in arrays):
            raise bad("malformed model (array shapes or values)")
        return cls(names, edges, weights, bias, loop_edges, loop_weights, b_edges, b_weights,
                   b_bias, str(data.get("trained_on", "")), limits)


_CACHE: dict[Path, SpanModel] = {}


def load_model(path: Path) -> SpanModel:
    """The model in path (cached: the file is read once per process)."""
    path = Path(path)
    if path not in _CACHE:
        _CACHE[path] = SpanModel.from_data(read_yaml(path), str(path))
    return _CACHE[path]
