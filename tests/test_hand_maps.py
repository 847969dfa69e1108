"""Grasp maps: every grasp type of every hand, postures inside the joint limits."""

import re
from importlib import resources
from pathlib import Path

import pytest

import robots
from grasp_map.hand_map import load_hand_map, shipped_hand_map
from grasp_map.taxonomy import default_taxonomy
from lfo_base.errors import ValidationError
from robots.model import load_robot

HANDS = {"panda_gripper": "panda", "allegro_right": "ur5_allegro"}


@pytest.mark.parametrize("hand", ["panda_gripper", "allegro_right", "myohand_right"])
def test_every_grasp_type_is_mapped(hand):
    assert set(shipped_hand_map(hand).grasps) == set(default_taxonomy().ids)


@pytest.mark.parametrize("hand, robot", sorted(HANDS.items()))
def test_robot_hand_postures_are_inside_the_joint_limits(hand, robot):
    hmap, r = shipped_hand_map(hand), load_robot(robot)
    assert hmap.frame.link == r.spec.tool_frame and set(hmap.joints) == set(r.spec.hand_joints)
    for gid, posture in hmap.grasps.items():
        lo, hi = posture.aperture
        for name, values in [
            ("pregrasp", posture.pregrasp),
            ("closed small", posture.closed(lo)),
            ("closed large", posture.closed(hi)),
        ]:
            q = r.with_hand(r.home, values)
            assert r.in_limits(q), (gid, name)


def test_human_hand_postures_are_inside_the_myohand_limits():
    import myo_sim

    from lfo_base.mj import import_mujoco, mujoco_warnings_ignored

    mujoco = import_mujoco()
    with mujoco_warnings_ignored():  # myo-sim attaches its specs without a prefix
        model, _ = myo_sim.load("myohand")
    limits = {mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j): model.jnt_range[j] for j in range(model.njnt)}
    for gid, posture in shipped_hand_map("myohand_right").grasps.items():
        for values in (posture.closed(posture.aperture[0]), posture.closed(posture.aperture[1])):
            for joint, value in values.items():
                lo, hi = limits[joint]
                assert lo - 1e-9 <= value <= hi + 1e-9, (gid, joint, value)
        for joint, (lo, hi) in posture.wrist.items():
            assert limits[joint][0] <= lo <= hi <= limits[joint][1] + 1e-6


def test_gripper_aperture_follows_the_object_size():
    posture = shipped_hand_map("panda_gripper")["medium_wrap"]
    assert posture.closed(0.05) == {"panda_finger_joint1": 0.025, "panda_finger_joint2": 0.025}
    assert posture.closed(0.2)["panda_finger_joint1"] == 0.04  # clamped at the widest opening
    assert posture.efforts["panda_finger_joint1"] == 20.0
    assert shipped_hand_map("panda_gripper").effort_scales == [1.0, 3.5, 0.5, 0.25, 0.1]
    assert shipped_hand_map("allegro_right").effort_scales == [1.0]  # 0.7 N m is the hand's most


def test_approximations_are_declared():
    gripper = shipped_hand_map("panda_gripper")
    assert gripper["prismatic_2_finger"].approximated is None
    assert all(gripper[g].approximated for g in default_taxonomy().ids if g != "prismatic_2_finger")
    assert "little" not in {f for p in shipped_hand_map("allegro_right").grasps.values() for f in p.fingers}


@pytest.mark.parametrize(
    "old, new, where",
    [
        ("contact: pads", "contact: fingertips", "field 'contact'"),
        ("aperture: [0.0, 0.08]", "aperture: [0.08, 0.0]", "field 'aperture'"),
        ("grasp: {panda_finger_joint1: 0.0, panda_finger_joint2: 0.0}", "grasp: {wrist: 0.0}", "field 'grasp.wrist'"),
        ("normal: [0, 0, 1]", "normal: [0, 0, 2]", "field 'frame.normal': must have unit length"),
        ("20.0, panda_finger_joint2: 20.0}", "-20.0, panda_finger_joint2: 20.0}", "field 'efforts.panda_finger_joint1'"),
        ("version: 1", "version: 99", "field 'version': is 99, expected 1"),
        ("    contact: pads", "    contakt: pads", "field 'contakt': is not a field here (fields: contact, fingers"),
        ("  tripod:", "  pinchy:", "entry 'pinchy': is not a known grasp type"),
        ("fingers: [thumb, index]", "fingers: [thumb, pinky]", "field 'fingers[1]'"),
        ("max_aperture: 0.08", "max_aperture: 8", "field 'frame.max_aperture'"),
        ("effort_scales: [1.0, 3.5, 0.5, 0.25, 0.1]", "effort_scales: [1.0, 0.0]", "field 'effort_scales[1]'"),
        ("effort_scales: [1.0, 3.5, 0.5, 0.25, 0.1]", "effort_scales: [1.0, 1.0]", "field 'effort_scales': lists a scale twice"),
        ("effort_scales: [1.0, 3.5, 0.5, 0.25, 0.1]", "effort_scales: []", "field 'effort_scales'"),
    ],
)
def test_bad_maps_name_file_entry_and_field(tmp_path, old, new, where):
    text = resources.files("grasp_map").joinpath("data", "hands", "panda_gripper.yaml").read_text()
    assert old in text
    path = tmp_path / "map.yaml"
    path.write_text(text.replace(old, new, 1))
    with pytest.raises(ValidationError) as err:
        load_hand_map(path)
    assert str(path) in str(err.value) and where in str(err.value)


def test_a_robot_takes_only_a_map_that_fits_it(tmp_path):
    """hand_map_for: the map's joints are the robot's hand joints, its frame the robot's tool frame."""
    import yaml

    from grasp_map.hand_map import hand_map_for

    panda = load_robot("panda")
    assert hand_map_for(panda).hand == "panda_gripper"
    robot_file = yaml.safe_load((Path(robots.__file__).parent / "data" / "panda.yaml").read_text())
    for name, change, message in [
        ("allegro.yaml", lambda m: None, "'joint_0.0' is not a hand joint of robot 'panda'"),
        ("frame.yaml", lambda m: m["frame"].update(link="panda_hand"), "field 'frame.link': is 'panda_hand'"),
    ]:
        source = "allegro_right" if name == "allegro.yaml" else "panda_gripper"
        hand = yaml.safe_load(resources.files("grasp_map").joinpath("data", "hands", f"{source}.yaml").read_text())
        change(hand)
        (tmp_path / name).write_text(yaml.safe_dump(hand))
        robot_file["hand"] = name
        (tmp_path / "robot.yaml").write_text(yaml.safe_dump(robot_file))
        with pytest.raises(ValidationError, match=re.escape(message)):
            hand_map_for(load_robot(str(tmp_path / "robot.yaml")))
