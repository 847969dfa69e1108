import pytest

from grasp_map.taxonomy import default_taxonomy
from lfo.affordance import from_counts
from lfo.datasets import scan_dataset
from lfo_base.errors import InputError, NotFoundError, ValidationError

TAX = default_taxonomy()


def _touch(root, *names):
    for name in names:
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(b"not really a png, the scanner reads names only")


def test_training_layout_with_splits(tmp_path):
    _touch(
        tmp_path,
        "train/PowerSphere/apple_0001.png",
        "train/PowerSphere/apple_0002.png",
        "train/Sphere_4-finger/apple_0003.png",
        "train/MediumWrap/cracker_box_0001.png",
        "valid/PowerSphere/apple_0009.png",
        "train/MediumWrap/notes.txt",
    )
    found = scan_dataset(tmp_path, TAX)
    assert found.layout == "split/grasp-folders"
    assert len(found.items) == 5 and len(found.skipped) == 1
    counts = found.counts()
    assert counts["apple"] == {"power_sphere": 3, "sphere_4_finger": 1}
    train = scan_dataset(tmp_path, TAX, split="train")
    assert len(train.items) == 4


def test_affordance_layout_object_folders(tmp_path):
    _touch(
        tmp_path,
        "Apple/img_PowerSphere_01.jpg",
        "Apple/img_PrecisionSphere_02.jpg",
        "Apple/img_Sphere_4-finger_03.jpg",
        "Mug/mug_Prismatic_2-finger.jpg",
        "Mug/unlabelled.jpg",
    )
    found = scan_dataset(tmp_path, TAX)
    assert found.layout == "object-folders"
    assert found.counts()["apple"] == {"power_sphere": 1, "precision_sphere": 1, "sphere_4_finger": 1}
    assert found.counts()["mug"] == {"prismatic_2_finger": 1}
    assert [why for _, why in found.skipped] == ["no grasp type in the file name"]


def test_manifest_builds_varied_affordance_and_prior(tmp_path):
    rows = ["path,object,grasp,split"] + [f"a{i}.png,apple,PowerSphere,train" for i in range(3)]
    rows += ["b.png,apple,sphere_4_finger,train", "c.png,Cracker Box,MediumWrap,train", "d.png,mug,Tripod,test"]
    manifest = tmp_path / "manifest.csv"
    manifest.write_text("\n".join(rows) + "\n")
    found = scan_dataset(manifest, TAX, split="train")
    db = from_counts(found.counts(), TAX, "test")
    assert db.entries["apple"].varied == {"power_sphere": 0.75, "sphere_4_finger": 0.25}
    assert db.entries["apple"].uniform == {"power_sphere": 0.5, "sphere_4_finger": 0.5}
    assert db.entries["cracker_box"].varied == {"medium_wrap": 1.0}
    prior = found.grasp_prior(TAX)
    assert prior["power_sphere"] == 0.6 and prior["medium_wrap"] == 0.2 and prior["tripod"] == 0.0
    assert found.items[0].path == tmp_path / "a0.png"


def test_bad_datasets(tmp_path):
    with pytest.raises(NotFoundError, match="does not exist"):
        scan_dataset(tmp_path / "missing", TAX)
    with pytest.raises(InputError, match="no sub-folders"):
        scan_dataset(tmp_path, TAX)
    manifest = tmp_path / "m.csv"
    manifest.write_text("path,object\na.png,apple\n")
    with pytest.raises(ValidationError, match="needs columns path, object, grasp"):
        scan_dataset(manifest, TAX)
    manifest.write_text("path,object,grasp\na.png,apple,Lateral\n")
    with pytest.raises(ValidationError, match="line 2.*'Lateral' is not a known grasp type"):
        scan_dataset(manifest, TAX)
