"""Executing a skill record in MuJoCo physics: does the grasp make contact, lift, hold, carry, let go?

The scene: the robot's URDF collision geometry with its URDF masses, driven by position
actuators that also compensate gravity (the two together within the arm joints' URDF efforts,
the hand joints' grasp map efforts, the URDF's elsewhere; the URDF's joint damping and friction, which
freeze the Allegro's fingers in MuJoCo, are replaced by light damping); the table as it is
drawn; the object as a free body of its catalog mass (spread over its stand-in's parts by
volume), friction :data:`FRICTION`. The arm follows the record's timed trajectory; the hand
is open until the grasp, then commanded to the recorded closed posture (past contact, so it
presses with its efforts) until the release. After the lift the arm holds still for
:data:`HOLD` seconds. Checks, per step: contact made and grasped (GRASP), lifted by at least
:data:`LIFT`, still held after the hold and not swung in the hand (turned past :data:`SWUNG`,
its centre of mass moved) (PICK), carried to the destination within :data:`CARRY` (BRING,
PLACE), let go (RELEASE); throughout, the deepest penetration and contacts nobody planned
(links other than the hand's contact links on the object, the robot on the table).

The physics is a model, and another checker's differs: :func:`verify_motions` runs the
nominal model, then each of :data:`STRESS` (point contacts, without the soft finger's torsional
friction; MuJoCo's default soft point contacts with the stand-in at 500 kg/m^3 instead of its
catalog mass, through the lift), and an execution succeeds only when it succeeds under all;
then, without deciding anything, :data:`SOLVER_DEFAULTS` (MuJoCo's defaults throughout).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np
import pinocchio as pin

from lfo.skill.record import Skill, SkillRecord
from lfo.skill.render import add_light, scene_camera
from lfo.skill.timing import DWELL
from lfo.skill.world import CLEAR, OBJECT, TABLE, object_primitives, scene_obstacles, table_obstacle
from lfo_base.mj import import_mujoco
from lfo_base.poses import quaternion_wxyz

TIMESTEP = 0.002  # s
TICK = 0.01  # s between new servo targets along the trajectory
FRICTION = 1.0  # sliding friction of the object, the table and the hand
SETTLE = 0.3  # s at home before the motion starts
HOLD = 1.0  # s: the arm holds still after the lift, and the object must stay in the hand
LIFT = 0.08  # m: how far the object must rise with the hand
CARRY = 0.02  # m: how close to the destination a carried or placed object must end
DROP = 0.01  # m: how far the object may move in the hand while held
TURNED = math.radians(10.0)  # rad: a failed lift names a turn of the object in the hand past this
# rad: an object that turns further in the hand during the lift and hold, its centre of mass
# moving more than DROP, swings in the grip however high it rose: the steps after it would
# start from a pose nobody planned
SWUNG = math.radians(30.0)
PENETRATION = 0.005  # m: deeper contacts are a failure
ARM_KP, HAND_KP, FINGER_KP = 4000.0, 20.0, 2000.0  # position servo stiffness: arm, hand (N m/rad), prismatic finger (N/m)
# Friction stiffer than the contact normals, as MuJoCo advises for grasping: with its default
# (1) a held object creeps out of any grip, however hard it is squeezed (README, "Solver sensitivity").
IMPRATIO = 10.0
DEFAULT_DENSITY = 500.0  # kg/m^3, for objects the catalog gives no mass
# Stiff contacts on the object: MuJoCo's default (0.02 s) lets light fingers sink centimetres into it.
SOLREF, SOLIMP = (0.004, 1.0), (0.95, 0.99, 0.001, 0.5, 2.0)
TORSION = 0.005  # m: torsional friction of a soft contact (condim 4): a pad's resistance to a twist
ROLLING = 0.0001  # m: rolling friction (MuJoCo's default; unused by condim 3 and 4 contacts)


@dataclass(frozen=True)
class PhysicsVariant:
    """One version of the physics model an execution is checked under.

    ``torsional_friction``: soft-finger contacts on the object (condim 4) or point contacts
    (condim 3, MuJoCo's default), which cannot resist a twist about their normal;
    ``soft_contacts``: MuJoCo's default contact softness on the object instead of
    :data:`SOLREF` / :data:`SOLIMP` (its contacts sink millimetres, so their depth is not
    judged); ``density``: the object's mass from its stand-in's volume at this density (kg/m^3)
    instead of the catalog's; ``through_lift``: judge the execution only up to the end of its
    first PICK. ``cone``, ``impratio`` and ``robot_gravity_compensated`` set MuJoCo's solver
    (no stress variant changes them: ``benchmarks/physics.py --solvers`` does).
    """

    name: str
    torsional_friction: bool = True
    soft_contacts: bool = False
    density: float | None = None
    through_lift: bool = False
    cone: str = "elliptic"
    impratio: float = IMPRATIO
    robot_gravity_compensated: bool = True


NOMINAL = PhysicsVariant("nominal")
# Point contacts; and the setup of an outside check that builds the scene from the URDF and the
# stand-in with MuJoCo's defaults: soft point contacts, a solid stand-in of 500 kg/m^3.
STRESS = (
    PhysicsVariant("point contacts", torsional_friction=False),
    PhysicsVariant(
        "soft point contacts, the stand-in at 500 kg/m^3",
        torsional_friction=False,
        soft_contacts=True,
        density=500.0,
        through_lift=True,
    ),
)
# Not required: MuJoCo's defaults throughout (pyramidal friction cones at impratio 1, soft point
# contacts) with the stand-in at 500 kg/m^3, through the lift, as an outside check that keeps
# every default may run it. Friction there creeps whatever the grip (benchmarks/physics.py
# --solvers), so the planner does not ask for it; the record says whether the grasp held anyway.
SOLVER_DEFAULTS = replace(STRESS[1], name="MuJoCo's default solver and contacts, the stand-in at 500 kg/m^3", cone="pyramidal", impratio=1.0)
MUJOCO_SOLREF, MUJOCO_SOLIMP = (0.02, 1.0), (0.9, 0.95, 0.001, 0.5, 2.0)  # MuJoCo's defaults
MIMIC_SOLREF = (0.004, 1.0)  # s, damping ratio: a URDF mimic joint held to its leader (one motor drives both)
# why the contacts at a grasp that failed could not have held the object (:meth:`_Run._short_of_weight`)
PRESSED_FROM_ABOVE = "the hand's contacts press on it from above: their friction cannot carry its weight"
NO_GRIP_HOLDS = "no grip at the grasp's contacts can hold its weight and the turn it makes about them"
GRIP_SHORT = "at the grasp's contacts its weight needs a grip of at least"
WEIGHT_NOTES = (PRESSED_FROM_ABOVE, NO_GRIP_HOLDS, GRIP_SHORT)
NO_GRASP = {"contacts": 0, "links": [], "epsilon": 0.0, "grip_n": 0.0, "weight_grip_n": None}  # :func:`grasp_quality` of no contact


@dataclass
class StepOutcome:
    """What happened during one skill step."""

    skill: str
    ok: bool
    checks: dict[str, float | bool] = field(default_factory=dict)
    problem: str | None = None


@dataclass
class Simulation:
    """The outcome of executing a record: ``success`` and, if not, the first ``reason``."""

    success: bool
    reason: str | None
    steps: list[StepOutcome]
    max_penetration_m: float
    unexpected_contacts: list[str]
    object_poses: list[pin.SE3]  # at the end of each step
    seconds_simulated: float
    grasp_quality: dict = field(default_factory=lambda: dict(NO_GRASP))
    # {name, success, reason} of each :data:`STRESS` run, then (not required: ``required`` false,
    # with ``lifted_m``) the :data:`SOLVER_DEFAULTS` run once they all succeed
    variants: list[dict] = field(default_factory=list)

    @property
    def solver_defaults(self) -> dict | None:
        """The unrequired run with :data:`SOLVER_DEFAULTS` ({name, success, reason, required, lifted_m}), or None where it did not run."""
        return next((v for v in self.variants if not v.get("required", True)), None)

    @property
    def lifted_m(self) -> float | None:
        """How far the first PICK step lifted the object (m); None without one."""
        return next((s.checks.get("lifted_m") for s in self.steps if s.skill == Skill.PICK.value), None)

    @property
    def destination_error_m(self) -> float | None:
        """How far (m) the object ended from its destination, the furthest over the BRING and
        PLACE steps executed; None without one."""
        errors = [s.checks["destination_error_m"] for s in self.steps if "destination_error_m" in s.checks]
        return max(errors) if errors else None

    def to_dict(self) -> dict:
        return {
            "success": self.success,
            "reason": self.reason,
            "grasp_quality": self.grasp_quality,
            "max_penetration_m": round(self.max_penetration_m, 6),
            "unexpected_contacts": self.unexpected_contacts,
            "seconds_simulated": round(self.seconds_simulated, 3),
            "steps": [{"skill": s.skill, "ok": s.ok, "problem": s.problem, **s.checks} for s in self.steps],
            "variants": self.variants,
            "solver": solver_settings(),
        }


def solver_settings() -> dict:
    """The MuJoCo settings every execution is checked with (the variants change only the
    object's contacts and mass, :class:`PhysicsVariant`): what another simulation must match to
    reproduce a verdict. Friction: sliding, torsional (m), rolling (m)."""
    return {
        "engine": f"mujoco {import_mujoco().__version__}",
        "timestep_s": TIMESTEP,
        "integrator": "implicitfast",
        "cone": NOMINAL.cone,
        "impratio": NOMINAL.impratio,
        "robot_gravity_compensated": NOMINAL.robot_gravity_compensated,
        "friction": [FRICTION, TORSION, ROLLING],
        "object_solref": list(SOLREF),
        "object_solimp": list(SOLIMP),
        "servo_kp": {"arm": ARM_KP, "hand": HAND_KP, "prismatic_finger": FINGER_KP},
        "prismatic_fingers_press_with_effort": True,  # :func:`_squeezing`
        "mimic_solref": list(MIMIC_SOLREF),
    }


class PhysicsScene:
    """The MuJoCo model of a record's robot, table and object, ready to run."""

    def __init__(self, robot, hand_map, obj, scene, efforts: dict[str, float], variant: PhysicsVariant = NOMINAL):
        from robots.model import exclude_disabled_collisions, joint_addresses, mujoco_body, qpos_indices, robot_spec

        mujoco = import_mujoco()
        spec, prefix = robot_spec(robot.spec, geometry=True, inertia=True)
        spec.option.timestep, spec.option.impratio = TIMESTEP, variant.impratio
        spec.option.cone = getattr(mujoco.mjtCone, f"mjCONE_{variant.cone.upper()}")
        spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
        contact_links = {link for link in hand_map.contact_links}
        for body in spec.bodies:  # the robot's: the object comes later
            body.gravcomp = 1.0 if variant.robot_gravity_compensated else 0.0
        for geom in spec.geoms:
            geom.friction = [FRICTION, TORSION, ROLLING]
            geom.rgba = [0.75, 0.75, 0.78, 1.0]
        for joint in spec.joints:
            joint.damping, joint.frictionloss, joint.armature = [0.5, 0.0, 0.0], 0.0, 0.01
        exclude_disabled_collisions(spec, robot.spec.disabled_collisions, prefix)
        for equality in spec.equalities:  # MuJoCo's URDF import makes each <mimic> one, at its default softness
            equality.solref = list(MIMIC_SOLREF)
        self._add_actuators(spec, robot, prefix, efforts, mujoco)
        self._add_table_and_object(spec, obj, scene, variant, mujoco)
        self.model = spec.compile()
        self.data = mujoco.MjData(self.model)
        self.robot, self.scene, self.variant, self._mj = robot, scene, variant, mujoco
        self.qpos_of, self.q_of = qpos_indices(robot, joint_addresses(self.model, robot.spec, prefix))
        self.object_body = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, OBJECT)
        self.tool_body = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, mujoco_body(spec, robot.spec.tool_frame, prefix))
        self.supports = frozenset({TABLE, *(o.name for o in scene.objects)})  # what the object may rest on
        self.owner = _owners(self.model, prefix, mujoco, self.supports)
        self.contact_links = contact_links
        self.owner_names = sorted(set(self.owner))
        self.owner_index = np.array([self.owner_names.index(o) for o in self.owner], dtype=int)
        self.contact_kinds = _contact_kinds(self.owner_names, self.supports, contact_links)

    def _add_actuators(self, spec, robot, prefix: str, efforts: dict[str, float], mujoco) -> None:
        """A position servo on every arm and hand joint, its force within the joint's effort."""
        model = robot.model
        for j in range(1, model.njoints):
            name = model.names[j]
            hand = name in robot.spec.hand_joints
            limit = efforts.get(name) if hand and name in efforts else robot.effort_limit(name)
            kp = HAND_KP if hand else ARM_KP
            if hand and robot.is_prismatic(name):
                kp = FINGER_KP
            actuator = spec.add_actuator(name=f"servo/{name}", target=_joint(spec, name, prefix))
            actuator.trntype = mujoco.mjtTrn.mjTRN_JOINT
            actuator.set_to_position(kp=kp, kv=2.0 * math.sqrt(kp) * (0.05 if hand else 1.0))
            actuator.forcelimited = True
            actuator.forcerange = [-limit, limit]
            # the gravity compensation is the servo's too: the joint's effort limit bounds both
            joint = spec.joint(_joint(spec, name, prefix))
            joint.actgravcomp, joint.actfrclimited, joint.actfrcrange = True, True, [-limit, limit]

    def _add_table_and_object(self, spec, obj, scene, variant: PhysicsVariant, mujoco) -> None:
        for fixed in (table_obstacle(scene), *scene_obstacles(scene)):  # the table, and the scene's other objects
            for i, primitive in enumerate(fixed.primitives):
                pose = fixed.pose * primitive.pose
                spec.worldbody.add_geom(
                    name=TABLE if fixed.name == TABLE else f"{fixed.name}/{i}",
                    type=getattr(mujoco.mjtGeom, f"mjGEOM_{primitive.kind.upper()}"),
                    size=[*primitive.size, 0.0, 0.0][:3],
                    pos=pose.translation.tolist(),
                    quat=quaternion_wxyz(pose).tolist(),
                    friction=[FRICTION, TORSION, ROLLING],
                    rgba=[0.55, 0.42, 0.3, 1.0] if fixed.name == TABLE else [0.75, 0.75, 0.7, 1.0],
                )
        add_light(spec.worldbody)
        body = spec.worldbody.add_body(
            name=OBJECT, pos=scene.pose.translation.tolist(), quat=quaternion_wxyz(scene.pose).tolist()
        )
        body.add_freejoint(name=f"{OBJECT}/free")
        primitives = object_primitives(obj)
        volumes = np.array([_volume(p) for p in primitives])
        density = variant.density or (None if obj.mass_kg is not None else DEFAULT_DENSITY)
        mass = obj.mass_kg if density is None else density * volumes.sum()
        for i, (primitive, volume) in enumerate(zip(primitives, volumes, strict=True)):
            body.add_geom(
                name=f"{OBJECT}/{i}",
                type=getattr(mujoco.mjtGeom, f"mjGEOM_{primitive.kind.upper()}"),
                size=[*primitive.size, 0.0, 0.0][:3],
                pos=primitive.pose.translation.tolist(),
                quat=quaternion_wxyz(primitive.pose).tolist(),
                mass=float(mass * volume / volumes.sum()),
                friction=[FRICTION, TORSION, ROLLING],
                condim=4 if variant.torsional_friction else 3,
                solref=list(MUJOCO_SOLREF if variant.soft_contacts else SOLREF),
                solimp=list(MUJOCO_SOLIMP if variant.soft_contacts else SOLIMP),
                rgba=[0.85, 0.2, 0.2, 1.0],
            )

    def set_q(self, q: np.ndarray) -> None:
        """Put the robot at Pinocchio configuration ``q``, at rest, with the servos aimed there."""
        self.data.qpos[self.qpos_of] = np.asarray(q)[self.q_of]
        self.data.qvel[:] = 0.0
        self.aim(q)

    def aim(self, q: np.ndarray) -> None:
        """Aim every servo at the joint values of ``q`` (Pinocchio's order)."""
        self.data.ctrl[: len(self.q_of)] = np.asarray(q)[self.q_of]

    def state(self) -> np.ndarray:
        """MuJoCo's integration state (time, positions, velocities, controls, warm start), now."""
        kind = self._mj.mjtState.mjSTATE_INTEGRATION
        state = np.empty(self._mj.mj_stateSize(self.model, kind))
        self._mj.mj_getState(self.model, self.data, state, kind)
        return state

    def object_pose(self) -> pin.SE3:
        """The object's frame in the robot base frame, now."""
        return self._pose(self.object_body)

    def object_centre(self) -> np.ndarray:
        """The object's centre of mass in the robot base frame (m), now."""
        return self.data.xipos[self.object_body].copy()

    def tool_pose(self) -> pin.SE3:
        """The robot's tool frame in the robot base frame, now."""
        return self._pose(self.tool_body)

    def _pose(self, body: int) -> pin.SE3:
        return pin.SE3(self.data.xmat[body].reshape(3, 3).copy(), self.data.xpos[body].copy())

    def contacts(self) -> list[tuple[str, str, float]]:
        """(owner, owner, distance) of every active contact (owners: links, ``object``, ``table``)."""
        d = self.data
        if not d.ncon:
            return []
        pairs = self.owner[d.contact.geom[: d.ncon]]
        return [(a, b, float(dist)) for (a, b), dist in zip(pairs, d.contact.dist[: d.ncon], strict=True)]

    def hand_on_object(self) -> set[str]:
        """The hand's contact links touching the object now."""
        return {a if b == OBJECT else b for a, b, _ in self.contacts() if OBJECT in (a, b)} & self.contact_links

    def step(self, seconds: float) -> None:
        self._mj.mj_step(self.model, self.data, nstep=max(1, round(seconds / TIMESTEP)))


@dataclass(frozen=True)
class Motion:
    """One skill step as it is executed: the configurations (N, nq) at the times (N,) s, and
    where a BRING or PLACE takes the object (m)."""

    skill: Skill
    times: np.ndarray
    positions: np.ndarray
    destination: np.ndarray | None = None


def simulate(record: SkillRecord, robot, hand_map, obj, scene, *, frames=None) -> Simulation:
    """Execute ``record`` (feasible, with trajectories) in physics; see the module docstring."""
    if record.grasp is None or any(s.trajectory is None for s in record.skills):
        return Simulation(False, "the record has no trajectory to execute (infeasible plan)", [], 0.0, [], [], 0.0)
    motions = [
        Motion(
            s.skill,
            np.asarray(s.trajectory.times, dtype=float),
            np.asarray(s.trajectory.positions, dtype=float),
            None if getattr(s, "destination_m", None) is None else np.asarray(s.destination_m, dtype=float),
        )
        for s in record.skills
    ]
    hand = record.grasp.grasp_hand
    closed = dict(zip(hand.joint_names, hand.positions, strict=True))
    efforts = {j: e for j, e in zip(hand.joint_names, hand.efforts or [], strict=False) if e > 0}
    return verify_motions(robot, hand_map, obj, scene, motions, closed, efforts, frames=frames)


def verify_motions(
    robot, hand_map, obj, scene, motions: list[Motion], closed: dict, efforts: dict, *, frames=None
) -> Simulation:
    """Execute ``motions`` as :func:`simulate_motions` does, then, if that succeeds, under each
    of :data:`STRESS`: the nominal run's outcome, its ``variants`` filled in, and a failure
    (``success`` false, the reason naming the variant) when any of them fails. When none does,
    the outcome under :data:`SOLVER_DEFAULTS` is added to ``variants``, not required.

    The variants start where the nominal run was :data:`RESUME_MARGIN` s before the robot
    first touched the object: until then only the robot moves, and it moves as in the nominal
    run (the variants change the object alone).
    """
    result, resume = _execute(robot, hand_map, obj, scene, motions, closed, efforts, NOMINAL, frames)
    if not result.success:
        return result
    for variant in STRESS:
        run, _ = _execute(robot, hand_map, obj, scene, motions, closed, efforts, variant, None, resume)
        result.variants.append({"name": variant.name, "success": run.success, "reason": run.reason})
        if not run.success:
            result.success, result.reason = False, f"with {variant.name}: {run.reason}"
            return result
    run, _ = _execute(robot, hand_map, obj, scene, motions, closed, efforts, SOLVER_DEFAULTS, None, resume)
    result.variants.append(
        {"name": SOLVER_DEFAULTS.name, "success": run.success, "reason": run.reason, "required": False, "lifted_m": run.lifted_m}
    )
    return result


def simulate_motions(
    robot,
    hand_map,
    obj,
    scene,
    motions: list[Motion],
    closed: dict,
    efforts: dict,
    *,
    frames=None,
    variant: PhysicsVariant = NOMINAL,
) -> Simulation:
    """Execute ``motions`` (GRASP first) with the hand commanded to ``closed`` (joint: rad or m)
    from the grasp to the release, within ``efforts`` (joint: N or N m), in the ``variant`` of
    the physics. ``frames``, a folder, gets a PNG picture of the scene every 0.1 s; a path ending
    in ``.mp4`` gets them as a video."""
    return _execute(robot, hand_map, obj, scene, motions, closed, efforts, variant, frames)[0]


def _execute(robot, hand_map, obj, scene, motions, closed, efforts, variant, frames, resume=None):
    """(the outcome, where a run of the same motions on another variant may resume)."""
    if variant.through_lift:
        lifts = [i for i, m in enumerate(motions) if m.skill is Skill.PICK]
        motions = motions[: lifts[0] + 1] if lifts else motions
    physics = PhysicsScene(robot, hand_map, obj, scene, efforts, variant)
    run = _Run(physics, motions, _squeezing(robot, closed, efforts, motions[0].positions[0]))
    if frames is None:
        return run.execute(resume), run.resume_point()
    sink = _Mp4(frames) if frames.suffix == ".mp4" else _PngFolder(frames)
    with _Frames(physics, sink) as camera:
        run.on_tick = camera.capture
        return run.execute(resume), run.resume_point()


def _squeezing(robot, closed: dict, efforts: dict, start: np.ndarray) -> np.ndarray:
    """The servo targets of the closed hand: ``closed``, and each prismatic finger with an effort
    aimed that much further over its servo's stiffness (past its limit, if need be), so that it
    presses with its effort wherever the object stops it, as a force-controlled gripper does: a
    stiff servo aimed at the closed posture would press a thin handle with the few millimetres
    of its overshoot (the fork's 5 mm handle with 5 N of a jaw's 20)."""
    q = robot.with_hand(robot.home, closed)
    for name, effort in efforts.items():
        i = robot.hand_q[robot.spec.hand_joints.index(name)]
        if robot.is_prismatic(name) and q[i] != start[i]:
            q[i] += math.copysign(effort / FINGER_KP, q[i] - start[i])
    return q


def simulate_record(path, *, scene=None, frames=None, video=None, warn=None) -> Simulation:
    """Load the record at ``path`` with its robot (as :func:`lfo.skill.record.record_robot` finds it),
    hand map, object and scene, and execute it; ``frames``, a folder, gets PNG pictures, or
    ``video``, a ``.mp4`` file, a video (H.264, 10 frames per second).

    ``scene``, a scene file's :class:`lfo.skill.scene.Scene`, replaces the record's: the same
    trajectories run against the object where (and, when the scene names one, what) the scene
    puts it, with the scene's destination when it gives one.
    """
    from grasp_map.hand_map import hand_map_for
    from lfo.skill.record import load_record, record_object, record_robot, record_scene

    record = load_record(path)
    robot = record_robot(record, path, warn)
    pictures = _pictures(frames, video)
    obj, recorded = record_object(record), record_scene(record)
    if scene is not None:
        obj = _scene_object(scene, obj)
        destination = scene.destination if scene.destination is not None else recorded.destination
        scene = replace(scene, destination=destination)
    return simulate(record, robot, hand_map_for(robot), obj, scene or recorded, frames=pictures)


def _pictures(frames, video):
    """Where the pictures go: the ``frames`` folder (made), the ``video`` file (checked), or None."""
    from pathlib import Path

    from lfo_base.atomic import check_writable
    from lfo_base.errors import InputError

    if video is not None:
        video = Path(video)
        if video.suffix != ".mp4":
            raise InputError(f"--video {video}: expected a file name ending in .mp4")
        return check_writable(video)
    if frames is None:
        return None
    frames = Path(frames)
    if frames.exists() and not frames.is_dir():
        raise InputError(f"--frames {frames}: exists and is not a folder")
    frames.mkdir(parents=True, exist_ok=True)
    return frames


def _scene_object(scene, recorded):
    """The object a scene file names (the catalog's, stretched by its size_scale), else the record's."""
    from grasp_map.catalog import default_catalog, generic_object

    if scene.object is None:
        return recorded
    catalog = default_catalog()
    if scene.object in catalog:
        return catalog[scene.object].scaled(scene.size_scale)
    return generic_object(scene.object, scene.size_scale)


class _Frames:
    """Pictures of a physics scene as the simulation runs (every 0.1 s of it), given to ``sink``
    (:class:`_PngFolder` or :class:`_Mp4`)."""

    def __init__(self, physics: PhysicsScene, sink, size: int = 320):
        self.physics, self.sink, self.size, self.next = physics, sink, size, 0.0

    def __enter__(self):
        mj = self.physics._mj
        self.physics.model.vis.global_.offwidth = max(self.physics.model.vis.global_.offwidth, self.size)
        self.physics.model.vis.global_.offheight = max(self.physics.model.vis.global_.offheight, self.size)
        self.renderer = mj.Renderer(self.physics.model, self.size, self.size)
        self.camera = scene_camera(mj, self.physics.scene.pose.translation, self.physics.scene.table_height)
        return self

    def capture(self) -> None:
        if self.physics.data.time + 1e-9 < self.next:
            return
        self.next += 1.0 / FRAME_RATE
        self.renderer.update_scene(self.physics.data, camera=self.camera)
        self.sink.add(self.renderer.render())

    def __exit__(self, kind, *exc) -> None:
        self.renderer.close()
        if kind is None:
            self.sink.finish()


FRAME_RATE = 10  # pictures per simulated second: a video plays in real time


class _PngFolder:
    """Numbered PNG files in a folder, each written atomically."""

    def __init__(self, folder):
        self.folder, self.count = folder, 0

    def add(self, image: np.ndarray) -> None:
        import io

        from PIL import Image

        from lfo_base.atomic import write_atomic

        buffer = io.BytesIO()
        Image.fromarray(image).save(buffer, format="PNG")
        write_atomic(self.folder / f"frame_{self.count:05d}.png", buffer.getvalue(), backup=False)
        self.count += 1

    def finish(self) -> None:
        pass


class _Mp4:
    """An H.264 MP4 video (PyAV), encoded in memory and written atomically when the run is over."""

    def __init__(self, path):
        import io

        import av

        self.path, self.buffer = path, io.BytesIO()
        self.container = av.open(self.buffer, mode="w", format="mp4")
        self.stream = None

    def add(self, image: np.ndarray) -> None:
        import av

        if self.stream is None:
            self.stream = self.container.add_stream("libx264", rate=FRAME_RATE)
            self.stream.height, self.stream.width = image.shape[:2]
            self.stream.pix_fmt = "yuv420p"
        self.container.mux(self.stream.encode(av.VideoFrame.from_ndarray(image, format="rgb24")))

    def finish(self) -> None:
        from lfo_base.atomic import write_atomic

        if self.stream is not None:
            self.container.mux(self.stream.encode(None))
        self.container.close()
        write_atomic(self.path, self.buffer.getvalue(), backup=False)


@dataclass(frozen=True)
class _Resume:
    """Where a run can be resumed: motion ``step`` at its tick ``tick``, the physics ``state``
    (MuJoCo's integration state) at simulated ``time`` s."""

    step: int
    tick: int
    time: float
    state: np.ndarray


RESUME_EVERY = 10  # ticks between kept states
RESUME_MARGIN = 0.3  # s before the first touch: an object resting under other contacts settles first


class _Run:
    """One execution: drives the servos along the motions and watches the object and the contacts."""

    def __init__(self, physics: PhysicsScene, motions: list[Motion], closed: np.ndarray):
        self.physics, self.motions, self.closed = physics, motions, closed
        self.hand_index = physics.robot.hand_q
        self.penetration, self.unexpected, self.deepest = 0.0, set(), ""
        self.start = physics.scene.pose
        self.quality: dict = dict(NO_GRASP)
        self.pushes_up = False  # whether the contacts at the grasp can push the object up (:func:`can_push_up`)
        self.grasped = pin.SE3.Identity()  # the object in the tool frame once the hand has closed
        self.on_tick = None  # called after every servo tick (the frames' camera)
        self.touched: float | None = None  # s: when the robot first touched the object
        self.resume_points: list[_Resume] = []  # states before the first touch, every RESUME_EVERY ticks
        self._object = physics.owner_names.index(OBJECT)

    def execute(self, resume: _Resume | None = None) -> Simulation:
        """Run the motions from home, or from ``resume`` (a state of a run of the same motions on
        the same robot, taken before the robot touched the object)."""
        p = self.physics
        first, start_tick = 0, 0
        if resume is None:
            p.set_q(self.motions[0].positions[0])
            p._mj.mj_forward(p.model, p.data)
            self._watch(SETTLE)
        else:
            p._mj.mj_setState(p.model, p.data, resume.state, p._mj.mjtState.mjSTATE_INTEGRATION)
            first, start_tick = resume.step, resume.tick
        outcomes, poses, reason = [], [], None
        holding = False
        for index, step in enumerate(self.motions[first:], start=first):
            if reason is not None:
                break
            holding, outcome = self._play(index, step, holding, start_tick if index == first else 0)
            outcomes.append(outcome)
            poses.append(p.object_pose())
            if not outcome.ok:
                reason = f"{step.skill.value}: {outcome.problem}"
        if reason is None and self.penetration > PENETRATION and not p.variant.soft_contacts:
            reason = f"a contact went {self.penetration * 1e3:.1f} mm deep ({self.deepest})"
        if reason is None and self.unexpected:
            reason = f"unplanned contact: {sorted(self.unexpected)[0]}"
        return Simulation(
            reason is None,
            reason,
            outcomes,
            self.penetration,
            sorted(self.unexpected),
            poses,
            float(p.data.time),
            self.quality,
        )

    def resume_point(self) -> _Resume | None:
        """The latest kept state at least :data:`RESUME_MARGIN` s before the robot first touched
        the object (None if it never did or touched it too soon)."""
        if self.touched is None:
            return None
        kept = [r for r in self.resume_points if r.time <= self.touched - RESUME_MARGIN]
        return kept[-1] if kept else None

    def _play(self, index: int, step, holding: bool, start_tick: int = 0) -> tuple[bool, StepOutcome]:
        """Run step ``index`` of the motions from its tick ``start_tick``; returns (holding afterwards, outcome)."""
        p = self.physics
        times, positions = step.times, step.positions
        change = _hand_change(positions, self.hand_index)  # when the hand closes (GRASP) or opens (RELEASE)
        hand = self.hand_index
        for tick, t in enumerate(np.arange(0.0, times[-1] + TICK, TICK)):
            if tick < start_tick:
                continue
            if self.touched is None and tick % RESUME_EVERY == 0:
                self.resume_points.append(_Resume(index, tick, float(p.data.time), p.state()))
            target = _interpolated(t, times, positions)
            if change is not None and step.skill is Skill.GRASP and t >= times[change - 1]:
                ramp = min(1.0, (t - times[change - 1]) / DWELL)  # close at a finger's pace, not in one jump
                target[hand] = positions[change - 1, hand] + ramp * (self.closed[hand] - positions[change - 1, hand])
            elif holding and not (step.skill is Skill.RELEASE and change is not None and t >= times[change - 1]):
                target[hand] = self.closed[hand]
            p.aim(target)
            self._watch(TICK)
            if self.on_tick is not None:
                self.on_tick()
        return self._judge(step)

    def _judge(self, step) -> tuple[bool, StepOutcome]:
        """(holding afterwards, the step's outcome), after the step's motion."""
        p, kind = self.physics, step.skill
        checks: dict[str, float | bool] = {}
        problem = None
        if kind is Skill.GRASP:
            self._watch(0.2)
            cones = contact_cones(p)
            self.quality = grasp_quality(p, cones)
            self.pushes_up = can_push_up(cones)
            checks["contact_links"] = len(self.quality["links"])
            # how far closing the hand pushed the object: what a carry to a destination misses by
            checks["pushed_by_grasp_m"] = round(float(np.linalg.norm(p.object_pose().translation - self.start.translation)), 4)
            if not checks["contact_links"]:
                problem = "the hand closed without touching the object"
            self.grasped = p.tool_pose().actInv(p.object_pose())
            self.grasped_centre = p.tool_pose().actInv(p.object_centre())
            return True, StepOutcome(kind.value, problem is None, checks, problem)
        if kind is Skill.RELEASE:
            self._watch(0.3)
            checks["released"] = not p.hand_on_object()
            if not checks["released"]:
                problem = "the hand went away with the object still in it"
            return False, StepOutcome(kind.value, problem is None, checks, problem)
        # the centre of mass in the hand: a ball spinning between two pads has not slipped
        in_hand = p.tool_pose().actInv(p.object_centre())
        self._watch(HOLD if kind is Skill.PICK else 0.2)
        tool = p.tool_pose()
        held = tool.actInv(p.object_pose())
        drift = float(np.linalg.norm(tool.actInv(p.object_centre()) - in_hand))
        checks["moved_in_hand_m"] = round(drift, 4)
        if kind is Skill.PICK:
            rise = float(p.object_pose().translation[2] - self.start.translation[2])
            checks["lifted_m"] = round(rise, 4)
            turned = float(np.linalg.norm(pin.log3(self.grasped.rotation.T @ held.rotation)))
            checks["turned_in_hand_rad"] = round(turned, 4)  # since the hand closed: a grip that cannot hold its weight's torque
            # turned about a pivot away from its centre of mass: a ball or an egg rolling between
            # the pads about its centre is still where it was
            swing = float(np.linalg.norm(tool.actInv(p.object_centre()) - self.grasped_centre))
            if rise < LIFT:
                problem = f"the object rose {int(rise * 1e3)} mm, not {LIFT * 1e3:.0f}"  # 79.6 is not 80
                notes = [f"it turned {math.degrees(turned):.0f} deg in the hand"] if turned > TURNED else []
                problem += _noted(notes + self._short_of_weight())
            elif turned > SWUNG and swing > DROP:
                problem = f"the object swung {math.degrees(turned):.0f} deg in the hand, its centre of mass {swing * 1e3:.0f} mm"
                problem += _noted(self._short_of_weight())
        if problem is None and drift > DROP:
            problem = f"the object slipped {drift * 1e3:.0f} mm in the hand" if p.hand_on_object() else "the object fell out of the hand"
            problem += _noted(self._short_of_weight())
        if problem is None and kind in (Skill.BRING, Skill.PLACE):
            goal = step.destination + (LIFT_OFFSET if kind is Skill.BRING else 0.0)
            error = float(np.linalg.norm(p.object_pose().translation - goal))
            checks["destination_error_m"] = round(error, 4)
            if error > CARRY:
                problem = f"the object ended {error * 1e3:.0f} mm from the destination"
        return True, StepOutcome(kind.value, problem is None, checks, problem)

    def _short_of_weight(self) -> list[str]:
        """Why the contacts the hand made as it closed (the object still on its support) could
        not hold the object's weight, whatever the simulator's dynamics (:func:`can_push_up`,
        :func:`weight_grip`); [] when they could. (An object may still settle into a grasp that
        holds as it rises: this is said only of a grasp that failed.)"""
        quality = self.quality
        if not quality["contacts"]:
            return []
        if not self.pushes_up:
            return [PRESSED_FROM_ABOVE]
        needed, grip = quality["weight_grip_n"], quality["grip_n"]
        if needed is None:
            return [NO_GRIP_HOLDS]
        if needed > grip:
            return [f"{GRIP_SHORT} {needed:.0f} N, the hand pressed with {grip:.0f} N"]
        return []

    def _watch(self, seconds: float) -> None:
        """Step the physics ``seconds``, noting the deepest penetration and the unplanned contacts
        (each contact classified by its owners' pair, :func:`_contact_kinds`)."""
        p = self.physics
        mj, model, data, kinds, index = p._mj, p.model, p.data, p.contact_kinds, p.owner_index
        for _ in range(max(1, round(seconds / TIMESTEP))):
            mj.mj_step(model, data)
            if not data.ncon:
                continue
            geoms = index[data.contact.geom[: data.ncon]]
            a, b, dist = geoms[:, 0], geoms[:, 1], data.contact.dist[: data.ncon]
            kind = kinds[a, b]
            watched = np.flatnonzero(kind != _IGNORED)
            if not len(watched):
                continue
            if self.touched is None and np.any((a[watched] == self._object) | (b[watched] == self._object)):
                self.touched = float(data.time)
            deepest = watched[np.argmin(dist[watched])]
            if -dist[deepest] > self.penetration:
                names = p.owner_names
                self.penetration = float(-dist[deepest])
                self.deepest = f"{names[a[deepest]]} and {names[b[deepest]]} at {data.time:.2f} s"
            flagged = (kind[watched] == _UNPLANNED) | ((kind[watched] == _PRESSED) & (dist[watched] < -0.001))
            for i in watched[flagged]:
                self.unexpected.add(" and ".join(sorted({p.owner_names[a[i]], p.owner_names[b[i]]})))


LIFT_OFFSET = np.array([0.0, 0.0, CLEAR])  # a brought object is held this far above the destination


def _hand_contacts(physics: PhysicsScene):
    """(link, contact position, normal, two tangents, normal force in N) of each contact between
    the hand's contact links and the object now; the normal is the way the hand pushes the
    object (MuJoCo's contact normal points from geom1 to geom2)."""
    d, force = physics.data, np.zeros(6)
    for i in range(d.ncon):
        contact = d.contact[i]
        a, b = physics.owner[contact.geom1], physics.owner[contact.geom2]
        link = b if a == OBJECT else a if b == OBJECT else None
        if link not in physics.contact_links:
            continue
        frame = contact.frame.reshape(3, 3)
        physics._mj.mj_contactForce(physics.model, d, i, force)  # in the contact frame: normal first
        yield link, contact.pos.copy(), (-frame[0] if a == OBJECT else frame[0]), frame[1], frame[2], float(force[0])


def _cone_edges(normal, t1, t2, edges: int) -> list[np.ndarray]:
    """Unit forces along the edges of the friction cone of :data:`FRICTION` about ``normal``."""
    out = []
    for k in range(edges):
        angle = 2 * math.pi * k / edges
        force = normal + FRICTION * (math.cos(angle) * t1 + math.sin(angle) * t2)
        out.append(force / np.linalg.norm(force))
    return out


def contact_cones(physics: PhysicsScene, edges: int = 8) -> list[tuple]:
    """(link, position, normal, the friction cone's unit edge forces, normal force in N) of each
    contact of the hand's contact links on the object now (:func:`_hand_contacts`), the cone of
    :data:`FRICTION` linearised with ``edges`` edges."""
    return [(link, position, normal, _cone_edges(normal, t1, t2, edges), pressed) for link, position, normal, t1, t2, pressed in _hand_contacts(physics)]


def grasp_quality(physics: PhysicsScene, cones: list[tuple]) -> dict:
    """The grasp as it is in the simulation now, at its :func:`contact_cones`: how many contact
    points the hand's contact links make with the object, which links, and the Ferrari-Canny
    epsilon, the radius of the largest wrench ball inside the convex hull of the contact wrenches
    (unit normal forces along the cones' edges, torques over the object's radius); 0 when the
    contacts cannot resist every wrench; and the grip against the least that holds the object's
    weight there (:func:`weight_grip`)."""
    from scipy.spatial import ConvexHull, QhullError

    centre = physics.data.xipos[physics.object_body]
    radius = max(float(np.max(physics.model.geom_rbound[physics.model.geom_bodyid == physics.object_body])), 1e-3)
    wrenches = [np.concatenate([force, np.cross(position - centre, force) / radius]) for _, position, _, cone, _ in cones for force in cone]
    epsilon = 0.0
    if len(wrenches) > 6:
        try:
            hull = ConvexHull(np.asarray(wrenches))
            offsets = hull.equations[:, -1]  # facets n.x + offset <= 0 inside: the origin's distance is -offset
            epsilon = max(0.0, float(np.min(-offsets)))
        except QhullError:  # flat (all contacts in one plane): cannot resist every wrench
            epsilon = 0.0
    grip, needed = weight_grip(physics, cones)
    return {
        "contacts": len(cones),
        "links": sorted({link for link, *_ in cones}),
        "epsilon": round(epsilon, 4),
        "grip_n": round(max(grip, 0.0), 2),
        "weight_grip_n": None if needed is None else round(needed, 2),
    }


def weight_grip(physics: PhysicsScene, cones) -> tuple[float, float | None]:
    """(the grip: the sum of the normal forces the hand's contact links press the object with
    now, N; the least such sum with which those contacts could hold the object's weight still,
    N, or None when no grip there can). ``cones``: (link, position, normal, friction cone edges
    (:func:`_cone_edges`), normal force) of each hand contact on the object
    (:func:`contact_cones`). The second is a linear programme over the contacts as
    point contacts (no torsional friction) within their linearised friction cones: their forces
    must balance the weight and its torque about the centre of mass. A grip under it cannot hold
    the object at those contacts, whatever the dynamics (it may still settle into others that
    hold)."""
    from scipy.optimize import linprog

    centre = physics.data.xipos[physics.object_body]
    wrench, normal_share, grip = [], [], 0.0
    for _, position, normal, cone, pressed in cones:
        grip += pressed
        for edge in cone:
            wrench.append(np.concatenate([edge, np.cross(position - centre, edge)]))
            normal_share.append(float(edge @ normal))
    if not wrench:
        return grip, None
    model = physics.model
    weight = np.zeros(6)
    weight[2] = float(model.body_subtreemass[physics.object_body]) * -float(model.opt.gravity[2])
    result = linprog(np.asarray(normal_share), A_eq=np.asarray(wrench).T, b_eq=weight, bounds=(0, None), method="highs")
    return grip, (float(result.fun) if result.status == 0 else None)


def can_push_up(cones: list[tuple]) -> bool:
    """Whether the hand's contacts on the object (:func:`contact_cones`) can, inside their
    friction cones, push it straight up (what lifting it against its weight needs; torques
    aside). False for fingertips that press on the object's top."""
    from scipy.optimize import nnls

    forces = [edge for _, _, _, cone, _ in cones for edge in cone]
    if not forces:
        return False
    _, residual = nnls(np.asarray(forces).T, np.array([0.0, 0.0, 1.0]))
    return residual < 1e-6


def _noted(notes: list[str]) -> str:
    return f" ({'; '.join(notes)})" if notes else ""


def _hand_change(positions: np.ndarray, hand: np.ndarray) -> int | None:
    """Index of the first sample reached by moving the hand alone (closing or opening), or None."""
    arm = np.ones(positions.shape[1], dtype=bool)
    arm[hand] = False
    for k in range(1, len(positions)):
        delta = np.abs(positions[k] - positions[k - 1])
        if delta[hand].max(initial=0.0) > 1e-9 and delta[arm].max(initial=0.0) <= 1e-12:
            return k
    return None


def _joint(spec, name: str, prefix: str) -> str:
    return name if spec.joint(name) is not None else prefix + name


def _interpolated(t: float, times: np.ndarray, positions: np.ndarray) -> np.ndarray:
    """The configuration at ``t`` s, linear between the trajectory's samples (np.interp's
    arithmetic for every joint at once; held at the ends)."""
    if t <= times[0]:
        return positions[0].copy()
    if t >= times[-1]:
        return positions[-1].copy()
    j = int(np.searchsorted(times, t, side="right")) - 1
    if times[j] == t:
        return positions[j].copy()
    slope = (positions[j + 1] - positions[j]) / (times[j + 1] - times[j])
    return slope * (t - times[j]) + positions[j]


_WATCHED, _IGNORED, _UNPLANNED, _PRESSED = 0, 1, 2, 3


def _contact_kinds(owners: list[str], supports: frozenset[str], contact_links: set[str]) -> np.ndarray:
    """(n, n) kind of a contact between owners i and j: ignored (the object on a support, which
    is not the robot's doing), unplanned (the object touching anything but the hand's contact
    links and the supports), pressed (the robot against a support: unplanned beyond 1 mm),
    else only watched for its depth."""
    kinds = np.full((len(owners), len(owners)), _WATCHED, dtype=np.int8)
    for i, a in enumerate(owners):
        for j, b in enumerate(owners):
            pair = {a, b}
            if OBJECT in pair and pair - {OBJECT} <= supports:
                kinds[i, j] = _IGNORED
            elif OBJECT in pair and not (pair - {OBJECT}) <= contact_links | supports:
                kinds[i, j] = _UNPLANNED
            elif pair & supports and OBJECT not in pair:
                kinds[i, j] = _PRESSED
    return kinds


def _owners(model, prefix: str, mujoco, supports: frozenset[str]) -> np.ndarray:
    """The owner (link without the hand prefix, ``object``, ``table`` or a scene object) of every geom."""
    from robots.model import geom_links

    owners = []
    for g, link in enumerate(geom_links(model, prefix)):
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or ""
        owner = name.split("/")[0] if "/" in name else name
        owners.append(owner if owner in supports or owner == OBJECT else link)
    return np.array(owners, dtype=object)


def _volume(primitive) -> float:
    s = primitive.size
    if primitive.kind == "sphere":
        return 4.0 / 3.0 * math.pi * s[0] ** 3
    if primitive.kind == "cylinder":
        return math.pi * s[0] ** 2 * 2 * s[1]
    if primitive.kind == "capsule":
        return math.pi * s[0] ** 2 * 2 * s[1] + 4.0 / 3.0 * math.pi * s[0] ** 3
    if primitive.kind == "ellipsoid":
        return 4.0 / 3.0 * math.pi * s[0] * s[1] * s[2]
    return 8.0 * s[0] * s[1] * s[2]
