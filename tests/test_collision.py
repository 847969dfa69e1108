"""Collision and clearance on MuJoCo's pipeline: self-collision with the disabled pairs, obstacles, distances."""

import json

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from lfo_base.poses import make_pose, pose_from_wxyz
from robots.collision import CollisionWorld, Obstacle, Primitive
from robots.ik import solve
from robots.model import load_robot

from conftest import run_lfo


def _table(height=0.0):
    box = Primitive("box", (0.5, 0.6, 0.02), make_pose(translation=[0.0, 0.0, -0.02]))
    return Obstacle("table", (box,), make_pose(translation=[0.5, 0.05, height]))


@pytest.mark.parametrize("name", ["panda", "ur5_allegro"])
def test_home_is_clear_of_itself_and_of_the_table(name):
    robot = load_robot(name)
    clearance = CollisionWorld(robot, [_table()]).check(robot.home)
    assert clearance.distance >= 0 and not clearance.below(0.0), clearance.describe()


def test_the_srdf_pairs_and_the_robot_files_pairs_are_left_out():
    panda, ur5 = load_robot("panda"), load_robot("ur5_allegro")
    assert len(panda.spec.disabled_collisions) == 35  # example-robot-data's panda.srdf
    assert len(ur5.spec.disabled_collisions) == 11 and ("palm_link", "link_13.0") in ur5.spec.disabled_collisions
    world = CollisionWorld(ur5)
    for q in np.random.default_rng(0).uniform(ur5.lower, ur5.upper, (50, ur5.model.nq)):
        pairs = {frozenset((c.first, c.second)) for c in world.check(q).contacts}
        assert frozenset(("palm_link", "link_13.0")) not in pairs
        assert frozenset(("forearm_link", "wrist_1_link")) not in pairs  # in ur5.srdf


def test_a_folded_arm_and_a_hand_under_the_table_are_reported_with_links_and_depth():
    robot = load_robot("panda")
    world = CollisionWorld(robot, [_table()])
    folded = robot.home.copy()
    folded[robot.arm_q[1]], folded[robot.arm_q[3]] = 1.6, -0.2  # shoulder down: the hand goes through the table
    hits = world.check(folded).below(0.0)
    assert hits and all(c.distance < 0 for c in hits)
    assert any("table" in (c.first, c.second) for c in hits)
    assert world.check(folded, ignore=[(c.first, c.second) for c in hits]).distance > min(c.distance for c in hits)


def test_a_movable_obstacle_follows_where_it_is_put():
    robot = load_robot("panda")
    ball = Obstacle("ball", (Primitive("sphere", (0.05,), make_pose()),), make_pose(translation=[2.0, 0, 0]), movable=True)
    world = CollisionWorld(robot, [ball])
    assert not world.check(robot.home).contacts
    world.move("ball", robot.fk(robot.home))  # right at the tool frame, between the fingers
    hits = world.check(robot.home).below(0.0)
    assert {"ball", "panda_leftfinger", "panda_rightfinger"} <= {name for c in hits for name in (c.first, c.second)}


def test_a_compiled_world_is_reused_for_the_same_robot_and_shapes_with_its_movables_put_back():
    from robots.collision import collision_world

    robot = load_robot("panda")
    ball = Obstacle("ball", (Primitive("sphere", (0.05,), make_pose()),), make_pose(translation=[2.0, 0, 0]), movable=True)
    world = collision_world(robot, [_table(), ball])
    world.move("ball", robot.fk(robot.home))  # a plan left the ball between the fingers
    again = collision_world(robot, [_table(), ball])
    assert again is world and not again.check(robot.home).contacts  # put back 2 m away, where the caller says
    assert collision_world(robot, [_table(height=0.1), ball]) is not world  # a static obstacle elsewhere: another world
    bigger = Obstacle("ball", (Primitive("sphere", (0.06,), make_pose()),), ball.pose, movable=True)
    assert collision_world(robot, [_table(), bigger]) is not world
    assert collision_world(load_robot("ur5_allegro"), [_table(), ball]) is not world


def test_ik_goes_on_past_refused_solutions_and_says_when_all_were_refused():
    robot = load_robot("ur5_allegro")
    world = CollisionWorld(robot)
    target = make_pose(translation=[0.0, 0.0, 0.05])  # the palm inside the robot's own base
    free = solve(robot, target)
    assert free.converged and world.check(free.q).distance < 0
    refused = solve(robot, target, accept=lambda q: world.check(q).distance >= 0)
    assert not refused.converged and refused.reason == "rejected" and refused.restarts == 40
    down = pose_from_wxyz([0.5, 0.1, 0.3], [0, 1, 0, 0])
    first = solve(robot, down)
    other = solve(robot, down, accept=lambda q: not np.allclose(q, first.q))
    assert other.converged and not np.allclose(other.q, first.q)


def test_cli_ik_refuses_self_collisions_and_prints_the_clearance():
    r = run_lfo("ik", "--robot", "ur5_allegro", "--target", "0 0 0.05 1 0 0 0")
    assert r.returncode == 4 and "NOT converged (rejected)" in r.stdout and "overlap" in r.stdout
    r = run_lfo("ik", "--robot", "ur5_allegro", "--target", "0 0 0.05 1 0 0 0", "--no-collision", "--json")
    result = json.loads(r.stdout)
    assert r.returncode == 0 and result["self_clearance_m"] is None
    r = run_lfo("ik", "--robot", "panda", "--target", "0.4 0.1 0.4 0 1 0 0", "--json")
    result = json.loads(r.stdout)
    assert r.returncode == 0 and result["self_collisions"] == [] and result["self_clearance_m"] > 0


def test_the_top_of_each_primitive_kind_is_where_mujoco_finds_it():
    """Primitive.top (where a scene object's top is): MuJoCo's distance from the tilted primitive
    to a wide slab whose underside is at 0.3 m is 0.3 m less that top."""
    from lfo_base.mj import import_mujoco
    from lfo_base.poses import quaternion_wxyz

    mujoco = import_mujoco()
    tilted = make_pose(rotation=Rotation.from_euler("xyz", [0.4, -0.7, 0.2]).as_matrix(), translation=[0.1, 0.0, 0.05])
    shapes = [("box", (0.03, 0.02, 0.01)), ("sphere", (0.02,)), ("cylinder", (0.02, 0.05)), ("capsule", (0.01, 0.04))]
    for kind, size in shapes + [("ellipsoid", (0.03, 0.02, 0.01))]:
        spec = mujoco.MjSpec()
        spec.worldbody.add_geom(
            type=getattr(mujoco.mjtGeom, f"mjGEOM_{kind.upper()}"),
            size=[*size, 0.0, 0.0][:3],
            pos=tilted.translation.tolist(),
            quat=quaternion_wxyz(tilted).tolist(),
        )
        spec.worldbody.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[1.0, 1.0, 0.01], pos=[0.0, 0.0, 0.31])
        model = spec.compile()
        data = mujoco.MjData(model)
        mujoco.mj_forward(model, data)
        gap = mujoco.mj_geomDistance(model, data, 0, 1, 1.0, None)
        assert Primitive(kind, size, tilted).top() == pytest.approx(0.3 - gap, abs=2e-4), kind
