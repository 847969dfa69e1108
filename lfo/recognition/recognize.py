"""Recognising the grasp type of one demonstration: p(g|i), affordance p(g|o), fused p(g|i,o)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

FLAG_NO_OBJECT = "no_object_name"
FLAG_NO_MATCH = "no_affordance_match"
FLAG_LACKS = "model_lacks_types"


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
        }


def fuse_one(recognizer, p_model: np.ndarray, db, object_name: str | None, kind: str, image: str) -> Recognition:
    """Fuse one image's model output (C,) with the affordance of ``object_name`` from ``db``."""
    from lfo.fusion import FLAG_AFFORDANCE_ONLY, fuse

    tax = db.taxonomy
    p_image = recognizer.to_taxonomy(p_model[None], tax)[0]
    flags = []
    lacking = [g for g in tax.ids if g not in {tax.find(c) for c in recognizer.classes}]
    match, dist = (None, None)
    if object_name:
        match, dist = db.lookup(object_name, kind)
    if dist is None:
        flags.append(FLAG_NO_OBJECT if not object_name else FLAG_NO_MATCH)
        posterior, method = p_image / p_image.sum(), "cnn"
    else:
        p_object = db.entries[match.key].vector(tax, kind)
        prior = recognizer.prior_in(tax)
        fused = fuse(p_image, p_object, prior if prior.sum() > 0 else None)
        posterior, method = fused.posterior, f"cnn+{kind}"
        if fused.affordance_only:
            flags.append(FLAG_AFFORDANCE_ONLY)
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
    )


def recognize_file(recognizer, path: str | Path, db, object_name: str | None = None, kind: str = "varied"):
    from lfo.recognition.images import load_image

    image = load_image(path, recognizer.input_size)
    return fuse_one(recognizer, recognizer.probabilities(image)[0], db, object_name, kind, str(path))
