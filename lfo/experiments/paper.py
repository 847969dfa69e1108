"""The paper's four experiments, each one command (`lfo experiment NAME`).

Every experiment renders the synthetic sets it needs into ``data`` (resumable, shared
between experiments), trains the CNN it needs there (cached by its arguments) unless a
``model`` is given, computes every test image's p(g|i) once, and writes ``results.json``,
``summary.md`` and PNG plots into ``out``.
"""

from __future__ import annotations

import hashlib
import json
import os
import sys
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import numpy as np

from lfo.experiments.scoring import Pool, paired_table, sample_test_sets, score
from lfo.fusion import METHODS
from lfo_base.atomic import write_atomic

TITLES = {
    "cnn": "CNN only",
    "uniform": "Uni. Aff. only",
    "varied": "Var. Aff. only",
    "cnn+uniform": "Uni. Aff.",
    "cnn+varied": "Var. Aff.",
}


@dataclass(frozen=True)
class ExperimentConfig:
    out: str
    data: str | None = None
    size: int = 128
    per_pair_train: int = 60
    per_pair_test: int = 40
    sets: int = 100
    per_object: int = 100
    concentration: float = 10.0
    epochs: int = 30
    patience: int = 3
    batch: int = 32
    seed: int = 0
    workers: int = 2
    threads: int | None = None
    model: str | None = None
    sizes: tuple[int, ...] = (10, 50, 100, 500, 1000)
    size_test_sets: int = 10
    size_test_per_type: int = 100
    progress: bool = True
    quick: bool = False
    # what each stage did in this run (reused from the data folder, or computed): the resume report
    stages: list = field(default_factory=list, compare=False, repr=False)

    @property
    def data_dir(self) -> Path:
        return Path(self.data) if self.data else Path(self.out) / "data"


QUICK = dict(
    size=32,
    per_pair_train=6,
    per_pair_test=4,
    sets=10,
    per_object=10,
    epochs=2,
    patience=1,
    sizes=(2, 4),
    size_test_sets=3,
    size_test_per_type=5,
)


def quick(config: ExperimentConfig) -> ExperimentConfig:
    """The same experiment at toy size (seconds, for tests and smoke checks)."""
    return replace(config, quick=True, **QUICK)


# -- data, model, predictions ------------------------------------------------------------
def ensure_set(set_name: str, per_pair: int, config: ExperimentConfig) -> Path:
    from lfo.recognition.network import torch_before_gl
    from lfo.synth.run import render_set

    torch_before_gl()  # experiments render and train in one process

    folder = config.data_dir / f"{set_name}_{config.size}px_{per_pair}_seed{config.seed}"
    report = render_set(
        set_name, per_pair, config.size, folder, seed=config.seed, workers=config.workers, progress=config.progress
    )
    if report.rendered == 0:
        status = "reused"
    elif report.skipped or report.unfinished_removed:
        status = f"resumed: {report.rendered} images rendered, {report.skipped} already there"
    else:
        status = f"rendered {report.rendered} images"
    _stage(config, f"set {folder.name}", status)
    return folder / "manifest.csv"


def ensure_model(set_name: str, per_pair: int, config: ExperimentConfig, per_type: int | None = None):
    """The CNN trained on ``set_name`` (cached in the data folder by its arguments)."""
    from lfo.recognition.recognizer import Recognizer
    from lfo.recognition.train import TrainConfig, train_on_dataset

    if config.model and per_type is None:
        _stage(config, f"model {config.model}", "given")
        return Recognizer.load(config.model)
    manifest = ensure_set(set_name, per_pair, config)
    recipe = TrainConfig(
        input_size=config.size,
        epochs=config.epochs,
        patience=config.patience,
        batch_size=config.batch,
        seed=config.seed,
        threads=config.threads,
    )
    key = hashlib.sha256(
        json.dumps([set_name, per_pair, per_type, asdict(recipe)], sort_keys=True).encode()
    ).hexdigest()
    path = config.data_dir / "models" / f"{set_name}_{per_type or 'all'}_{key[:10]}.pt"
    if path.exists():
        _stage(config, f"model {path.name}", "reused")
        return Recognizer.load(path)
    recognizer, _ = train_on_dataset(manifest, recipe, per_type=per_type, progress=config.progress, label=set_name)
    path.parent.mkdir(parents=True, exist_ok=True)
    recognizer.save(path)
    recognizer.source = str(path)
    _stage(config, f"model {path.name}", "trained")
    return recognizer


def predict_pool(recognizer, manifest: Path, config: ExperimentConfig) -> Pool:
    """p(g|i) of every image of a rendered test set, computed once and cached next to it."""
    from grasp_map.taxonomy import default_taxonomy
    from lfo.datasets import scan_dataset
    from lfo.recognition.train import load_set

    tax = default_taxonomy()
    items = scan_dataset(manifest, tax).items
    source = Path(recognizer.source)
    model_id = hashlib.sha256(source.read_bytes() if source.is_file() else recognizer.source.encode()).hexdigest()
    cache = manifest.parent / f"predictions_{model_id[:12]}.npz"
    objects = tuple(sorted({i.object for i in items}))
    if cache.exists():
        _stage(config, f"predictions {manifest.parent.name}/{cache.name}", "reused")
        data = np.load(cache, allow_pickle=False)
        return Pool(tuple(data["objects"].tolist()), data["object_index"], data["grasp_index"], data["probs"])
    classes = tuple(g for g in tax.ids)
    decoded = load_set(items, classes, recognizer.input_size, config.progress, "load test")
    probs = recognizer.to_taxonomy(recognizer.probabilities(decoded.images), tax)
    kept = [i for i in items if str(i.path) not in {p for p, _ in decoded.skipped}]
    object_index = np.asarray([objects.index(i.object) for i in kept])
    grasp_index = np.asarray([tax.index(i.grasp) for i in kept])
    import io

    buffer = io.BytesIO()
    np.savez(buffer, objects=np.asarray(objects), object_index=object_index, grasp_index=grasp_index, probs=probs)
    write_atomic(cache, buffer.getvalue(), backup=False)
    _stage(config, f"predictions {manifest.parent.name}/{cache.name}", "computed")
    return Pool(objects, object_index, grasp_index, probs)


def reference_affordance(pool: Pool) -> np.ndarray:
    """(n_objects, G) shipped varied affordance of the pool's objects (the grasp frequencies of test sets)."""
    from lfo.affordance import AffordanceDB

    db = AffordanceDB.shipped()
    return db.matrix(pool.objects)


# -- experiments -------------------------------------------------------------------------
def _paper_eval(train_set: str, test_set: str, config: ExperimentConfig) -> tuple[dict, object, Pool]:
    recognizer = ensure_model(train_set, config.per_pair_train, config)
    pool = predict_pool(recognizer, ensure_set(test_set, config.per_pair_test, config), config)
    from grasp_map.taxonomy import default_taxonomy

    prior = recognizer.prior_in(default_taxonomy())
    sets = sample_test_sets(
        pool, reference_affordance(pool), config.sets, config.per_object, config.seed, config.concentration
    )
    return score(pool, sets, prior, config.seed), recognizer, pool


def five_methods(
    config: ExperimentConfig, train_set: str = "ycb", test_set: str = "ycb-mimic", name: str = "five-methods"
) -> dict:
    start = time.perf_counter()
    _begin(config)
    scored, recognizer, pool = _paper_eval(train_set, test_set, config)
    acc = scored["accuracy"]
    summary = {m: _stats(acc[m]) for m in METHODS}
    results = {
        "experiment": name,
        "train_set": train_set,
        "test_set": test_set,
        "config": _config_dict(config),
        "model": _model_dict(recognizer),
        "n_test_images": int(len(pool.grasp_index)),
        "accuracy": summary,
        "paired_vs_cnn+varied": paired_table(acc),
        "per_set_accuracy": {m: acc[m].tolist() for m in METHODS},
        "seconds": round(time.perf_counter() - start, 1),
    }
    out = Path(config.out)
    _box_plot(acc, out / f"{name}.png", f"{name}: {config.sets} test datasets from {test_set}")
    lines = [
        f"# {name}: {TITLES['cnn+varied']} vs the other methods",
        "",
        (f"CNN `{recognizer.source}`" if config.model else f"CNN trained on `{train_set}`")
        + f", tested on {config.sets} test datasets of {config.per_object} "
        f"images per object drawn from `{test_set}` ({len(pool.grasp_index)} images).",
        "",
        "| method | mean accuracy | std | median |",
        "|---|---|---|---|",
    ]
    lines += [
        f"| {TITLES[m]} | {summary[m]['mean']:.3f} | {summary[m]['std']:.3f} | {summary[m]['median']:.3f} |"
        for m in METHODS
    ]
    lines += [
        "",
        "Paired against Var. Aff. on the same test datasets:",
        "",
        "| method | mean difference | 95% interval | wins / ties / losses | Wilcoxon p |",
        "|---|---|---|---|---|",
    ]
    lines += [
        f"| {TITLES[r['method']]} | {r['mean_difference']:+.3f} | [{r['ci95'][0]:+.3f}, {r['ci95'][1]:+.3f}] | "
        f"{r['wins']} / {r['ties']} / {r['losses']} | {r['wilcoxon_p']:.2g} |"
        for r in results["paired_vs_cnn+varied"]
    ]
    lines += ["", f"![{name}]({name}.png)"]
    _write(config, results, lines)
    return results


def heterogeneity_experiment(config: ExperimentConfig) -> dict:
    start = time.perf_counter()
    _begin(config)
    scored, recognizer, pool = _paper_eval("ycb", "ycb-mimic", config)
    gap = scored["accuracy"]["cnn+varied"] - scored["accuracy"]["cnn+uniform"]
    h = scored["heterogeneity"]
    slope, intercept = np.polyfit(h, gap, 1) if np.ptp(h) > 0 else (0.0, float(gap.mean()))
    r = float(np.corrcoef(h, gap)[0, 1]) if np.ptp(h) > 0 and np.ptp(gap) > 0 else float("nan")
    results = {
        "experiment": "heterogeneity",
        "config": _config_dict(config),
        "model": _model_dict(recognizer),
        "heterogeneity": h.tolist(),
        "gap_varied_minus_uniform": gap.tolist(),
        "fit": {"slope": float(slope), "intercept": float(intercept), "pearson_r": r},
        "seconds": round(time.perf_counter() - start, 1),
    }
    out = Path(config.out)
    _scatter(h, gap, slope, intercept, r, out / "heterogeneity.png")
    lines = [
        "# heterogeneity: the varied-minus-uniform gap against h",
        "",
        f"The same {config.sets} test datasets as five-methods; h is the mean over objects of the std "
        "(ddof = 0) of each object's nonzero varied affordance in that test dataset.",
        "",
        f"- h: mean {h.mean():.3f}, range [{h.min():.3f}, {h.max():.3f}]",
        f"- gap (Var. Aff. - Uni. Aff.): mean {gap.mean():+.4f}",
        f"- fit: gap = {slope:.3f} h {intercept:+.4f}, Pearson r = {r:.3f}",
        "",
        "![heterogeneity](heterogeneity.png)",
    ]
    _write(config, results, lines)
    return results


def dataset_size(config: ExperimentConfig) -> dict:
    from grasp_map.taxonomy import default_taxonomy

    start = time.perf_counter()
    _begin(config)
    manifest = ensure_set("ycb-mimic", config.per_pair_test, config)
    tax = default_taxonomy()
    rows = []
    for n in config.sizes:
        recognizer = ensure_model("ycb", config.per_pair_train, config, per_type=n)
        pool = predict_pool(recognizer, manifest, config)
        rng = np.random.default_rng(config.seed)
        accs = []
        for _ in range(config.size_test_sets):
            idx = np.concatenate(
                [
                    rng.choice(np.flatnonzero(pool.grasp_index == g), config.size_test_per_type)
                    for g in np.unique(pool.grasp_index)
                ]
            )
            accs.append(float(np.mean(pool.probs[idx].argmax(1) == pool.grasp_index[idx])))
        rows.append(
            {
                "per_type": n,
                "n_train": recognizer.metrics.get("n_train"),
                **_stats(np.asarray(accs)),
                "accuracies": accs,
            }
        )
    results = {
        "experiment": "dataset-size",
        "config": _config_dict(config),
        "sizes": rows,
        "classes": len(tax),
        "seconds": round(time.perf_counter() - start, 1),
    }
    out = Path(config.out)
    _size_plot(rows, out / "dataset-size.png")
    lines = [
        "# dataset-size: CNN accuracy against training images per grasp type",
        "",
        f"Nested subsets of `ycb` (train split); each CNN tested on {config.size_test_sets} test sets of "
        f"{config.size_test_per_type} images per grasp type from `ycb-mimic`.",
        "",
        "| images per type | train images | mean accuracy | std |",
        "|---|---|---|---|",
    ]
    lines += [f"| {r['per_type']} | {r['n_train']} | {r['mean']:.3f} | {r['std']:.3f} |" for r in rows]
    lines += ["", "![dataset-size](dataset-size.png)"]
    _write(config, results, lines)
    return results


def mimed(config: ExperimentConfig) -> dict:
    return five_methods(config, "mimed-train", "mimed-test", "mimed")


# -- output --------------------------------------------------------------------------------
def _stats(a: np.ndarray) -> dict:
    return {
        "mean": float(a.mean()),
        "std": float(a.std()),
        "median": float(np.median(a)),
        "min": float(a.min()),
        "max": float(a.max()),
    }


def _config_dict(config: ExperimentConfig) -> dict:
    d = asdict(config)
    d["sizes"] = list(d["sizes"])
    del d["stages"]
    return d


def _model_dict(recognizer) -> dict:
    return {
        "source": recognizer.source,
        "backbone": recognizer.backbone,
        "input_size": recognizer.input_size,
        "classes": list(recognizer.classes),
        "metrics": {k: v for k, v in recognizer.metrics.items() if k != "history"},
    }


def _begin(config: ExperimentConfig) -> None:
    """results.json marks a finished run: an earlier one is kept as results.json.bak until this one ends."""
    config.stages.clear()
    previous = Path(config.out) / "results.json"
    if previous.exists():
        os.replace(previous, previous.with_name("results.json.bak"))


def _stage(config: ExperimentConfig, what: str, status: str) -> None:
    config.stages.append({"stage": what, "status": status})
    if config.progress:
        print(f"lfo: experiment: {what}: {status}", file=sys.stderr)


def _write(config: ExperimentConfig, results: dict, lines: list[str]) -> None:
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    results["stages"] = list(config.stages)
    write_atomic(out / "summary.md", "\n".join(lines) + "\n")
    write_atomic(out / "results.json", json.dumps(results, indent=2) + "\n")  # last: the run is complete


def _figure():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig, path: Path) -> None:
    import io

    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=130, bbox_inches="tight")
    path.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(path, buffer.getvalue())


def _box_plot(acc: dict, path: Path, title: str) -> None:
    plt = _figure()
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    ax.boxplot([acc[m] for m in METHODS], tick_labels=[TITLES[m] for m in METHODS], widths=0.55)
    ax.set_ylabel("accuracy")
    ax.set_title(title, fontsize=9)
    ax.grid(axis="y", alpha=0.3)
    plt.setp(ax.get_xticklabels(), rotation=20, fontsize=8)
    _save(fig, path)
    plt.close(fig)


def _scatter(h, gap, slope, intercept, r, path: Path) -> None:
    plt = _figure()
    fig, ax = plt.subplots(figsize=(4.5, 3.6))
    ax.scatter(h, gap, s=12, alpha=0.7)
    xs = np.linspace(h.min(), h.max(), 20)
    ax.plot(xs, slope * xs + intercept, color="C3", label=f"fit, r = {r:.2f}")
    ax.axhline(0, color="grey", lw=0.6)
    ax.set_xlabel("grasp-type heterogeneity h")
    ax.set_ylabel("accuracy: Var. Aff. - Uni. Aff.")
    ax.legend(fontsize=8)
    _save(fig, path)
    plt.close(fig)


def _size_plot(rows: list[dict], path: Path) -> None:
    plt = _figure()
    fig, ax = plt.subplots(figsize=(4.5, 3.6))
    xs = [r["per_type"] for r in rows]
    ax.errorbar(xs, [r["mean"] for r in rows], yerr=[r["std"] for r in rows], marker="o", capsize=3)
    ax.set_xscale("log")
    ax.set_xlabel("training images per grasp type")
    ax.set_ylabel("CNN accuracy on ycb-mimic")
    ax.grid(alpha=0.3)
    _save(fig, path)
    plt.close(fig)
