"""The skill record: one demonstration turned into a grasp-then-manipulate robot skill.

A versioned YAML (or JSON) document whose schema is ``lfo/data/skill_record.schema.yaml``:
the demonstration (instruction, parse, image path and SHA-256, where the object pose came
from), the recognition (method, p(g|i), affordance match and distribution, fused
posterior, chosen grasp type, flags), the robot and hand, the object and its pose, and an
ordered list of skills (GRASP, then the task's PICK/BRING/PLACE/ROTATE/WIPE/OPEN, then
RELEASE) with their parameters and waypoints, each with its IK solution. Units are SI,
poses are in the robot base frame, quaternions are (w, x, y, z).
"""

from __future__ import annotations

import hashlib
import json
import math
from functools import lru_cache
from pathlib import Path
from typing import Any

from lfo import __version__
from lfo_base.atomic import write_atomic
from lfo_base.errors import InputError, ValidationError
from lfo_base.poses import quaternion_wxyz
from lfo_base.yamlio import dump_yaml, load_package_yaml, load_yaml_file, read_json_file

FORMAT = "lfo-skill-record"
VERSION = 1


@lru_cache(maxsize=1)
def schema() -> dict:
    return load_package_yaml("lfo", "skill_record.schema.yaml")


def sha256_of(path: str | Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def _pose(pose) -> dict:
    return {
        "position": [round(float(v), 6) for v in pose.translation],
        "quaternion_wxyz": [round(float(v), 8) for v in quaternion_wxyz(pose)],
    }


def _round(values) -> list[float]:
    return [round(float(v), 7) for v in values]


def build_record(
    *,
    instruction: str,
    parse: dict,
    image: str | None,
    pose_source: str,
    recognition: dict,
    robot,
    plan,
    obj,
    scene,
    taxonomy,
) -> dict:
    """The record of one planned demonstration (plain data, ready for YAML or JSON)."""
    grasp_type = taxonomy[plan.grasp_type]
    hand_joints = list(robot.spec.hand_joints)
    skills = []
    for step in plan.steps:
        entry: dict[str, Any] = {"skill": step.skill}
        if step.skill == "GRASP":
            candidate = plan.candidate
            grasp_map_posture = plan.hand_closed
            entry.update(
                {
                    "grasp_type": grasp_type.id,
                    "feix": grasp_type.feix,
                    "coarse_class": grasp_type.lfo_class,
                    "grasp_class": grasp_type.grasp_class,
                    "approximated": plan.approximated,
                    "grip": candidate.label,
                    "span_m": round(candidate.span, 6),
                    "approach_direction": _round(candidate.approach),
                    "standoff_m": step.params["standoff_m"],
                    "pregrasp_pose": _pose(candidate.pregrasp),
                    "grasp_pose": _pose(candidate.pose),
                    "pregrasp_hand": {
                        "joint_names": hand_joints,
                        "positions": _round(plan.hand_open[j] for j in hand_joints),
                    },
                    "grasp_hand": {
                        "joint_names": hand_joints,
                        "positions": _round(grasp_map_posture[j] for j in hand_joints),
                        "efforts": _round(plan.hand_efforts.get(j, 0.0) for j in hand_joints),
                    },
                }
            )
        else:
            entry.update({k: (_round(v) if isinstance(v, list) else v) for k, v in step.params.items()})
        entry["waypoints"] = [
            {
                "name": wp.name,
                "pose": _pose(wp.pose),
                "hand": wp.hand,
                "q": _round(wp.q),
                "ik": {
                    "converged": bool(wp.ik.converged),
                    "position_error_m": float(wp.ik.position_error),
                    "rotation_error_rad": float(wp.ik.rotation_error),
                    "iterations": int(wp.ik.iterations),
                    "seconds": round(float(wp.ik.seconds), 6),
                    "backend": wp.ik.backend,
                    "reason": wp.ik.reason,
                },
            }
            for wp in step.waypoints
        ]
        skills.append(entry)
    return {
        "format": FORMAT,
        "version": VERSION,
        "units": {"length": "m", "angle": "rad", "time": "s"},
        "quaternion_order": "wxyz",
        "frame": f"{robot.name} base",
        "created_by": f"lfo {__version__}",
        "demonstration": {
            "instruction": instruction,
            "parse": parse,
            "image": {"path": str(image), "sha256": sha256_of(image)} if image else None,
            "object_pose_source": pose_source,
        },
        "recognition": recognition,
        "robot": {
            "name": robot.name,
            "hand": robot.spec.hand,
            "tool_frame": robot.spec.tool_frame,
            "joint_names": [robot.model.names[j] for j in range(1, robot.model.njoints)],
            "laterality": parse.get("laterality") or "right",
        },
        "object": {
            "key": obj.key,
            "shape": obj.shape,
            "size_m": _round(obj.size),
            "pose": _pose(scene.pose),
            "table_height_m": float(scene.table_height),
        },
        "feasible": bool(plan.feasible),
        "flags": list(plan.flags) + list(recognition.get("flags", [])),
        "rejected_candidates": plan.rejected,
        "skills": skills,
    }


def validate(record: Any, source: str) -> dict:
    """Check a record against the schema; the first problem is reported with its field path."""
    import jsonschema

    validator = jsonschema.Draft202012Validator(schema())
    errors = sorted(validator.iter_errors(record), key=lambda e: list(e.absolute_path))
    if errors:
        first = errors[0]
        where = (
            "".join(
                f"[{p}]" if isinstance(p, int) else (f".{p}" if i else str(p))
                for i, p in enumerate(first.absolute_path)
            )
            or None
        )
        raise ValidationError(source, None, where, first.message)
    bad = _non_finite(record, "")
    if bad is not None:  # JSON Schema's "number" admits NaN and inf; a robot must never get one
        raise ValidationError(source, None, bad, "is not a finite number")
    return record


def _non_finite(value: Any, where: str) -> str | None:
    """Path of the first NaN or infinite number inside ``value``, else None."""
    if isinstance(value, float):
        return None if math.isfinite(value) else where
    if isinstance(value, dict):
        items = ((f"{where}.{k}" if where else str(k), v) for k, v in value.items())
    elif isinstance(value, list):
        items = ((f"{where}[{i}]", v) for i, v in enumerate(value))
    else:
        return None
    for path, item in items:
        found = _non_finite(item, path)
        if found is not None:
            return found
    return None


def save_record(record: dict, path: str | Path) -> Path:
    """Validate, then write atomically: JSON for ``.json``, else YAML."""
    validate(record, str(path))
    path = Path(path)
    text = json.dumps(record, indent=2) + "\n" if path.suffix.lower() == ".json" else dump_yaml(record)
    return write_atomic(path, text)


def load_record(path: str | Path) -> dict:
    """Load and validate a record (YAML or JSON)."""
    path = Path(path)
    if path.suffix.lower() == ".json":
        data = read_json_file(str(path), "skill record")
    else:
        data = load_yaml_file(path)
    if not isinstance(data, dict):
        raise InputError(f"{path}: not a skill record (expected a mapping)")
    return validate(data, str(path))
