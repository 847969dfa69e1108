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
