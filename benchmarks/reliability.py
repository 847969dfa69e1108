"""How sure the recognizer is, measured on images it was not calibrated on.

Renders (seeded) test sets of the two training looks (``ycb``, ``ycb-varied``) and of the
held-out look (``ycb-mimic``), at another seed than training's and calibration's, renders the same randomised scenes without the hand (``no-hand``: the object alone;
``no-hand-empty``: nothing), generates no-hand images (plain colours, noise, gradients,
stripes), and reports for the model:

- the share of each set flagged ``image_unreliable`` (out-of-distribution score above the
  model's threshold), and the sample photo's score;
- accuracy and expected calibration error (ECE) of p(g|i), raw and calibrated; the accuracy
  on the images kept and on those flagged (a check worth having flags the wrong ones);
- top-1 of the shipped database's varied affordance fused with p(g|i), as ``lfo recognize``
  answers: without the reliability check, and with it (unreliable images answered by the
  affordance alone).

    .venv/bin/python benchmarks/reliability.py [--model CKPT] [--per-pair 8] [--photo FILE]
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import numpy as np


def no_hand_images(size: int, seed: int) -> np.ndarray:
    """40 images with no hand: 10 each of plain colours, uniform noise, gradients and stripes."""
    rng = np.random.default_rng(seed)
    out = [np.full((size, size, 3), rng.integers(0, 256, 3), np.uint8) for _ in range(10)]
    out += [rng.integers(0, 256, (size, size, 3)).astype(np.uint8) for _ in range(10)]
    ramp = np.linspace(0.0, 1.0, size)
    for i in range(10):
        a, b = rng.integers(0, 256, 3), rng.integers(0, 256, 3)
        t = ramp[:, None, None] if i % 2 else ramp[None, :, None]
        out.append(np.broadcast_to(a * (1 - t) + b * t, (size, size, 3)).astype(np.uint8))
    for i in range(10):
        width, a, b = rng.integers(2, 20), rng.integers(0, 256, 3), rng.integers(0, 256, 3)
        bands = ((np.arange(size) // width) % 2).astype(bool)
        mask = (bands[:, None] if i % 2 else bands[None, :])[..., None]
        out.append(np.broadcast_to(np.where(mask, a, b), (size, size, 3)).astype(np.uint8))
    return np.stack(out)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", help="checkpoint (default: the shipped model)")
    parser.add_argument("--per-pair", type=int, default=8, help="images per (object, grasp type) pair of each set")
    parser.add_argument("--photo", default="../shared/seed-data/sample_apple.jpg", help="a real photo to score")
    parser.add_argument("--seed", type=int, default=31)
    args = parser.parse_args()

    from lfo.recognition.network import torch_before_gl

    torch_before_gl()
    from lfo.affordance import AffordanceDB
    from lfo.datasets import scan_dataset
    from lfo.recognition.images import load_image
    from lfo.recognition.recognize import fuse_one
    from lfo.recognition.recognizer import Recognizer
    from lfo.recognition.reliability import expected_calibration_error, softmax
    from lfo.recognition.train import load_set
    from lfo.synth.run import render_set

    model = Recognizer.load(args.model)
    if model.calibration is None:
        raise SystemExit(f"{model.source}: no calibration (run lfo calibrate)")
    db = AffordanceDB.shipped()
    tax = db.taxonomy
    print(f"model {model.source}: temperature {model.calibration.temperature:.3f}, threshold {model.calibration.threshold:.3f}")
    rows, empty_rows = [], []
    with tempfile.TemporaryDirectory() as tmp:
        # the looks with a hand, then the rendered scenes without it
        for look in ("ycb", "ycb-varied", "ycb-mimic", "no-hand", "no-hand-empty"):
            folder = Path(tmp) / look
            render_set(look, args.per_pair, model.input_size, folder, seed=args.seed, workers=2, progress=False)
            items = scan_dataset(folder / "manifest.csv", tax).items
            data = load_set(items, model.classes, model.input_size, progress=False)
            if look.startswith("no-hand"):
                empty_rows.append((look, len(data.images), float(np.mean(~model.assess(data.images).reliable))))
                continue
            objects = [i.object for i in items if i.grasp in model.classes]
            rows.append(_measure(look, model, data, objects, db, fuse_one, softmax, expected_calibration_error))
    no_hand = no_hand_images(model.input_size, args.seed)
    evidence = model.assess(no_hand)
    print(f"\n{'set':12s} {'images':>6s} {'flagged':>8s} {'acc raw':>8s} {'kept':>6s} {'flagged':>8s} {'ECE raw':>8s} "
          f"{'ECE cal':>8s} {'fused, no check':>16s} {'fused, checked':>15s}")
    for r in rows:
        print(f"{r['set']:12s} {r['n']:6d} {r['flagged']:8.3f} {r['acc']:8.3f} {r['acc_kept']:6.3f} {r['acc_flagged']:8.3f} "
              f"{r['ece_raw']:8.3f} {r['ece_cal']:8.3f} {r['fused']:16.3f} {r['checked']:15.3f}")
    for look, n, flagged in empty_rows:
        print(f"{look:12s} {n:6d} {flagged:8.3f}")
    print(f"{'no hand':12s} {len(no_hand):6d} {np.mean(~evidence.reliable):8.3f}")
    kinds = ("plain colours", "noise", "gradients", "stripes")
    print("  no hand, flagged per kind: " + ", ".join(
        f"{k} {np.mean(~evidence.reliable[i * 10:(i + 1) * 10]):.1f}" for i, k in enumerate(kinds)))
    photo = Path(args.photo)
    if photo.is_file():
        e = model.assess(load_image(photo, model.input_size))
        top = model.classes[int(e.p[0].argmax())]
        no_hand = "" if e.p_no_hand is None else f", p(no hand) {e.p_no_hand[0]:.2f}"
        print(f"photo {photo.name}: score {e.scores[0]:.3f}{no_hand} ({'flagged' if not e.reliable[0] else 'not flagged'}), "
              f"CNN top-1 {top} (p = {e.p[0].max():.2f})")


def _measure(look, model, data, objects, db, fuse_one, softmax, ece) -> dict:
    features, logits = model.features_and_logits(data.images)
    evidence = model.evidence(features, logits)
    raw, calibrated = softmax(logits), evidence.p
    truth = [model.classes[y] for y in data.labels]
    fused = [fuse_one(model, p, db, o, "varied", "").grasp_type for p, o in zip(raw, objects, strict=True)]
    checked = [
        fuse_one(model, p, db, o, "varied", "", check).grasp_type
        for p, o, check in zip(calibrated, objects, evidence.checks(), strict=True)
    ]
    right, flagged = raw.argmax(1) == data.labels, ~evidence.reliable
    return {
        "set": look,
        "n": len(truth),
        "flagged": float(np.mean(flagged)),
        "acc": float(np.mean(right)),
        "acc_kept": float(np.mean(right[~flagged])) if (~flagged).any() else float("nan"),
        "acc_flagged": float(np.mean(right[flagged])) if flagged.any() else float("nan"),
        "ece_raw": ece(raw, data.labels),
        "ece_cal": ece(calibrated, data.labels),
        "fused": float(np.mean([a == b for a, b in zip(fused, truth, strict=True)])),
        "checked": float(np.mean([a == b for a, b in zip(checked, truth, strict=True)])),
    }


if __name__ == "__main__":
    main()
