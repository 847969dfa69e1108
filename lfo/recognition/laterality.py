"""Which hand the image shows: a left/right head on the recognizer's pooled features.

The CNN is trained on right hands with random horizontal reflections, yet its features keep
enough of the image's handedness for a linear read-out. The head is an L2-regularised
logistic regression on standardised features, fitted by ``lfo calibrate`` on the training
look's images (right hands) and their mirror images (left hands: a mirrored first-person
image of a right hand is one of a left hand), and measured on the held-out look the same
way. Between :data:`SURE` and 1 - :data:`SURE` it does not decide ("unsure"); on an image
whose evidence is unreliable it says nothing ("unknown").

A left hand is mirrored before recognition (the CNN knows right hands) and the record says
so (``left_hand`` flag); the grasp type does not change under reflection, so the robot's
hand performs the same type.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

L2 = 1e-2  # weight decay of the logistic regression (per feature, on standardised features)
SURE = 0.8  # p(left) at or above it: left; at or below 1 - SURE: right; between: unsure


@dataclass
class LateralityHead:
    """p(left | features) = sigmoid(((features - mean) / scale) . weights + bias)."""

    mean: np.ndarray  # (D,)
    scale: np.ndarray  # (D,)
    weights: np.ndarray  # (D,)
    bias: float
    info: dict = field(default_factory=dict)  # what it was fitted on and its accuracies

    def p_left(self, features: np.ndarray) -> np.ndarray:
        """(N,) probability that each image of (N, D) pooled features shows a left hand."""
        z = ((np.asarray(features, dtype=np.float64) - self.mean) / self.scale) @ self.weights + self.bias
        return 1.0 / (1.0 + np.exp(-z))

    def to_payload(self) -> dict:
        import torch

        arrays = {k: torch.from_numpy(np.asarray(getattr(self, k), dtype=np.float32)) for k in ("mean", "scale", "weights")}
        return {**arrays, "bias": float(self.bias), "info": dict(self.info)}

    @classmethod
    def from_payload(cls, data: dict) -> LateralityHead:
        from lfo.recognition.reliability import _array

        return cls(_array(data["mean"]), _array(data["scale"]), _array(data["weights"]), float(data["bias"]), dict(data.get("info", {})))


def mirrored(images: np.ndarray) -> np.ndarray:
    """(N, H, W, 3) images reflected left to right: a right hand made a left one, and back."""
    return np.ascontiguousarray(np.asarray(images)[:, :, ::-1])


def hand_of(p_left: float, reliable: bool) -> str:
    """"left", "right", "unsure" (between the thresholds) or "unknown" (unreliable image)."""
    if not reliable:
        return "unknown"
    if p_left >= SURE:
        return "left"
    if p_left <= 1.0 - SURE:
        return "right"
    return "unsure"


def fit_laterality(right: np.ndarray, left: np.ndarray, heldout_right: np.ndarray, heldout_left: np.ndarray) -> LateralityHead:
    """Fit on (N, D) features of right-hand images and of their mirror images; measure on a held-out look's."""
    from scipy.optimize import minimize

    features = np.concatenate([right, left]).astype(np.float64)
    labels = np.r_[np.zeros(len(right)), np.ones(len(left))]
    mean, scale = features.mean(axis=0), features.std(axis=0) + 1e-6
    z = (features - mean) / scale

    def loss(theta):
        w, b = theta[:-1], theta[-1]
        logit = z @ w + b
        value = np.mean(np.logaddexp(0.0, logit) - labels * logit) + 0.5 * L2 * w @ w
        residual = 1.0 / (1.0 + np.exp(-logit)) - labels
        return value, np.append(z.T @ residual / len(z) + L2 * w, residual.mean())

    theta = minimize(loss, np.zeros(z.shape[1] + 1), jac=True, method="L-BFGS-B", options={"maxiter": 500}).x
    head = LateralityHead(mean, scale, theta[:-1], float(theta[-1]))

    def scored(rights, lefts):
        """(p_left, truth) of right-hand and left-hand features."""
        return np.r_[head.p_left(rights), head.p_left(lefts)], np.r_[np.zeros(len(rights)), np.ones(len(lefts))]

    def accuracy(rights, lefts):
        p, truth = scored(rights, lefts)
        return float(np.mean((p >= 0.5) == truth))

    def decided(rights, lefts):
        p, _ = scored(rights, lefts)
        return float(np.mean((p >= SURE) | (p <= 1.0 - SURE)))

    def right_when_decided(rights, lefts):
        p, truth = scored(rights, lefts)
        sure = (p >= SURE) | (p <= 1.0 - SURE)
        return float(np.mean((p[sure] >= 0.5) == truth[sure])) if sure.any() else float("nan")

    head.info = {
        "l2": L2,
        "sure": SURE,
        "n_fit": int(len(features)),
        "fit_accuracy": accuracy(right, left),
        "heldout_accuracy": accuracy(heldout_right, heldout_left),
        "heldout_decided": decided(heldout_right, heldout_left),
        "heldout_accuracy_when_decided": right_when_decided(heldout_right, heldout_left),
    }
    return head
