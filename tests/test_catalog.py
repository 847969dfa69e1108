import re

import numpy as np
import pytest

from grasp_map.catalog import default_catalog, load_catalog
from lfo_base.errors import NotFoundError, ValidationError


def test_shipped_catalog_sizes_in_metres():
    cat = default_catalog()
    assert len(cat.keys()) == 21 + 46  # the paper's objects and the everyday ones
    assert cat["chip_can"].size == (0.075, 0.075, 0.250) and cat["chip_can"].shape == "cylinder"
    assert cat["spatula"].long_axis == 0 and cat["cracker_box"].long_axis == 2
    assert "handle" in cat["mug"].features and cat["wine_glass"].ycb_id is None
    assert all(max(o.size) < 0.5 for o in cat.objects.values())


def test_unknown_object_lists_the_known_ones():
    with pytest.raises(NotFoundError, match="no object 'vase'.*abrasive_sponge"):
        default_catalog()["vase"]


@pytest.mark.parametrize(
    "entry, field",
    [
        ("{shape: blob, size: [0.1, 0.1, 0.1]}", "shape"),
        ("{shape: box, size: [0.1, 0.1]}", "size"),
        ("{shape: box, size: [100, 0.1, 0.1]}", "size"),
        ("{shape: box, size: [0.1, 0.1, 0.1], upright_axis: [0, 0, 2]}", "upright_axis"),
        ("{shape: box, size: [0.1, 0.1, 0.1], features: [wheels]}", "features[0]"),
        ("{shape: box, size: [0.1, 0.1, 0.1], colour: red}", "colour"),
        ("{shape: box, size: [0.1, 0.1, 0.1], parts: [{role: body}]}", "parts[0]"),
        ("{shape: box, size: [0.1, 0.1, 0.1], parts: [{role: body, cylinder: 0.02}]}", "parts[0].fromto"),
        ("{shape: box, size: [0.1, 0.1, 0.1], grips: {body: {center: [0, 0, 0], axis: [0, 0, 1], "
         "approach: [0, 0, 1], span: 0.1}}}", "grips.body.approach"),
        ("{shape: box, size: [0.1, 0.1, 0.1], grips: {body: {center: [0, 0, 0], axis: [0, 0, 1], "
         "approach: [1, 0, 0], span: -0.1}}}", "grips.body.span"),
        ("{shape: box, size: [0.1, 0.1, 0.1], grips: {wheel: {center: [0, 0, 0], axis: [0, 0, 1], "
         "approach: [1, 0, 0], span: 0.1}}}", "grips.wheel"),
    ],
)
def test_bad_catalog_entries(tmp_path, entry, field):
    path = tmp_path / "objects.yaml"
    path.write_text(f"format: lfo-objects\nversion: 1\nobjects:\n  vase: {entry}\n")
    with pytest.raises(ValidationError, match=re.escape(f"entry 'vase', field '{field}")):
        load_catalog(path)


def test_catalog_versions_are_checked(tmp_path):
    path = tmp_path / "objects.yaml"
    path.write_text("format: lfo-objects\nversion: 99\nobjects: {}\n")
    with pytest.raises(ValidationError, match="field 'version': is 99, expected 1"):
        load_catalog(path)


def test_grips_are_unit_and_scaled_objects_keep_their_kind():
    mug = default_catalog()["mug"]
    grip = mug.grips["handle"]
    assert grip.kind == "handle" and abs(np.linalg.norm(grip.axis) - 1) < 1e-12
    wide = mug.scaled((2.0, 1.0, 1.0))
    assert wide.key == "mug" and wide.grips["handle"].kind == "handle" and wide.size[0] == 2 * mug.size[0]


def test_every_everyday_object_has_a_solid_stand_in_with_mass_and_grips():
    from lfo.affordance import AffordanceDB

    cat, everyday = default_catalog(), AffordanceDB.everyday()
    extra = [k for k in everyday.keys() if k not in AffordanceDB.shipped().entries]
    assert len(extra) == 46 and set(extra) <= set(cat.keys())
    for key in extra:
        obj = cat[key]
        assert obj.mass_kg is not None and obj.parts and obj.grips, key
        assert all(0.003 <= g.span <= 0.3 for g in obj.grips.values()), key
        tops = [p.placement()[1].translation[2] for p in obj.parts]
        assert min(tops) >= 0 and max(obj.size) < 0.35, key


def test_extent_measures_the_solid_run_through_a_point():
    cat = default_catalog()
    can, mug = cat["chip_can"], cat["mug"]
    assert can.extent((0, 0, 0.1), (1, 0, 0)) == pytest.approx(0.075, abs=0.001)  # the can's diameter
    assert can.extent((0, 0, 0.1), (0, 0, 1)) == pytest.approx(0.25, abs=0.001)  # body and lid, end to end
    assert can.extent((0.1, 0, 0.1), (1, 0, 0)) == 0.0  # a point outside
    handle = mug.grips["handle"]
    assert mug.extent(handle.center, (1, 0, 0)) == pytest.approx(0.012, abs=0.001)  # the handle, not the body beyond it
    box = cat["gelatin_box"]  # 28 x 85 x 73 mm: a point inside, each axis
    assert [round(box.extent((0, 0, 0.03), axis), 3) for axis in np.eye(3)] == [0.028, 0.085, 0.073]


def test_a_mug_and_a_bowl_are_hollow_so_their_rim_can_be_held():
    cat = default_catalog()
    mug, bowl = cat["mug"], cat["metal_bowl"]
    assert mug.extent((0, 0, 0.05), (1, 0, 0)) == 0.0  # inside the cup: air
    assert mug.extent((-0.0375, 0, 0.05), (1, 0, 0)) == pytest.approx(0.005, abs=0.001)  # the 5 mm wall
    assert mug.extent((0, 0, 0.002), (1, 0, 0)) == pytest.approx(0.08, abs=0.001)  # its bottom
    rim = bowl.grips["rim"]
    assert bowl.extent(rim.center, np.cross(rim.axis, rim.approach)) == pytest.approx(rim.span, abs=0.001)
    wall = next(p for p in bowl.parts if p.kind == "shell")
    boxes = wall.solids()
    assert len(boxes) == 16 and all(kind == "box" for kind, _, _ in boxes)
    # the wall's outside follows the cone from the foot's 50 mm radius to the rim's 79.5 mm
    for z, radius in ((0.0135, 0.050), (0.0325, 0.06475), (0.0515, 0.0795)):
        outside = [wall.contains(np.array([[r * np.cos(a), r * np.sin(a), z]]))[0] for a in np.linspace(0, 2 * np.pi, 7) for r in (radius - 0.0015,)]
        assert all(outside), z
        assert not wall.contains(np.array([[radius + 0.002, 0, z]]))[0] and not wall.contains(np.array([[radius - 0.008, 0, z]]))[0]
    assert [p for p in bowl.drawn_parts if p.kind == "shell"] == []  # the look stays the drawn parts'


@pytest.mark.parametrize(
    "part, field",
    [
        ("{role: wall, shell: [0.04, 0.04], fromto: [0, 0, 0, 0, 0, 0.1]}", "drawn"),
        ("{role: wall, shell: [0.04, 0.002], wall: 0.003, fromto: [0, 0, 0, 0, 0, 0.1], drawn: false}", "wall"),
        ("{role: wall, shell: [0.04, 0.04], drawn: false}", "fromto"),
    ],
)
def test_bad_shells(tmp_path, part, field):
    path = tmp_path / "objects.yaml"
    path.write_text(f"format: lfo-objects\nversion: 1\nobjects:\n  cup: {{shape: cylinder, size: [0.08, 0.08, 0.1], parts: [{part}]}}\n")
    with pytest.raises(ValidationError, match=re.escape(f"entry 'cup', field 'parts[0].{field}")):
        load_catalog(path)


def test_every_stand_in_rests_on_the_table():
    """The lowest point of the colliding parts is at z = 0 (up to 2 mm above it): none starts inside the table."""
    import pinocchio as pin

    from robots.collision import Primitive

    upside_down = pin.SE3(np.diag([1.0, -1.0, -1.0]), np.zeros(3))
    for key in default_catalog().keys():
        solids = [s for p in default_catalog()[key].parts if p.collide for s in p.solids()]
        lowest = min(-Primitive(kind, tuple(size), upside_down * pose).top() for kind, size, pose in solids)
        assert -1e-4 <= lowest <= 0.002, (key, lowest)  # to 0.1 mm
