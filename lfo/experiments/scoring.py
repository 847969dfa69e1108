"""Test datasets and the five methods scored on cached CNN outputs (vectorised, no CNN calls).

A *pool* is every test image with its object, grasp type and p(g|i) (computed once). A
*test dataset* draws ``per_object`` images for every object: its grasp frequencies per
object are drawn from a Dirichlet around the reference affordance (so, as in real
teaching sessions, test datasets differ in how skewed each object's grasps are), then
labels from those frequencies, then an image of that (object, grasp) from the pool. As in
the paper, each test dataset's varied affordance is the normalised histogram of its own
labels and its uniform affordance the flattened support.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lfo.affordance import heterogeneity
from lfo.fusion import METHODS, decide
from lfo_base.errors import InputError


@dataclass(frozen=True)
class Pool:
    """Test images: object index (N,), grasp index (N,) into the taxonomy, p(g|i) (N, G)."""

    objects: tuple[str, ...]
    object_index: np.ndarray
    grasp_index: np.ndarray
    probs: np.ndarray
    paths: tuple[str, ...] = ()


def sample_test_sets(
    pool: Pool, reference: np.ndarray, n_sets: int, per_object: int, seed: int, concentration: float = 10.0
) -> list[np.ndarray]:
    """``n_sets`` arrays of pool indices; ``reference`` is (n_objects, G) p(g|o) of the pool's objects."""
    rng = np.random.default_rng(seed)
    by_pair: dict[tuple[int, int], np.ndarray] = {}
    for o in range(len(pool.objects)):
        for g in np.flatnonzero(reference[o] > 0):
            idx = np.flatnonzero((pool.object_index == o) & (pool.grasp_index == g))
            if idx.size:
                by_pair[(o, int(g))] = idx
    sets = []
    for _ in range(n_sets):
        chosen = []
        for o in range(len(pool.objects)):
            support = [g for g in np.flatnonzero(reference[o] > 0) if (o, int(g)) in by_pair]
            if not support:
                continue
            alpha = concentration * reference[o, support] / reference[o, support].sum()
            freq = rng.dirichlet(alpha) if len(support) > 1 else np.ones(1)
            labels = rng.choice(support, size=per_object, p=freq)
            for g in labels:
                candidates = by_pair[(o, int(g))]
                chosen.append(candidates[rng.integers(candidates.size)])
        sets.append(np.asarray(chosen))
    if not sets or not len(sets[0]):
        raise InputError("no test images match the reference affordance's (object, grasp) pairs")
    return sets


def affordances_of(pool: Pool, idx: np.ndarray, n_types: int) -> tuple[np.ndarray, np.ndarray]:
    """(varied, uniform) affordance per object (n_objects, G) from the labels of ``idx``."""
    counts = np.zeros((len(pool.objects), n_types))
    np.add.at(counts, (pool.object_index[idx], pool.grasp_index[idx]), 1.0)
    present = counts.sum(1, keepdims=True) > 0
    varied = np.divide(counts, counts.sum(1, keepdims=True), out=np.zeros_like(counts), where=present)
    support = (counts > 0).astype(float)
    uniform = np.divide(support, support.sum(1, keepdims=True), out=np.zeros_like(support), where=present)
    return varied, uniform


def score(pool: Pool, test_sets: list[np.ndarray], prior: np.ndarray | None, seed: int) -> dict:
    """Accuracy of every method on every test dataset, and each dataset's heterogeneity h.

    Returns {"accuracy": {method: (n_sets,)}, "heterogeneity": (n_sets,)}.
    """
    n_types = pool.probs.shape[1]
    acc = {m: np.zeros(len(test_sets)) for m in METHODS}
    h = np.zeros(len(test_sets))
    rng = np.random.default_rng(seed)
    for s, idx in enumerate(test_sets):
        varied, uniform = affordances_of(pool, idx, n_types)
        objects = pool.object_index[idx]
        truth = pool.grasp_index[idx]
        rows_v, rows_u = varied[objects], uniform[objects]
        for method in METHODS:
            chosen = decide(method, pool.probs[idx], rows_v, rows_u, prior, rng)
            acc[method][s] = float(np.mean(chosen == truth))
        h[s] = heterogeneity(varied[np.unique(objects)])
    return {"accuracy": acc, "heterogeneity": h}


def paired_table(acc: dict[str, np.ndarray], reference: str = "cnn+varied") -> list[dict]:
    """Every other method against ``reference`` on the same test datasets."""
    from scipy.stats import wilcoxon

    rows = []
    for method in METHODS:
        if method == reference:
            continue
        diff = acc[reference] - acc[method]
        nonzero = diff[diff != 0]
        p = float(wilcoxon(nonzero).pvalue) if nonzero.size >= 1 and np.any(nonzero) else 1.0
        rows.append(
            {
                "method": method,
                "mean_difference": float(diff.mean()),
                "ci95": [float(np.percentile(diff, 2.5)), float(np.percentile(diff, 97.5))],
                "wins": int((diff > 0).sum()),
                "ties": int((diff == 0).sum()),
                "losses": int((diff < 0).sum()),
                "wilcoxon_p": p,
            }
        )
    return rows
