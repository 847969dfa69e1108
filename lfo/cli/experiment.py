"""``lfo experiment``: the paper's experiments on the synthetic sets, one command each."""

from __future__ import annotations

import os

from lfo.cli.values import integer, positive, seed

NAMES = ("dataset-size", "five-methods", "heterogeneity", "mimed")


def register(commands) -> None:
    p = commands.add_parser(
        "experiment",
        help="reproduce one of the paper's experiments (results.json, summary.md, plots)",
        description="Renders the synthetic sets it needs into --data (resumable, shareable between "
        "experiments), trains the CNN (cached) unless --model is given, and writes results.json, "
        "summary.md and PNG plots into --out.",
    )
    p.add_argument("name", choices=NAMES, help="which experiment")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--data", help="folder for rendered sets and trained models (default: OUT/data)")
    p.add_argument(
        "--model", metavar="CKPT", help="use this CNN instead of training one (five-methods, heterogeneity, mimed)"
    )
    p.add_argument("--size", type=integer(16, 1024), default=128, help="image size in pixels (default 128)")
    p.add_argument("--per-pair-train", type=integer(1), default=60, help="training images per (object, grasp) pair")
    p.add_argument("--per-pair-test", type=integer(1), default=40, help="test pool images per (object, grasp) pair")
    p.add_argument("--sets", type=integer(1), default=100, help="number of random test datasets (default 100)")
    p.add_argument(
        "--per-object", type=integer(1), default=100, help="images per object in a test dataset (default 100)"
    )
    p.add_argument(
        "--concentration",
        type=positive,
        default=10.0,
        help="Dirichlet concentration of each test dataset's grasp frequencies around the reference affordance",
    )
    p.add_argument("--sizes", default="10,50,100,500,1000", help="dataset-size: training images per grasp type")
    p.add_argument("--size-test-sets", type=integer(1), default=10, help="dataset-size: test sets per CNN")
    p.add_argument(
        "--size-test-per-type", type=integer(1), default=100, help="dataset-size: test images per grasp type"
    )
    p.add_argument("--epochs", type=integer(1), default=30, help="at most this many training epochs (default 30)")
    p.add_argument("--patience", type=integer(1), default=3, help="early-stopping patience in epochs (default 3)")
    p.add_argument("--seed", type=seed, default=0)
    p.add_argument("--workers", type=integer(1), default=min(2, os.cpu_count() or 1), help="render processes")
    p.add_argument("--threads", type=integer(1), default=os.cpu_count(), help="torch CPU threads")
    p.add_argument("--quick", action="store_true", help="the same code at toy size, in seconds")
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(run=run_experiment)


def run_experiment(args) -> int:
    from lfo.experiments import paper
    from lfo_base.errors import InputError, NotFoundError

    try:
        sizes = tuple(int(s) for s in args.sizes.split(",") if s.strip())
    except ValueError:
        raise InputError(f"--sizes: {args.sizes!r} is not a comma-separated list of integers") from None
    if not sizes or min(sizes) < 1:
        raise InputError("--sizes must list positive integers")
    for flag, folder in (("--out", args.out), ("--data", args.data)):
        if folder and os.path.exists(folder) and not os.path.isdir(folder):
            raise InputError(f"{flag} {folder}: exists and is not a folder")
    if args.model and not os.path.isfile(args.model):
        raise NotFoundError(f"--model {args.model}: file does not exist")
    config = paper.ExperimentConfig(
        out=args.out,
        data=args.data,
        size=args.size,
        per_pair_train=args.per_pair_train,
        per_pair_test=args.per_pair_test,
        sets=args.sets,
        per_object=args.per_object,
        concentration=args.concentration,
        epochs=args.epochs,
        patience=args.patience,
        seed=args.seed,
        workers=args.workers,
        threads=args.threads,
        model=args.model,
        sizes=sizes,
        size_test_sets=args.size_test_sets,
        size_test_per_type=args.size_test_per_type,
        progress=not args.quiet,
    )
    if args.quick:
        config = paper.quick(config)
    run = {
        "dataset-size": paper.dataset_size,
        "five-methods": paper.five_methods,
        "heterogeneity": paper.heterogeneity_experiment,
        "mimed": paper.mimed,
    }[args.name]
    results = run(config)
    print((os.path.join(args.out, "summary.md")) + ":")
    with open(os.path.join(args.out, "summary.md"), encoding="utf-8") as f:
        print(f.read())
    computed = [s for s in results["stages"] if s["status"] not in ("reused", "given")]
    print(
        f"({results['seconds']:.0f} s; {len(results['stages']) - len(computed)} stages reused from {config.data_dir}, "
        f"{len(computed)} computed: {', '.join(s['stage'] for s in computed) or 'none'})"
    )
    return 0
