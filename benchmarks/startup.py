"""Wall time of one `lfo teach` and one `lfo recognize` from the shell, start-up included.

    .venv/bin/python benchmarks/startup.py [--runs 5]

Each command runs once to warm the disk cache and the per-user IK seed-table cache, then
``--runs`` times; the table gives the median wall time. The peer in the same run is the
same command on the torch checkpoint (``--model lfo/models/default.pt``): the default
runs the ONNX export with onnxruntime and never imports torch. The image is the seed's
real photo when it is there, else a rendered one. Target (issue 15): teach <= 1.5 s.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LFO = ROOT / ".venv" / "bin" / "lfo"
CHECKPOINT = ROOT / "lfo" / "models" / "default.pt"


def _image(folder: Path) -> Path:
    photo = ROOT.parent / "shared" / "seed-data" / "sample_apple.jpg"
    if photo.is_file():
        return photo
    import numpy as np
    from PIL import Image

    path = folder / "hand.png"
    Image.fromarray(np.random.default_rng(0).integers(0, 256, (256, 256, 3), dtype=np.uint8)).save(path)
    return path


def _median_wall(argv: list[str], runs: int) -> float:
    subprocess.run(argv, check=True, capture_output=True)  # warm
    walls = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run(argv, check=True, capture_output=True)
        walls.append(time.perf_counter() - start)
    return statistics.median(walls)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        image = _image(Path(tmp))
        record = str(Path(tmp) / "r.yaml")
        teach = [str(LFO), "teach", "--image", str(image), "--instruction", "Pick up the apple", "-o", record]
        recognize = [str(LFO), "recognize", "--image", str(image), "--object", "apple"]
        rows = [
            ("lfo teach (physics check on)", teach),
            ("lfo teach --no-physics", teach + ["--no-physics"]),
            ("lfo recognize", recognize),
        ]
        print(f"median wall time of {args.runs} runs after one warm-up (s); image {image.name}")
        print(f"{'command':32s} {'onnxruntime':>12s} {'torch':>8s} {'torch / onnx':>13s}")
        for name, argv in rows:
            onnx = _median_wall(argv, args.runs)
            torch = _median_wall(argv + ["--model", str(CHECKPOINT)], args.runs)
            print(f"{name:32s} {onnx:12.2f} {torch:8.2f} {torch / onnx:13.2f}")


if __name__ == "__main__":
    main()
