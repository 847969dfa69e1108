"""From a labelled dataset (manifest or folders) to training and validation items."""

from __future__ import annotations

import numpy as np

from lfo.datasets import LabelledImage

VALID_SPLITS = ("valid", "val", "validation")


def train_valid(items: list[LabelledImage], seed: int = 0, valid_fraction: float = 0.2):
    """(train, valid) items: by the items' split names, else a seeded hold-out per grasp type.

    Items of other splits (``test``) are left out.
    """
    train = [i for i in items if i.split in (None, "train")]
    valid = [i for i in items if i.split in VALID_SPLITS]
    if valid or not train:
        return train, valid
    rng = np.random.default_rng(seed)
    held, kept = [], []
    for grasp in sorted({i.grasp for i in train}):
        group = [i for i in train if i.grasp == grasp]
        order = rng.permutation(len(group))
        cut = int(round(valid_fraction * len(group))) if len(group) > 1 else 0
        held += [group[k] for k in order[:cut]]
        kept += [group[k] for k in order[cut:]]
    return kept, held


def classes_of(items: list[LabelledImage], taxonomy) -> tuple[str, ...]:
    """The grasp ids present in ``items``, in taxonomy order."""
    present = {i.grasp for i in items}
    return tuple(g for g in taxonomy.ids if g in present)


def prior_of(items: list[LabelledImage], classes: tuple[str, ...]) -> dict[str, float]:
    counts = {g: 0 for g in classes}
    for item in items:
        counts[item.grasp] += 1
    total = sum(counts.values())
    return {g: c / total for g, c in counts.items()}


def per_type_subset(items: list[LabelledImage], n: int, seed: int = 0) -> list[LabelledImage]:
    """At most ``n`` items per grasp type; for one seed the subsets for growing n are nested."""
    rng = np.random.default_rng(seed)
    out = []
    for grasp in sorted({i.grasp for i in items}):
        group = [i for i in items if i.grasp == grasp]
        order = rng.permutation(len(group))
        out += [group[k] for k in order[:n]]
    return out
