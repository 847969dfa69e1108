"""How sure the recognizer is: temperature scaling, the out-of-distribution check, the fallback."""

import json
from importlib import resources

import numpy as np
import pytest
from PIL import Image

from lfo.affordance import AffordanceDB
from lfo.recognition.recognize import FLAG_UNRELIABLE, fuse_one
from lfo.recognition.recognizer import Recognizer
from lfo.recognition.reliability import expected_calibration_error, fit_calibration, fit_temperature, softmax

from conftest import run_lfo


@pytest.fixture(scope="module")
def shipped():
    return Recognizer.load()


@pytest.fixture(scope="module")
def rendered(tmp_path_factory):
    """A few images of the training look (ycb), rendered at the shipped model's input size."""
    from lfo.recognition.network import torch_before_gl

    torch_before_gl()
    from lfo.synth.run import render_set

    out = tmp_path_factory.mktemp("ycb")
    render_set("ycb", 1, 128, out, seed=5, progress=False, workers=1)
    return sorted(out.rglob("*.png"))[:12]


def test_temperature_is_recovered_from_labels_drawn_at_that_temperature():
    rng = np.random.default_rng(0)
    logits = rng.normal(0.0, 4.0, (4000, 13))
    p_true = softmax(logits, 2.5)
    labels = np.array([rng.choice(13, p=p) for p in p_true])
    assert fit_temperature(logits, labels) == pytest.approx(2.5, rel=0.08)
    assert expected_calibration_error(p_true, labels) < 0.03 < expected_calibration_error(softmax(logits), labels)


def test_mahalanobis_threshold_flags_one_percent_of_the_held_out_look_and_far_points():
    rng = np.random.default_rng(1)
    centres = rng.normal(0.0, 5.0, (3, 8))
    fit_y, held_y = rng.integers(0, 3, 3000), rng.integers(0, 3, 2000)
    fit_x = centres[fit_y] + rng.normal(size=(3000, 8))
    held_x = centres[held_y] + rng.normal(size=(2000, 8))
    logits = np.eye(3)[held_y] * 3.0 + rng.normal(size=(2000, 3))
    c = fit_calibration(fit_x, fit_y, held_x, logits, held_y, n_classes=4)  # class 3 has no images
    assert np.isnan(c.means[3]).all() and c.info["heldout_flagged"] == pytest.approx(0.01, abs=0.002)
    far = centres[:1] + 8.0
    assert c.scores(far)[0] > c.threshold > c.scores(centres)[0]


@pytest.mark.parametrize("kind", ["blue", "black", "noise", "gradient", "stripes"])
def test_images_with_no_hand_are_flagged_and_answered_by_the_affordance_alone(shipped, kind):
    rng = np.random.default_rng(2)
    size = shipped.input_size
    image = {
        "blue": np.broadcast_to(np.array([30, 60, 220], np.uint8), (size, size, 3)),
        "black": np.zeros((size, size, 3), np.uint8),
        "noise": rng.integers(0, 256, (size, size, 3)).astype(np.uint8),
        "gradient": np.broadcast_to(np.linspace(0, 255, size)[None, :, None], (size, size, 3)).astype(np.uint8),
        "stripes": np.broadcast_to((((np.arange(size) // 8) % 2) * 255)[:, None, None], (size, size, 3)).astype(np.uint8),
    }[kind]
    evidence = shipped.assess(np.ascontiguousarray(image))
    assert not evidence.reliable[0] and evidence.scores[0] > evidence.threshold
    db = AffordanceDB.shipped()
    result = fuse_one(shipped, evidence.p[0], db, "apple", "varied", kind, (evidence.scores[0], evidence.threshold))
    assert result.method == "varied-only" and FLAG_UNRELIABLE in result.flags and not result.evidence["reliable"]
    apple = db.entries["apple"].varied
    assert result.grasp_type == max(apple, key=apple.get)


def test_images_of_the_training_look_are_not_flagged(shipped, rendered):
    from lfo.recognition.images import load_image

    images = np.stack([load_image(p, shipped.input_size) for p in rendered])
    evidence = shipped.assess(images)
    assert evidence.reliable.all(), evidence.scores
    np.testing.assert_allclose(evidence.p, softmax(np.log(shipped.probabilities(images)), shipped.calibration.temperature))


def test_tiny_mass_on_the_support_counts_as_outside_it(shipped):
    db = AffordanceDB.shipped()
    support = {db.taxonomy.index(g) for g in db.entries["apple"].varied}
    p = np.full(len(shipped.classes), 1e-8)
    outside = next(i for i in range(len(p)) if db.taxonomy.index(shipped.classes[i]) not in support)
    p[outside] = 1.0
    result = fuse_one(shipped, p / p.sum(), db, "apple", "varied", "x")
    assert "cnn_outside_support" in result.flags and result.method == "varied-only"


def test_calibration_is_kept_in_the_checkpoint_and_the_cli_says_unreliable(shipped, tmp_path):
    path = Recognizer.load(runtime="torch").save(tmp_path / "copy.pt", half=True)
    again = Recognizer.load(path)
    assert again.calibration.threshold == pytest.approx(shipped.calibration.threshold)
    np.testing.assert_allclose(again.calibration.precision, shipped.calibration.precision, rtol=1e-6)
    blue = tmp_path / "blue.png"
    Image.new("RGB", (200, 200), (30, 60, 220)).save(blue)
    r = run_lfo("recognize", "--image", str(blue), "--object", "apple", "--json")
    d = json.loads(r.stdout)
    assert r.returncode == 0 and d["method"] == "varied-only" and "image_unreliable" in d["flags"]
    r = run_lfo("teach", "--image", str(blue), "--instruction", "Pick up the apple", "--no-physics", "-o", str(tmp_path / "r.yaml"))
    assert "image evidence UNRELIABLE" in r.stdout and "varied-only" in r.stdout
    record = (tmp_path / "r.yaml").read_text()
    assert "image_unreliable" in record and "reliable: false" in record


def test_lfo_calibrate_writes_the_calibration_into_a_checkpoint(tmp_path):
    from lfo.synth.run import render_set

    for look in ("ycb", "ycb-mimic"):
        render_set(look, 1, 128, tmp_path / look, seed=7, progress=False, workers=1)
    out = tmp_path / "calibrated.pt"
    shipped_file = resources.files("lfo").joinpath("models", "default.pt")
    r = run_lfo(
        "calibrate", str(shipped_file),
        "--fit", str(tmp_path / "ycb" / "manifest.csv"), "--heldout", str(tmp_path / "ycb-mimic" / "manifest.csv"),
        "-o", str(out), "--quiet", "--threads", "2",
    )
    assert r.returncode == 0, r.stderr
    assert "temperature" in r.stdout and Recognizer.load(out).calibration.info["n_heldout"] > 26
