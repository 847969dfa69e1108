"""Which hand the image shows: a left/right head on the recognizer's features.

The CNN is trained on right hands with random horizontal reflections, yet its features keep
enough of the image's handedness for a linear read-out. The head is a logistic read-out
(:mod:`lfo.recognition.readout`), fitted by ``lfo calibrate`` on the training
looks' images and their mirror images (a mirrored first-person image of a right hand is one
of a left hand), each sorted by the hand it shows (a randomised set mirrors some of its
renders; its manifest says which), and measured on the held-out renders the same way. Between :data:`SURE` and 1 - :data:`SURE` it does not decide ("unsure"); on an image
whose evidence is unreliable it says nothing ("unknown").

A left hand is mirrored before recognition (the CNN knows right hands) and the record says
so (``left_hand`` flag); the grasp type does not change under reflection, so the robot's
hand performs the same type.
"""

from __future__ import annotations

import numpy as np

from lfo.recognition.readout import LogisticReadout

SURE = 0.8  # p(left) at or above it: left; at or below 1 - SURE: right; between: unsure


class LateralityHead(LogisticReadout):
    """p(left | features): a :class:`lfo.recognition.readout.LogisticReadout` on the features
    at both depths (:func:`lfo.recognition.network.pooled_and_logits`; a head fitted before
    2026-12-17 reads the first D columns, the last stage's, that it was fitted on)."""

    def p_left(self, features: np.ndarray) -> np.ndarray:
        """(N,) probability that each image shows a left hand."""
        return self.probability(features)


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
    head = LateralityHead.fit(right, left)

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

    head.info.update({
        "sure": SURE,
        "fit_accuracy": accuracy(right, left),
        "heldout_accuracy": accuracy(heldout_right, heldout_left),
        "heldout_decided": decided(heldout_right, heldout_left),
        "heldout_accuracy_when_decided": right_when_decided(heldout_right, heldout_left),
    })
    return head
