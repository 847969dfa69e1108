"""Timing a step's path: the fastest motion within the joints' velocity and acceleration limits.

A step's path is the list of configurations it passes (every 5 mm / 2 degrees of a
Cartesian motion, every 0.02 rad of a joint-space one). TOPP-RA (``toppra``) times it
through a cubic spline over the path's length, within :data:`VELOCITY_SCALE` of the URDF's
joint velocity limits and :data:`ACCELERATION` for every joint, starting and ending at
rest; where the hand opens or closes the path dwells :data:`DWELL` seconds, so the fingers
settle before the arm moves on. The result is a time and a velocity for every configuration.
"""

from __future__ import annotations

import sys
import types

import numpy as np

VELOCITY_SCALE = 0.5  # fraction of the URDF's joint velocity limits
ACCELERATION = 1.0  # rad/s^2 (m/s^2 for prismatic joints): conservative, for every joint
DWELL = 0.5  # s: the hand opening or closing


def time_path(robot, path: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """(times (N,) s from the path's start, velocities (N, nq)) for the N configurations of ``path``."""
    qs = np.asarray(path, dtype=float)
    times, velocities = np.zeros(len(qs)), np.zeros_like(qs)
    hand = np.zeros(qs.shape[1], dtype=bool)
    hand[robot.hand_q] = True
    start, offset = 0, 0.0
    for end in range(1, len(qs) + 1):
        changes_hand = end < len(qs) and _only_hand_moves(qs[end - 1], qs[end], hand)
        if end == len(qs) or changes_hand:
            t, v = _topp(robot, qs[start:end])
            times[start:end], velocities[start:end] = offset + t, v
            offset = times[end - 1]
            if changes_hand:  # the hand moves on its own, then the fingers settle
                times[end] = offset + DWELL
                offset, start = times[end], end
    return times, velocities


def _only_hand_moves(a: np.ndarray, b: np.ndarray, hand: np.ndarray) -> bool:
    moved = np.abs(b - a) > 1e-12
    return bool(moved.any() and not (moved & ~hand).any())


def _topp(robot, qs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """TOPP-RA timing of consecutive configurations ``qs`` (M, nq), at rest at both ends."""
    toppra = _import_toppra()

    steps = np.abs(np.diff(qs, axis=0)).max(axis=1) if len(qs) > 1 else np.zeros(0)
    keep = np.concatenate([[True], steps > 1e-9])
    if keep.sum() < 2:
        return np.zeros(len(qs)), np.zeros_like(qs)
    s = np.concatenate([[0.0], np.cumsum(steps)])
    path = toppra.SplineInterpolator(s[keep], qs[keep])
    constraints = _constraints(robot, toppra)
    gridpoints = np.linspace(0.0, s[-1], min(200, max(20, 2 * len(qs))))
    algorithm = toppra.algorithm.TOPPRA(constraints, path, gridpoints=gridpoints, parametrizer="ParametrizeConstAccel")
    speeds = algorithm.compute_parameterization(0, 0)[1]  # (path accelerations, path speeds, ...)
    if speeds is None:  # TOPP-RA found no timing: move at a crawl instead
        return s / 0.05, np.zeros_like(qs)
    speeds = np.maximum(speeds, 0.0)
    dt = 2.0 * np.diff(gridpoints) / np.maximum(speeds[:-1] + speeds[1:], 1e-9)
    t_grid = np.concatenate([[0.0], np.cumsum(dt)])
    times = np.interp(s, gridpoints, t_grid)
    velocities = path(np.clip(s, 0, s[-1]), 1) * np.interp(s, gridpoints, speeds)[:, None]
    return times, velocities


_CONSTRAINTS: dict[str, list] = {}  # robot digest -> toppra's joint limit constraints (path-independent)


def _constraints(robot, toppra) -> list:
    """The velocity and acceleration constraints of ``robot``'s joints, made once per robot:
    toppra formats its limit arrays into messages each time it builds one (a few ms a plan)."""
    if robot.digest not in _CONSTRAINTS:
        limit = np.where(robot.model.velocityLimit > 0, robot.model.velocityLimit, 1.0) * VELOCITY_SCALE
        _CONSTRAINTS[robot.digest] = [
            toppra.constraint.JointVelocityConstraint(np.stack([-limit, limit], axis=1)),
            toppra.constraint.JointAccelerationConstraint(np.full((robot.model.nq, 2), [-ACCELERATION, ACCELERATION])),
        ]
    return _CONSTRAINTS[robot.digest]


class _OnUse(types.ModuleType):
    """Stands in for a module (``matplotlib``, ``matplotlib.pyplot``) in toppra's namespace: the
    real module is imported the first time toppra (a plotting helper) uses it."""

    def __getattr__(self, name):
        import importlib

        if name.startswith("__"):
            raise AttributeError(name)
        if sys.modules.get(self.__name__) is self:
            del sys.modules[self.__name__]
        return getattr(importlib.import_module(self.__name__), name)


def _import_toppra():
    """toppra, imported without loading matplotlib: toppra imports ``matplotlib.pyplot`` at
    import time for plotting helpers lfo never calls, and matplotlib costs a quarter of a
    second of every ``lfo teach`` (0.07 s for the package alone). Where matplotlib is already
    loaded, toppra gets it as usual."""
    if "toppra" not in sys.modules and "matplotlib" not in sys.modules:
        package, pyplot = _OnUse("matplotlib"), _OnUse("matplotlib.pyplot")
        package.__path__ = []  # a package, so that ``import matplotlib.pyplot`` finds the stand-in below
        package.pyplot = pyplot
        sys.modules.update({"matplotlib": package, "matplotlib.pyplot": pyplot})
        try:
            import toppra
            import toppra.algorithm
            import toppra.constraint  # noqa: F401
        finally:
            for name, placeholder in (("matplotlib", package), ("matplotlib.pyplot", pyplot)):
                if sys.modules.get(name) is placeholder:
                    del sys.modules[name]
    import toppra
    import toppra.algorithm
    import toppra.constraint  # noqa: F401

    return toppra
