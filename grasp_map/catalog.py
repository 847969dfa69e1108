"""The object catalog: shape, size and upright axis of each known object."""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from lfo.errors import NotFoundError, ValidationError
from lfo.yamlio import load_package_yaml, load_yaml_file

SHAPES = ("box", "cylinder", "sphere", "ellipsoid", "capsule", "disk", "bowl", "thin_box")
FEATURES = ("handle", "stem", "neck", "blade")


@dataclass(frozen=True)
class ObjectSpec:
    """Geometry of one object.

    ``size`` is the (x, y, z) outer extent in metres in the object frame, whose z axis is
    the object's upright axis when it rests on a table, unless ``upright_axis`` says otherwise.
    """

    key: str
    shape: str
    size: tuple[float, float, float]
    ycb_id: str | None = None
    upright_axis: tuple[float, float, float] = (0.0, 0.0, 1.0)
    features: tuple[str, ...] = ()

    @property
    def name(self) -> str:
        return self.key.replace("_", " ")

    @property
    def long_axis(self) -> int:
        """Index (0, 1, 2) of the object frame axis along which the object is longest."""
        return max(range(3), key=lambda i: self.size[i])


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
        objects[key] = ObjectSpec(
            key=key,
            shape=shape,
            size=size,
            ycb_id=None if ycb_id is None else str(ycb_id),
            upright_axis=tuple(u / norm for u in up),
            features=tuple(features),
        )
    return ObjectCatalog(objects, source)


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
