"""Robot models: a Pinocchio model (kinematics only) and a MuJoCo model from the same URDFs.

A robot is described in ``robots/data/<name>.yaml`` (see the shipped files): the
example-robot-data model, the arm and hand joints, the tool frame used for grasping, the
home posture, and for a composed robot the hand model and its mount transform on the arm.
Configurations ``q`` are Pinocchio's (``model.nq``); joints are mapped between Pinocchio
and MuJoCo by name, never by index. Poses are (R 3x3, p in m) in the robot base frame;
quaternions, where they appear, are (w, x, y, z).
"""

from __future__ import annotations

import math
import os
import re
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from lfo_base.errors import InputError, NotFoundError, ValidationError
from lfo_base.mj import import_mujoco
from lfo_base.yamlio import load_yaml_file, parse_yaml

FORMAT = "lfo-robot"


@dataclass(frozen=True)
class Attachment:
    model: str
    parent_frame: str
    rotation: np.ndarray
    position: np.ndarray


@dataclass(frozen=True)
class RobotSpec:
    name: str
    description: str
    model: str
    arm_joints: tuple[str, ...]
    hand_joints: tuple[str, ...]
    tool_frame: str
    hand: str | None
    home: str | dict[str, float]
    attach: Attachment | None = None
    source: str = ""


def _urdf_of(loader_name: str) -> tuple[Path, Path | None, str | None]:
    """(URDF path, SRDF path or None, SRDF posture name) of an example-robot-data robot."""
    from example_robot_data.robots_loader import ROBOTS
    from example_robot_data.utils import getModelPath

    if loader_name not in ROBOTS:
        raise NotFoundError(f"example-robot-data has no robot {loader_name!r}")
    loader = ROBOTS[loader_name]
    relative = os.path.join(loader.path, loader.urdf_subpath, loader.urdf_filename)
    root = Path(getModelPath(relative))
    urdf = root / relative
    srdf = None
    if getattr(loader, "srdf_filename", ""):
        srdf = root / loader.path / getattr(loader, "srdf_subpath", "srdf") / loader.srdf_filename
    return urdf, srdf if srdf and srdf.exists() else None, getattr(loader, "ref_posture", None)


def parse_spec(data: Any, source: str) -> RobotSpec:
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise ValidationError(source, None, "format", f"expected {FORMAT!r}")
    for key in ("name", "model", "arm_joints", "tool_frame"):
        if key not in data:
            raise ValidationError(source, None, key, "is missing")
    for key in ("name", "model", "tool_frame"):
        if not isinstance(data[key], str) or not data[key]:
            raise ValidationError(source, None, key, "must be a non-empty name")
    for key in ("arm_joints", "hand_joints"):
        joints = data.get(key) or []
        if not isinstance(joints, list) or not all(isinstance(j, str) and j for j in joints):
            raise ValidationError(source, data["name"], key, "must be a list of joint names")
    if not data["arm_joints"]:
        raise ValidationError(source, data["name"], "arm_joints", "must name at least one joint")
    attach = None
    if data.get("attach"):
        raw = data["attach"]
        if not isinstance(raw, dict) or not all(isinstance(raw.get(k), str) for k in ("model", "parent_frame")):
            raise ValidationError(source, data["name"], "attach", "must be a mapping with model and parent_frame")
        mount = raw.get("mount") or {}
        if not isinstance(mount, dict):
            raise ValidationError(source, data["name"], "attach.mount", "must be a mapping with rotation and position")
        try:
            rotation = np.asarray(mount.get("rotation", np.eye(3)), dtype=float)
            position = np.asarray(mount.get("position", [0, 0, 0]), dtype=float)
        except (TypeError, ValueError):
            raise ValidationError(
                source, data["name"], "attach.mount", "rotation and position must be numbers"
            ) from None
        if (
            rotation.shape != (3, 3)
            or not np.allclose(rotation @ rotation.T, np.eye(3), atol=1e-6)
            or np.linalg.det(rotation) < 0
        ):
            raise ValidationError(source, data["name"], "attach.mount.rotation", "must be a proper 3x3 rotation matrix")
        if position.shape != (3,) or not np.all(np.isfinite(position)):
            raise ValidationError(source, data["name"], "attach.mount.position", "must be three finite numbers (m)")
        attach = Attachment(raw["model"], raw["parent_frame"], rotation, position)
    home = data.get("home", "srdf")
    if not (
        home == "srdf"
        or (
            isinstance(home, dict)
            and all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in home.values())
        )
    ):
        raise ValidationError(source, data["name"], "home", "must be 'srdf' or a mapping of joint to rad")
    return RobotSpec(
        name=str(data["name"]),
        description=str(data.get("description", "")),
        model=str(data["model"]),
        arm_joints=tuple(data["arm_joints"]),
        hand_joints=tuple(data.get("hand_joints") or ()),
        tool_frame=str(data["tool_frame"]),
        hand=data.get("hand"),
        home=home,
        attach=attach,
        source=source,
    )


def robot_names() -> list[str]:
    folder = resources.files("robots").joinpath("data")
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".yaml"))


def load_spec(name_or_path: str) -> RobotSpec:
    """A shipped robot by name, or a user robot YAML by path."""
    if name_or_path.endswith((".yaml", ".yml")) or os.sep in name_or_path:
        return parse_spec(load_yaml_file(name_or_path), name_or_path)
    if name_or_path not in robot_names():
        raise NotFoundError(f"unknown robot {name_or_path!r} (known: {', '.join(robot_names())})")
    text = resources.files("robots").joinpath("data", f"{name_or_path}.yaml").read_text(encoding="utf-8")
    return parse_spec(parse_yaml(text, f"robots/data/{name_or_path}.yaml"), f"robots/data/{name_or_path}.yaml")


@dataclass
class Robot:
    """A robot's kinematics. ``model``/``data`` are Pinocchio's; ``q`` is (model.nq,)."""

    spec: RobotSpec
    model: Any
    arm_q: np.ndarray  # indices into q of the arm joints, in spec order
    hand_q: np.ndarray  # indices into q of the hand joints, in spec order
    arm_v: np.ndarray  # indices into v (tangent space) of the arm joints
    tool_frame_id: int
    home: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    _mujoco: Any = field(default=None, repr=False)

    @property
    def name(self) -> str:
        return self.spec.name

    def frame_id(self, frame: str | None) -> int:
        if frame is None:
            return self.tool_frame_id
        if not self.model.existFrame(frame):
            names = sorted({f.name for f in self.model.frames if f.name != "universe"})
            raise NotFoundError(f"robot {self.name!r} has no frame {frame!r} (frames: {', '.join(names)})")
        return self.model.getFrameId(frame)

    def fk(self, q: np.ndarray, frame: str | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(R, p) of ``frame`` (default: the tool frame) in the base frame at ``q``."""
        import pinocchio as pin

        data = self.model.createData()
        fid = self.frame_id(frame)
        pin.framesForwardKinematics(self.model, data, np.asarray(q, dtype=float))
        placement = data.oMf[fid]
        return placement.rotation.copy(), placement.translation.copy()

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
        """The MuJoCo model of the same robot (built on first use): (MjModel, joint name -> qpos address)."""
        if self._mujoco is None:
            self._mujoco = build_mujoco(self.spec)
        return self._mujoco


@lru_cache(maxsize=16)
def load_robot(name_or_path: str) -> Robot:
    """A robot by name (``lfo robots list``) or YAML path; cached, so a second load is free."""
    import pinocchio as pin

    spec = load_spec(name_or_path)
    urdf, srdf, posture = _urdf_of(spec.model)
    model = pin.buildModelFromUrdf(str(urdf))
    if spec.attach is not None:
        hand_urdf, _, _ = _urdf_of(spec.attach.model)
        hand = pin.buildModelFromUrdf(str(hand_urdf))
        if not model.existFrame(spec.attach.parent_frame):
            raise ValidationError(
                spec.source, spec.name, "attach.parent_frame", f"no frame {spec.attach.parent_frame!r}"
            )
        mount = pin.SE3(spec.attach.rotation, spec.attach.position)
        model = pin.appendModel(model, hand, model.getFrameId(spec.attach.parent_frame), mount)
    for joint in spec.arm_joints + spec.hand_joints:
        if not model.existJointName(joint):
            raise ValidationError(spec.source, spec.name, "joints", f"the model has no joint {joint!r}")
    if not model.existFrame(spec.tool_frame):
        raise ValidationError(spec.source, spec.name, "tool_frame", f"the model has no frame {spec.tool_frame!r}")

    def q_index(names):
        out = []
        for n in names:
            jid = model.getJointId(n)
            if model.nqs[jid] != 1:
                raise ValidationError(spec.source, spec.name, "joints", f"joint {n!r} is not a 1-DoF joint")
            out.append(model.idx_qs[jid])
        return np.asarray(out, dtype=int)

    home = pin.neutral(model)
    if spec.home == "srdf":
        if srdf is None or posture is None:
            raise ValidationError(spec.source, spec.name, "home", "the model has no SRDF posture; list the joints")
        pin.loadReferenceConfigurations(model, str(srdf), False)
        home = np.array(model.referenceConfigurations[posture])
    else:
        for joint, value in spec.home.items():
            if not model.existJointName(joint):
                raise ValidationError(spec.source, spec.name, f"home.{joint}", "is not a joint of the model")
            home[model.idx_qs[model.getJointId(joint)]] = float(value)
    lower, upper = model.lowerPositionLimit.copy(), model.upperPositionLimit.copy()
    home = np.clip(home, lower, upper)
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
    )


# -- MuJoCo --------------------------------------------------------------------------------
def _kinematic_urdf(urdf: Path, geometry: bool = False) -> str:
    """The URDF with visuals and inertials removed (and collisions too, unless ``geometry``)
    and MuJoCo compiler options that keep every link (also fixed ones such as tool frames)
    as a body. With ``geometry`` the collision meshes' ``package://`` paths are resolved, so
    MuJoCo can draw the robot (the visual meshes are COLLADA, which MuJoCo cannot read)."""
    tree = ET.parse(urdf)
    root = tree.getroot()
    robots_dir = urdf.parents[2]  # .../example-robot-data/robots
    removed = ("visual", "inertial") if geometry else ("visual", "collision", "inertial")
    for link in root.findall("link"):
        for tag in removed:
            for element in link.findall(tag):
                link.remove(element)
        for mesh in link.iter("mesh"):
            name = mesh.get("filename", "")
            if name.startswith("package://example-robot-data/robots/"):
                mesh.set("filename", str(robots_dir / name[len("package://example-robot-data/robots/") :]))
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


def _spec_from_urdf(urdf: Path, geometry: bool = False):
    mujoco = import_mujoco()

    text = _kinematic_urdf(urdf, geometry)
    # MjSpec.from_string needs a file-free URDF: no mesh references remain after the stripping.
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / urdf.name
        path.write_text(text)
        return mujoco.MjSpec.from_file(str(path))


def robot_spec(spec: RobotSpec, geometry: bool = False):
    """(MjSpec, hand prefix) of the robot, hand attached; ``geometry`` keeps collision shapes to draw."""
    mujoco = import_mujoco()

    urdf, _, _ = _urdf_of(spec.model)
    arm = _spec_from_urdf(urdf, geometry)
    prefix = ""
    if spec.attach is not None:
        hand_urdf, _, _ = _urdf_of(spec.attach.model)
        hand = _spec_from_urdf(hand_urdf, geometry)
        parent = arm.body(spec.attach.parent_frame)
        if parent is None:
            raise ValidationError(spec.source, spec.name, "attach.parent_frame", "no such body in the MuJoCo model")
        quat = np.zeros(4)
        mujoco.mju_mat2Quat(quat, np.ascontiguousarray(spec.attach.rotation).reshape(9))
        frame = parent.add_frame(pos=spec.attach.position.tolist(), quat=quat.tolist())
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


def build_mujoco(spec: RobotSpec):
    """(MjModel, {pinocchio joint name: qpos address}, hand body prefix) of the robot, kinematics only."""
    arm, prefix = robot_spec(spec)
    model = arm.compile()
    return model, joint_addresses(model, spec, prefix), prefix
