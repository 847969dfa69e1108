"""Whether the image shows a hand at all: a no-hand head on the recognizer's features.

The out-of-distribution score (:mod:`lfo.recognition.reliability`) tells images far from
every training render; a randomised render's backdrop, table and clutter with no hand in
front of them are not far, so a distance alone either lets them through or, set tight
enough to catch them, flags a third of the randomised renders of hands too. This head is a
logistic read-out (:mod:`lfo.recognition.readout`) on all the feature columns, fitted by
``lfo calibrate --no-hand`` on the training looks' images (a hand) against renders of the
same randomised scenes with the hand left out (``lfo synth --set no-hand`` and
``no-hand-empty``: the object alone, or nothing), each also mirrored. An image with
p(no hand) above :data:`NO_HAND` is unreliable whatever its distance.
"""

from __future__ import annotations

import numpy as np

from lfo.recognition.readout import LogisticReadout

NO_HAND = 0.5  # p(no hand) above it: the image evidence is unreliable


class PresenceHead(LogisticReadout):
    """p(no hand | features)."""

    def p_no_hand(self, features: np.ndarray) -> np.ndarray:
        """(N,) probability that each image shows no hand."""
        return self.probability(features)


def fit_presence(hands: np.ndarray, no_hands: np.ndarray, heldout_hands: np.ndarray) -> PresenceHead:
    """Fit on (N, D) features of images with a hand and without; ``info`` keeps the share of
    each above :data:`NO_HAND`, and of a held-out look's images with a hand."""
    head = PresenceHead.fit(hands, no_hands)
    head.info.update(
        {
            "no_hand": NO_HAND,
            "fit_hands_flagged": float(np.mean(head.p_no_hand(hands) > NO_HAND)),
            "fit_no_hands_flagged": float(np.mean(head.p_no_hand(no_hands) > NO_HAND)),
            "heldout_hands_flagged": float(np.mean(head.p_no_hand(heldout_hands) > NO_HAND)),
        }
    )
    return head
