"""The recognizer as an ONNX model: exported from a checkpoint, run with onnxruntime (no torch).

The graph takes (N, S, S, 3) uint8 RGB images of the model's input size and returns the pooled
backbone features (N, D + M) and the logits (N, C) as float32: the normalisation is inside it, so
a caller only resizes. The exporter folds the batch norms into the convolutions (float32
weights, so the file is twice a float16 checkpoint's size; the outputs stay within 1e-5 of
torch's). The checkpoint's fields except the weights (classes, input size, prior, recipe,
metrics, calibration) and the SHA-256 of the checkpoint file travel in the model's metadata
under the key ``lfo`` as JSON.
"""

from __future__ import annotations

import base64
import contextlib
import hashlib
import io
import json
import os
from pathlib import Path

import numpy as np

from lfo_base.atomic import write_atomic
from lfo_base.errors import InputError

METADATA_KEY = "lfo"
OPSET = 18


def export_onnx(recognizer, path: str | Path, *, checkpoint: bytes | None = None) -> Path:
    """Write ``recognizer`` (a torch one) as ONNX to ``path``; ``checkpoint`` is the file it was
    loaded from, whose digest the metadata keeps. Needs torch, onnx and onnxscript."""
    import torch

    if recognizer.network is None:
        raise InputError(f"model {recognizer.source}: ONNX export needs a torch checkpoint (.pt)")
    wrapper = _graph(recognizer).eval()
    sample = torch.zeros(2, recognizer.input_size, recognizer.input_size, 3, dtype=torch.uint8)
    with contextlib.redirect_stdout(io.StringIO()):  # the exporter prints its progress
        program = _export(torch, wrapper, sample)
    model = program.model_proto
    info = _encoded(recognizer.payload_fields())
    if checkpoint is not None:
        info["checkpoint_sha256"] = hashlib.sha256(checkpoint).hexdigest()
    del model.metadata_props[:]
    entry = model.metadata_props.add()
    entry.key, entry.value = METADATA_KEY, json.dumps(info, sort_keys=True)
    return write_atomic(path, model.SerializeToString())


def _export(torch, wrapper, sample):
    return torch.onnx.export(
        wrapper,
        (sample,),
        dynamo=True,
        input_names=["images"],
        output_names=["features", "logits"],
        dynamic_shapes={"images": {0: torch.export.Dim("batch", min=1)}},
        opset_version=OPSET,
        optimize=True,  # batch norms folded into the convolutions: 1.6 times the throughput
        verbose=False,
    )


def _graph(recognizer):
    """The torch module that is exported: uint8 NHWC images in, (features, logits) out."""
    import torch

    from lfo.recognition.network import pooled_and_logits

    class Graph(torch.nn.Module):
        def __init__(self):
            super().__init__()
            self.net = recognizer.network.to(memory_format=torch.contiguous_format)
            self.register_buffer("pixel_mean", torch.tensor(recognizer.mean).view(1, 3, 1, 1))
            self.register_buffer("pixel_std", torch.tensor(recognizer.std).view(1, 3, 1, 1))

        def forward(self, images):
            x = (images.permute(0, 3, 1, 2).float() / 255.0 - self.pixel_mean) / self.pixel_std
            return pooled_and_logits(self.net, x)

    return Graph()


def _encoded(value):
    """The checkpoint's fields as JSON can hold them: every matrix (a torch tensor or an array,
    the calibration's and the laterality head's) as base64 float32."""
    if isinstance(value, dict):
        return {k: _encoded(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_encoded(v) for v in value]
    if isinstance(value, np.ndarray) or hasattr(value, "numpy"):
        values = np.asarray(value.numpy() if hasattr(value, "numpy") else value, dtype=np.float32)
        return {"shape": list(values.shape), "float32_base64": base64.b64encode(values.tobytes()).decode("ascii")}
    return value


def _decoded(value):
    if isinstance(value, dict):
        if "float32_base64" in value:
            raw = base64.b64decode(value["float32_base64"])
            return np.frombuffer(raw, dtype=np.float32).reshape(value["shape"]).astype(np.float64)
        return {k: _decoded(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_decoded(v) for v in value]
    return value


class OnnxNetwork:
    """An onnxruntime session of an exported recognizer: ``run`` gives (features, logits)."""

    def __init__(self, data: bytes, name: str):
        import onnxruntime as ort

        options = ort.SessionOptions()
        options.log_severity_level = 3  # warnings about unused initializers are not the user's business
        # no busy-waiting threads after a run: they slowed the NumPy work between runs (the
        # out-of-distribution score, the planner) 3 to 10 times
        options.add_session_config_entry("session.intra_op.allow_spinning", "0")
        # the thread count OpenMP, BLAS and torch take from OMP_NUM_THREADS (which batch workers
        # and Ray actors set to their cores), not every core of the machine in every worker
        threads = os.environ.get("OMP_NUM_THREADS", "")
        if threads.isdigit() and int(threads) > 0:
            options.intra_op_num_threads = int(threads)
        try:
            self.session = ort.InferenceSession(data, options, providers=["CPUExecutionProvider"])
        except Exception as err:  # onnxruntime raises its own kinds for a foreign or truncated file
            raise InputError(f"model {name}: not an ONNX model onnxruntime can run ({type(err).__name__})") from None
        meta = self.session.get_modelmeta().custom_metadata_map
        if METADATA_KEY not in meta:
            raise InputError(f"model {name}: an ONNX model without lfo's metadata (export it with lfo onnx)")
        try:
            self.info = _decoded(json.loads(meta[METADATA_KEY]))
        except (json.JSONDecodeError, KeyError, TypeError, ValueError):
            raise InputError(f"model {name}: its lfo metadata is not readable") from None

    def run(self, images: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(N, D) features and (N, C) logits of (N, S, S, 3) uint8 images."""
        features, logits = self.session.run(None, {"images": np.ascontiguousarray(images, dtype=np.uint8)})
        return features, logits
