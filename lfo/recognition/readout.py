"""A logistic read-out on the recognizer's features: p = sigmoid(((x - mean) / scale) . w + b).

Two heads are of this kind, both fitted by ``lfo calibrate``: which hand the image shows
(:mod:`lfo.recognition.laterality`) and whether it shows a hand at all
(:mod:`lfo.recognition.presence`). The fit is an L2-regularised logistic regression on
standardised features (L-BFGS).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

L2 = 1e-2  # weight decay of the logistic regression (per feature, on standardised features)


@dataclass
class LogisticReadout:
    """p(features) = sigmoid(((features - mean) / scale) . weights + bias) on the first D columns."""

    mean: np.ndarray  # (D,)
    scale: np.ndarray  # (D,)
    weights: np.ndarray  # (D,)
    bias: float
    info: dict = field(default_factory=dict)  # what it was fitted on and how well it does

    def probability(self, features: np.ndarray) -> np.ndarray:
        """(N,) probability of the positive label for (N, >= D) features (their first D columns)."""
        block = np.asarray(features, dtype=np.float64)[:, : len(self.mean)]
        z = ((block - self.mean) / self.scale) @ self.weights + self.bias
        return 1.0 / (1.0 + np.exp(-z))

    def to_payload(self) -> dict:
        import torch

        arrays = {k: torch.from_numpy(np.asarray(getattr(self, k), dtype=np.float32)) for k in ("mean", "scale", "weights")}
        return {**arrays, "bias": float(self.bias), "info": dict(self.info)}

    @classmethod
    def from_payload(cls, data: dict):
        from lfo.recognition.reliability import _array

        return cls(_array(data["mean"]), _array(data["scale"]), _array(data["weights"]), float(data["bias"]), dict(data.get("info", {})))

    @classmethod
    def fit(cls, negatives: np.ndarray, positives: np.ndarray, l2: float = L2):
        """Fitted on (N0, D) features labelled 0 and (N1, D) features labelled 1."""
        from scipy.optimize import minimize

        features = np.concatenate([negatives, positives]).astype(np.float64)
        labels = np.r_[np.zeros(len(negatives)), np.ones(len(positives))]
        mean, scale = features.mean(axis=0), features.std(axis=0) + 1e-6
        z = (features - mean) / scale

        def loss(theta):
            w, b = theta[:-1], theta[-1]
            logit = z @ w + b
            value = np.mean(np.logaddexp(0.0, logit) - labels * logit) + 0.5 * l2 * w @ w
            residual = 1.0 / (1.0 + np.exp(-logit)) - labels
            return value, np.append(z.T @ residual / len(z) + l2 * w, residual.mean())

        theta = minimize(loss, np.zeros(z.shape[1] + 1), jac=True, method="L-BFGS-B", options={"maxiter": 500}).x
        return cls(mean, scale, theta[:-1], float(theta[-1]), {"l2": l2, "n_fit": int(len(features))})
