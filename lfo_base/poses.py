"""Poses and rotations: the one pose type of lfo-grasp is Pinocchio's :class:`pin.SE3`.

A pose is a rigid transform ``pin.SE3(rotation, translation)``: ``rotation`` (3, 3) acts on
column vectors, ``translation`` (3,) is in metres. ``a * b`` composes, ``a.inverse()``
inverts, ``a.act(p)`` maps a point. Poses pass between modules as ``pin.SE3``; quaternions
appear only at the edges (files, command line, exports), converted here by Pinocchio
(Eigen), never by hand-written formulas. The quaternion order is named in every function:
``wxyz`` (lfo's records and command line, MuJoCo) or ``xyzw`` (ROS, tasqsym, scipy).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np
import pinocchio as pin

from lfo_base.errors import InputError

Pose = pin.SE3
QUATERNION_TOLERANCE = 1e-3  # a quaternion further than this from unit norm is a mistake, not rounding


def make_pose(rotation=None, translation=None) -> pin.SE3:
    """A pose from a (3, 3) rotation (default identity) and a translation in m (default 0)."""
    R = np.eye(3) if rotation is None else np.asarray(rotation, dtype=float)
    p = np.zeros(3) if translation is None else np.asarray(translation, dtype=float)
    return pin.SE3(R, p)


def quaternion_wxyz(rotation) -> np.ndarray:
    """(4,) unit quaternion (w, x, y, z) of a (3, 3) rotation or a pose, sign fixed.

    Of the two quaternions of a rotation the one with w > 0 is returned; at exactly w = 0
    (half turns) the one whose first nonzero component is positive, so the result is
    unique and the same on every machine.
    """
    R = rotation.rotation if isinstance(rotation, pin.SE3) else np.asarray(rotation, dtype=float)
    x, y, z, w = pin.Quaternion(R).coeffs()
    q = np.array([w, x, y, z])
    q /= np.linalg.norm(q)
    first = next((v for v in q if v != 0.0), 1.0)
    return -q if first < 0 else q


def quaternion_xyzw(rotation) -> np.ndarray:
    """(4,) unit quaternion in the (x, y, z, w) order of ROS and tasqsym; same sign as :func:`quaternion_wxyz`."""
    w, x, y, z = quaternion_wxyz(rotation)
    return np.array([x, y, z, w])


def rotation_from_wxyz(quaternion_wxyz: Sequence[float]) -> np.ndarray:
    """(3, 3) rotation of a quaternion (w, x, y, z); it is normalised first."""
    w, x, y, z = (float(v) for v in quaternion_wxyz)
    q = pin.Quaternion(w, x, y, z)  # Eigen's constructor takes w first; coeffs() are x, y, z, w
    q.normalize()
    return q.toRotationMatrix()


def pose_from_wxyz(translation: Sequence[float], quaternion_wxyz: Sequence[float]) -> pin.SE3:
    """A pose from a translation (m) and a quaternion (w, x, y, z)."""
    return pin.SE3(rotation_from_wxyz(quaternion_wxyz), np.asarray(translation, dtype=float))


def rotation_about(axis: Sequence[float], angle: float) -> np.ndarray:
    """(3, 3) rotation by ``angle`` rad about ``axis`` (any nonzero length)."""
    axis = np.asarray(axis, dtype=float)
    return pin.exp3(axis / np.linalg.norm(axis) * angle)


def yaw(angle: float) -> np.ndarray:
    """(3, 3) rotation by ``angle`` rad about z."""
    return rotation_about((0.0, 0.0, 1.0), angle)


def rotation_from_euler_xyz(degrees: Sequence[float]) -> np.ndarray:
    """(3, 3) rotation of x-y-z Euler angles in degrees: about the fixed x axis, then y, then z."""
    from scipy.spatial.transform import Rotation

    return Rotation.from_euler("xyz", list(degrees), degrees=True).as_matrix()


def rotation_z_to(direction: Sequence[float]) -> np.ndarray:
    """(3, 3) a rotation whose z axis is ``direction`` (any nonzero length); its x axis is
    perpendicular to the world x axis (the y axis when ``direction`` is near x), so the same
    direction always gives the same frame."""
    z = np.asarray(direction, dtype=float)
    z = z / np.linalg.norm(z)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    return frame_from_axes(x, np.cross(z, x / np.linalg.norm(x)))


def frame_from_axes(x_axis: Sequence[float], y_axis: Sequence[float]) -> np.ndarray:
    """(3, 3) rotation whose columns are ``x_axis``, ``y_axis`` made orthogonal to it, and their cross product."""
    x = np.asarray(x_axis, dtype=float)
    x = x / math.sqrt(x.dot(x))
    y = np.asarray(y_axis, dtype=float)
    y = y - y.dot(x) * x
    y = y / math.sqrt(y.dot(y))
    z = [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]]  # np.cross costs 15 us
    return np.array([[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]])


def rotation_distance(a, b) -> float:
    """Angle (rad) of the rotation between two rotations or poses."""
    Ra = a.rotation if isinstance(a, pin.SE3) else np.asarray(a, dtype=float)
    Rb = b.rotation if isinstance(b, pin.SE3) else np.asarray(b, dtype=float)
    return float(np.linalg.norm(pin.log3(Ra.T @ Rb)))


def parse_pose(values: Sequence[float], what: str, *, warn: Callable[[str], None] | None = None) -> pin.SE3:
    """A pose from 3 numbers ``x y z`` (no rotation) or 7 ``x y z qw qx qy qz`` (m; w, x, y, z).

    Non-finite numbers, other counts and quaternions whose norm is off 1 by more than 1e-3
    raise a one-line :class:`InputError` naming ``what``; a quaternion closer to unit norm
    is normalised (``warn`` is told when it was off by more than rounding).
    """
    try:
        numbers = [float(v) for v in values]
    except (TypeError, ValueError):
        raise InputError(f"{what}: expected numbers, got {list(values)!r}") from None
    if len(numbers) not in (3, 7) or not all(math.isfinite(v) for v in numbers):
        raise InputError(
            f"{what}: expected 'x y z' or 'x y z qw qx qy qz' (finite numbers), got {len(numbers)} values"
        )
    if len(numbers) == 3:
        return make_pose(translation=numbers)
    q = np.asarray(numbers[3:])
    norm = float(np.linalg.norm(q))
    if abs(norm - 1.0) > QUATERNION_TOLERANCE:
        raise InputError(f"{what}: quaternion (w, x, y, z) has norm {norm:.6g}, not 1")
    if abs(norm - 1.0) > 1e-12 and warn is not None:
        warn(f"{what}: quaternion norm {norm:.9f} normalised to 1")
    return pose_from_wxyz(numbers[:3], q / norm)


def pose_numbers(pose: pin.SE3) -> list[float]:
    """[x, y, z, qw, qx, qy, qz] of a pose (m; quaternion w, x, y, z), the inverse of :func:`parse_pose`."""
    return [*map(float, pose.translation), *map(float, quaternion_wxyz(pose))]
