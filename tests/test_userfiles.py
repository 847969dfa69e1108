import copy
from importlib import resources

import pytest

from lfo.userfiles import check_file, detect_kind, save_file
from lfo_base.errors import InputError
from lfo_base.yamlio import load_yaml_file

SHIPPED = {
    "affordance": ("lfo", "affordance.yaml"),
    "grasp-map": ("grasp_map", "hands/panda_gripper.yaml"),
    "catalog": ("grasp_map", "objects.yaml"),
    "robot": ("robots", "panda.yaml"),
}
SCENE = {"object": "mug", "pose": [0.5, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0], "table_height": 0.0}

# One edit per kind that makes the file invalid, and the words of the refusal.
BREAK = {
    "affordance": (lambda d: d["objects"]["mug"]["varied"].update(large_diameter=0.9), "sum"),
    "grasp-map": (lambda d: d.update(joints="panda_finger_joint1"), "joints"),
    "catalog": (lambda d: d["objects"]["mug"].update(size=[0.08, -0.08, 0.1]), "size"),
    "robot": (lambda d: d["arm_joints"].append("elbow_of_nothing"), "no joint 'elbow_of_nothing'"),
    "scene": (lambda d: d.update(pose=[0.5, 0.0]), "pose"),
}


def _shipped(kind):
    if kind == "scene":
        return copy.deepcopy(SCENE)
    package, name = SHIPPED[kind]
    return load_yaml_file(resources.files(package).joinpath("data", name))


@pytest.mark.parametrize("kind", sorted(BREAK))
def test_save_validates_keeps_a_backup_and_refuses_invalid_states(tmp_path, kind):
    path = tmp_path / f"{kind}.yaml"
    data = _shipped(kind)
    save_file(path, data, kind)
    assert check_file(path)[0] == kind
    before = path.read_text()
    save_file(path, data, kind)
    assert (tmp_path / f"{kind}.yaml.bak").read_text() == before
    broken, words = BREAK[kind]
    broken(data)
    with pytest.raises(InputError, match=words) as err:
        save_file(path, data, kind)
    assert str(path) in str(err.value)
    assert path.read_text() == before  # the file on disk is untouched
    assert sorted(p.name for p in tmp_path.iterdir() if not p.name.startswith(".")) == [
        f"{kind}.yaml",
        f"{kind}.yaml.bak",
    ]


def test_unknown_kind_and_unrecognised_files(tmp_path):
    with pytest.raises(InputError, match="cannot tell what kind"):
        detect_kind({"a": 1}, "x.yaml")
    (tmp_path / "empty.yaml").write_text("")
    with pytest.raises(InputError, match="file is empty"):
        check_file(tmp_path / "empty.yaml")
    with pytest.raises(InputError, match="unknown file kind 'mesh'"):
        save_file(tmp_path / "x.yaml", {"a": 1}, "mesh")


def test_a_scene_with_its_format_line_is_recognised(tmp_path):
    path = tmp_path / "scene.yaml"
    path.write_text("format: lfo-scene\nversion: 1\npose: [0.5, 0, 0]\n")
    assert check_file(path)[0] == "scene"
    path.write_text("format: lfo-scene\nversion: 2\npose: [0.5, 0, 0]\n")
    with pytest.raises(InputError, match="field 'version': is 2, expected 1"):
        check_file(path)
