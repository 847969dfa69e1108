"""The recognizer as ONNX: the same answers as torch, the shipped export in step with its
checkpoint, and recognition that runs without torch."""

import hashlib
import subprocess
import sys
from importlib import resources

import numpy as np
import pytest
from test_recognition import CLASSES, _toy_set

from lfo.recognition.network import pooled_width
from lfo.recognition.portable import export_onnx
from lfo.recognition.recognizer import Recognizer
from lfo_base.errors import InputError

from conftest import run_lfo


def _images(n: int, size: int, seed: int) -> np.ndarray:
    return np.random.default_rng(seed).integers(0, 256, (n, size, size, 3), dtype=np.uint8)


@pytest.fixture(scope="module")
def shipped():
    return Recognizer.load(), Recognizer.load(runtime="torch")


def test_the_shipped_export_is_of_the_shipped_checkpoint(shipped):
    onnx, torch = shipped
    assert onnx.engine is not None and onnx.network is None and onnx.source.startswith("lfo/models/default.onnx")
    assert torch.engine is None and torch.source.startswith("lfo/models/default.pt")
    checkpoint = resources.files("lfo").joinpath("models", "default.pt").read_bytes()
    assert onnx.engine.info["checkpoint_sha256"] == hashlib.sha256(checkpoint).hexdigest(), "run make model (or lfo onnx)"
    assert onnx.classes == torch.classes and onnx.grasp_prior == torch.grasp_prior
    assert onnx.calibration.threshold == torch.calibration.threshold
    for a, b in zip(onnx.calibration.densities, torch.calibration.densities, strict=True):
        assert np.allclose(a.precision, b.precision, rtol=0, atol=0) and a.scale == b.scale


def test_the_onnx_session_takes_its_threads_from_omp_num_threads(monkeypatch):
    """Batch workers and Ray actors set OMP_NUM_THREADS to their cores: onnxruntime keeps to it."""
    monkeypatch.setenv("OMP_NUM_THREADS", "1")
    assert Recognizer.load().engine.session.get_session_options().intra_op_num_threads == 1
    monkeypatch.delenv("OMP_NUM_THREADS")
    assert Recognizer.load().engine.session.get_session_options().intra_op_num_threads == 0  # its default: every core


def test_onnx_and_torch_give_the_same_outputs_to_1e5(shipped):
    onnx, torch = shipped
    images = _images(12, onnx.input_size, 0)
    a, b = onnx.assess(images), torch.assess(images)
    assert np.abs(a.p - b.p).max() < 1e-5
    assert np.array_equal(a.reliable, b.reliable)
    assert np.abs(a.scores - b.scores).max() < 1e-5 * np.abs(b.scores).max()
    assert np.abs(onnx.probabilities(images) - torch.probabilities(images)).max() < 1e-5
    one = onnx.probabilities(images[:1])  # any batch size: the export's batch axis is dynamic
    assert np.abs(one - onnx.probabilities(images)[:1]).max() < 1e-6


def test_an_exported_toy_model_round_trips(tmp_path):
    from test_recognition import TrainConfig, train

    config = TrainConfig(input_size=32, epochs=1, batch_size=16, seed=0, threads=2)
    model = train(_toy_set(6, 32, 0), _toy_set(2, 32, 1), CLASSES, {g: 1 / 3 for g in CLASSES}, config, progress=False)
    path = export_onnx(model, tmp_path / "toy.onnx")
    loaded = Recognizer.load(path)
    probe = _images(5, 32, 3)
    assert loaded.classes == CLASSES and loaded.calibration is None
    assert np.abs(loaded.probabilities(probe) - model.probabilities(probe)).max() < 1e-5
    with pytest.raises(InputError, match="training and calibration need the torch checkpoint"):
        Recognizer.load(path, runtime="torch")
    with pytest.raises(InputError, match="cannot be saved as a checkpoint"):
        loaded.save(tmp_path / "back.pt")


@pytest.mark.parametrize("backbone", ["mobilenet_v3_small", "efficientnet_b0"])
def test_the_other_backbones_train_save_and_export(backbone, tmp_path):
    """MobileNetV3 and EfficientNet: a fresh head, pooled features for the reliability checks,
    the same answers from the checkpoint and from the ONNX export."""
    from test_recognition import TrainConfig, train

    config = TrainConfig(backbone=backbone, input_size=32, epochs=1, batch_size=16, seed=0, threads=2)
    model = train(_toy_set(6, 32, 0), _toy_set(2, 32, 1), CLASSES, {g: 1 / 3 for g in CLASSES}, config, progress=False)
    probe = _images(5, 32, 3)
    features, logits = model.features_and_logits(probe)
    width = {"mobilenet_v3_small": 576, "efficientnet_b0": 1280}[backbone]
    assert logits.shape == (5, 3) and pooled_width(model.network) == width and features.shape[1] > width
    checkpoint = Recognizer.load(model.save(tmp_path / "m.pt"))
    assert checkpoint.backbone == backbone
    np.testing.assert_allclose(checkpoint.probabilities(probe), model.probabilities(probe), atol=1e-6)
    exported = Recognizer.load(export_onnx(model, tmp_path / "m.onnx"))
    assert np.abs(exported.probabilities(probe) - model.probabilities(probe)).max() < 1e-5


def test_bad_onnx_files_get_one_line(tmp_path):
    foreign = tmp_path / "foreign.onnx"
    foreign.write_bytes(b"\x08\x07not really a model")
    with pytest.raises(InputError, match="not an ONNX model onnxruntime can run"):
        Recognizer.load(foreign)
    done = run_lfo("recognize", "--image", str(tmp_path / "x.png"), "--model", str(foreign), "--object", "mug")
    assert done.returncode != 0 and "Traceback" not in done.stderr


def test_lfo_onnx_refuses_to_overwrite_its_checkpoint(tmp_path):
    checkpoint = resources.files("lfo").joinpath("models", "default.pt")
    done = run_lfo("onnx", str(checkpoint), "-o", str(checkpoint))
    assert done.returncode != 0 and "would replace the checkpoint" in done.stderr


def test_recognition_and_teaching_run_without_torch(tmp_path):
    """recognize and teach on an image never import torch (the ONNX model runs with onnxruntime),
    nor matplotlib (toppra's plotting helpers get a stand-in)."""
    from PIL import Image

    image = tmp_path / "hand.png"
    Image.fromarray(_images(1, 96, 1)[0]).save(image)
    code = (
        "import sys, lfo.cli\n"
        "for argv in ({recognize}, {teach}):\n"
        "    code = lfo.cli.main(argv)\n"
        "    assert code == 0, code\n"
        "print(sorted(m for m in ('torch', 'torchvision', 'matplotlib') if m in sys.modules))\n"
    ).format(
        recognize=["recognize", "--image", str(image), "--object", "apple", "--json"],
        teach=["teach", "--image", str(image), "--instruction", "Pick up the apple", "-o", str(tmp_path / "r.yaml"), "--no-physics"],
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.strip().splitlines()[-1] == "[]"
