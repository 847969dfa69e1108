import pytest

from grasp_map.catalog import default_catalog, load_catalog
from lfo_base.errors import NotFoundError, ValidationError


def test_shipped_catalog_sizes_in_metres():
    cat = default_catalog()
    assert len(cat.keys()) == 21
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
        ("{shape: box, size: [0.1, 0.1, 0.1], features: [wheels]}", "features"),
    ],
)
def test_bad_catalog_entries(tmp_path, entry, field):
    path = tmp_path / "objects.yaml"
    path.write_text(f"objects:\n  vase: {entry}\n")
    with pytest.raises(ValidationError, match=f"entry 'vase', field '{field}'"):
        load_catalog(path)
