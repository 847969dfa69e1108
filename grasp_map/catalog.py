"""The object catalog: shape, size, stand-in primitives and grips of each known object.

The file format (``format: lfo-objects``, see the shipped ``grasp_map/data/objects.yaml``)
loads into these models; all lengths are metres, in the object frame (origin at the bottom
centre of the object as it rests on a table, z up).
"""

from __future__ import annotations

import math
from functools import lru_cache
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
import pinocchio as pin
from pydantic import Field, StrictBool, StrictStr, model_validator

from lfo_base.errors import NotFoundError, ValidationError
from lfo_base.models import FileModel, Name, Number, UnitVec3, Vec3, field_error, parse_model
from lfo_base.poses import make_pose, rotation_from_euler_xyz, rotation_z_to
from lfo_base.yamlio import load_package_yaml, load_yaml_file

SHAPES = ("box", "cylinder", "sphere", "ellipsoid", "capsule", "disk", "bowl", "thin_box")
FEATURES = ("handle", "stem", "neck", "blade", "rim")
PART_KINDS = ("sphere", "box", "ellipsoid", "cylinder", "capsule")
GRIP_KINDS = ("body", "top", "handle", "stem", "neck", "rim", "edge")
Length = Annotated[Number, Field(gt=0, le=5)]  # m
GENERIC_SIZE = 0.06  # m, the box that stands in for an object the catalog does not know
Lengths3 = tuple[Length, Length, Length]


class Part(FileModel):
    """One primitive of an object's stand-in, in the object frame (m).

    Written as exactly one of ``sphere: r`` (with ``pos``), ``box`` or ``ellipsoid`` (half
    sizes, with ``pos`` and ``euler``: degrees, about x then y then z), ``cylinder: r`` or
    ``capsule: r`` (with ``fromto``: the two end points).
    """

    role: Name
    sphere: Length | None = None
    box: Lengths3 | None = None
    ellipsoid: Lengths3 | None = None
    cylinder: Length | None = None
    capsule: Length | None = None
    pos: Vec3 = (0.0, 0.0, 0.0)
    euler: Vec3 = (0.0, 0.0, 0.0)
    fromto: tuple[Number, Number, Number, Number, Number, Number] | None = None
    alpha: Annotated[Number, Field(gt=0, le=1)] = 1.0
    collide: StrictBool = True  # false: drawn only (a fruit's stem), not a contact surface

    @model_validator(mode="after")
    def _one_primitive(self) -> Part:
        kinds = [k for k in PART_KINDS if getattr(self, k) is not None]
        if len(kinds) != 1:
            raise ValueError(f"needs exactly one of {', '.join(PART_KINDS)}")
        if kinds[0] in ("cylinder", "capsule") and (self.fromto is None or self.fromto[:3] == self.fromto[3:]):
            raise field_error("fromto", "must be six finite numbers, two distinct points")
        return self

    @property
    def kind(self) -> str:
        return next(k for k in PART_KINDS if getattr(self, k) is not None)

    @property
    def radius(self) -> float:
        """Radius of a sphere, cylinder or capsule (m)."""
        return float(getattr(self, self.kind)) if self.kind in ("sphere", "cylinder", "capsule") else 0.0

    @property
    def half(self) -> tuple[float, float, float]:
        """Half sizes of a box or ellipsoid (m)."""
        return tuple(getattr(self, self.kind)) if self.kind in ("box", "ellipsoid") else (0.0, 0.0, 0.0)

    @property
    def rotation(self) -> np.ndarray:
        """(3, 3) orientation of the primitive in the object frame (a cylinder's or capsule's z along its axis)."""
        if self.fromto is not None and self.kind in ("cylinder", "capsule"):
            return rotation_z_to(np.subtract(self.fromto[3:], self.fromto[:3]))
        return rotation_from_euler_xyz(self.euler)

    def placement(self) -> tuple[list[float], pin.SE3]:
        """(MuJoCo geom size, pose of the primitive in the object frame)."""
        if self.kind in ("cylinder", "capsule"):
            a, b = np.array(self.fromto[:3]), np.array(self.fromto[3:])
            return [self.radius, float(np.linalg.norm(b - a) / 2), 0.0], pin.SE3(self.rotation, (a + b) / 2)
        if self.kind == "sphere":
            return [self.radius, 0.0, 0.0], make_pose(translation=self.pos)
        return list(self.half), pin.SE3(self.rotation, np.array(self.pos))

    def scaled(self, s: Vec3) -> Part:
        """This part with the object stretched by factors ``s`` along the object axes."""
        kind = self.kind
        if kind in ("cylinder", "capsule"):
            a, b = self.fromto[:3], self.fromto[3:]
            ends = tuple(v * s[i % 3] for i, v in enumerate(self.fromto))
            axis = [abs(b[i] - a[i]) for i in range(3)]
            across = [s[i] for i in range(3) if axis[i] < max(axis)] or list(s)
            return self.model_copy(update={"fromto": ends, kind: self.radius * sum(across) / len(across)})
        pos = tuple(p * k for p, k in zip(self.pos, s, strict=True))
        if kind == "sphere":
            return self.model_copy(update={"pos": pos, "sphere": self.radius * sum(s) / 3.0})
        return self.model_copy(update={"pos": pos, kind: tuple(h * k for h, k in zip(self.half, s, strict=True))})


class Grip(FileModel):
    """A place to grasp an object (object frame, m): see the catalog file for the fields.

    ``axis`` and ``approach`` are unit vectors after loading, the approach perpendicular to the axis.
    """

    center: Vec3
    axis: Vec3
    approach: Vec3
    span: Length
    depth: Length | None = None  # default: the span
    kind: str = Field(default="", exclude=True)  # the key under ``grips``

    @model_validator(mode="after")
    def _normalised(self) -> Grip:
        axis, approach = np.asarray(self.axis, dtype=float), np.asarray(self.approach, dtype=float)
        if np.linalg.norm(axis) == 0 or np.linalg.norm(approach) == 0:
            raise ValueError("axis and approach must be nonzero")
        axis = axis / np.linalg.norm(axis)
        approach = approach - approach.dot(axis) * axis  # the approach is across the grip line
        if np.linalg.norm(approach) < 1e-6:
            raise field_error("approach", "must not be parallel to the axis")
        update = {"axis": tuple(axis.tolist()), "approach": tuple((approach / np.linalg.norm(approach)).tolist())}
        if self.depth is None:
            update["depth"] = self.span
        return self.model_copy(update=update)

    def scaled(self, s: Vec3) -> Grip:
        def along(v) -> float:
            return math.sqrt(sum((v[i] * s[i]) ** 2 for i in range(3)))

        across = np.cross(self.axis, self.approach)
        return self.model_copy(
            update={
                "center": tuple(c * k for c, k in zip(self.center, s, strict=True)),
                "span": self.span * along(across / np.linalg.norm(across)),
                "depth": self.depth * along(self.approach),
            }
        )


class ObjectSpec(FileModel):
    """Geometry of one object.

    ``size`` is the (x, y, z) outer extent in metres in the object frame, whose z axis is
    the object's upright axis when it rests on a table, unless ``upright_axis`` says otherwise.
    """

    shape: Literal["box", "cylinder", "sphere", "ellipsoid", "capsule", "disk", "bowl", "thin_box"]
    size: Lengths3
    mass_kg: Annotated[Number, Field(gt=0, le=50)] | None = None
    ycb_id: StrictStr | None = None
    upright_axis: UnitVec3 = (0.0, 0.0, 1.0)
    features: list[Literal["handle", "stem", "neck", "blade", "rim"]] = []
    parts: Annotated[list[Part], Field(max_length=10)] = []
    grips: dict[Literal["body", "top", "handle", "stem", "neck", "rim", "edge"], Grip] = {}
    key: str = Field(default="", exclude=True)  # the key under ``objects``

    @model_validator(mode="after")
    def _grip_kinds(self) -> ObjectSpec:
        if any(g.kind != k for k, g in self.grips.items()):
            return self.model_copy(update={"grips": {k: g.model_copy(update={"kind": k}) for k, g in self.grips.items()}})
        return self

    @property
    def name(self) -> str:
        return self.key.replace("_", " ")

    @property
    def long_axis(self) -> int:
        """Index (0, 1, 2) of the object frame axis along which the object is longest."""
        return max(range(3), key=lambda i: self.size[i])

    def scaled(self, s: Vec3) -> ObjectSpec:
        """The same object stretched by factors ``s`` = (sx, sy, sz) along its axes."""
        return self.model_copy(
            update={
                "size": tuple(v * k for v, k in zip(self.size, s, strict=True)),
                "parts": [p.scaled(s) for p in self.parts],
                "grips": {k: g.scaled(s) for k, g in self.grips.items()},
            }
        )


class ObjectCatalog(FileModel):
    """A catalog file (``format: lfo-objects``)."""

    format: Literal["lfo-objects"]
    version: Literal[1]
    source_note: StrictStr | None = Field(default=None, alias="source")  # where the sizes come from
    objects: dict[Name, ObjectSpec]
    file: str = Field(default="", exclude=True)

    @model_validator(mode="after")
    def _keys(self) -> ObjectCatalog:
        return self.model_copy(update={"objects": {k: o.model_copy(update={"key": k}) for k, o in self.objects.items()}})

    def __contains__(self, key: object) -> bool:
        return key in self.objects

    def __getitem__(self, key: str) -> ObjectSpec:
        try:
            return self.objects[key]
        except KeyError:
            raise NotFoundError(f"{self.file}: no object {key!r} (known: {', '.join(sorted(self.objects))})") from None

    def keys(self) -> list[str]:
        return list(self.objects)


def generic_object(key: str, scale=(1.0, 1.0, 1.0)) -> ObjectSpec:
    """A 6 cm box with every grip kind, for objects the catalog does not know."""
    h = GENERIC_SIZE / 2
    side = {"center": (0.0, 0.0, h), "axis": (0.0, 0.0, 1.0), "approach": (1.0, 0.0, 0.0), "span": GENERIC_SIZE}
    top = {"center": (0.0, 0.0, 2 * h - 0.01), "axis": (0.0, 1.0, 0.0), "approach": (0.0, 0.0, -1.0)}
    grips = {kind: side for kind in ("body", "handle", "neck", "stem")}
    grips.update({kind: {**top, "span": GENERIC_SIZE, "depth": 0.02} for kind in ("top", "edge", "rim")})
    spec = ObjectSpec.model_validate(
        {"shape": "box", "size": [GENERIC_SIZE] * 3, "parts": [{"role": "body", "box": [h, h, h], "pos": [0, 0, h]}], "grips": grips}
    )
    return spec.model_copy(update={"key": key}).scaled(scale)


def parse_catalog(data: Any, source: str) -> ObjectCatalog:
    """A catalog from its plain data; errors name ``source``, the object and the field."""
    catalog = parse_model(ObjectCatalog, data, source, entries=("objects",))
    return catalog.model_copy(update={"file": source})


def load_catalog(path: str | Path) -> ObjectCatalog:
    """Load a user object catalog YAML (same format as the shipped ``objects.yaml``)."""
    return parse_catalog(load_yaml_file(path), str(path))


@lru_cache(maxsize=1)
def default_catalog() -> ObjectCatalog:
    """The shipped catalog: the paper's 21 household (YCB) objects (``objects.yaml``) and the
    everyday objects of ``household_objects.yaml``."""
    paper = parse_catalog(load_package_yaml("grasp_map", "objects.yaml"), "grasp_map/data/objects.yaml")
    extra = parse_catalog(load_package_yaml("grasp_map", "household_objects.yaml"), "grasp_map/data/household_objects.yaml")
    twice = sorted(set(paper.objects) & set(extra.objects))
    if twice:
        raise ValidationError("grasp_map/data/household_objects.yaml", twice[0], None, "is also in objects.yaml")
    return paper.model_copy(update={"objects": {**paper.objects, **extra.objects}, "file": "grasp_map/data/objects.yaml + household_objects.yaml"})
