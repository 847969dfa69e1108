"""ROS messages from plain data, built strictly against the messages' definitions, and rosbag2 files.

The definitions come from rosbags' typestores (ROS 2 Humble, ROS 1 Noetic: std_msgs,
geometry_msgs, trajectory_msgs, builtin_interfaces) plus moveit_msgs' Grasp and
GripperTranslation, which ship in ``lfo/data/ros``. :func:`build_message` turns plain data
(the YAML ``lfo export --format moveit`` writes) into a message only if every field of the
definition is given, no other, each of its type; durations and times are ``sec`` /
``nanosec`` in ROS 2 and ``secs`` / ``nsecs`` in ROS 1, as each one's YAML spells them.
"""

from __future__ import annotations

import math
import os
import shutil
import tempfile
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from lfo_base.errors import InputError

ROS_VERSIONS = (1, 2)
GRASP = "moveit_msgs/msg/Grasp"
JOINT_TRAJECTORY = "trajectory_msgs/msg/JointTrajectory"
TIME_TYPES = ("builtin_interfaces/msg/Time", "builtin_interfaces/msg/Duration")
_ROS1_TIME_FIELDS = {"secs": "sec", "nsecs": "nanosec"}
_INT_RANGES = {
    f"{sign}int{bits}": ((0, 2**bits - 1) if sign else (-(2 ** (bits - 1)), 2 ** (bits - 1) - 1))
    for sign in ("", "u")
    for bits in (8, 16, 32, 64)
}
_FLOATS = {"float32": np.float32, "float64": np.float64}


@cache
def typestore(ros: int = 2):
    """The rosbags typestore of ROS ``ros`` (1 or 2) with moveit_msgs' Grasp registered."""
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    if ros not in ROS_VERSIONS:
        raise InputError(f"--ros {ros}: choose 1 or 2")
    store = get_typestore(Stores.ROS2_HUMBLE if ros == 2 else Stores.ROS1_NOETIC)
    types: dict = {}
    for name in ("GripperTranslation", "Grasp"):
        text = resources.files("lfo").joinpath("data", "ros", f"{name}.msg").read_text(encoding="utf-8")
        types.update(get_types_from_msg(text, f"moveit_msgs/msg/{name}"))
    store.register(types)
    return store


def build_message(store, typename: str, data: Any, ros: int = 2, where: str | None = None):
    """The message ``typename`` from plain data; an :class:`InputError` names the first field that
    is missing, unknown or of the wrong type (``where`` is the path to it)."""
    where = where or typename
    if typename not in store.fielddefs:
        raise InputError(f"{where}: no message type {typename!r} in the typestore")
    if not isinstance(data, dict):
        raise InputError(f"{where}: a {typename} must be a mapping, not {type(data).__name__}")
    fields = store.fielddefs[typename][1]
    names = {name: name for name, _ in fields}
    if ros == 1 and typename in TIME_TYPES:
        names = {written: name for written, name in _ROS1_TIME_FIELDS.items()}
    unknown = sorted(set(data) - set(names))
    if unknown:
        raise InputError(f"{where}: {typename} has no field {unknown[0]!r} (its fields: {', '.join(names)})")
    missing = [written for written in names if written not in data]
    if missing:
        raise InputError(f"{where}: {typename} needs field {missing[0]!r}")
    kinds = dict(fields)
    values = {
        names[written]: _value(store, kinds[names[written]], value, ros, f"{where}.{written}")
        for written, value in data.items()
    }
    return store.types[typename](**values)


def _value(store, kind, value: Any, ros: int, where: str):
    from rosbags.typesys.base import Nodetype

    node, detail = kind
    if node == Nodetype.NAME:
        return build_message(store, detail, value, ros, where)
    if node == Nodetype.BASE:
        return _base(detail[0], value, where)
    element, size = detail
    if not isinstance(value, list):
        raise InputError(f"{where}: expected a list, not {type(value).__name__}")
    if node == Nodetype.ARRAY and len(value) != size:
        raise InputError(f"{where}: expected {size} values, got {len(value)}")
    items = [_value(store, element, v, ros, f"{where}[{i}]") for i, v in enumerate(value)]
    if element[0] == Nodetype.BASE and element[1][0] != "string":
        return np.asarray(items, dtype=_FLOATS.get(element[1][0], element[1][0]))
    return items


def _base(kind: str, value: Any, where: str):
    if kind == "string":
        if not isinstance(value, str):
            raise InputError(f"{where}: expected text, not {type(value).__name__}")
        return value
    if kind == "bool":
        if not isinstance(value, bool):
            raise InputError(f"{where}: expected true or false, not {value!r}")
        return value
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise InputError(f"{where}: expected a number ({kind}), not {value!r}")
    if kind in _FLOATS:
        if not math.isfinite(value):
            raise InputError(f"{where}: {value!r} is not a finite number")
        return float(value)
    low, high = _INT_RANGES[kind]
    if not isinstance(value, int) or not low <= value <= high:
        raise InputError(f"{where}: expected a whole number in [{low}, {high}] ({kind}), not {value!r}")
    return value


def serialize(store, message, typename: str, ros: int = 2) -> bytes:
    """The message on the wire: CDR for ROS 2, the ROS 1 format for ROS 1."""
    return store.serialize_cdr(message, typename) if ros == 2 else store.serialize_ros1(message, typename)


def write_bag(directory: str | os.PathLike, messages: list[tuple[str, str, dict, float]]) -> Path:
    """A rosbag2 (sqlite3, ROS 2 Humble types) at ``directory`` holding ``messages``: (topic,
    message type, plain data, time in s). Written in a temporary folder beside it and moved in
    place, so a failure leaves nothing; an existing ``directory`` is never overwritten."""
    from rosbags.rosbag2 import Writer

    target = Path(directory)
    if target.exists():
        raise InputError(f"{target}: already exists (a rosbag2 is a new folder; choose another name)")
    store = typestore(2)
    built = [(topic, kind, build_message(store, kind, data, 2, f"{topic} message"), t) for topic, kind, data, t in messages]
    parent = target.parent if str(target.parent) else Path(".")
    if not parent.is_dir():
        raise InputError(f"{target}: folder {parent} does not exist")
    scratch = Path(tempfile.mkdtemp(prefix=f".{target.name}.", dir=parent))
    try:
        bag = scratch / target.name
        with Writer(bag, version=9) as writer:
            connections = {}
            for topic, kind, _, _ in built:
                if topic not in connections:
                    connections[topic] = writer.add_connection(topic, kind, typestore=store)
            for topic, kind, message, t in built:
                writer.write(connections[topic], round(t * 1e9), serialize(store, message, kind))
        os.replace(bag, target)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    return target
