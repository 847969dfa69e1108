"""``lfo robots list|show`` and ``lfo ik``: the sample manipulators and inverse kinematics."""

from __future__ import annotations

import sys

from lfo.cli.output import emit_json, table
from lfo.cli.values import integer, positive

EXIT_UNREACHABLE = 4


def register(commands) -> None:
    p = commands.add_parser("robots", help="the sample robots (list, show NAME)")
    sub = p.add_subparsers(dest="robots_command", metavar="ACTION", required=True)
    q = sub.add_parser("list", help="list the robots")
    q.add_argument("--json", action="store_true")
    q.set_defaults(run=run_list)
    q = sub.add_parser("show", help="joints, limits, frames and home posture of a robot")
    q.add_argument("name", help="robot name or YAML file")
    q.add_argument("--json", action="store_true")
    q.set_defaults(run=run_show)

    from robots import IK_BACKENDS, IK_RESTARTS

    p = commands.add_parser(
        "ik",
        help="inverse kinematics for a target pose (exit 4 if not reached)",
        description="Target: position in metres and a unit quaternion in the order "
        "w, x, y, z, in the robot base frame.",
    )
    p.add_argument("--robot", required=True)
    p.add_argument(
        "--target",
        required=True,
        metavar='"x y z qw qx qy qz"',
        help="pose of the frame in the robot base frame: position (m), quaternion (w, x, y, z)",
    )
    p.add_argument("--frame", help="frame to place (default: the robot's tool frame)")
    p.add_argument("--backend", choices=IK_BACKENDS, default="pinocchio", help="IK solver (default pinocchio)")
    p.add_argument("--seed-q", metavar='"q1 q2 ..."', help="seed configuration, all model.nq values (default: home)")
    p.add_argument("--hand", metavar="J=V,...", help="hand joints held during the solve")
    p.add_argument(
        "--restarts",
        type=integer(0),
        default=IK_RESTARTS,
        help=f"restarts after the first attempt (default {IK_RESTARTS}); the same inputs give the same answer",
    )
    p.add_argument(
        "--budget", type=positive, help="also stop after this many seconds (wall clock: results then depend on speed)"
    )
    p.add_argument(
        "--no-collision", action="store_true", help="take self-colliding solutions too (default: refused)"
    )
    p.add_argument("--json", action="store_true")
    p.set_defaults(run=run_ik)


def _numbers(text: str, what: str, count: int | None = None) -> list[float]:
    import math

    from lfo_base.errors import InputError

    try:
        values = [float(v) for v in text.replace(",", " ").split()]
    except ValueError:
        raise InputError(f"{what}: {text!r} is not a list of numbers") from None
    if count is not None and len(values) != count:
        raise InputError(f"{what}: expected {count} numbers, got {len(values)}")
    if not all(math.isfinite(v) for v in values):
        raise InputError(f"{what}: values must be finite (no NaN or inf)")
    return values


def run_list(args) -> int:
    from robots.model import load_spec, robot_names

    specs = [load_spec(n) for n in robot_names()]
    if args.json:
        emit_json(
            [
                {
                    "name": s.name,
                    "description": s.description,
                    "arm_joints": len(s.arm_joints),
                    "hand_joints": len(s.hand_joints),
                    "tool_frame": s.tool_frame,
                    "hand": None if s.hand is None else str(s.hand),
                }
                for s in specs
            ]
        )
        return 0
    print(
        table(
            ((s.name, len(s.arm_joints), len(s.hand_joints), s.tool_frame, s.description) for s in specs),
            ("robot", "arm DoF", "hand DoF", "tool frame", "description"),
        )
    )
    return 0


def run_show(args) -> int:
    from robots.model import load_robot

    robot = load_robot(args.name)
    spec = robot.spec
    frames = sorted({f.name for f in robot.model.frames if f.name != "universe"})
    tool = robot.fk(robot.home)
    R, p = tool.rotation, tool.translation
    info = {
        "name": spec.name,
        "description": spec.description,
        "model": spec.model,
        "nq": robot.model.nq,
        "tool_frame": spec.tool_frame,
        "hand": None if spec.hand is None else str(spec.hand),
        "file": None if spec.file is None else str(spec.file),
        "joints": robot.joint_table(),
        "home_tool_pose": {"position_m": p.tolist(), "rotation": R.tolist()},
        "frames": frames,
    }
    if spec.attach is not None:
        info["attach"] = {
            "model": spec.attach.model,
            "parent_frame": spec.attach.parent_frame,
            "position_m": spec.attach.mount.translation.tolist(),
            "rotation": spec.attach.mount.rotation.tolist(),
        }
    if args.json:
        emit_json(info)
        return 0
    print(
        f"{spec.name}: {spec.description} ({spec.model}"
        + (f" + {spec.attach.model} on {spec.attach.parent_frame}" if spec.attach else "")
        + ")"
    )
    print(
        table(
            ((r["joint"], r["role"], r["lower"], r["upper"], r["home"]) for r in info["joints"]),
            ("joint", "role", "lower", "upper", "home"),
            floatfmt=".4f",
        )
    )
    print(f"tool frame {spec.tool_frame} at home: position {[round(float(v), 4) for v in p]} m")
    print(f"{len(frames)} frames: {', '.join(frames)}")
    return 0


def run_ik(args) -> int:
    import numpy as np

    from lfo_base.poses import parse_pose
    from robots.collision import CollisionWorld
    from robots.ik import solve
    from robots.model import load_robot

    robot = load_robot(args.robot)
    values = _numbers(args.target, "--target", 7)
    seed = None
    if args.seed_q:
        seed = np.asarray(_numbers(args.seed_q, "--seed-q", robot.model.nq))
    hand = None
    if args.hand:
        from lfo.cli.affordance import parse_values

        hand = parse_values([args.hand], "--hand")

    def warn(message):
        print(f"lfo: warning: {message}", file=sys.stderr)

    target = parse_pose(values, "--target", warn=warn)
    world = None if args.no_collision else CollisionWorld(robot)
    result = solve(
        robot,
        target,
        frame=args.frame,
        seed_q=seed,
        hand=hand,
        backend=args.backend,
        max_restarts=args.restarts,
        time_budget=args.budget,
        accept=None if world is None else (lambda q: world.check(q).distance >= 0),
    )
    clearance = None if world is None else world.check(result.q)
    if args.json:
        emit_json(
            {
                "robot": robot.name,
                "target": {"position_m": values[:3], "quaternion_wxyz": values[3:]},
                **result.to_dict(),
                "joint_names": robot.joint_names,
                "self_clearance_m": None if clearance is None else round(clearance.distance, 6),
                "self_collisions": [] if clearance is None else [str(c) for c in clearance.below(0.0)],
            }
        )
    else:
        status = "converged" if result.converged else f"NOT converged ({result.reason})"
        print(
            f"{robot.name} {result.frame}: {status} with {result.backend} in {result.seconds * 1e3:.2f} ms, "
            f"{result.iterations} iterations, {result.restarts} restarts; error {result.position_error:.2e} m, "
            f"{result.rotation_error:.2e} rad"
        )
        if clearance is not None:
            hits = clearance.describe()
            print(f"self-collision: {'none' if not hits else hits}; clearance {clearance.distance * 1e3:.1f} mm (2 cm margin)")
        names = [robot.model.names[j] for j in range(1, robot.model.njoints)]
        print(
            table(
                ((n, result.q[robot.model.idx_qs[j + 1]]) for j, n in enumerate(names)), ("joint", "q"), floatfmt=".5f"
            )
        )
    return 0 if result.converged else EXIT_UNREACHABLE
