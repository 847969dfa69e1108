"""Inverse kinematics for many targets at once: Levenberg-Marquardt vectorised over the batch.

:func:`solve_batch` solves N poses of one frame together. Forward kinematics and the
frame's Jacobian are evaluated for the whole batch with NumPy along the kinematic chain
that Pinocchio's model describes (the joints that move the frame, each a one-axis revolute
or prismatic joint; the placements are the model's). Each target keeps its own damping,
raised on a rejected step and lowered on an accepted one; a step that would cross a joint
limit is taken with those joints frozen and then clipped. Targets that have not converged
after a round of iterations (or that stall) restart: a batch starts from the given seed, if
any, then from the seed table's configurations nearest each pose (:mod:`robots.ik`), then
from seeded random ones. The residual is the position error
and the vee of the rotation error's skew part (sin of the angle along the axis), both in
the frame; an answer counts as converged only under a bound on the norm of Pinocchio's
log6 (see :func:`_checked`), the criterion :func:`robots.ik.solve` uses.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from lfo_base.errors import InputError
from robots.ik import IK_RESTARTS, MAX_REACH, TOLERANCE, _seed_table, check_target

ROUND_ITERATIONS = 12  # LM iterations before an unconverged target restarts
STALL = 3  # rejected steps in a row that end a target's round early
POLISH_BELOW = 0.01  # residual norm under which an unconverged target gets the final, longer descent
POLISH_ITERATIONS = 100
# Attempts run side by side once few targets are left, up to this many in all: a wider round
# costs more than the rounds it saves (10,000 benchmark targets: 50 us a target at 512, 60 at 4096)
PARALLEL = 512
REVOLUTE = {"JointModelRX": (1, 0, 0), "JointModelRY": (0, 1, 0), "JointModelRZ": (0, 0, 1)}
PRISMATIC = {"JointModelPX": (1, 0, 0), "JointModelPY": (0, 1, 0), "JointModelPZ": (0, 0, 1)}


@dataclass(frozen=True)
class BatchResult:
    """Outcome of :func:`solve_batch` for N targets: distance (m) and angle (rad) to each target."""

    q: np.ndarray  # (N, nq) full configurations, inside the joint limits
    converged: np.ndarray  # (N,) bool
    position_error: np.ndarray  # (N,)
    rotation_error: np.ndarray  # (N,)
    restarts: np.ndarray  # (N,) restarts each target needed


@dataclass(frozen=True)
class _Joint:
    q_index: int  # into the full configuration
    rotation: np.ndarray  # (3, 3) placement in the parent joint's frame
    translation: np.ndarray  # (3,)
    axis: np.ndarray  # (3,) unit, in the joint's frame
    revolute: bool


class _Chain:
    """The joints from the base to a frame, for batched kinematics."""

    def __init__(self, robot, frame_id: int):
        model = robot.model
        frame = model.frames[frame_id]
        arm = set(robot.arm_q.tolist())
        self.joints = []
        for jid in list(model.supports[frame.parentJoint])[1:]:
            joint = model.joints[jid]
            kind = joint.shortname()
            if kind in REVOLUTE or kind in PRISMATIC:
                axis = np.array(REVOLUTE.get(kind) or PRISMATIC[kind], dtype=float)
            elif kind in ("JointModelRevoluteUnaligned", "JointModelPrismaticUnaligned"):
                axis = np.asarray(joint.extract().axis, dtype=float)
            else:
                raise InputError(f"batch IK: joint {model.names[jid]!r} is a {kind}; only one-axis joints are supported")
            if joint.idx_q not in arm:
                raise InputError(f"batch IK: joint {model.names[jid]!r} moves frame {frame.name!r} but is not an arm joint")
            placement = model.jointPlacements[jid]
            self.joints.append(
                _Joint(joint.idx_q, placement.rotation.copy(), placement.translation.copy(), axis, "Revolute" in kind or kind in REVOLUTE)
            )
        self.frame_rotation = frame.placement.rotation.copy()
        self.frame_translation = frame.placement.translation.copy()
        self.q_index = np.array([j.q_index for j in self.joints], dtype=int)
        self.revolute = np.array([j.revolute for j in self.joints])
        # per joint: its placement's rotation M, M K and M K^2 (K: the axis's cross-product
        # matrix) and M axis, the axis in the parent's frame
        self._fixed = [(j.rotation, j.rotation @ K, j.rotation @ K2, j.rotation @ j.axis) for j in self.joints for K, K2 in [_skew(j.axis)]]

    def kinematics(self, q: np.ndarray):
        """(R (N, 3, 3), p (N, 3), J (N, 6, n) in the frame: linear then angular) at the chain's
        joint values ``q`` (N, n). Products with the fixed placements are single matrix
        products over the stacked rows (NumPy's batched 3 x 3 products are slow)."""
        n, m = len(q), len(self.joints)
        R = np.broadcast_to(np.eye(3), (n, 3, 3))
        p = np.zeros((n, 3))
        axes, origins = np.empty((n, 3, m)), np.empty((n, 3, m))
        for k, (joint, (M, MK, MK2, axis)) in enumerate(zip(self.joints, self._fixed, strict=True)):
            p = p + _rows(R, joint.translation)
            origins[:, :, k] = p
            axes[:, :, k] = _rows(R, axis)
            if joint.revolute:  # R M exp(q K) = R M + sin q (R M K) + (1 - cos q) (R M K^2)
                s, c = np.sin(q[:, k])[:, None, None], np.cos(q[:, k])[:, None, None]
                R = _times(R, M) + s * _times(R, MK) + (1.0 - c) * _times(R, MK2)
            else:
                R = _times(R, M)
                p = p + axes[:, :, k] * q[:, k : k + 1]
        p = p + _rows(R, self.frame_translation)
        R = _times(R, self.frame_rotation)
        a, d = axes, p[:, :, None] - origins
        cross = np.stack([a[:, 1] * d[:, 2] - a[:, 2] * d[:, 1], a[:, 2] * d[:, 0] - a[:, 0] * d[:, 2], a[:, 0] * d[:, 1] - a[:, 1] * d[:, 0]], axis=1)
        both = np.concatenate([np.where(self.revolute, cross, axes), axes * self.revolute], axis=2)  # (N, 3, 2m)
        local = np.swapaxes(R, 1, 2) @ both
        return R, p, np.concatenate([local[:, :, :m], local[:, :, m:]], axis=1)


def _times(R: np.ndarray, M: np.ndarray) -> np.ndarray:
    """(N, 3, 3) stack times one (3, 3) matrix."""
    return (R.reshape(-1, 3) @ M).reshape(R.shape)


def _rows(R: np.ndarray, v: np.ndarray) -> np.ndarray:
    """(N, 3): each matrix of the (N, 3, 3) stack times the vector ``v``."""
    return (R.reshape(-1, 3) @ v).reshape(R.shape[:2])


def _skew(axis: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    x, y, z = axis
    K = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    return K, K @ K


def _residual(R, p, target_R, target_p) -> np.ndarray:
    """(N, 6): the target's position in the frame, and the vee of the skew part of R^T R_target."""
    Rt = np.swapaxes(R, 1, 2)
    position = np.einsum("nij,nj->ni", Rt, target_p - p)
    E = Rt @ target_R
    rotation = 0.5 * np.stack([E[:, 2, 1] - E[:, 1, 2], E[:, 0, 2] - E[:, 2, 0], E[:, 1, 0] - E[:, 0, 1]], axis=1)
    return np.concatenate([position, rotation], axis=1)


def solve_batch(
    robot,
    targets,
    *,
    frame: str | None = None,
    seed_q=None,
    tolerance: float = TOLERANCE,
    max_restarts: int = IK_RESTARTS,
    rng: np.random.Generator | int | None = 0,
) -> BatchResult:
    """Solve ``frame`` (default: the tool frame) at each of ``targets`` (poses, pin.SE3, in the
    base frame); at most ``max_restarts`` restarts per target.

    The first start is ``seed_q`` (model.nq) when given, else the seed table's nearest
    configuration; the joints off the frame's chain keep ``seed_q`` (default home) in the
    answers. Deterministic for a given ``rng`` (a seed); converged answers meet the
    criterion of :func:`robots.ik.solve` (log6 error norm within ``tolerance``, inside the
    limits).
    """
    target_R, target_p = _checked_targets(targets)
    if isinstance(max_restarts, bool) or not isinstance(max_restarts, int) or max_restarts < 0:
        raise InputError(f"IK restarts must be a whole number >= 0, got {max_restarts!r}")
    if not (tolerance > 0):
        raise InputError(f"IK tolerance must be positive, got {tolerance!r}")
    fid = robot.frame_id(frame)
    chain = _chain(robot, fid)
    seed = robot.home.copy() if seed_q is None else np.minimum(np.maximum(np.asarray(seed_q, dtype=float), robot.lower), robot.upper)
    if seed.shape != (robot.model.nq,) or not np.isfinite(seed).all():
        raise InputError(f"seed configuration: expected {robot.model.nq} finite numbers, got shape {seed.shape}")
    n = len(target_p)
    if n == 0:
        empty = np.zeros(0)
        return BatchResult(np.zeros((0, robot.model.nq)), np.zeros(0, dtype=bool), empty, empty, np.zeros(0, dtype=int))
    starts = _Starts(robot, chain, fid, target_R, target_p, None if seed_q is None else seed[chain.q_index], rng)
    best, best_cost = np.tile(seed[chain.q_index], (n, 1)), np.full(n, np.inf)
    restarts = np.zeros(n, dtype=int)
    tol2, used = tolerance * tolerance, 0
    while used <= max_restarts:
        todo = np.flatnonzero(best_cost > tol2)
        if not len(todo):
            break
        # Few targets left: each tries several of its next starts at once (one vectorised round, not many).
        width = min(max(1, PARALLEL // len(todo)), max_restarts + 1 - used)
        seeds = np.concatenate([starts.take(todo, used + k) for k in range(width)])  # start-major
        rows = np.tile(todo, width)
        reached, cost = _rounds(chain, seeds, target_R[rows], target_p[rows], starts.lo, starts.hi, tolerance)
        cost, reached = cost.reshape(width, len(todo)), reached.reshape(width, len(todo), -1)
        # the first start that converged, else the closest attempt
        pick = np.where((cost <= tol2).any(axis=0), (cost <= tol2).argmax(axis=0), cost.argmin(axis=0))
        chosen, cost = reached[pick, np.arange(len(todo))], cost[pick, np.arange(len(todo))]
        closer = cost < best_cost[todo]
        best[todo[closer]], best_cost[todo[closer]] = chosen[closer], cost[closer]
        restarts[todo] = used + np.where(cost <= tol2, pick, width - 1)
        used += width
    close = np.flatnonzero((best_cost > tol2) & (best_cost < POLISH_BELOW**2))
    if len(close):  # near misses (a singular or limit-pressed solution) get a longer, patient descent
        reached, cost = _rounds(chain, best[close], target_R[close], target_p[close], starts.lo, starts.hi, tolerance, polish=True)
        closer = cost < best_cost[close]
        best[close[closer]] = reached[closer]
    return _checked(robot, chain, seed, best, target_R, target_p, tolerance, restarts)


class _Starts:
    """The start configurations of each target, in order: the given seed (if any), the seed
    table's configurations nearest its pose (nearest first), then seeded random ones. The
    table is asked for a target's nearest one at first, for the next ones only where it
    needs them."""

    def __init__(self, robot, chain, fid, target_R, target_p, seed, rng):
        self.lo, self.hi = robot.lower[chain.q_index], robot.upper[chain.q_index]
        self.seed = seed
        self.table = _seed_table(robot, fid)
        self.keys = self.table.keys(target_R, target_p)
        column = {int(i): c for c, i in enumerate(robot.arm_q)}
        self.arm = self.table.arm[:, [column[i] for i in chain.q_index]]  # (table size, n)
        self.index = np.zeros((len(target_p), self.table.K), dtype=int)  # table rows, nearest first
        self.known = np.zeros(len(target_p), dtype=int)  # how many of them were asked for
        self.rng = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)

    def take(self, rows: np.ndarray, start: int) -> np.ndarray:
        """(len(rows), n): start number ``start`` of the targets ``rows``."""
        if self.seed is not None:
            if start == 0:
                return np.tile(self.seed, (len(rows), 1))
            start -= 1
        if start < self.table.K:
            ask = rows[self.known[rows] <= start]
            if len(ask):
                k = 1 if start == 0 else self.table.K
                _, index = self.table.tree.query(self.keys[ask], k=k, eps=0.5)
                self.index[ask, :k] = np.asarray(index).reshape(len(ask), k)
                self.known[ask] = k
            return self.arm[self.index[rows, start]]
        margin = 0.02 * (self.hi - self.lo)
        return self.rng.uniform(self.lo + margin, self.hi - margin, size=(len(rows), len(self.lo)))


def _checked_targets(targets) -> tuple[np.ndarray, np.ndarray]:
    """(N, 3, 3) rotations and (N, 3) positions of the targets, checked as
    :func:`robots.ik.check_target` checks one (which names the first bad one)."""
    targets = list(targets)
    if not all(isinstance(t, pin.SE3) for t in targets):
        bad = next(i for i, t in enumerate(targets) if not isinstance(t, pin.SE3))
        raise InputError(f"target {bad}: expected a pose (pin.SE3), got {type(targets[bad]).__name__}")
    n = len(targets)
    homogeneous = np.array([t.homogeneous for t in targets]).reshape(n, 4, 4)  # one copy out of each pose
    R, p = homogeneous[:, :3, :3], homogeneous[:, :3, 3]
    orthonormal = np.abs(R @ np.swapaxes(R, 1, 2) - np.eye(3)).max(axis=(1, 2), initial=0.0) <= 1e-9
    good = np.isfinite(R).all(axis=(1, 2)) & np.isfinite(p).all(axis=1) & (np.abs(p).max(axis=1, initial=0.0) <= MAX_REACH)
    good &= orthonormal & (np.linalg.det(R) > 0)
    if not good.all():
        bad = int(np.flatnonzero(~good)[0])
        try:
            check_target(targets[bad])
        except InputError as err:
            raise InputError(f"target {bad}: {str(err).removeprefix('target: ')}") from None
        raise InputError(f"target {bad}: not a proper pose (a rotation off orthonormal by more than 1e-9?)")
    return R, p


def _rounds(chain, q, target_R, target_p, lo, hi, tolerance, polish: bool = False):
    """Up to :data:`ROUND_ITERATIONS` LM iterations on every target; (q, squared residual norms)."""
    tol2 = tolerance * tolerance
    n = len(q)
    R, p, J = chain.kinematics(q)
    err = _residual(R, p, target_R, target_p)
    cost = np.einsum("ni,ni->n", err, err)
    damping = np.full(n, 1e-4)
    rejected = np.zeros(n, dtype=int)
    live = np.flatnonzero(cost > tol2)
    eye = np.eye(6)
    iterations, stall = (POLISH_ITERATIONS, POLISH_ITERATIONS) if polish else (ROUND_ITERATIONS, STALL)
    for _ in range(iterations):
        if not len(live):
            break
        Jl, el, ql = J[live], err[live], q[live]
        trial = ql + _step(Jl, el, damping[live], eye)
        hit = (trial < lo) | (trial > hi)
        rows = np.flatnonzero(hit.any(axis=1))
        if len(rows):  # freeze the joints a full step would push past a limit, then clip
            frozen = Jl[rows] * ~hit[rows, None, :]
            trial[rows] = np.clip(ql[rows] + _step(frozen, el[rows], damping[live[rows]], eye), lo, hi)
        R2, p2, J2 = chain.kinematics(trial)
        e2 = _residual(R2, p2, target_R[live], target_p[live])
        c2 = np.einsum("ni,ni->n", e2, e2)
        better = c2 < cost[live]
        kept = live[better]
        q[kept], J[kept], err[kept], cost[kept] = trial[better], J2[better], e2[better], c2[better]
        damping[live] = np.where(better, np.maximum(damping[live] * 0.1, 1e-10), np.minimum(damping[live] * 10.0, 1e2))
        rejected[live] = np.where(better, 0, rejected[live] + 1)
        live = live[(cost[live] > tol2) & (rejected[live] < stall)]  # stuck ones wait for the next start
    return q, cost


def _step(J, err, damping, eye) -> np.ndarray:
    """(N, n) damped least-squares steps J^T (J J^T + lambda I)^-1 err."""
    normal = J @ np.swapaxes(J, 1, 2) + damping[:, None, None] * eye
    return np.einsum("nji,nj->ni", J, np.linalg.solve(normal, err[:, :, None])[:, :, 0])


def _checked(robot, chain, seed, q_chain, target_R, target_p, tolerance, restarts) -> BatchResult:
    """Full configurations, their errors and the convergence test.

    The position error is the distance to the target (m), the rotation error the angle of
    the remaining turn (rad). Converged means inside the limits with
    hypot(position (1 + angle), angle) <= ``tolerance``, a bound on the norm of Pinocchio's
    log6 (the criterion of :func:`robots.ik.solve`: its linear part is at most the distance
    times 1 + angle for angles below 1 rad), so a batch answer is never looser than a single one.
    """
    from scipy.spatial.transform import Rotation

    R, p, _ = chain.kinematics(q_chain)
    position = np.linalg.norm(target_p - p, axis=1)
    rotation = Rotation.from_matrix(np.swapaxes(R, 1, 2) @ target_R).magnitude()
    q = np.tile(seed, (len(q_chain), 1))
    q[:, chain.q_index] = q_chain
    inside = ((q >= robot.lower - 1e-9) & (q <= robot.upper + 1e-9)).all(axis=1)
    converged = inside & (rotation < 1.0) & (np.hypot(position * (1.0 + rotation), rotation) <= tolerance)
    return BatchResult(q, converged, position, rotation, restarts)


_chains: dict[tuple, _Chain] = {}


def _chain(robot, frame_id: int) -> _Chain:
    key = (robot.digest, frame_id)
    if key not in _chains:
        _chains[key] = _Chain(robot, frame_id)
    return _chains[key]
