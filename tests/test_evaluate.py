"""lfo evaluate on a user's labelled photos, and hand boxes that crop around the hand."""

import csv
import json

import numpy as np
import pytest
from PIL import Image

from lfo.datasets import parse_hand_box
from lfo.recognition.images import BOX_MARGIN, load_image
from lfo_base.errors import InputError

from conftest import run_lfo


def test_a_hand_box_crops_a_square_around_the_hand(tmp_path):
    picture = np.zeros((200, 300, 3), np.uint8)
    picture[:, :150] = (220, 0, 0)  # left half red, right half blue
    picture[:, 150:] = (0, 0, 220)
    path = tmp_path / "frame.png"
    Image.fromarray(picture).save(path)
    left = load_image(path, 64, (20, 60, 100, 140))  # an 80 px box in the red half: a 120 px square
    assert (left[..., 0] > 200).all() and (left[..., 2] < 20).all()
    edge = load_image(path, 64, (0, 0, 40, 40))  # the square runs off the image: filled with its mean colour
    mean = picture.reshape(-1, 3).mean(axis=0)
    np.testing.assert_allclose(edge[0, 0], mean, atol=2)
    assert BOX_MARGIN == 1.5
    with pytest.raises(InputError, match="lies outside the 300 x 200 image"):
        load_image(path, 64, (400, 10, 450, 60))
    for bad, message in [("1 2 3", "four finite numbers"), ("5 5 1 9", "x0 < x1"), ("a b c d", "not four numbers")]:
        with pytest.raises(InputError, match=message):
            parse_hand_box(bad)


def test_lfo_evaluate_reports_every_method_on_a_csv_with_hand_boxes(tmp_path):
    from lfo.recognition.network import torch_before_gl

    torch_before_gl()
    from lfo.synth.run import render_set

    render_set("ycb-mimic", 1, 128, tmp_path / "set", seed=9, progress=False, workers=1)
    rows = list(csv.DictReader((tmp_path / "set" / "manifest.csv").open()))
    table = tmp_path / "photos.csv"
    with table.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["image", "grasp_type", "object", "hand_box"])
        for i, row in enumerate(rows):
            w.writerow([str(tmp_path / "set" / row["path"]), row["grasp"], row["object"], "10 10 118 118" if i % 2 else ""])
        w.writerow([str(tmp_path / "broken.png"), "tripod", "mug", ""])
    (tmp_path / "broken.png").write_text("not an image")
    out = tmp_path / "report"
    r = run_lfo("evaluate", str(table), "--out", str(out), "--json", "--quiet")
    assert r.returncode == 0, r.stderr
    metrics = json.loads(r.stdout)
    assert metrics["images"] == len(rows) and len(metrics["skipped"]) == 1
    for method in ("cnn", "cnn+varied", "cnn+uniform"):
        m = metrics[method]
        assert np.sum(m["confusion"]) == len(rows) and 0 <= m["balanced_accuracy"] <= 1 and m["accuracy"] <= m["top3"]
        assert m["accuracy"] == pytest.approx(np.trace(m["confusion"]) / len(rows))
    assert metrics["cnn+varied"]["accuracy"] > metrics["cnn"]["accuracy"]  # the paper's point, on a look never trained on
    for name in ("metrics.json", "summary.md", "reliability.png", "confusion_cnn.png", "confusion_cnn_varied.png"):
        assert (out / name).stat().st_size > 0
    r = run_lfo("recognize", "--image", str(tmp_path / "set" / rows[0]["path"]), "--hand-box", "9", "9", "1", "1")
    assert r.returncode == 2 and "x0 < x1 and y0 < y1 needed" in r.stderr
