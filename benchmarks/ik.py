"""IK against the peers, under the TRAC-IK protocol.

    .venv/bin/python benchmarks/ik.py [--n 10000] [--robots panda,ur5] [--budget 0.005]

N reachable targets: forward kinematics of uniformly random in-limit arm configurations
(hand joints at home). Every solve is seeded from the home posture and has a time budget
(5 ms). Success: pose error norm (log6) <= 1e-5 with the configuration inside the joint
limits; the table also gives the 1 mm / 1 degree criterion. Times include failures.

Solvers, all in this process: lfo's two backends (robots.ik: Pinocchio Levenberg-Marquardt,
and mink with its limits); lfo's batch API (robots.batch_ik: all N targets in one call,
seeded from the seed table, no time budget; its time is the call's over N, so it has no
median or p95); the Pinocchio backend with a self-collision check of every converged
configuration (lfo-collision: a check costs about 15 us on the Panda and 0.2 ms on the
UR5 + Allegro, but a random target whose every solution collides uses the whole budget, and
its success column counts the pose alone); and the peers with their default settings (task costs, gains,
damping) in the loop their documentation shows, given the same random restarts:
pink (pin-pink, QP on Pinocchio, DAQP) and plain mink (QP on MuJoCo, DAQP, its
ConfigurationLimit only). Ratios are mean times against the fastest peer.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

ROBOTS = {"panda": ("panda", None), "ur5": ("ur5_allegro", "tool0")}


def targets(robot, frame_id, n, seed):
    import pinocchio as pin

    rng = np.random.default_rng(seed)
    data = robot.model.createData()
    out = []
    for _ in range(n):
        q = robot.home.copy()
        q[robot.arm_q] = rng.uniform(robot.lower[robot.arm_q], robot.upper[robot.arm_q])
        pin.forwardKinematics(robot.model, data, q)
        out.append(pin.updateFramePlacement(robot.model, data, frame_id).copy())
    return out


def pose_error(robot, frame_id, q, target):
    import pinocchio as pin

    data = robot.model.createData()
    pin.forwardKinematics(robot.model, data, q)
    err = pin.log6(pin.updateFramePlacement(robot.model, data, frame_id).actInv(target)).vector
    return err


def lfo_solver(backend):
    from robots.ik import solve

    def run(robot, frame, target, budget, rng):
        # The protocol's wall-clock budget, with restarts uncapped (lfo's default caps them instead).
        result = solve(robot, target, frame=frame, backend=backend, time_budget=budget, max_restarts=10**9, rng=rng)
        return result.q

    return run


def lfo_collision_solver():
    from robots.collision import CollisionWorld
    from robots.ik import solve

    worlds = {}

    def run(robot, frame, target, budget, rng):
        # As lfo_solver, with every converged configuration checked for self-collision (coal, the
        # SRDF's disabled pairs) and refused when two links overlap: what the planner's check costs.
        world = worlds.setdefault(robot.name, CollisionWorld(robot, []))
        accept = lambda q: world.check(q).distance >= 0  # noqa: E731
        result = solve(robot, target, frame=frame, time_budget=budget, max_restarts=10**9, rng=rng, accept=accept)
        return result.q

    return run


def measure_batch(robot, frame, frame_id, goals, seed):
    """The batch API on every target at once: per-target time is the whole call over N."""
    from robots.batch_ik import solve_batch

    solve_batch(robot, goals[:16], frame=frame, rng=seed)  # warm: chain, seed table
    start = time.perf_counter()
    result = solve_batch(robot, goals, frame=frame, rng=seed)
    per_target = (time.perf_counter() - start) / len(goals) * 1e3
    return {**success(robot, frame_id, result.q, goals), "mean_ms": per_target, "median_ms": float("nan"), "p95_ms": float("nan")}


def success(robot, frame_id, qs, goals) -> dict:
    """The protocol's success rates of configurations ``qs`` for ``goals``: pose error <= 1e-5,
    and within 1 mm and 1 degree, both inside the joint limits."""
    strict, loose = [], []
    for q, target in zip(qs, goals, strict=True):
        err = pose_error(robot, frame_id, q, target)
        inside = robot.in_limits(q)
        strict.append(inside and np.linalg.norm(err) <= 1e-5)
        loose.append(inside and np.linalg.norm(err[:3]) <= 1e-3 and np.linalg.norm(err[3:]) <= np.radians(1.0))
    return {"success": float(np.mean(strict)), "success_1mm_1deg": float(np.mean(loose))}


def pink_solver():
    import pink
    from pink.tasks import FrameTask

    def run(robot, frame, target, budget, rng):
        frame = frame or robot.spec.tool_frame
        task = FrameTask(frame, position_cost=1.0, orientation_cost=1.0)
        task.set_target(target)
        deadline = time.perf_counter() + budget
        q = robot.home.copy()
        best, best_cost = q, np.inf
        while time.perf_counter() < deadline:
            configuration = pink.Configuration(robot.model, robot.model.createData(), q)
            for _ in range(100):
                err = task.compute_error(configuration)
                if err @ err <= 1e-10 or time.perf_counter() > deadline:
                    break
                try:
                    v = pink.solve_ik(configuration, [task], 0.1, solver="daqp")
                except Exception:
                    break
                configuration.integrate_inplace(v, 0.1)
            q = configuration.q
            cost = float(task.compute_error(configuration) @ task.compute_error(configuration))
            if cost < best_cost:
                best, best_cost = q.copy(), cost
            if cost <= 1e-10:
                break
            q = robot.home.copy()
            q[robot.arm_q] = rng.uniform(robot.lower[robot.arm_q], robot.upper[robot.arm_q])
        return best

    return run


def mink_solver():
    import mink
    import mujoco

    cache = {}

    def run(robot, frame, target, budget, rng):
        frame = frame or robot.spec.tool_frame
        if robot.name not in cache:
            model, addresses, prefix = robot.mujoco()
            body = frame if mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, frame) >= 0 else prefix + frame
            qpos_of = np.array([addresses[robot.model.names[j]] for j in range(1, robot.model.njoints)])
            q_of = np.array([robot.model.idx_qs[j] for j in range(1, robot.model.njoints)])
            cache[robot.name] = (model, body, qpos_of, q_of, [mink.ConfigurationLimit(model)])
        model, body, qpos_of, q_of, limits = cache[robot.name]
        task = mink.FrameTask(body, "body", position_cost=1.0, orientation_cost=1.0)
        task.set_target(
            mink.SE3.from_rotation_and_translation(mink.SO3.from_matrix(target.rotation), target.translation)
        )
        configuration = mink.Configuration(model)
        deadline = time.perf_counter() + budget
        q = robot.home.copy()
        best, best_cost = q, np.inf
        while time.perf_counter() < deadline:
            qpos = model.qpos0.copy()
            qpos[qpos_of] = q[q_of]
            configuration.update(qpos)
            for _ in range(100):
                err = task.compute_error(configuration)
                if err @ err <= 1e-10 or time.perf_counter() > deadline:
                    break
                try:
                    v = mink.solve_ik(configuration, [task], 0.1, "daqp", limits=limits)
                except Exception:
                    break
                configuration.integrate_inplace(v, 0.1)
            out = robot.home.copy()
            out[q_of] = configuration.q[qpos_of]
            err = task.compute_error(configuration)
            cost = float(err @ err)
            if cost < best_cost:
                best, best_cost = out, cost
            if cost <= 1e-10:
                break
            q = robot.home.copy()
            q[robot.arm_q] = rng.uniform(robot.lower[robot.arm_q], robot.upper[robot.arm_q])
        return best

    return run


def measure(robot, frame, frame_id, goals, solver, budget, seed):
    rng = np.random.default_rng(seed)
    times, qs = [], []
    for target in goals:
        start = time.perf_counter()
        qs.append(solver(robot, frame, target, budget, rng))
        times.append(time.perf_counter() - start)
    t = np.asarray(times) * 1e3
    return {
        **success(robot, frame_id, qs, goals),
        "mean_ms": float(t.mean()),
        "median_ms": float(np.median(t)),
        "p95_ms": float(np.percentile(t, 95)),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=10000, help="targets per robot (default 10000)")
    parser.add_argument("--robots", default="panda,ur5")
    parser.add_argument("--budget", type=float, default=0.005, help="seconds per solve (default 0.005)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--solvers", default="lfo-pinocchio,lfo-batch,lfo-collision,lfo-mink,pink,mink")
    args = parser.parse_args()

    from robots.model import load_robot

    solvers = {
        "lfo-pinocchio": lfo_solver("pinocchio"),
        "lfo-mink": lfo_solver("mink"),
        "lfo-collision": lfo_collision_solver(),
        "pink": pink_solver(),
        "mink": mink_solver(),
    }
    peers = ("pink", "mink")
    for short in args.robots.split(","):
        name, frame = ROBOTS[short]
        robot = load_robot(name)
        frame_id = robot.frame_id(frame)
        goals = targets(robot, frame_id, args.n, args.seed)
        lfo_solver("pinocchio")(robot, frame, goals[0], args.budget, np.random.default_rng(0))  # build seed tables
        rows = {
            s: measure_batch(robot, frame, frame_id, goals, args.seed)
            if s == "lfo-batch"
            else measure(robot, frame, frame_id, goals, solvers[s], args.budget, args.seed)
            for s in args.solvers.split(",")
        }
        fastest = min((rows[p]["mean_ms"] for p in peers if p in rows), default=None)
        print(
            f"\n{short} ({name}, frame {robot.model.frames[frame_id].name}), {args.n} targets, "
            f"{args.budget * 1e3:.0f} ms budget, seeded from home"
        )
        print(
            f"{'solver':14s} {'success':>8s} {'1mm/1deg':>9s} {'mean ms':>8s} {'median':>7s} {'p95':>7s} {'vs best peer':>12s}"
        )
        for s, r in rows.items():
            ratio = f"{fastest / r['mean_ms']:.2f}x" if fastest else "-"
            print(
                f"{s:14s} {r['success'] * 100:7.2f}% {r['success_1mm_1deg'] * 100:8.2f}% {r['mean_ms']:8.3f} "
                f"{r['median_ms']:7.3f} {r['p95_ms']:7.3f} {ratio:>12s}"
            )


if __name__ == "__main__":
    main()
