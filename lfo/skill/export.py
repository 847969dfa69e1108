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

from lfo_base.errors import InputError
from lfo_base.yamlio import dump_yaml

FORMATS = ("ites", "tasqsym", "moveit")
_ITES_TASK = {
    "GRASP": "GRASP",
    "PICK": "PTG11",
    "BRING": "PTG12",
    "PLACE": "PTG13",
    "OPEN": "PTG3",
    "ROTATE": "PTG5",
    "WIPE": "PTG12",
    "RELEASE": "RELEASE",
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


def _positions(skill: dict) -> tuple[list, list]:
    wps = skill["waypoints"]
    return wps[0]["pose"]["position"], wps[-1]["pose"]["position"]


def to_ites(record: dict) -> dict:
    side = record["robot"].get("laterality", "right")
    parse = record["demonstration"]["parse"]
    tasks = []
    previous_end = None
    for skill in record["skills"]:
        start, end = _positions(skill)
        start = previous_end or start
        task = {
            "_task": _ITES_TASK[skill["skill"]],
            "hand_laterality": _param(side, "string", "hand", "unknown"),
            "start_laban": _param("", "string", "start hand posture (Labanotation); not observed"),
            "end_laban": _param("", "string", "end hand posture (Labanotation); not observed"),
        }
        if skill["skill"] == "GRASP":
            pre = skill["pregrasp_pose"]["position"]
            task.update(
                {
                    "approach_direction": _param(skill["approach_direction"], "vector", "hand approach", [0, 0, 1]),
                    "prepre_grasp_position": _param(pre, "vector", "pre-grasp hand position (m)"),
                    "start_position": _param(pre, "vector", "approach start (m)"),
                    "end_position": _param(skill["grasp_pose"]["position"], "vector", "grasp hand position (m)"),
                    "grasp_type": _param(
                        skill["coarse_class"].lower(),
                        "string",
                        f"coarse grasp type (Feix {skill['feix']}: {skill['grasp_type']})",
                    ),
                    "target_object_name": _param(record["object"]["key"], "string", "object name"),
                    "target_object_attribute": _param(", ".join(parse.get("attributes", [])), "string", "attributes"),
                    "object_upright_direction": _param([0, 0, 1], "vector", "object upright axis", [0, 0, 1]),
                }
            )
        elif skill["skill"] in ("PICK", "OPEN"):
            task["detach_direction"] = _param(skill["detach_direction"], "vector", "detach direction", [0, 0, 1])
            task["start_position"] = _param(start, "vector", "start (m)")
            if skill["skill"] == "OPEN":
                task["end_position"] = _param(end, "vector", "end (m)")
        elif skill["skill"] in ("BRING", "WIPE"):
            task["start_position"] = _param(start, "vector", "start (m)")
            task["end_position"] = _param(end, "vector", "end (m)")
            if skill["skill"] == "WIPE":
                task["hand_trajectory"] = _param(
                    [w["pose"]["position"] for w in skill["waypoints"]], "vector", "wiping stroke (m)"
                )
        elif skill["skill"] == "PLACE":
            task["attach_direction"] = _param(skill["attach_direction"], "vector", "attach direction", [0, 0, -1])
            task["start_position"] = _param(start, "vector", "start (m)")
        elif skill["skill"] == "ROTATE":
            centre = skill["rotation_center_m"]
            radius = sum((a - b) ** 2 for a, b in zip(start, centre, strict=True)) ** 0.5
            task.update(
                {
                    "hand_trajectory": _param(
                        [w["pose"]["position"] for w in skill["waypoints"]], "vector", "hand path (m)"
                    ),
                    "rotation_axis": _param(skill["rotation_axis"], "vector", "rotation axis", [0, 0, 1]),
                    "rotation_center_position": _param(centre, "vector", "rotation centre (m)"),
                    "rotation_radius": _param(round(radius, 6), "float", "rotation radius (m)"),
                    "start_position": _param(start, "vector", "start (m)"),
                    "end_position": _param(end, "vector", "end (m)"),
                }
            )
        elif skill["skill"] == "RELEASE":
            task["depart_direction"] = _param(skill["depart_direction"], "vector", "depart direction", [0, 0, 1])
            task["end_position"] = _param(end, "vector", "end (m)")
        tasks.append(task)
        previous_end = end
    tasks.append({"_task": "END"})
    image = record["demonstration"].get("image") or {}
    return {"version": "1.0", "rawdata_path": image.get("path", ""), "task_models": tasks}


def to_tasqsym(record: dict) -> dict:
    side = record["robot"].get("laterality", "right")
    target = record["object"]["key"]
    nodes = []
    for skill in record["skills"]:
        kind = skill["skill"]
        if kind == "GRASP":
            coarse = skill["coarse_class"].lower()
            nodes.append(
                {
                    "Node": "GRASP",
                    "@grasp_type": "power" if coarse == "hook" else coarse,
                    "@hand_laterality": side,
                    "@target": target,
                    "@approach_direction": skill["approach_direction"],
                    "@context": f"move the {side} hand to grasp the {target.replace('_', ' ')} using a "
                    f"{skill['grasp_type'].replace('_', ' ')} grasp ({coarse})",
                }
            )
        elif kind in ("PICK", "OPEN"):
            nodes.append(
                {
                    "Node": "PICK",
                    "@detach_direction": skill["detach_direction"],
                    "@context": f"{'pull' if kind == 'OPEN' else 'lift'} the {target.replace('_', ' ')}",
                }
            )
        elif kind in ("BRING", "ROTATE", "WIPE"):
            for wp in skill["waypoints"]:
                nodes.append(
                    {
                        "Node": "BRING",
                        "@destination": wp["pose"]["position"],
                        "@frame": record["frame"],
                        "@orientation": wp["pose"]["quaternion_wxyz"],
                        "@context": f"{kind.lower()}: {wp['name']} (orientation w, x, y, z)",
                    }
                )
        elif kind == "PLACE":
            nodes.append(
                {
                    "Node": "BRING",
                    "@destination": skill["waypoints"][0]["pose"]["position"],
                    "@frame": record["frame"],
                    "@orientation": skill["waypoints"][0]["pose"]["quaternion_wxyz"],
                    "@context": "move above the destination (orientation w, x, y, z)",
                }
            )
            nodes.append(
                {
                    "Node": "PLACE",
                    "@attach_direction": skill["attach_direction"],
                    "@context": f"put the {target.replace('_', ' ')} down",
                }
            )
        elif kind == "RELEASE":
            nodes.append(
                {
                    "Node": "RELEASE",
                    "@depart_direction": skill["depart_direction"],
                    "@context": f"release the {target.replace('_', ' ')} and move the hand away",
                }
            )
    return {"root": {"BehaviorTree": {"ID": "MainTree", "Tree": [{"Sequence": nodes}]}}}


def _vector3(v) -> dict:
    return {"x": float(v[0]), "y": float(v[1]), "z": float(v[2])}


def to_moveit(record: dict) -> list[dict]:
    grasp = next(s for s in record["skills"] if s["skill"] == "GRASP")
    release = next((s for s in record["skills"] if s["skill"] == "RELEASE"), None)
    pick = next((s for s in record["skills"] if s["skill"] == "PICK"), None)
    frame = record["frame"]
    w, x, y, z = grasp["grasp_pose"]["quaternion_wxyz"]
    header = {"frame_id": frame}
    pre, closed = grasp["pregrasp_hand"], grasp["grasp_hand"]
    retreat = pick["detach_direction"] if pick else [-v for v in grasp["approach_direction"]]
    return [
        {
            "id": f"{record['object']['key']}_{grasp['grasp_type']}",
            "pre_grasp_posture": {
                "joint_names": pre["joint_names"],
                "points": [{"positions": pre["positions"], "time_from_start": {"sec": 0, "nanosec": 0}}],
            },
            "grasp_posture": {
                "joint_names": closed["joint_names"],
                "points": [
                    {
                        "positions": closed["positions"],
                        "efforts": closed.get("efforts", []),
                        "time_from_start": {"sec": 1, "nanosec": 0},
                    }
                ],
            },
            "grasp_pose": {
                "header": header,
                "pose": {
                    "position": _vector3(grasp["grasp_pose"]["position"]),
                    "orientation": {"x": x, "y": y, "z": z, "w": w},
                },
            },
            "grasp_quality": float(record["recognition"]["posterior"].get(grasp["grasp_type"], 0.0)),
            "pre_grasp_approach": {
                "direction": {"header": header, "vector": _vector3(grasp["approach_direction"])},
                "desired_distance": float(grasp["standoff_m"]),
                "min_distance": 0.5 * grasp["standoff_m"],
            },
            "post_grasp_retreat": {
                "direction": {"header": header, "vector": _vector3(retreat)},
                "desired_distance": 0.1,
                "min_distance": 0.05,
            },
            "post_place_retreat": {
                "direction": {
                    "header": header,
                    "vector": _vector3(release["depart_direction"] if release else [0, 0, 1]),
                },
                "desired_distance": 0.1,
                "min_distance": 0.05,
            },
            "max_contact_force": float(max(closed.get("efforts", [0.0]) or [0.0])),
            "allowed_touch_objects": [record["object"]["key"]],
        }
    ]


def export(record: dict, fmt: str) -> str:
    """The record in ``fmt`` as text."""
    if fmt not in FORMATS:
        raise InputError(f"unknown export format {fmt!r} (choose from {', '.join(FORMATS)})")
    if fmt == "moveit":
        grasp = next((s for s in record["skills"] if s["skill"] == "GRASP"), None)
        if grasp is None:
            raise InputError("the record has no GRASP skill (infeasible plan): nothing to export to MoveIt")
        head = (
            f"# moveit_msgs/Grasp list exported by lfo; grasp_pose is of the tool frame "
            f"{record['robot']['tool_frame']!r} in {record['frame']!r}\n"
        )
        return head + dump_yaml(to_moveit(record))
    data = to_ites(record) if fmt == "ites" else to_tasqsym(record)
    return json.dumps(data, indent=2) + "\n"
