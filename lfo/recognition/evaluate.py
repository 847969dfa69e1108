"""Measuring the recognizer on a user's labelled photos: how often it is right, and how sure.

For CNN-only (the calibrated p(g|i)) and the fused answers (with the varied and the
uniform affordance of each image's object, as ``lfo recognize`` gives them: unreliable
images answered by the affordance alone): accuracy, balanced accuracy (the mean of the
per-type recalls over the types present), top-3, the expected calibration error of the
answer's probabilities and a confusion matrix (rows: true type, columns: answer, taxonomy
order). Images the model cannot read are skipped and listed; types the model lacks count
as errors.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

METHODS = ("cnn", "cnn+varied", "cnn+uniform")


@dataclass
class Evaluation:
    dataset: str
    model: str
    types: tuple[str, ...]  # taxonomy order: the confusion matrices' rows and columns
    labels: np.ndarray  # (N,) true type index into ``types``
    probabilities: dict[str, np.ndarray]  # method -> (N, G) answer distributions
    flagged: np.ndarray  # (N,) bool: image evidence unreliable
    skipped: list[tuple[str, str]] = field(default_factory=list)

    def metrics(self) -> dict:
        """Per method: accuracy, balanced accuracy, top-3, ECE, confusion matrix; and the flagged share."""
        from lfo.recognition.reliability import expected_calibration_error

        out = {"dataset": self.dataset, "model": self.model, "images": int(len(self.labels))}
        out["flagged_unreliable"] = float(self.flagged.mean()) if len(self.labels) else 0.0
        out["skipped"] = [{"image": i, "error": e} for i, e in self.skipped]
        present = np.unique(self.labels)
        for method, p in self.probabilities.items():
            answer = p.argmax(axis=1)
            confusion = np.zeros((len(self.types), len(self.types)), dtype=int)
            np.add.at(confusion, (self.labels, answer), 1)
            recalls = [confusion[t, t] / confusion[t].sum() for t in present]
            top3 = np.argsort(-p, axis=1, kind="stable")[:, :3]
            out[method] = {
                "accuracy": float(np.mean(answer == self.labels)),
                "balanced_accuracy": float(np.mean(recalls)),
                "top3": float(np.mean([y in row for y, row in zip(self.labels, top3, strict=True)])),
                "ece": expected_calibration_error(p, self.labels),
                "confusion": confusion.tolist(),
            }
        return out


def evaluate(recognizer, dataset, db, progress: bool = True) -> Evaluation:
    """Recognise every labelled image of ``dataset`` (any layout :func:`lfo.datasets.scan_dataset`
    reads; a manifest may give hand boxes) with every method of :data:`METHODS`."""
    from tqdm import tqdm

    from lfo.datasets import scan_dataset
    from lfo.recognition.images import load_image
    from lfo.recognition.recognize import fuse_one
    from lfo_base.errors import LfoError

    tax = db.taxonomy
    found = scan_dataset(dataset, tax)
    images, items, skipped = [], [], [(str(p), why) for p, why in found.skipped]
    for item in tqdm(found.items, desc="load", unit="img", disable=not progress, dynamic_ncols=True):
        try:
            images.append(load_image(item.path, recognizer.input_size, item.hand_box))
            items.append(item)
        except LfoError as err:
            skipped.append((str(item.path), str(err)))
    labels = np.array([tax.index(i.grasp) for i in items], dtype=int)
    if not items:
        return Evaluation(str(dataset), recognizer.source, tax.ids, labels, {m: np.zeros((0, len(tax))) for m in METHODS}, np.zeros(0, bool), skipped)
    evidence = recognizer.assess(np.stack(images))
    checks = evidence.checks()
    probabilities = {"cnn": recognizer.to_taxonomy(evidence.p, tax)}
    for kind in ("varied", "uniform"):
        answers = [
            fuse_one(recognizer, p, db, item.object.replace("_", " "), kind, str(item.path), check)
            for p, item, check in zip(evidence.p, items, checks, strict=True)
        ]
        probabilities[f"cnn+{kind}"] = np.array([[a.posterior[g] for g in tax.ids] for a in answers])
    return Evaluation(str(dataset), recognizer.source, tax.ids, labels, probabilities, ~evidence.reliable, skipped)


def write_report(evaluation: Evaluation, out: str | Path) -> list[Path]:
    """``metrics.json``, ``summary.md``, a confusion matrix PNG per method and ``reliability.png``
    (accuracy against confidence, per method) in ``out``; every file written atomically."""
    from lfo_base.atomic import write_atomic

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    metrics = evaluation.metrics()
    files = [write_atomic(out / "metrics.json", json.dumps(metrics, indent=2) + "\n")]
    rows = [
        f"| {m} | {metrics[m]['accuracy']:.3f} | {metrics[m]['balanced_accuracy']:.3f} | {metrics[m]['top3']:.3f} | {metrics[m]['ece']:.3f} |"
        for m in METHODS
    ]
    summary = [
        f"# {evaluation.dataset}: {metrics['images']} images, model {evaluation.model}",
        "",
        f"Image evidence flagged unreliable: {metrics['flagged_unreliable']:.1%}; skipped: {len(evaluation.skipped)}.",
        "",
        "| method | accuracy | balanced accuracy | top-3 | ECE |",
        "|---|---|---|---|---|",
        *rows,
        "",
    ]
    files.append(write_atomic(out / "summary.md", "\n".join(summary)))
    if len(evaluation.labels):
        files += [_confusion_png(evaluation, m, metrics[m]["confusion"], out) for m in METHODS]
        files.append(_reliability_png(evaluation, out))
    return files


def _png(figure, path: Path) -> Path:
    import io

    import matplotlib.pyplot as plt

    from lfo_base.atomic import write_atomic

    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=110, bbox_inches="tight")
    plt.close(figure)
    return write_atomic(path, buffer.getvalue())


def _confusion_png(evaluation: Evaluation, method: str, confusion, out: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    counts = np.asarray(confusion)
    share = counts / np.maximum(counts.sum(axis=1, keepdims=True), 1)
    figure, axes = plt.subplots(figsize=(7, 6))
    axes.imshow(share, cmap="Blues", vmin=0, vmax=1)
    axes.set_xticks(range(len(evaluation.types)), evaluation.types, rotation=90, fontsize=7)
    axes.set_yticks(range(len(evaluation.types)), evaluation.types, fontsize=7)
    for (i, j), n in np.ndenumerate(counts):
        if n:
            axes.text(j, i, str(n), ha="center", va="center", fontsize=6, color="white" if share[i, j] > 0.5 else "black")
    axes.set_xlabel("answer")
    axes.set_ylabel("true grasp type")
    axes.set_title(f"{method}: confusion (counts; colour: share of the true type)")
    return _png(figure, out / f"confusion_{method.replace('+', '_')}.png")


def _reliability_png(evaluation: Evaluation, out: Path, bins: int = 10) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(figsize=(5, 5))
    axes.plot([0, 1], [0, 1], color="grey", linestyle="--", label="calibrated")
    edges = np.linspace(0, 1, bins + 1)
    for method, p in evaluation.probabilities.items():
        confidence, correct = p.max(axis=1), p.argmax(axis=1) == evaluation.labels
        which = np.clip(np.digitize(confidence, edges[1:-1]), 0, bins - 1)
        xs = [confidence[which == b].mean() for b in range(bins) if (which == b).any()]
        ys = [correct[which == b].mean() for b in range(bins) if (which == b).any()]
        axes.plot(xs, ys, marker="o", label=method)
    axes.set_xlabel("confidence of the answer")
    axes.set_ylabel("accuracy")
    axes.set_title("reliability diagram")
    axes.legend()
    return _png(figure, out / "reliability.png")
