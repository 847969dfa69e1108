"""IK: both backends reach random reachable targets inside the limits; bad input is refused."""

import json

import numpy as np
import pinocchio as pin
import pytest

from lfo_base.errors import InputError, NotFoundError
from robots.ik import check_target, solve
from robots.model import load_robot

from conftest import run_lfo


def _targets(robot, n, seed, frame=None):
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        q = robot.home.copy()
        q[robot.arm_q] = rng.uniform(robot.lower[robot.arm_q], robot.upper[robot.arm_q])
        R, p = robot.fk(q, frame)
        x, y, z, w = pin.Quaternion(R).coeffs()
        out.append((p, np.array([w, x, y, z])))
    return out


@pytest.mark.parametrize(
    "name, backend, n",
    [
        ("panda", "pinocchio", 300),
        ("ur5_allegro", "pinocchio", 300),
        ("panda", "mink", 100),
        ("ur5_allegro", "mink", 100),
    ],
)
def test_round_trips_succeed_inside_the_limits(name, backend, n):
    robot = load_robot(name)
    results = [
        solve(robot, p, q, backend=backend, time_budget=0.5, rng=i)
        for i, (p, q) in enumerate(_targets(robot, n, seed=7))
    ]
    ok = [r for r in results if r.converged]
    assert len(ok) >= 0.99 * n, f"{len(ok)}/{n}"
    for r in results:
        assert robot.in_limits(r.q)
    for r, (p, _) in zip(results, _targets(robot, n, seed=7), strict=True):
        if r.converged:
            R, pos = robot.fk(r.q)
            assert np.linalg.norm(pos - p) <= 1e-5
            assert r.backend == backend and r.reason is None


def test_backends_reach_the_same_pose():
    robot = load_robot("panda")
    for p, q in _targets(robot, 20, seed=3):
        a = solve(robot, p, q, backend="pinocchio", time_budget=0.5)
        b = solve(robot, p, q, backend="mink", time_budget=0.5)
        assert a.converged and b.converged
        Ra, pa = robot.fk(a.q)
        Rb, pb = robot.fk(b.q)
        assert np.linalg.norm(pa - pb) < 2e-5 and np.linalg.norm(pin.log3(Ra.T @ Rb)) < 2e-5


def test_hand_joints_are_held():
    robot = load_robot("ur5_allegro")
    hand = {"joint_1.0": 0.8, "joint_13.0": 0.5}
    ((p, q),) = _targets(robot, 1, seed=11)
    for backend in ("pinocchio", "mink"):
        r = solve(robot, p, q, hand=hand, backend=backend, time_budget=0.5)
        assert r.converged
        assert r.q[robot.hand_q[robot.spec.hand_joints.index("joint_1.0")]] == 0.8
        assert r.q[robot.hand_q[robot.spec.hand_joints.index("joint_13.0")]] == 0.5


def test_other_frames_and_reproducibility():
    robot = load_robot("ur5_allegro")
    ((p, q),) = _targets(robot, 1, seed=5, frame="tool0")
    a = solve(robot, p, q, frame="tool0", rng=1)
    b = solve(robot, p, q, frame="tool0", rng=1)
    assert a.converged and a.frame == "tool0" and np.array_equal(a.q, b.q)


def test_unreachable_target_reports_why():
    robot = load_robot("panda")
    r = solve(robot, [3.0, 0.0, 0.5], [1, 0, 0, 0], time_budget=0.01)
    assert not r.converged and r.reason == "unreachable" and robot.in_limits(r.q)
    assert r.position_error > 1.0


def test_bad_targets():
    with pytest.raises(InputError, match="finite"):
        check_target([0.1, float("nan"), 0.2], [1, 0, 0, 0])
    with pytest.raises(InputError, match="norm 2"):
        check_target([0.1, 0.1, 0.2], [2, 0, 0, 0])
    warnings = []
    p, q = check_target([0.1, 0.1, 0.2], [1.0005, 0, 0, 0], warn=warnings.append)
    assert np.isclose(np.linalg.norm(q), 1.0) and warnings
    with pytest.raises(InputError, match="expected x y z"):
        check_target([0.1, 0.1], [1, 0, 0, 0])
    with pytest.raises(NotFoundError, match="no frame 'gripper'.*panda_hand_tcp"):
        solve(load_robot("panda"), [0.4, 0, 0.4], [0, 1, 0, 0], frame="gripper")
    with pytest.raises(InputError, match="backend"):
        solve(load_robot("panda"), [0.4, 0, 0.4], [0, 1, 0, 0], backend="trac")
    with pytest.raises(InputError, match="seed configuration"):
        solve(load_robot("panda"), [0.4, 0, 0.4], [0, 1, 0, 0], seed_q=[0.0] * 3)


def test_cli_ik():
    r = run_lfo("ik", "--robot", "panda", "--target", "0.4 0.1 0.4 0 1 0 0", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["converged"] and d["target"]["quaternion_wxyz"] == [0, 1, 0, 0] and len(d["q"]) == 9
    r = run_lfo("ik", "--robot", "panda", "--target", "3 0 0.4 0 1 0 0")
    assert r.returncode == 4 and "NOT converged (unreachable)" in r.stdout
    for target, message in [
        ("0.4 0.1 0.4 0 2 0 0", "norm"),
        ("0.4 0.1 nan 0 1 0 0", "finite"),
        ("0.4 0.1", "expected 7 numbers"),
        ("a b c d e f g", "not a list of numbers"),
    ]:
        r = run_lfo("ik", "--robot", "panda", "--target", target)
        assert r.returncode == 2 and message in r.stderr and "Traceback" not in r.stderr
    r = run_lfo("ik", "--robot", "panda", "--target", "0.4 0.1 0.4 0 1 0 0", "--frame", "nowhere")
    assert r.returncode == 3 and "panda_hand_tcp" in r.stderr
    r = run_lfo("ik", "--robot", "panda", "--target", "0.4 0.1 0.4 0 1.0004 0 0")
    assert r.returncode == 0 and "normalised" in r.stderr


def _quat_wxyz(R):
    x, y, z, w = pin.Quaternion(R).coeffs()
    return np.array([w, x, y, z])


@pytest.mark.parametrize("name", ["panda", "ur5_allegro"])
def test_singular_and_limit_configurations_are_solved_or_reported(name):
    """Targets made by a stretched-out (singular) arm, by joints at their limits, and seeds there."""
    robot = load_robot(name)
    lo, hi = robot.lower[robot.arm_q], robot.upper[robot.arm_q]
    configs = {
        "all arm joints zero": np.zeros(len(robot.arm_q)),
        "lower limits": lo + 1e-9,
        "upper limits": hi - 1e-9,
        "alternating limits": np.where(np.arange(len(lo)) % 2 == 0, lo, hi),
    }
    for label, arm in configs.items():
        q = robot.home.copy()
        q[robot.arm_q] = np.clip(arm, lo, hi)
        R, p = robot.fk(q)
        for seed in (None, q):  # from home, and seeded exactly at the singular / limit posture
            r = solve(robot, p, _quat_wxyz(R), seed_q=seed, time_budget=0.5, rng=0)
            assert np.all(np.isfinite(r.q)) and robot.in_limits(r.q), label
            assert np.isfinite(r.position_error) and np.isfinite(r.rotation_error), label
            assert r.converged, f"{label}: {r.reason}"
            np.testing.assert_allclose(robot.fk(r.q)[1], p, atol=1e-5)


@pytest.mark.parametrize("name", ["panda", "ur5_allegro"])
def test_targets_beyond_the_reach_fail_cleanly(name):
    robot = load_robot(name)
    rng = np.random.default_rng(0)
    reach = 0.0
    for _ in range(3000):  # the furthest the tool frame gets from the base origin
        q = robot.home.copy()
        q[robot.arm_q] = rng.uniform(robot.lower[robot.arm_q], robot.upper[robot.arm_q])
        reach = max(reach, float(np.linalg.norm(robot.fk(q)[1])))
    for extra in (0.05, 0.3, 1.0):
        for direction in ([1, 0, 0], [0, -1, 0], [0.6, 0, 0.8], [0, 0, 1]):
            target = (reach + extra) * np.asarray(direction, dtype=float)
            r = solve(robot, target, [0, 1, 0, 0], time_budget=0.02, rng=0)
            assert not r.converged and r.reason in ("unreachable", "time_budget", "iteration_cap")
            assert np.all(np.isfinite(r.q)) and robot.in_limits(r.q)
            assert r.position_error > 0.5 * extra
