"""Inverse kinematics for a named frame of a robot, with the hand held at a given posture.

Two backends share one interface, :func:`solve`:

- ``pinocchio`` (default): Levenberg-Marquardt on the pose error log6 (local frame),
  damping raised on a rejected step and lowered on an accepted one, joints that reach a
  limit frozen for the rest of the step, a short first attempt from the seed, then
  restarts from the precomputed configurations whose poses are nearest the target and
  then from seeded random ones;
- ``mink``: mink's differential IK (a QP solved by DAQP) on the MuJoCo model of the same
  URDF, with configuration and velocity limits, the hand joints frozen, and restarts.

Targets are poses (``pin.SE3``) of the frame in the robot base frame (m). Only the arm
joints move; the returned configuration is always inside the joint limits. Iterations and
restarts are capped, so a solve is deterministic; a wall-clock budget applies only where
the caller gives one.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np
import pinocchio as pin

from lfo_base.errors import InputError
from lfo_base.mj import import_mujoco
from robots import IK_BACKENDS, IK_RESTARTS

TOLERANCE = 1e-5  # pose error norm (log6: m and rad mixed), the TRAC-IK criterion
MAX_REACH = 100.0  # m: a target further from the base frame is a unit mistake, not a pose
REASON_UNREACHABLE = "unreachable"
REASON_LIMITS = "joint_limits"
REASON_ITERATIONS = "iteration_cap"
REASON_TIME = "time_budget"
REASON_RESTARTS = "restarts_exhausted"
REASON_REJECTED = "rejected"  # every converged configuration was refused by the caller's check


@dataclass(frozen=True)
class IKResult:
    """Outcome of one solve. ``q`` is the full configuration (model.nq); errors in m and rad."""

    q: np.ndarray
    converged: bool
    position_error: float
    rotation_error: float
    iterations: int
    seconds: float
    backend: str
    restarts: int = 0
    reason: str | None = None
    frame: str = ""

    def to_dict(self) -> dict:
        return {
            "converged": self.converged,
            "q": [float(v) for v in self.q],
            "frame": self.frame,
            "position_error_m": self.position_error,
            "rotation_error_rad": self.rotation_error,
            "iterations": self.iterations,
            "restarts": self.restarts,
            "seconds": self.seconds,
            "backend": self.backend,
            "reason": self.reason,
        }


def check_target(target: pin.SE3) -> pin.SE3:
    """Validate a target pose: finite, within :data:`MAX_REACH` of the base, a proper rotation."""
    if not isinstance(target, pin.SE3):
        raise InputError(f"target: expected a pose (pin.SE3), got {type(target).__name__}")
    p, R = target.translation, target.rotation
    reach = float(np.abs(p).max())
    skew = float(np.abs(R @ R.T - _EYE3).max())
    if not (reach <= MAX_REACH and skew <= 1e-9):  # NaN fails both comparisons: one test on the common path
        if not math.isfinite(float(p.sum() + R.sum())):
            raise InputError("target: position and rotation must be finite (no NaN or inf)")
        if reach > MAX_REACH:
            raise InputError(
                f"target: position {p.tolist()} m is more than {MAX_REACH:g} m from the base frame; is it in metres?"
            )
        raise InputError("target: the rotation is not a proper rotation matrix")
    (a, b, c), (d, e, f), (g, h, i) = R.tolist()  # the determinant in floats: NumPy's costs more than the rest
    if a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g) < 0:
        raise InputError("target: the rotation is not a proper rotation matrix")
    return target


_EYE3 = np.eye(3)


def solve(
    robot,
    target: pin.SE3,
    *,
    frame: str | None = None,
    seed_q=None,
    hand: dict | None = None,
    backend: str = "pinocchio",
    tolerance: float = TOLERANCE,
    max_restarts: int = IK_RESTARTS,
    time_budget: float | None = None,
    rng: np.random.Generator | int | None = 0,
    accept: Callable[[np.ndarray], bool] | None = None,
) -> IKResult:
    """Solve for ``frame`` (default: the robot's tool frame) at ``target`` (a pose in the base frame).

    ``seed_q`` (model.nq, default: the home posture) seeds the first attempt; ``hand`` holds
    named hand joints during the solve. A solve is a fixed sequence of attempts (iteration
    caps, ``max_restarts`` restarts from the seed table and then from ``rng``, a seed), so
    the same inputs give the same result on every machine. ``time_budget`` (s), only where
    given, also stops the solve on the wall clock (then results depend on the machine's speed).
    A converged configuration is taken only if ``accept(q)`` says so (a collision check, say);
    else the restarts go on, and without an accepted one the reason is ``rejected``.
    """
    check_target(target)
    if time_budget is not None and not (time_budget > 0 and math.isfinite(time_budget)):
        raise InputError(f"IK time budget must be a positive number of seconds, got {time_budget}")
    if isinstance(max_restarts, bool) or not isinstance(max_restarts, int) or max_restarts < 0:
        raise InputError(f"IK restarts must be a whole number >= 0, got {max_restarts!r}")
    if backend not in IK_BACKENDS:
        raise InputError(f"unknown IK backend {backend!r} (choose from {', '.join(IK_BACKENDS)})")
    fid = robot.frame_id(frame)
    if seed_q is None:
        seed = robot.home
    else:
        seed = np.asarray(seed_q, dtype=float)
        if seed.shape != (robot.model.nq,) or not math.isfinite(float(seed.sum())):
            raise InputError(f"seed configuration: expected {robot.model.nq} finite numbers, got shape {seed.shape}")
        seed = np.minimum(np.maximum(seed, robot.lower), robot.upper)
    if hand:
        seed = robot.with_hand(seed, hand)
    return _solver(robot, fid, backend).solve(target, seed, tolerance, max_restarts, time_budget, rng, accept)


_solvers: dict[tuple, object] = {}


def _solver(robot, frame_id: int, backend: str):
    """One solver object per robot content, frame and backend (they hold work buffers and tables)."""
    key = (robot.digest, frame_id, backend)
    if key not in _solvers:
        _solvers[key] = (
            PinocchioIK(robot, frame_id) if backend == "pinocchio" else MinkIK(robot, robot.model.frames[frame_id].name)
        )
    return _solvers[key]


@dataclass
class PinocchioIK:
    """Levenberg-Marquardt with restarts on the Pinocchio model (hand joints held).

    Restarts start from the arm configurations of a precomputed table whose tool poses are
    nearest the target (a k-d tree over position and orientation), then from random ones.
    """

    robot: object
    frame_id: int
    first_iterations: int = 15
    restart_iterations: int = 8  # most restarts that converge take 3-6 (10,000 benchmark targets: 10.2 a solve, 10.7 at 12)
    stall: int = 3  # rejected steps in a row that end an attempt
    # The attempt from the caller's seed ends at its first rejected step where restarts may
    # follow: from a far seed (home, for a random target) the seed table's nearest poses
    # converge more often than a stalling descent recovers (10,000 Panda benchmark targets:
    # 11.0 iterations a solve against 12.7). Without restarts it gets ``stall``.
    first_stall: int = 1
    # An attempt that ends within this pose error (log6 norm) goes on as a patient descent of
    # up to ``polish_iterations`` before any restart: near a singular arm LM needs many small
    # steps (14 of the 20 misses of the 10,000 Panda benchmark targets ended 0.1-1 mm short).
    polish_below: float = 0.001
    polish_iterations: int = 60
    data: object = field(init=False, repr=False)

    def __post_init__(self):
        from scipy.linalg import get_lapack_funcs

        self.data = self.robot.model.createData()
        self.frame_name = self.robot.model.frames[self.frame_id].name
        self.arm_q = _as_slice(self.robot.arm_q)  # a slice when contiguous: views, not copies
        self.arm_v = _as_slice(self.robot.arm_v)
        self.lo = self.robot.lower[self.robot.arm_q]
        self.hi = self.robot.upper[self.robot.arm_q]
        margin = 0.02 * (self.hi - self.lo)
        self.seed_lo, self.seed_hi = self.lo + margin, self.hi - margin
        self._posv = get_lapack_funcs("posv", dtype=np.float64)
        self._eye = np.eye(6)

    def _error(self, q: np.ndarray, target) -> np.ndarray:
        """The pose error log6 (6,) of the frame at ``q`` (local frame)."""
        pin.forwardKinematics(self.robot.model, self.data, q)
        return pin.log6(pin.updateFramePlacement(self.robot.model, self.data, self.frame_id).actInv(target)).vector

    def _attempt(
        self, q: np.ndarray, target, tolerance: float, iterations: int, deadline: float | None, stall: int | None = None
    ):
        """Up to ``iterations`` LM steps from ``q``: (q, log6 error, iterations, converged).

        Written out with its names bound locally: a step is some twenty small calls, and each
        attribute lookup or helper call added to it costs a few percent of the solve."""
        tol2 = tolerance * tolerance
        stall = self.stall if stall is None else stall
        model, data, fid = self.robot.model, self.data, self.frame_id
        kinematics, place, frame_jacobian, log6, local = (
            pin.computeJointJacobians,  # forward kinematics and every joint's Jacobian in one pass
            pin.updateFramePlacement,
            pin.getFrameJacobian,
            pin.log6,
            pin.LOCAL,
        )
        arm_q, arm_v, lo, hi, posv, eye = self.arm_q, self.arm_v, self.lo, self.hi, self._posv, self._eye
        clock = time.perf_counter
        kinematics(model, data, q)
        err = log6(place(model, data, fid).actInv(target)).vector
        jac = frame_jacobian(model, data, fid, local)[:, arm_v]
        cost = err.dot(err)
        damping = 1e-4
        rejected = 0
        jjt = jac @ jac.T  # kept while steps are rejected: only the damping changes
        candidate = q.copy()  # the trial configuration, rewritten in place until a step is taken
        for it in range(iterations):
            if cost <= tol2:
                return q, err, it, True
            if deadline is not None and clock() > deadline:
                return q, err, it, False
            arm = q[arm_q]
            trial = arm + jac.T @ posv(jjt + damping * eye, err)[1]
            hit = (trial < lo) | (trial > hi)
            if hit.any():  # one active-set pass: freeze the joints a full step would push past a limit
                jf = jac * ~hit
                trial = np.minimum(np.maximum(arm + jf.T @ posv(jf @ jf.T + damping * eye, err)[1], lo), hi)
            candidate[arm_q] = trial
            kinematics(model, data, candidate)
            new_err = log6(place(model, data, fid).actInv(target)).vector
            new_cost = new_err.dot(new_err)
            if new_cost < cost:
                q, err, cost = candidate, new_err, new_cost
                candidate = q.copy()
                jac = frame_jacobian(model, data, fid, local)[:, arm_v]
                jjt = jac @ jac.T
                damping = max(damping * 0.1, 1e-10)
                rejected = 0
            else:
                damping = min(damping * 10.0, 1e2)
                rejected += 1
                if rejected >= stall:  # stuck (typically pressed against a limit): restart sooner
                    return q, err, it + 1, False
        return q, err, iterations, bool(cost <= tol2)

    def solve(self, target, seed, tolerance, max_restarts, time_budget, rng, accept=None) -> IKResult:
        table = _seed_table(self.robot, self.frame_id)  # built once per robot and frame, before the clock
        start = time.perf_counter()
        deadline = None if time_budget is None else start + time_budget
        seeds = None
        best = _Best(accept)
        q, total, restarts = seed, 0, 0
        iterations = self.first_iterations
        while True:
            q, err, its, ok = self._attempt(q, target, tolerance, iterations, deadline, self.first_stall if restarts == 0 < max_restarts else None)
            total += its
            if not ok and err @ err < self.polish_below**2:
                q, err, its, ok = self._attempt(q, target, tolerance, self.polish_iterations, deadline, stall=self.polish_iterations)
                total += its
            ok = best.offer(q, err, ok)
            if ok or restarts >= max_restarts or (deadline is not None and time.perf_counter() > deadline):
                break
            restarts += 1
            if seeds is None:  # the first attempt failed: now look for table poses near the target
                seeds = self._starts(table, target, rng)
            q = seed.copy()
            q[self.arm_q] = next(seeds)
            iterations = self.restart_iterations
        return best.result(self.robot, total, restarts, start, "pinocchio", tolerance, self.frame_name, deadline)

    def _starts(self, table, target, rng):
        """Arm configurations to restart from: the table's nearest to the target, then the next
        nearest, then seeded random ones."""
        p, R = target.translation, target.rotation
        first = table.nearest_rows(p, R, table.K)
        yield from table.arm[first]
        more = table.nearest_rows(p, R, table.K_MORE)  # an approximate search: the first K may be among them
        yield from table.arm[more[~np.isin(more, first)]]
        rng = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
        while True:
            yield rng.uniform(self.seed_lo, self.seed_hi)


class _SeedTable:
    """Arm configurations with their frame poses, for seeding restarts near the target."""

    SIZE = 20000
    K = 12
    K_MORE = 48  # the nearest queried again, where the first K failed, for the next K_MORE - K
    # m per unit of quaternion distance: 0.5 restarts converge sooner than 1.0 (10,000 benchmark
    # targets: 10.7 against 10.9 iterations a solve on the Panda, 12.4 against 13.3 on the UR5)
    ROTATION_WEIGHT = 0.5

    def __init__(self, robot, frame_id: int, seed: int = 12345):
        from scipy.spatial import cKDTree

        from lfo_base.cache import load_arrays, store_arrays

        # The table depends only on the robot's files, the frame and the seed: built once per
        # machine (about a second), then read from the user's cache.
        name = f"ik-seeds-{robot.digest[:24]}-{frame_id}-{seed}-{self.SIZE}-w{self.ROTATION_WEIGHT:g}.npz"
        stored = load_arrays(name)
        if stored is not None and {"arm", "keys"} <= stored.keys() and stored["arm"].shape == (self.SIZE, len(robot.arm_q)):
            self.arm, keys = stored["arm"], stored["keys"]
        else:
            self.arm, keys = self._build(robot, frame_id, seed)
            store_arrays(name, arm=self.arm, keys=keys)
        self.tree = cKDTree(keys)

    def _build(self, robot, frame_id: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
        rng = np.random.default_rng(seed)
        lo, hi = robot.lower[robot.arm_q], robot.upper[robot.arm_q]
        margin = 0.02 * (hi - lo)
        arm = rng.uniform(lo + margin, hi - margin, size=(self.SIZE, len(robot.arm_q)))
        data = robot.model.createData()
        keys = np.zeros((self.SIZE, 7))
        q = robot.home.copy()
        for i, row in enumerate(arm):
            q[robot.arm_q] = row
            pin.forwardKinematics(robot.model, data, q)
            placement = pin.updateFramePlacement(robot.model, data, frame_id)
            keys[i] = self._key(placement.translation, placement.rotation)
        return arm, keys

    def _key(self, p, R):
        """(7,) the table's key of one pose: position (m), then the weighted quaternion."""
        quaternion = pin.Quaternion(R).coeffs()  # x, y, z, w; of the two signs, the one with w >= 0
        if quaternion[3] < 0:
            quaternion = -quaternion
        return np.concatenate([p, self.ROTATION_WEIGHT * quaternion])

    def keys(self, R: np.ndarray, p: np.ndarray) -> np.ndarray:
        """(N, 7) the keys of N poses, (N, 3, 3) rotations and (N, 3) positions, as :meth:`_key`
        makes one (vectorised: SciPy's Rotation gives the same x, y, z, w quaternions, to 3e-16;
        for one pose it costs 58 us against 3.4 for :meth:`_key`, which every IK solve calls twice)."""
        from scipy.spatial.transform import Rotation

        quaternions = Rotation.from_matrix(R).as_quat()
        quaternions *= np.where(quaternions[:, 3:] < 0, -1.0, 1.0)
        return np.concatenate([p, self.ROTATION_WEIGHT * quaternions], axis=1)

    def nearest_rows(self, p, R, k: int) -> np.ndarray:
        """(k,) rows of the table whose poses are nearest (p, R), nearest first."""
        return np.atleast_1d(self.tree.query(self._key(p, R), k=k, eps=0.5)[1])


_tables: dict[tuple[str, int], _SeedTable] = {}


def _seed_table(robot, frame_id: int) -> _SeedTable:
    """The seed table of a robot's frame, keyed on the robot's content (its file and URDFs), not its name."""
    key = (robot.digest, frame_id)
    if key not in _tables:
        _tables[key] = _SeedTable(robot, frame_id)
    return _tables[key]


def _as_slice(index: np.ndarray):
    index = np.asarray(index)
    if index.size and np.array_equal(index, np.arange(index[0], index[0] + index.size)):
        return slice(int(index[0]), int(index[0]) + index.size)
    return index


class _Best:
    """The best attempt of a solve so far; a converged one the caller's ``accept`` refuses is kept
    aside (the answer, marked rejected, when no accepted one comes)."""

    def __init__(self, accept):
        self.accept, self.q, self.err, self.refused = accept, None, None, None

    def offer(self, q: np.ndarray, err: np.ndarray, converged: bool) -> bool:
        """Record an attempt; True when it is converged and accepted (the solve is done)."""
        if converged and self.accept is not None and not self.accept(q):
            self.refused = (q, err)
            return False
        if self.err is None or err @ err < self.err @ self.err or converged:
            self.q, self.err = q, err
        return converged

    def result(self, robot, iterations, restarts, start, backend, tolerance, frame, deadline) -> IKResult:
        if self.err is not None:
            result = _result(robot, self.q, self.err, iterations, restarts, start, backend, tolerance, frame, deadline)
            if result.converged or self.refused is None:
                return result
        q, err = self.refused  # every converged configuration was refused: say so, with one of them
        result = _result(robot, q, err, iterations, restarts, start, backend, tolerance, frame, deadline)
        return replace(result, converged=False, reason=REASON_REJECTED)


def _result(robot, q, err, iterations, restarts, start, backend, tolerance, frame, deadline) -> IKResult:
    pos_err, rot_err = math.sqrt(float(err[:3] @ err[:3])), math.sqrt(float(err[3:] @ err[3:]))
    inside = robot.in_limits(q)
    converged = bool(math.hypot(pos_err, rot_err) <= tolerance and inside)
    reason = None
    if not converged:
        if not inside:
            reason = REASON_LIMITS
        elif pos_err > 0.05:  # far off after every restart: outside the workspace
            reason = REASON_UNREACHABLE
        else:
            timed_out = deadline is not None and time.perf_counter() > deadline
            reason = REASON_TIME if timed_out else (REASON_RESTARTS if restarts else REASON_ITERATIONS)
    return IKResult(
        q, converged, pos_err, rot_err, iterations, time.perf_counter() - start, backend, restarts, reason, frame
    )


@dataclass
class MinkIK:
    """mink's QP differential IK on the MuJoCo model of the robot, hand joints frozen."""

    robot: object
    frame: str
    dt: float = 0.05
    max_step: float = 0.5  # rad per iteration for every arm joint
    damping: float = 1e-6  # DAQP fails on 7-DoF arms with mink's default 1e-12
    first_iterations: int = 60
    restart_iterations: int = 30

    def __post_init__(self):
        import mink

        from robots.model import qpos_indices

        mujoco = import_mujoco()

        model, self.addresses, prefix = self.robot.mujoco()
        self.mj = model
        self.body = (
            prefix + self.frame
            if prefix and mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, self.frame) < 0
            else self.frame
        )
        if mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, self.body) < 0:
            raise InputError(f"mink backend: frame {self.frame!r} is not a body of the MuJoCo model")
        self.configuration = mink.Configuration(model)
        self.task = mink.FrameTask(self.body, "body", position_cost=1.0, orientation_cost=1.0, lm_damping=1e-6)
        joint_names = list(self.robot.spec.arm_joints)
        mj_names = {
            addr: mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j)
            for j in range(model.njnt)
            for addr in [int(model.jnt_qposadr[j])]
        }
        velocity = {mj_names[self.addresses[n]]: self.max_step / self.dt for n in joint_names}
        self.limits = [mink.ConfigurationLimit(model, gain=0.5), mink.VelocityLimit(model, velocity)]
        hand_dofs = [
            int(model.jnt_dofadr[j]) for j in range(model.njnt) if mj_names[int(model.jnt_qposadr[j])] not in velocity
        ]
        self.constraints = [mink.DofFreezingTask(model, hand_dofs)] if hand_dofs else []
        self.qpos_of, self.q_of = qpos_indices(self.robot, self.addresses)
        self.arm_q = self.robot.arm_q
        self._check = PinocchioIK(self.robot, self.robot.frame_id(self.frame))

    def _to_mj(self, q):
        qpos = self.mj.qpos0.copy()
        qpos[self.qpos_of] = q[self.q_of]
        return qpos

    def _to_pin(self, qpos, like):
        q = like.copy()
        q[self.q_of] = qpos[self.qpos_of]
        return q

    def solve(self, goal, seed, tolerance, max_restarts, time_budget, rng, accept=None) -> IKResult:
        import mink

        start = time.perf_counter()
        deadline = None if time_budget is None else start + time_budget
        self.task.set_target(mink.SE3.from_rotation_and_translation(mink.SO3.from_matrix(goal.rotation), goal.translation))
        lo, hi = self.robot.lower[self.arm_q], self.robot.upper[self.arm_q]
        best = _Best(accept)
        q, total, restarts = seed.copy(), 0, 0
        iterations = self.first_iterations
        while True:
            self.configuration.update(self._to_mj(q))
            err = self.task.compute_error(self.configuration)
            for _ in range(iterations):
                if err @ err <= tolerance * tolerance or (deadline is not None and time.perf_counter() > deadline):
                    break
                try:
                    v = mink.solve_ik(
                        self.configuration,
                        [self.task],
                        self.dt,
                        "daqp",
                        damping=self.damping,
                        limits=self.limits,
                        constraints=self.constraints,
                    )
                except mink.NoSolutionFound:
                    break
                self.configuration.integrate_inplace(v, self.dt)
                err = self.task.compute_error(self.configuration)
                total += 1
            q = self._to_pin(self.configuration.q, seed)
            q[self.arm_q] = np.clip(q[self.arm_q], lo, hi)
            err = self._check._error(q, goal)
            ok = best.offer(q, err, bool(err @ err <= tolerance * tolerance))
            timed_out = deadline is not None and time.perf_counter() > deadline
            if ok or timed_out or restarts >= max_restarts:
                break
            restarts += 1
            rng = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
            q = seed.copy()
            q[self.arm_q] = rng.uniform(lo, hi)
            iterations = self.restart_iterations
        return best.result(self.robot, total, restarts, start, "mink", tolerance, self.frame, deadline)
