"""The object catalog: shape, size and upright axis of each known object."""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin

from lfo_base.errors import NotFoundError, ValidationError
from lfo_base.poses import make_pose, rotation_from_euler_xyz, rotation_z_to
from lfo_base.yamlio import load_package_yaml, load_yaml_file

SHAPES = ("box", "cylinder", "sphere", "ellipsoid", "capsule", "disk", "bowl", "thin_box")
FEATURES = ("handle", "stem", "neck", "blade", "rim")
PART_KINDS = ("sphere", "box", "ellipsoid", "cylinder", "capsule")
GRIP_KINDS = ("body", "top", "handle", "stem", "neck", "rim", "edge")
Vec3 = tuple[float, float, float]


@dataclass(frozen=True)
class Part:
    """One primitive of an object's stand-in, in the object frame (m).

    Spheres use ``radius`` and ``pos``; boxes and ellipsoids ``half`` sizes, ``pos`` and
    ``euler`` (degrees, x-y-z); cylinders and capsules ``radius`` and ``fromto`` endpoints.
    """

    role: str
    kind: str
    pos: Vec3 = (0.0, 0.0, 0.0)
    radius: float = 0.0
    half: Vec3 = (0.0, 0.0, 0.0)
    euler: Vec3 = (0.0, 0.0, 0.0)
    fromto: tuple[float, ...] = ()
    alpha: float = 1.0

    @property
    def rotation(self) -> np.ndarray:
        """(3, 3) orientation of the primitive in the object frame (a cylinder's or capsule's z along its axis)."""
        if self.kind in ("cylinder", "capsule"):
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
        if self.kind in ("cylinder", "capsule"):
            a, b = self.fromto[:3], self.fromto[3:]
            ends = tuple(v * s[i % 3] for i, v in enumerate(self.fromto))
            axis = [abs(b[i] - a[i]) for i in range(3)]
            across = [s[i] for i in range(3) if axis[i] < max(axis)] or list(s)
            return replace(self, fromto=ends, radius=self.radius * sum(across) / len(across))
        pos = tuple(p * k for p, k in zip(self.pos, s, strict=True))
        if self.kind == "sphere":
            return replace(self, pos=pos, radius=self.radius * sum(s) / 3.0)
        return replace(self, pos=pos, half=tuple(h * k for h, k in zip(self.half, s, strict=True)))


@dataclass(frozen=True)
class Grip:
    """A place to grasp an object (object frame, m); see the catalog file for the fields."""

    kind: str
    center: Vec3
    axis: Vec3
    approach: Vec3
    span: float
    depth: float

    def scaled(self, s: Vec3) -> Grip:
        def along(v: Vec3) -> float:
            return math.sqrt(sum((v[i] * s[i]) ** 2 for i in range(3)))

        across = _unit(_cross(self.axis, self.approach))
        return replace(
            self,
            center=tuple(c * k for c, k in zip(self.center, s, strict=True)),
            span=self.span * along(across),
            depth=self.depth * along(self.approach),
        )


@dataclass(frozen=True)
class ObjectSpec:
    """Geometry of one object.

    ``size`` is the (x, y, z) outer extent in metres in the object frame, whose z axis is
    the object's upright axis when it rests on a table, unless ``upright_axis`` says otherwise.
    """

    key: str
    shape: str
    size: Vec3
    ycb_id: str | None = None
    upright_axis: Vec3 = (0.0, 0.0, 1.0)
    features: tuple[str, ...] = ()
    parts: tuple[Part, ...] = ()
    grips: dict[str, Grip] = field(default_factory=dict)

    @property
    def name(self) -> str:
        return self.key.replace("_", " ")

    @property
    def long_axis(self) -> int:
        """Index (0, 1, 2) of the object frame axis along which the object is longest."""
        return max(range(3), key=lambda i: self.size[i])

    def scaled(self, s: Vec3) -> ObjectSpec:
        """The same object stretched by factors ``s`` = (sx, sy, sz) along its axes."""
        return replace(
            self,
            size=tuple(v * k for v, k in zip(self.size, s, strict=True)),
            parts=tuple(p.scaled(s) for p in self.parts),
            grips={k: g.scaled(s) for k, g in self.grips.items()},
        )


@dataclass(frozen=True)
class ObjectCatalog:
    objects: dict[str, ObjectSpec]
    source: str

    def __contains__(self, key: object) -> bool:
        return key in self.objects

    def __getitem__(self, key: str) -> ObjectSpec:
        try:
            return self.objects[key]
        except KeyError:
            raise NotFoundError(
                f"{self.source}: no object {key!r} (known: {', '.join(sorted(self.objects))})"
            ) from None

    def keys(self) -> list[str]:
        return list(self.objects)


def _cross(a: Vec3, b: Vec3) -> Vec3:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _unit(v) -> Vec3:
    n = math.sqrt(sum(x * x for x in v))
    return tuple(x / n for x in v)


def parse_catalog(data: Any, source: str) -> ObjectCatalog:
    if not isinstance(data, dict) or not isinstance(data.get("objects"), dict):
        raise ValidationError(source, None, "objects", "is missing (expected a mapping of object entries)")
    objects = {}
    for key, raw in data["objects"].items():
        key = str(key)
        if not isinstance(raw, dict):
            raise ValidationError(source, key, None, "must be a mapping")
        shape = raw.get("shape")
        if shape not in SHAPES:
            raise ValidationError(source, key, "shape", f"is {shape!r}, expected one of {list(SHAPES)}")
        size = _vector(raw.get("size"), source, key, "size")
        if not all(0.0 < s < 5.0 for s in size):
            raise ValidationError(source, key, "size", f"is {list(size)}: each extent must be in (0, 5) m")
        up = _vector(raw.get("upright_axis", [0, 0, 1]), source, key, "upright_axis")
        norm = math.sqrt(sum(u * u for u in up))
        if not 0.99 < norm < 1.01:
            raise ValidationError(source, key, "upright_axis", f"must be a unit vector (norm {norm:.3f})")
        features = raw.get("features") or []
        bad = [f for f in features if f not in FEATURES] if isinstance(features, list) else [features]
        if bad:
            raise ValidationError(source, key, "features", f"unknown {bad}, expected some of {list(FEATURES)}")
        ycb_id = raw.get("ycb_id")
        parts = raw.get("parts") or []
        grips = raw.get("grips") or {}
        if not isinstance(parts, list):
            raise ValidationError(source, key, "parts", "must be a list of primitives")
        if not isinstance(grips, dict):
            raise ValidationError(source, key, "grips", "must be a mapping of grip kind to grip")
        objects[key] = ObjectSpec(
            key=key,
            shape=shape,
            size=size,
            ycb_id=None if ycb_id is None else str(ycb_id),
            upright_axis=tuple(u / norm for u in up),
            features=tuple(features),
            parts=tuple(_parse_part(p, source, key, f"parts[{i}]") for i, p in enumerate(parts)),
            grips={str(k): _parse_grip(str(k), g, source, key) for k, g in grips.items()},
        )
    return ObjectCatalog(objects, source)


def _parse_part(raw: Any, source: str, key: str, where: str) -> Part:
    if not isinstance(raw, dict) or not isinstance(raw.get("role"), str):
        raise ValidationError(source, key, where, "must be a mapping with a 'role'")
    kinds = [k for k in PART_KINDS if k in raw]
    if len(kinds) != 1:
        raise ValidationError(source, key, where, f"needs exactly one of {list(PART_KINDS)}")
    kind = kinds[0]
    alpha = raw.get("alpha", 1.0)
    if not isinstance(alpha, (int, float)) or not 0.0 < alpha <= 1.0:
        raise ValidationError(source, key, f"{where}.alpha", "must be in (0, 1]")
    common = {"role": raw["role"], "kind": kind, "alpha": float(alpha)}
    if kind in ("cylinder", "capsule"):
        ends = raw.get("fromto")
        ok = isinstance(ends, list) and len(ends) == 6 and all(_finite(v) for v in ends)
        if not ok or ends[:3] == ends[3:]:
            raise ValidationError(source, key, f"{where}.fromto", "must be six finite numbers, two distinct points")
        return Part(fromto=tuple(float(v) for v in ends), radius=_positive(raw[kind], source, key, where), **common)
    pos = _vector(raw.get("pos", [0, 0, 0]), source, key, f"{where}.pos")
    euler = _vector(raw.get("euler", [0, 0, 0]), source, key, f"{where}.euler")
    if kind == "sphere":
        return Part(pos=pos, radius=_positive(raw[kind], source, key, where), **common)
    half = _vector(raw[kind], source, key, f"{where}.{kind}")
    if not all(h > 0 for h in half):
        raise ValidationError(source, key, f"{where}.{kind}", "half sizes must be positive")
    return Part(pos=pos, half=half, euler=euler, **common)


def _parse_grip(kind: str, raw: Any, source: str, key: str) -> Grip:
    where = f"grips.{kind}"
    if kind not in GRIP_KINDS:
        raise ValidationError(source, key, where, f"unknown grip kind, expected one of {list(GRIP_KINDS)}")
    if not isinstance(raw, dict):
        raise ValidationError(source, key, where, "must be a mapping")
    center = _vector(raw.get("center"), source, key, f"{where}.center")
    axis = _vector(raw.get("axis"), source, key, f"{where}.axis")
    approach = _vector(raw.get("approach"), source, key, f"{where}.approach")
    if math.sqrt(sum(a * a for a in axis)) == 0 or math.sqrt(sum(a * a for a in approach)) == 0:
        raise ValidationError(source, key, where, "axis and approach must be nonzero")
    axis = _unit(axis)
    # Keep the approach perpendicular to the grip line.
    dot = sum(a * b for a, b in zip(axis, approach, strict=True))
    approach = tuple(p - dot * a for p, a in zip(approach, axis, strict=True))
    if math.sqrt(sum(a * a for a in approach)) < 1e-6:
        raise ValidationError(source, key, f"{where}.approach", "must not be parallel to the axis")
    span = _positive(raw.get("span"), source, key, f"{where}.span")
    depth = _positive(raw.get("depth", span), source, key, f"{where}.depth")
    return Grip(kind, center, axis, _unit(approach), span, depth)


def _finite(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _positive(value: Any, source: str, key: str, where: str) -> float:
    if not _finite(value) or value <= 0 or value > 5:
        raise ValidationError(source, key, where, f"is {value!r}, expected a size in (0, 5] m")
    return float(value)


def _vector(value: Any, source: str, key: str, field: str) -> tuple[float, float, float]:
    ok = isinstance(value, list) and len(value) == 3
    ok = ok and all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in value)
    if not ok:
        raise ValidationError(source, key, field, f"is {value!r}, expected a list of three finite numbers")
    return (float(value[0]), float(value[1]), float(value[2]))


def load_catalog(path: str | Path) -> ObjectCatalog:
    """Load a user object catalog YAML (same format as the shipped ``objects.yaml``)."""
    return parse_catalog(load_yaml_file(path), str(path))


@lru_cache(maxsize=1)
def default_catalog() -> ObjectCatalog:
    """The shipped catalog of the 21 household (YCB) objects."""
    return parse_catalog(load_package_yaml("grasp_map", "objects.yaml"), "grasp_map/data/objects.yaml")
