"""The YAML files users edit: check one, or save one without ever leaving an invalid file.

Kinds: ``affordance`` (database), ``grasp-map`` (grasp type to hand posture), ``catalog``
(object geometry and grips), ``scene`` (object pose), ``robot`` (robot YAML). Files that
carry a ``format:`` line are recognised by it; a scene also by its ``pose``.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from lfo_base.atomic import file_lock, write_atomic
from lfo_base.errors import InputError, ValidationError
from lfo_base.yamlio import dump_yaml, load_yaml_file, parse_yaml

_FORMATS = {
    "lfo-affordance": "affordance",
    "lfo-grasp-map": "grasp-map",
    "lfo-objects": "catalog",
    "lfo-robot": "robot",
    "lfo-scene": "scene",
}


def _parsers() -> dict[str, Callable[[Any, str], Any]]:
    from grasp_map.catalog import parse_catalog
    from grasp_map.hand_map import parse_hand_map
    from lfo.affordance import AffordanceDB
    from lfo.skill.scene import parse_scene
    from robots.model import parse_spec

    def robot(data: Any, source: str):  # a robot file's paths are relative to its folder
        return parse_spec(data, source, Path(source).resolve().parent)

    return {
        "affordance": AffordanceDB.from_dict,
        "grasp-map": parse_hand_map,
        "catalog": parse_catalog,
        "scene": parse_scene,
        "robot": robot,
    }


KINDS = ("affordance", "grasp-map", "catalog", "scene", "robot")


def detect_kind(data: Any, source: str) -> str:
    """The kind of a parsed user file, from its ``format`` field (a scene: from ``pose``)."""
    if isinstance(data, dict):
        if data.get("format") in _FORMATS:
            return _FORMATS[data["format"]]
        if "pose" in data:
            return "scene"
    raise InputError(
        f"{source}: cannot tell what kind of file this is (no known 'format:'); give --kind {'|'.join(KINDS)}"
    )


def validate(data: Any, kind: str, source: str) -> Any:
    """Parse ``data`` as ``kind``; returns the parsed object or raises a one-line ValidationError."""
    if kind not in KINDS:
        raise InputError(f"unknown file kind {kind!r} (known: {', '.join(KINDS)})")
    return _parsers()[kind](data, source)


def check_file(path: str | Path, kind: str | None = None) -> tuple[str, Any]:
    """Load and validate a user file; returns (kind, parsed object)."""
    data = load_yaml_file(path)
    if data is None:
        raise InputError(f"{path}: file is empty")
    kind = kind or detect_kind(data, str(path))
    parsed = validate(data, kind, str(path))
    _check_model(kind, path)
    return kind, parsed


def _check_model(kind: str, path: str | Path) -> None:
    """A robot file is only valid if its model builds (joints and frames exist) and its hand's
    grasp map loads and fits it (hand joints, hand frame = tool frame)."""
    if kind == "robot":
        from grasp_map.hand_map import hand_map_for
        from robots.model import load_robot

        robot = load_robot(Path(path))  # built again whenever the file's content changed
        if robot.spec.hand is not None:
            hand_map_for(robot)


def save_file(path: str | Path, data: Any, kind: str) -> Path:
    """Write ``data`` (plain YAML-able values) as a ``kind`` file at ``path``.

    The text is validated as it will be read back before anything is written; the write is
    atomic, keeps the previous version as ``<path>.bak``, and holds the file's lock.
    """
    path = Path(path)
    text = data if isinstance(data, str) else dump_yaml(data)
    validate(parse_yaml(text, str(path)), kind, str(path))
    if kind == "robot":
        trial = path.with_name(f".{path.stem}.check.yaml")
        write_atomic(trial, text, backup=False)
        try:
            _check_model(kind, trial)
        except ValidationError as err:  # name the user's file, not the trial copy
            raise ValidationError(str(path), err.entry, err.field, err.problem) from None
        finally:
            trial.unlink(missing_ok=True)
    with file_lock(path):
        return write_atomic(path, text)
