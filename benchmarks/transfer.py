"""Transfer to a look never trained on: the proxy for real photos, per training recipe.

Each recipe trains a fresh CNN on the ``ycb`` look (seed 51) and is tested on ``ycb-mimic``
(other colours, textures, proportions; seed 52), CNN-only. Small by default so that a
comparison runs in minutes on 2 cores; the numbers rank recipes, they are not the shipped
model's.

    .venv/bin/python benchmarks/transfer.py [--per-pair 20] [--size 64] [--epochs 10] [--augment paper,strong]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--per-pair", type=int, default=20)
    parser.add_argument("--size", type=int, default=64)
    parser.add_argument("--epochs", type=int, default=10)
    parser.add_argument("--augment", default="paper,strong")
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args()

    from lfo.recognition.network import torch_before_gl

    torch_before_gl()
    from grasp_map.taxonomy import default_taxonomy
    from lfo.datasets import scan_dataset
    from lfo.recognition.train import TrainConfig, load_set, train_on_dataset
    from lfo.synth.run import render_set

    tax = default_taxonomy()
    with tempfile.TemporaryDirectory() as tmp:
        train_dir, test_dir = Path(tmp) / "ycb", Path(tmp) / "mimic"
        render_set("ycb", args.per_pair, args.size, train_dir, seed=51, workers=2, progress=False)
        render_set("ycb-mimic", 8, args.size, test_dir, seed=52, workers=2, progress=False)
        test_items = scan_dataset(test_dir / "manifest.csv", tax).items
        rows = []
        for recipe in args.augment.split(","):
            config = TrainConfig(input_size=args.size, epochs=args.epochs, patience=3, seed=0, threads=args.threads, augment=recipe)
            start = time.perf_counter()
            model, _ = train_on_dataset(train_dir / "manifest.csv", config, progress=False)
            seconds = time.perf_counter() - start
            test = load_set(test_items, model.classes, model.input_size, False)
            answer = model.probabilities(test.images).argmax(1)
            recalls = [np.mean(answer[test.labels == c] == c) for c in np.unique(test.labels)]
            rows.append((recipe, model.metrics["valid_accuracy"], float(np.mean(answer == test.labels)), float(np.mean(recalls)), seconds))
    print(f"train: ycb, {args.per_pair} per pair, {args.size} px, at most {args.epochs} epochs; test: {len(test_items)} ycb-mimic images")
    print(f"{'augmentation':>12s} {'valid (ycb)':>12s} {'ycb-mimic':>10s} {'balanced':>9s} {'seconds':>8s}")
    for recipe, valid, acc, balanced, seconds in rows:
        print(f"{recipe:>12s} {valid:12.3f} {acc:10.3f} {balanced:9.3f} {seconds:8.0f}")


if __name__ == "__main__":
    main()
