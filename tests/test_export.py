"""The exporters held against their consumers' own definitions.

- MoveIt: every Grasp is built strictly from the .msg definitions vendored in
  ``tests/data/ros_msgs`` (an empty rosbags typestore holding only those), round-tripped
  through CDR (ROS 2) and the ROS 1 wire format; its frames are URDF links and its
  grasp_pose is the end effector's parent link, checked by forward kinematics.
- tasqsym: the rules of its node decoders (``../shared/reference/skill-records.md``,
  "What tasqsym's own decoders accept", read from tasqsym's source): BRING ``@frame`` is
  "origin", "current_state" or a "{blackboard key}"; quaternions are (x, y, z, w);
  RELEASE's ``@depart_direction`` is at least 1 mm long; GRASP's parameters are strings
  and a list, ``@grasp_type`` power / precision / lazy.
- ITES: the parameter shape of Microsoft's LfO pipeline and its task compiler's filling of
  GRASP's ``prepre_grasp_position`` with the previous task's ``start_position``.
"""

import json
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy.spatial.transform import Rotation

from lfo.affordance import AffordanceDB
from lfo.skill.export import export, joint_trajectories, to_moveit, write_rosbag
from lfo.skill.record import Skill
from lfo.skill.ros import GRASP, JOINT_TRAJECTORY, build_message, serialize
from lfo.skill.scene import parse_scene
from lfo.skill.teach import Teacher
from lfo_base.errors import InputError
from robots.model import load_robot

MSGS = Path(__file__).parent / "data" / "ros_msgs"
# One object and grasp type each robot holds; the instructions exercise every task and clause kind.
DEMONSTRATIONS = {"panda": ("apple", "power_sphere"), "ur5_allegro": ("pear", "sphere_4_finger")}
INSTRUCTIONS = (
    "Pick up the {o}",
    "Grasp the {o}",
    "Bring the {o} to the bowl",
    "Put the {o} on the plate",
    "Could you put the {o} in the bowl?",
    "Pick up the {o} and put it on the plate",
    "Rotate the {o}",
    "Pour the {o} into the bowl",
    "Wipe the table with the {o}",
    "Open the {o}",
    "Take the {o} with your left hand",
    "Pick up the {o}, then put it in the box",  # a destination the scene does not hold
)
SCENE = {  # the default scene's object, with a plate and a bowl to put things on
    "pose": [0.5, 0.05, 0.0],
    "objects": [{"name": "plate", "pose": [0.40, -0.33, 0.0]}, {"name": "bowl", "object": "metal_bowl", "pose": [0.35, 0.25, 0.0]}],
}


def vendored_typestore(ros: int):
    """A typestore that knows only the vendored .msg files (ROS ``ros``'s Header)."""
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    store = get_typestore(Stores.EMPTY)
    types = {}
    for folder in (MSGS / "common", MSGS / f"ros{ros}"):
        for path in sorted(folder.glob("*/*.msg")):
            types.update(get_types_from_msg(path.read_text(), f"{path.parent.name}/msg/{path.stem}"))
    store.register(types)
    return store


def round_trip(store, data: dict, typename: str, ros: int):
    message = build_message(store, typename, data, ros)
    wire = serialize(store, message, typename, ros)
    back = store.deserialize_cdr(wire, typename) if ros == 2 else store.deserialize_ros1(wire, typename)
    assert serialize(store, back, typename, ros) == wire
    return back


class KinematicTeacher(Teacher):
    def teach(self, *args, physics=False, **kwargs):
        return super().teach(*args, physics=physics, **kwargs)


@pytest.fixture(scope="module")
def records():
    teacher = KinematicTeacher(AffordanceDB.shipped())
    scene = parse_scene(SCENE, "scene")
    out = {}
    for robot, (obj, grasp_type) in DEMONSTRATIONS.items():
        for text in INSTRUCTIONS:
            instruction = text.format(o=obj)
            out[robot, instruction] = teacher.teach(None, instruction, robot, scene, grasp_type=grasp_type).record
    return out


def urdf_links(robot) -> set[str]:
    links = set()
    for urdf in (robot.spec.urdf, robot.spec.attach.urdf if robot.spec.attach else None):
        if urdf is not None:
            links |= {e.get("name") for e in ET.parse(urdf).getroot().iter("link")}
    return links


def frame_ids(data) -> list[str]:
    if isinstance(data, dict):
        own = [data["frame_id"]] if "frame_id" in data else []
        return own + [f for v in data.values() for f in frame_ids(v)]
    if isinstance(data, list):
        return [f for v in data for f in frame_ids(v)]
    return []


def test_most_demonstrations_are_feasible(records):
    for robot in DEMONSTRATIONS:
        feasible = [text for (r, text), rec in records.items() if r == robot and rec.feasible]
        assert len(feasible) >= 9, (robot, feasible)


@pytest.mark.parametrize("ros", [2, 1])
def test_moveit_grasps_build_strictly_from_the_message_definitions(records, ros):
    store = vendored_typestore(ros)
    for (robot_name, text), record in records.items():
        if not record.feasible:
            with pytest.raises(InputError, match="no GRASP"):
                export(record, "moveit", ros)
            continue
        written = export(record, "moveit", ros)
        assert "&id" not in written and "*id" not in written  # no YAML anchors
        data = yaml.safe_load(written)[0]
        back = round_trip(store, data, GRASP, ros)
        robot = load_robot(robot_name)
        assert set(frame_ids(data)) == {robot.base_link} and robot.base_link in urdf_links(robot), text
        grasp = record.grasp
        q = np.asarray(grasp.waypoints[-1].q)
        parent = robot.fk(q, record.robot.ee_parent_link)
        pose = back.grasp_pose.pose
        np.testing.assert_allclose([pose.position.x, pose.position.y, pose.position.z], parent.translation, atol=2e-5)
        quat = [pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w]
        assert np.allclose(Rotation.from_quat(quat).as_matrix(), parent.rotation, atol=2e-5)
        efforts = back.grasp_posture.points[0].effort
        assert list(back.grasp_posture.joint_names) == list(robot.spec.hand_joints) and len(efforts) == len(robot.spec.hand_joints)
        duration = data["grasp_posture"]["points"][0]["time_from_start"]
        assert set(duration) == ({"sec", "nanosec"} if ros == 2 else {"secs", "nsecs"})
        assert back.pre_grasp_approach.desired_distance == pytest.approx(grasp.standoff_m)


def test_moveit_end_effector_parent_links_and_contact_force(records):
    srdf = load_robot("panda").spec.srdf
    declared = ET.parse(srdf).getroot().find("end_effector").get("parent_link")
    panda = next(r for (robot, _), r in records.items() if robot == "panda" and r.feasible)
    allegro = next(r for (robot, _), r in records.items() if robot == "ur5_allegro" and r.feasible)
    assert panda.robot.ee_parent_link == declared == "panda_hand_tcp"
    assert allegro.robot.ee_parent_link == "tool0" and allegro.frame == "base_link" and panda.frame == "panda_link0"
    # The Panda's jaws are limited in N (20 per jaw); the Allegro's joints in N m, which give no contact force.
    jaws = max(panda.grasp.grasp_hand.efforts)
    assert jaws > 0 and to_moveit(panda)[0]["max_contact_force"] == pytest.approx(jaws)
    assert to_moveit(allegro)[0]["max_contact_force"] == 0.0


def test_the_strict_builder_refuses_what_a_message_build_would(records):
    store = vendored_typestore(2)
    record = next(r for r in records.values() if r.feasible)
    good = to_moveit(record)[0]
    point = good["grasp_posture"]["points"][0]
    bad_cases = [
        ({**{k: v for k, v in point.items() if k != "effort"}, "efforts": point["effort"]}, "no field 'efforts'"),
        ({k: v for k, v in point.items() if k != "velocities"}, "needs field 'velocities'"),
        ({**point, "positions": ["0.1"]}, r"positions\[0\]: expected a number"),
        ({**point, "time_from_start": {"secs": 1, "nsecs": 0}}, "no field 'nsecs'"),
    ]
    for bad, message in bad_cases:
        data = {**good, "grasp_posture": {**good["grasp_posture"], "points": [bad]}}
        with pytest.raises(InputError, match=message):
            build_message(store, GRASP, data, 2)
    with pytest.raises(InputError, match="max_contact_force: expected a number"):
        build_message(store, GRASP, {**good, "max_contact_force": "20 N"}, 2)
    with pytest.raises(InputError, match="unknown text export format 'urdf'"):
        export(record, "urdf")


def test_tasqsym_trees_pass_its_decoders_rules(records):
    for (_, text), record in records.items():
        tree = json.loads(export(record, "tasqsym"))
        nodes = tree["root"]["BehaviorTree"]["Tree"][0]["Sequence"]
        bring_poses = [w.pose for s in record.skills if s.skill in (Skill.BRING, Skill.ROTATE, Skill.WIPE) for w in s.waypoints]
        bring_poses += [s.waypoints[0].pose for s in record.skills if s.skill is Skill.PLACE]
        brings = [n for n in nodes if n["Node"] == "BRING"]
        assert len(brings) == len(bring_poses), text
        for node, pose in zip(brings, bring_poses, strict=True):
            frame = node["@frame"]
            assert frame in ("origin", "current_state") or (frame.startswith("{") and frame.endswith("}")), text
            assert len(node["@destination"]) == 3 and node["@destination"] == list(pose.position)
            x, y, z, w = node["@orientation"]  # tasqsym unpacks x, y, z, w = q
            assert math.isclose(x * x + y * y + z * z + w * w, 1.0, abs_tol=1e-6)
            assert np.allclose(Rotation.from_quat([x, y, z, w]).as_matrix(), pose.se3().rotation, atol=1e-6)
        for node in nodes:
            if node["Node"] == "RELEASE":
                assert np.linalg.norm(node["@depart_direction"]) >= 1e-3
            if node["Node"] == "GRASP":
                assert all(isinstance(node[k], str) for k in ("@grasp_type", "@hand_laterality", "@target"))
                assert isinstance(node["@approach_direction"], list) and not node["@target"].startswith("{")
                assert node["@grasp_type"] in ("power", "precision", "lazy")
                assert node["@grasp_type"] == record.grasp.grasp_class  # both power or both precision
            if node["Node"] in ("PICK", "PLACE"):
                key = "@detach_direction" if node["Node"] == "PICK" else "@attach_direction"
                assert len(node[key]) == 3 and np.linalg.norm(node[key]) >= 1e-3


ITES_KEYS = {"value", "source", "inheritable_entry", "default", "coordinate_system", "type", "description", "filled_by_daemon"}


def test_ites_task_models_as_the_lfo_pipeline_writes_them(records):
    for (robot_name, text), record in records.items():
        ites = json.loads(export(record, "ites"))
        tasks = ites["task_models"]
        assert ites["version"] == "1.0" and tasks[-1] == {"_task": "END"}
        links = urdf_links(load_robot(robot_name))
        for task in tasks[:-1]:
            for name, param in task.items():
                if name == "_task":
                    continue
                assert set(param) == ITES_KEYS and param["source"] == "demostration", (text, name)
                if param["type"] == "vector":
                    assert param["coordinate_system"] == record.frame and record.frame in links
        if not record.feasible:
            assert [t["_task"] for t in tasks] == ["END"]
            continue
        names = [t["_task"] for t in tasks]
        assert names[:2] == ["PTG12", "GRASP"] and names[-2] == "RELEASE", text
        approach, grasp = tasks[0], tasks[1]
        assert grasp["prepre_grasp_position"]["value"] == approach["start_position"]["value"]
        assert grasp["start_position"]["value"] == approach["end_position"]["value"] == list(record.grasp.pregrasp_pose.position)
        for task in tasks[2:-1]:
            if task["_task"] in ("PTG12", "PTG13"):  # destinations are written on bring and place
                assert len(task["end_position"]["value"]) == 3
        assert grasp["grasp_type"]["value"] in ("power", "precision", "hook")


def test_rosbag_holds_the_grasp_and_every_steps_trajectory(records, tmp_path):
    from rosbags.rosbag2 import Reader

    record = records["panda", "Put the apple on the plate"]
    assert record.feasible
    bag = tmp_path / "skill_bag"
    write_rosbag(record, bag)
    store = vendored_typestore(2)
    with Reader(bag) as reader:
        topics = {c.topic: c.msgtype for c in reader.connections}
        assert topics == {"/lfo/grasp": GRASP, "/lfo/joint_trajectory": JOINT_TRAJECTORY}
        messages = [(c.topic, t, store.deserialize_cdr(raw, c.msgtype)) for c, t, raw in reader.messages()]
    trajectories = [m for topic, _, m in messages if topic == "/lfo/joint_trajectory"]
    steps = [s for s in record.skills if s.trajectory is not None]
    assert len(trajectories) == len(steps) == len(joint_trajectories(record)) == 4
    for message, step in zip(trajectories, steps, strict=True):
        assert list(message.joint_names) == record.robot.joint_names
        np.testing.assert_allclose(message.points[-1].positions, step.trajectory.positions[-1])
        last = message.points[-1].time_from_start
        assert last.sec + last.nanosec * 1e-9 == pytest.approx(step.trajectory.times[-1], abs=1e-9)
    stamps = [t for _, t, _ in messages]
    assert stamps == sorted(stamps)
    with pytest.raises(InputError, match="already exists"):
        write_rosbag(record, bag)
    with pytest.raises(InputError, match="does not exist"):
        write_rosbag(record, tmp_path / "missing" / "bag")
