import pytest

from grasp_map.taxonomy import default_taxonomy, load_taxonomy_file
from lfo_base.errors import NotFoundError, ValidationError

SAMPLE_CODE_ORDER = [
    "AdductedThumb",
    "ExtensionType",
    "LargeDiameter",
    "MediumWrap",
    "PowerDisk",
    "PowerSphere",
    "PrecisionSphere",
    "Prismatic_2-finger",
    "Prismatic_3-finger",
    "Prismatic_4-finger",
    "Sphere_4-finger",
    "Tripod",
]


def test_thirteen_feix_types_with_their_properties():
    tax = default_taxonomy()
    assert len(tax) == 13
    assert [g.feix for g in tax] == [1, 2, 3, 4, 6, 7, 8, 10, 11, 13, 14, 18, 26]
    assert tax["adducted_thumb"].thumb == "adducted" and tax["adducted_thumb"].lfo_class == "Hook"
    assert tax["adducted_thumb"].vf3 == "thumb"
    assert tax["prismatic_2_finger"].vf2 == (2, 3) and tax["prismatic_2_finger"].opposition == "pad"
    assert tax["sphere_4_finger"].grasp_class == "power" and tax["sphere_4_finger"].lfo_class == "Precision"
    assert tax["extension_type"].opposition == "pad" and tax["extension_type"].grasp_class == "power"
    assert {g.lfo_class for g in tax if g.opposition == "palm" and g.thumb == "abducted"} == {"Power"}


@pytest.mark.parametrize("label", SAMPLE_CODE_ORDER + ["SmallDiameter"])
def test_sample_code_labels_are_aliases(label):
    tax = default_taxonomy()
    gid = tax.resolve(label)
    assert tax[gid].label == label


@pytest.mark.parametrize(
    "spelling", ["prismatic_2_finger", "Prismatic 2 Finger", "PRISMATIC-2-FINGER", "Prismatic_2-finger"]
)
def test_spellings_resolve_to_one_id(spelling):
    assert default_taxonomy().resolve(spelling) == "prismatic_2_finger"


def test_small_diameter_sorts_like_the_sample_code():
    labels = sorted(g.label for g in default_taxonomy())
    assert labels.index("SmallDiameter") == labels.index("Prismatic_4-finger") + 1
    assert [label for label in labels if label != "SmallDiameter"] == SAMPLE_CODE_ORDER


def test_unknown_type_lists_known_ids():
    with pytest.raises(NotFoundError, match="unknown grasp type 'lateral'.*large_diameter"):
        default_taxonomy().resolve("lateral")


USER_TYPES = """
grasp_types:
  - id: lateral
    name: Lateral
    feix: 16
    label: Lateral
    class: intermediate
    opposition: side
    thumb: adducted
    virtual_fingers: {vf1: thumb, vf2: [2], vf3: null}
    lfo_class: Precision
    aliases: [key grip]
"""


def test_user_declares_a_further_type_in_yaml(tmp_path, monkeypatch):
    path = tmp_path / "extra.yaml"
    path.write_text(USER_TYPES)
    tax = load_taxonomy_file(path)
    assert len(tax) == 14 and tax.ids[-1] == "lateral"
    assert tax.resolve("Key Grip") == "lateral"
    monkeypatch.setenv("LFO_TAXONOMY", str(path))
    assert "lateral" in default_taxonomy()


@pytest.mark.parametrize(
    "old, new",
    [
        ("feix: 16", "feix: 40"),
        ("class: intermediate", "class: strong"),
        ("id: lateral", "id: Lateral Grip"),
        ("aliases: [key grip]", "aliases: [Tripod]"),
        ("vf2: [2]", "vf2: []"),
    ],
)
def test_bad_user_type_names_file_entry_and_field(tmp_path, old, new):
    path = tmp_path / "extra.yaml"
    path.write_text(USER_TYPES.replace(old, new))
    with pytest.raises(ValidationError) as err:
        load_taxonomy_file(path)
    assert str(path) in str(err.value) and "field" in str(err.value)
