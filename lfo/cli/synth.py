"""``lfo synth``: render the synthetic image sets (ycb, ycb-mimic, mimed-train, mimed-test)."""

from __future__ import annotations

import os

from lfo.cli.values import add_engine, integer, seed


def register(commands) -> None:
    from lfo.synth.sets import SET_NAMES

    p = commands.add_parser(
        "synth",
        help="render synthetic first-person grasp images (or a --preview contact sheet)",
        description="Render images of the MyoHand holding object stand-ins, in the sample code's folder layout "
        "OUT/<split>/<GraspLabel>/<object>_<index>.png with OUT/manifest.csv. Reruns resume. "
        "Exit code 5: no offscreen OpenGL.",
    )
    p.add_argument("--set", required=True, choices=SET_NAMES, help="which set to render")
    p.add_argument("--out", required=True, help="output folder (or the PNG file with --preview)")
    p.add_argument("--per-pair", type=integer(1), default=20, help="images per (object, grasp type) pair (default 20)")
    p.add_argument("--size", type=integer(16, 1024), default=128, help="image size in pixels (default 128)")
    p.add_argument("--seed", type=seed, default=0, help="random seed (default 0)")
    p.add_argument("--workers", type=integer(1), default=min(2, os.cpu_count() or 1), help="render processes (or Ray actors)")
    add_engine(p)
    p.add_argument("--splits", help="split fractions, e.g. train=0.8,valid=0.2 (default: the set's)")
    p.add_argument("--db", metavar="FILE", help="affordance database whose support is rendered")
    p.add_argument("--preview", action="store_true", help="write one contact sheet PNG to --out instead")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(run=run_synth)


def run_synth(args) -> int:
    from lfo.affordance import resolve_db

    db = resolve_db(args.db, paper=True)
    if args.preview:
        from lfo.synth.preview import render_preview

        path = render_preview(args.set, args.out, size=args.size, seed=args.seed, db=db)
        print(f"wrote {path}")
        return 0
    from lfo.synth.run import render_set
    from lfo_base.jobs import check_engine

    check_engine(args.engine, args.address)

    report = render_set(
        args.set,
        args.per_pair,
        args.size,
        args.out,
        seed=args.seed,
        workers=args.workers,
        splits=args.splits,
        progress=not args.quiet,
        db=db,
        engine=args.engine,
        address=args.address,
    )
    rate = report.rendered / report.seconds if report.seconds > 0 and report.rendered else 0.0
    print(
        f"{report.out}: {report.total} images ({report.rendered} rendered, {report.skipped} already there"
        + (
            f", {report.unfinished_removed} unfinished files of an interrupted run removed"
            if report.unfinished_removed
            else ""
        )
        + ") "
        f"in {report.seconds:.1f} s ({rate:.0f} images/s); manifest {report.out / 'manifest.csv'}"
    )
    return 0
