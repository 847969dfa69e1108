"""Where the object is: a pose in the robot base frame, from the command line or a scene YAML.

Scene YAML::

    format: lfo-scene             # optional, with version: 1
    object: mug                   # optional: overrides the object named in the instruction
    pose: [x, y, z, qw, qx, qy, qz]   # object frame in the robot base frame (m; w, x, y, z)
    size_scale: [1, 1, 1]         # optional: stretch the catalog object along its axes
    table_height: 0.0             # m, the support surface under the object
    destination: [x, y, z]        # optional: where place/bring go when the instruction names no place (m)
    objects:                      # optional: other things on the table, which instructions may name
      - name: plate               # what the instruction calls it ("put it on the plate")
        object: plate             # its catalog stand-in (default: the name)
        pose: [0.45, -0.2, 0.0]   # its frame (the bottom) in the robot base frame, as ``pose``

Scene objects are obstacles the robot must clear, solid in the physics check; an object
brought or put "on", "in" or "into" one is set on the top of its stand-in (stand-ins are
solid, so "in the bowl" is on it). A destination the scene does not hold goes to
:meth:`Scene.destination_or_default` and is flagged ``destination_unknown``.

The default scene puts the object upright on a table at the robot base's height, 0.5 m in
front of the robot and 0.05 m to its left: reachable by both sample robots from the side
and from above. It holds no other objects.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Annotated, Any, Literal

import numpy as np
import pinocchio as pin
from pydantic import Field

from lfo_base.errors import InputError, ValidationError
from lfo_base.models import FileModel, Name, Number, Vec3, parse_model
from lfo_base.poses import make_pose, parse_pose
from lfo_base.yamlio import load_yaml_file

DEFAULT_POSITION = (0.5, 0.05, 0.0)
DEFAULT_DESTINATION_OFFSET = (0.0, -0.2, 0.0)
Scale = Annotated[Number, Field(ge=0.2, le=5)]  # a stretch factor of the catalog object


@dataclass(frozen=True)
class SceneObject:
    """Another thing on the table: what instructions call it, its catalog stand-in, its pose."""

    name: str
    key: str  # the catalog object
    pose: pin.SE3  # its frame (the bottom of the stand-in) in the robot base frame (m)

    def top(self) -> np.ndarray:
        """Where an object set on it goes (m, base frame): above its frame's origin, at the height of
        the highest point of its stand-in's solid parts."""
        from grasp_map.catalog import default_catalog
        from lfo.skill.world import object_primitives

        height = max(p.top() for p in object_primitives(default_catalog()[self.key]))
        return self.pose.act(np.array([0.0, 0.0, height]))


@dataclass(frozen=True)
class Scene:
    object: str | None
    pose: pin.SE3  # object frame in the robot base frame (m)
    table_height: float
    size_scale: tuple[float, float, float] = (1.0, 1.0, 1.0)
    destination: np.ndarray | None = None
    source: str = "default"
    objects: tuple[SceneObject, ...] = ()

    def destination_or_default(self) -> np.ndarray:
        """The scene's destination, or 0.2 m to the right of the object (m, base frame)."""
        if self.destination is not None:
            return self.destination
        return self.pose.translation + np.asarray(DEFAULT_DESTINATION_OFFSET)

    def find(self, name: str, key: str | None = None) -> SceneObject | None:
        """The scene object called ``name`` (or, failing that, whose stand-in is catalog ``key``)."""
        wanted = name.strip().lower().replace("_", " ")
        named = [o for o in self.objects if o.name.lower().replace("_", " ") == wanted]
        return (named or [o for o in self.objects if key is not None and o.key == key] or [None])[0]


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


class SceneObjectFile(FileModel):
    name: Name
    object: Name | None = None  # the catalog stand-in (default: the name)
    pose: list[Number]  # x y z, or x y z qw qx qy qz


class SceneFile(FileModel):
    """A scene file as written; see the module docstring."""

    format: Literal["lfo-scene"] = "lfo-scene"
    version: Literal[1] = 1
    object: Name | None = None
    pose: list[Number]  # x y z, or x y z qw qx qy qz
    size_scale: tuple[Scale, Scale, Scale] = (1.0, 1.0, 1.0)
    table_height: Number | None = None
    destination: Vec3 | None = None
    objects: list[SceneObjectFile] = []


def load_scene(path: str) -> Scene:
    """A scene YAML file (object pose in the robot base frame, m; quaternion w, x, y, z)."""
    return parse_scene(load_yaml_file(path), str(path))


def parse_scene(data: Any, path: str) -> Scene:
    scene = parse_model(SceneFile, data, path)
    pose = parse_pose(scene.pose, f"{path}, field 'pose'")
    table = scene.table_height if scene.table_height is not None else float(pose.translation[2])
    destination = None if scene.destination is None else np.asarray(scene.destination, dtype=float)
    objects = tuple(_scene_object(o, i, path) for i, o in enumerate(scene.objects))
    return Scene(scene.object, pose, float(table), scene.size_scale, destination, path, objects)


def _scene_object(entry: SceneObjectFile, index: int, path: str) -> SceneObject:
    from grasp_map.catalog import default_catalog

    key = entry.object or entry.name
    if entry.name in ("table", "object"):
        raise ValidationError(path, None, f"objects[{index}].name", f"{entry.name!r} names the table or the grasped object")
    catalog = default_catalog()
    if key not in catalog:
        known = ", ".join(sorted(catalog.objects))
        raise ValidationError(path, None, f"objects[{index}].object", f"{key!r} is not in the object catalog ({known})")
    return SceneObject(entry.name, key, parse_pose(entry.pose, f"{path}, field 'objects[{index}].pose'"))
