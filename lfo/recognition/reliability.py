"""How far to trust a recognizer's p(g|i): temperature scaling and an out-of-distribution score.

- **Temperature** T (Guo et al., 2017): p(g|i) = softmax(logits / T), with T minimising the
  negative log-likelihood on a held-out synthetic look (``ycb-mimic``: other colours,
  textures and proportions than training).
- **Out-of-distribution score** (Lee et al., 2018): the smallest squared Mahalanobis
  distance of the image's pooled backbone features from a class mean, with one covariance
  shared by the classes and shrunk toward its mean variance (:data:`SHRINK`), both fitted
  on the training look. Softmax confidence cannot do this job: a plain blue image gets
  p = 0.99997 for one type, while its features lie far from every class.
- **Threshold**: the :data:`QUANTILE` of the held-out look's scores. Above it the image
  evidence is unreliable: the answer falls back to the affordance alone (flag
  ``image_unreliable``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from lfo.recognition.laterality import LateralityHead, mirrored

SHRINK = 0.1  # weight of the mean variance in the shared covariance
QUANTILE = 0.99  # of the held-out look's scores: the threshold (1 % of those images flagged)


@dataclass
class Calibration:
    """What a checkpoint keeps to say how sure its p(g|i) is."""

    temperature: float
    means: np.ndarray  # (C, D) class means of the pooled features (NaN rows: classes without images)
    precision: np.ndarray  # (D, D) inverse of the shrunk shared covariance
    threshold: float  # scores above it: the image evidence is unreliable
    info: dict = field(default_factory=dict)  # what it was fitted on, and the rates measured there
    laterality: LateralityHead | None = None  # which hand the image shows (lfo.recognition.laterality)

    def scores(self, features: np.ndarray) -> np.ndarray:
        """(N,) out-of-distribution scores of (N, D) pooled features: larger is stranger."""
        features = np.asarray(features, dtype=np.float64)
        means = self.means[~np.isnan(self.means).any(axis=1)]
        d = (features[:, None, :] - means[None]).reshape(-1, features.shape[1])  # (N * C, D)
        return np.einsum("ij,ij->i", d @ self.precision, d).reshape(len(features), -1).min(axis=1)

    def to_payload(self) -> dict:
        import torch

        payload = {
            "temperature": float(self.temperature),
            "means": torch.from_numpy(self.means.astype(np.float32)),
            "precision": torch.from_numpy(self.precision.astype(np.float32)),
            "threshold": float(self.threshold),
            "info": dict(self.info),
        }
        if self.laterality is not None:
            payload["laterality"] = self.laterality.to_payload()
        return payload

    @classmethod
    def from_payload(cls, data: dict) -> Calibration:
        return cls(
            temperature=float(data["temperature"]),
            means=_array(data["means"]),
            precision=_array(data["precision"]),
            threshold=float(data["threshold"]),
            info=dict(data.get("info", {})),
            laterality=LateralityHead.from_payload(data["laterality"]) if "laterality" in data else None,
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
) -> Calibration:
    """Class means and shared covariance from the training look, temperature and threshold
    from the held-out look; ``info`` keeps the held-out rates before and after."""
    means = np.full((n_classes, fit_features.shape[1]), np.nan)
    for c in np.unique(fit_labels):
        means[c] = fit_features[fit_labels == c].mean(axis=0)
    centred = fit_features - means[fit_labels]
    covariance = centred.T @ centred / len(fit_features)
    shrunk = (1 - SHRINK) * covariance + SHRINK * np.trace(covariance) / len(covariance) * np.eye(len(covariance))
    temperature = fit_temperature(heldout_logits, heldout_labels)
    calibration = Calibration(temperature, means, np.linalg.inv(shrunk), 0.0)
    scores = calibration.scores(heldout_features)
    calibration.threshold = float(np.quantile(scores, QUANTILE))
    calibration.info = {
        "shrink": SHRINK,
        "quantile": QUANTILE,
        "n_fit": int(len(fit_features)),
        "n_heldout": int(len(heldout_features)),
        "heldout_accuracy": float(np.mean(heldout_logits.argmax(axis=1) == heldout_labels)),
        "heldout_ece_before": expected_calibration_error(softmax(heldout_logits), heldout_labels),
        "heldout_ece_after": expected_calibration_error(softmax(heldout_logits, temperature), heldout_labels),
        "heldout_flagged": float(np.mean(scores > calibration.threshold)),
    }
    return calibration


def calibrate(recognizer, fit_path, heldout_path, taxonomy, progress: bool = True) -> Calibration:
    """Fit ``recognizer``'s calibration: the feature statistics on the dataset at ``fit_path``
    (its ``train`` split when it has one: the training look), temperature and threshold on the
    one at ``heldout_path`` (a look never trained on). Either may be an ``lfo synth`` folder."""
    from pathlib import Path

    from lfo.datasets import scan_dataset
    from lfo.recognition.laterality import fit_laterality
    from lfo.recognition.train import load_set
    from lfo_base.errors import InputError

    def manifest(path):  # an lfo synth folder stands for its manifest
        path = Path(path)
        return path / "manifest.csv" if (path / "manifest.csv").is_file() else path

    fit_path, heldout_path = manifest(fit_path), manifest(heldout_path)
    fit_items = scan_dataset(fit_path, taxonomy).items
    fit_items = [i for i in fit_items if i.split == "train"] or fit_items
    fit = load_set(fit_items, recognizer.classes, recognizer.input_size, progress, "fit")
    heldout = load_set(scan_dataset(heldout_path, taxonomy).items, recognizer.classes, recognizer.input_size, progress, "held-out")
    for name, data in (("fit", fit), ("held-out", heldout)):
        if len(data.labels) < 2 * len(recognizer.classes):
            raise InputError(f"{name} set: {len(data.labels)} usable images, too few to calibrate {len(recognizer.classes)} classes")
    fit_features = recognizer.features_and_logits(fit.images)[0]
    heldout_features, heldout_logits = recognizer.features_and_logits(heldout.images)
    calibration = fit_calibration(
        fit_features, fit.labels, heldout_features, heldout_logits, heldout.labels, len(recognizer.classes)
    )
    calibration.info.update({"fit_set": str(fit_path), "heldout_set": str(heldout_path)})
    calibration.laterality = fit_laterality(
        fit_features,
        recognizer.features_and_logits(mirrored(fit.images))[0],
        heldout_features,
        recognizer.features_and_logits(mirrored(heldout.images))[0],
    )
    return calibration
