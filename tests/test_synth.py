"""Small real renders of the synthetic sets (MuJoCo offscreen, the MyoHand)."""

import csv
import json

import numpy as np
import pytest
from PIL import Image

from grasp_map.catalog import default_catalog
from lfo.affordance import AffordanceDB
from lfo.synth.run import build_plan, render_set
from lfo.synth.sets import looks, pairs, parse_splits, set_spec
from lfo_base.errors import InputError

from conftest import run_lfo, synth_item


def test_files_and_manifest_agree_and_resume(tmp_path):
    out = tmp_path / "ycb"
    report = render_set("ycb", 1, 32, out, seed=3, progress=False)
    with open(out / "manifest.csv") as f:
        rows = list(csv.DictReader(f))
    files = sorted(p.relative_to(out).as_posix() for p in out.rglob("*.png"))
    assert (
        report.total
        == len(rows)
        == len(files)
        == len(pairs(set_spec("ycb"), AffordanceDB.shipped(), default_catalog()))
    )
    assert sorted(r["path"] for r in rows) == files
    row = rows[0]
    assert {
        "object",
        "grasp",
        "label",
        "set",
        "split",
        "seed",
        "wrist.pro_sup_r",
        "cam_distance",
        "skin_rgb.0",
        "backdrop_texture",
        "light_azimuth_deg",
    } <= set(row)
    assert row["path"] == f"{row['split']}/{row['label']}/{row['object']}_0000.png"
    assert Image.open(out / row["path"]).size == (32, 32)
    # An interrupted run: lose two images, rerun, only those are rendered, pixels identical.
    lost = [out / rows[0]["path"], out / rows[5]["path"]]
    before = [np.asarray(Image.open(p)) for p in lost]
    for p in lost:
        p.unlink()
    again = render_set("ycb", 1, 32, out, seed=3, progress=False)
    assert (again.rendered, again.skipped) == (2, report.total - 2)
    assert all(np.array_equal(b, np.asarray(Image.open(p))) for b, p in zip(before, lost, strict=True))
    assert not list(out.rglob("*.tmp"))
    with pytest.raises(InputError, match="other arguments"):
        render_set("ycb", 1, 48, out, seed=3, progress=False)


def test_same_seed_same_pixels_other_seed_other_pixels(renderer):
    spec = set_spec("ycb")
    a = renderer.render(synth_item("ycb", "mug", "large_diameter", seed=1), spec)
    b = renderer.render(synth_item("ycb", "mug", "large_diameter", seed=1), spec)
    c = renderer.render(synth_item("ycb", "mug", "large_diameter", seed=2), spec)
    assert a.shape == (64, 64, 3) and a.dtype == np.uint8
    assert np.array_equal(a, b)
    assert np.abs(a.astype(int) - c.astype(int)).mean() > 5


def test_grasp_types_give_different_hands(renderer):
    """Same object and image parameters, other grasp type: the hand itself differs."""
    from dataclasses import replace

    spec = set_spec("mimed-test")
    base = synth_item("mimed-test", "fork", "tripod")
    images = {}
    for grasp in ("tripod", "prismatic_4_finger", "prismatic_2_finger"):
        images[grasp] = renderer.render(replace(base, grasp=grasp), spec).astype(int)
    diffs = [
        np.abs(images[a] - images[b]).mean()
        for a, b in [
            ("tripod", "prismatic_4_finger"),
            ("tripod", "prismatic_2_finger"),
            ("prismatic_4_finger", "prismatic_2_finger"),
        ]
    ]
    assert min(diffs) > 2.0, diffs


def test_hold_closes_the_fingers_onto_the_object(renderer):
    errors = [
        renderer.hold(o, g, (1, 1, 1))[0].contact_error
        for o, g in [
            ("apple", "power_sphere"),
            ("chip_can", "large_diameter"),
            ("mug", "precision_sphere"),
            ("pitcher", "small_diameter"),
        ]
    ]
    assert max(errors) < 0.003, errors


def test_mimed_scenes_have_no_object_geometry(renderer):
    from lfo.synth.scene import HIDDEN_GROUP

    spec = set_spec("mimed-test")
    item = synth_item("mimed-test", "apple", "power_sphere")
    renderer.render(item, spec)
    scene = renderer.scene
    assert all(scene.model.geom_group[g] == HIDDEN_GROUP for g in scene._slots)
    with_object = renderer.render(item, set_spec("ycb"))
    assert any(scene.model.geom_group[g] != HIDDEN_GROUP for g in scene._slots)
    assert np.abs(with_object.astype(int) - renderer.render(item, spec).astype(int)).mean() > 1


def test_mimed_sets_exclude_what_the_paper_excludes():
    db, cat = AffordanceDB.shipped(), default_catalog()
    mimed = pairs(set_spec("mimed-train"), db, cat)
    objects = {o for o, _ in mimed}
    assert not objects & {"glass_cleaner", "wine_glass", "abrasive_sponge", "pitcher", "cooking_skillet"}
    assert "small_diameter" not in {g for _, g in mimed}
    assert len(objects) == 16
    assert set(pairs(set_spec("ycb"), db, cat)) == {(k, g) for k, e in db.entries.items() for g in e.support}


def test_mimic_looks_never_reuse_a_training_look():
    for obj, entry in looks().items():
        canonical = entry["ycb"][0]
        for variant in entry["mimic"]:
            assert variant.colours != canonical.colours, obj
            assert variant.scale != (1.0, 1.0, 1.0) or variant.textures != canonical.textures, obj
    from lfo.affordance import AffordanceDB

    assert set(looks()) == set(AffordanceDB.shipped().keys()) <= set(default_catalog().keys())


def test_mimed_lighting_differs_between_train_and_test():
    train, test = set_spec("mimed-train").lighting, set_spec("mimed-test").lighting
    assert train["azimuth"][1] < test["azimuth"][0] or test["azimuth"][1] < train["azimuth"][0]


def test_splits():
    assert parse_splits("train=0.8,valid=0.2", {}) == {"train": 0.8, "valid": 0.2}
    for bad in ("train=0.8", "train=abc", "=1.0", "train=1.5"):
        with pytest.raises(InputError):
            parse_splits(bad, {})
    _, _, items = build_plan("ycb", 10, 0, "train=0.8,valid=0.2")
    apple = [i.split for i in items if i.object == "apple" and i.grasp == "power_sphere"]
    assert apple.count("train") == 8 and apple.count("valid") == 2


def test_preview_sheet(tmp_path):
    from lfo.synth.preview import render_preview

    path = render_preview("mimed-test", tmp_path / "sheet.png", size=32)
    image = Image.open(path)
    assert image.size[0] > 4 * 32 and image.size[1] >= 12 * 32


def test_cli_synth_and_missing_gl_backend(tmp_path):
    r = run_lfo(
        "synth",
        "--set",
        "mimed-test",
        "--per-pair",
        "1",
        "--size",
        "24",
        "--out",
        str(tmp_path / "m"),
        "--workers",
        "2",
        "--quiet",
    )
    assert r.returncode == 0, r.stderr
    assert json.loads((tmp_path / "m" / "synth.json").read_text())["set"] == "mimed-test"
    r = run_lfo("synth", "--set", "ycb", "--per-pair", "1", "--out", str(tmp_path / "x"), env={"MUJOCO_GL": "osmesa"})
    assert r.returncode == 5
    assert len(r.stderr.strip().splitlines()) == 1 and "offscreen OpenGL" in r.stderr and "Traceback" not in r.stderr
    r = run_lfo("synth", "--set", "ycb", "--per-pair", "0", "--out", str(tmp_path / "y"))
    assert r.returncode == 2 and "--per-pair" in r.stderr


def test_the_sampled_sun_shades_the_picture(renderer):
    """The light's direction and strength reach the render (they once did nothing: MuJoCo
    computes a light's world direction only in mj_camlight)."""
    from dataclasses import replace

    spec = set_spec("ycb")
    item = synth_item("ycb", "chip_can", "large_diameter")

    def shot(**light):
        return renderer.render(replace(item, params=replace(item.params, **light)), spec).astype(int)

    lit = shot(light_diffuse=0.85)
    assert np.abs(lit - shot(light_diffuse=0.0)).mean() > 5
    turned = shot(light_diffuse=0.85, light_azimuth_deg=item.params.light_azimuth_deg + 180.0)
    assert np.abs(lit - turned).mean() > 2
