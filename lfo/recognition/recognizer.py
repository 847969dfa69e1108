"""A trained grasp-type CNN with everything needed to use it without guessing.

Checkpoint (``torch.save`` of a dict, written atomically)::

    format: "lfo-recognizer", version: 1
    backbone: one of lfo.recognition.network.BACKBONES ("resnet18", "mobilenet_v3_small", ...)
    classes: [canonical grasp ids, in output order]
    input_size: pixels of the square input; mean/std: per-channel normalisation (RGB in [0, 1])
    grasp_prior: {grasp id: p(g) of the training set}
    recipe: {optimiser, lr, batch, epochs, patience, augmentation, seed, freeze_backbone, ...}
    metrics: {valid_accuracy, epochs_run, train_seconds, n_train, n_valid, ...}
    state_dict: weights (float16 when saved with half=True; loaded back as float32)
    calibration: optional {temperature, densities, threshold, info, laterality, presence}
                 (:mod:`lfo.recognition.reliability`; written by ``lfo calibrate``)

The same model exported to ONNX (``lfo onnx``, :mod:`lfo.recognition.portable`) runs with
onnxruntime and no torch; the shipped default is both files, and recognition uses the ONNX
one unless asked for torch.
"""

from __future__ import annotations

import io
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from lfo.recognition.presence import NO_HAND
from lfo.recognition.reliability import Calibration
from lfo_base.atomic import write_atomic
from lfo_base.errors import InputError, NotFoundError

FORMAT = "lfo-recognizer"
VERSION = 1
DEFAULT_MODEL = "default.pt"
DEFAULT_ONNX = "default.onnx"
RUNTIMES = ("auto", "torch")


@dataclass(frozen=True)
class ImageCheck:
    """One image's reliability check: its out-of-distribution score against the model's
    threshold and, where the model has a no-hand head, p(no hand) against
    :data:`lfo.recognition.presence.NO_HAND`."""

    score: float
    threshold: float
    p_no_hand: float | None = None

    @property
    def reliable(self) -> bool:
        return self.score <= self.threshold and (self.p_no_hand is None or self.p_no_hand <= NO_HAND)

    def why_unreliable(self) -> str:
        """What makes the evidence unreliable ("" when it is reliable)."""
        why = []
        if self.score > self.threshold:
            why.append(f"out-of-distribution score {self.score:.2f} > threshold {self.threshold:.2f}")
        if self.p_no_hand is not None and self.p_no_hand > NO_HAND:
            why.append(f"no hand seen (p {self.p_no_hand:.2f})")
        return "; ".join(why)

    def to_dict(self) -> dict:
        out = {"score": round(float(self.score), 3), "threshold": round(float(self.threshold), 3)}
        if self.p_no_hand is not None:
            out["p_no_hand"] = round(float(self.p_no_hand), 4)
        return {**out, "reliable": self.reliable}


@dataclass(frozen=True)
class Evidence:
    """What the image says and how far to trust it, for N images."""

    p: np.ndarray  # (N, C) p(g|i), calibrated when the model has a calibration
    scores: np.ndarray | None  # (N,) out-of-distribution scores (None: the model has no calibration)
    threshold: float | None
    p_left: np.ndarray | None = None  # (N,) p(the image shows a left hand); None without a laterality head
    p_no_hand: np.ndarray | None = None  # (N,) p(the image shows no hand); None without a no-hand head

    def checks(self) -> list[ImageCheck | None]:
        """Each image's :class:`ImageCheck` (None: the model has no calibration)."""
        if self.scores is None:
            return [None] * len(self.p)
        no_hand = [None] * len(self.p) if self.p_no_hand is None else [float(v) for v in self.p_no_hand]
        return [ImageCheck(float(s), float(self.threshold), h) for s, h in zip(self.scores, no_hand, strict=True)]

    @property
    def reliable(self) -> np.ndarray:
        """(N,) bool: the image looks like what the model was made for (always, without a calibration)."""
        return np.array([c is None or c.reliable for c in self.checks()], dtype=bool)


@dataclass
class Recognizer:
    network: Any
    classes: tuple[str, ...]
    input_size: int
    backbone: str
    mean: tuple[float, float, float]
    std: tuple[float, float, float]
    grasp_prior: dict[str, float]
    recipe: dict = field(default_factory=dict)
    metrics: dict = field(default_factory=dict)
    source: str = "<memory>"
    calibration: Calibration | None = None
    engine: Any = None  # lfo.recognition.portable.OnnxNetwork when loaded from ONNX (then network is None)

    def probabilities(self, images: np.ndarray, batch: int = 64) -> np.ndarray:
        """The network's softmax for (N, H, W, 3) uint8 images of the input size: (N, C) in
        ``classes`` order, uncalibrated (the paper's p(g|i); :meth:`assess` calibrates)."""
        from lfo.recognition.reliability import softmax

        return softmax(self.features_and_logits(images, batch)[1])

    def assess(self, images: np.ndarray, batch: int = 64) -> Evidence:
        """Calibrated p(g|i) and the out-of-distribution score of each image (one forward pass)."""
        return self.evidence(*self.features_and_logits(images, batch))

    def evidence(self, features: np.ndarray, logits: np.ndarray) -> Evidence:
        """:meth:`assess` of images whose :meth:`features_and_logits` are at hand."""
        from lfo.recognition.reliability import softmax

        c = self.calibration
        if c is None:
            return Evidence(softmax(logits), None, None)
        p_left = None if c.laterality is None else c.laterality.p_left(features)
        p_no_hand = None if c.presence is None else c.presence.p_no_hand(features)
        return Evidence(softmax(logits, c.temperature), c.scores(features), c.threshold, p_left, p_no_hand)

    def features_and_logits(self, images: np.ndarray, batch: int = 64) -> tuple[np.ndarray, np.ndarray]:
        """(N, D + M) backbone features at two depths (see
        :func:`lfo.recognition.network.pooled_and_logits`) and (N, C) logits of (N, H, W, 3)
        uint8 images."""
        images = np.asarray(images)
        if images.ndim == 3:
            images = images[None]
        if images.shape[1:] != (self.input_size, self.input_size, 3):
            raise InputError(f"images must be {self.input_size}x{self.input_size} RGB, got {images.shape[1:]}")
        if self.engine is not None:
            runs = [self.engine.run(images[start : start + batch]) for start in range(0, len(images), batch)]
            return tuple(np.concatenate([r[i] for r in runs]).astype(np.float64) for i in (0, 1))
        import torch

        from lfo.recognition.network import pooled_and_logits

        net = self.network.eval()
        device = next(net.parameters()).device  # a GPU while training there
        features, logits = [], []
        with torch.inference_mode():
            for start in range(0, len(images), batch):
                pooled, out = pooled_and_logits(net, self.normalise(torch.from_numpy(images[start : start + batch])).to(device))
                features.append(pooled.cpu().numpy())
                logits.append(out.cpu().numpy())
        return np.concatenate(features).astype(np.float64), np.concatenate(logits).astype(np.float64)

    def normalise(self, images_uint8):
        """(N, H, W, 3) uint8 tensor -> (N, 3, H, W) float tensor, normalised, channels-last memory."""
        import torch

        x = images_uint8.permute(0, 3, 1, 2).float().div_(255.0)
        mean = torch.tensor(self.mean).view(1, 3, 1, 1)
        std = torch.tensor(self.std).view(1, 3, 1, 1)
        return ((x - mean) / std).contiguous(memory_format=torch.channels_last)

    def columns_in(self, taxonomy) -> np.ndarray:
        """Index into ``taxonomy`` of each output class; a class the taxonomy lacks is an error."""
        index = []
        for gid in self.classes:
            found = taxonomy.find(gid)
            if found is None:
                raise NotFoundError(
                    f"model {self.source}: class {gid!r} is not a grasp type of the taxonomy "
                    "(declare it with --taxonomy FILE)"
                )
            index.append(taxonomy.index(found))
        return np.asarray(index)

    def to_taxonomy(self, probs: np.ndarray, taxonomy) -> np.ndarray:
        """(N, C) model output -> (N, G) over ``taxonomy``; types the model lacks get 0."""
        out = np.zeros((probs.shape[0], len(taxonomy)))
        out[:, self.columns_in(taxonomy)] = probs
        return out

    def prior_in(self, taxonomy) -> np.ndarray:
        """The training set's p(g) over ``taxonomy`` (0 for types the model lacks)."""
        out = np.zeros(len(taxonomy))
        for gid, p in self.grasp_prior.items():
            if taxonomy.find(gid) is not None:
                out[taxonomy.index(gid)] = p
        return out

    def payload_fields(self) -> dict:
        """The checkpoint's fields except the weights."""
        payload = {
            "format": FORMAT,
            "version": VERSION,
            "backbone": self.backbone,
            "classes": list(self.classes),
            "input_size": self.input_size,
            "mean": list(self.mean),
            "std": list(self.std),
            "grasp_prior": dict(self.grasp_prior),
            "recipe": dict(self.recipe),
            "metrics": dict(self.metrics),
        }
        if self.calibration is not None:
            payload["calibration"] = self.calibration.to_payload()
        return payload

    def save(self, path: str | Path, *, half: bool = False) -> Path:
        import torch

        if self.network is None:
            raise InputError(f"model {self.source}: an ONNX model cannot be saved as a checkpoint; load the .pt")
        state = {k: (v.half() if half and v.is_floating_point() else v) for k, v in self.network.state_dict().items()}
        payload = {**self.payload_fields(), "state_dict": state}
        buffer = io.BytesIO()
        torch.save(payload, buffer)
        return write_atomic(path, buffer.getvalue())

    @classmethod
    def load(cls, path: str | Path | None = None, *, runtime: str = "auto") -> Recognizer:
        """Load a model: a torch checkpoint (.pt) or its ONNX export (.onnx); by default the model
        shipped with lfo. ``runtime`` "auto" runs an .onnx file (and the shipped default) with
        onnxruntime and a checkpoint with torch; "torch" insists on the checkpoint (the
        shipped one for the default), which training and calibration need."""
        if runtime not in RUNTIMES:
            raise InputError(f"unknown runtime {runtime!r} (choose from {', '.join(RUNTIMES)})")
        data, name, onnx = _model_bytes(path, runtime)
        if onnx:
            if runtime == "torch":
                raise InputError(f"model {name}: an ONNX model; training and calibration need the torch checkpoint (.pt)")
            from lfo.recognition.portable import OnnxNetwork

            engine = OnnxNetwork(data, name)
            return cls._from_payload(_checked(engine.info, name, weights=False), name, None, engine)
        return cls._from_checkpoint(data, name)

    @classmethod
    def _from_checkpoint(cls, data: bytes, name: str) -> Recognizer:
        import torch

        from lfo.recognition.network import build_network

        try:
            payload = torch.load(io.BytesIO(data), map_location="cpu", weights_only=True)
        except Exception as err:  # a truncated or foreign file raises many kinds
            raise InputError(f"model {name}: not an lfo checkpoint ({type(err).__name__})") from None
        payload = _checked(payload, name, weights=True)
        network = build_network(payload["backbone"], len(payload["classes"]))
        state = {k: v.float() if v.is_floating_point() else v for k, v in payload["state_dict"].items()}
        try:
            network.load_state_dict(state)
        except RuntimeError:
            raise InputError(
                f"model {name}: weights do not fit a {payload['backbone']} with {len(payload['classes'])} classes"
            ) from None
        return cls._from_payload(payload, name, network.to(memory_format=torch.channels_last).eval(), None)

    @classmethod
    def _from_payload(cls, payload: dict, name: str, network, engine) -> Recognizer:
        return cls(
            network=network,
            classes=tuple(payload["classes"]),
            input_size=int(payload["input_size"]),
            backbone=payload["backbone"],
            mean=tuple(payload["mean"]),
            std=tuple(payload["std"]),
            grasp_prior=dict(payload.get("grasp_prior", {})),
            recipe=dict(payload.get("recipe", {})),
            metrics=dict(payload.get("metrics", {})),
            source=name,
            calibration=Calibration.from_payload(payload["calibration"]) if "calibration" in payload else None,
            engine=engine,
        )


def _model_bytes(path: str | Path | None, runtime: str) -> tuple[bytes, str, bool]:
    """(the model file's bytes, its name for messages, whether it is ONNX)."""
    if path is None:
        shipped = resources.files("lfo").joinpath("models")
        onnx = runtime != "torch" and shipped.joinpath(DEFAULT_ONNX).is_file()
        source = shipped.joinpath(DEFAULT_ONNX if onnx else DEFAULT_MODEL)
        if not source.is_file():
            raise NotFoundError("no default model is installed (train one with 'lfo train')")
        return source.read_bytes(), f"lfo/models/{source.name} (shipped default)", onnx
    p = Path(path)
    if not p.is_file():
        if p.exists():
            raise InputError(f"model {p}: is a directory, expected a checkpoint file")
        raise NotFoundError(f"model {p}: file does not exist")
    return p.read_bytes(), str(p), p.suffix.lower() == ".onnx"


def _checked(payload, name: str, *, weights: bool) -> dict:
    """The checkpoint's fields, after checking its format, version and required keys."""
    if not isinstance(payload, dict) or payload.get("format") != FORMAT:
        raise InputError(f"model {name}: not an lfo checkpoint (format {FORMAT!r} expected)")
    if payload.get("version") != VERSION:
        raise InputError(f"model {name}: checkpoint version {payload.get('version')!r}, this lfo reads {VERSION}")
    required = ("backbone", "classes", "input_size", "mean", "std") + (("state_dict",) if weights else ())
    missing = [k for k in required if k not in payload]
    if missing:
        raise InputError(f"model {name}: checkpoint lacks {', '.join(missing)}")
    return payload
