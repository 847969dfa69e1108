"""Your own robot and hand: the README's tutorial (examples/ur10_gripper), run line by line, and
what a record keeps of a robot file."""

import json
import shlex
import shutil
from pathlib import Path

import pytest
import yaml
from PIL import Image

from conftest import run_lfo

ROOT = Path(__file__).resolve().parent.parent
EXAMPLE = ROOT / "examples" / "ur10_gripper"
ROBOT = "examples/ur10_gripper/ur10_gripper.yaml"


def _tutorial_commands() -> list[list[str]]:
    """The ``lfo`` lines of the README section "Your own robot and hand", as argument lists."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text.split("## Your own robot and hand", 1)[1].split("\n## ", 1)[0]
    block = section.split("```sh", 1)[1].split("```", 1)[0]
    lines = [line.strip() for line in block.splitlines() if line.strip().startswith(".venv/bin/lfo ")]
    return [shlex.split(line)[1:] for line in lines]


@pytest.fixture
def workdir(tmp_path):
    """The example's files where the README's commands expect them, in a fresh folder (the cwd)."""
    shutil.copytree(EXAMPLE, tmp_path / "examples" / "ur10_gripper")
    return tmp_path


def test_the_readme_tutorial_runs_as_written(workdir):
    commands = _tutorial_commands()
    assert [c[0] for c in commands] == ["check", "check", "robots", "ik", "check-map", "teach", "render"]
    for args in commands:
        r = run_lfo(*args)
        assert r.returncode == 0, (args, r.stdout, r.stderr)
        assert "warning" not in r.stderr, (args, r.stderr)
    record = yaml.safe_load((workdir / "ur10_banana.yaml").read_text())
    assert record["feasible"] and record["robot"]["name"] == "ur10_gripper"
    assert record["robot"]["file"] == ROBOT and len(record["robot"]["digest"]) == 64
    assert record["robot"]["hand"] == "parallel_gripper" and record["robot"]["tool_frame"] == "gripper_tcp"
    assert record["skills"][0]["grasp_hand"]["joint_names"] == ["finger_left_joint", "finger_right_joint"]
    assert Image.open(workdir / "ur10_banana.png").size == (3 * 320, 320)


def test_own_robot_through_every_command_with_json(workdir):
    r = run_lfo("ik", "--robot", ROBOT, "--target", "0.6 0.1 0.3 0 1 0 0", "--json")
    result = json.loads(r.stdout)
    assert r.returncode == 0 and result["converged"] and result["frame"] == "gripper_tcp"
    assert result["joint_names"][-2:] == ["finger_left_joint", "finger_right_joint"]
    r = run_lfo("check-map", "--robot", ROBOT, "--objects", "apple,mug,banana", "--json")
    check = json.loads(r.stdout)
    assert check["robot"] == "ur10_gripper" and check["hand"] == "parallel_gripper"
    assert check["feasible"] >= 5
    assert all(p["aperture_margin_m"] > 0 and p["lifted_m"] >= 0.08 for p in check["pairs"] if p["feasible"])
    r = run_lfo("robots", "show", ROBOT, "--json")
    shown = json.loads(r.stdout)
    assert shown["nq"] == 8 and shown["attach"]["model"] == "gripper.urdf"
    elbow = next(j for j in shown["joints"] if j["joint"] == "elbow_joint")
    assert (elbow["lower"], elbow["upper"]) == (0.0, 3.14)  # the robot file's narrower limits


def test_render_says_when_the_robot_file_changed_and_finds_it_beside_the_record(workdir):
    record = workdir / "banana.yaml"
    args = ("teach", "--instruction", "Pick up the banana", "--grasp-type", "medium_wrap", "--robot", ROBOT)
    assert run_lfo(*args, "-o", str(record)).returncode == 0
    robot_file = workdir / ROBOT
    robot_file.write_text(robot_file.read_text().replace("shoulder_lift_joint: -1.4", "shoulder_lift_joint: -1.3"))
    r = run_lfo("render", str(record), "-o", str(workdir / "a.png"), "--size", "64")
    assert r.returncode == 0 and "has changed since the record was made" in r.stderr, r.stderr
    moved = workdir / "elsewhere"
    shutil.copytree(workdir / "examples", moved / "examples")  # the record moves with its robot's files
    shutil.move(str(record), moved / "banana.yaml")
    shutil.rmtree(workdir / "examples")  # the recorded path (relative to the cwd) is gone
    r = run_lfo("render", str(moved / "banana.yaml"), "-o", str(moved / "a.png"), "--size", "64")
    assert r.returncode == 0 and (moved / "a.png").exists(), r.stderr
    shutil.rmtree(moved / "examples")
    r = run_lfo("render", str(moved / "banana.yaml"), "-o", str(moved / "a.png"), "--size", "64")
    assert r.returncode == 3 and f"robot file {ROBOT} of the record does not exist" in r.stderr, r.stderr


def test_a_robot_whose_hand_does_not_fit_is_refused_by_check(workdir):
    hand_map = workdir / "examples" / "ur10_gripper" / "gripper_map.yaml"
    hand_map.write_text(hand_map.read_text().replace("link: gripper_tcp", "link: tool0"))
    r = run_lfo("check", ROBOT)
    assert r.returncode == 2 and "field 'frame.link': is 'tool0'" in r.stderr and "Traceback" not in r.stderr
    r = run_lfo("teach", "--instruction", "Pick up the apple", "--robot", ROBOT)
    assert r.returncode == 2 and "the tool frame of robot 'ur10_gripper' is 'gripper_tcp'" in r.stderr
