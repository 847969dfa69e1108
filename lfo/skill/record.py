"""The skill record: one demonstration turned into a grasp-then-manipulate robot skill.

A versioned YAML (or JSON) document (``format: lfo-skill-record``, version 1) typed by
:class:`SkillRecord`: the demonstration (instruction, parse, image path and SHA-256, where
the object pose came from), the recognition (method, p(g|i), affordance match and
distribution, fused posterior, chosen grasp type, flags), the robot (with its robot file's
path and digest) and hand, the object and its pose, and an ordered list of skills (GRASP,
then the task's PICK/BRING/PLACE/ROTATE/WIPE/OPEN, then RELEASE) with their parameters
and waypoints, each with its IK solution. Units are SI, poses are in the robot base
frame, quaternions are (w, x, y, z). The JSON Schema for other tools,
``lfo/data/skill_record.schema.json``, is generated from these models
(``python -m lfo.skill.record``). Timings are written only when asked for.
"""

from __future__ import annotations

import hashlib
import json
import sys
from enum import StrEnum
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
import pinocchio as pin
from pydantic import Field, StrictBool, StrictStr, model_validator

from lfo import __version__
from lfo_base.atomic import write_atomic
from lfo_base.errors import InputError, NotFoundError
from lfo_base.models import (
    Count,
    FileModel,
    Name,
    NonNegative,
    Number,
    Positive,
    UnitQuaternion,
    UnitVec3,
    Vec3,
    field_error,
    parse_model,
)
from lfo_base.poses import pose_from_wxyz, quaternion_wxyz
from lfo_base.yamlio import dump_yaml, load_yaml_file, read_json_file

FORMAT = "lfo-skill-record"
VERSION = 1
SCHEMA_FILE = Path(__file__).resolve().parent.parent / "data" / "skill_record.schema.json"
Probability = Annotated[Number, Field(ge=0, le=1)]
Distribution = dict[Name, Probability]
Digest = Annotated[StrictStr, Field(pattern="^[0-9a-f]{64}$")]
Task = Literal["grasp", "pick", "bring", "place", "release", "open", "rotate", "pour", "wipe", "unknown"]


class Skill(StrEnum):
    """The skills of a record, in the Microsoft LfO vocabulary."""

    GRASP = "GRASP"
    PICK = "PICK"
    BRING = "BRING"
    PLACE = "PLACE"
    ROTATE = "ROTATE"
    WIPE = "WIPE"
    OPEN = "OPEN"
    RELEASE = "RELEASE"


def _none_left_out(value: Any) -> bool:
    return value is None


class PoseRecord(FileModel):
    """A pose in the robot base frame: position (m) and unit quaternion (w, x, y, z)."""

    position: Vec3
    quaternion_wxyz: UnitQuaternion

    @classmethod
    def of(cls, pose: pin.SE3) -> PoseRecord:
        """The pose as written in records (position to 1 um, quaternion to 1e-8)."""
        return cls(
            position=tuple(round(float(v), 6) for v in pose.translation),
            quaternion_wxyz=tuple(round(float(v), 8) for v in quaternion_wxyz(pose)),
        )

    def se3(self) -> pin.SE3:
        return pose_from_wxyz(self.position, self.quaternion_wxyz)


class IKRecord(FileModel):
    converged: StrictBool
    position_error_m: NonNegative
    rotation_error_rad: NonNegative
    iterations: Count = 0
    restarts: Count = 0
    backend: Literal["pinocchio", "mink"]
    reason: StrictStr | None = None
    seconds: NonNegative | None = Field(default=None, exclude_if=_none_left_out)  # only with --timings


class WaypointRecord(FileModel):
    name: Name
    pose: PoseRecord
    hand: Literal["open", "closed"]
    q: list[Number]  # every joint of the robot, in robot.joint_names order (rad or m)
    ik: IKRecord


class HandPosture(FileModel):
    joint_names: list[Name]
    positions: list[Number]  # rad or m
    efforts: list[NonNegative] | None = Field(default=None, exclude_if=_none_left_out)  # N or N m, 0: none given

    @model_validator(mode="after")
    def _lengths(self) -> HandPosture:
        for name in ("positions", "efforts"):
            values = getattr(self, name)
            if values is not None and len(values) != len(self.joint_names):
                raise field_error(name, f"has {len(values)} values for {len(self.joint_names)} joint names")
        return self


class Trajectory(FileModel):
    """A step's motion as a controller runs it: every joint (``robot.joint_names`` order, rad
    or m) at each time (s from the step's start), timed within the joints' limits."""

    times: list[NonNegative]
    positions: list[list[Number]]
    velocities: list[list[Number]]

    @model_validator(mode="after")
    def _consistent(self) -> Trajectory:
        if not len(self.times) == len(self.positions) == len(self.velocities):
            raise field_error("positions", "needs one position and one velocity per time")
        if any(b < a for a, b in zip(self.times, self.times[1:], strict=False)):
            raise field_error("times", "must not decrease")
        return self


class _Step(FileModel):
    waypoints: Annotated[list[WaypointRecord], Field(min_length=1)]
    trajectory: Trajectory | None = Field(default=None, exclude_if=_none_left_out)  # absent in infeasible plans


class GraspSkill(_Step):
    skill: Literal[Skill.GRASP]
    grasp_type: Name
    feix: Count
    coarse_class: Literal["Hook", "Power", "Precision"]
    grasp_class: Name
    approximated: StrictStr | None = None
    grip: StrictStr
    span_m: NonNegative
    approach_direction: UnitVec3
    standoff_m: NonNegative
    pregrasp_pose: PoseRecord
    grasp_pose: PoseRecord
    pregrasp_hand: HandPosture
    grasp_hand: HandPosture
    start_pose: PoseRecord | None = None  # the tool frame where the step's motion starts (home)
    # the squeeze a gripper's jaws may apply (N): the largest effort of a prismatic finger joint;
    # 0 where the hand's efforts are joint torques, which give no single contact force
    max_contact_force_n: NonNegative | None = None


class DetachSkill(_Step):
    """PICK (lift) or OPEN (pull along the approach)."""

    skill: Literal[Skill.PICK, Skill.OPEN]
    detach_direction: UnitVec3
    distance_m: NonNegative


class BringSkill(_Step):
    skill: Literal[Skill.BRING]
    destination_m: Vec3


class PlaceSkill(_Step):
    skill: Literal[Skill.PLACE]
    attach_direction: UnitVec3
    destination_m: Vec3


class RotateSkill(_Step):
    skill: Literal[Skill.ROTATE]
    rotation_axis: UnitVec3
    rotation_center_m: Vec3
    angle_rad: Number
    pour: StrictBool = False


class WipeSkill(_Step):
    skill: Literal[Skill.WIPE]
    stroke_direction: UnitVec3
    stroke_m: NonNegative


class ReleaseSkill(_Step):
    skill: Literal[Skill.RELEASE]
    depart_direction: UnitVec3
    distance_m: NonNegative


SkillStep = Annotated[
    GraspSkill | DetachSkill | BringSkill | PlaceSkill | RotateSkill | WipeSkill | ReleaseSkill,
    Field(discriminator="skill"),
]


class Units(FileModel):
    length: Literal["m"] = "m"
    angle: Literal["rad"] = "rad"
    time: Literal["s"] = "s"


class MatchCandidate(FileModel):
    key: Name
    score: Number


class MatchRecord(FileModel):
    """How an object name was found in the affordance database (see :mod:`lfo.matching`)."""

    query: StrictStr
    key: StrictStr | None
    method: StrictStr
    score: Number
    span: StrictStr | None = None
    matched: StrictStr | None = None
    candidates: list[MatchCandidate] = []


class ActionRecord(FileModel):
    verb: StrictStr | None
    task: Task
    object: StrictStr | None
    destination: StrictStr | None = None
    source: StrictStr | None = None
    others: list[StrictStr] = []


class ParseRecord(FileModel):
    """The parsed instruction (:meth:`lfo.parsing.ParsedInstruction.to_dict`)."""

    text: StrictStr
    verb: StrictStr | None
    task: Task
    object: StrictStr | None
    object_key: StrictStr | None = None
    attributes: list[StrictStr] = []
    destination: StrictStr | None = None
    source: StrictStr | None = None
    instrument: StrictStr | None = None
    laterality: Literal["left", "right"] | None = None
    object_match: MatchRecord | None = None
    destination_match: MatchRecord | None = None
    actions: list[ActionRecord] = []


class ImageRecord(FileModel):
    path: StrictStr
    sha256: Digest
    hand_box: tuple[Number, Number, Number, Number] | None = Field(default=None, exclude_if=_none_left_out)  # px


class Demonstration(FileModel):
    instruction: StrictStr
    parse: ParseRecord
    image: ImageRecord | None
    object_pose_source: StrictStr


class ImageEvidence(FileModel):
    """The image's reliability check: its out-of-distribution score, the model's threshold,
    p(no hand) where the model has a no-hand head (lfo.recognition.presence), and the verdict."""

    score: NonNegative
    threshold: NonNegative
    p_no_hand: Probability | None = None
    reliable: StrictBool


class HandSeen(FileModel):
    """Which hand the image shows (lfo.recognition.laterality): left, right, unsure (between the
    head's thresholds) or unknown (unreliable image); a left hand was mirrored for recognition."""

    hand: Literal["left", "right", "unsure", "unknown"]
    p_left: Probability
    mirrored: StrictBool


class Recognition(FileModel):
    model: StrictStr | None = None
    # varied-only / uniform-only: the image evidence was unreliable, the affordance alone answered
    method: Literal["cnn", "cnn+varied", "cnn+uniform", "varied-only", "uniform-only", "given"]
    kind: Literal["varied", "uniform"] | None = None
    p_image: Distribution
    match: MatchRecord | None = None
    affordance: Distribution | None = None
    posterior: Distribution
    grasp_type: Name
    flags: list[StrictStr] = []
    image_evidence: ImageEvidence | None = None  # None: no image, or a model without a calibration
    laterality: HandSeen | None = None  # None: no image, or a model without a laterality head


class RobotRecord(FileModel):
    name: Name
    hand: Name  # the hand of the grasp map (its ``hand:`` name)
    tool_frame: Name
    base_link: Name | None = None  # the URDF link the record's frame is (None: a record written before it was kept)
    ee_parent_link: Name | None = None  # the link MoveIt's end effector hangs from
    tool_in_ee_parent: PoseRecord | None = None  # the tool frame in that link (fixed)
    joint_names: list[Name]  # the order of every waypoint's q
    laterality: Literal["right", "left"] = "right"
    file: StrictStr | None = None  # the robot file, as given (None: a shipped robot, by name)
    digest: Digest | None = None  # SHA-256 of the robot file and its URDFs when the record was made


class ObjectRecord(FileModel):
    key: Name
    shape: Name
    size_m: Vec3
    pose: PoseRecord  # object frame in the robot base frame
    table_height_m: Number


class SceneObjectRecord(FileModel):
    """Another object of the scene: what the instruction may call it, its catalog stand-in, its pose."""

    name: Name
    key: Name
    pose: PoseRecord  # its frame (the bottom of the stand-in) in the robot base frame


class ClauseRecord(FileModel):
    """One verb clause of the instruction and what became of it: planned, or not and why."""

    verb: StrictStr | None
    task: Task
    object: StrictStr | None
    destination: StrictStr | None = None  # as said ("the plate")
    destination_m: Vec3 | None = None  # where the object was planned to go (m, base frame)
    destination_from: Literal["scene object", "scene destination", "default spot"] | None = None
    planned: StrictBool
    reason: StrictStr | None = None  # why not (or how, for an unknown verb)


class RejectedCandidate(FileModel):
    rank: Count
    candidate: StrictStr
    reason: StrictStr
    links: list[Name] = []  # the links (and obstacles) that collide where it failed
    q: list[Number] | None = None  # the configuration where it failed (robot.joint_names order)


class GraspQuality(FileModel):
    """The grasp in physics once closed: contact points and links of the hand on the object, the
    Ferrari-Canny epsilon (0: the contacts cannot resist every wrench), the grip (the sum of the
    contacts' normal forces, N) and the least grip with which those contacts could hold the
    object's weight (N; None where none can; both absent in records written before they were kept)."""

    contacts: Count
    links: list[Name]
    epsilon: NonNegative
    grip_n: NonNegative | None = None
    weight_grip_n: NonNegative | None = None

    def grip_words(self) -> str:
        """The grip against the least that holds the weight there, for people ("" where unknown)."""
        if self.grip_n is None or not self.contacts:
            return ""
        if self.weight_grip_n is None:
            return f"a grip of {self.grip_n:.1f} N where no grip can hold its weight"
        return f"a grip of {self.grip_n:.1f} N where its weight needs {self.weight_grip_n:.1f} N"


class PhysicsStep(FileModel):
    skill: Skill
    ok: StrictBool
    problem: StrictStr | None = None
    checks: dict[Name, Number | StrictBool] = {}


class PhysicsVariantOutcome(FileModel):
    """The execution under one of the physics model's stress variants (:data:`lfo.skill.simulate.STRESS`),
    or, ``required`` false, under MuJoCo's defaults throughout (:data:`lfo.skill.simulate.SOLVER_DEFAULTS`,
    with how far the lift raised the object, m; absent in records written before 2026-12-17)."""

    name: StrictStr
    success: StrictBool
    reason: StrictStr | None = None
    required: StrictBool = True
    lifted_m: Number | None = None


class PhysicsSolver(FileModel):
    """The MuJoCo settings the check ran with (:func:`lfo.skill.simulate.solver_settings`): what
    another simulation must match to reproduce its verdict. Friction: sliding, torsional (m),
    rolling (m); ``object_solref``: time constant (s), damping ratio; servo stiffness in
    N m/rad (arm, hand) and N/m (prismatic finger)."""

    engine: StrictStr
    timestep_s: Positive
    integrator: Literal["implicitfast", "implicit", "euler", "rk4"]
    cone: Literal["elliptic", "pyramidal"]
    impratio: Positive
    robot_gravity_compensated: StrictBool
    friction: tuple[NonNegative, NonNegative, NonNegative]
    object_solref: tuple[Positive, Positive]
    object_solimp: tuple[Number, Number, Number, Number, Number]
    servo_kp: dict[Name, Positive]
    # since 2026-12-17 (absent before: false and none): a prismatic finger's servo aimed past
    # the closed posture by its effort over its stiffness, so that it presses with its effort;
    # a URDF mimic joint held to its leader by a joint equality of this solref
    prismatic_fingers_press_with_effort: StrictBool = False
    mimic_solref: tuple[Positive, Positive] | None = None


class PhysicsCheck(FileModel):
    """The record executed in MuJoCo physics (:mod:`lfo.skill.simulate`): the nominal model's
    outcome, and the stress variants run after a nominal success (``success`` needs them all),
    with the solver settings (absent in records written before they were kept)."""

    success: StrictBool
    reason: StrictStr | None
    max_penetration_m: NonNegative
    unexpected_contacts: list[StrictStr]
    seconds_simulated: NonNegative
    grasp_quality: GraspQuality
    steps: list[PhysicsStep]
    variants: list[PhysicsVariantOutcome] = []
    solver: PhysicsSolver | None = None


class Verification(FileModel):
    """How the plan was checked: collisions along every path, and (unless switched off) physics."""

    collision_free: StrictBool
    clearance_m: Number | None = None  # the smallest distance along the chosen paths (m, at most 0.02)
    physics: PhysicsCheck | None = None  # None: not simulated (--no-physics)


class SkillRecord(FileModel):
    """A skill record; see the module docstring."""

    format: Literal["lfo-skill-record"] = FORMAT
    version: Literal[1] = VERSION
    units: Units = Units()
    quaternion_order: Literal["wxyz"] = "wxyz"
    frame: Name  # the robot base frame every pose is expressed in: its URDF link (robot.base_link)
    created_by: StrictStr = f"lfo {__version__}"
    demonstration: Demonstration
    recognition: Recognition
    robot: RobotRecord
    object: ObjectRecord
    scene_objects: list[SceneObjectRecord] = []
    clauses: list[ClauseRecord] = []  # every clause of the instruction, planned or not
    feasible: StrictBool
    flags: list[StrictStr] = []
    rejected_candidates: list[RejectedCandidate] = []
    skills: list[SkillStep]
    verification: Verification | None = None
    timings: dict[Name, NonNegative] | None = Field(default=None, exclude_if=_none_left_out)  # s, with --timings

    @model_validator(mode="after")
    def _one_grasp(self) -> SkillRecord:
        grasps = [i for i, s in enumerate(self.skills) if s.skill is Skill.GRASP]
        if len(grasps) > 1:
            raise field_error(("skills", grasps[1]), "a record holds at most one GRASP")
        if self.feasible and grasps != [0]:
            raise field_error("skills", "a feasible record starts with its GRASP")
        return self

    @property
    def grasp(self) -> GraspSkill | None:
        """The GRASP skill (None in an infeasible record)."""
        return next((s for s in self.skills if s.skill is Skill.GRASP), None)

    def first(self, skill: Skill):
        """The first step of kind ``skill``, or None."""
        return next((s for s in self.skills if s.skill is skill), None)

    def to_data(self) -> dict:
        """Plain data (lists, numbers, text) as written to YAML and JSON."""
        return self.model_dump(mode="json", by_alias=True)


def sha256_of(path: str | Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def validate(data: Any, source: str) -> SkillRecord:
    """``data`` (plain YAML/JSON data) as a record; the first problem is reported with its field path."""
    if isinstance(data, SkillRecord):
        return data
    if not isinstance(data, dict):
        raise InputError(f"{source}: not a skill record (expected a mapping)")
    return parse_model(SkillRecord, data, source)


def record_text(record: SkillRecord, name: str | Path) -> str:
    """The record as the file ``name`` holds it: JSON for ``.json``, else YAML."""
    data = record.to_data()
    return json.dumps(data, indent=2) + "\n" if Path(name).suffix.lower() == ".json" else dump_yaml(data)


def save_record(record: SkillRecord, path: str | Path) -> Path:
    """Write atomically: JSON for ``.json``, else YAML."""
    return write_atomic(path, record_text(record, path))


def load_record(path: str | Path) -> SkillRecord:
    """Load and validate a record (YAML or JSON)."""
    path = Path(path)
    data = read_json_file(str(path), "skill record") if path.suffix.lower() == ".json" else load_yaml_file(path)
    return validate(data, str(path))


def record_robot(record: SkillRecord, record_path: str | Path | None = None, warn=None):
    """The robot a record was made for: the shipped robot it names, or its robot file, looked for
    as recorded, then relative to the record's folder, then by name in that folder. ``warn`` is
    told when the file changed since the record was made; a robot whose joints are not the
    record's is refused."""
    from robots.model import load_robot

    given = record.robot.file
    if given is None:
        robot = load_robot(record.robot.name)
    else:
        folder = Path(record_path).parent if record_path is not None else None
        places = [Path(given)] + ([folder / given, folder / Path(given).name] if folder is not None else [])
        path = next((p for p in places if p.is_file()), None)
        if path is None:
            raise NotFoundError(f"robot file {given} of the record does not exist")
        robot = load_robot(path)
    if record.robot.digest is not None and robot.digest != record.robot.digest and warn is not None:
        where = given or f"of the shipped robot {record.robot.name!r}"
        warn(f"robot file {where} has changed since the record was made; using it as it is now")
    if robot.joint_names != list(record.robot.joint_names):
        raise InputError(f"robot {robot.name!r} now has other joints than the record's: it cannot show this record")
    return robot


def record_object(record: SkillRecord):
    """The record's object: the catalog's, stretched to the recorded size, or the generic stand-in."""
    from grasp_map.catalog import default_catalog, generic_object

    catalog, key = default_catalog(), record.object.key
    if key not in catalog:
        return generic_object(key)
    return catalog[key].scaled(tuple(float(a / b) for a, b in zip(record.object.size_m, catalog[key].size, strict=True)))


def record_scene(record: SkillRecord):
    """The record's scene: the object's pose and table, and the destination of a PLACE or BRING."""
    from lfo.skill.scene import Scene, SceneObject

    carry = record.first(Skill.PLACE) or record.first(Skill.BRING)
    destination = None if carry is None else np.asarray(carry.destination_m, dtype=float)
    others = tuple(SceneObject(o.name, o.key, o.pose.se3()) for o in record.scene_objects)
    return Scene(
        record.object.key, record.object.pose.se3(), record.object.table_height_m, destination=destination, objects=others
    )


def json_schema() -> dict:
    """The JSON Schema (draft 2020-12) of :class:`SkillRecord`, as shipped in ``SCHEMA_FILE``."""
    schema = SkillRecord.model_json_schema(mode="serialization")
    return {"$schema": "https://json-schema.org/draft/2020-12/schema", **schema}


if __name__ == "__main__":  # python -m lfo.skill.record: write the shipped JSON Schema
    write_atomic(SCHEMA_FILE, json.dumps(json_schema(), indent=1, sort_keys=True) + "\n", backup=False)
    print(f"wrote {SCHEMA_FILE}", file=sys.stderr)
