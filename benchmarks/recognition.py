"""Recognizer speed: CNN forward, fusion throughput, scoring test sets, recognise overhead.

    .venv/bin/python benchmarks/recognition.py [--threads 2] [--repeats 5]

Rows (medians over repeats, all in this process):
- the default model's forward pass, batch 1 and batch 32 (images/s);
- fusion p(g|i,o) for N x 13 arrays (posteriors/s);
- scoring 100 test datasets x 5 methods from cached p(g|i) (seconds; target under 1 s);
- recognising one photo-like 640 x 480 JPEG (decode, resize, CNN, affordance lookup,
  fusion) against the bare forward pass of an already decoded image (ratio; target at
  most 1.2);
- ``lfo recognize --image FOLDER`` from the shell on 200 photo-like PNGs at the model's
  input size, start-up included (images/s; target at least 100).
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np


def _median_seconds(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()

    import torch
    from PIL import Image, ImageFilter

    from lfo.affordance import AffordanceDB
    from lfo.experiments.scoring import Pool, sample_test_sets, score
    from lfo.fusion import fuse
    from lfo.recognition.recognize import recognize_file
    from lfo.recognition.recognizer import Recognizer

    torch.set_num_threads(args.threads)
    model = Recognizer.load()
    db = AffordanceDB.shipped()
    size = model.input_size
    rng = np.random.default_rng(0)
    one = rng.integers(0, 255, (1, size, size, 3), dtype=np.uint8)
    batch = rng.integers(0, 255, (32, size, size, 3), dtype=np.uint8)
    model.probabilities(batch)  # warm up
    forward_1 = _median_seconds(lambda: model.probabilities(one), args.repeats * 4)
    forward_32 = _median_seconds(lambda: model.probabilities(batch), args.repeats)

    n = 100_000
    p_image = rng.dirichlet(np.ones(13), n)
    p_object = rng.dirichlet(np.ones(13), n) * (rng.random((n, 13)) < 0.3)
    p_object[:, 0] += 1e-3
    fusion = _median_seconds(lambda: fuse(p_image, p_object), args.repeats)

    pool_n = 2120
    objects = rng.integers(0, 21, pool_n)
    reference = db.matrix(db.keys())
    grasps = np.array([rng.choice(np.flatnonzero(reference[o] > 0)) for o in objects])
    pool = Pool(tuple(db.keys()), objects, grasps, rng.dirichlet(np.ones(13), pool_n))
    sets = sample_test_sets(pool, reference, 100, 100, seed=0)
    scoring = _median_seconds(lambda: score(pool, sets, None, 0), args.repeats)

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "photo.jpg"
        # A photo-like picture (smooth, not white noise, which JPEG decodes far more slowly).
        noise = Image.fromarray(rng.integers(0, 255, (480, 640, 3), dtype=np.uint8))
        noise.filter(ImageFilter.GaussianBlur(6)).save(path, quality=90)
        recognize_file(model, path, db, "the red apple")
        # Interleaved, so that the shared machine's drift affects both alike.
        bare_t, full_t = [], []
        for _ in range(args.repeats * 8):
            start = time.perf_counter()
            model.probabilities(one)
            bare_t.append(time.perf_counter() - start)
            start = time.perf_counter()
            recognize_file(model, path, db, "the red apple")
            full_t.append(time.perf_counter() - start)
        full, bare = statistics.median(full_t), statistics.median(bare_t)

        folder = Path(tmp) / "folder"
        folder.mkdir()
        for i in range(200):
            picture = Image.fromarray(rng.integers(0, 255, (size, size, 3), dtype=np.uint8))
            picture.filter(ImageFilter.GaussianBlur(2)).save(folder / f"{i:03d}.png")
        command = [str(Path(sys.executable).with_name("lfo")), "recognize", "--image", str(folder), "--json"]
        run = lambda: subprocess.run(command, capture_output=True, check=True)  # noqa: E731
        run()
        folder_seconds = _median_seconds(run, 3)

    print(f"recognizer: {model.backbone} {size} px, {args.threads} threads; medians of {args.repeats}+ repeats")
    print(f"{'measure':58s} {'value':>12s}")
    print(f"{'CNN forward, batch 1 (images/s)':58s} {1 / forward_1:12.1f}")
    print(f"{'CNN forward, batch 32 (images/s)':58s} {32 / forward_32:12.1f}")
    print(f"{f'fusion of {n} x 13 arrays (posteriors/s)':58s} {n / fusion:12.0f}")
    print(f"{'scoring 100 test sets x 5 methods, cached p(g|i) (s)':58s} {scoring:12.3f}")
    print(f"{'recognise one 640x480 JPEG (ms)':58s} {full * 1e3:12.1f}")
    print(f"{'  ratio to the bare batch-1 forward, interleaved (target <= 1.2)':58s} {full / bare:12.2f}")
    print(f"{'lfo recognize on a folder of 200, start-up included (images/s)':58s} {200 / folder_seconds:12.1f}")


if __name__ == "__main__":
    main()
