"""Small rotation helpers (rotation matrices act on column vectors; quaternions are w, x, y, z)."""

from __future__ import annotations

import math

import numpy as np


def quat_from_matrix(R: np.ndarray) -> np.ndarray:
    """Rotation matrix -> unit quaternion (w, x, y, z) with w >= 0."""
    R = np.asarray(R, dtype=float)
    w = math.sqrt(max(0.0, 1.0 + R[0, 0] + R[1, 1] + R[2, 2])) / 2
    x = math.copysign(math.sqrt(max(0.0, 1.0 + R[0, 0] - R[1, 1] - R[2, 2])) / 2, R[2, 1] - R[1, 2])
    y = math.copysign(math.sqrt(max(0.0, 1.0 - R[0, 0] + R[1, 1] - R[2, 2])) / 2, R[0, 2] - R[2, 0])
    z = math.copysign(math.sqrt(max(0.0, 1.0 - R[0, 0] - R[1, 1] + R[2, 2])) / 2, R[1, 0] - R[0, 1])
    q = np.array([w, x, y, z])
    return q / np.linalg.norm(q)


def matrix_from_quat(q_wxyz) -> np.ndarray:
    """Unit quaternion (w, x, y, z) -> rotation matrix."""
    w, x, y, z = q_wxyz
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def part_placement(part) -> tuple[list[float], np.ndarray, np.ndarray]:
    """(MuJoCo size, position, rotation) of a :class:`grasp_map.catalog.Part` in its object frame."""
    if part.kind in ("cylinder", "capsule"):
        a, b = np.array(part.fromto[:3]), np.array(part.fromto[3:])
        return [part.radius, float(np.linalg.norm(b - a) / 2), 0.0], (a + b) / 2, z_to(b - a)
    if part.kind == "sphere":
        return [part.radius, 0.0, 0.0], np.array(part.pos), np.eye(3)
    return list(part.half), np.array(part.pos), euler_matrix(part.euler)


def z_to(direction: np.ndarray) -> np.ndarray:
    """A rotation matrix whose z axis is ``direction``."""
    z = np.asarray(direction, dtype=float)
    z = z / np.linalg.norm(z)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def euler_matrix(deg) -> np.ndarray:
    """x-y-z Euler angles in degrees -> rotation matrix (rotate about x, then y, then z)."""
    a, b, c = (math.radians(v) for v in deg)
    rx = np.array([[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]])
    ry = np.array([[math.cos(b), 0, math.sin(b)], [0, 1, 0], [-math.sin(b), 0, math.cos(b)]])
    rz = np.array([[math.cos(c), -math.sin(c), 0], [math.sin(c), math.cos(c), 0], [0, 0, 1]])
    return rz @ ry @ rx
