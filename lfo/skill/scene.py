"""Where the object is: a pose in the robot base frame, from the command line or a scene YAML.

Scene YAML::

    format: lfo-scene             # optional, with version: 1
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

from dataclasses import dataclass
from typing import Annotated, Any, Literal

import numpy as np
import pinocchio as pin
from pydantic import Field

from lfo_base.errors import InputError
from lfo_base.models import FileModel, Name, Number, Vec3, parse_model
from lfo_base.poses import make_pose, parse_pose
from lfo_base.yamlio import load_yaml_file

DEFAULT_POSITION = (0.5, 0.05, 0.0)
DEFAULT_DESTINATION_OFFSET = (0.0, -0.2, 0.0)
Scale = Annotated[Number, Field(ge=0.2, le=5)]  # a stretch factor of the catalog object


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


class SceneFile(FileModel):
    """A scene file as written; see the module docstring."""

    format: Literal["lfo-scene"] = "lfo-scene"
    version: Literal[1] = 1
    object: Name | None = None
    pose: list[Number]  # x y z, or x y z qw qx qy qz
    size_scale: tuple[Scale, Scale, Scale] = (1.0, 1.0, 1.0)
    table_height: Number | None = None
    destination: Vec3 | None = None


def load_scene(path: str) -> Scene:
    """A scene YAML file (object pose in the robot base frame, m; quaternion w, x, y, z)."""
    return parse_scene(load_yaml_file(path), str(path))


def parse_scene(data: Any, path: str) -> Scene:
    scene = parse_model(SceneFile, data, path)
    pose = parse_pose(scene.pose, f"{path}, field 'pose'")
    table = scene.table_height if scene.table_height is not None else float(pose.translation[2])
    destination = None if scene.destination is None else np.asarray(scene.destination, dtype=float)
    return Scene(scene.object, pose, float(table), scene.size_scale, destination, path)
