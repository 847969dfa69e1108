"""IK: both backends reach random reachable targets inside the limits; bad input is refused."""

import json

import numpy as np
import pinocchio as pin
import pytest

from lfo_base.errors import InputError, NotFoundError
from lfo_base.poses import make_pose, pose_from_wxyz, rotation_distance
from robots.ik import check_target, solve
from robots.model import load_robot

from conftest import run_lfo


def _targets(robot, n, seed, frame=None):
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        q = robot.home.copy()
        q[robot.arm_q] = rng.uniform(robot.lower[robot.arm_q], robot.upper[robot.arm_q])
        out.append(robot.fk(q, frame))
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
    targets = _targets(robot, n, seed=7)
    results = [solve(robot, target, backend=backend, rng=i) for i, target in enumerate(targets)]
    ok = [r for r in results if r.converged]
    assert len(ok) >= 0.99 * n, f"{len(ok)}/{n}"
    for r in results:
        assert robot.in_limits(r.q)
    for r, target in zip(results, targets, strict=True):
        if r.converged:
            reached = robot.fk(r.q)
            assert np.linalg.norm(reached.translation - target.translation) <= 1e-5
            assert rotation_distance(reached, target) <= 1e-5
            assert r.backend == backend and r.reason is None


def test_backends_reach_the_same_pose():
    robot = load_robot("panda")
    for target in _targets(robot, 20, seed=3):
        a = solve(robot, target, backend="pinocchio")
        b = solve(robot, target, backend="mink")
        assert a.converged and b.converged
        pa, pb = robot.fk(a.q), robot.fk(b.q)
        assert np.linalg.norm(pa.translation - pb.translation) < 2e-5 and rotation_distance(pa, pb) < 2e-5


def test_hand_joints_are_held():
    robot = load_robot("ur5_allegro")
    hand = {"joint_1.0": 0.8, "joint_13.0": 0.5}
    (target,) = _targets(robot, 1, seed=11)
    for backend in ("pinocchio", "mink"):
        r = solve(robot, target, hand=hand, backend=backend)
        assert r.converged
        assert r.q[robot.hand_q[robot.spec.hand_joints.index("joint_1.0")]] == 0.8
        assert r.q[robot.hand_q[robot.spec.hand_joints.index("joint_13.0")]] == 0.5


def test_other_frames_and_reproducibility():
    robot = load_robot("ur5_allegro")
    (target,) = _targets(robot, 1, seed=5, frame="tool0")
    a = solve(robot, target, frame="tool0", rng=1)
    b = solve(robot, target, frame="tool0", rng=1)
    assert a.converged and a.frame == "tool0" and np.array_equal(a.q, b.q)


@pytest.mark.parametrize("backend", ["pinocchio", "mink"])
def test_hard_and_unreachable_targets_take_the_same_steps_every_time(backend):
    """Without a time budget the iterations and restarts are capped, not timed: same answer, bit for bit."""
    robot = load_robot("panda")
    far = make_pose(translation=[0.9, 0.3, 0.9])
    runs = [solve(robot, far, backend=backend, max_restarts=8, rng=3) for _ in range(2)]
    assert np.array_equal(runs[0].q, runs[1].q) and runs[0].iterations == runs[1].iterations
    assert runs[0].restarts == 8 and not runs[0].converged
    assert runs[0].reason in ("unreachable", "restarts_exhausted")


def test_a_wall_clock_budget_only_where_asked():
    robot = load_robot("panda")
    r = solve(robot, make_pose(translation=[3.0, 0.0, 0.5]), max_restarts=10**6, time_budget=0.01)
    assert not r.converged and r.reason == "unreachable" and r.seconds < 0.5 and r.restarts < 10**6


def test_unreachable_target_reports_why():
    robot = load_robot("panda")
    r = solve(robot, make_pose(translation=[3.0, 0.0, 0.5]))
    assert not r.converged and r.reason == "unreachable" and robot.in_limits(r.q)
    assert r.position_error > 1.0 and r.restarts == 40


def test_bad_targets():
    with pytest.raises(InputError, match="finite"):
        check_target(make_pose(translation=[0.1, float("nan"), 0.2]))
    with pytest.raises(InputError, match="more than 100 m"):
        check_target(make_pose(translation=[0.1, 0.1, 200.0]))
    with pytest.raises(InputError, match="not a proper rotation"):
        check_target(pin.SE3(np.diag([1.0, 1.0, -1.0]), np.zeros(3)))
    with pytest.raises(InputError, match="expected a pose"):
        check_target([0.1, 0.1, 0.2])
    down = pose_from_wxyz([0.4, 0, 0.4], [0, 1, 0, 0])
    with pytest.raises(NotFoundError, match="no frame 'gripper'.*panda_hand_tcp"):
        solve(load_robot("panda"), down, frame="gripper")
    with pytest.raises(InputError, match="backend"):
        solve(load_robot("panda"), down, backend="trac")
    with pytest.raises(InputError, match="seed configuration"):
        solve(load_robot("panda"), down, seed_q=[0.0] * 3)
    with pytest.raises(InputError, match="restarts"):
        solve(load_robot("panda"), down, max_restarts=-1)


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
        target = robot.fk(q)
        for seed in (None, q):  # from home, and seeded exactly at the singular / limit posture
            r = solve(robot, target, seed_q=seed, rng=0)
            assert np.all(np.isfinite(r.q)) and robot.in_limits(r.q), label
            assert np.isfinite(r.position_error) and np.isfinite(r.rotation_error), label
            assert r.converged, f"{label}: {r.reason}"
            np.testing.assert_allclose(robot.fk(r.q).translation, target.translation, atol=1e-5)


@pytest.mark.parametrize(
    "arm",
    [  # benchmark targets (benchmarks/ik.py, seed 0) whose attempts end 0.03-0.11 mm short, near singular arms
        [0.398342, 0.065878, 0.655512, -0.437114, 0.024365, 1.411887, -1.410564],
        [-0.819117, 1.488013, -2.075058, -0.520729, -0.54612, 0.705372, 2.80971],
        [0.313463, 0.854688, -1.738055, -0.46714, 2.014266, 2.164607, -2.138499],
    ],
)
def test_near_misses_are_polished_instead_of_restarted(arm):
    from robots.ik import _solver

    robot = load_robot("panda")
    q = robot.home.copy()
    q[robot.arm_q] = arm
    target = robot.fk(q)
    solver = _solver(robot, robot.frame_id(None), "pinocchio")
    polish_below = solver.polish_below
    try:
        solver.polish_below = 0.0  # without the patient descent, three attempts end short of the target
        assert not solve(robot, target, max_restarts=2, rng=0).converged
    finally:
        solver.polish_below = polish_below
    r = solve(robot, target, max_restarts=2, rng=0)
    assert r.converged and r.restarts <= 2
    assert np.linalg.norm(pin.log6(robot.fk(r.q).actInv(target)).vector) <= 1e-5


def test_restarts_take_the_tables_next_nearest_before_random_ones():
    from itertools import islice

    from robots.ik import _seed_table, _solver

    robot = load_robot("panda")
    fid = robot.frame_id(None)
    solver, table = _solver(robot, fid, "pinocchio"), _seed_table(robot, fid)
    target = _targets(robot, 1, seed=3)[0]
    first = table.nearest_rows(target.translation, target.rotation, table.K)
    more = table.nearest_rows(target.translation, target.rotation, table.K_MORE)
    rows = np.concatenate([first, more[~np.isin(more, first)]])
    assert len(rows) >= table.K_MORE - 1 and len(set(rows.tolist())) == len(rows)  # none is tried twice
    starts = np.array(list(islice(solver._starts(table, target, 0), len(rows) + 3)))
    np.testing.assert_array_equal(starts[: len(rows)], table.arm[rows])
    randoms = starts[len(rows) :]
    assert np.all((randoms >= solver.seed_lo) & (randoms <= solver.seed_hi))
    again = np.array(list(islice(solver._starts(table, target, 0), len(rows) + 3)))
    np.testing.assert_array_equal(again, starts)  # the random ones come from the seed


def test_the_seeds_attempt_stops_at_a_rejected_step_only_where_restarts_follow(monkeypatch):
    from robots.ik import PinocchioIK, _solver

    robot = load_robot("panda")
    solver = _solver(robot, robot.frame_id(None), "pinocchio")
    stalls = []
    attempt = PinocchioIK._attempt

    def recorded(self, q, target, tolerance, iterations, deadline, stall=None):
        stalls.append(self.stall if stall is None else stall)
        return attempt(self, q, target, tolerance, iterations, deadline, stall)

    monkeypatch.setattr(PinocchioIK, "_attempt", recorded)
    target = _targets(robot, 1, seed=5)[0]
    solve(robot, target, max_restarts=0, rng=0)  # following a path: one patient attempt from the seed
    assert stalls == [solver.stall]
    stalls.clear()
    r = solve(robot, target, max_restarts=40, rng=0)
    assert stalls[0] == solver.first_stall < solver.stall and r.converged
    assert all(s in (solver.stall, solver.polish_iterations) for s in stalls[1:])


@pytest.mark.parametrize("name", ["panda", "ur5_allegro"])
def test_targets_beyond_the_reach_fail_cleanly(name):
    robot = load_robot(name)
    rng = np.random.default_rng(0)
    reach = 0.0
    for _ in range(3000):  # the furthest the tool frame gets from the base origin
        q = robot.home.copy()
        q[robot.arm_q] = rng.uniform(robot.lower[robot.arm_q], robot.upper[robot.arm_q])
        reach = max(reach, float(np.linalg.norm(robot.fk(q).translation)))
    for extra in (0.05, 0.3, 1.0):
        for direction in ([1, 0, 0], [0, -1, 0], [0.6, 0, 0.8], [0, 0, 1]):
            target = pose_from_wxyz((reach + extra) * np.asarray(direction, dtype=float), [0, 1, 0, 0])
            r = solve(robot, target, max_restarts=10, rng=0)
            assert not r.converged and r.reason in ("unreachable", "restarts_exhausted")
            assert np.all(np.isfinite(r.q)) and robot.in_limits(r.q)
            assert r.position_error > 0.5 * extra


def test_the_seed_table_cache_holds_what_building_gives(tmp_path, monkeypatch):
    from robots.ik import _SeedTable

    monkeypatch.setenv("LFO_CACHE_DIR", str(tmp_path))
    robot = load_robot("panda")
    built = _SeedTable(robot, robot.tool_frame_id)
    assert len(list(tmp_path.glob("ik-seeds-*.npz"))) == 1
    cached = _SeedTable(robot, robot.tool_frame_id)
    assert np.array_equal(built.arm, cached.arm) and np.array_equal(built.tree.data, cached.tree.data)
    entry = next(tmp_path.glob("ik-seeds-*.npz"))
    entry.write_bytes(entry.read_bytes()[:1000])  # a broken entry is rebuilt, not an error
    again = _SeedTable(robot, robot.tool_frame_id)
    assert np.array_equal(built.arm, again.arm)
