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
from lfo_base.poses import make_pose, rotation_about, rotation_from_euler_xyz, rotation_z_to
from lfo_base.yamlio import load_package_yaml, load_yaml_file

SHAPES = ("box", "cylinder", "sphere", "ellipsoid", "capsule", "disk", "bowl", "thin_box")
FEATURES = ("handle", "stem", "neck", "blade", "rim")
PART_KINDS = ("sphere", "box", "ellipsoid", "cylinder", "capsule", "shell")
SHELL_SEGMENTS = 16  # boxes round a shell's axis: the polygon is within 2 % of the radius of the circle
GRIP_KINDS = ("body", "top", "handle", "stem", "neck", "rim", "edge")
Length = Annotated[Number, Field(gt=0, le=5)]  # m
GENERIC_SIZE = 0.06  # m, the box that stands in for an object the catalog does not know
Lengths3 = tuple[Length, Length, Length]
EXTENT_STEP, EXTENT_REACH = 0.0005, 0.5  # m: where ObjectSpec.extent samples a line, and how far
_EXTENT_OFFSETS = np.arange(-EXTENT_REACH, EXTENT_REACH + EXTENT_STEP / 2, EXTENT_STEP)


class Part(FileModel):
    """One primitive of an object's stand-in, in the object frame (m).

    Written as exactly one of ``sphere: r`` (with ``pos``), ``box`` or ``ellipsoid`` (half
    sizes, with ``pos`` and ``euler``: degrees, about x then y then z), ``cylinder: r`` or
    ``capsule: r`` (with ``fromto``: the two end points), or ``shell: [r_start, r_end]``: the
    thin wall (``wall`` m thick, inside the radii) of a cone or tube between the two points of
    ``fromto``, open at both ends, which collides as :data:`SHELL_SEGMENTS` boxes (the wall of
    a cup or a bowl, so that fingers may hold its rim). A shell is not drawn (``drawn: false``):
    the object's other parts give its look, and may then be ``collide: false``.
    """

    role: Name
    sphere: Length | None = None
    box: Lengths3 | None = None
    ellipsoid: Lengths3 | None = None
    cylinder: Length | None = None
    capsule: Length | None = None
    shell: tuple[Length, Length] | None = None
    wall: Annotated[Number, Field(gt=0, le=0.05)] = 0.003
    pos: Vec3 = (0.0, 0.0, 0.0)
    euler: Vec3 = (0.0, 0.0, 0.0)
    fromto: tuple[Number, Number, Number, Number, Number, Number] | None = None
    alpha: Annotated[Number, Field(gt=0, le=1)] = 1.0
    collide: StrictBool = True  # false: drawn only (a fruit's stem), not a contact surface
    drawn: StrictBool = True  # false: collides only (a cup's wall), not drawn in pictures and renders

    @model_validator(mode="after")
    def _one_primitive(self) -> Part:
        kinds = [k for k in PART_KINDS if getattr(self, k) is not None]
        if len(kinds) != 1:
            raise ValueError(f"needs exactly one of {', '.join(PART_KINDS)}")
        if kinds[0] in ("cylinder", "capsule", "shell") and (self.fromto is None or self.fromto[:3] == self.fromto[3:]):
            raise field_error("fromto", "must be six finite numbers, two distinct points")
        if kinds[0] == "shell":
            if self.drawn:
                raise field_error("drawn", "must be false for a shell: the object's other parts give its look")
            if min(self.shell) <= self.wall:
                raise field_error("wall", f"{self.wall} m must be thinner than the shell's radii {list(self.shell)}")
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
        """(3, 3) orientation of the primitive in the object frame (a cylinder's, capsule's or shell's z along its axis)."""
        if self.fromto is not None and self.kind in ("cylinder", "capsule", "shell"):
            return rotation_z_to(np.subtract(self.fromto[3:], self.fromto[:3]))
        return rotation_from_euler_xyz(self.euler)

    def placement(self) -> tuple[list[float], pin.SE3]:
        """(MuJoCo geom size, pose of the primitive in the object frame); a shell's is the
        cylinder round it (its boxes: :meth:`solids`)."""
        if self.kind in ("cylinder", "capsule", "shell"):
            a, b = np.array(self.fromto[:3]), np.array(self.fromto[3:])
            radius = max(self.shell) if self.kind == "shell" else self.radius
            return [radius, float(np.linalg.norm(b - a) / 2), 0.0], pin.SE3(self.rotation, (a + b) / 2)
        if self.kind == "sphere":
            return [self.radius, 0.0, 0.0], make_pose(translation=self.pos)
        return list(self.half), pin.SE3(self.rotation, np.array(self.pos))

    def solids(self) -> list[tuple[str, list[float], pin.SE3]]:
        """The MuJoCo primitives this part collides as: (kind, size, pose in the object frame);
        one, or a shell's :data:`SHELL_SEGMENTS` boxes."""
        if self.kind == "shell":
            return list(_shell_boxes(self.shell, self.wall, self.fromto))
        size, placement = self.placement()
        return [(self.kind, size, placement)]

    def distance(self, points: np.ndarray) -> np.ndarray:
        """(N,) signed distances (m, negative inside) from the (N, 3) points (object frame) to
        this part; exact but for an ellipsoid's, a bound good near its surface (its sign exact)."""
        points = np.asarray(points, dtype=float)
        if self.kind == "shell":
            return np.min([_box((points - pose.translation) @ pose.rotation, half) for _, half, pose in self.solids()], axis=0)
        if self.kind == "sphere":
            return np.linalg.norm(points - np.asarray(self.pos), axis=1) - self.radius
        if self.kind in ("capsule", "cylinder"):
            a, b = np.array(self.fromto[:3]), np.array(self.fromto[3:])
            if self.kind == "capsule":
                ab = b - a
                t = np.clip(((points - a) @ ab) / (ab @ ab), 0.0, 1.0)
                return np.linalg.norm(points - (a + t[:, None] * ab), axis=1) - self.radius
            axis = (b - a) / np.linalg.norm(b - a)
            rel = points - (a + b) / 2
            along = rel @ axis
            radial = np.linalg.norm(rel - along[:, None] * axis, axis=1)
            d = np.stack([radial - self.radius, np.abs(along) - np.linalg.norm(b - a) / 2], axis=1)
            return np.linalg.norm(np.maximum(d, 0.0), axis=1) + np.minimum(d.max(axis=1), 0.0)
        local = (points - np.asarray(self.pos)) @ self.rotation
        if self.kind == "box":
            return _box(local, self.half)
        half = np.asarray(self.half)  # ellipsoid: the scaled radius minus one, times the smallest half axis
        return (np.linalg.norm(local / half, axis=1) - 1.0) * half.min()

    def contains(self, points: np.ndarray) -> np.ndarray:
        """(N,) booleans: which of the (N, 3) points (object frame, m) lie inside this part."""
        return self.distance(points) <= 0.0

    def scaled(self, s: Vec3) -> Part:
        """This part with the object stretched by factors ``s`` along the object axes."""
        kind = self.kind
        if kind in ("cylinder", "capsule", "shell"):
            a, b = self.fromto[:3], self.fromto[3:]
            ends = tuple(v * s[i % 3] for i, v in enumerate(self.fromto))
            axis = [abs(b[i] - a[i]) for i in range(3)]
            across = [s[i] for i in range(3) if axis[i] < max(axis)] or list(s)
            factor = sum(across) / len(across)
            radius = tuple(r * factor for r in self.shell) if kind == "shell" else self.radius * factor
            return self.model_copy(update={"fromto": ends, kind: radius})
        pos = tuple(p * k for p, k in zip(self.pos, s, strict=True))
        if kind == "sphere":
            return self.model_copy(update={"pos": pos, "sphere": self.radius * sum(s) / 3.0})
        return self.model_copy(update={"pos": pos, kind: tuple(h * k for h, k in zip(self.half, s, strict=True))})


@lru_cache(maxsize=64)
def _shell_boxes(radii: tuple[float, float], wall: float, fromto: tuple) -> tuple[tuple[str, tuple, pin.SE3], ...]:
    """A shell's boxes (see :class:`Part`), computed once for each shell's geometry: every
    collision world, distance and extent of an object asks for them."""
    a, b = np.array(fromto[:3]), np.array(fromto[3:])
    placement = pin.SE3(rotation_z_to(b - a), (a + b) / 2)
    (r0, r1), length = radii, float(np.linalg.norm(b - a))
    slope = math.atan2(r1 - r0, length)  # the wall leans out by this from the axis
    chord = max(r0, r1) * math.tan(math.pi / SHELL_SEGMENTS) * 1.05  # half width, with an overlap
    half = (wall / 2, chord, math.hypot(length, r1 - r0) / 2)
    lean = rotation_about((0.0, 1.0, 0.0), slope)  # box z along the wall, box x out of it
    centre = np.array([(r0 + r1) / 2, 0.0, 0.0]) - lean[:, 0] * wall / 2  # the wall lies inside the radii
    boxes = []
    for i in range(SHELL_SEGMENTS):
        turn = rotation_about((0.0, 0.0, 1.0), 2 * math.pi * i / SHELL_SEGMENTS)
        boxes.append(("box", half, placement * pin.SE3(turn @ lean, turn @ centre)))
    return tuple(boxes)


def _box(local: np.ndarray, half) -> np.ndarray:
    """Signed distances of (N, 3) points in a box's frame to the box of ``half`` sizes (m)."""
    q = np.abs(local) - np.asarray(half)
    outside = np.linalg.norm(np.maximum(q, 0.0), axis=1)
    return outside + np.minimum(q.max(axis=1), 0.0)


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
    def drawn_parts(self) -> list[Part]:
        """The parts that give the object its look (all but collision-only ones, such as shells)."""
        return [p for p in self.parts if p.drawn]

    @property
    def long_axis(self) -> int:
        """Index (0, 1, 2) of the object frame axis along which the object is longest."""
        return max(range(3), key=lambda i: self.size[i])

    def extent(self, point, direction) -> float:
        """Length (m) of the solid run of the stand-in's colliding parts along ``direction``
        through ``point`` (object frame), measured at :data:`EXTENT_STEP`; 0 when ``point`` is
        outside. The run is looked for within the diagonal of the object's size (and 1 cm)
        either side, at most :data:`EXTENT_REACH`."""
        direction = np.asarray(direction, dtype=float) / np.linalg.norm(direction)
        middle = len(_EXTENT_OFFSETS) // 2
        n = min(middle, math.ceil((float(np.linalg.norm(self.size)) + 0.01) / EXTENT_STEP))
        points = np.asarray(point, dtype=float) + np.outer(_EXTENT_OFFSETS[middle - n : middle + n + 1], direction)
        solid = [part for part in self.parts if part.collide]
        if not any(part.contains(points[n : n + 1])[0] for part in solid):  # the point itself (as sampled)
            return 0.0
        inside = np.zeros(len(points), dtype=bool)
        for part in solid:
            inside |= part.contains(points)
        outside = np.flatnonzero(~inside)
        first = outside[outside < n].max(initial=-1) + 1
        last = outside[outside > n].min(initial=len(points)) - 1
        return float((last - first + 1) * EXTENT_STEP)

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
