"""Time per demonstration, split by stage, and batch throughput.

    .venv/bin/python benchmarks/teach.py [--n 40] [--robot panda]

Renders a set of demonstration images (ycb-mimic, 128 px, as many per pair as --n needs) once, then times
`Teacher.teach` on each (instruction "Pick up the <object>"), split into parsing, the CNN
forward, fusion, planning (strategy + IK for every waypoint) and writing the record.
Target: everything except the CNN adds at most 20 % on top of it (the median ratio).
Then `lfo teach --batch` on the same demonstrations with 1 and 2 workers, on local
processes and on Ray actors (a Ray instance started by the command), with the physics
check on and off (start-up included: each worker loads the ONNX model and the robots once),
and the same command on the first two demonstrations alone, whose time is taken as the
start-up (processes or Ray, the model, the robots) to give the steady rate a cluster adds.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=40, help="demonstrations (default 40)")
    parser.add_argument("--robot", default="panda")
    args = parser.parse_args()

    from lfo.recognition.network import torch_before_gl

    torch_before_gl()
    from lfo.affordance import AffordanceDB
    from lfo.skill.record import save_record
    from lfo.skill.scene import default_scene
    from lfo.skill.teach import Teacher
    from lfo.synth.run import render_set

    with tempfile.TemporaryDirectory() as tmp:
        data = Path(tmp) / "demos"
        per_pair = -(-args.n // 53)  # enough images of the 53 (object, grasp type) pairs for --n
        render_set("ycb-mimic", per_pair, 128, data, seed=3, workers=2, progress=False)
        rows = [line.split(",")[:3] for line in (data / "manifest.csv").read_text().splitlines()[1:]]
        demos = [(str(data / path), f"Pick up the {obj.replace('_', ' ')}") for path, obj, _ in rows][: args.n]
        teacher = Teacher(AffordanceDB.shipped())
        teacher.teach(demos[0][0], demos[0][1], args.robot, default_scene())  # warm: model, robot, IK tables
        stages = {k: [] for k in ("parse", "cnn", "fusion", "planning", "writing")}
        ratios = []
        for image, instruction in demos:
            result = teacher.teach(image, instruction, args.robot, default_scene())
            start = time.perf_counter()
            save_record(result.record, Path(tmp) / "record.yaml")
            seconds = {**result.timings.as_dict(), "writing": time.perf_counter() - start}
            for k in stages:
                stages[k].append(seconds[k])
            ratios.append((seconds["parse"] + seconds["fusion"] + seconds["planning"] + seconds["writing"]) / seconds["cnn"])
        print(f"teach on {args.robot}: {len(demos)} demonstrations, medians (ms)")
        print(f"{'stage':10s} {'median ms':>10s} {'vs CNN':>8s}")
        cnn = statistics.median(stages["cnn"])
        for k, v in stages.items():
            print(f"{k:10s} {statistics.median(v) * 1e3:10.2f} {statistics.median(v) / cnn:8.2f}")
        print(
            f"everything but the CNN, median ratio to the CNN forward: {statistics.median(ratios):.2f} (target <= 0.20)"
        )

        manifest, first_two = Path(tmp) / "batch.csv", Path(tmp) / "first_two.csv"
        manifest.write_text("image,instruction\n" + "".join(f"{i},{t}\n" for i, t in demos))
        first_two.write_text("image,instruction\n" + "".join(f"{i},{t}\n" for i, t in demos[:2]))
        lfo = Path(sys.executable).with_name("lfo")

        def batch(engine: str, physics: bool, workers: int, source: Path, name: str) -> tuple[float, int]:
            out = Path(tmp) / name
            command = [str(lfo), "teach", "--batch", str(source), "-o", str(out), "--robot", args.robot]
            command += ["--workers", str(workers), "--engine", engine, "--json"]
            command += [] if physics else ["--no-physics"]
            start = time.perf_counter()
            done = subprocess.run(command, capture_output=True, text=True, check=True)
            summary = json.loads(done.stdout)
            return time.perf_counter() - start, summary["done"] + summary["infeasible"]

        print(f"\nlfo teach --batch, {len(demos)} demonstrations (start-up included)")
        print("start s: the same command on the first two; steady: the other demonstrations over the time past it")
        print(
            f"{'engine':7s} {'physics':8s} {'workers':>7s} {'wall s':>7s} {'demos/s':>8s} {'vs 1 worker':>12s}"
            f" {'start s':>8s} {'steady/s':>9s} {'vs 1 worker':>12s}"
        )
        for engine in ("local", "ray"):
            for physics in (True, False):
                one = one_steady = None
                for workers in (1, 2):
                    tag = f"{engine}_{physics}_{workers}"
                    wall, taught = batch(engine, physics, workers, manifest, f"batch_{tag}")
                    start, _ = batch(engine, physics, workers, first_two, f"start_{tag}")
                    rate, steady = taught / wall, (taught - 2) / max(wall - start, 1e-9)
                    one, one_steady = one or rate, one_steady or steady
                    print(
                        f"{engine:7s} {'on' if physics else 'off':8s} {workers:7d} {wall:7.1f} {rate:8.2f} {rate / one:12.2f}"
                        f" {start:8.1f} {steady:9.2f} {steady / one_steady:12.2f}"
                    )


if __name__ == "__main__":
    main()
