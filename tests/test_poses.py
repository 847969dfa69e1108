"""The one pose layer: quaternion conversions at half turns and random rotations, builders, parsing."""

import itertools
import math

import numpy as np
import pinocchio as pin
import pytest
from scipy.spatial.transform import Rotation

from lfo_base.errors import InputError
from lfo_base.poses import (
    frame_from_axes,
    parse_pose,
    pose_from_wxyz,
    pose_numbers,
    quaternion_wxyz,
    quaternion_xyzw,
    rotation_about,
    rotation_distance,
    rotation_from_euler_xyz,
    rotation_from_wxyz,
    rotation_z_to,
)

# Every axis and diagonal a half turn can be about: the cases where off-diagonal differences vanish.
_AXES = [np.array(a, dtype=float) for a in itertools.product((-1, 0, 1), repeat=3) if any(a)]


def _half_turn(axis: np.ndarray) -> np.ndarray:
    """The exact matrix of a half turn about ``axis``: 2 n n^T - I (no trigonometry)."""
    n = axis / np.linalg.norm(axis)
    return 2.0 * np.outer(n, n) - np.eye(3)


@pytest.mark.parametrize("axis", _AXES, ids=lambda a: "".join("-0+"[int(v) + 1] for v in a))
def test_half_turns_round_trip_through_the_quaternion(axis):
    R = _half_turn(axis)
    q = quaternion_wxyz(R)
    np.testing.assert_allclose(rotation_from_wxyz(q), R, atol=1e-12)
    assert abs(q[0]) < 1e-12 and abs(np.linalg.norm(q) - 1) < 1e-15
    # the vector part is the axis itself, up to the sign fixed by the convention
    n = axis / np.linalg.norm(axis)
    assert min(np.abs(q[1:] - n).max(), np.abs(q[1:] + n).max()) < 1e-12


def test_the_matrix_from_the_issue_keeps_its_orientation():
    R = np.array([[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    q = quaternion_wxyz(R)
    np.testing.assert_allclose(q, [0.0, math.sqrt(0.5), -math.sqrt(0.5), 0.0], atol=1e-15)
    assert np.abs(rotation_from_wxyz(q) - R).max() < 1e-15


def test_ten_thousand_random_rotations_round_trip_to_1e12():
    rotations = Rotation.random(10000, random_state=7).as_matrix()
    worst = max(np.abs(rotation_from_wxyz(quaternion_wxyz(R)) - R).max() for R in rotations)
    assert worst < 1e-12


def test_quaternion_agrees_with_scipy_up_to_the_fixed_sign():
    rotations = Rotation.random(500, random_state=3)
    for R, theirs in zip(rotations.as_matrix(), rotations.as_quat(), strict=True):  # scipy: x, y, z, w
        mine = quaternion_xyzw(R)
        assert min(np.abs(mine - theirs).max(), np.abs(mine + theirs).max()) < 1e-12
        assert mine[3] >= 0


def test_the_sign_is_unique_also_at_half_turns():
    for axis in _AXES:
        q = quaternion_wxyz(_half_turn(axis))
        first = next(v for v in q if abs(v) > 1e-12)
        assert first > 0
    assert quaternion_wxyz(rotation_about([0, 0, 1], 3.0))[0] > 0
    assert quaternion_wxyz(rotation_about([0, 0, 1], -3.0))[0] > 0


def test_builders_agree_with_their_definitions():
    a, b, c = 20.0, -35.0, 110.0
    composed = rotation_about([0, 0, 1], math.radians(c)) @ rotation_about([0, 1, 0], math.radians(b))
    composed = composed @ rotation_about([1, 0, 0], math.radians(a))
    np.testing.assert_allclose(rotation_from_euler_xyz([a, b, c]), composed, atol=1e-14)
    for d in ([0, 0, 1], [0, 0, -1], [1, 2, 3], [-1, 0, 0]):
        R = rotation_z_to(d)
        np.testing.assert_allclose(R[:, 2], np.asarray(d) / np.linalg.norm(d), atol=1e-12)
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
        assert np.linalg.det(R) == pytest.approx(1.0)
    F = frame_from_axes([1, 1, 0], [0, 1, 0.2])
    np.testing.assert_allclose(F[:, 0], [math.sqrt(0.5), math.sqrt(0.5), 0.0], atol=1e-15)
    np.testing.assert_allclose(F.T @ F, np.eye(3), atol=1e-15)
    assert rotation_distance(np.eye(3), rotation_about([1, 1, 1], 2.5)) == pytest.approx(2.5)


def test_parse_pose_reads_three_or_seven_numbers_and_round_trips():
    assert isinstance(parse_pose([0.5, 0, 0.1], "p"), pin.SE3)
    np.testing.assert_array_equal(parse_pose([0.5, 0, 0.1], "p").rotation, np.eye(3))
    pose = parse_pose([0.5, 0.1, 0.2, 0, 0, 0, 1], "p")  # a half turn about z
    np.testing.assert_allclose(pose.rotation, np.diag([-1.0, -1.0, 1.0]), atol=1e-15)
    np.testing.assert_allclose(pose_numbers(pose), [0.5, 0.1, 0.2, 0, 0, 0, 1], atol=1e-15)
    again = pose_from_wxyz([1, 2, 3], quaternion_wxyz(rotation_about([1, 0, 0], 1.0)))
    assert rotation_distance(again, rotation_about([1, 0, 0], 1.0)) < 1e-14


def test_parse_pose_refuses_what_is_not_a_pose():
    with pytest.raises(InputError, match=r"target: quaternion \(w, x, y, z\) has norm 0, not 1"):
        parse_pose([0, 0, 0, 0, 0, 0, 0], "target")
    with pytest.raises(InputError, match="expected 'x y z' or 'x y z qw qx qy qz'"):
        parse_pose([1, 2], "target")
    with pytest.raises(InputError, match="finite"):
        parse_pose([1, 2, float("nan")], "target")
    warnings = []
    pose = parse_pose([0, 0, 0, 1.0005, 0, 0, 0], "target", warn=warnings.append)
    np.testing.assert_allclose(pose.rotation, np.eye(3), atol=1e-15)
    assert warnings and "normalised" in warnings[0]

