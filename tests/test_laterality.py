"""Which hand an image shows: the head's fit, its thresholds, and what recognize and teach do with a left hand."""

import json

import numpy as np
import pytest
from PIL import Image

from lfo.recognition.laterality import SURE, fit_laterality, hand_of
from lfo.recognition.recognizer import Recognizer

from conftest import run_lfo


def test_the_head_learns_a_direction_and_says_how_often_it_decides():
    rng = np.random.default_rng(0)
    direction = rng.normal(size=32)

    def look(n, side):
        return rng.normal(size=(n, 32)) + side * 0.6 * direction

    head = fit_laterality(look(300, -1), look(300, +1), look(100, -1), look(100, +1))
    assert head.info["fit_accuracy"] > 0.95 and head.info["heldout_accuracy"] > 0.9
    assert 0 < head.info["heldout_decided"] <= 1
    assert head.p_left(direction[None] * 3)[0] > SURE > head.p_left(-direction[None] * 3)[0] + 0.5


def test_hand_of_decides_only_when_sure_and_only_on_reliable_images():
    assert hand_of(0.95, True) == "left" and hand_of(0.05, True) == "right"
    assert hand_of(0.5, True) == "unsure" and hand_of(0.95, False) == "unknown"


@pytest.fixture(scope="module")
def renders(tmp_path_factory):
    from lfo.recognition.network import torch_before_gl

    torch_before_gl()  # the torch comparison below comes after the renderer's GL context
    from lfo.synth.run import render_set

    out = tmp_path_factory.mktemp("ycb")
    render_set("ycb", 1, 128, out, seed=7, progress=False, workers=1)
    return sorted(out.rglob("*.png"))


def test_the_shipped_model_tells_rendered_right_hands_from_their_mirror_images(renders):
    model = Recognizer.load()
    assert model.calibration.laterality is not None
    images = np.stack([np.asarray(Image.open(p).convert("RGB")) for p in renders])
    right = model.assess(images).p_left
    left = model.assess(np.ascontiguousarray(images[:, :, ::-1])).p_left
    accuracy = np.mean(np.r_[right < 0.5, left >= 0.5])
    assert accuracy >= 0.8, accuracy  # the held-out look's figure is in the model card
    torch_model = Recognizer.load(runtime="torch")
    assert np.abs(torch_model.assess(images[:8]).p_left - right[:8]).max() < 1e-5


def test_a_left_hand_is_mirrored_planned_and_flagged_never_silent(renders, tmp_path):
    model = Recognizer.load()
    images = np.stack([np.asarray(Image.open(p).convert("RGB")) for p in renders])
    p_left = model.assess(np.ascontiguousarray(images[:, :, ::-1])).p_left
    pick = int(np.argmax(p_left))  # the mirror image the head is surest shows a left hand
    assert p_left[pick] >= SURE
    left = tmp_path / "left.png"
    Image.fromarray(np.ascontiguousarray(images[pick, :, ::-1])).save(left)
    done = run_lfo("recognize", "--image", str(left), "--object", "apple", "--json")
    seen = json.loads(done.stdout)
    assert seen["laterality"]["hand"] == "left" and seen["laterality"]["mirrored"] is True
    assert "left_hand" in seen["flags"]
    record = tmp_path / "r.json"
    done = run_lfo("teach", "--image", str(left), "--instruction", "Pick up the apple with your right hand",
                   "-o", str(record), "--no-physics")  # fmt: skip
    assert done.returncode in (0, 4), done.stderr
    data = json.loads(record.read_text())
    assert data["recognition"]["laterality"]["hand"] == "left"
    flags = " ".join(data["flags"])
    assert "mirrored for recognition" in flags and "laterality_disagrees" in flags
