"""Where the object is: a pose in the robot base frame, from the command line or a scene YAML.

Scene YAML::

    object: mug                   # optional: overrides the object named in the instruction
    pose: [x, y, z, qw, qx, qy, qz]   # object frame in the robot base frame (m; w, x, y, z)
    size_scale: [1, 1, 1]         # optional: stretch the catalog object along its axes
    table_height: 0.0             # m, the support surface under the object
    destination: [x, y, z]        # optional: where place/bring go (m)

The default scene puts the object upright on a table at the robot base's height, 0.5 m in
front of the robot and 0.05 m to its left: reachable by both sample robots from the side
and from above.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import pinocchio as pin

from lfo_base.errors import InputError, ValidationError
from lfo_base.poses import make_pose, parse_pose
from lfo_base.yamlio import load_yaml_file

DEFAULT_POSITION = (0.5, 0.05, 0.0)
DEFAULT_DESTINATION_OFFSET = (0.0, -0.2, 0.0)


@dataclass(frozen=True)
class Scene:
    object: str | None
    pose: pin.SE3  # object frame in the robot base frame (m)
    table_height: float
    size_scale: tuple[float, float, float] = (1.0, 1.0, 1.0)
    destination: np.ndarray | None = None
    source: str = "default"

    def destination_or_default(self) -> np.ndarray:
        if self.destination is not None:
            return self.destination
        return self.pose.translation + np.asarray(DEFAULT_DESTINATION_OFFSET)


def default_scene() -> Scene:
    return Scene(None, make_pose(translation=DEFAULT_POSITION), DEFAULT_POSITION[2])


def parse_pose_text(text: str, what: str = "--object-pose") -> pin.SE3:
    """A pose from the command line: 'x y z' or 'x y z qw qx qy qz' (m; commas allowed)."""
    try:
        values = [float(v) for v in text.replace(",", " ").split()]
    except ValueError:
        raise InputError(f"{what}: {text!r} is not a list of numbers") from None
    return parse_pose(values, what)


def scene_from_pose(text: str) -> Scene:
    pose = parse_pose_text(text)
    return Scene(None, pose, float(pose.translation[2]), source="--object-pose")


def load_scene(path: str) -> Scene:
    """A scene YAML file (object pose in the robot base frame, m; quaternion w, x, y, z)."""
    return parse_scene(load_yaml_file(path), str(path))


def parse_scene(data: Any, path: str) -> Scene:
    if not isinstance(data, dict):
        raise ValidationError(path, None, None, "a scene must be a mapping")
    unknown = sorted(set(data) - {"object", "pose", "size_scale", "table_height", "destination"})
    if unknown:
        raise ValidationError(path, None, unknown[0], "is not a field of a scene")
    if "pose" not in data:
        raise ValidationError(path, None, "pose", "is missing ([x, y, z] or [x, y, z, qw, qx, qy, qz])")
    if not isinstance(data["pose"], list):
        raise ValidationError(path, None, "pose", "must be a list of numbers")
    if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in data["pose"]):
        raise ValidationError(path, None, "pose", "must be a list of numbers")
    pose = parse_pose(data["pose"], f"{path}, field 'pose'")
    scale = data.get("size_scale", [1.0, 1.0, 1.0])
    if not (
        isinstance(scale, list)
        and len(scale) == 3
        and all(isinstance(v, (int, float)) and 0.2 <= v <= 5 for v in scale)
    ):
        raise ValidationError(path, None, "size_scale", "must be three factors in [0.2, 5]")
    table = data.get("table_height", float(pose.translation[2]))
    if not isinstance(table, (int, float)) or not math.isfinite(table):
        raise ValidationError(path, None, "table_height", "must be a number (m)")
    destination = data.get("destination")
    if destination is not None:
        if not (
            isinstance(destination, list)
            and len(destination) == 3
            and all(isinstance(v, (int, float)) and math.isfinite(v) for v in destination)
        ):
            raise ValidationError(path, None, "destination", "must be [x, y, z] in metres")
        destination = np.asarray(destination, dtype=float)
    obj = data.get("object")
    if obj is not None and not isinstance(obj, str):
        raise ValidationError(path, None, "object", "must be an object name")
    return Scene(obj, pose, float(table), tuple(float(v) for v in scale), destination, path)
