"""What a few labelled photos of a new look buy: fine-tuning the shipped model (lfo train --init).

The proxy for a user's photos is a look the model was never trained on (``ycb-mimic``):
N images per grasp type from one render (seed 41) fine-tune the shipped model; accuracy is
measured on another render of that look (seed 42). N = 0 is the model as shipped.

    .venv/bin/python benchmarks/finetune.py [--per-type 2,5,10] [--epochs 8] [--lr 1e-4]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from importlib import resources
from pathlib import Path

import numpy as np


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--per-type", default="2,5,10")
    parser.add_argument("--epochs", type=int, default=8)
    parser.add_argument("--lr", type=float, default=1e-4)
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args()

    from lfo.recognition.network import torch_before_gl

    torch_before_gl()
    from grasp_map.taxonomy import default_taxonomy
    from lfo.datasets import scan_dataset
    from lfo.recognition.recognizer import Recognizer
    from lfo.recognition.train import TrainConfig, load_set, train_on_dataset
    from lfo.synth.run import render_set

    shipped = str(resources.files("lfo").joinpath("models", "default.pt"))
    model = Recognizer.load(shipped)
    with tempfile.TemporaryDirectory() as tmp:
        pool, test = Path(tmp) / "pool", Path(tmp) / "test"
        render_set("ycb-mimic", 12, model.input_size, pool, seed=41, workers=2, progress=False)
        render_set("ycb-mimic", 8, model.input_size, test, seed=42, workers=2, progress=False)
        rows_csv = (pool / "manifest.csv").read_text().splitlines()
        split = rows_csv[0].split(",").index("split")  # a user's photos have no split: a seeded hold-out validates
        lines = [",".join(v for i, v in enumerate(r.split(",")) if i != split) for r in rows_csv]
        (pool / "photos.csv").write_text("\n".join(lines) + "\n")
        test_set = load_set(scan_dataset(test / "manifest.csv", default_taxonomy()).items, model.classes, model.input_size, False)

        def accuracy(recognizer) -> float:
            return float(np.mean(recognizer.probabilities(test_set.images).argmax(1) == test_set.labels))

        rows = [(0, 0, accuracy(model), 0.0)]
        for n in [int(v) for v in args.per_type.split(",")]:
            config = TrainConfig(init=shipped, epochs=args.epochs, patience=3, lr=args.lr, seed=0, threads=args.threads)
            start = time.perf_counter()
            tuned, _ = train_on_dataset(pool / "photos.csv", config, per_type=n, progress=False)
            rows.append((n, tuned.metrics["n_train"], accuracy(tuned), time.perf_counter() - start))
    print(f"fine-tuning {Path(shipped).name} on ycb-mimic (seed 41), tested on {len(test_set.labels)} other ycb-mimic images (seed 42)")
    print(f"{'photos per type':>15s} {'training images':>15s} {'CNN accuracy':>13s} {'seconds':>8s}")
    for n, images, acc, seconds in rows:
        print(f"{n:15d} {images:15d} {acc:13.3f} {seconds:8.0f}")


if __name__ == "__main__":
    main()
