"""Does a bundled hand-landmark model see the synthetic hand? The first question of a keypoint
route (21 landmarks from the image, classified by a model trained on the simulated hand's
joints): on the renders the proxy tests with, the landmark model must find a hand.

It runs MediaPipe's hand landmark model (``hand_landmark_full.tflite``, in the
``mediapipe==0.10.21`` wheel; the current release ships none) with the TFLite runtime
``ai-edge-litert`` on the whole square image, as the project's recognizer sees it (no palm
detector: that is the crop a hand box gives), and prints per set the model's hand-presence
score and how often it passes 0.5. Neither is a project dependency; get them with

    .venv/bin/pip install ai-edge-litert
    .venv/bin/pip download --no-deps mediapipe==0.10.21 -d /tmp/mp
    unzip -j /tmp/mp/mediapipe-0.10.21-*.whl mediapipe/modules/hand_landmark/hand_landmark_full.tflite -d /tmp/mp

then ``.venv/bin/python benchmarks/keypoints.py --model /tmp/mp/hand_landmark_full.tflite
[--per-pair 2] [--photos DIR]`` (``--photos``: a folder of your own hand photos beside them).
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import numpy as np

SETS = (("ycb", 61), ("ycb-varied", 62), ("ycb-mimic", 63))
INPUT = 224  # px: the landmark model's square input


def _presence(interpreter, paths) -> np.ndarray:
    """The landmark model's hand-presence score of each image (0-1)."""
    from PIL import Image

    inputs, outputs = interpreter.get_input_details(), interpreter.get_output_details()
    presence = next(o for o in outputs if list(o["shape"]) == [1, 1])  # the first (1, 1) output
    scores = []
    for path in paths:
        image = np.asarray(Image.open(path).convert("RGB").resize((INPUT, INPUT)), dtype=np.float32) / 255.0
        interpreter.set_tensor(inputs[0]["index"], image[None])
        interpreter.invoke()
        scores.append(float(interpreter.get_tensor(presence["index"]).ravel()[0]))
    return np.asarray(scores)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", required=True, help="hand_landmark_full.tflite")
    parser.add_argument("--per-pair", type=int, default=2)
    parser.add_argument("--photos", help="a folder of photos (jpg, png) to score beside the renders")
    args = parser.parse_args()
    from ai_edge_litert.interpreter import Interpreter

    from lfo.synth.run import render_set

    interpreter = Interpreter(model_path=args.model)
    interpreter.allocate_tensors()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, seed in SETS:
            render_set(name, args.per_pair, INPUT, Path(tmp) / name, seed=seed, workers=2, progress=False)
            rows.append((name, _presence(interpreter, sorted((Path(tmp) / name).rglob("*.png")))))
    if args.photos:
        photos = sorted(p for p in Path(args.photos).iterdir() if p.suffix.lower() in (".jpg", ".jpeg", ".png"))
        rows.append((f"photos in {Path(args.photos).name}", _presence(interpreter, photos)))
    print("| images | count | presence median | presence >= 0.5 |")
    print("|---|---|---|---|")
    for name, scores in rows:
        print(f"| {name} | {len(scores)} | {np.median(scores):.3f} | {np.mean(scores >= 0.5):.2f} |")


if __name__ == "__main__":
    main()
