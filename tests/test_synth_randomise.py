"""The domain-randomised set: its draws, the camera effects and the randomised scene."""

import csv
from dataclasses import replace

import numpy as np
import pytest

from grasp_map.taxonomy import default_taxonomy
from lfo.synth.degrade import degrade
from lfo.synth.randomise import OtherHand, kelvin_rgb
from lfo.synth.run import build_plan, render_set
from lfo.synth.sets import set_spec

from conftest import synth_item


def _quiet(r, **changes):
    """``r`` with every camera effect off, then ``changes``."""
    off = dict(roll_deg=0.0, blur_px=0.0, occluder=None, exposure=0.0, noise_std=0.0, jpeg_quality=0, left=False)
    return replace(r, **{**off, **changes})


@pytest.fixture(scope="module")
def draws():
    _, _, items = build_plan("ycb-varied", 3, 0, None)
    return [i.params.randomised for i in items]


def test_only_the_randomised_set_draws_and_its_draws_are_seeded(draws):
    assert set_spec("ycb-varied").randomise and not set_spec("ycb").randomise
    _, _, plain = build_plan("ycb", 1, 0, None)
    assert all(i.params.randomised is None for i in plain)
    assert synth_item("ycb-varied", "mug", "precision_sphere", 2).params == synth_item("ycb-varied", "mug", "precision_sphere", 2).params
    assert synth_item("ycb-varied", "mug", "precision_sphere", 2, seed=1).params != synth_item("ycb-varied", "mug", "precision_sphere", 2).params
    # every draw varies over the set, within its stated ranges
    fov = np.array([d.fov_deg for d in draws])
    assert 35 <= fov.min() < 45 and 65 < fov.max() <= 75
    lights = [len(d.lights) for d in draws]
    assert set(lights) == {1, 2, 3}
    left = np.mean([d.left for d in draws])
    assert 0.4 < left < 0.6, left
    assert 0.45 < np.mean([d.table_rgb is not None for d in draws]) < 0.75
    assert {len(d.clutter) for d in draws} == {0, 1, 2, 3, 4}
    assert 0.45 < np.mean([d.object_colours is not None for d in draws]) < 0.75
    others = [d.other_hand for d in draws if d.other_hand is not None]
    assert 0.15 < len(others) / len(draws) < 0.35
    assert {o.grasp for o in others} <= set(default_taxonomy().ids) and len({o.grasp for o in others}) > 5
    assert all(0.5 <= o.beside <= 1.0 and 0.0 <= o.closure <= 0.9 for o in others)


def test_colour_temperature_runs_from_warm_to_cool():
    warm, daylight, cool = kelvin_rgb(2500), kelvin_rgb(6600), kelvin_rgb(8000)
    assert warm[0] == 1.0 and warm[2] < 0.5
    assert min(daylight) > 0.95
    assert cool[2] == 1.0 and cool[0] < 0.9


def test_a_left_hand_is_the_mirror_image(draws):
    image = np.random.default_rng(0).integers(0, 255, (64, 64, 3), dtype=np.uint8)
    right = degrade(image, _quiet(draws[0]))
    left = degrade(image, _quiet(draws[0], left=True))
    assert np.array_equal(right, image)
    assert np.array_equal(left, image[:, ::-1])


def test_a_rolled_camera_leaves_no_empty_corner(draws):
    grey = np.full((64, 64, 3), 120, dtype=np.uint8)
    grey[:, :32] = 200
    rolled = degrade(grey, _quiet(draws[0], roll_deg=30.0))
    assert rolled.min() >= 119  # no black wedge where the turned picture would not reach
    assert np.mean(rolled[:, :32] == 200) < 0.95  # and it is turned


def test_motion_blur_smears_along_its_direction_only(draws):
    stripes = np.zeros((64, 64, 3), dtype=np.uint8)
    stripes[:, ::4] = 255  # vertical lines
    along = degrade(stripes, _quiet(draws[0], blur_px=8.0, blur_angle_deg=0.0))
    across = degrade(stripes, _quiet(draws[0], blur_px=8.0, blur_angle_deg=90.0))
    assert along.astype(float).std() < 0.5 * stripes.astype(float).std()
    assert np.array_equal(across, stripes)


def test_noise_and_jpeg_are_seeded_and_change_the_picture(draws):
    image = np.full((64, 64, 3), 128, dtype=np.uint8)
    noisy = _quiet(draws[0], noise_std=8.0)
    a, b = degrade(image, replace(noisy, noise_seed=3)), degrade(image, replace(noisy, noise_seed=3))
    c = degrade(image, replace(noisy, noise_seed=4))
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    assert 7 < a.astype(float).std() < 9
    compressed = degrade(image, replace(noisy, jpeg_quality=30, noise_seed=3))
    assert compressed.astype(float).std() < 0.6 * a.astype(float).std()  # JPEG smooths the grain away


def test_auto_exposure_brings_a_dark_picture_up(draws):
    dark = np.full((64, 64, 3), 60, dtype=np.uint8)
    exposed = degrade(dark, _quiet(draws[0], exposure=200.0))
    assert exposed.mean() == pytest.approx(3.0 * 60, abs=1)  # up to the largest gain the ranges allow


def test_randomised_render_is_reproducible_and_leaves_the_plain_scene_as_it_was(renderer):
    plain_item = synth_item("ycb", "mug", "large_diameter")
    varied_item = synth_item("ycb-varied", "mug", "large_diameter", 1)
    first = renderer.render(plain_item, set_spec("ycb"))
    varied = renderer.render(varied_item, set_spec("ycb-varied"))
    again = renderer.render(varied_item, set_spec("ycb-varied"))
    assert np.array_equal(varied, again)
    assert np.abs(varied.astype(int) - first.astype(int)).mean() > 10
    assert np.array_equal(renderer.render(plain_item, set_spec("ycb")), first)


def test_every_scene_draw_shows(renderer, draws):
    """Table, clutter, sleeve, three lights with shadows: each changes the picture."""
    scene = renderer.scene
    item = synth_item("ycb-varied", "apple", "power_sphere")
    spec = set_spec("ycb-varied")
    base = _quiet(item.params.randomised, table_rgb=None, clutter=(), sleeve_rgb=None, shadows=False, lights=draws[0].lights[:1])
    with_clutter = next(d for d in draws if len(d.clutter) == 4).clutter

    def shot(**changes):
        params = replace(item.params, randomised=replace(base, **changes))
        return renderer.render(replace(item, params=params), spec).astype(int)

    reference = shot()
    for changes in (
        {"table_rgb": (0.9, 0.1, 0.1), "table_drop": 0.0},
        {"clutter": with_clutter},
        {"sleeve_rgb": (0.1, 0.1, 0.8)},
        {"lights": next(d for d in draws if len(d.lights) == 3).lights},
        {"shadows": True},
        {"other_hand": OtherHand(beside=0.7, up=-0.2, grasp="large_diameter", closure=0.5)},
    ):
        assert np.abs(shot(**changes) - reference).mean() > 0.1, changes  # 0 where a draw does nothing
    assert scene.model.vis.global_.fovy == pytest.approx(base.fov_deg, abs=1e-5)


def test_the_other_hand_is_a_left_hand_behind_the_grasp(renderer):
    """Drawn on the left of the picture where neither the grasping hand nor the object is."""
    item = synth_item("ycb-varied", "mug", "large_diameter")
    spec = set_spec("ycb-varied")
    quiet = _quiet(item.params.randomised, clutter=(), table_rgb=None, other_hand=None)

    def shot(other):
        params = replace(item.params, randomised=replace(quiet, other_hand=other))
        return renderer.render(replace(item, params=params), spec).astype(int)

    alone = shot(None)
    grasp_pixels = renderer.scene.shown_mask()
    both = shot(OtherHand(beside=0.7, up=-0.2, grasp="large_diameter", closure=0.5))
    changed = np.abs(both - alone).sum(axis=-1) > 0
    assert changed.mean() > 0.02  # the other hand shows
    assert not (changed & grasp_pixels).any()  # and hides nothing of the grasp
    columns = changed.sum(axis=0)
    assert columns[: alone.shape[1] // 2].sum() > 3 * columns[alone.shape[1] // 2 :].sum()  # on the left


def test_the_no_hand_sets_draw_the_same_scenes_without_the_hand(renderer):
    """What the no-hand head learns from: the randomised scene, the object or nothing, no skin."""
    item = synth_item("ycb-varied", "mug", "large_diameter")
    quiet = replace(item, params=replace(item.params, randomised=_quiet(item.params.randomised, other_hand=None)))
    with_hand = renderer.render(quiet, set_spec("ycb-varied")).astype(int)
    assert renderer.scene.shown_mask(hand_only=True).mean() > 0.05
    object_only = renderer.render(quiet, set_spec("no-hand")).astype(int)
    assert not renderer.scene.shown_mask(hand_only=True).any() and renderer.scene.shown_mask().mean() > 0.01
    empty = renderer.render(quiet, set_spec("no-hand-empty")).astype(int)
    assert not renderer.scene.shown_mask().any()
    changed = np.abs(with_hand - object_only).sum(axis=-1) > 0
    assert 0.05 < changed.mean() < 0.9  # the hand's pixels, not the whole picture
    assert (np.abs(object_only - empty).sum(axis=-1) > 0).mean() > 0.01  # the object's
    assert with_hand.shape == object_only.shape == empty.shape


def test_manifest_records_the_draws(tmp_path):
    out = tmp_path / "varied"
    render_set("ycb-varied", 1, 32, out, seed=5, progress=False)
    with open(out / "manifest.csv") as f:
        rows = list(csv.DictReader(f))
    assert {"randomised.fov_deg", "randomised.left", "randomised.lights.0.rgb.2", "randomised.jpeg_quality"} <= set(rows[0])
    assert {r["randomised.left"] for r in rows} == {"True", "False"}


def test_an_image_is_the_same_whatever_split_it_falls_in():
    """The noise is drawn with the rest, so other --splits move an image, not change it."""
    _, _, default = build_plan("ycb-varied", 5, 0, None)
    _, _, all_train = build_plan("ycb-varied", 5, 0, "train=1.0")
    moved = [(a, b) for a, b in zip(default, all_train, strict=True) if a.split != b.split]
    assert moved and all(a.params == b.params for a, b in moved)
