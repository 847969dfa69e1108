"""Dense paths and their timing: sample spacing, continuity, collisions stop a path, limits hold."""

import os
import subprocess
import sys

import numpy as np
import pytest

from grasp_map.catalog import default_catalog
from grasp_map.hand_map import hand_map_for
from lfo.skill.paths import JUMP, STEP, TURN, follow, joints_between, poses_between
from lfo.skill.plan import plan_skill
from lfo.skill.scene import default_scene
from lfo.skill.timing import ACCELERATION, DWELL, VELOCITY_SCALE, time_path
from lfo.skill.world import SkillWorld
from lfo_base.poses import pose_from_wxyz, rotation_about, rotation_distance
from robots.model import load_robot


def test_poses_between_are_at_most_5_mm_and_2_degrees_apart_and_end_at_the_end():
    start = pose_from_wxyz([0.4, 0.0, 0.3], [0, 1, 0, 0])
    end = pose_from_wxyz([0.5, 0.1, 0.2], [0, 1, 0, 0])
    end.rotation = rotation_about([0, 0, 1], 0.7) @ end.rotation
    poses = poses_between(start, end)
    chain = [start, *poses]
    for a, b in zip(chain, chain[1:], strict=False):
        assert np.linalg.norm(b.translation - a.translation) <= STEP + 1e-9
        assert rotation_distance(a, b) <= TURN + 1e-9
    assert np.allclose(poses[-1].homogeneous, end.homogeneous, atol=1e-12)
    q = joints_between(np.zeros(3), np.array([1.0, -0.5, 0.1]))
    assert np.allclose(q[-1], [1.0, -0.5, 0.1]) and np.abs(np.diff([np.zeros(3), *q], axis=0)).max() <= 0.02 + 1e-12


def test_a_path_through_the_table_stops_where_it_first_collides():
    robot = load_robot("panda")
    obj, scene = default_catalog()["apple"], default_scene()
    world = SkillWorld(robot, hand_map_for(robot), obj, scene)
    start = robot.fk(robot.home)
    down = pose_from_wxyz([*start.translation[:2], -0.1], [0, 1, 0, 0])
    reached, stop, closest = follow(robot, robot.home, poses_between(start, down), world.free)
    assert stop is not None and "table" in stop.message and "table" in stop.links and closest < 0
    assert reached and all(world.free(r.q).distance >= 0 for r in reached)


@pytest.fixture(scope="module")
def planned():
    robot = load_robot("panda")
    plan = plan_skill(robot, hand_map_for(robot), default_catalog()["apple"], default_scene(), "power_sphere", "place", physics=False)
    assert plan.feasible
    return robot, plan


def test_planned_paths_are_continuous_and_timed_within_the_limits(planned):
    robot, plan = planned
    limit = robot.model.velocityLimit * VELOCITY_SCALE
    for step in plan.steps:
        path = np.asarray(step.path)
        assert np.abs(np.diff(path, axis=0)).max() <= max(JUMP, 0.05)  # the hand's closing is its own sample
        times, velocities = time_path(robot, step.path)
        assert times[0] == 0 and np.all(np.diff(times) >= 0)
        assert np.all(np.abs(velocities) <= limit + 1e-6)
        assert np.allclose(velocities[0], 0, atol=1e-6) and np.allclose(velocities[-1], 0, atol=1e-6)
        # between samples the motion needs at most the acceleration limit (with the spline's slack)
        dt = np.diff(times)
        moving = dt > 1e-6
        acceleration = np.abs(np.diff(velocities, axis=0)[moving] / dt[moving, None])
        assert acceleration.max() <= 1.5 * ACCELERATION
    grasp = plan.steps[0]
    gaps = np.diff(grasp.times)
    assert np.isclose(gaps[-1], DWELL)  # the hand closes last, on its own


def test_toppra_loads_without_matplotlib_and_still_finds_it_on_use():
    code = (
        "import sys\n"
        "from lfo.skill.timing import _import_toppra\n"
        "toppra = _import_toppra()\n"
        "import toppra.parametrizer as p\n"
        "print('matplotlib' in sys.modules)\n"
        "print(callable(p.plt.figure), 'matplotlib.pyplot' in sys.modules)\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, env={**os.environ, "MPLBACKEND": "Agg"})
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.split() == ["False", "True", "True"]
