"""Which grip of an object a grasp type uses (data: ``grasp_map/data/grip_preferences.yaml``)."""

from __future__ import annotations

from functools import lru_cache

from grasp_map.catalog import Grip, ObjectSpec
from lfo_base.errors import NotFoundError, ValidationError
from lfo_base.yamlio import load_package_yaml


@lru_cache(maxsize=1)
def grip_preferences() -> dict[str, tuple[str, ...]]:
    source = "grasp_map/data/grip_preferences.yaml"
    data = load_package_yaml("grasp_map", "grip_preferences.yaml")
    prefs = data.get("grasp_types") if isinstance(data, dict) else None
    if not isinstance(prefs, dict):
        raise ValidationError(source, None, "grasp_types", "must map grasp types to grip kinds")
    return {str(k): tuple(v) for k, v in prefs.items()}


def choose_grip(obj: ObjectSpec, grasp_type: str) -> Grip:
    """The first grip of ``obj`` in the grasp type's preference list."""
    prefs = grip_preferences().get(grasp_type)
    if prefs is None:
        raise NotFoundError(f"no grip preferences for grasp type {grasp_type!r}")
    for kind in prefs:
        if kind in obj.grips:
            return obj.grips[kind]
    raise NotFoundError(
        f"object {obj.key!r} has no grip for {grasp_type!r} (needs one of {list(prefs)}, has {list(obj.grips)})"
    )
