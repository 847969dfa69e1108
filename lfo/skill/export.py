"""Exporters from lfo's skill record to the formats robot software already runs.

- ``ites``: Microsoft LfO task models (Interactive Task Encoding System) JSON: GRASP,
  PTG11 (pick), PTG12 (bring / move), PTG13 (place), PTG3 (open), PTG5 (rotate), RELEASE,
  END; every parameter in the ITES shape ``{value, source, inheritable_entry, default,
  coordinate_system, type, description, filled_by_daemon}``.
- ``tasqsym``: a Microsoft tasqsym behaviour tree (``root.BehaviorTree.Tree[0].Sequence``)
  of GRASP / PICK / BRING / PLACE / RELEASE nodes with ``@`` parameters.
- ``moveit``: a YAML list of ``moveit_msgs/Grasp`` messages (geometry_msgs quaternions
  have named fields x, y, z, w).

Directions and positions are in the robot base frame (ITES's "world"), in metres.
"""

from __future__ import annotations

import json

from lfo.skill import EXPORT_FORMATS
from lfo.skill.record import Skill, SkillRecord
from lfo_base.errors import InputError
from lfo_base.yamlio import dump_yaml

FORMATS = EXPORT_FORMATS
_ITES_TASK = {
    Skill.GRASP: "GRASP",
    Skill.PICK: "PTG11",
    Skill.BRING: "PTG12",
    Skill.PLACE: "PTG13",
    Skill.OPEN: "PTG3",
    Skill.ROTATE: "PTG5",
    Skill.WIPE: "PTG12",
    Skill.RELEASE: "RELEASE",
}


def _param(value, kind: str, description: str, default=None) -> dict:
    return {
        "value": value,
        "source": "demostration",
        "inheritable_entry": "",
        "default": default,
        "coordinate_system": "world" if kind == "vector" else "",
        "type": kind,
        "description": description,
        "filled_by_daemon": False,
    }


def _positions(skill) -> tuple[list, list]:
    wps = skill.waypoints
    return list(wps[0].pose.position), list(wps[-1].pose.position)


def _v(values) -> list[float]:
    return [float(v) for v in values]


def to_ites(record: SkillRecord) -> dict:
    side = record.robot.laterality
    tasks = []
    previous_end = None
    for skill in record.skills:
        start, end = _positions(skill)
        start = previous_end or start
        task = {
            "_task": _ITES_TASK[skill.skill],
            "hand_laterality": _param(side, "string", "hand", "unknown"),
            "start_laban": _param("", "string", "start hand posture (Labanotation); not observed"),
            "end_laban": _param("", "string", "end hand posture (Labanotation); not observed"),
        }
        task.update(_ites_parameters(record, skill, start, end))
        tasks.append(task)
        previous_end = end
    tasks.append({"_task": "END"})
    image = record.demonstration.image
    return {"version": "1.0", "rawdata_path": image.path if image else "", "task_models": tasks}


def _ites_parameters(record: SkillRecord, skill, start: list, end: list) -> dict:
    """The ITES parameters of one skill (start and end positions in m)."""
    kind = skill.skill
    if kind is Skill.GRASP:
        pre = _v(skill.pregrasp_pose.position)
        return {
            "approach_direction": _param(_v(skill.approach_direction), "vector", "hand approach", [0, 0, 1]),
            "prepre_grasp_position": _param(pre, "vector", "pre-grasp hand position (m)"),
            "start_position": _param(pre, "vector", "approach start (m)"),
            "end_position": _param(_v(skill.grasp_pose.position), "vector", "grasp hand position (m)"),
            "grasp_type": _param(
                skill.coarse_class.lower(), "string", f"coarse grasp type (Feix {skill.feix}: {skill.grasp_type})"
            ),
            "target_object_name": _param(record.object.key, "string", "object name"),
            "target_object_attribute": _param(
                ", ".join(record.demonstration.parse.attributes), "string", "attributes"
            ),
            "object_upright_direction": _param([0, 0, 1], "vector", "object upright axis", [0, 0, 1]),
        }
    if kind in (Skill.PICK, Skill.OPEN):
        out = {
            "detach_direction": _param(_v(skill.detach_direction), "vector", "detach direction", [0, 0, 1]),
            "start_position": _param(start, "vector", "start (m)"),
        }
        if kind is Skill.OPEN:
            out["end_position"] = _param(end, "vector", "end (m)")
        return out
    if kind in (Skill.BRING, Skill.WIPE):
        out = {"start_position": _param(start, "vector", "start (m)"), "end_position": _param(end, "vector", "end (m)")}
        if kind is Skill.WIPE:
            stroke = [_v(w.pose.position) for w in skill.waypoints]
            out["hand_trajectory"] = _param(stroke, "vector", "wiping stroke (m)")
        return out
    if kind is Skill.PLACE:
        return {
            "attach_direction": _param(_v(skill.attach_direction), "vector", "attach direction", [0, 0, -1]),
            "start_position": _param(start, "vector", "start (m)"),
        }
    if kind is Skill.ROTATE:
        centre = _v(skill.rotation_center_m)
        radius = sum((a - b) ** 2 for a, b in zip(start, centre, strict=True)) ** 0.5
        return {
            "hand_trajectory": _param([_v(w.pose.position) for w in skill.waypoints], "vector", "hand path (m)"),
            "rotation_axis": _param(_v(skill.rotation_axis), "vector", "rotation axis", [0, 0, 1]),
            "rotation_center_position": _param(centre, "vector", "rotation centre (m)"),
            "rotation_radius": _param(round(radius, 6), "float", "rotation radius (m)"),
            "start_position": _param(start, "vector", "start (m)"),
            "end_position": _param(end, "vector", "end (m)"),
        }
    return {  # RELEASE
        "depart_direction": _param(_v(skill.depart_direction), "vector", "depart direction", [0, 0, 1]),
        "end_position": _param(end, "vector", "end (m)"),
    }


def to_tasqsym(record: SkillRecord) -> dict:
    side = record.robot.laterality
    target = record.object.key.replace("_", " ")
    nodes = []
    for skill in record.skills:
        kind = skill.skill
        if kind is Skill.GRASP:
            coarse = skill.coarse_class.lower()
            nodes.append(
                {
                    "Node": "GRASP",
                    "@grasp_type": "power" if coarse == "hook" else coarse,
                    "@hand_laterality": side,
                    "@target": record.object.key,
                    "@approach_direction": _v(skill.approach_direction),
                    "@context": f"move the {side} hand to grasp the {target} using a "
                    f"{skill.grasp_type.replace('_', ' ')} grasp ({coarse})",
                }
            )
        elif kind in (Skill.PICK, Skill.OPEN):
            action = "pull" if kind is Skill.OPEN else "lift"
            nodes.append(
                {"Node": "PICK", "@detach_direction": _v(skill.detach_direction), "@context": f"{action} the {target}"}
            )
        elif kind in (Skill.BRING, Skill.ROTATE, Skill.WIPE):
            nodes += [_bring(record, wp, f"{kind.value.lower()}: {wp.name}") for wp in skill.waypoints]
        elif kind is Skill.PLACE:
            nodes.append(_bring(record, skill.waypoints[0], "move above the destination"))
            nodes.append(
                {"Node": "PLACE", "@attach_direction": _v(skill.attach_direction), "@context": f"put the {target} down"}
            )
        elif kind is Skill.RELEASE:
            nodes.append(
                {
                    "Node": "RELEASE",
                    "@depart_direction": _v(skill.depart_direction),
                    "@context": f"release the {target} and move the hand away",
                }
            )
    return {"root": {"BehaviorTree": {"ID": "MainTree", "Tree": [{"Sequence": nodes}]}}}


def _bring(record: SkillRecord, wp, context: str) -> dict:
    return {
        "Node": "BRING",
        "@destination": _v(wp.pose.position),
        "@frame": record.frame,
        "@orientation": _v(wp.pose.quaternion_wxyz),
        "@context": f"{context} (orientation w, x, y, z)",
    }


def _vector3(v) -> dict:
    return {"x": float(v[0]), "y": float(v[1]), "z": float(v[2])}


def to_moveit(record: SkillRecord) -> list[dict]:
    grasp = record.grasp
    if grasp is None:
        raise InputError("the record has no GRASP skill (infeasible plan): nothing to export to MoveIt")
    release, pick = record.first(Skill.RELEASE), record.first(Skill.PICK)
    header = {"frame_id": record.frame}
    w, x, y, z = grasp.grasp_pose.quaternion_wxyz
    pre, closed = grasp.pregrasp_hand, grasp.grasp_hand
    efforts = _v(closed.efforts or [])
    retreat = _v(pick.detach_direction) if pick else [-v for v in grasp.approach_direction]
    return [
        {
            "id": f"{record.object.key}_{grasp.grasp_type}",
            "pre_grasp_posture": {
                "joint_names": list(pre.joint_names),
                "points": [{"positions": _v(pre.positions), "time_from_start": {"sec": 0, "nanosec": 0}}],
            },
            "grasp_posture": {
                "joint_names": list(closed.joint_names),
                "points": [
                    {"positions": _v(closed.positions), "efforts": efforts, "time_from_start": {"sec": 1, "nanosec": 0}}
                ],
            },
            "grasp_pose": {
                "header": header,
                "pose": {
                    "position": _vector3(grasp.grasp_pose.position),
                    "orientation": {"x": float(x), "y": float(y), "z": float(z), "w": float(w)},
                },
            },
            "grasp_quality": float(record.recognition.posterior.get(grasp.grasp_type, 0.0)),
            "pre_grasp_approach": {
                "direction": {"header": header, "vector": _vector3(grasp.approach_direction)},
                "desired_distance": float(grasp.standoff_m),
                "min_distance": 0.5 * grasp.standoff_m,
            },
            "post_grasp_retreat": {
                "direction": {"header": header, "vector": _vector3(retreat)},
                "desired_distance": 0.1,
                "min_distance": 0.05,
            },
            "post_place_retreat": {
                "direction": {
                    "header": header,
                    "vector": _vector3(release.depart_direction if release else [0, 0, 1]),
                },
                "desired_distance": 0.1,
                "min_distance": 0.05,
            },
            "max_contact_force": float(max(efforts or [0.0])),
            "allowed_touch_objects": [record.object.key],
        }
    ]


def export(record: SkillRecord, fmt: str) -> str:
    """The record in ``fmt`` as text."""
    if fmt not in FORMATS:
        raise InputError(f"unknown export format {fmt!r} (choose from {', '.join(FORMATS)})")
    if fmt == "moveit":
        moveit = to_moveit(record)
        head = (
            f"# moveit_msgs/Grasp list exported by lfo; grasp_pose is of the tool frame "
            f"{record.robot.tool_frame!r} in {record.frame!r}\n"
        )
        return head + dump_yaml(moveit)
    data = to_ites(record) if fmt == "ites" else to_tasqsym(record)
    return json.dumps(data, indent=2) + "\n"
