"""Signed distances to an object's stand-in, for closing fingers onto its surface.

All functions work in the object frame (m): ``points`` is (K, 3); the result is (K,),
negative inside the object.
"""

from __future__ import annotations

import numpy as np


def _sphere(points: np.ndarray, centre, radius: float) -> np.ndarray:
    return np.linalg.norm(points - np.asarray(centre), axis=1) - radius


def _box(local: np.ndarray, half) -> np.ndarray:
    q = np.abs(local) - np.asarray(half)
    outside = np.linalg.norm(np.maximum(q, 0.0), axis=1)
    return outside + np.minimum(q.max(axis=1), 0.0)


def _ellipsoid(local: np.ndarray, half) -> np.ndarray:
    # A bound good near the surface: the scaled radius minus one, times the smallest half axis.
    half = np.asarray(half)
    return (np.linalg.norm(local / half, axis=1) - 1.0) * half.min()


def _segment(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    ab = b - a
    t = np.clip(((points - a) @ ab) / (ab @ ab), 0.0, 1.0)
    return np.linalg.norm(points - (a + t[:, None] * ab), axis=1), t


def part_distance(part, points: np.ndarray) -> np.ndarray:
    """Signed distance from ``points`` to one :class:`grasp_map.catalog.Part`."""
    if part.kind == "sphere":
        return _sphere(points, part.pos, part.radius)
    if part.kind == "capsule":
        a, b = np.array(part.fromto[:3]), np.array(part.fromto[3:])
        return _segment(points, a, b)[0] - part.radius
    if part.kind == "cylinder":
        a, b = np.array(part.fromto[:3]), np.array(part.fromto[3:])
        axis = (b - a) / np.linalg.norm(b - a)
        half = np.linalg.norm(b - a) / 2
        rel = points - (a + b) / 2
        along = rel @ axis
        radial = np.linalg.norm(rel - along[:, None] * axis, axis=1)
        d = np.stack([radial - part.radius, np.abs(along) - half], axis=1)
        return np.linalg.norm(np.maximum(d, 0.0), axis=1) + np.minimum(d.max(axis=1), 0.0)
    local = (points - np.asarray(part.pos)) @ part.rotation
    if part.kind == "box":
        return _box(local, part.half)
    return _ellipsoid(local, part.half)


def object_distance(parts, points: np.ndarray) -> np.ndarray:
    """Signed distance from ``points`` to the union of ``parts``."""
    return np.min([part_distance(p, points) for p in parts], axis=0)
