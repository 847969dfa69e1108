"""Robot models: Pinocchio and MuJoCo from the same URDFs, the composed UR5 + Allegro."""

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import robots
from lfo_base.errors import NotFoundError, ValidationError
from lfo_base.mj import import_mujoco
from robots.model import load_robot, parse_spec, robot_names

from conftest import run_lfo

mujoco = import_mujoco()


@pytest.mark.parametrize("name", ["panda", "ur5_allegro"])
def test_pinocchio_and_mujoco_agree_on_every_common_link(name):
    robot = load_robot(name)
    mj, addresses, prefix = robot.mujoco()
    data, mjd = robot.model.createData(), mujoco.MjData(mj)
    rng = np.random.default_rng(0)
    compared = 0
    for _ in range(50):
        q = rng.uniform(robot.lower, robot.upper)
        pin.framesForwardKinematics(robot.model, data, q)
        for j in range(1, robot.model.njoints):
            mjd.qpos[addresses[robot.model.names[j]]] = q[robot.model.idx_qs[j]]
        mujoco.mj_kinematics(mj, mjd)
        for b in range(1, mj.nbody):
            body = mujoco.mj_id2name(mj, mujoco.mjtObj.mjOBJ_BODY, b)
            frame = body[len(prefix) :] if prefix and body.startswith(prefix) else body
            if robot.model.existFrame(frame):
                placement = data.oMf[robot.model.getFrameId(frame)]
                assert np.abs(placement.translation - mjd.xpos[b]).max() <= 1e-9
                rotation = mjd.xmat[b].reshape(3, 3)
                assert np.linalg.norm(pin.log3(placement.rotation.T @ rotation)) <= 1e-9
                compared += 1
    assert compared >= 50 * (12 if name == "panda" else 30)


def test_composed_hand_sits_where_the_mount_says():
    robot = load_robot("ur5_allegro")
    mount = robot.spec.attach.mount
    rng = np.random.default_rng(1)
    for _ in range(20):
        q = rng.uniform(robot.lower, robot.upper)
        tool, palm = robot.fk(q, "tool0"), robot.fk(q, "palm_link")
        (R_tool, p_tool), (R_palm, p_palm) = (tool.rotation, tool.translation), (palm.rotation, palm.translation)
        np.testing.assert_allclose(R_palm, R_tool @ mount.rotation, atol=1e-12)
        np.testing.assert_allclose(p_palm, p_tool + R_tool @ mount.translation, atol=1e-12)
        # The palm faces along the tool axis, its centre (palm_link (-0.0093, 0, -0.0475)) on the axis.
        np.testing.assert_allclose(R_palm[:, 0], R_tool[:, 2], atol=1e-12)
        centre = R_tool.T @ (p_palm + R_palm @ np.array([-0.0093, 0.0, -0.0475]) - p_tool)
        np.testing.assert_allclose(centre[:2], [0.0, 0.0], atol=1e-9)
        assert 0.005 < centre[2] < 0.05
    hand = pin.buildModelFromUrdf(str(robot.spec.attach.urdf))
    hd = hand.createData()
    pin.framesForwardKinematics(hand, hd, pin.neutral(hand))
    q = robot.home.copy()
    q[robot.hand_q] = 0.0
    palm = robot.fk(q, "palm_link")
    for tip in ("link_3.0_tip", "link_7.0_tip", "link_11.0_tip", "link_15.0_tip"):
        expected = palm.act(hd.oMf[hand.getFrameId(tip)].translation)
        np.testing.assert_allclose(robot.fk(q, tip).translation, expected, atol=1e-12)


def test_home_postures_are_inside_the_limits():
    for name in robot_names():
        robot = load_robot(name)
        assert robot.in_limits(robot.home)
    panda = load_robot("panda")
    np.testing.assert_allclose(panda.home[panda.arm_q], [0, -0.785, 0, -2.356, 0, 1.571, 0.785], atol=1e-3)


def test_effort_limits_are_the_urdfs_in_newtons_or_newton_metres():
    panda, ur5 = load_robot("panda"), load_robot("ur5_allegro")
    assert panda.effort_limit("panda_finger_joint1") == 100.0 and panda.is_prismatic("panda_finger_joint1")
    assert (panda.effort_limit("panda_joint1"), panda.effort_limit("panda_joint7")) == (87.0, 12.0)
    assert ur5.effort_limit(ur5.spec.arm_joints[0]) == 150.0 and ur5.effort_limit("joint_1.0") == 15.0


def _panda_file(tmp_path, name="robot.yaml", **changes):
    """A copy of the shipped Panda's robot file with ``changes`` (None removes a key)."""
    import yaml

    data = yaml.safe_load((Path(robots.__file__).parent / "data" / "panda.yaml").read_text())
    for key, value in changes.items():
        if value is None:
            data.pop(key, None)
        else:
            data[key] = value
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data))
    return path


@pytest.mark.parametrize(
    "changes, message",
    [
        ({"version": 99}, "field 'version': is 99, expected 1"),
        ({"hand_joint": ["panda_finger_joint1"]}, "field 'hand_joint': is not a field here (fields: format, version"),
        ({"limits": "whatever"}, "field 'limits': is 'whatever'"),
        ({"limits": {"panda_joint1": [1.0, -1.0]}}, "lower limit 1 is not below upper -1"),
        ({"hand": "my_hands/gripper.yaml"}, "grasp map my_hands/gripper.yaml does not exist (relative to"),
        ({"urdf": "arm.urdf"}, "field 'urdf': URDF arm.urdf does not exist"),
        ({"model": None}, "needs exactly one of 'model' (an example-robot-data name) and 'urdf'"),
        ({"arm_joints": []}, "field 'arm_joints'"),
        ({"arm_joints": ["panda_joint1", "panda_joint1"]}, "joint 'panda_joint1' is listed twice"),
        ({"home": {"panda_joint1": "up"}}, "field 'home"),
        ({"format": "lfo-grasp-map"}, "field 'format': is 'lfo-grasp-map', expected 'lfo-robot'"),
        ({"model": "kuka"}, "field 'model': example-robot-data has no robot 'kuka'"),
        ({"arm_joints": ["panda_joint1", "nope"]}, "field 'arm_joints': the model has no joint 'nope'"),
        ({"tool_frame": "nose"}, "field 'tool_frame': the model has no frame 'nose'"),
        ({"limits": {"panda_joint1": [-9.0, 1.0]}}, "is outside the URDF's limits"),
    ],
)
def test_bad_robot_files_are_refused_with_the_field(tmp_path, changes, message):
    path = _panda_file(tmp_path, **changes)
    with pytest.raises((ValidationError, NotFoundError)) as err:
        load_robot(str(path))
    assert message in str(err.value) and str(path) in str(err.value)
    assert "\n" not in str(err.value)


def test_unknown_robot_names_list_the_shipped_ones():
    with pytest.raises(NotFoundError, match="unknown robot 'kuka' .known: panda, ur5_allegro"):
        load_robot("kuka")
    with pytest.raises(ValidationError, match="rotation"):
        parse_spec(
            {
                "format": "lfo-robot",
                "version": 1,
                "name": "x",
                "model": "ur5",
                "arm_joints": ["shoulder_pan_joint"],
                "tool_frame": "tool0",
                "home": {"shoulder_pan_joint": 0.0},
                "attach": {
                    "model": "allegro_right_hand",
                    "parent_frame": "tool0",
                    "mount": {"rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 2]]},
                },
            },
            "x.yaml",
        )


def test_an_edited_robot_file_is_never_served_stale(tmp_path):
    path = _panda_file(tmp_path, home={"panda_joint4": -2.0, "panda_joint6": 1.5})
    first = load_robot(str(path))
    assert first.home[first.arm_q[3]] == -2.0
    _panda_file(tmp_path, home={"panda_joint4": -1.0, "panda_joint6": 1.5})
    second = load_robot(str(path))
    assert second.home[second.arm_q[3]] == -1.0 and second.digest != first.digest
    assert load_robot(str(path)) is second  # unchanged content: built once


def test_narrower_limits_apply_and_caches_follow_the_content_not_the_name(tmp_path):
    from robots.ik import _seed_table

    narrow = load_robot(str(_panda_file(tmp_path, "narrow.yaml", limits={"panda_joint1": [-0.5, 0.5]})))
    shipped = load_robot("panda")
    assert narrow.name == shipped.name == "panda"
    assert (narrow.lower[narrow.arm_q[0]], narrow.upper[narrow.arm_q[0]]) == (-0.5, 0.5)
    table = _seed_table(narrow, narrow.tool_frame_id)
    assert table is not _seed_table(shipped, shipped.tool_frame_id)
    assert np.all(np.abs(table.arm[:, 0]) <= 0.5)


def test_cli_robots():
    r = run_lfo("robots", "list")
    assert r.returncode == 0 and "panda" in r.stdout and "ur5_allegro" in r.stdout
    import json

    r = run_lfo("robots", "show", "ur5_allegro", "--json")
    d = json.loads(r.stdout)
    assert d["nq"] == 22 and d["tool_frame"] == "palm_link" and len(d["joints"]) == 22
    assert d["attach"]["parent_frame"] == "tool0"
    r = run_lfo("robots", "show", "kuka")
    assert r.returncode == 3 and "panda" in r.stderr


def test_nearest_turn_keeps_the_pose_and_takes_the_shortest_joint_motion():
    robot = load_robot("ur5_allegro")
    rng = np.random.default_rng(3)
    arm = robot.arm_q
    for _ in range(50):
        q = robot.home.copy()
        q[arm] = rng.uniform(robot.lower[arm], robot.upper[arm])
        turned = robot.nearest_turn(q, robot.home)
        assert robot.in_limits(turned)
        assert np.allclose(robot.fk(turned).homogeneous, robot.fk(q).homogeneous, atol=1e-9)
        # every UR joint spanning two turns now lies within half a turn of home
        wide = (robot.upper[arm] - robot.lower[arm]) > 2 * np.pi + 1e-9
        assert (np.abs(turned[arm] - robot.home[arm])[wide] <= np.pi + 1e-9).all()
    panda = load_robot("panda")  # joints spanning less than a turn are left as they are
    q = panda.home + 0.3
    assert np.array_equal(panda.nearest_turn(q, panda.home), q)
