"""From demonstration to skill: planning, records, exporters, the teach/export/render/check-map commands."""

import csv
import json
import re

import numpy as np
import pinocchio as pin
import pytest
import yaml
from PIL import Image

from grasp_map.catalog import default_catalog
from grasp_map.hand_map import hand_map_for
from lfo.affordance import AffordanceDB
from lfo.skill.paths import joints_between
from lfo.skill.plan import plan_skill
from lfo.skill.record import Skill, load_record, save_record
from lfo.skill.scene import default_scene, load_scene, scene_from_pose
from lfo.skill.teach import Teacher
from lfo.skill.world import SkillWorld
from lfo_base.errors import InputError, ValidationError
from lfo_base.poses import pose_numbers, rotation_distance
from robots.model import load_robot

from conftest import run_lfo


class KinematicTeacher(Teacher):
    """Plans checked for reach and collisions only: these tests are about the planner and the
    records; the physics check has tests of its own."""

    def teach(self, *args, physics=False, **kwargs):
        return super().teach(*args, physics=physics, **kwargs)


@pytest.fixture(scope="module")
def teacher():
    return KinematicTeacher(AffordanceDB.shipped())


@pytest.fixture(scope="module")
def image(tmp_path_factory):
    path = tmp_path_factory.mktemp("img") / "hand.png"
    rng = np.random.default_rng(0)
    Image.fromarray(rng.integers(0, 255, (96, 96, 3), dtype=np.uint8)).save(path)
    return str(path)


GRASP_OF = {  # a grasp type per object that both robots plan (the CNN's answer on a real-looking image)
    "apple": "sphere_4_finger",
    "plate": "sphere_4_finger",
    "peach": "sphere_4_finger",
    "chip can": "sphere_4_finger",
    "glass cleaner": "adducted_thumb",
    "sponge": "prismatic_4_finger",
    "mug": "precision_sphere",
}


@pytest.mark.parametrize(
    "robot, instruction",
    [
        (robot, text)
        for robot in ("panda", "ur5_allegro")
        for text in ("Pick up the apple", "Put the apple on the plate", "Wipe the table with the peach", "Rotate the chip can")
    ]
    + [("panda", "Pour from the glass cleaner"), ("panda", "Wipe the table with the sponge"), ("ur5_allegro", "Pour from the mug")],
)
def test_recorded_poses_are_reached_by_the_recorded_solutions(teacher, image, robot, instruction):
    # The test image is noise, which the recognizer flags as unreliable: the grasp type is given.
    grasp = next(g for name, g in GRASP_OF.items() if instruction.endswith(name))
    result = teacher.teach(image, instruction, robot, default_scene(), grasp_type=grasp)
    record = result.record
    assert result.feasible and record.skills[0].skill is Skill.GRASP and record.skills[-1].skill is Skill.RELEASE
    r = load_robot(robot)
    assert record.robot.joint_names == r.joint_names and record.robot.digest == r.digest
    for skill in record.skills:
        for wp in skill.waypoints:
            reached = r.fk(np.asarray(wp.q))
            np.testing.assert_allclose(reached.translation, wp.pose.position, atol=2e-5)
            assert rotation_distance(reached, wp.pose.se3()) < 2e-5
            assert r.in_limits(np.asarray(wp.q)) and wp.ik.converged and wp.ik.seconds is None
    grasp = record.grasp
    pre, at = np.asarray(grasp.pregrasp_pose.position), np.asarray(grasp.grasp_pose.position)
    np.testing.assert_allclose(at - pre, grasp.standoff_m * np.asarray(grasp.approach_direction), atol=1e-5)


def test_task_becomes_the_right_skills(teacher, image):
    skills = {}
    for text in (
        "Pick up the apple",
        "Put the apple on the plate",
        "Pour from the glass cleaner",
        "Wipe the table with the sponge",
        "Grab the banana",
        "Squeeze the banana",
    ):
        record = teacher.teach(image, text, "panda", default_scene()).record
        skills[text] = [s.skill.value for s in record.skills]
    assert skills["Pick up the apple"] == ["GRASP", "PICK", "RELEASE"]
    assert skills["Put the apple on the plate"] == ["GRASP", "PICK", "PLACE", "RELEASE"]
    assert skills["Pour from the glass cleaner"] == ["GRASP", "PICK", "ROTATE", "RELEASE"]
    assert skills["Wipe the table with the sponge"] == ["GRASP", "WIPE", "RELEASE"]
    assert skills["Grab the banana"] == ["GRASP", "RELEASE"]
    assert skills["Squeeze the banana"] == ["GRASP", "PICK", "RELEASE"]


def test_unknown_object_falls_back_to_cnn_only_and_says_so(teacher, image):
    record = teacher.teach(image, "Pick up the teapot", "panda", default_scene()).record
    assert record.recognition.method == "cnn" and "no_affordance_match" in record.recognition.flags
    assert any("not in the object catalog" in f for f in record.flags)
    assert "no_affordance_match" in record.flags


def test_records_round_trip_yaml_and_json(teacher, image, tmp_path):
    record = teacher.teach(image, "Put the mug on the plate", "ur5_allegro", default_scene(), grasp_type="precision_sphere").record
    assert record.recognition.image_evidence is not None and not record.recognition.image_evidence.reliable
    for name in ("r.yaml", "r.json"):
        path = save_record(record, tmp_path / name)
        assert load_record(path) == record
    data = record.to_data()
    assert data["quaternion_order"] == "wxyz" and data["units"]["length"] == "m"
    assert len(data["demonstration"]["image"]["sha256"]) == 64
    assert "timings" not in data and "seconds" not in data["skills"][0]["waypoints"][0]["ik"]
    timed = teacher.teach(
        image, "Put the mug on the plate", "ur5_allegro", default_scene(), timings=True, grasp_type="precision_sphere"
    ).record
    assert set(timed.timings) == {"parse", "cnn", "fusion", "planning"} and timed.grasp.waypoints[0].ik.seconds > 0


def test_the_same_demonstration_gives_the_same_record_byte_for_byte(teacher, image, tmp_path):
    texts = []
    for i in range(2):
        record = teacher.teach(image, "Put the mug on the plate", "panda", default_scene()).record
        texts.append(save_record(record, tmp_path / f"same{i}.yaml").read_bytes())
    assert texts[0] == texts[1]


def test_the_shipped_json_schema_is_the_records_own_and_accepts_real_records(teacher, image):
    import jsonschema

    from lfo.skill.record import SCHEMA_FILE, json_schema

    shipped = json.loads(SCHEMA_FILE.read_text())
    assert shipped == json.loads(json.dumps(json_schema())), "regenerate it: python -m lfo.skill.record"
    record = teacher.teach(image, "Pour from the mug", "ur5_allegro", default_scene(), grasp_type="precision_sphere").record
    jsonschema.Draft202012Validator(shipped).validate(record.to_data())
    broken = record.to_data()
    broken["skills"][0]["approach_direction"] = "down"
    assert list(jsonschema.Draft202012Validator(shipped).iter_errors(broken))


def test_invalid_records_report_the_first_problem(teacher, image, tmp_path):
    record = teacher.teach(image, "Pick up the apple", "panda", default_scene()).record
    broken = record.to_data()
    del broken["skills"][0]["grasp_pose"]
    (tmp_path / "x.yaml").write_text(yaml.safe_dump(broken))
    with pytest.raises(ValidationError, match=r"field 'skills\[0\]\.grasp_pose': is missing"):
        load_record(tmp_path / "x.yaml")
    broken = record.to_data()
    broken["skills"][1]["waypoints"][0]["pose"]["quaternion_wxyz"] = [1, 0, 0]
    (tmp_path / "y.json").write_text(json.dumps(broken))
    with pytest.raises(ValidationError, match=r"skills\[1\]\.waypoints\[0\]\.pose\.quaternion_wxyz"):
        load_record(tmp_path / "y.json")
    broken = record.to_data()
    broken["skills"][1]["skill"] = "JUGGLE"
    (tmp_path / "w.json").write_text(json.dumps(broken))
    with pytest.raises(ValidationError, match=r"field 'skills\[1\]\.skill': is 'JUGGLE', expected one of GRASP, PICK"):
        load_record(tmp_path / "w.json")
    broken = record.to_data()
    broken["skills"].append(broken["skills"][0])
    (tmp_path / "v.json").write_text(json.dumps(broken))
    with pytest.raises(ValidationError, match=r"field 'skills\[3\]': a record holds at most one GRASP"):
        load_record(tmp_path / "v.json")
    (tmp_path / "z.yaml").write_text("format: lfo-skill-record\n")
    with pytest.raises(ValidationError, match="is missing"):
        load_record(tmp_path / "z.yaml")


def test_scenes(tmp_path):
    s = scene_from_pose("0.4 0.1 0.02")
    assert np.allclose(s.pose.rotation, np.eye(3)) and s.table_height == 0.02
    s = scene_from_pose("0.4 0.1 0.02 0 0 0 1")
    assert np.allclose(s.pose.rotation, np.diag([-1, -1, 1]))
    for bad, message in [
        ("0.4 0.1", "expected"),
        ("0.4 0.1 nan", "finite"),
        ("0.4 0.1 0 2 0 0 0", "norm"),
        ("a b c", "not a list"),
    ]:
        with pytest.raises(InputError, match=message):
            scene_from_pose(bad)
    path = tmp_path / "scene.yaml"
    path.write_text("object: mug\npose: [0.45, -0.1, 0.05]\ntable_height: 0.05\ndestination: [0.4, 0.2, 0.05]\n")
    scene = load_scene(str(path))
    assert scene.object == "mug" and scene.destination.tolist() == [0.4, 0.2, 0.05]
    path.write_text("pose: [0.45, -0.1]\n")
    with pytest.raises(InputError, match="pose"):
        load_scene(str(path))
    path.write_text("pose: [0.4, 0, 0]\ncolour: red\n")
    with pytest.raises(ValidationError, match="field 'colour'"):
        load_scene(str(path))


def test_unreachable_object_is_infeasible_with_reasons():
    robot = load_robot("panda")
    far = scene_from_pose("2.0 0.0 0.0")
    plan = plan_skill(robot, hand_map_for(robot), default_catalog()["apple"], far, "power_sphere", "pick")
    assert not plan.feasible and plan.rejected and all("IK" in r["reason"] for r in plan.rejected)
    assert "no feasible grasp candidate" in plan.flags


def test_cli_teach_export_render(tmp_path, image):
    record = tmp_path / "rec.yaml"
    r = run_lfo(
        "teach",
        "--image",
        image,
        "--instruction",
        "Please pick up the red apple",
        "--robot",
        "panda",
        "-o",
        str(record),
    )
    assert r.returncode == 0, r.stderr
    assert "grasp type:" in r.stdout and "robot panda: feasible" in r.stdout and record.exists()
    checked = re.search(r"checked: collision-free \(clearance [\d.]+ mm\); executed in physics, lifted 0\.\d+ m, squeezing (20|70|2) N a jaw, \d+ contact points", r.stdout)
    assert checked and "held under the stress variants too (point contacts; soft point contacts" in r.stdout, r.stdout
    for fmt in ("ites", "tasqsym", "moveit"):
        out = tmp_path / f"rec.{fmt}"
        r = run_lfo("export", str(record), "--format", fmt, "-o", str(out))
        assert r.returncode == 0 and out.stat().st_size > 100, r.stderr
    png = tmp_path / "rec.png"
    r = run_lfo("render", str(record), "-o", str(png), "--size", "96")
    assert r.returncode == 0 and Image.open(png).size == (3 * 96, 96), r.stderr
    for args, code, message in [
        (["--instruction", "Pick up the apple", "--robot", "kuka"], 3, "unknown robot"),
        (["--instruction", "Pick up the apple", "--object-pose", "1 2"], 2, "--object-pose"),
        (["--image", str(tmp_path / "none.png"), "--instruction", "Pick up the apple"], 3, "file does not exist"),
        (["--instruction", "Pick up the apple", "--object-pose", "3 0 0"], 4, "NOT feasible"),
        (["--instruction", ""], 2, "--instruction"),
    ]:
        r = run_lfo("teach", *args)
        assert r.returncode == code and message in (r.stderr + r.stdout) and "Traceback" not in r.stderr, (
            args,
            r.stderr,
        )


def test_cli_teach_batch_survives_a_corrupt_image_and_resumes(tmp_path, image):
    manifest = tmp_path / "demos.csv"
    broken = tmp_path / "broken.png"
    broken.write_text("not an image")
    with manifest.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["image", "instruction"])
        w.writerow([image, "Pick up the apple"])
        w.writerow([str(broken), "Pick up the mug"])
        w.writerow([image, "Put the banana on the plate"])
        w.writerow([image, ""])  # an empty instruction is a failed row, never "Pick up the object"
        w.writerow([image, "Pick up the pitcher"])  # its handle faces away: written, flagged infeasible
    out = tmp_path / "out"
    r = run_lfo("teach", "--batch", str(manifest), "-o", str(out), "--json", "--timings")
    assert r.returncode == 0, r.stderr
    summary = json.loads(r.stdout)
    statuses = [i["status"] for i in summary["items"]]
    assert statuses == ["done", "failed", "done", "failed", "infeasible"], summary["items"]
    assert (summary["done"], summary["infeasible"], summary["failed"], summary["total"]) == (2, 1, 2, 5)
    assert "not an image" in summary["items"][1]["error"] and "instruction is empty" in summary["items"][3]["error"]
    assert summary["items"][4]["reason"] and not summary["items"][4]["feasible"]
    assert all(i["seconds"]["writing"] > 0 and i["seconds"]["planning"] > 0 for i in summary["items"] if "record" in i)
    r = run_lfo("teach", "--batch", str(manifest), "-o", str(out), "--timings")
    last = r.stdout.strip().splitlines()[-1]
    assert "5 demonstrations: 2 done, 1 infeasible (record written, flagged), 2 failed (2 taught now, 3 reused)" in last
    again = json.loads((out / "summary.json").read_text())
    assert [i.get("skipped", False) for i in again["items"]] == [True, False, True, False, True]


def test_a_batch_of_images_is_seen_in_one_pass_as_each_alone(teacher, tmp_path):
    from lfo.skill.teach import Seen
    from lfo_base.errors import NotFoundError

    rng = np.random.default_rng(1)
    paths = []
    for i in range(3):
        paths.append(str(tmp_path / f"{i}.png"))
        Image.fromarray(rng.integers(0, 255, (64, 64, 3), dtype=np.uint8)).save(paths[-1])
    seen = teacher.see([paths[0], str(tmp_path / "gone.png"), paths[1], paths[2]])
    assert isinstance(seen[1], NotFoundError) and "gone.png" in str(seen[1])  # a bad file fails alone
    for path, together in zip(paths, [seen[0], seen[2], seen[3]], strict=True):
        (alone,) = teacher.see([path])
        assert isinstance(together, Seen) and together.seconds > 0
        np.testing.assert_allclose(together.p, alone.p, atol=1e-6)
        assert together.hand == alone.hand and together.check.threshold == alone.check.threshold
        assert together.check.score == pytest.approx(alone.check.score)
        assert together.check.p_no_hand == pytest.approx(alone.check.p_no_hand)
    record = teacher.teach(paths[0], "Pick up the apple", "panda", default_scene(), seen=seen[0]).record
    assert record.recognition.p_image == teacher.teach(paths[0], "Pick up the apple", "panda", default_scene()).record.recognition.p_image


def test_cli_teach_batch_where_every_row_fails_exits_2(tmp_path):
    manifest = tmp_path / "demos.csv"
    manifest.write_text(f"image,instruction\n{tmp_path / 'gone.png'},Pick up the apple\n{tmp_path / 'gone.png'},\n")
    r = run_lfo("teach", "--batch", str(manifest), "-o", str(tmp_path / "out"))
    assert r.returncode == 2 and r.stdout.strip().endswith("every demonstration failed"), r.stdout


def test_cli_check_map(tmp_path):
    r = run_lfo("check-map", "--robot", "panda", "--objects", "apple,mug", "-o", str(tmp_path), "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    pairs = {(p["object"], p["grasp_type"]): p for p in d["pairs"]}
    assert pairs[("apple", "power_sphere")]["feasible"] and pairs[("apple", "power_sphere")]["aperture_margin_m"] > 0
    assert not pairs[("mug", "large_diameter")]["feasible"]  # 80 mm across, whichever way the jaws turn
    assert "aperture" in pairs[("mug", "large_diameter")]["reason"]
    assert pairs[("apple", "power_sphere")]["hand_efforts"] == {"panda_finger_joint1": 20.0, "panda_finger_joint2": 20.0}
    assert pairs[("mug", "large_diameter")]["hand_efforts"] is None
    assert (tmp_path / "check.json").exists() and Image.open(tmp_path / "check.png").size[0] > 0
    assert d["task"] == "pick" and pairs[("apple", "power_sphere")]["destination_error_m"] is None


def test_check_map_plans_a_place_for_every_pair_and_says_how_far_each_carry_was_aimed():
    """The Allegro places the apple on the default spot in both its grasps, each carry aimed for
    where the grasp left the apple in the hand, and ends within 2 cm of the spot; the cracker box
    in its sphere grasp slips too far while carried and is refused for the miss."""
    r = run_lfo("check-map", "--robot", "ur5_allegro", "--objects", "apple,cracker_box", "--task", "place", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    pairs = {(p["object"], p["grasp_type"]): p for p in d["pairs"]}
    assert d["task"] == "place"
    for grasp in ("power_sphere", "sphere_4_finger"):
        apple = pairs[("apple", grasp)]
        assert apple["feasible"] and apple["destination_error_m"] <= 0.02 and 0.01 < apple["carry_aimed_m"] < 0.06, apple
    box = pairs[("cracker_box", "sphere_4_finger")]
    assert not box["feasible"] and re.search(r"PLACE: the object ended \d+ mm from the destination", box["reason"])
    assert box["destination_error_m"] is None and box["carry_aimed_m"] is None
    r = run_lfo("check-map", "--robot", "panda", "--task", "pour")
    assert r.returncode == 2 and "invalid choice: 'pour'" in r.stderr


def test_check_map_says_what_keeps_each_refused_pair_from_being_planned():
    """The default scene's Panda, kinematics alone: the mug is as wide as the jaws open, the
    pitcher's handle faces away out of reach, the open hand at a plate's side grasp is in the
    table; the summary counts them."""
    r = run_lfo("check-map", "--robot", "panda", "--objects", "mug,pitcher,plate", "--no-physics", "--json")
    assert r.returncode == 0, r.stderr
    kinds = {(p["object"], p["grasp_type"]): p["refused_for"] for p in json.loads(r.stdout)["pairs"]}
    assert kinds[("mug", "large_diameter")] == "too wide for the hand" and kinds[("mug", "prismatic_2_finger")] is None
    assert kinds[("pitcher", "small_diameter")] == "out of reach" and kinds[("plate", "extension_type")] == "in the way"
    r = run_lfo("check-map", "--robot", "panda", "--objects", "mug,pitcher,plate", "--no-physics")
    assert "refused: 2 in the way, 2 out of reach, 1 too wide for the hand" in r.stdout, r.stdout


def test_cli_demo(tmp_path):
    r = run_lfo("demo", "--out", str(tmp_path / "demo"))
    assert r.returncode == 0, r.stderr
    for name in ("demonstration.png", "panda.yaml", "ur5_allegro.yaml", "panda.ites.json", "ur5_allegro.png"):
        assert (tmp_path / "demo" / name).exists(), name
    assert "power_sphere" in r.stdout


@pytest.mark.parametrize("robot", ["panda", "ur5_allegro"])
def test_objects_at_the_workspace_edge_give_flagged_records_without_nan(teacher, image, robot, tmp_path):
    """From the robot's feet to well out of reach, and on a tilted or high support."""
    poses = [
        "0.0 0.0 0.0",  # inside the robot's base
        "0.15 0.0 0.0",
        "0.5 0.05 0.0",
        "0.75 0.0 0.0",
        "0.85 0.3 0.0",
        "0.95 0.0 0.1",
        "1.2 0.0 0.0",
        "0.5 0.0 1.2",  # high above the shoulder
        "0.5 0.0 -0.6",  # below the base
        "0.6 0.0 0.0 0.7071068 0.7071068 0 0",  # lying on its side
    ]
    feasible = []
    for i, text in enumerate(poses):
        result = teacher.teach(image, "Pick up the apple", robot, scene_from_pose(text), grasp_type="power_sphere")
        record = result.record
        path = save_record(record, tmp_path / f"edge_{i}.yaml")  # the record's types refuse NaN and inf
        assert load_record(path) == record
        waypoints = [wp for s in record.skills for wp in s.waypoints]
        reached = bool(waypoints) and all(wp.ik.converged for wp in waypoints)
        assert record.feasible == reached, text
        if not record.feasible:
            assert record.rejected_candidates and "no feasible grasp candidate" in record.flags, text
        feasible.append(record.feasible)
    assert feasible[2] and not feasible[6]  # the default spot is reachable, 1.2 m out is not


# -- orientation: a turned object gets the same grasp in its own frame, recorded as planned ---------------
TURNS = (0, 90, 180, 270)
TURNED_OBJECTS = ("cracker_box", "banana", "mug", "chip_can", "apple", "plate", "spatula", "gelatin_box")


def _gap(grasp: pin.SE3, candidate: pin.SE3) -> float:
    """How far a grasp is from a candidate (both in the upright object's frame), up to the
    planner's backing off along the approach (pinches may hold the object up to 2 cm nearer the
    fingertips) and its sliding a wrap up a standing object (up to 3 cm)."""
    from lfo.skill.plan import BACK_OFF, RAISE

    offset = candidate.rotation.T @ (grasp.translation - candidate.translation)  # in the hand frame
    shifts = [np.asarray(axis) * -d for d in BACK_OFF for axis in ((0, 0, 1), (1, 0, 0))]
    shifts += [candidate.rotation.T @ np.array([0.0, 0.0, r]) for r in RAISE]
    return rotation_distance(grasp, candidate) + min(np.linalg.norm(offset - s) for s in shifts)


def _object_frame_grasps(obj, grasp, frame, base: pin.SE3) -> list[pin.SE3]:
    """Every candidate grasp of the strategy in the object's own frame (its declared symmetry turns and flips)."""
    from grasp_map.strategy import grasp_candidates

    return [base.actInv(c.pose) for c in grasp_candidates(obj, grasp, frame, base)]


@pytest.mark.parametrize("robot_name", ["panda", "ur5_allegro"])
def test_turned_objects_get_the_same_grasp_in_their_frame_recorded_as_planned(teacher, image, robot_name):
    from grasp_map.grip_pose import hand_grip_axes
    from grasp_map.hand_map import hand_map_for
    from lfo_base.poses import yaw

    robot = load_robot(robot_name)
    hand_map, db = hand_map_for(robot), AffordanceDB.shipped()
    upright = default_scene().pose
    checked = 0
    for key in TURNED_OBJECTS:
        obj = default_catalog()[key]
        for grasp_type in db.entries[key].support:
            grasp = hand_map[grasp_type]
            allowed = _object_frame_grasps(obj, grasp, hand_map.frame, upright)
            reach = hand_grip_axes(hand_map.frame.axes(), grasp)[1]
            for turn in TURNS if robot_name == "panda" else TURNS[:2]:  # the UR5 + Allegro plans ten times slower
                object_pose = pin.SE3(yaw(np.radians(turn)), upright.translation)
                scene = scene_from_pose(" ".join(map(str, pose_numbers(object_pose))))
                # the first 6 candidates (of 16) are enough to find the feasible triples, and quicker to reject
                plan = plan_skill(robot, hand_map, obj, scene, grasp_type, "grasp", physics=False, max_candidates=6)
                if not plan.feasible:
                    continue
                instruction = f"Grab the {key.replace('_', ' ')}"
                record = teacher.teach(image, instruction, robot_name, scene, grasp_type=grasp_type, physics=False).record
                grasp_skill = record.grasp
                recorded = grasp_skill.grasp_pose.se3()
                # the record holds the planned orientation (no half-turn lost in a conversion) ...
                assert rotation_distance(recorded, plan.candidate.pose) < 1e-6, (key, grasp_type, turn)
                # ... its approach is where the hand's reach axis points ...
                np.testing.assert_allclose(recorded.rotation @ reach, grasp_skill.approach_direction, atol=1e-6)
                # ... and in the object's frame it is one of the object's own grasps, whatever the turn
                in_object = scene.pose.actInv(recorded)
                assert min(_gap(in_object, a) for a in allowed) < 1e-5, (key, grasp_type, turn)
                checked += 1
    assert checked >= {"panda": 40, "ur5_allegro": 16}[robot_name], checked  # feasible (object, grasp type, turn) triples


def test_check_map_is_reproducible_byte_for_byte():
    runs = [run_lfo("check-map", "--robot", "panda", "--json", "--no-physics") for _ in range(2)]
    assert all(r.returncode == 0 for r in runs), runs[0].stderr
    assert runs[0].stdout == runs[1].stdout and json.loads(runs[0].stdout)["feasible"] >= 30


def test_an_infeasible_pair_is_explained_by_the_candidate_that_got_furthest():
    from lfo.skill.plan import furthest_reason

    rejected = [
        {"rank": 0, "candidate": "a", "reason": "pre-grasp collides: panda_hand and table overlap 50 mm", "links": [], "q": [0.0]},
        {"rank": 1, "candidate": "b", "reason": "object span 0.09 m does not fit", "links": []},
        {"rank": 2, "candidate": "c", "reason": "moving to 'grasp', sample 3 of 30: object and panda_hand overlap 1 mm", "links": [], "q": [0.0]},
        {"rank": 3, "candidate": "d", "reason": "in physics, PICK: the object rose 62 mm, not 80", "links": [], "q": [0.0]},
        {"rank": 4, "candidate": "e", "reason": "in physics, GRASP: the hand closed without touching the object", "links": [], "q": [0.0]},
    ]
    assert furthest_reason(rejected) == "in physics, PICK: the object rose 62 mm, not 80"  # the best-ranked of the furthest
    assert furthest_reason(rejected[:3]).startswith("moving to 'grasp'")
    assert furthest_reason(rejected[:2]).startswith("pre-grasp collides")  # it has a configuration: it got further
    assert furthest_reason([]) == "no grasp candidate"


def test_a_pinch_whose_open_hand_is_in_the_table_at_the_grasp_is_refused_without_its_motions():
    """A plate's rim, 14 mm above the table, pinched from the side: the Allegro's opposed thumb
    (and the palm above it) are further into the table than a pinch backs off, said at once,
    from the grasp pose alone, with the links in the table."""
    robot = load_robot("ur5_allegro")
    hand_map = hand_map_for(robot)
    plan = plan_skill(robot, hand_map, default_catalog()["plate"], default_scene(), "prismatic_4_finger", "pick", physics=False)
    assert not plan.feasible and plan.rejected
    for entry in plan.rejected:
        depth = float(re.search(r"reaches ([\d.]+) mm into the table", entry["reason"]).group(1))
        assert depth > 20.0 and "table" in entry["links"] and entry["q"] is not None


@pytest.mark.parametrize("robot_name", ["panda", "ur5_allegro"])
def test_the_joint_space_lines_between_the_waypoints_are_clear_and_the_hand_closes_in_place(robot_name):
    """A controller may interpolate a record's waypoints in joint space instead of following its
    trajectory. The GRASP step therefore ends its approach at the grasp pose with the hand still
    open and closes the hand there, and every line between consecutive waypoints is clear (the
    contact links may touch the object by 2 mm at the grasp, as the planner allows). When the
    closed posture ended the approach, the Allegro's thumb swept 9.8 mm into the chip can on
    that line, and 16 of the Panda's 43 feasible plans had a finger in the object (at most 4.1 mm)."""
    robot = load_robot(robot_name)
    hand_map = hand_map_for(robot)
    can, scene = default_catalog()["chip_can"], default_scene()
    plan = plan_skill(robot, hand_map, can, scene, "large_diameter", "pick", physics=False)
    assert plan.feasible, plan.rejected[:1]
    grasp, lift = plan.steps[0], plan.steps[1]
    assert [(w.name, w.hand) for w in grasp.waypoints] == [("pre-grasp", "open"), ("approach", "open"), ("grasp", "closed")]
    approach, closed = grasp.waypoints[1].q, grasp.waypoints[2].q
    arm = np.setdiff1d(np.arange(len(closed)), robot.hand_q)
    np.testing.assert_array_equal(approach[arm], closed[arm])
    assert np.abs(approach[robot.hand_q] - closed[robot.hand_q]).max() > 1e-3  # the fingers close onto the can
    world = SkillWorld(robot, hand_map, can, scene)
    ends = [w.q for w in grasp.waypoints]
    for start, end in zip(ends, ends[1:], strict=False):
        assert min(world.touching(q).distance for q in joints_between(start, end)) >= 0
    grip = robot.fk(closed).actInv(scene.pose)
    assert min(world.holding(q, grip).distance for q in joints_between(closed, lift.waypoints[-1].q)) >= 0


def test_a_wrap_of_a_lying_object_whose_open_hand_is_in_the_table_is_refused_by_its_depth():
    """The Allegro's medium wrap of the banana lying on the table: the open, opposed thumb at the
    grasp pose is 37 mm into the table, said at once with the thumb's links (its approach would
    first touch the table a few millimetres deep, which tells nothing of how far off it is)."""
    robot = load_robot("ur5_allegro")
    hand_map = hand_map_for(robot)
    plan = plan_skill(robot, hand_map, default_catalog()["banana"], default_scene(), "medium_wrap", "pick", physics=False)
    assert not plan.feasible and plan.rejected
    for entry in plan.rejected:
        found = re.search(r"reaches ([\d.]+) mm into the table \(([^)]*)\): it cannot wrap the object there", entry["reason"])
        assert found and float(found.group(1)) > 30.0, entry["reason"]
        assert set(found.group(2).split(", ")) <= {"link_14.0", "link_15.0", "link_15.0_tip"} and "table" in entry["links"]


def test_a_wrap_around_a_short_standing_object_slides_up_it_out_of_the_table():
    """The Allegro's large-diameter wrap around the 82 mm mug: at the stated grip height its
    lowest finger is 28 mm in the table, so the wrap is raised until it clears it (the palm still
    on the mug), collision-free all the way. In physics the wrap lets the mug slide out (in the
    nominal model or under a stress variant), and the pair is refused saying so."""
    robot = load_robot("ur5_allegro")
    hand_map = hand_map_for(robot)
    mug = default_catalog()["mug"]
    plan = plan_skill(robot, hand_map, mug, default_scene(), "large_diameter", "pick", physics=False)
    assert plan.feasible, plan.rejected[:1]
    assert re.search(r"raised (\d+) mm", plan.candidate.grip), plan.candidate.grip
    palm = plan.candidate.pose * np.asarray(hand_map.frame.palm, dtype=float)
    stated = mug.grips["body"].center[2] + default_scene().pose.translation[2]
    assert stated + 0.02 < palm[2] < default_scene().pose.translation[2] + mug.size[2]
    assert plan.clearance >= 0
    simulated = plan_skill(robot, hand_map, mug, default_scene(), "large_diameter", "pick")
    assert not simulated.feasible
    first = simulated.rejected[0]["reason"]
    assert re.match(r"in physics, (with (point contacts|soft point contacts, [^:]*): )?PICK: the object rose 0 mm", first), first
