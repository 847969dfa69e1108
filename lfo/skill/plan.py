"""Planning a grasp-then-manipulate skill on a robot: candidates, IK, waypoints.

For the chosen grasp type the strategy's candidates are tried in rank order; a candidate
is kept when the pre-grasp, the grasp and every manipulation waypoint have IK solutions
inside the joint limits (each seeded from the previous one, for continuity). Rejected
candidates keep the reason. Poses are of the robot's tool frame in the base frame (m);
quaternions are (w, x, y, z).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from functools import partial

import numpy as np
import pinocchio as pin

from grasp_map.grip_pose import hand_grip_axes
from grasp_map.strategy import STANDOFF, GraspCandidate, grasp_candidates
from lfo.skill.paths import Stop, colliding_links, follow, joints_between, path_clearance, poses_between
from lfo.skill.record import Skill
from lfo.skill.world import CLEAR, TABLE, SkillWorld, object_primitives
from lfo_base.errors import InputError
from lfo_base.poses import rotation_about

# m: how far a PICK raises the object along the detach direction. The physics check asks for
# 8 cm (lfo.skill.simulate.LIFT); the rest is margin for a grip that creeps, as held objects do
# under MuJoCo's default friction solver (pyramidal cones, impratio 1): README, "Solver sensitivity".
LIFT = 0.15
BACK_OFF = (0.0, 0.0025, 0.005, 0.0075, 0.01, 0.015, 0.02)  # m: how far a pinch may hold the object nearer the fingertips
RAISE = (0.005, 0.01, 0.015, 0.02, 0.025, 0.03)  # m: how far a side wrap may slide up a standing object
TOP_MARGIN = 0.005  # m: a raised wrap keeps the palm centre this far below the object's top
PROBE_RESTARTS = 4  # IK restarts for a look at the open hand at a grasp pose (unreached: no pruning)
PHYSICS_TRIES = 4  # candidates simulated at most before a plan gives up
GRASPING = ("approach", "grasp")  # the GRASP step's waypoints after the pre-grasp: a pinch backed off or a wrap raised is tried when one fails
MISSED = 0.005  # m: a hand closed to its command whose contact links all stay further from the object misses it
STAGES = ("in physics", "closing the hand", "opening the hand", "moving to")  # a rejection's stage: the first got furthest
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


@dataclass(frozen=True)
class Goal:
    """One clause to carry out after the grasp: its LfO task and, for bring, place and pour,
    where the object goes (m, base frame; None: the scene's destination or default spot)."""

    task: str
    destination: np.ndarray | None = None


ENDS_HOLD = ("place", "release")  # tasks after which the hand no longer holds the object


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
    path: list[np.ndarray] = field(default_factory=list)  # every configuration the step passes, in order
    times: np.ndarray | None = None  # s from the step's start, one per configuration of the path
    velocities: np.ndarray | None = None  # (len(path), nq)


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
    clearance: float | None = None  # m: the smallest clearance along the chosen plan's paths
    simulation: object | None = None  # lfo.skill.simulate.Simulation of the chosen plan
    carry_aimed_m: float | None = None  # m: how far from where it stood the carry was aimed for the object (see _verify)


def _turned(pose: pin.SE3, axis: np.ndarray, centre: np.ndarray, angle: float) -> pin.SE3:
    """``pose`` turned by ``angle`` rad about the line through ``centre`` along ``axis`` (base frame)."""
    turn = pin.SE3(rotation_about(axis, angle), np.zeros(3))
    return pin.SE3(np.eye(3), centre) * turn * pin.SE3(np.eye(3), -centre) * pose


def _at(pose: pin.SE3, position) -> pin.SE3:
    """``pose``'s orientation at another position (m)."""
    return pin.SE3(pose.rotation, np.asarray(position, dtype=float))


def manipulation(
    goals: list[Goal], candidate: GraspCandidate, obj_position: np.ndarray, destination: np.ndarray, base_position: np.ndarray
) -> list[PlannedStep]:
    """The steps after GRASP for the ``goals`` in order (one PICK at most), ending with RELEASE;
    ``destination`` stands in where a goal names none (m)."""
    grasp, a = candidate.pose, candidate.approach
    p = grasp.translation
    toward = obj_position[:2] - base_position[:2]
    toward = np.append(toward / (np.linalg.norm(toward) or 1.0), 0.0)
    side = np.cross(UP, toward)
    offset = p - obj_position  # the hand's position relative to the object's frame, while upright
    steps: list[PlannedStep] = []
    held = grasp
    for goal in goals:
        where = destination if goal.destination is None else np.asarray(goal.destination, dtype=float)
        for skill in TASK_SKILLS[goal.task]:
            if skill is Skill.PICK and any(s.skill is Skill.PICK for s in steps):
                continue  # already lifted
            held = _add_step(steps, skill, goal.task, held, grasp, a, p, offset, side, where)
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


def _add_step(steps, skill, task, held, grasp, a, p, offset, side, destination) -> pin.SE3:
    """Append ``skill``'s step from where the hand is (``held``); the hand's pose after it."""
    if skill is Skill.PICK:
        held = _at(grasp, p + LIFT * UP)
        steps.append(
            PlannedStep(skill, {"detach_direction": UP.tolist(), "distance_m": LIFT}, [Waypoint("lift", held, "closed")])
        )
    elif skill is Skill.BRING:
        held = _at(grasp, destination + offset + CLEAR * UP)
        steps.append(PlannedStep(skill, {"destination_m": destination.tolist()}, [Waypoint("carry", held, "closed")]))
    elif skill is Skill.PLACE:
        above, held = _at(grasp, destination + offset + CLEAR * UP), _at(grasp, destination + offset)
        steps.append(
            PlannedStep(
                skill,
                {"attach_direction": (-UP).tolist(), "destination_m": destination.tolist()},
                [Waypoint("above destination", above, "closed"), Waypoint("lower", held, "closed")],
            )
        )
    elif skill is Skill.ROTATE:
        held = _rotate(steps, task == "pour", held, grasp, offset, side)
    elif skill is Skill.WIPE:
        wps = [
            Waypoint("wipe +", _at(grasp, p + WIPE_STROKE * side), "closed"),
            Waypoint("wipe -", _at(grasp, p - WIPE_STROKE * side), "closed"),
            Waypoint("wipe end", grasp, "closed"),
        ]
        steps.append(PlannedStep(skill, {"stroke_direction": side.tolist(), "stroke_m": WIPE_STROKE}, wps))
        held = grasp
    elif skill is Skill.OPEN:
        held = _at(grasp, p - CLEAR * a)
        steps.append(
            PlannedStep(skill, {"detach_direction": (-a).tolist(), "distance_m": CLEAR}, [Waypoint("pull", held, "closed")])
        )
    return held


def _rotate(steps, pour: bool, held: pin.SE3, grasp: pin.SE3, offset: np.ndarray, side: np.ndarray) -> pin.SE3:
    """A ROTATE step about the held object's frame: upright 90 degrees about the vertical, or a pour
    (90 degrees about the horizontal ``side``, then upright again)."""
    axis = side if pour else UP
    upright = _at(grasp, held.translation)
    centre = held.translation - offset  # the object's frame, held upright
    angles = (math.radians(45), math.radians(90))
    name = "pour" if pour else "rotate"
    wps = [
        Waypoint(f"{name} {math.degrees(angle):.0f} deg", _turned(upright, axis, centre, angle), "closed")
        for angle in angles
    ]
    params = {"rotation_axis": axis.tolist(), "rotation_center_m": centre.tolist(), "angle_rad": angles[-1], "pour": pour}
    steps.append(PlannedStep(Skill.ROTATE, params, wps))
    if pour:  # upright again before letting go
        wps.append(Waypoint("upright", upright, "closed"))
        return upright
    return wps[-1].pose


def plan_skill(
    robot,
    hand_map,
    obj,
    scene,
    grasp_type: str,
    task: str | list[Goal],
    *,
    backend: str = "pinocchio",
    max_candidates: int = 16,
    physics: bool = True,
) -> Plan:
    """Plan GRASP + the manipulation of ``task`` (one LfO task, or the goals of an
    instruction's clauses in order) + RELEASE for ``obj`` placed as in ``scene``.

    A candidate is kept when every waypoint is reached, every motion is collision-free (see
    :func:`_execute`) and, with ``physics``, its execution in MuJoCo physics succeeds (see
    :mod:`lfo.skill.simulate`; at most :data:`PHYSICS_TRIES` candidates are simulated). The
    rejected ones keep their reason.
    """
    frame = hand_map.frame
    if frame is None or frame.link != robot.spec.tool_frame:
        raise InputError(
            f"grasp map {hand_map.source}: its hand frame is not robot {robot.name!r}'s tool frame "
            f"{robot.spec.tool_frame!r} (load it with grasp_map.hand_map.hand_map_for)"
        )
    goals = [Goal(task)] if isinstance(task, str) else list(task) or [Goal("grasp")]
    for goal in goals:
        if goal.task not in TASK_SKILLS:
            raise InputError(f"unknown task {goal.task!r} (known: {', '.join(TASK_SKILLS)})")
    task = goals[0].task
    grasp = hand_map[grasp_type]
    base = np.zeros(3)
    candidates = grasp_candidates(obj, grasp, frame, scene.pose, base_position=base, table_height=scene.table_height)
    hand_open = {j: grasp.pregrasp[j] for j in robot.spec.hand_joints if j in grasp.pregrasp}
    efforts = {j: grasp.efforts[j] for j in robot.spec.hand_joints if j in grasp.efforts}
    flags = [] if task != "unknown" else ["unknown verb: grasp and a plain lift"]
    if grasp.approximated:
        flags.append(f"approximated by this hand: {grasp.approximated}")
    world = SkillWorld(robot, hand_map, obj, scene)
    destination = scene.destination_or_default()
    plan = Plan(robot.name, grasp_type, task, False, None, [], [], hand_open, _closed(robot, grasp), flags)
    plan.approximated, plan.hand_efforts = grasp.approximated, efforts
    simulated = 0
    for candidate in candidates:
        if candidate.rejected:
            plan.rejected.append(_rejection(candidate.rank, candidate.label, Stop(candidate.rejected)))
            continue
        if plan.candidates_tried >= max_candidates:
            break
        plan.candidates_tried += 1
        hand_closed = plan.hand_closed
        # Where the open hand at the grasp reaches into the table, a pinch may hold the object
        # nearer the fingertips and a wrap around a standing object may slide up it; any other
        # wrap is refused there and then.
        if grasp.contact == "pads":
            trials = _pinch_backs(robot, world, candidate, hand_open, backend)
        else:
            trials = _wrap_raises(robot, world, candidate, hand_open, backend, frame, grasp, obj)
        if isinstance(trials, Stop):
            plan.rejected.append(_rejection(candidate.rank, candidate.label, trials))
            continue
        for trial in trials:
            steps = [_grasp_step(trial)] + manipulation(goals, trial, scene.pose.translation, destination, base)
            failure, where = _execute(world, candidate.rank, steps, hand_open, hand_closed, backend)
            if failure is None:
                _time(robot, steps)
                plan.clearance = world.last_clearance
                if physics:
                    carry = partial(_carried_from, goals, trial, destination, base)
                    steps, failure = _verify(plan, world, candidate.rank, steps, carry, hand_open, efforts, backend)
                    simulated += 1
            if failure is None:
                plan.feasible, plan.candidate, plan.steps, plan.hand_closed = True, trial, steps, hand_closed
                return plan
            if where not in GRASPING:
                break
        plan.rejected.append(_rejection(candidate.rank, trial.label, failure))
        if simulated >= PHYSICS_TRIES:
            break
    flags.append("no feasible grasp candidate")
    return plan


def refusal_kind(reason: str) -> str:
    """What a rejection's ``reason`` says keeps the pair from being planned: "too wide for the
    hand" (the grip's span and the hand's opening), "out of reach" (IK), "in the way" (the hand
    or the arm would overlap the table, the object or itself, on the way or at the grasp), "no
    smooth path" (IK lost a straight motion, or a joint would jump), "cannot hold its weight"
    (in physics, and the grasp's contacts could not hold the object's weight still at the grip
    the hand made, whatever the dynamics: :func:`lfo.skill.simulate.weight_grip`), "not held in
    physics" (any other failure there), "fingers miss it" (closed to the map's command, they stop
    short of the object), "no grip" (the object has none for the grasp type), else "other"."""
    from lfo.skill.simulate import WEIGHT_NOTES

    if reason.startswith("in physics"):
        return "cannot hold its weight" if any(note in reason for note in WEIGHT_NOTES) else "not held in physics"
    if "close without reaching the object" in reason:
        return "fingers miss it"
    if reason.startswith("object span"):
        return "too wide for the hand"
    if reason.startswith("IK for"):
        return "out of reach"
    if reason == "no grasp candidate":
        return "no grip"
    if any(word in reason for word in ("overlap", "into the table", "below the table", "below the object's support")):
        return "in the way"
    if "IK lost the path" in reason or "a joint jumps" in reason:
        return "no smooth path"
    return "other"


def furthest_reason(rejected: list[dict]) -> str:
    """Why the candidate that got furthest (into physics, past closing the hand, along the motions
    to the latest waypoint) was rejected; the best-ranked one among equals; "no grasp candidate"."""
    if not rejected:
        return "no grasp candidate"

    def progress(entry: dict) -> tuple:
        reason = entry["reason"]
        stage = next((len(STAGES) - i for i, start in enumerate(STAGES) if reason.startswith(start)), 0)
        return (stage, entry.get("q") is not None)

    return max(rejected, key=progress)["reason"]  # max keeps the first of equals: the best-ranked


def _hand_in_table(robot, world: SkillWorld, candidate: GraspCandidate, hand_open, backend):
    """(how far the open hand at the candidate's grasp pose reaches into the table in m, the
    configuration, the links and obstacles that overlap there), or None where the probe's IK
    does not reach the pose (the motions then find out why). The depth does not depend on the
    arm's posture: the hand's pose and posture are the same."""
    from robots.ik import solve

    home = robot.with_hand(robot.home, hand_open)
    reached = solve(robot, candidate.pose, seed_q=home, backend=backend, max_restarts=PROBE_RESTARTS, rng=candidate.rank)
    if not reached.converged:
        return None
    in_table = [c for c in world.free(reached.q).below(0.0) if TABLE in (c.first, c.second)]
    hand = set(world.contact_links)
    depth = max((-c.distance for c in in_table if {c.first, c.second} & hand), default=0.0)
    return depth, reached.q, tuple(sorted({name for c in in_table for name in (c.first, c.second)}))


def _pinch_backs(robot, world: SkillWorld, candidate: GraspCandidate, hand_open, backend) -> list[GraspCandidate] | Stop:
    """The candidate backed off by those of :data:`BACK_OFF` that lift the open hand out of the
    table where, at the grasp pose itself, it reaches into it; a :class:`Stop` when none does."""
    probe = _hand_in_table(robot, world, candidate, hand_open, backend)
    if probe is None:
        return [_backed_off(candidate, b) for b in BACK_OFF]
    depth, q, links = probe
    rise = max(float(-candidate.approach[2]), 1e-9)  # m up per m backed off
    backs = [b for b in BACK_OFF if b * rise >= depth]
    if backs:
        return [_backed_off(candidate, b) for b in backs]
    message = (
        f"the open hand at the grasp reaches {depth * 1e3:.1f} mm into the table, "
        f"further than a pinch backs off ({BACK_OFF[-1] * 1e3:.0f} mm)"
    )
    return Stop(message, q, links)


def _wrap_raises(
    robot, world: SkillWorld, candidate: GraspCandidate, hand_open, backend, frame, grasp, obj
) -> list[GraspCandidate] | Stop:
    """A palm grasp from the side, its grip axis upright (a wrap around a standing object): where
    the open hand at the grasp reaches into the table (a wide hand's lowest finger, around a
    short object), the wrap slid up the object by the first of :data:`RAISE` that lifts it out,
    the palm centre still :data:`TOP_MARGIN` below the object's top; else the candidate as it is.
    Any other palm grasp (around a lying object, from above) whose open hand at the grasp
    reaches into the table: a :class:`Stop` (its approach cannot end clear of the table)."""
    across = candidate.pose.rotation @ hand_grip_axes(frame.axes(), grasp)[0]
    upright = world.scene.pose.rotation[:, 2]
    probe = _hand_in_table(robot, world, candidate, hand_open, backend)
    if probe is None or probe[0] == 0.0:
        return [candidate]
    depth, q, links = probe
    if abs(float(across @ UP)) < 0.9 or float(upright @ UP) < 0.99:
        hand = ", ".join(link for link in links if link in world.contact_links)
        return Stop(f"the open hand at the grasp reaches {depth * 1e3:.1f} mm into the table ({hand}): it cannot wrap the object there", q, links)
    top = float(world.scene.pose.translation[2]) + max(p.top() for p in object_primitives(obj))
    palm = float((candidate.pose * np.asarray(frame.palm, dtype=float))[2])
    raise_by = next((r for r in RAISE if r >= depth and palm + r <= top - TOP_MARGIN), None)
    return [candidate] if raise_by is None else [_raised(candidate, raise_by)]


def _rejection(rank: int, label: str, stop: Stop) -> dict:
    """A rejected candidate as records keep it: why, and where (configuration, colliding links)."""
    entry = {"rank": rank, "candidate": label, "reason": stop.message, "links": list(stop.links)}
    if stop.q is not None:
        entry["q"] = [round(float(v), 7) for v in stop.q]
    return entry


def _time(robot, steps: list[PlannedStep]) -> None:
    """Give every step's path its times and velocities (:mod:`lfo.skill.timing`)."""
    from lfo.skill.timing import time_path

    for step in steps:
        step.times, step.velocities = time_path(robot, step.path)


def motions(steps: list[PlannedStep]) -> list:
    """Timed planned steps as the physics executes them (:class:`lfo.skill.simulate.Motion`)."""
    from lfo.skill.simulate import Motion

    out = []
    for step in steps:
        destination = step.params.get("destination_m")
        destination = None if destination is None else np.asarray(destination, dtype=float)
        out.append(Motion(step.skill, step.times, np.asarray(step.path), destination))
    return out


def _simulate(robot, hand_map, obj, scene, steps: list[PlannedStep], hand_closed, efforts):
    """Execute the planned steps in MuJoCo physics (:mod:`lfo.skill.simulate`)."""
    from lfo.skill.simulate import verify_motions

    return verify_motions(robot, hand_map, obj, scene, motions(steps), hand_closed, efforts)


def _simulate_squeezes(robot, hand_map, obj, scene, steps, hand_closed, efforts):
    """The planned steps executed in physics at the grasp's ``efforts`` times each of the map's
    ``effort_scales`` in turn (each within the URDF's effort limit), until one holds: (the
    simulation, the efforts it used). When none holds: the first run and ``efforts``. A hand
    that closed without touching the object stops the search: no squeeze changes that."""
    first = None
    for scale in hand_map.effort_scales if efforts else (1.0,):
        scaled = {j: min(e * scale, robot.effort_limit(j)) for j, e in efforts.items()}
        simulation = _simulate(robot, hand_map, obj, scene, steps, hand_closed, scaled)
        if simulation.success:
            return simulation, scaled
        first = first or simulation
        if simulation.grasp_quality["contacts"] == 0:
            break
    return first, efforts


def _verify(plan: Plan, world: SkillWorld, rank: int, steps, carry, hand_open, efforts, backend):
    """Execute the planned ``steps`` in physics (:func:`_simulate_squeezes`; the outcome and the
    squeeze go into ``plan``): (the steps, None) when it succeeds, else (the steps, a
    :class:`Stop` saying why not). Where the grasp held but moved the object in the hand, so
    that it missed its destination, the carry is planned once more from where the physics left the
    object in the hand (``carry(position)``: the steps for the object at ``position``, m, base
    frame) and kept, flagged, when that execution succeeds."""
    robot, hand_map, obj, scene, closed = world.robot, world.hand_map, world.obj, world.scene, plan.hand_closed
    plan.simulation, plan.hand_efforts = _simulate_squeezes(robot, hand_map, obj, scene, steps, closed, efforts)
    if plan.simulation.success:
        return steps, None
    reason = plan.simulation.reason
    pushed = _pushed_in_hand(plan.simulation, steps, scene)
    if pushed is not None:
        again = carry(scene.pose.translation + pushed)
        failure, _ = _execute(world, rank, again, hand_open, closed, backend, pushed=pushed)
        if failure is None:
            _time(robot, again)
            simulation, squeeze = _simulate_squeezes(robot, hand_map, obj, scene, again, closed, efforts)
            failure = None if simulation.success else Stop(simulation.reason)
        aimed = float(np.linalg.norm(pushed))
        moved = f"{aimed * 1e3:.0f} mm"
        if failure is None:
            plan.simulation, plan.hand_efforts, plan.clearance = simulation, squeeze, world.last_clearance
            plan.carry_aimed_m = round(aimed, 4)
            plan.flags.append(
                f"carry aimed for the object {moved} from where it stood, where the simulated grasp left it in the hand "
                "(a real grasp may leave it elsewhere)"
            )
            return again, None
        reason += f"; aimed again for the object {moved} off, where the grasp left it: {failure.message}"
    return steps, Stop(f"in physics, {reason}", steps[0].waypoints[-1].q)


def _pushed_in_hand(simulation, steps: list[PlannedStep], scene) -> np.ndarray | None:
    """How far (m, base frame) the object sat in the hand after the lift from where the plan put
    it, when the execution failed only by missing a destination (BRING, PLACE); else None. Not
    lower than planned: a PLACE then presses the object onto its destination rather than
    letting it drop there, and the object rests on its support as the hand closes."""
    from lfo.skill.simulate import CARRY

    if (simulation.destination_error_m or 0.0) <= CARRY:
        return None
    pick = next(i for i, step in enumerate(steps) if step.skill is Skill.PICK)  # a carry starts with the lift
    rise = steps[pick].waypoints[-1].pose.translation - steps[0].waypoints[-1].pose.translation
    pushed = simulation.object_poses[pick].translation - (scene.pose.translation + rise)
    pushed[2] = max(pushed[2], 0.0)
    return pushed


def _carried_from(goals, candidate: GraspCandidate, destination, base, position: np.ndarray) -> list[PlannedStep]:
    """The grasp and the manipulation of ``goals`` for the object held as if it stood at ``position`` (m)."""
    return [_grasp_step(candidate)] + manipulation(goals, candidate, position, destination, base)


def _grasp_step(candidate: GraspCandidate) -> PlannedStep:
    # the approach ends at the grasp pose with the hand still open and the hand closes there, so
    # that a controller interpolating the waypoints in joint space does not close it on the way in
    waypoints = [
        Waypoint("pre-grasp", candidate.pregrasp, "open"),
        Waypoint("approach", candidate.pose, "open"),
        Waypoint("grasp", candidate.pose, "closed"),
    ]
    return PlannedStep(Skill.GRASP, {"approach_direction": candidate.approach.tolist(), "standoff_m": STANDOFF}, waypoints)


def _raised(candidate: GraspCandidate, height: float) -> GraspCandidate:
    """The candidate with the hand ``height`` m higher (grasp and pre-grasp)."""
    return _shifted(candidate, height * UP, f"raised {round(height * 1e3, 1):g} mm")


def _backed_off(candidate: GraspCandidate, distance: float) -> GraspCandidate:
    """The candidate with the hand ``distance`` m further back along its approach."""
    if distance == 0:
        return candidate
    return _shifted(candidate, -distance * candidate.approach, f"{round(distance * 1e3, 1):g} mm out")


def _shifted(candidate: GraspCandidate, by: np.ndarray, note: str) -> GraspCandidate:
    """The candidate with the hand moved by ``by`` (m, base frame) at grasp and pre-grasp, ``note`` added to its grip."""
    return replace(
        candidate,
        grip=f"{candidate.grip} {note}",
        pose=pin.SE3(candidate.pose.rotation, candidate.pose.translation + by),
        pregrasp=pin.SE3(candidate.pregrasp.rotation, candidate.pregrasp.translation + by),
    )


def _phase(world: SkillWorld, grip, placed):
    """The check of the current phase: before the grasp, holding the object, after letting go."""
    if placed is not None:
        return partial(world.released, object_pose=placed)
    if grip is not None:
        return partial(world.holding, grip=grip)
    return world.free


def _joint_line(start: np.ndarray, end: np.ndarray, check) -> Stop | None:
    """Where the straight joint-space line between two consecutive waypoints first fails ``check``
    (None when it is clear): the path a controller that interpolates the record's waypoints takes
    instead of the planned Cartesian one. On the approach the check is the grasp pose's (the
    contact links may touch the object by up to :data:`lfo.skill.world.TOUCH`): the line strays
    from the straight approach by a millimetre or so."""
    stop = path_clearance(joints_between(start, end), check)[1]
    return None if stop is None else Stop(f"on the joint-space line, {stop.message}", stop.q, stop.links)


def _closed(robot, grasp) -> dict[str, float]:
    """The hand's commanded closed posture: the map's tightest (its small span), so that the
    fingers press on the object with the efforts of the map, whatever its size."""
    closed = grasp.closed(grasp.aperture[0])
    return {j: closed[j] for j in robot.spec.hand_joints if j in closed}


def _execute(world: SkillWorld, rank: int, steps: list[PlannedStep], hand_open, hand_closed, backend, pushed=None):
    """Solve the waypoints and the motions between them; fill in each waypoint's ``q`` and ``ik``
    and each step's dense ``path``. (None, None) when all is reached and clear, else (a
    :class:`lfo.skill.paths.Stop` saying why not, the waypoint where it failed).

    The pre-grasp is solved from home with seeded restarts and taken only if it and the
    joint-space line from home to it are collision-free; every later waypoint is reached by
    following the straight (screw) motion to it at 5 mm / 2 degree samples, each checked, and
    the joint-space line to it is checked too (:func:`_joint_line`). The hand closes in place at
    the grasp (the object then rides with it, ``pushed`` m from where it stood where given) and
    opens at the release.
    """
    from robots.ik import REASON_REJECTED, solve

    robot = world.robot
    home = robot.with_hand(robot.home, hand_open)

    def clear_from_home(q: np.ndarray) -> bool:
        q = robot.nearest_turn(q, home)
        return world.free(q).distance >= 0 and path_clearance(joints_between(home, q), world.free)[1] is None

    first = steps[0].waypoints[0]
    result = solve(robot, first.pose, seed_q=home, backend=backend, rng=rank, accept=clear_from_home)
    result = replace(result, q=robot.nearest_turn(result.q, home))
    first.q, first.ik = result.q, result
    if not result.converged:
        if result.reason != REASON_REJECTED:
            message = f"IK for 'pre-grasp' not reached ({result.reason}; error {result.position_error:.3g} m)"
            return Stop(message, result.q), first.name
        there = world.free(result.q)
        if there.distance < 0:
            return Stop(f"pre-grasp collides: {there.describe()}", result.q, colliding_links(there)), first.name
        moving = path_clearance(joints_between(home, result.q), world.free)[1]
        return Stop(f"pre-grasp collides: the move from home, {moving.message}", moving.q, moving.links), first.name
    steps[0].path = joints_between(home, result.q)
    closest = path_clearance(steps[0].path, world.free)[0]
    q, pose, grip, placed, ik = result.q, first.pose, None, None, result
    for step in steps:
        for wp in step.waypoints[1 if step is steps[0] else 0 :]:
            check = _phase(world, grip, placed)
            at_grasp = world.touching if step.skill is Skill.GRASP else None
            closing = step.skill is Skill.GRASP and wp.hand == "closed"  # in place, where the approach ended
            if not closing:
                reached, stop, nearest = follow(robot, q, poses_between(pose, wp.pose), check, last_check=at_grasp, backend=backend)
                step.path += [r.q for r in reached]
                closest = min(closest, nearest)
                if stop is None:
                    stop = _joint_line(q, reached[-1].q, at_grasp or check)
                if stop is not None:
                    return Stop(f"moving to {wp.name!r}, {stop.message}", stop.q, stop.links), wp.name
                q, pose, ik = reached[-1].q, wp.pose, reached[-1]
            wp.ik = ik
            if closing:  # close on the object: from now on it rides with the hand
                q = world.close(q, hand_closed)
                reach = world.reach(q)
                if reach > MISSED:  # physics would say the hand closed without touching the object
                    message = f"closing the hand at {wp.name!r}: its fingers close without reaching the object (the nearest {reach * 1e3:.1f} mm from it)"
                    return Stop(message, q), wp.name
                held = world.scene.pose if pushed is None else pin.SE3(world.scene.pose.rotation, world.scene.pose.translation + pushed)
                grip = robot.fk(q).actInv(held)
                clearance = world.holding(q, grip)
            elif wp.hand == "open" and grip is not None and placed is None:  # let go where the hand is
                q, placed = robot.with_hand(q, hand_open), robot.fk(q) * grip
                clearance = world.released(q, placed)
            else:
                clearance = None
            if clearance is not None:
                step.path.append(q)
                if clearance.distance < 0:
                    action = "closing" if placed is None else "opening"
                    return Stop(f"{action} the hand at {wp.name!r}: {clearance.describe()}", q, colliding_links(clearance)), wp.name
            wp.q = q
    world.last_clearance = closest
    return None, None
