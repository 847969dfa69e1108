"""How far to trust a recognizer's p(g|i): temperature scaling and an out-of-distribution score.

- **Temperature** T (Guo et al., 2017): p(g|i) = softmax(logits / T), with T minimising the
  negative log-likelihood on held-out renders (for the shipped model ``ycb-mimic``, other
  colours, textures and proportions than training, and ``ycb-varied`` of another seed).
- **Out-of-distribution score** (Lee et al., 2018): at each of two depths of the backbone
  (the columns of :func:`lfo.recognition.network.pooled_and_logits`: the last stage's
  pooled features and those entering the last downsampling stage), the smallest squared
  Mahalanobis distance of the image's features from a class mean, with one covariance
  shared by the classes and shrunk toward its mean variance (:data:`SHRINK`), fitted on
  the training looks; each depth's distance divided by its :data:`QUANTILE` on the held-out
  renders, and the larger of the two kept. The last stage alone knows hands and objects but
  lets plain gradients and stripes through (a quarter of them, measured); the earlier one
  sees their texture. Softmax confidence cannot do this job: a plain blue image gets
  p = 0.99997 for one type, while its features lie far from every class.
- **Threshold**: the :data:`QUANTILE` of the held-out renders' scores. Above it, or where
  the no-hand head (:mod:`lfo.recognition.presence`) sees no hand, the image evidence is
  unreliable: the answer falls back to the affordance alone (flag ``image_unreliable``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np

from lfo.recognition.laterality import LateralityHead, mirrored
from lfo.recognition.presence import PresenceHead

SHRINK = 0.1  # weight of the mean variance in the shared covariance
QUANTILE = 0.99  # of the held-out look's scores: the threshold (1 % of those images flagged)


@dataclass
class FeatureDensity:
    """Class means and a shared precision on the feature columns [start, stop)."""

    start: int
    stop: int
    means: np.ndarray  # (C, stop - start) class means (NaN rows: classes without images)
    precision: np.ndarray  # (stop - start, stop - start) inverse of the shrunk shared covariance
    scale: float = 1.0  # divides the distance (the held-out look's quantile: depths compare)

    def distances(self, features: np.ndarray) -> np.ndarray:
        """(N,) smallest squared Mahalanobis distance to a class mean, divided by ``scale``."""
        block = np.asarray(features, dtype=np.float64)[:, self.start : self.stop]
        means, means_term = self._expanded
        # (x - m)' P (x - m) = x' P x - 2 m' P x + m' P m, P symmetric: one (N, D) x (D, D)
        # product for all classes instead of one per class
        projected = block @ self.precision
        squared = np.einsum("nd,nd->n", projected, block)[:, None] - 2.0 * projected @ means.T + means_term
        return np.maximum(squared, 0.0).min(axis=1) / self.scale

    @cached_property
    def _expanded(self) -> tuple[np.ndarray, np.ndarray]:
        """(the class means there are (C', D), m' P m of each (C',))."""
        means = self.means[~np.isnan(self.means).any(axis=1)]
        return means, np.einsum("cd,cd->c", means @ self.precision, means)

    def to_payload(self) -> dict:
        import torch

        return {
            "start": self.start,
            "stop": self.stop,
            "means": torch.from_numpy(self.means.astype(np.float32)),
            "precision": torch.from_numpy(self.precision.astype(np.float32)),
            "scale": float(self.scale),
        }

    @classmethod
    def from_payload(cls, data: dict) -> FeatureDensity:
        return cls(int(data["start"]), int(data["stop"]), _array(data["means"]), _array(data["precision"]), float(data["scale"]))

    @classmethod
    def fit(cls, features: np.ndarray, labels: np.ndarray, n_classes: int, start: int, stop: int) -> FeatureDensity:
        """Fitted on the columns [start, stop) of (N, D) features with (N,) class labels."""
        block = np.asarray(features, dtype=np.float64)[:, start:stop]
        means = np.full((n_classes, block.shape[1]), np.nan)
        for c in np.unique(labels):
            means[c] = block[labels == c].mean(axis=0)
        centred = block - means[labels]
        covariance = centred.T @ centred / len(block)
        mean_variance = np.trace(covariance) / len(covariance)
        shrunk = (1 - SHRINK) * covariance + SHRINK * mean_variance * np.eye(len(covariance))
        return cls(start, stop, means, np.linalg.inv(shrunk))


@dataclass
class Calibration:
    """What a checkpoint keeps to say how sure its p(g|i) is."""

    temperature: float
    densities: list[FeatureDensity]  # one per depth of the features; the score is their largest distance
    threshold: float  # scores above it: the image evidence is unreliable
    info: dict = field(default_factory=dict)  # what it was fitted on, and the rates measured there
    laterality: LateralityHead | None = None  # which hand the image shows (lfo.recognition.laterality)
    presence: PresenceHead | None = None  # whether it shows a hand at all (lfo.recognition.presence)

    def scores(self, features: np.ndarray) -> np.ndarray:
        """(N,) out-of-distribution scores of (N, D) features: larger is stranger."""
        return np.max([density.distances(features) for density in self.densities], axis=0)

    def to_payload(self) -> dict:
        payload = {
            "temperature": float(self.temperature),
            "densities": [density.to_payload() for density in self.densities],
            "threshold": float(self.threshold),
            "info": dict(self.info),
        }
        for name in ("laterality", "presence"):
            if getattr(self, name) is not None:
                payload[name] = getattr(self, name).to_payload()
        return payload

    @classmethod
    def from_payload(cls, data: dict) -> Calibration:
        if "densities" in data:
            densities = [FeatureDensity.from_payload(d) for d in data["densities"]]
        else:  # calibrated before 2026-12-17: one density on the last stage's features, unscaled
            means = _array(data["means"])
            densities = [FeatureDensity(0, means.shape[1], means, _array(data["precision"]))]
        return cls(
            temperature=float(data["temperature"]),
            densities=densities,
            threshold=float(data["threshold"]),
            info=dict(data.get("info", {})),
            laterality=LateralityHead.from_payload(data["laterality"]) if "laterality" in data else None,
            presence=PresenceHead.from_payload(data["presence"]) if "presence" in data else None,
        )


def _array(values) -> np.ndarray:
    """A stored matrix as float64: a torch tensor (checkpoints) or an array (ONNX metadata)."""
    return values.double().numpy() if hasattr(values, "double") else np.asarray(values, dtype=np.float64)


def softmax(logits: np.ndarray, temperature: float = 1.0) -> np.ndarray:
    z = np.asarray(logits, dtype=np.float64) / temperature
    z = np.exp(z - z.max(axis=1, keepdims=True))
    return z / z.sum(axis=1, keepdims=True)


def fit_temperature(logits: np.ndarray, labels: np.ndarray) -> float:
    """The T in [0.05, 20] that minimises the mean negative log-likelihood of ``labels``."""
    from scipy.optimize import minimize_scalar

    rows = np.arange(len(labels))

    def nll(log_t: float) -> float:
        return float(-np.log(softmax(logits, np.exp(log_t))[rows, labels] + 1e-300).mean())

    return float(np.exp(minimize_scalar(nll, bounds=(np.log(0.05), np.log(20.0)), method="bounded").x))


def expected_calibration_error(p: np.ndarray, labels: np.ndarray, bins: int = 10) -> float:
    """ECE: the bin-weighted gap between confidence and accuracy (equal-width confidence bins)."""
    confidence, correct = p.max(axis=1), p.argmax(axis=1) == labels
    edges = np.linspace(0.0, 1.0, bins + 1)
    total = 0.0
    for low, high in zip(edges[:-1], edges[1:], strict=True):
        inside = (confidence > low) & (confidence <= high)
        if inside.any():
            total += inside.mean() * abs(correct[inside].mean() - confidence[inside].mean())
    return float(total)


def fit_calibration(
    fit_features: np.ndarray,
    fit_labels: np.ndarray,
    heldout_features: np.ndarray,
    heldout_logits: np.ndarray,
    heldout_labels: np.ndarray,
    n_classes: int,
    blocks: tuple[tuple[int, int], ...] | None = None,
) -> Calibration:
    """A density per column block (``blocks`` of [start, stop); default: all columns as one)
    fitted on the training looks, each scaled by its held-out quantile; temperature and
    threshold from the held-out look; ``info`` keeps the held-out rates before and after."""
    blocks = blocks or ((0, fit_features.shape[1]),)
    densities = [FeatureDensity.fit(fit_features, fit_labels, n_classes, start, stop) for start, stop in blocks]
    for density in densities:
        density.scale = float(np.quantile(density.distances(heldout_features), QUANTILE))
    temperature = fit_temperature(heldout_logits, heldout_labels)
    calibration = Calibration(temperature, densities, 0.0)
    scores = calibration.scores(heldout_features)
    calibration.threshold = float(np.quantile(scores, QUANTILE))
    calibration.info = {
        "shrink": SHRINK,
        "quantile": QUANTILE,
        "blocks": [list(block) for block in blocks],
        "n_fit": int(len(fit_features)),
        "n_heldout": int(len(heldout_features)),
        "heldout_accuracy": float(np.mean(heldout_logits.argmax(axis=1) == heldout_labels)),
        "heldout_ece_before": expected_calibration_error(softmax(heldout_logits), heldout_labels),
        "heldout_ece_after": expected_calibration_error(softmax(heldout_logits, temperature), heldout_labels),
        "heldout_flagged": float(np.mean(scores > calibration.threshold)),
    }
    return calibration


def calibrate(recognizer, fit_paths, heldout_paths, taxonomy, no_hand_paths=(), progress: bool = True) -> Calibration:
    """Fit ``recognizer``'s calibration: the feature statistics on the datasets at ``fit_paths``
    (the ``train`` split of each that has one: the training looks), temperature and threshold
    on those at ``heldout_paths`` (renders never trained on), each image also mirrored (a left
    hand; each argument one path or several); the laterality head; with ``no_hand_paths`` (renders
    without the hand: ``lfo synth --set no-hand``) the no-hand head. Each path may be an
    ``lfo synth`` folder or a manifest."""
    from lfo.recognition.laterality import fit_laterality
    from lfo.recognition.network import pooled_width
    from lfo.recognition.presence import fit_presence
    from lfo_base.errors import InputError

    fit, fit_is_left = _load_sets(recognizer, fit_paths, taxonomy, progress, "fit", train_only=True)
    heldout, held_is_left = _load_sets(recognizer, heldout_paths, taxonomy, progress, "held-out")
    for name, data in (("fit", fit), ("held-out", heldout)):
        if len(data.labels) < 2 * len(recognizer.classes):
            raise InputError(f"{name} set: {len(data.labels)} usable images, too few to calibrate {len(recognizer.classes)} classes")
    # The CNN is trained with random reflections: mirror images belong to both looks
    fit_given, _ = recognizer.features_and_logits(fit.images)
    fit_mirror, _ = recognizer.features_and_logits(mirrored(fit.images))
    held_given, held_given_logits = recognizer.features_and_logits(heldout.images)
    held_mirror, held_mirror_logits = recognizer.features_and_logits(mirrored(heldout.images))
    width = pooled_width(recognizer.network)
    fit_both, held_both = np.concatenate([fit_given, fit_mirror]), np.concatenate([held_given, held_mirror])
    calibration = fit_calibration(
        fit_both,
        np.concatenate([fit.labels, fit.labels]),
        held_both,
        np.concatenate([held_given_logits, held_mirror_logits]),
        np.concatenate([heldout.labels, heldout.labels]),
        len(recognizer.classes),
        blocks=((0, width), (width, fit_given.shape[1])),
    )
    calibration.info.update({"fit_sets": _names(fit_paths), "heldout_sets": _names(heldout_paths), "mirrored_too": True})
    calibration.laterality = fit_laterality(
        *_by_hand(fit_given, fit_mirror, fit_is_left), *_by_hand(held_given, held_mirror, held_is_left)
    )
    if no_hand_paths:
        empty = _load_sets(recognizer, no_hand_paths, taxonomy, progress, "no-hand")[0].images
        empty = np.concatenate([empty, mirrored(empty)])
        calibration.presence = fit_presence(fit_both, recognizer.features_and_logits(empty)[0], held_both)
        calibration.presence.info["no_hand_sets"] = _names(no_hand_paths)
    return calibration


def _as_list(paths) -> list[Path]:
    """One path or several, as a list."""
    return [Path(paths)] if isinstance(paths, str | Path) else [Path(p) for p in paths]


def _names(paths) -> list[str]:
    return [str(p) for p in _as_list(paths)]


def _by_hand(given: np.ndarray, mirror: np.ndarray, is_left: np.ndarray):
    """(features of right hands, of left hands): each image's features as given and mirrored,
    sorted by the hand each then shows."""
    return np.where(is_left[:, None], mirror, given), np.where(is_left[:, None], given, mirror)


def _load_sets(recognizer, paths, taxonomy, progress: bool, name: str, *, train_only: bool = False):
    """(the images and labels of the datasets at ``paths``, each cut to its ``train`` split
    where it has one and ``train_only``; (N,) bool: which images show a left hand). An
    ``lfo synth`` folder stands for its manifest, whose ``randomised.left`` column says which
    renders were mirrored; images of other datasets count as right hands."""
    import csv

    from lfo.datasets import scan_dataset
    from lfo.recognition.train import load_set

    items, lefts = [], set()
    for path in _as_list(paths):
        manifest = path / "manifest.csv" if (path / "manifest.csv").is_file() else path
        found = scan_dataset(manifest, taxonomy).items
        items += ([i for i in found if i.split == "train"] or found) if train_only else found
        if manifest.suffix == ".csv":
            with manifest.open(newline="") as f:
                lefts |= {str(manifest.parent / r["path"]) for r in csv.DictReader(f) if r.get("randomised.left") == "True"}
    loaded = load_set(items, recognizer.classes, recognizer.input_size, progress, name)
    skipped = {path for path, _ in loaded.skipped}
    left = np.array([str(i.path) in lefts for i in items if str(i.path) not in skipped], dtype=bool)
    return loaded, left
