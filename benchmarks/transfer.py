"""Transfer to looks never trained on: the proxy for real photos, per training set and recipe.

Each (training set, recipe) trains a fresh CNN (seed 51 renders) and is tested, CNN-only, on
looks it never saw: ``ycb-mimic`` (other colours, textures, proportions; seed 52) and
``mimed-test`` (the hand alone under another light; seed 53). The training sets: ``ycb`` (one
studio look) and ``ycb-varied`` (the same pairs, domain-randomised: lights, backgrounds,
clutter, camera, skin, sleeves, object looks, sensor effects, left hands); ``A+B`` trains on
both, half of ``--per-pair`` each (seeds 51 and 54), in one manifest. Small by default so
that a comparison runs in minutes on 2 cores; the numbers rank sets and recipes, they are not
the shipped model's.

    .venv/bin/python benchmarks/transfer.py [--per-pair 20] [--size 64] [--epochs 10]
        [--train-sets ycb,ycb-varied,ycb+ycb-varied] [--augment paper,strong]
"""

from __future__ import annotations

import argparse
import csv
import tempfile
import time
from pathlib import Path

import numpy as np

TEST_SETS = (("ycb-mimic", 52), ("mimed-test", 53))


def _scores(model, items) -> tuple[float, float]:
    """(accuracy, balanced accuracy) of ``model`` on ``items``."""
    from lfo.recognition.train import load_set

    test = load_set(items, model.classes, model.input_size, False)
    answer = model.probabilities(test.images).argmax(1)
    recalls = [np.mean(answer[test.labels == c] == c) for c in np.unique(test.labels)]
    return float(np.mean(answer == test.labels)), float(np.mean(recalls))


def _training_manifest(train_set: str, per_pair: int, size: int, root: Path) -> Path:
    """The manifest of ``train_set`` (``A+B``: both sets, ``per_pair`` split between them)."""
    from lfo.synth.run import render_set

    names = train_set.split("+")
    rows = []
    for k, name in enumerate(names):
        folder = root / f"train-{name}-{per_pair // len(names)}-{k}"
        render_set(name, per_pair // len(names), size, folder, seed=51 + 3 * k, workers=2, progress=False)
        with open(folder / "manifest.csv", newline="") as f:
            rows += [{"path": f"{folder.name}/{r['path']}", "object": r["object"], "grasp": r["grasp"], "split": r["split"]} for r in csv.DictReader(f)]
    manifest = root / f"train-{train_set}.csv"
    with open(manifest, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=["path", "object", "grasp", "split"])
        writer.writeheader()
        writer.writerows(rows)
    return manifest


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--per-pair", type=int, default=20)
    parser.add_argument("--size", type=int, default=64)
    parser.add_argument("--epochs", type=int, default=10)
    parser.add_argument("--train-sets", default="ycb,ycb-varied,ycb+ycb-varied")
    parser.add_argument("--augment", default="paper,strong")
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args()

    from lfo.recognition.network import torch_before_gl

    torch_before_gl()
    from grasp_map.taxonomy import default_taxonomy
    from lfo.datasets import scan_dataset
    from lfo.recognition.train import TrainConfig, train_on_dataset
    from lfo.synth.run import render_set

    tax = default_taxonomy()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        tests = {}
        for name, seed in TEST_SETS:
            render_set(name, 8, args.size, Path(tmp) / name, seed=seed, workers=2, progress=False)
            tests[name] = scan_dataset(Path(tmp) / name / "manifest.csv", tax).items
        for train_set in args.train_sets.split(","):
            manifest = _training_manifest(train_set, args.per_pair, args.size, Path(tmp))
            for recipe in args.augment.split(","):
                config = TrainConfig(input_size=args.size, epochs=args.epochs, patience=3, seed=0, threads=args.threads, augment=recipe)
                start = time.perf_counter()
                model, _ = train_on_dataset(manifest, config, progress=False)
                seconds = time.perf_counter() - start
                scores = [s for name, _ in TEST_SETS for s in _scores(model, tests[name])]
                rows.append((train_set, recipe, model.metrics["valid_accuracy"], *scores, seconds))
    sizes = ", ".join(f"{len(tests[n])} {n}" for n, _ in TEST_SETS)
    print(f"train: {args.per_pair} per pair, {args.size} px, at most {args.epochs} epochs; test: {sizes} images")
    print("| training set | augmentation | validation | ycb-mimic | balanced | mimed-test | balanced | seconds |")
    print("|---|---|---|---|---|---|---|---|")
    for train_set, recipe, valid, acc, bal, macc, mbal, seconds in rows:
        print(f"| {train_set} | {recipe} | {valid:.3f} | {acc:.3f} | {bal:.3f} | {macc:.3f} | {mbal:.3f} | {seconds:.0f} |")


if __name__ == "__main__":
    main()
