"""Recognising the grasp type of one demonstration: p(g|i), affordance p(g|o), fused p(g|i,o)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

FLAG_NO_OBJECT = "no_object_name"
FLAG_NO_MATCH = "no_affordance_match"
FLAG_LACKS = "model_lacks_types"
FLAG_UNRELIABLE = "image_unreliable"
FLAG_LEFT = "left_hand"  # the image shows a left hand: mirrored for recognition
FLAG_HAND_UNSURE = "laterality_unsure"  # the head cannot tell which hand: recognised as the right hand it was trained on
SUPPORT_MASS_MIN = 1e-3  # p(g|i) mass on the object's support below which the image says nothing about it


@dataclass
class Recognition:
    """Result for one image; distributions are over the taxonomy's grasp ids."""

    image: str
    p_image: dict[str, float]
    object_name: str | None
    match: object | None
    kind: str
    affordance: dict[str, float] | None
    posterior: dict[str, float]
    grasp_type: str
    method: str
    flags: list[str] = field(default_factory=list)
    model: str = ""
    evidence: dict | None = None  # {score, threshold, p_no_hand, reliable}: the image's reliability check
    laterality: dict | None = None  # {hand, p_left, mirrored}: which hand the image shows

    def to_dict(self) -> dict:
        return {
            "image": self.image,
            "model": self.model,
            "p_image": self.p_image,
            "object": self.object_name,
            "match": self.match.to_dict() if self.match is not None else None,
            "kind": self.kind,
            "affordance": self.affordance,
            "posterior": self.posterior,
            "grasp_type": self.grasp_type,
            "method": self.method,
            "flags": self.flags,
            "image_evidence": self.evidence,
            "laterality": self.laterality,
        }


def fuse_one(
    recognizer, p_model: np.ndarray, db, object_name: str | None, kind: str, image: str, evidence=None
) -> Recognition:
    """Fuse one image's model output (C,) with the affordance of ``object_name`` from ``db``.

    ``evidence`` is the image's :class:`lfo.recognition.recognizer.ImageCheck` (None: not
    checked). Where the image evidence is unreliable (a score above the threshold, or no
    hand seen), or p(g|i) puts less than :data:`SUPPORT_MASS_MIN` on the object's support,
    the answer is the affordance alone (method ``varied-only`` / ``uniform-only``), flagged.
    """
    from lfo.fusion import FLAG_AFFORDANCE_ONLY, fuse

    tax = db.taxonomy
    p_image = recognizer.to_taxonomy(p_model[None], tax)[0]
    flags = []
    known = {tax.find(c) for c in recognizer.classes}
    lacking = [g for g in tax.ids if g not in known]
    reliable = evidence is None or evidence.reliable
    if not reliable:
        flags.append(FLAG_UNRELIABLE)
    match, dist = (None, None)
    if object_name:
        match, dist = db.lookup(object_name, kind)
    if dist is None:
        flags.append(FLAG_NO_OBJECT if not object_name else FLAG_NO_MATCH)
        posterior, method = p_image / p_image.sum(), "cnn"
    else:
        p_object = db.entries[match.key].vector(tax, kind)
        prior = recognizer.prior_in(tax)
        if p_image[p_object > 0].sum() < SUPPORT_MASS_MIN:
            flags.append(FLAG_AFFORDANCE_ONLY)
        if not reliable or FLAG_AFFORDANCE_ONLY in flags:
            posterior, method = p_object / p_object.sum(), f"{kind}-only"
        else:
            posterior, method = fuse(p_image, p_object, prior if prior.sum() > 0 else None).posterior, f"cnn+{kind}"
        if lacking and any(p_object[tax.index(g)] > 0 for g in lacking):
            flags.append(f"{FLAG_LACKS}:{','.join(g for g in lacking if p_object[tax.index(g)] > 0)}")
    return Recognition(
        image=image,
        p_image=dict(zip(tax.ids, map(float, p_image), strict=True)),
        object_name=object_name,
        match=match,
        kind=kind,
        affordance=dist,
        posterior=dict(zip(tax.ids, map(float, posterior), strict=True)),
        grasp_type=tax.ids[int(np.argmax(posterior))],
        method=method,
        flags=flags,
        model=recognizer.source,
        evidence=None if evidence is None else evidence.to_dict(),
    )


def fuse_image(recognizer, image: np.ndarray, db, object_name: str | None, kind: str, name: str) -> Recognition:
    """Recognise one decoded image (H, W, 3) uint8: calibrated p(g|i), its check, the fusion."""
    return fuse_images(recognizer, image[None], db, object_name, kind, [name])[0]


def fuse_images(recognizer, images: np.ndarray, db, object_name, kind: str, names) -> list[Recognition]:
    """:func:`fuse_image` for (N, H, W, 3) images in one forward pass (and one more for left hands)."""
    evidence, hands = assess_hands(recognizer, images)
    out = []
    for p, n, c, hand in zip(evidence.p, names, evidence.checks(), hands, strict=True):
        out.append(with_hand(fuse_one(recognizer, p, db, object_name, kind, str(n), c), hand))
    return out


def assess_hands(recognizer, images: np.ndarray):
    """(the evidence of the images as recognised, the hand each shows): a left hand (see
    :mod:`lfo.recognition.laterality`) is mirrored and assessed again, so the CNN, which knows
    right hands, sees a right one; its hand entry keeps ``p_left`` of the image as given."""
    from dataclasses import replace

    from lfo.recognition.laterality import hand_of, mirrored

    evidence = recognizer.assess(images)
    if evidence.p_left is None:
        return evidence, [None] * len(images)
    hands = [
        {"hand": hand_of(float(p), bool(ok)), "p_left": round(float(p), 6), "mirrored": False}
        for p, ok in zip(evidence.p_left, evidence.reliable, strict=True)
    ]
    left = [i for i, h in enumerate(hands) if h["hand"] == "left"]
    if left:
        again = recognizer.assess(mirrored(np.asarray(images)[left]))
        p, scores = evidence.p.copy(), evidence.scores.copy()
        p[left], scores[left] = again.p, again.scores
        no_hand = None if evidence.p_no_hand is None else evidence.p_no_hand.copy()
        if no_hand is not None:
            no_hand[left] = again.p_no_hand
        evidence = replace(evidence, p=p, scores=scores, p_no_hand=no_hand)
        for i in left:
            hands[i]["mirrored"] = True
    return evidence, hands


def with_hand(result: Recognition, hand: dict | None) -> Recognition:
    """``result`` with the hand its image shows, flagged where it is not plainly a right hand."""
    result.laterality = hand
    if hand is not None and hand["hand"] == "left":
        result.flags.append(FLAG_LEFT)
    elif hand is not None and hand["hand"] == "unsure":
        result.flags.append(FLAG_HAND_UNSURE)
    return result


def recognize_file(recognizer, path: str | Path, db, object_name: str | None = None, kind: str = "varied"):
    from lfo.recognition.images import load_image

    return fuse_image(recognizer, load_image(path, recognizer.input_size), db, object_name, kind, str(path))
