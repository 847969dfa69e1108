"""The grasp-type CNN: images, training, checkpoints, fusion with affordance."""

import numpy as np
import pytest
from PIL import Image

from grasp_map.taxonomy import default_taxonomy
from lfo.affordance import AffordanceDB
from lfo.datasets import LabelledImage
from lfo.recognition.images import load_image
from lfo.recognition.recognize import fuse_one
from lfo.recognition.recognizer import Recognizer
from lfo.recognition.train import ImageSet, TrainConfig, augment, load_set, train
from lfo_base.errors import InputError, NotFoundError

from conftest import run_lfo

CLASSES = ("power_sphere", "tripod", "medium_wrap")


def _toy_set(n_per_class: int, size: int, seed: int) -> ImageSet:
    """Three classes a CNN can tell apart: a bright square in a different corner, on noise."""
    rng = np.random.default_rng(seed)
    images, labels = [], []
    for label in range(3):
        for _ in range(n_per_class):
            im = rng.integers(0, 90, (size, size, 3), dtype=np.uint8)
            r, c = [(0, 0), (size // 2, 0), (0, size // 2)][label]
            im[r : r + size // 2, c : c + size // 2] = 220
            images.append(im)
            labels.append(label)
    return ImageSet(np.stack(images), np.asarray(labels))


@pytest.fixture(scope="module")
def trained():
    config = TrainConfig(input_size=32, epochs=3, patience=3, batch_size=16, seed=0, threads=2, translate=0.0)
    prior = {g: 1 / 3 for g in CLASSES}
    return train(_toy_set(20, 32, 0), _toy_set(6, 32, 1), CLASSES, prior, config, progress=False)


def test_training_lowers_the_loss_and_learns(trained):
    history = trained.metrics["history"]
    assert history[-1]["loss"] < history[0]["loss"]
    assert trained.metrics["valid_accuracy"] > 0.6
    assert trained.recipe["optimiser"] == "Adam" and trained.recipe["seed"] == 0


def test_training_is_deterministic_for_a_seed():
    config = TrainConfig(input_size=32, epochs=1, batch_size=16, seed=5, threads=2)
    prior = {g: 1 / 3 for g in CLASSES}
    a = train(_toy_set(8, 32, 0), _toy_set(2, 32, 1), CLASSES, prior, config, progress=False)
    b = train(_toy_set(8, 32, 0), _toy_set(2, 32, 1), CLASSES, prior, config, progress=False)
    probe = _toy_set(2, 32, 9).images
    assert np.array_equal(a.probabilities(probe), b.probabilities(probe))


def test_a_frozen_backbone_trains_only_the_classifier(tmp_path):
    from lfo.recognition.network import BACKBONES, build_network

    heads = {"resnet18": {"fc"}, "mobilenet_v3_small": {"classifier.0", "classifier.3"}, "efficientnet_b0": {"classifier.1"}}
    for backbone, head in heads.items():
        net = build_network(backbone, 7, freeze_backbone=True)
        trained = {name.rsplit(".", 1)[0] for name, p in net.named_parameters() if p.requires_grad}
        assert trained == head, backbone
        assert [m.out_features for m in net.modules() if hasattr(m, "out_features")][-1] == 7
    assert set(heads) <= set(BACKBONES)


def test_backbone_weights_from_a_file_keep_the_fresh_head(tmp_path):
    import torch
    import torchvision

    from lfo.recognition.network import build_network

    donor = torchvision.models.mobilenet_v3_small(weights=None)
    torch.save(donor.state_dict(), tmp_path / "w.pt")
    net = build_network("mobilenet_v3_small", 5, weights=tmp_path / "w.pt")
    assert torch.equal(net.features[0][0].weight, donor.features[0][0].weight)
    assert net.classifier[3].out_features == 5
    with pytest.raises(InputError, match="do not fit mobilenet_v3_small"):
        torch.save(torchvision.models.resnet18(weights=None).state_dict(), tmp_path / "r.pt")
        build_network("mobilenet_v3_small", 5, weights=tmp_path / "r.pt")


def test_checkpoint_round_trips_predictions(trained, tmp_path):
    probe = _toy_set(3, 32, 7).images
    path = trained.save(tmp_path / "m.pt")
    loaded = Recognizer.load(path)
    assert loaded.classes == CLASSES and loaded.input_size == 32 and loaded.grasp_prior == trained.grasp_prior
    assert loaded.metrics["valid_accuracy"] == trained.metrics["valid_accuracy"]
    assert np.array_equal(loaded.probabilities(probe), trained.probabilities(probe))
    half = Recognizer.load(trained.save(tmp_path / "h.pt", half=True))
    assert (tmp_path / "h.pt").stat().st_size < 0.6 * (tmp_path / "m.pt").stat().st_size
    np.testing.assert_allclose(half.probabilities(probe), trained.probabilities(probe), atol=0.02)


def test_mismatched_or_broken_checkpoints(trained, tmp_path):
    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"not a checkpoint")
    with pytest.raises(InputError, match="not an lfo checkpoint"):
        Recognizer.load(bad)
    with pytest.raises(NotFoundError, match="file does not exist"):
        Recognizer.load(tmp_path / "missing.pt")
    truncated = tmp_path / "cut.pt"
    truncated.write_bytes(trained.save(tmp_path / "full.pt").read_bytes()[:5000])
    with pytest.raises(InputError):
        Recognizer.load(truncated)
    foreign = Recognizer(
        trained.network, ("lateral", "tripod", "medium_wrap"), 32, "resnet18", trained.mean, trained.std, {}
    )
    with pytest.raises(NotFoundError, match="class 'lateral' is not a grasp type"):
        foreign.columns_in(default_taxonomy())


def test_model_output_is_mapped_by_id_onto_the_taxonomy(trained):
    tax = default_taxonomy()
    probs = trained.probabilities(_toy_set(1, 32, 3).images)
    full = trained.to_taxonomy(probs, tax)
    assert full.shape == (3, 13)
    np.testing.assert_allclose(full[:, tax.index("tripod")], probs[:, 1])
    assert np.all(full[:, tax.index("small_diameter")] == 0)


def test_fusion_with_affordance_and_fallbacks(trained):
    db = AffordanceDB.shipped()
    p = np.array([0.2, 0.7, 0.1])  # power_sphere, tripod, medium_wrap
    apple = fuse_one(trained, p, db, "the red apple", "varied", "x.png")
    assert apple.grasp_type == "power_sphere" and apple.method == "cnn+varied" and apple.match.key == "apple"
    assert sum(apple.posterior.values()) == pytest.approx(1.0)
    unknown = fuse_one(trained, p, db, "teapot", "varied", "x.png")
    assert unknown.grasp_type == "tripod" and unknown.method == "cnn" and unknown.flags == ["no_affordance_match"]
    none = fuse_one(trained, p, db, None, "varied", "x.png")
    assert none.flags == ["no_object_name"]
    mug = fuse_one(trained, p, db, "mug", "varied", "x.png")
    assert any(f.startswith("model_lacks_types") for f in mug.flags) or mug.flags == ["cnn_outside_support"]


def test_images_of_any_size_with_exif_orientation(tmp_path):
    im = Image.new("RGB", (40, 20), (0, 0, 255))
    im.paste((255, 0, 0), (0, 0, 20, 20))  # left half red
    exif = Image.Exif()
    exif[0x0112] = 6  # orientation: rotate 90 degrees clockwise to display
    im.save(tmp_path / "rot.jpg", exif=exif, quality=95)
    out = load_image(tmp_path / "rot.jpg", 16)
    assert out.shape == (16, 16, 3) and out.dtype == np.uint8
    assert out[2, 8, 0] > 200 and out[13, 8, 2] > 200  # red on top after the EXIF rotation


def test_bad_images(tmp_path):
    text = tmp_path / "notes.png"
    text.write_text("not an image")
    with pytest.raises(InputError, match="not an image"):
        load_image(text, 32)
    with pytest.raises(NotFoundError):
        load_image(tmp_path / "none.png", 32)
    with pytest.raises(InputError, match="directory"):
        load_image(tmp_path, 32)
    good = tmp_path / "good.png"
    Image.new("RGB", (10, 10)).save(good)
    items = [LabelledImage(good, "apple", "tripod"), LabelledImage(text, "apple", "tripod")]
    loaded = load_set(items, CLASSES, 32, progress=False)
    assert len(loaded.labels) == 1 and loaded.skipped[0][0] == str(text)


def test_augmentation_keeps_shape_and_range():
    import torch

    x = torch.rand(4, 3, 32, 32)
    y = augment(x, TrainConfig(), torch.Generator().manual_seed(0))
    assert y.shape == x.shape and float(y.min()) >= 0 and float(y.max()) <= 1
    assert not torch.equal(x, y)
    strong = []
    for _ in range(2):  # the strong recipe draws from torch's seeded generators: the same seed, the same images
        torch.manual_seed(3)
        strong.append(augment(x, TrainConfig(augment="strong"), torch.Generator().manual_seed(0)))
    assert torch.equal(strong[0], strong[1]) and strong[0].shape == x.shape
    assert float(strong[0].min()) >= 0 and float(strong[0].max()) <= 1 and (strong[0] - y).abs().mean() > 0.01


def test_random_convolution_restyles_colours_and_keeps_edges():
    """RandConv: a chosen image's colours change, its edges stay where they were (the
    gradients are strongest on the square's outline), the same seed gives the same batch,
    p 0 changes nothing."""
    import torch

    from lfo.recognition.train import random_convolution

    x = torch.full((6, 3, 32, 32), 0.2)
    x[:, 0, 8:24, 8:24] = 0.9  # a red square on grey
    styled = random_convolution(x, torch.Generator().manual_seed(1), p=1.0)
    assert styled.shape == x.shape and float(styled.min()) >= 0 and float(styled.max()) <= 1
    assert torch.equal(styled, random_convolution(x, torch.Generator().manual_seed(1), p=1.0))
    assert torch.equal(random_convolution(x, torch.Generator().manual_seed(1), p=0.0), x)
    inside, outside = styled[:, :, 12:20, 12:20].mean((2, 3)), styled[:, :, :4, :4].mean((2, 3))
    assert float((inside - x[:, :, 12, 12]).abs().max()) > 0.05  # the square's colour moved
    assert float((inside - outside).abs().sum(1).min()) > 0.05  # and it still stands out from the grey

    gradient = (styled[..., 1:, :] - styled[..., :-1, :]).abs().sum(1)  # (N, 31, 32): rows k to k + 1
    outline = gradient[:, 4:28, 10:22][:, [3, 19]].mean((1, 2))  # rows 7-8 and 23-24, the square's top and bottom
    flat = torch.cat([gradient[:, :2].flatten(1), gradient[:, 13:18, 12:20].flatten(1)], 1).mean(1)
    assert bool((outline > 5 * flat).all()), (outline, flat)
    mixed = augment(x, TrainConfig(augment="randconv"), torch.Generator().manual_seed(0))
    assert mixed.shape == x.shape and float(mixed.min()) >= 0 and float(mixed.max()) <= 1


def test_cli_train_and_recognize(tmp_path):
    root = tmp_path / "data"
    toy = _toy_set(6, 32, 2)
    labels = ["PowerSphere", "Tripod", "MediumWrap"]
    for split in ("train", "valid"):
        for k, (image, label) in enumerate(zip(toy.images, toy.labels, strict=True)):
            folder = root / split / labels[label]
            folder.mkdir(parents=True, exist_ok=True)
            Image.fromarray(image).save(folder / f"apple_{k}.png")
    (root / "train" / "Tripod" / "broken_0.png").write_text("truncated")
    model = tmp_path / "m.pt"
    r = run_lfo("train", str(root), "-o", str(model), "--size", "32", "--epochs", "1", "--quiet", "--threads", "2")
    assert r.returncode == 0, r.stderr
    assert "skipped" in r.stderr and "broken_0.png" in r.stderr
    image = root / "train" / "PowerSphere" / "apple_0.png"
    r = run_lfo(
        "recognize", "--image", str(image), "--instruction", "Pick up the apple", "--model", str(model), "--json"
    )
    assert r.returncode == 0, r.stderr
    import json

    d = json.loads(r.stdout)
    assert d["match"]["key"] == "apple" and d["grasp_type"] in ("power_sphere", "sphere_4_finger")
    assert set(d) >= {"p_image", "affordance", "posterior", "grasp_type", "method", "flags"}
    r = run_lfo("recognize", "--image", str(root / "train"), "--object", "apple", "--model", str(model), "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert len(d["results"]) == 18 and len(d["skipped"]) == 1
    r = run_lfo("recognize", "--image", str(root / "train"), "--object", "apple", "--model", str(model))
    assert r.returncode == 0 and r.stdout.strip().endswith("19 images: 18 recognised, 1 skipped (unreadable)")
    broken = tmp_path / "broken"
    broken.mkdir()
    for name in ("a.png", "b.jpg"):
        (broken / name).write_text("not an image")
    r = run_lfo("recognize", "--image", str(broken), "--model", str(model), "--json")
    d = json.loads(r.stdout)
    assert r.returncode == 2 and d["results"] == [] and len(d["skipped"]) == 2
    r = run_lfo("recognize", "--image", str(broken), "--model", str(model))
    assert r.returncode == 2 and r.stdout.strip().endswith("2 skipped (unreadable); every image failed")
    tuned = tmp_path / "tuned.pt"  # fine-tuning keeps the checkpoint's classes and input size
    r = run_lfo("train", str(root), "-o", str(tuned), "--init", str(model), "--size", "64", "--epochs", "1", "--lr", "1e-4", "--quiet", "--threads", "2")
    assert r.returncode == 0 and "32px, 3 classes" in r.stdout, r.stderr
    before, after = Recognizer.load(model), Recognizer.load(tuned)
    assert after.classes == before.classes and after.input_size == 32 and after.recipe["init"] == str(model)
    assert any((a != b).any() for a, b in zip(after.network.state_dict().values(), before.network.state_dict().values(), strict=True))
    r = run_lfo("train", str(root), "-o", str(tuned), "--init", str(tmp_path / "none.pt"))
    assert r.returncode == 3 and "--init" in r.stderr and "does not exist" in r.stderr
    r = run_lfo("recognize", "--image", str(tmp_path / "nothing.jpg"), "--model", str(model))
    assert r.returncode == 3 and "does not exist" in r.stderr
    r = run_lfo("recognize", "--image", str(image), "--model", str(root / "train" / "Tripod" / "broken_0.png"))
    assert r.returncode == 2 and "not an lfo checkpoint" in r.stderr and "Traceback" not in r.stderr


def test_training_on_two_datasets_takes_the_images_of_both(tmp_path):
    from lfo.recognition.train import train_on_dataset

    labels = ["PowerSphere", "Tripod", "MediumWrap"]
    roots = []
    for n, name in ((4, "a"), (2, "b")):
        root = tmp_path / name
        toy = _toy_set(n, 32, n)
        for split in ("train", "valid"):
            for k, (image, label) in enumerate(zip(toy.images, toy.labels, strict=True)):
                folder = root / split / labels[label]
                folder.mkdir(parents=True, exist_ok=True)
                Image.fromarray(image).save(folder / f"apple_{k}.png")
        roots.append(root)
    config = TrainConfig(input_size=32, epochs=1, batch_size=16, seed=0, threads=2)
    model, skipped = train_on_dataset(roots, config, progress=False)
    assert model.metrics["n_train"] == 12 + 6 and model.metrics["n_valid"] == 12 + 6 and not skipped
    assert model.metrics["dataset"] == f"{roots[0]}, {roots[1]}"


@pytest.mark.slow
def test_training_under_torchrun_on_two_processes(tmp_path):
    """torchrun with 2 CPU processes (gloo): one checkpoint, written once, in the usual format."""
    import subprocess
    import sys
    from pathlib import Path

    from conftest import LFO, user_env

    images = tmp_path / "images"
    done = run_lfo("synth", "--set", "ycb", "--per-pair", "1", "--size", "32", "--quiet", "--out", str(images))
    assert done.returncode == 0, done.stderr
    torchrun = Path(sys.executable).with_name("torchrun")
    command = [str(torchrun), "--nproc-per-node", "2", "--no-python", str(LFO), "train", str(images / "manifest.csv")]
    command += ["-o", str(tmp_path / "ddp.pt"), "--size", "32", "--epochs", "2", "--threads", "1", "--quiet"]
    done = subprocess.run(command, capture_output=True, text=True, env=user_env(), timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.count("wrote ") == 1  # process 0 reports and writes
    model = Recognizer.load(tmp_path / "ddp.pt")
    assert model.metrics["processes"] == 2 and model.recipe["processes"] == 2
    assert [h["epoch"] for h in model.metrics["history"]] == [1, 2]
    assert model.metrics["n_train"] + model.metrics["n_valid"] == 53
