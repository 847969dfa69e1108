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
    assert np.isnan(c.densities[0].means[3]).all() and c.info["heldout_flagged"] == pytest.approx(0.01, abs=0.002)
    far = centres[:1] + 8.0
    assert c.scores(far)[0] > c.threshold > c.scores(centres)[0]


def test_each_depth_has_its_density_and_a_point_strange_at_one_depth_is_flagged():
    """Two column blocks: the score is the larger of their distances, each scaled to its
    held-out quantile, so a point ordinary in one block and far in the other is flagged."""
    rng = np.random.default_rng(3)
    centres = rng.normal(0.0, 5.0, (3, 6))
    fit_y, held_y = rng.integers(0, 3, 3000), rng.integers(0, 3, 2000)
    fit_x = centres[fit_y] + rng.normal(size=(3000, 6)) * np.r_[np.ones(3), 10 * np.ones(3)]
    held_x = centres[held_y] + rng.normal(size=(2000, 6)) * np.r_[np.ones(3), 10 * np.ones(3)]
    logits = np.eye(3)[held_y] * 3.0 + rng.normal(size=(2000, 3))
    c = fit_calibration(fit_x, fit_y, held_x, logits, held_y, n_classes=3, blocks=((0, 3), (3, 6)))
    assert [(d.start, d.stop) for d in c.densities] == [(0, 3), (3, 6)]
    assert c.info["heldout_flagged"] == pytest.approx(0.01, abs=0.002) and 1.0 <= c.threshold < 1.5
    strange_first, strange_second = centres[:1].copy(), centres[:1].copy()
    strange_first[0, :3] += 6.0  # 6 standard deviations in the first block
    strange_second[0, 3:] += 6.0  # 0.6 of one in the second: ordinary there
    assert c.scores(strange_first)[0] > c.threshold > c.scores(strange_second)[0]


def test_the_distance_is_the_smallest_mahalanobis_distance_to_a_class_mean():
    from lfo.recognition.reliability import FeatureDensity

    rng = np.random.default_rng(6)
    features, labels = rng.normal(size=(600, 5)) * [1, 2, 3, 4, 5], rng.integers(0, 3, 600)
    density = FeatureDensity.fit(features, labels, 4, 0, 5)  # class 3 has no images: NaN means
    probe = rng.normal(size=(7, 5)) * 4
    direct = [min((x - m) @ density.precision @ (x - m) for m in density.means[:3]) for x in probe]
    np.testing.assert_allclose(density.distances(probe), direct, rtol=1e-10)


def test_a_calibration_from_before_the_two_depths_loads_as_one_unscaled_density(shipped):
    """Checkpoints calibrated before 2026-12-17 kept one density on the last stage's columns."""
    from lfo.recognition.reliability import Calibration

    new = shipped.calibration.to_payload()
    old = {k: v for k, v in new.items() if k != "densities"}
    old.update(means=new["densities"][0]["means"], precision=new["densities"][0]["precision"])
    loaded = Calibration.from_payload(old)
    (density,) = loaded.densities
    assert (density.start, density.stop, density.scale) == (0, shipped.calibration.densities[0].stop, 1.0)
    last_stage = shipped.calibration.densities[0]
    features = np.random.default_rng(4).normal(size=(3, shipped.calibration.densities[-1].stop))
    np.testing.assert_allclose(loaded.scores(features), last_stage.distances(features) * last_stage.scale)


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
    assert not evidence.reliable[0]
    db = AffordanceDB.shipped()
    result = fuse_one(shipped, evidence.p[0], db, "apple", "varied", kind, evidence.checks()[0])
    assert result.method == "varied-only" and FLAG_UNRELIABLE in result.flags and not result.evidence["reliable"]
    apple = db.entries["apple"].varied
    assert result.grasp_type == max(apple, key=apple.get)


def test_the_no_hand_head_flags_what_the_distance_lets_through():
    """An image near the training features (a small score) but read as showing no hand is
    unreliable; the check says which of the two made it so."""
    from lfo.recognition.presence import NO_HAND, fit_presence
    from lfo.recognition.recognizer import ImageCheck

    rng = np.random.default_rng(5)
    hands, no_hands = rng.normal(0.0, 1.0, (400, 6)), rng.normal(0.0, 1.0, (400, 6)) + np.r_[2.0, np.zeros(5)]
    head = fit_presence(hands, no_hands, rng.normal(0.0, 1.0, (200, 6)))
    assert head.info["heldout_hands_flagged"] < 0.25 < 0.75 < head.info["fit_no_hands_flagged"]
    p = head.p_no_hand(np.array([[4.0, 0, 0, 0, 0, 0], [-2.0, 0, 0, 0, 0, 0]]))
    assert p[0] > NO_HAND > p[1]
    seen = ImageCheck(0.5, 1.0, float(p[0]))
    assert not seen.reliable and seen.why_unreliable().startswith("no hand seen")
    assert seen.to_dict()["reliable"] is False and seen.to_dict()["p_no_hand"] == pytest.approx(p[0], abs=1e-4)
    far = ImageCheck(2.0, 1.0, float(p[1]))
    assert not far.reliable and far.why_unreliable().startswith("out-of-distribution score 2.00 > threshold 1.00")
    assert ImageCheck(0.5, 1.0, float(p[1])).reliable and ImageCheck(0.5, 1.0).why_unreliable() == ""


def test_the_shipped_no_hand_head_flags_rendered_scenes_without_the_hand(shipped, tmp_path):
    from lfo.recognition.network import torch_before_gl

    torch_before_gl()
    from lfo.synth.run import render_set

    render_set("no-hand-empty", 1, 128, tmp_path / "empty", seed=61, progress=False, workers=1)
    images = np.stack([np.asarray(Image.open(p).convert("RGB")) for p in sorted((tmp_path / "empty").rglob("*.png"))])
    evidence = shipped.assess(images)
    assert np.mean(evidence.p_no_hand > 0.5) > 0.8 and np.mean(~evidence.reliable) > 0.8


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
    for a, b in zip(again.calibration.densities, shipped.calibration.densities, strict=True):
        np.testing.assert_allclose(a.precision, b.precision, rtol=1e-6)
    blue = tmp_path / "blue.png"
    Image.new("RGB", (200, 200), (30, 60, 220)).save(blue)
    r = run_lfo("recognize", "--image", str(blue), "--object", "apple", "--json")
    d = json.loads(r.stdout)
    assert r.returncode == 0 and d["method"] == "varied-only" and "image_unreliable" in d["flags"]
    r = run_lfo("teach", "--image", str(blue), "--instruction", "Pick up the apple", "--no-physics", "-o", str(tmp_path / "r.yaml"))
    assert "image evidence UNRELIABLE" in r.stdout and "varied-only" in r.stdout
    record = (tmp_path / "r.yaml").read_text()
    assert "image_unreliable" in record and "reliable: false" in record


def test_calibration_sets_know_which_renders_show_a_left_hand(shipped, tmp_path):
    """ycb-varied mirrors some renders into left hands; the laterality head is fitted with each
    image sorted by the hand it shows, as the manifest's randomised.left column says."""
    import csv

    from grasp_map.taxonomy import default_taxonomy
    from lfo.recognition.network import torch_before_gl
    from lfo.recognition.reliability import _load_sets

    torch_before_gl()
    from lfo.synth.run import render_set

    render_set("ycb-varied", 1, 128, tmp_path / "varied", seed=3, progress=False, workers=1)
    render_set("ycb", 1, 128, tmp_path / "ycb", seed=3, progress=False, workers=1)
    with open(tmp_path / "varied" / "manifest.csv", newline="") as f:
        truth = [r["randomised.left"] == "True" for r in csv.DictReader(f)]
    loaded, left = _load_sets(shipped, [tmp_path / "varied", str(tmp_path / "ycb")], default_taxonomy(), False, "x")
    assert len(left) == len(loaded.labels) == len(truth) + 53
    assert list(left[: len(truth)]) == truth and 0 < sum(truth) < len(truth) and not left[len(truth) :].any()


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
