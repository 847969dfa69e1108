"""Synthetic image rendering speed at 128 px: per process and with 2 workers.

    .venv/bin/python benchmarks/synth.py [--size 128] [--images 400] [--per-pair 20]

Prints a table: the bare MuJoCo render of the hand scene (the floor any renderer of this
scene pays), lfo's full per-image path (posture, object, camera, lights, render), the same
plus PNG encoding, and a whole `render_set` run with 1 and 2 worker processes (start-up
included, and the steady rate once the workers are up). Medians over repeats.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time


def _rate(fn, n: int, repeats: int) -> float:
    """Median images/s of ``repeats`` runs of ``n`` calls of ``fn``."""
    rates = []
    for _ in range(repeats):
        start = time.perf_counter()
        for i in range(n):
            fn(i)
        rates.append(n / (time.perf_counter() - start))
    return statistics.median(rates)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=128)
    parser.add_argument("--images", type=int, default=400, help="images per timed repeat")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--per-pair", type=int, default=20, help="images per pair in the render_set runs")
    args = parser.parse_args()

    from lfo_base.gl import select_backend

    backend = select_backend()
    from lfo.synth.render import GraspRenderer
    from lfo.synth.run import _png, build_plan, render_set

    spec, _, items = build_plan("ycb", 8, 0, None)
    renderer = GraspRenderer(args.size)
    for item in items:  # warm every hold, as a long run would
        renderer.render(item, spec)
    scene = renderer.scene
    mj = scene._mj

    def bare(i):
        scene._renderer.update_scene(scene.data, camera=scene._camera, scene_option=scene._option)
        scene._renderer.render()

    def full(i):
        renderer.render(items[i % len(items)], spec)

    def full_png(i):
        _png(renderer.render(items[i % len(items)], spec))

    rows = [
        ("MuJoCo update_scene + render (bare)", _rate(bare, args.images, args.repeats)),
        ("lfo render (posture, object, camera, render)", _rate(full, args.images, args.repeats)),
        ("lfo render + PNG encode", _rate(full_png, args.images, args.repeats)),
    ]
    renderer.close()
    del mj
    for workers in (1, 2):
        with tempfile.TemporaryDirectory() as out:
            report = render_set("ycb", args.per_pair, args.size, out, seed=0, workers=workers, progress=False)
        rows.append(
            (
                f"render_set ycb x{args.per_pair} per pair, {workers} worker(s), start-up included",
                report.rendered / report.seconds,
            )
        )
    best = rows[0][1]
    print(f"synthetic rendering, {args.size} px, MUJOCO_GL={backend}, shadows off; medians of {args.repeats}")
    print(f"{'path':62s} {'images/s':>9s} {'vs bare':>8s}")
    for name, rate in rows:
        print(f"{name:62s} {rate:9.1f} {rate / best:8.2f}")


if __name__ == "__main__":
    main()
