"""Robot models: Pinocchio and MuJoCo from the same URDFs, the composed UR5 + Allegro."""

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from lfo_base.errors import NotFoundError, ValidationError
from robots.model import load_robot, parse_spec, robot_names

from conftest import run_lfo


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
    mount = robot.spec.attach
    rng = np.random.default_rng(1)
    for _ in range(20):
        q = rng.uniform(robot.lower, robot.upper)
        R_tool, p_tool = robot.fk(q, "tool0")
        R_palm, p_palm = robot.fk(q, "palm_link")
        np.testing.assert_allclose(R_palm, R_tool @ mount.rotation, atol=1e-12)
        np.testing.assert_allclose(p_palm, p_tool + R_tool @ mount.position, atol=1e-12)
        # The palm faces along the tool axis, its centre (palm_link (-0.0093, 0, -0.0475)) on the axis.
        np.testing.assert_allclose(R_palm[:, 0], R_tool[:, 2], atol=1e-12)
        centre = R_tool.T @ (p_palm + R_palm @ np.array([-0.0093, 0.0, -0.0475]) - p_tool)
        np.testing.assert_allclose(centre[:2], [0.0, 0.0], atol=1e-9)
        assert 0.005 < centre[2] < 0.05
    hand = pin.buildModelFromUrdf(str(__import__("robots.model").model._urdf_of("allegro_right_hand")[0]))
    hd = hand.createData()
    pin.framesForwardKinematics(hand, hd, pin.neutral(hand))
    q = robot.home.copy()
    q[robot.hand_q] = 0.0
    R_palm, p_palm = robot.fk(q, "palm_link")
    for tip in ("link_3.0_tip", "link_7.0_tip", "link_11.0_tip", "link_15.0_tip"):
        expected = p_palm + R_palm @ hd.oMf[hand.getFrameId(tip)].translation
        np.testing.assert_allclose(robot.fk(q, tip)[1], expected, atol=1e-12)


def test_loading_twice_is_cached():
    assert load_robot("panda") is load_robot("panda")


def test_home_postures_are_inside_the_limits():
    for name in robot_names():
        robot = load_robot(name)
        assert robot.in_limits(robot.home)
    panda = load_robot("panda")
    np.testing.assert_allclose(panda.home[panda.arm_q], [0, -0.785, 0, -2.356, 0, 1.571, 0.785], atol=1e-3)


def test_bad_robot_files(tmp_path):
    with pytest.raises(NotFoundError, match="unknown robot 'kuka'"):
        load_robot("kuka")
    with pytest.raises(ValidationError, match="rotation"):
        parse_spec(
            {
                "format": "lfo-robot",
                "name": "x",
                "model": "ur5",
                "arm_joints": ["shoulder_pan_joint"],
                "tool_frame": "tool0",
                "attach": {
                    "model": "allegro_right_hand",
                    "parent_frame": "tool0",
                    "mount": {"rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 2]]},
                },
            },
            "x.yaml",
        )
    path = tmp_path / "bad.yaml"
    path.write_text("format: lfo-robot\nname: bad\nmodel: panda\narm_joints: [nope]\ntool_frame: panda_hand_tcp\n")
    with pytest.raises(ValidationError, match="no joint 'nope'"):
        load_robot(str(path))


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
