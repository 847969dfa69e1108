"""Batch IK: the same criterion as single solves, deterministic, the answers' errors real."""

import numpy as np
import pinocchio as pin
import pytest

from lfo_base.errors import InputError
from robots.batch_ik import _chain, solve_batch
from robots.model import load_robot


def _targets(robot, frame_id, n, seed):
    rng = np.random.default_rng(seed)
    data, out = robot.model.createData(), []
    for _ in range(n):
        q = robot.home.copy()
        q[robot.arm_q] = rng.uniform(robot.lower[robot.arm_q], robot.upper[robot.arm_q])
        pin.framesForwardKinematics(robot.model, data, q)
        out.append(data.oMf[frame_id].copy())
    return out


@pytest.mark.parametrize("name, frame", [("panda", None), ("ur5_allegro", "tool0"), ("ur5_allegro", None)])
def test_batch_kinematics_equal_pinocchios(name, frame):
    robot = load_robot(name)
    fid = robot.frame_id(frame)
    chain = _chain(robot, fid)
    qs = np.random.default_rng(1).uniform(robot.lower[chain.q_index], robot.upper[chain.q_index], (20, len(chain.q_index)))
    R, p, J = chain.kinematics(qs)
    data = robot.model.createData()
    columns = [robot.model.idx_vs[j] for j in range(1, robot.model.njoints) if robot.model.idx_qs[j] in chain.q_index]
    for i, row in enumerate(qs):
        q = robot.home.copy()
        q[chain.q_index] = row
        local = pin.computeFrameJacobian(robot.model, data, q, fid, pin.LOCAL)[:, columns]
        pin.framesForwardKinematics(robot.model, data, q)
        assert np.abs(data.oMf[fid].rotation - R[i]).max() < 1e-12
        assert np.abs(data.oMf[fid].translation - p[i]).max() < 1e-12
        assert np.abs(local - J[i]).max() < 1e-12


@pytest.mark.parametrize("name", ["panda", "ur5_allegro"])
def test_batch_answers_meet_the_single_solve_criterion(name):
    robot = load_robot(name)
    goals = _targets(robot, robot.tool_frame_id, 400, 7)
    result = solve_batch(robot, goals)
    assert result.q.shape == (400, robot.model.nq)
    assert result.converged.mean() >= 0.99
    data = robot.model.createData()
    for q, goal, ok, position in zip(result.q, goals, result.converged, result.position_error, strict=True):
        assert robot.in_limits(q)
        pin.framesForwardKinematics(robot.model, data, q)
        error = pin.log6(data.oMf[robot.tool_frame_id].actInv(goal)).vector
        assert abs(np.linalg.norm(goal.translation - data.oMf[robot.tool_frame_id].translation) - position) < 1e-12
        if ok:
            assert np.linalg.norm(error) <= 1e-5
        assert np.array_equal(q[robot.hand_q], robot.home[robot.hand_q])  # the hand is left as seeded


def test_batch_is_deterministic_and_starts_from_a_given_seed():
    robot = load_robot("panda")
    goals = _targets(robot, robot.tool_frame_id, 60, 3)
    a, b = solve_batch(robot, goals, rng=5), solve_batch(robot, goals, rng=5)
    assert np.array_equal(a.q, b.q) and np.array_equal(a.restarts, b.restarts)
    seed = robot.home + 0.05 * np.isin(np.arange(robot.model.nq), robot.arm_q)
    at_seed = solve_batch(robot, [robot.fk(seed)] * 3, seed_q=seed)
    assert at_seed.converged.all() and (at_seed.restarts == 0).all()
    assert np.abs(at_seed.q - seed).max() < 1e-6
    assert len(solve_batch(robot, []).q) == 0


def test_batch_refuses_bad_input_by_index():
    robot = load_robot("panda")
    goals = _targets(robot, robot.tool_frame_id, 3, 0)
    goals[1] = pin.SE3(np.eye(3), np.array([np.nan, 0.0, 0.0]))
    with pytest.raises(InputError, match="target 1: position and rotation must be finite"):
        solve_batch(robot, goals)
    with pytest.raises(InputError, match="target 0: expected a pose"):
        solve_batch(robot, [np.eye(4)])
    with pytest.raises(InputError, match="not an arm joint"):
        solve_batch(robot, goals[:1], frame="panda_leftfinger")
    with pytest.raises(InputError, match="restarts"):
        solve_batch(robot, goals[:1], max_restarts=-1)
