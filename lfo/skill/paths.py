"""Dense paths between waypoints: poses along straight (screw) motions, joint-space lines, and
following them with IK while checking continuity and collisions at every sample."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

STEP = 0.005  # m between samples of a Cartesian motion
TURN = math.radians(2.0)  # rad between samples of a Cartesian motion
JUMP = 0.2  # rad (or m): the most any joint may move between two samples
JOINT_STEP = 0.02  # rad (or m) between samples of a joint-space motion


def poses_between(start: pin.SE3, end: pin.SE3) -> list[pin.SE3]:
    """Poses from ``start`` (left out) to ``end`` along the screw motion between them, at most
    5 mm and 2 degrees apart: a straight line for a pure translation, an arc about a fixed
    axis for a turn about it."""
    twist = pin.log6(start.actInv(end))
    distance = float(np.linalg.norm(end.translation - start.translation))
    n = max(1, math.ceil(max(distance / STEP, float(np.linalg.norm(twist.angular)) / TURN)))
    while True:  # a turning screw motion curves, so its steps may be longer than the chord's share
        poses = [start * pin.exp6(twist * (i / n)) for i in range(1, n + 1)]
        longest = max(float(np.linalg.norm(b.translation - a.translation)) for a, b in zip([start, *poses], poses, strict=False))
        if longest <= STEP:
            return poses
        n = math.ceil(n * longest / STEP) + 1


def joints_between(start: np.ndarray, end: np.ndarray) -> list[np.ndarray]:
    """Configurations from ``start`` (left out) to ``end`` on the straight joint-space line, at
    most :data:`JOINT_STEP` apart in every joint."""
    n = max(1, math.ceil(float(np.abs(end - start).max()) / JOINT_STEP))
    return [start + (end - start) * (i / n) for i in range(1, n + 1)]


@dataclass(frozen=True)
class Stop:
    """Why a path stopped: the message, the configuration where it did, and the links that collide there."""

    message: str
    q: np.ndarray | None = None
    links: tuple[str, ...] = ()


def colliding_links(clearance) -> tuple[str, ...]:
    """The links and obstacles of the overlapping pairs of a clearance."""
    return tuple(sorted({name for c in clearance.below(0.0) for name in (c.first, c.second)}))


def follow(
    robot,
    start_q: np.ndarray,
    poses: list[pin.SE3],
    check: Callable,
    *,
    last_check: Callable | None = None,
    backend: str = "pinocchio",
):
    """IK along ``poses`` from ``start_q`` (each solve seeded by the last, the hand held as in
    ``start_q``): (IK results, None, the smallest clearance in m), or (those reached, a
    :class:`Stop`, ...). ``check(q)`` returns a :class:`robots.collision.Clearance`
    (``last_check``, where given, for the last sample); a sample whose clearance is below 0,
    or that moves a joint more than :data:`JUMP`, stops the path."""
    from robots.ik import solve

    q, out, closest = start_q, [], math.inf
    for i, pose in enumerate(poses, start=1):
        result = solve(robot, pose, seed_q=q, backend=backend, max_restarts=0)
        where = f"sample {i} of {len(poses)}"
        if not result.converged:
            return out, Stop(f"{where}: IK lost the path ({result.reason})", result.q), closest
        jump = float(np.abs(result.q - q).max())
        if jump > JUMP:
            return out, Stop(f"{where}: a joint jumps {jump:.2f} rad", result.q), closest
        clearance = (last_check if last_check is not None and i == len(poses) else check)(result.q)
        closest = min(closest, clearance.distance)
        if clearance.distance < 0:
            return out, Stop(f"{where}: {clearance.describe()}", result.q, colliding_links(clearance)), closest
        q = result.q
        out.append(result)
    return out, None, closest


def path_clearance(configurations: list[np.ndarray], check: Callable) -> tuple[float, Stop | None]:
    """(the smallest clearance in m, a :class:`Stop` at the first colliding configuration or None)."""
    closest = math.inf
    for i, q in enumerate(configurations, start=1):
        clearance = check(q)
        closest = min(closest, clearance.distance)
        if clearance.distance < 0:
            return closest, Stop(f"sample {i} of {len(configurations)}: {clearance.describe()}", q, colliding_links(clearance))
    return closest, None
