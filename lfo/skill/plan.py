"""Planning a grasp-then-manipulate skill on a robot: candidates, IK, waypoints.

For the chosen grasp type the strategy's candidates are tried in rank order; a candidate
is kept when the pre-grasp, the grasp and every manipulation waypoint have IK solutions
inside the joint limits (each seeded from the previous one, for continuity). Rejected
candidates keep the reason. Poses are of the robot's tool frame in the base frame (m);
quaternions are (w, x, y, z).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from grasp_map.strategy import STANDOFF, GraspCandidate, grasp_candidates
from lfo.skill.record import Skill
from lfo_base.errors import InputError
from lfo_base.poses import rotation_about

LIFT = 0.10  # m, along the detach direction
RETREAT = 0.10  # m, along the depart direction
WIPE_STROKE = 0.10  # m, either side
UP = np.array([0.0, 0.0, 1.0])
TASK_SKILLS = {  # the steps between GRASP and RELEASE; pour is a ROTATE about a horizontal axis
    "grasp": [],
    "pick": [Skill.PICK],
    "bring": [Skill.PICK, Skill.BRING],
    "place": [Skill.PICK, Skill.PLACE],
    "rotate": [Skill.PICK, Skill.ROTATE],
    "pour": [Skill.PICK, Skill.ROTATE],
    "wipe": [Skill.WIPE],
    "open": [Skill.OPEN],
    "release": [],
    "unknown": [Skill.PICK],
}


@dataclass
class Waypoint:
    name: str
    pose: pin.SE3  # the robot's tool frame in the base frame
    hand: str  # "open" | "closed"
    q: np.ndarray | None = None
    ik: object | None = None


@dataclass
class PlannedStep:
    skill: Skill
    params: dict
    waypoints: list[Waypoint]


@dataclass
class Plan:
    robot: str
    grasp_type: str
    task: str
    feasible: bool
    candidate: GraspCandidate | None
    rejected: list[dict]
    steps: list[PlannedStep]
    hand_open: dict[str, float]
    hand_closed: dict[str, float]
    flags: list[str] = field(default_factory=list)
    candidates_tried: int = 0
    approximated: str | None = None
    hand_efforts: dict[str, float] = field(default_factory=dict)


def _turned(pose: pin.SE3, axis: np.ndarray, centre: np.ndarray, angle: float) -> pin.SE3:
    """``pose`` turned by ``angle`` rad about the line through ``centre`` along ``axis`` (base frame)."""
    turn = pin.SE3(rotation_about(axis, angle), np.zeros(3))
    return pin.SE3(np.eye(3), centre) * turn * pin.SE3(np.eye(3), -centre) * pose


def _at(pose: pin.SE3, position) -> pin.SE3:
    """``pose``'s orientation at another position (m)."""
    return pin.SE3(pose.rotation, np.asarray(position, dtype=float))


def manipulation(
    task: str, candidate: GraspCandidate, obj_position: np.ndarray, destination: np.ndarray, base_position: np.ndarray
) -> list[PlannedStep]:
    """The steps after GRASP for ``task`` (LfO task names), ending with RELEASE; positions in m."""
    grasp, a = candidate.pose, candidate.approach
    p = grasp.translation
    toward = obj_position[:2] - base_position[:2]
    toward = np.append(toward / (np.linalg.norm(toward) or 1.0), 0.0)
    side = np.cross(UP, toward)
    offset = p - obj_position
    steps: list[PlannedStep] = []
    held = grasp
    for skill in TASK_SKILLS[task]:
        if skill is Skill.PICK:
            held = _at(grasp, p + LIFT * UP)
            steps.append(
                PlannedStep(
                    skill, {"detach_direction": UP.tolist(), "distance_m": LIFT}, [Waypoint("lift", held, "closed")]
                )
            )
        elif skill is Skill.BRING:
            held = _at(grasp, destination + offset + LIFT * UP)
            steps.append(PlannedStep(skill, {"destination_m": destination.tolist()}, [Waypoint("carry", held, "closed")]))
        elif skill is Skill.PLACE:
            above, held = _at(grasp, destination + offset + LIFT * UP), _at(grasp, destination + offset)
            steps.append(
                PlannedStep(
                    skill,
                    {"attach_direction": (-UP).tolist(), "destination_m": destination.tolist()},
                    [Waypoint("above destination", above, "closed"), Waypoint("lower", held, "closed")],
                )
            )
        elif skill is Skill.ROTATE:
            pour = task == "pour"
            axis = side if pour else UP
            centre = obj_position + LIFT * UP
            angles = (math.radians(45), math.radians(90))
            name = "pour" if pour else "rotate"
            wps = [
                Waypoint(f"{name} {math.degrees(angle):.0f} deg", _turned(held, axis, centre, angle), "closed")
                for angle in angles
            ]
            params = {
                "rotation_axis": axis.tolist(),
                "rotation_center_m": centre.tolist(),
                "angle_rad": angles[-1],
                "pour": pour,
            }
            steps.append(PlannedStep(skill, params, wps))
            held = wps[-1].pose
            if pour:  # upright again before letting go
                held = _at(grasp, p + LIFT * UP)
                wps.append(Waypoint("upright", held, "closed"))
        elif skill is Skill.WIPE:
            wps = [
                Waypoint("wipe +", _at(grasp, p + WIPE_STROKE * side), "closed"),
                Waypoint("wipe -", _at(grasp, p - WIPE_STROKE * side), "closed"),
                Waypoint("wipe end", grasp, "closed"),
            ]
            steps.append(PlannedStep(skill, {"stroke_direction": side.tolist(), "stroke_m": WIPE_STROKE}, wps))
        elif skill is Skill.OPEN:
            held = _at(grasp, p - LIFT * a)
            steps.append(
                PlannedStep(skill, {"detach_direction": (-a).tolist(), "distance_m": LIFT}, [Waypoint("pull", held, "closed")])
            )
    depart = -(held.rotation @ grasp.rotation.T @ a)  # back the way the hand came, turned with the hand
    steps.append(
        PlannedStep(
            Skill.RELEASE,
            {"depart_direction": depart.tolist(), "distance_m": RETREAT},
            [
                Waypoint("open hand", held, "open"),
                Waypoint("retreat", _at(held, held.translation + RETREAT * depart), "open"),
            ],
        )
    )
    return steps


def plan_skill(
    robot,
    hand_map,
    obj,
    scene,
    grasp_type: str,
    task: str,
    *,
    backend: str = "pinocchio",
    max_candidates: int = 16,
) -> Plan:
    """Plan GRASP + the task's manipulation + RELEASE for ``obj`` placed as in ``scene``."""
    from robots.ik import solve

    frame = hand_map.frame
    if frame is None or frame.link != robot.spec.tool_frame:
        raise InputError(
            f"grasp map {hand_map.source}: its hand frame is not robot {robot.name!r}'s tool frame "
            f"{robot.spec.tool_frame!r} (load it with grasp_map.hand_map.hand_map_for)"
        )
    if task not in TASK_SKILLS:
        raise InputError(f"unknown task {task!r} (known: {', '.join(TASK_SKILLS)})")
    grasp = hand_map[grasp_type]
    base = np.zeros(3)
    candidates = grasp_candidates(obj, grasp, frame, scene.pose, base_position=base, table_height=scene.table_height)
    hand_open = {j: grasp.pregrasp[j] for j in robot.spec.hand_joints if j in grasp.pregrasp}
    span = next((c.span for c in candidates), 0.05)
    closed = grasp.closed(span)
    hand_closed = {j: closed[j] for j in robot.spec.hand_joints if j in closed}
    efforts = {j: grasp.efforts[j] for j in robot.spec.hand_joints if j in grasp.efforts}
    flags = [] if task != "unknown" else ["unknown verb: grasp and a plain lift"]
    if grasp.approximated:
        flags.append(f"approximated by this hand: {grasp.approximated}")
    rejected: list[dict] = []
    destination = scene.destination_or_default()
    tried = 0

    def outcome(chosen, steps) -> Plan:  # feasible when a candidate was chosen
        return Plan(
            robot.name,
            grasp_type,
            task,
            feasible=chosen is not None,
            candidate=chosen,
            rejected=rejected,
            steps=steps,
            hand_open=hand_open,
            hand_closed=hand_closed,
            flags=flags,
            candidates_tried=tried,
            approximated=grasp.approximated,
            hand_efforts=efforts,
        )

    for candidate in candidates:
        if candidate.rejected:
            rejected.append({"rank": candidate.rank, "candidate": candidate.label, "reason": candidate.rejected})
            continue
        if tried >= max_candidates:
            break
        tried += 1
        closed = grasp.closed(candidate.span)
        hand_closed = {j: closed[j] for j in robot.spec.hand_joints if j in closed}
        grasp_wps = [
            Waypoint("pre-grasp", candidate.pregrasp, "open"),
            Waypoint("grasp", candidate.pose, "closed"),
        ]
        steps = [
            PlannedStep(Skill.GRASP, {"approach_direction": candidate.approach.tolist(), "standoff_m": STANDOFF}, grasp_wps)
        ]
        steps += manipulation(task, candidate, scene.pose.translation, destination, base)
        seed, failure = robot.home, None
        for step in steps:
            for wp in step.waypoints:
                hand = hand_closed if wp.hand == "closed" and wp.name != "pre-grasp" else hand_open
                result = solve(
                    robot,
                    wp.pose,
                    seed_q=seed,
                    hand=hand,
                    backend=backend,
                    rng=candidate.rank,
                )
                wp.q, wp.ik = result.q, result
                if not result.converged:
                    failure = (
                        f"IK for {wp.name!r} not reached ({result.reason}; error {result.position_error:.3g} m, "
                        f"{result.rotation_error:.3g} rad)"
                    )
                    break
                seed = result.q
            if failure:
                break
        if failure is None:
            return outcome(candidate, steps)
        rejected.append({"rank": candidate.rank, "candidate": candidate.label, "reason": failure})
    flags.append("no feasible grasp candidate")
    return outcome(None, [])
