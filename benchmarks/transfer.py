"""Transfer to looks never trained on: the proxy for real photos, per training set and recipe.

Each (training set, recipe) trains a fresh CNN (seed 51 renders) and is tested, CNN-only, on
looks it never saw: ``ycb-mimic`` (other colours, textures, proportions; seed 52) and
``mimed-test`` (the hand alone under another light; seed 53). The training sets: ``ycb`` (one
studio look) and ``ycb-varied`` (the same pairs, domain-randomised: lights, backgrounds,
clutter, camera, skin, sleeves, object looks, sensor effects, left hands); ``A+B`` trains on
both, half of ``--per-pair`` each (seeds 51 and 54), together. Every option takes a
comma-separated list and every combination is trained: set sizes (images per pair), input
sizes, backbones, training sets and recipes; ``--plot`` draws the test accuracies against the
set size. Small by default so that a comparison runs in minutes on 2 cores; the numbers rank
sets and recipes, they are not the shipped model's.

    .venv/bin/python benchmarks/transfer.py [--per-pair 20] [--size 64] [--epochs 10]
        [--backbones resnet18] [--train-sets ycb,ycb-varied,ycb+ycb-varied]
        [--augment paper,strong,randconv] [--plot transfer.png]
"""

from __future__ import annotations

import argparse
import itertools
import tempfile
import time
from pathlib import Path
from typing import NamedTuple

import numpy as np

TEST_SETS = (("ycb-mimic", 52), ("mimed-test", 53))


class Row(NamedTuple):
    """One trained network and its scores."""

    size: int
    backbone: str
    per_pair: int
    train_set: str
    recipe: str
    valid: float
    scores: tuple[float, ...]  # (accuracy, balanced accuracy) on each of TEST_SETS, in order
    seconds: float


def _scores(model, items) -> tuple[float, float]:
    """(accuracy, balanced accuracy) of ``model`` on ``items``."""
    from lfo.recognition.train import load_set

    test = load_set(items, model.classes, model.input_size, False)
    answer = model.probabilities(test.images).argmax(1)
    recalls = [np.mean(answer[test.labels == c] == c) for c in np.unique(test.labels)]
    return float(np.mean(answer == test.labels)), float(np.mean(recalls))


def _training_manifests(train_set: str, per_pair: int, size: int, root: Path) -> list[Path]:
    """The manifests of ``train_set`` (``A+B``: both sets, ``per_pair`` split between them)."""
    from lfo.synth.run import render_set

    names = train_set.split("+")
    manifests = []
    for k, name in enumerate(names):
        folder = root / f"train-{name}-{per_pair // len(names)}-{k}"
        render_set(name, per_pair // len(names), size, folder, seed=51 + 3 * k, workers=2, progress=False)
        manifests.append(folder / "manifest.csv")
    return manifests


def _ints(text: str) -> list[int]:
    return [int(v) for v in text.split(",")]


def _plot(rows, path: str) -> None:
    """Accuracy on each test look against the training images per pair, a line per
    (size, backbone, training set, recipe)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(TEST_SETS), figsize=(5 * len(TEST_SETS), 3.6), sharey=True)
    lines: dict[tuple, list[Row]] = {}
    for row in rows:
        lines.setdefault((row.size, row.backbone, row.train_set, row.recipe), []).append(row)
    for key, points in lines.items():
        points.sort(key=lambda r: r.per_pair)
        for k, ax in enumerate(axes):
            ax.plot([r.per_pair for r in points], [r.scores[2 * k] for r in points], marker="o", label=" ".join(map(str, key)))
    for ax, (name, _) in zip(axes, TEST_SETS, strict=True):
        ax.set(title=f"CNN-only accuracy on {name}", xlabel="training images per pair", xscale="log")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("accuracy")
    axes[-1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--per-pair", type=_ints, default=[20], help="images per pair, e.g. 10,20,40")
    parser.add_argument("--size", type=_ints, default=[64], help="input sizes in px, e.g. 64,128")
    parser.add_argument("--epochs", type=int, default=10)
    parser.add_argument("--backbones", default="resnet18")
    parser.add_argument("--train-sets", default="ycb,ycb-varied,ycb+ycb-varied")
    parser.add_argument("--augment", default="paper,strong")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--plot", help="write the accuracy against set size to this PNG")
    args = parser.parse_args()

    from lfo.recognition.network import torch_before_gl

    torch_before_gl()
    from grasp_map.taxonomy import default_taxonomy
    from lfo.datasets import scan_dataset
    from lfo.recognition.train import TrainConfig, train_on_dataset
    from lfo.synth.run import render_set

    tax = default_taxonomy()
    rows = []
    for size in args.size:
        with tempfile.TemporaryDirectory() as tmp:
            tests = {}
            for name, seed in TEST_SETS:
                render_set(name, 8, size, Path(tmp) / name, seed=seed, workers=2, progress=False)
                tests[name] = scan_dataset(Path(tmp) / name / "manifest.csv", tax).items
            for train_set, per_pair in itertools.product(args.train_sets.split(","), args.per_pair):
                manifests = _training_manifests(train_set, per_pair, size, Path(tmp))
                for backbone, recipe in itertools.product(args.backbones.split(","), args.augment.split(",")):
                    config = TrainConfig(
                        backbone=backbone, input_size=size, epochs=args.epochs, patience=3, seed=0,
                        threads=args.threads, augment=recipe,
                    )
                    start = time.perf_counter()
                    model, _ = train_on_dataset(manifests, config, progress=False)
                    seconds = time.perf_counter() - start
                    scores = tuple(s for name, _ in TEST_SETS for s in _scores(model, tests[name]))
                    row = Row(size, backbone, per_pair, train_set, recipe, model.metrics["valid_accuracy"], scores, seconds)
                    values = (*row[:6], *row.scores, row.seconds)
                    print("  " + " ".join(f"{v:.3f}" if isinstance(v, float) else str(v) for v in values), flush=True)
                    rows.append(row)
    sizes = ", ".join(f"{len(tests[n])} {n}" for n, _ in TEST_SETS)
    print(f"train: at most {args.epochs} epochs; test: {sizes} images")
    print("| px | backbone | per pair | training set | augmentation | validation | ycb-mimic | balanced | mimed-test | balanced | seconds |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        scores = " | ".join(f"{v:.3f}" for v in r.scores)
        print(f"| {r.size} | {r.backbone} | {r.per_pair} | {r.train_set} | {r.recipe} | {r.valid:.3f} | {scores} | {r.seconds:.0f} |")
    if args.plot:
        _plot(rows, args.plot)
        print(f"wrote {args.plot}")

if __name__ == "__main__":
    main()
