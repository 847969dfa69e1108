"""Exporters from lfo's skill record to the formats robot software already runs.

- ``ites``: Microsoft LfO task models (Interactive Task Encoding System) JSON: PTG12 (the
  approach from where the hand starts), GRASP, PTG11 (pick), PTG12 (bring / move), PTG13
  (place), PTG3 (open), PTG5 (rotate), RELEASE, END; every parameter in the ITES shape
  ``{value, source, inheritable_entry, default, coordinate_system, type, description,
  filled_by_daemon}``, with the pipeline's own spelling ``"demostration"`` and, as its task
  compiler does, GRASP's ``prepre_grasp_position`` = the previous task's start.
- ``tasqsym``: a Microsoft tasqsym behaviour tree (``root.BehaviorTree.Tree[0].Sequence``)
  of GRASP / PICK / BRING / PLACE / RELEASE nodes with ``@`` parameters as its decoders read
  them: BRING in ``@frame: "origin"`` (the base robot's origin, the record's frame) with
  quaternions (x, y, z, w); ``@grasp_type`` the Feix class (power / precision).
- ``moveit``: a YAML list of ``moveit_msgs/Grasp`` messages, every field of the message
  given (ROS 2 durations ``sec`` / ``nanosec``, ROS 1 ``secs`` / ``nsecs``); frames are URDF
  links; ``grasp_pose`` is of the end effector's parent link; quaternions are named x, y, z, w.
- ``rosbag``: a rosbag2 folder (:mod:`lfo.skill.ros`): the Grasp on ``/lfo/grasp`` and each
  skill step's timed JointTrajectory on ``/lfo/joint_trajectory``.

Directions and positions are in the record's frame, the robot's base link, in metres.
"""

from __future__ import annotations

import json

from lfo.skill import EXPORT_FORMATS
from lfo.skill.record import PoseRecord, Skill, SkillRecord
from lfo_base.errors import InputError
from lfo_base.yamlio import dump_yaml

FORMATS = EXPORT_FORMATS
TEXT_FORMATS = tuple(f for f in FORMATS if f != "rosbag")  # the ones :func:`export` returns as text
GRASP_TOPIC, TRAJECTORY_TOPIC = "/lfo/grasp", "/lfo/joint_trajectory"
_TASQSYM_GRASP = {"power": "power", "precision": "precision", "intermediate": "precision"}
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


def _param(value, kind: str, description: str, default=None, frame: str = "") -> dict:
    """One ITES parameter; a vector's ``coordinate_system`` is the frame it is in (a URDF link)."""
    return {
        "value": value,
        "source": "demostration",  # sic: the spelling of Microsoft's LfO pipeline, which its readers match
        "inheritable_entry": "",
        "default": default,
        "coordinate_system": frame if kind == "vector" else "",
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
    """The record as ITES task models: vectors in m in the record's frame."""
    side = record.robot.laterality
    tasks = []
    previous_end = None
    vector = _vector_param(record.frame)
    for skill in record.skills:
        start, end = _positions(skill)
        start = previous_end or start
        if skill.skill is Skill.GRASP:  # the approach from where the hand starts is a PTG12, as in the pipeline
            start = _v((skill.start_pose or skill.pregrasp_pose).position)
            pre = _v(skill.pregrasp_pose.position)
            approach = {"start_position": vector(start, "approach start (m)"), "end_position": vector(pre, "pre-grasp (m)")}
            tasks.append(_ites_task("PTG12", side, approach))
        tasks.append(_ites_task(_ITES_TASK[skill.skill], side, _ites_parameters(record, skill, start, end, vector)))
        previous_end = end
    tasks.append({"_task": "END"})
    image = record.demonstration.image
    return {"version": "1.0", "rawdata_path": image.path if image else "", "task_models": tasks}


def _vector_param(frame: str):
    def vector(value, description: str, default=None) -> dict:
        return _param(value, "vector", description, default, frame)

    return vector


def _ites_task(name: str, side: str, parameters: dict) -> dict:
    return {
        "_task": name,
        "hand_laterality": _param(side, "string", "hand", "unknown"),
        "start_laban": _param("", "string", "start hand posture (Labanotation); not observed"),
        "end_laban": _param("", "string", "end hand posture (Labanotation); not observed"),
        **parameters,
    }


def _ites_parameters(record: SkillRecord, skill, start: list, end: list, vector) -> dict:
    """The ITES parameters of one skill (start and end hand positions in m; a GRASP's start is
    the previous task's, as the pipeline's task compiler fills ``prepre_grasp_position``)."""
    kind = skill.skill
    if kind is Skill.GRASP:
        pre = _v(skill.pregrasp_pose.position)
        return {
            "approach_direction": vector(_v(skill.approach_direction), "hand approach", [0, 0, 1]),
            "prepre_grasp_position": vector(start, "where the hand was before the approach (m)"),
            "start_position": vector(pre, "pre-grasp hand position (m)"),
            "end_position": vector(_v(skill.grasp_pose.position), "grasp hand position (m)"),
            "grasp_type": _param(
                skill.coarse_class.lower(), "string", f"coarse grasp type (Feix {skill.feix}: {skill.grasp_type})"
            ),
            "target_object_name": _param(record.object.key, "string", "object name"),
            "target_object_attribute": _param(
                ", ".join(record.demonstration.parse.attributes), "string", "attributes"
            ),
            "object_upright_direction": vector(
                [round(float(v), 6) for v in record.object.pose.se3().rotation[:, 2]], "object upright axis", [0, 0, 1]
            ),
        }
    if kind in (Skill.PICK, Skill.OPEN):
        out = {
            "detach_direction": vector(_v(skill.detach_direction), "detach direction", [0, 0, 1]),
            "start_position": vector(start, "start (m)"),
        }
        if kind is Skill.OPEN:
            out["end_position"] = vector(end, "end (m)")
        return out
    if kind in (Skill.BRING, Skill.WIPE):
        out = {"start_position": vector(start, "start (m)"), "end_position": vector(end, "hand at the destination (m)")}
        if kind is Skill.WIPE:
            out["end_position"] = vector(end, "end (m)")
            out["hand_trajectory"] = vector([_v(w.pose.position) for w in skill.waypoints], "wiping stroke (m)")
        return out
    if kind is Skill.PLACE:
        return {
            "attach_direction": vector(_v(skill.attach_direction), "attach direction", [0, 0, -1]),
            "start_position": vector(start, "start (m)"),
            "end_position": vector(end, f"hand where the object is set down at {_v(skill.destination_m)} (m)"),
        }
    if kind is Skill.ROTATE:
        centre = _v(skill.rotation_center_m)
        radius = sum((a - b) ** 2 for a, b in zip(start, centre, strict=True)) ** 0.5
        return {
            "hand_trajectory": vector([_v(w.pose.position) for w in skill.waypoints], "hand path (m)"),
            "rotation_axis": vector(_v(skill.rotation_axis), "rotation axis", [0, 0, 1]),
            "rotation_center_position": vector(centre, "rotation centre (m)"),
            "rotation_radius": _param(round(radius, 6), "float", "rotation radius (m)"),
            "start_position": vector(start, "start (m)"),
            "end_position": vector(end, "end (m)"),
        }
    return {  # RELEASE
        "depart_direction": vector(_v(skill.depart_direction), "depart direction", [0, 0, 1]),
        "end_position": vector(end, "end (m)"),
    }


def to_tasqsym(record: SkillRecord) -> dict:
    """The record as a tasqsym behaviour tree (directions and destinations in m, base frame)."""
    side = record.robot.laterality
    target = record.object.key.replace("_", " ")
    nodes = []
    for skill in record.skills:
        kind = skill.skill
        if kind is Skill.GRASP:
            kind = _TASQSYM_GRASP[skill.grasp_class]
            nodes.append(
                {
                    "Node": "GRASP",
                    "@grasp_type": kind,
                    "@hand_laterality": side,
                    "@target": record.object.key,
                    "@approach_direction": _v(skill.approach_direction),
                    "@context": f"move the {side} hand to grasp the {target} using a "
                    f"{skill.grasp_type.replace('_', ' ')} grasp ({kind})",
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
    """A BRING node: the hand to ``wp`` relative to the base robot's origin ("origin", the record's frame)."""
    w, x, y, z = wp.pose.quaternion_wxyz
    return {
        "Node": "BRING",
        "@destination": _v(wp.pose.position),
        "@frame": "origin",
        "@orientation": _v((x, y, z, w)),
        "@context": context,
    }


def _vector3(v) -> dict:
    return {"x": float(v[0]), "y": float(v[1]), "z": float(v[2])}


def _duration(seconds: float, ros: int) -> dict:
    """A ROS duration (or time): sec / nanosec in ROS 2, secs / nsecs in ROS 1."""
    nanoseconds = round(seconds * 1e9)
    whole, part = divmod(nanoseconds, 10**9)
    return {"sec": whole, "nanosec": part} if ros == 2 else {"secs": whole, "nsecs": part}


def _header(frame: str, ros: int) -> dict:
    header = {"stamp": _duration(0.0, ros), "frame_id": frame}
    return header if ros == 2 else {"seq": 0, **header}


def _point(positions, seconds: float, ros: int, velocities=(), effort=()) -> dict:
    """A trajectory_msgs/JointTrajectoryPoint (rad or m, rad/s or m/s, N m or N; s)."""
    return {
        "positions": _v(positions),
        "velocities": _v(velocities),
        "accelerations": [],
        "effort": _v(effort),
        "time_from_start": _duration(seconds, ros),
    }


def _translation(frame: str, direction, desired: float, ros: int) -> dict:
    """A moveit_msgs/GripperTranslation (a direction in ``frame``, distances in m)."""
    return {
        "direction": {"header": _header(frame, ros), "vector": _vector3(direction)},
        "desired_distance": float(desired),
        "min_distance": 0.5 * float(desired),
    }


def ee_parent_pose(record: SkillRecord) -> PoseRecord:
    """The pose of the end effector's parent link at the grasp (what Grasp.grasp_pose holds)."""
    robot = record.robot
    if robot.ee_parent_link is None or robot.tool_in_ee_parent is None or robot.base_link is None:
        raise InputError(
            "the record does not name its robot's links (written by an older lfo): teach it again to export it to ROS"
        )
    return PoseRecord.of(record.grasp.grasp_pose.se3() * robot.tool_in_ee_parent.se3().inverse())


def to_moveit(record: SkillRecord, ros: int = 2) -> list[dict]:
    """The record's grasp as a list of one moveit_msgs/Grasp, as plain data (every field given)."""
    grasp = record.grasp
    if grasp is None:
        raise InputError("the record has no GRASP skill (infeasible plan): nothing to export to MoveIt")
    release, pick = record.first(Skill.RELEASE), record.first(Skill.PICK)
    frame, parent = record.frame, ee_parent_pose(record)
    w, x, y, z = parent.quaternion_wxyz
    pre, closed = grasp.pregrasp_hand, grasp.grasp_hand
    retreat = _v(pick.detach_direction) if pick else [-v for v in grasp.approach_direction]
    return [
        {
            "id": f"{record.object.key}_{grasp.grasp_type}",
            "pre_grasp_posture": {
                "header": _header(frame, ros),
                "joint_names": list(pre.joint_names),
                "points": [_point(pre.positions, 0.0, ros)],
            },
            "grasp_posture": {
                "header": _header(frame, ros),
                "joint_names": list(closed.joint_names),
                "points": [_point(closed.positions, 1.0, ros, effort=closed.efforts or [0.0] * len(closed.positions))],
            },
            "grasp_pose": {
                "header": _header(frame, ros),
                "pose": {
                    "position": _vector3(parent.position),
                    "orientation": {"x": float(x), "y": float(y), "z": float(z), "w": float(w)},
                },
            },
            "grasp_quality": float(record.recognition.posterior.get(grasp.grasp_type, 0.0)),
            "pre_grasp_approach": _translation(frame, grasp.approach_direction, grasp.standoff_m, ros),
            "post_grasp_retreat": _translation(frame, retreat, pick.distance_m if pick else 0.1, ros),
            "post_place_retreat": _translation(
                frame, release.depart_direction if release else [0, 0, 1], release.distance_m if release else 0.1, ros
            ),
            "max_contact_force": float(grasp.max_contact_force_n or 0.0),
            "allowed_touch_objects": [record.object.key],
        }
    ]


def joint_trajectories(record: SkillRecord, ros: int = 2) -> list[tuple[Skill, dict, float]]:
    """Each skill step's timed trajectory as a trajectory_msgs/JointTrajectory (every joint of
    ``robot.joint_names``), with the step's start (s from the first step's start)."""
    out, start = [], 0.0
    for step in record.skills:
        if step.trajectory is None:
            continue
        t = step.trajectory
        points = [_point(q, s, ros, v) for q, s, v in zip(t.positions, t.times, t.velocities, strict=True)]
        message = {"header": _header(record.frame, ros), "joint_names": list(record.robot.joint_names), "points": points}
        out.append((step.skill, message, start))
        start += t.times[-1] if t.times else 0.0
    return out


def write_rosbag(record: SkillRecord, directory) -> None:
    """The record as a rosbag2 folder: the Grasp at t = 0, then each step's JointTrajectory at its start."""
    from lfo.skill.ros import GRASP, JOINT_TRAJECTORY, write_bag

    messages = [(GRASP_TOPIC, GRASP, to_moveit(record, 2)[0], 0.0)]
    messages += [(TRAJECTORY_TOPIC, JOINT_TRAJECTORY, m, start) for _, m, start in joint_trajectories(record, 2)]
    write_bag(directory, messages)


def export(record: SkillRecord, fmt: str, ros: int = 2) -> str:
    """The record in ``fmt`` (a text format; ``rosbag`` is written by :func:`write_rosbag`) as text."""
    if fmt not in TEXT_FORMATS:
        raise InputError(f"unknown text export format {fmt!r} (choose from {', '.join(TEXT_FORMATS)})")
    if fmt == "moveit":
        moveit = to_moveit(record, ros)
        names = "sec / nanosec" if ros == 2 else "secs / nsecs"
        head = (
            f"# moveit_msgs/Grasp list (ROS {ros}: durations {names}) exported by lfo. grasp_pose is of the end\n"
            f"# effector's parent link {record.robot.ee_parent_link!r} in {record.frame!r}; distances m, "
            f"max_contact_force N (0: the hand's efforts are joint torques)\n"
        )
        return head + dump_yaml(moveit)
    data = to_ites(record) if fmt == "ites" else to_tasqsym(record)
    return json.dumps(data, indent=2) + "\n"
