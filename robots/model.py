"""Robot models: a Pinocchio model (kinematics only) and a MuJoCo model from the same URDFs.

A robot is described by a robot file (``format: lfo-robot``; the shipped ones are in
``robots/data/``): the arm's URDF (an example-robot-data model by name, or a URDF file
relative to the robot file), the arm and hand joints, the tool frame used for grasping,
the home posture, optional narrower joint limits, the hand's grasp map (a shipped map by
name, or a file relative to the robot file), and for a composed robot the hand's URDF and
its mount on the arm. Configurations ``q`` are Pinocchio's (``model.nq``); joints are
mapped between Pinocchio and MuJoCo by name, never by index. Poses are ``pin.SE3`` in the
robot base frame (m).
"""

from __future__ import annotations

import hashlib
import math
import os
import re
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field, replace
from importlib import resources
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
import pinocchio as pin
from pydantic import AfterValidator, Field, StrictStr, ValidationInfo, field_validator, model_validator

from lfo_base.errors import InputError, NotFoundError, ValidationError
from lfo_base.mj import import_mujoco
from lfo_base.models import FileModel, Name, Number, RotationRows, Vec3, parse_model, relative_file
from lfo_base.poses import make_pose, quaternion_wxyz
from lfo_base.yamlio import parse_yaml, read_user_text

FORMAT = "lfo-robot"
_IDENTITY = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))


def _folder(info: ValidationInfo) -> Path | None:
    return (info.context or {}).get("folder")


def _no_model_and_urdf(model: str | None, urdf: str | None, what: str) -> None:
    if (model is None) == (urdf is None):
        raise ValueError(f"{what} needs exactly one of 'model' (an example-robot-data name) and 'urdf' (a file)")


class Mount(FileModel):
    """Where the hand's root link sits on the arm's parent frame: position (m) and rotation rows."""

    position: Vec3 = (0.0, 0.0, 0.0)
    rotation: RotationRows = _IDENTITY

    def pose(self) -> pin.SE3:
        return make_pose(self.rotation, self.position)


def _existing_urdf(value: str, info: ValidationInfo) -> str:
    relative_file(value, _folder(info), "URDF")
    return value


UrdfFile = Annotated[Name, AfterValidator(_existing_urdf)]  # a URDF file, relative to the robot file


class Attachment(FileModel):
    """A hand (its own URDF) mounted on a frame of the arm."""

    model: Name | None = None  # example-robot-data loader name
    urdf: UrdfFile | None = None
    parent_frame: Name
    mount: Mount = Mount()

    @model_validator(mode="after")
    def _one_source(self) -> Attachment:
        _no_model_and_urdf(self.model, self.urdf, "the attached hand")
        return self


class RobotFile(FileModel):
    """A robot file as written (see the shipped ``robots/data/*.yaml``)."""

    format: Literal["lfo-robot"]
    version: Literal[1]
    name: Name
    description: StrictStr = ""
    model: Name | None = None  # example-robot-data loader name
    urdf: UrdfFile | None = None
    arm_joints: Annotated[list[Name], Field(min_length=1)]
    hand_joints: list[Name] = []
    tool_frame: Name
    # The link MoveIt's end effector hangs from (Grasp.grasp_pose is of this link). Default: the
    # SRDF's end_effector parent_link, else the attached hand's parent_frame, else the tool frame.
    ee_parent_link: Name | None = None
    hand: Name | None = None  # a shipped grasp map's name, or a grasp-map file relative to this file
    home: Literal["srdf"] | dict[Name, Number] = "srdf"
    limits: Literal["urdf"] | dict[Name, tuple[Number, Number]] = "urdf"
    attach: Attachment | None = None
    # link pairs never checked for self-collision, beyond the arm's SRDF (an attached hand's own, say)
    disabled_collisions: list[tuple[Name, Name]] = []

    @field_validator("hand")
    @classmethod
    def _hand_file_exists(cls, value: str | None, info: ValidationInfo) -> str | None:
        if value is not None and is_file_reference(value):
            relative_file(value, _folder(info), "grasp map")
        return value

    @field_validator("limits")
    @classmethod
    def _ordered_limits(cls, value):
        for joint, (lower, upper) in ({} if value == "urdf" else value).items():
            if not lower < upper:
                raise ValueError(f"joint {joint!r}: lower limit {lower:g} is not below upper {upper:g}")
        return value

    @model_validator(mode="after")
    def _consistent(self) -> RobotFile:
        _no_model_and_urdf(self.model, self.urdf, "the robot")
        joints = self.arm_joints + self.hand_joints
        twice = sorted({j for j in joints if joints.count(j) > 1})
        if twice:
            raise ValueError(f"joint {twice[0]!r} is listed twice")
        if self.home == "srdf" and self.model is None:
            raise ValueError("home 'srdf' needs an example-robot-data model; give the home posture joint by joint")
        return self


def is_file_reference(value: str) -> bool:
    """Whether a name in a robot file is a file path (it has a folder or a YAML suffix) rather than a name."""
    return value.endswith((".yaml", ".yml")) or "/" in value or os.sep in value


@dataclass(frozen=True)
class HandMount:
    model: str  # what the hand is built from, for people: "example-robot-data NAME" or the URDF's path
    urdf: Path
    parent_frame: str
    mount: pin.SE3


@dataclass(frozen=True)
class RobotSpec:
    """A robot file resolved: absolute URDF paths, the hand's grasp map as a name or a file."""

    name: str
    description: str
    model: str  # what the arm is built from, for people: "example-robot-data NAME" or the URDF's path
    urdf: Path
    srdf: Path | None
    srdf_posture: str | None
    arm_joints: tuple[str, ...]
    hand_joints: tuple[str, ...]
    tool_frame: str
    ee_parent_link: str  # the link MoveIt's end effector hangs from
    hand: str | Path | None
    home: str | dict[str, float]
    limits: dict[str, tuple[float, float]]
    attach: HandMount | None
    disabled_collisions: tuple[tuple[str, str], ...]  # link pairs left out of self-collision checks
    source: str  # how errors name the file
    file: Path | None  # the user's robot file as given (records keep it so); None for a shipped robot
    digest: str  # SHA-256 of the robot file and every URDF it builds from


def _urdf_of(loader_name: str, source: str, where: str) -> tuple[Path, Path | None, str | None]:
    """(URDF path, SRDF path or None, SRDF posture name) of an example-robot-data robot."""
    from example_robot_data.robots_loader import ROBOTS
    from example_robot_data.utils import getModelPath

    if loader_name not in ROBOTS:
        raise ValidationError(source, None, where, f"example-robot-data has no robot {loader_name!r}")
    loader = ROBOTS[loader_name]
    relative = os.path.join(loader.path, loader.urdf_subpath, loader.urdf_filename)
    root = Path(getModelPath(relative))
    urdf = root / relative
    srdf = None
    if getattr(loader, "srdf_filename", ""):
        srdf = root / loader.path / getattr(loader, "srdf_subpath", "srdf") / loader.srdf_filename
    return urdf, srdf if srdf and srdf.exists() else None, getattr(loader, "ref_posture", None)


def _erd(name: str) -> str:
    return f"example-robot-data {name}"


def parse_spec(data: Any, source: str, folder: Path | None = None, text: str | None = None) -> RobotSpec:
    """A robot file's data resolved into a :class:`RobotSpec`.

    ``folder`` anchors relative paths (the robot file's folder); ``text``, the file as read,
    goes into the digest (without it, the data's repr does).
    """
    raw = parse_model(RobotFile, data, source, context={"folder": folder})
    srdf = posture = None
    if raw.model is not None:
        urdf, srdf, posture = _urdf_of(raw.model, source, "model")
    else:
        urdf = relative_file(raw.urdf, folder, "URDF")
    attach = None
    if raw.attach is not None:
        if raw.attach.model is not None:
            hand_urdf, what = _urdf_of(raw.attach.model, source, "attach.model")[0], _erd(raw.attach.model)
        else:
            hand_urdf, what = relative_file(raw.attach.urdf, folder, "URDF"), raw.attach.urdf
        attach = HandMount(what, hand_urdf, raw.attach.parent_frame, raw.attach.mount.pose())
    hand: str | Path | None = raw.hand
    if raw.hand is not None and is_file_reference(raw.hand):
        hand = relative_file(raw.hand, folder, "grasp map").resolve()
    digest = hashlib.sha256((text if text is not None else repr(data)).encode("utf-8"))
    for path in (urdf, attach.urdf if attach else None):
        if path is not None:
            digest.update(path.read_bytes())
    return RobotSpec(
        name=raw.name,
        description=raw.description,
        model=_erd(raw.model) if raw.model is not None else raw.urdf,
        urdf=urdf,
        srdf=srdf,
        srdf_posture=posture,
        arm_joints=tuple(raw.arm_joints),
        hand_joints=tuple(raw.hand_joints),
        tool_frame=raw.tool_frame,
        ee_parent_link=raw.ee_parent_link
        or _srdf_end_effector_parent(srdf)
        or (attach.parent_frame if attach else raw.tool_frame),
        hand=hand,
        home=raw.home,
        limits={} if raw.limits == "urdf" else {j: (float(lo), float(hi)) for j, (lo, hi) in raw.limits.items()},
        attach=attach,
        disabled_collisions=_srdf_disabled_pairs(srdf) + tuple(tuple(p) for p in raw.disabled_collisions),
        source=source,
        file=None,
        digest=digest.hexdigest(),
    )


def _srdf_disabled_pairs(srdf: Path | None) -> tuple[tuple[str, str], ...]:
    """The ``disable_collisions`` link pairs of an SRDF (none without one)."""
    if srdf is None:
        return ()
    pairs = ET.parse(srdf).getroot().iter("disable_collisions")
    return tuple((e.get("link1", ""), e.get("link2", "")) for e in pairs)


def _srdf_end_effector_parent(srdf: Path | None) -> str | None:
    """The ``parent_link`` of an SRDF's first ``end_effector`` (None without one)."""
    if srdf is None:
        return None
    element = ET.parse(srdf).getroot().find("end_effector")
    return None if element is None else element.get("parent_link")


def robot_names() -> list[str]:
    folder = resources.files("robots").joinpath("data")
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".yaml"))


def load_spec(name_or_path: str | os.PathLike) -> RobotSpec:
    """A shipped robot by name, or a robot file by path (anything with a folder or a .yaml suffix)."""
    name = str(name_or_path)
    if is_file_reference(name):
        path = Path(name).expanduser()
        text = read_user_text(path)
        spec = parse_spec(parse_yaml(text, name), name, path.resolve().parent, text)
        return replace(spec, file=path)
    if name not in robot_names():
        raise NotFoundError(f"unknown robot {name!r} (known: {', '.join(robot_names())}; or give a robot file)")
    source = f"robots/data/{name}.yaml"
    text = resources.files("robots").joinpath("data", f"{name}.yaml").read_text(encoding="utf-8")
    return parse_spec(parse_yaml(text, source), source, None, text)


@dataclass
class Robot:
    """A robot's kinematics. ``model`` is Pinocchio's; ``q`` is (model.nq,)."""

    spec: RobotSpec
    model: Any
    arm_q: np.ndarray  # indices into q of the arm joints, in spec order
    hand_q: np.ndarray  # indices into q of the hand joints, in spec order
    arm_v: np.ndarray  # indices into v (tangent space) of the arm joints
    tool_frame_id: int
    home: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    base_link: str  # the URDF link the base frame is: the parent link of the first arm joint
    tool_in_ee_parent: pin.SE3  # the tool frame in the end effector's parent link (a fixed transform)
    _mujoco: Any = field(default=None, repr=False)

    @property
    def name(self) -> str:
        return self.spec.name

    @property
    def digest(self) -> str:
        """SHA-256 of the robot file and its URDFs: what caches of this robot are keyed on."""
        return self.spec.digest

    @property
    def joint_names(self) -> list[str]:
        """Every joint of the model, in the order of ``q``."""
        return [self.model.names[j] for j in range(1, self.model.njoints)]

    def frame_id(self, frame: str | None) -> int:
        if frame is None:
            return self.tool_frame_id
        if not self.model.existFrame(frame):
            names = sorted({f.name for f in self.model.frames if f.name != "universe"})
            raise NotFoundError(f"robot {self.name!r} has no frame {frame!r} (frames: {', '.join(names)})")
        return self.model.getFrameId(frame)

    def fk(self, q: np.ndarray, frame: str | None = None) -> pin.SE3:
        """Pose of ``frame`` (default: the tool frame) in the base frame at ``q``."""
        data = self.model.createData()
        fid = self.frame_id(frame)
        pin.framesForwardKinematics(self.model, data, np.asarray(q, dtype=float))
        return data.oMf[fid].copy()

    def is_prismatic(self, joint: str) -> bool:
        """Whether ``joint`` slides (its position in m, its effort in N) rather than turns."""
        kind = self.model.joints[self.model.getJointId(joint)].shortname()
        return re.fullmatch(r"JointModel(P[XYZ]|PrismaticUnaligned)", kind) is not None

    def effort_limit(self, joint: str) -> float:
        """The URDF's effort limit of ``joint``: N for a sliding joint, N m for a turning one."""
        model = self.model
        return float(model.effortLimit[model.idx_vs[model.getJointId(joint)]])

    def with_hand(self, q: np.ndarray, hand: dict[str, float] | None) -> np.ndarray:
        """``q`` with the named hand joints set (rad or m)."""
        q = np.array(q, dtype=float)
        for name, value in (hand or {}).items():
            if name not in self.spec.hand_joints:
                raise NotFoundError(
                    f"robot {self.name!r} has no hand joint {name!r} (hand joints: {', '.join(self.spec.hand_joints)})"
                )
            i = self.hand_q[self.spec.hand_joints.index(name)]
            if not (math.isfinite(value) and self.lower[i] - 1e-9 <= value <= self.upper[i] + 1e-9):
                raise InputError(
                    f"hand joint {name!r} = {value:g} is outside its limits [{self.lower[i]:g}, {self.upper[i]:g}]"
                )
            q[i] = value
        return q

    def nearest_turn(self, q: np.ndarray, reference: np.ndarray) -> np.ndarray:
        """``q`` with each revolute arm joint moved by whole turns (2 pi rad) to the equivalent
        angle nearest ``reference`` inside its limits: the same pose, the shortest joint motion
        from ``reference`` (a UR joint spans two turns, so IK may land a turn away)."""
        q = np.array(q, dtype=float)
        for name, i in zip(self.spec.arm_joints, self.arm_q, strict=True):
            if self.is_prismatic(name):
                continue
            turns = np.round((reference[i] - q[i]) / (2 * math.pi))
            for shift in (turns, turns - np.sign(turns)):  # the nearest, else one turn less if outside
                moved = q[i] + 2 * math.pi * shift
                if self.lower[i] <= moved <= self.upper[i]:
                    q[i] = moved
                    break
        return q

    def in_limits(self, q: np.ndarray, tol: float = 1e-9) -> bool:
        return not ((q < self.lower - tol).any() or (q > self.upper + tol).any())

    def joint_table(self) -> list[dict]:
        rows = []
        for role, names, index in (
            ("arm", self.spec.arm_joints, self.arm_q),
            ("hand", self.spec.hand_joints, self.hand_q),
        ):
            for name, i in zip(names, index, strict=True):
                rows.append(
                    {
                        "joint": name,
                        "role": role,
                        "lower": float(self.lower[i]),
                        "upper": float(self.upper[i]),
                        "home": float(self.home[i]),
                    }
                )
        return rows

    def mujoco(self):
        """The MuJoCo model of the same robot (built on first use): (MjModel, joint name -> qpos address, prefix)."""
        if self._mujoco is None:
            self._mujoco = build_mujoco(self.spec)
        return self._mujoco


_robots: dict[tuple[str, str], Robot] = {}


def load_robot(name_or_path: str | os.PathLike) -> Robot:
    """A robot by name (``lfo robots list``) or robot file; built once per content.

    The robot file and its URDFs are read on every call and the robot is rebuilt when
    their content changed, so an edited file is never served stale.
    """
    spec = load_spec(name_or_path)
    key = (spec.digest, str(spec.file))
    if key not in _robots:
        _robots[key] = _build(spec)
    return _robots[key]


def _build(spec: RobotSpec) -> Robot:
    model = pin.buildModelFromUrdf(str(spec.urdf))
    if spec.attach is not None:
        hand = pin.buildModelFromUrdf(str(spec.attach.urdf))
        if not model.existFrame(spec.attach.parent_frame):
            raise ValidationError(spec.source, None, "attach.parent_frame", f"the arm has no frame {spec.attach.parent_frame!r}")
        model = pin.appendModel(model, hand, model.getFrameId(spec.attach.parent_frame), spec.attach.mount)
    for role, joints in (("arm_joints", spec.arm_joints), ("hand_joints", spec.hand_joints)):
        for joint in joints:
            if not model.existJointName(joint):
                raise ValidationError(spec.source, None, role, f"the model has no joint {joint!r}")
            if model.nqs[model.getJointId(joint)] != 1:
                raise ValidationError(spec.source, None, role, f"joint {joint!r} is not a 1-DoF joint")
    if not model.existFrame(spec.tool_frame):
        raise ValidationError(spec.source, None, "tool_frame", f"the model has no frame {spec.tool_frame!r}")
    lower, upper = model.lowerPositionLimit.copy(), model.upperPositionLimit.copy()
    _narrow_limits(spec, model, lower, upper)
    home = np.clip(_home(spec, model), lower, upper)

    def q_index(names):
        return np.asarray([model.idx_qs[model.getJointId(n)] for n in names], dtype=int)

    arm_v = np.asarray([model.idx_vs[model.getJointId(n)] for n in spec.arm_joints], dtype=int)
    return Robot(
        spec,
        model,
        q_index(spec.arm_joints),
        q_index(spec.hand_joints),
        arm_v,
        model.getFrameId(spec.tool_frame),
        home,
        lower,
        upper,
        _base_link(spec, model),
        _tool_in_ee_parent(spec, model),
    )


def _base_link(spec: RobotSpec, model) -> str:
    """The link whose frame is the model's base frame: the first arm joint's parent link, where
    it sits at the model's origin (it does on every example-robot-data arm), else the root."""
    parent = model.frames[model.frames[model.getFrameId(spec.arm_joints[0])].parentFrame]
    data = model.createData()
    pin.framesForwardKinematics(model, data, pin.neutral(model))
    at_origin = data.oMf[model.getFrameId(parent.name)].isIdentity(1e-9)
    return parent.name if at_origin and parent.type == pin.FrameType.BODY else model.frames[1].name


def _tool_in_ee_parent(spec: RobotSpec, model) -> pin.SE3:
    """The tool frame's pose in the end effector's parent link; both must ride on one joint."""
    if not model.existFrame(spec.ee_parent_link):
        raise ValidationError(spec.source, None, "ee_parent_link", f"the model has no link {spec.ee_parent_link!r}")
    parent, tool = (model.frames[model.getFrameId(name)] for name in (spec.ee_parent_link, spec.tool_frame))
    if parent.parentJoint != tool.parentJoint:
        raise ValidationError(
            spec.source, None, "ee_parent_link", f"link {parent.name!r} moves against the tool frame {tool.name!r}"
        )
    return parent.placement.actInv(tool.placement)


def _home(spec: RobotSpec, model) -> np.ndarray:
    home = pin.neutral(model)
    if spec.home == "srdf":
        if spec.srdf is None or spec.srdf_posture is None:
            raise ValidationError(spec.source, None, "home", "the model has no SRDF posture; list the joints")
        pin.loadReferenceConfigurations(model, str(spec.srdf), False)
        return np.array(model.referenceConfigurations[spec.srdf_posture])
    for joint, value in spec.home.items():
        if not model.existJointName(joint):
            raise ValidationError(spec.source, None, f"home.{joint}", "is not a joint of the model")
        home[model.idx_qs[model.getJointId(joint)]] = float(value)
    return home


def _narrow_limits(spec: RobotSpec, model, lower: np.ndarray, upper: np.ndarray) -> None:
    """Apply the robot file's ``limits`` (within the URDF's) to ``lower``/``upper`` in place."""
    for joint, (lo, hi) in spec.limits.items():
        if joint not in spec.arm_joints + spec.hand_joints:
            raise ValidationError(spec.source, None, f"limits.{joint}", "is not an arm or hand joint of the robot")
        i = model.idx_qs[model.getJointId(joint)]
        if lo < lower[i] - 1e-9 or hi > upper[i] + 1e-9:
            raise ValidationError(
                spec.source,
                None,
                f"limits.{joint}",
                f"[{lo:g}, {hi:g}] is outside the URDF's limits [{lower[i]:g}, {upper[i]:g}]",
            )
        lower[i], upper[i] = lo, hi


# -- MuJoCo --------------------------------------------------------------------------------
def _kinematic_urdf(urdf: Path, geometry: bool = False, inertia: bool = False) -> str:
    """The URDF with visuals removed, inertials too unless ``inertia`` (for physics), collisions
    too unless ``geometry``, and MuJoCo compiler options that keep every link (also fixed ones
    such as tool frames) as a body. With ``geometry`` the collision meshes' paths are resolved,
    so MuJoCo can collide and draw the robot (the visual meshes are COLLADA, which MuJoCo
    cannot read); MuJoCo collides meshes as their convex hulls."""
    tree = ET.parse(urdf)
    root = tree.getroot()
    removed = ("visual",) + (() if inertia else ("inertial",)) + (() if geometry else ("collision",))
    for link in root.findall("link"):
        for tag in removed:
            for element in link.findall(tag):
                link.remove(element)
        for mesh in link.iter("mesh"):
            mesh.set("filename", str(_mesh_path(mesh.get("filename", ""), urdf.parent)))
    for element in root.findall("mujoco"):
        root.remove(element)
    extension = ET.SubElement(root, "mujoco")
    ET.SubElement(
        extension,
        "compiler",
        boundmass="0.001",
        boundinertia="1e-6",
        fusestatic="false",
        discardvisual="true",
        balanceinertia="true",
    )
    return ET.tostring(root, encoding="unicode")


_ERD_PACKAGE = "package://example-robot-data/robots/"


def _mesh_path(name: str, folder: Path) -> Path:
    """A URDF mesh reference as a file: example-robot-data's ``package://`` URIs, else relative to the URDF."""
    if name.startswith(_ERD_PACKAGE):
        from example_robot_data.utils import getModelPath

        relative = name[len(_ERD_PACKAGE) :]
        return Path(getModelPath(relative)) / relative
    return Path(name) if Path(name).is_absolute() else folder / name


def _spec_from_urdf(urdf: Path, geometry: bool = False, inertia: bool = False):
    mujoco = import_mujoco()

    text = _kinematic_urdf(urdf, geometry, inertia)
    # MjSpec.from_string needs a file-free URDF: no mesh references remain after the stripping.
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / urdf.name
        path.write_text(text)
        return mujoco.MjSpec.from_file(str(path))


_specs: dict[tuple, tuple] = {}


def robot_spec(spec: RobotSpec, geometry: bool = False, inertia: bool = False):
    """(MjSpec, hand prefix) of the robot, hand attached; ``geometry`` keeps the collision shapes
    (to collide and draw), ``inertia`` the URDF's masses (for physics). The caller may edit the
    spec: it is a copy of one parsed once per robot content (every plan builds worlds from it)."""
    key = (spec.digest, geometry, inertia)
    if key not in _specs:
        _specs[key] = _parsed_spec(spec, geometry, inertia)
    parsed, prefix = _specs[key]
    return parsed.copy(), prefix


def _parsed_spec(spec: RobotSpec, geometry: bool, inertia: bool):
    arm = _spec_from_urdf(spec.urdf, geometry, inertia)
    prefix = ""
    if spec.attach is not None:
        hand = _spec_from_urdf(spec.attach.urdf, geometry, inertia)
        parent = arm.body(spec.attach.parent_frame)
        if parent is None:
            raise ValidationError(spec.source, None, "attach.parent_frame", "no such body in the MuJoCo model")
        mount = spec.attach.mount
        frame = parent.add_frame(pos=mount.translation.tolist(), quat=quaternion_wxyz(mount).tolist())
        prefix = "hand/"
        arm.attach(hand, prefix=prefix, frame=frame)
    if geometry:
        arm.compiler.discardvisual = False  # geoms drawn without collisions must survive compilation
    return arm, prefix


def joint_addresses(model, spec: RobotSpec, prefix: str) -> dict[str, int]:
    """{Pinocchio joint name: qpos address} for a MuJoCo model of the robot."""
    mujoco = import_mujoco()

    addresses = {}
    for j in range(model.njnt):
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j)
        addresses[re.sub(f"^{re.escape(prefix)}", "", name) if prefix else name] = int(model.jnt_qposadr[j])
    for joint in spec.arm_joints + spec.hand_joints:
        if joint not in addresses:
            raise InputError(f"robot {spec.name!r}: MuJoCo model lacks joint {joint!r}")
    return addresses


def qpos_indices(robot, addresses: dict[str, int]) -> tuple[np.ndarray, np.ndarray]:
    """(qpos addresses, Pinocchio q indices) of the robot's joints in a MuJoCo model of it, from
    :func:`joint_addresses`: ``qpos[first] = q[second]`` copies a configuration across."""
    joints = range(1, robot.model.njoints)
    return (np.array([addresses[robot.model.names[j]] for j in joints]), np.array([robot.model.idx_qs[j] for j in joints]))


def geom_links(model, prefix: str) -> list[str]:
    """The body of every geom of a compiled MuJoCo model (ngeom names), an attached hand's
    without its prefix: the robot link a geom belongs to ("world" for the world body's)."""
    mujoco = import_mujoco()
    names = []
    for g in range(model.ngeom):
        body = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, int(model.geom_bodyid[g])) or ""
        names.append(body[len(prefix) :] if prefix and body.startswith(prefix) else body)
    return names


def mujoco_body(spec, link: str, prefix: str) -> str | None:
    """The body name of ``link`` in a MuJoCo spec from :func:`robot_spec` (an attached hand's
    links carry the hand prefix), or None when the spec has no such body."""
    for name in (link, prefix + link):
        if spec.body(name) is not None:
            return name
    return None


def exclude_disabled_collisions(spec, pairs, prefix: str) -> None:
    """Leave the link ``pairs`` (a robot's ``disabled_collisions``) out of the spec's contacts."""
    for first, second in pairs:
        a, b = mujoco_body(spec, first, prefix), mujoco_body(spec, second, prefix)
        if a and b:
            spec.add_exclude(bodyname1=a, bodyname2=b)


def build_mujoco(spec: RobotSpec):
    """(MjModel, {pinocchio joint name: qpos address}, hand body prefix) of the robot, kinematics only."""
    arm, prefix = robot_spec(spec)
    model = arm.compile()
    return model, joint_addresses(model, spec, prefix), prefix
