"""Runs every row of docs/inputs.md: the bad value gets the documented error and exit code.

The table is the test's data: a row added to the docs is tested, and a documented message
that drifts from what lfo says fails here.
"""

import contextlib
import fcntl
import io
import json
import os
import re
import shlex
import shutil
from importlib import resources
from pathlib import Path

import numpy as np
import pytest
import yaml
from PIL import Image

from lfo_base.errors import LfoError
from lfo_base.poses import pose_from_wxyz

DOC = Path(__file__).resolve().parent.parent / "docs" / "inputs.md"
COLUMNS = ("id", "input", "accepted", "bad value tested", "error (excerpt)", "exit")


def _rows() -> list[dict]:
    rows = []
    for line in DOC.read_text(encoding="utf-8").splitlines():
        cells = [c.strip() for c in re.split(r"(?<!\\)\|", line)[1:-1]]
        if len(cells) != len(COLUMNS) or cells[0] in ("id", "---"):
            continue
        row = dict(zip(COLUMNS, cells, strict=True))
        for key in ("bad value tested", "error (excerpt)"):
            row[key] = row[key].strip("`").replace("\\|", "|")
        rows.append(row)
    return rows


ROWS = _rows()


def test_the_table_is_complete():
    ids = [r["id"] for r in ROWS]
    assert len(ids) > 100 and len(set(ids)) == len(ids)
    assert all(r["exit"] in ("2", "3", "4", "6") for r in ROWS)


# -- the files the rows name --------------------------------------------------------------------
def _unwritable(tmp: Path) -> Path:
    if os.geteuid() != 0:
        folder = tmp / "noperm"
        folder.mkdir()
        folder.chmod(0o500)
        return folder
    return Path("/sys")  # root may write anywhere a mode bit forbids; not in sysfs


def _write_yaml(path: Path, data) -> Path:
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return path


def _shipped_yaml(package: str, name: str):
    return yaml.safe_load(resources.files(package).joinpath("data", name).read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    from lfo.affordance import AffordanceDB
    from lfo.skill.record import save_record
    from lfo.skill.scene import default_scene, scene_from_pose
    from lfo.skill.teach import Teacher

    tmp = tmp_path_factory.mktemp("inputs")
    rng = np.random.default_rng(0)
    f = {"NOPERM": _unwritable(tmp), "LONGTEXT": "pick up the mug " * 75, "LONGNAME": "x" * 100}
    for name in ("DIR", "EMPTYDIR"):
        f[name] = tmp / name.lower()
        f[name].mkdir()
    (f["DIR"] / "note.txt").write_text("a folder, not a file")
    f["OUTDIR"] = tmp / "outdir"
    image = tmp / "image.png"
    Image.fromarray(rng.integers(0, 255, (64, 64, 3), dtype=np.uint8)).save(image)
    f["IMAGE.png"] = image
    f["FILE.txt"] = tmp / "file.txt"
    f["FILE.txt"].write_text("plain text\n")
    raw = {
        "EMPTY.yaml": b"",
        "EMPTY.png": b"",
        "TRUNCATED.yaml": b"objects:\n  mug: {varied: {large_",
        "TRUNCATED.json": b'{"power_sphere": 0.5,',
        "TRUNCATED.png": image.read_bytes()[:200],
        "TRUNCATED.pt": resources.files("lfo").joinpath("models", "default.pt").read_bytes()[:3000],
        "LATIN1.yaml": b"objects:\n  caf\xe9: {varied: {tripod: 1}}\n",
        "LATIN1.json": b'{"caf\xe9": 1}',
        "JUNK.png": rng.bytes(2000),
        "JUNK.pt": rng.bytes(2000),
        "JUNK.onnx": rng.bytes(2000),
        "NAN.json": b'{"tripod": NaN, "power_sphere": 0.5}',
        "NEGATIVE.json": b'{"tripod": -1.0, "power_sphere": 2.0}',
        "ZEROS.json": b'{"tripod": 0, "power_sphere": 0}',
        "UNKNOWN.json": b'{"power_spherez": 1}',
        "LIST.json": b"[0.5, 0.5]",
        "CNN.json": b'{"power_sphere": 0.5, "tripod": 0.5}',
        "ZEROPRIOR.json": b'{"power_sphere": 0, "tripod": 1}',
        "BADROWS.csv": b"a,b\n1\n",
        "OFFSUM.csv": b",Thermos\nLargeDiameter,0.5\nMediumWrap,0.3\n",
        "MUG.csv": b",Mug\nLargeDiameter,1\n",
        "NOINSTRUCTION.csv": b"image\nx.png\n",
        "WRONGFORMAT.yaml": b"format: lfo-grasp-map\nobjects: {}\n",
        "BADSUM.yaml": b"objects:\n  mug: {varied: {large_diameter: 0.5, tripod: 0.4}}\n",
        "UNKNOWNTYPE.yaml": b"objects:\n  cup: {varied: {index_pinch: 1.0}}\n",
        "BADKEY.yaml": b"objects:\n  Coffee Mug: {varied: {tripod: 1.0}}\n",
        "BADSCENE.yaml": b"pose: [0.5]\n",
        "UNKNOWNSCENE.yaml": b"pose: [0.5, 0, 0]\ncolour: red\n",
        "BIGSCENE.yaml": b"pose: [0.5, 0, 0]\nsize_scale: [10, 1, 1]\n",
    }
    for name, content in raw.items():
        f[name] = tmp / name.lower()
        f[name].write_bytes(content)
    for name in ("DB.yaml", "CAS.yaml", "HELD.yaml"):
        f[name] = AffordanceDB.shipped().save(tmp / name.lower())
    robot = _shipped_yaml("robots", "panda.yaml")
    robot["arm_joints"].append("elbow_of_nothing")
    f["BADROBOT.yaml"] = _write_yaml(tmp / "badrobot.yaml", robot)
    robot_changes = {  # one mistake each in a copy of the Panda's robot file
        "ROBOT99.yaml": {"version": 99},
        "MISSPELTROBOT.yaml": {"hand_joint": ["panda_finger_joint1"]},
        "NOHANDROBOT.yaml": {"hand": "hands/gripper.yaml"},
        "NOURDFROBOT.yaml": {"model": None, "urdf": "arm.urdf", "home": {"panda_joint1": 0.0}},
        "LIMITSROBOT.yaml": {"limits": "whatever"},
        "WIDEROBOT.yaml": {"limits": {"panda_joint1": [-9.0, 9.0]}},
    }
    for name, changes in robot_changes.items():
        changed = {k: v for k, v in {**_shipped_yaml("robots", "panda.yaml"), **changes}.items() if v is not None}
        f[name] = _write_yaml(tmp / name.lower(), changed)
    hand = _shipped_yaml("grasp_map", "hands/panda_gripper.yaml")
    hand["grasps"]["tripod"] = {**hand["grasps"]["tripod"], "efforts": {"panda_finger_joint1": -5.0}}
    f["NEGEFFORTMAP.yaml"] = _write_yaml(tmp / "negeffortmap.yaml", hand)
    hand = _shipped_yaml("grasp_map", "hands/panda_gripper.yaml")
    hand["joints"] = "panda_finger_joint1"
    f["BADMAP.yaml"] = _write_yaml(tmp / "badmap.yaml", hand)
    catalog = _shipped_yaml("grasp_map", "objects.yaml")
    catalog["objects"]["mug"]["size"] = [0.08, -0.08, 0.1]
    f["BADCATALOG.yaml"] = _write_yaml(tmp / "badcatalog.yaml", catalog)
    f["BATCH.csv"] = tmp / "batch.csv"
    f["BATCH.csv"].write_text(f"image,instruction\n{image},Pick up the mug\n")
    f["TAUGHT"] = tmp / "taught"
    f["TAUGHT"].mkdir()
    (f["TAUGHT"] / "batch.json").write_text(json.dumps({"batch": str(f["BATCH.csv"]), "robot": "panda"}))
    synthset = tmp / "synthset"  # a labelled data set in the manifest layout
    (synthset / "train").mkdir(parents=True)
    shutil.copy(image, synthset / "train" / "a.png")
    (synthset / "manifest.csv").write_text("path,object,grasp,split\ntrain/a.png,mug,tripod,train\n")
    f["SYNTHSET"] = synthset
    synthed = tmp / "synthed"
    synthed.mkdir()
    (synthed / "synth.json").write_text(json.dumps({"set": "ycb", "per_pair": 99, "size": 32, "seed": 0}))
    f["SYNTHED"] = synthed

    teaching = Teacher(AffordanceDB.shipped()).teach(
        str(image), "Pick up the apple", "panda", default_scene(), grasp_type="power_sphere", physics=False
    )
    record = teaching.record
    f["RECORD.yaml"] = save_record(record, tmp / "record.yaml")
    text = f["RECORD.yaml"].read_text()
    f["TRUNCATEDRECORD.yaml"] = tmp / "truncatedrecord.yaml"
    f["TRUNCATEDRECORD.yaml"].write_text(text[: text.index("\nobject:") + 1])  # cut short at a line
    infeasible = Teacher(AffordanceDB.shipped()).teach(
        str(image), "Pick up the mug", "panda", scene_from_pose("2 0 0"), grasp_type="large_diameter", physics=False
    )
    f["INFEASIBLERECORD.yaml"] = save_record(infeasible.record, tmp / "infeasiblerecord.yaml")
    bad = record.to_data()
    bad["robot"]["name"] = 5
    f["BADRECORD.yaml"] = _write_yaml(tmp / "badrecord.yaml", bad)
    nan = record.to_data()
    nan["object"]["pose"]["position"][0] = float("nan")
    f["NANRECORD.json"] = tmp / "nanrecord.json"
    f["NANRECORD.json"].write_text(json.dumps(nan))

    lock = os.open(tmp / ".held.yaml.lock", os.O_RDWR | os.O_CREAT)
    fcntl.flock(lock, fcntl.LOCK_EX)  # "another process" holds HELD.yaml's lock all along
    yield tmp, f
    os.close(lock)


_TOKEN = re.compile(r"\b([A-Z][A-Z0-9_]*[A-Z0-9])(\.[a-z]+)?\b")


def _substitute(text: str, tmp: Path, f: dict, quote) -> str:
    def replace(m):
        name, ext = m.group(1), m.group(2) or ""
        if name + ext in f:
            return quote(str(f[name + ext]))
        if name in f and not ext:
            return quote(str(f[name]))
        if name in ("MISSING", "OUT"):  # paths that do not exist (yet)
            return quote(str(tmp / f"{name.lower()}{ext}"))
        return m.group(0)

    return _TOKEN.sub(replace, text)


# -- running a row ------------------------------------------------------------------------------
def _run_cli(command: str, tmp: Path, f: dict) -> tuple[int, str]:
    from lfo.cli import main

    words = shlex.split(command)
    env = {}
    while "=" in words[0] and words[0] != "lfo":
        key, _, value = words.pop(0).partition("=")
        env[key] = _substitute(value, tmp, f, str)
    assert words.pop(0) == "lfo", command
    argv = [_substitute(w, tmp, f, str) for w in words]
    saved = dict(os.environ)
    os.environ.update(env)
    err = io.StringIO()
    try:
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()) as out:
            try:
                code = main(argv)
            except SystemExit as exit_:  # argparse
                code = exit_.code
    finally:
        os.environ.clear()
        os.environ.update(saved)
    return int(code), err.getvalue() + out.getvalue()


def _namespace() -> dict:
    """The names the table's ``py:`` rows call."""
    import grasp_map.catalog
    import grasp_map.hand_map
    import grasp_map.taxonomy
    import lfo.affordance
    import lfo.fusion
    import lfo.matching
    import lfo.parsing
    import lfo.recognition.images
    import lfo.recognition.recognizer
    import lfo.recognition.reliability
    import lfo.skill.export
    import lfo.skill.record
    import lfo.skill.render
    import lfo.skill.scene
    import lfo.skill.teach
    import lfo.synth.run
    import lfo.userfiles
    import lfo_base.atomic
    import robots.ik
    import robots.model
    from lfo.affordance import AffordanceDB, AffordanceEntry

    def enter(manager):
        with manager:
            pass

    def stale_save(path):
        mine = AffordanceDB.load(path)
        AffordanceDB.load(path).with_entry(AffordanceEntry("kettle", {"medium_wrap": 1.0})).save(path)
        mine.with_entry(AffordanceEntry("ladle", {"tripod": 1.0})).save(path)

    modules = {
        lfo.affordance: ("AffordanceDB", "heterogeneity", "validate_distribution"),
        lfo_base.atomic: ("check_writable", "file_lock", "write_atomic"),
        lfo.fusion: ("fuse",),
        lfo.matching: ("make_key",),
        lfo.parsing: ("parse_instruction",),
        lfo.recognition.images: ("load_image",),
        lfo.recognition.recognizer: ("Recognizer",),
        lfo.recognition.reliability: ("calibrate",),
        lfo.skill.export: ("export",),
        lfo.skill.record: ("load_record",),
        lfo.skill.scene: ("load_scene", "default_scene", "parse_scene"),
        lfo.skill.teach: ("Teacher",),
        lfo.skill.render: ("render_record",),
        lfo.synth.run: ("render_set",),
        lfo.userfiles: ("save_file",),
        robots.ik: ("solve",),
        robots.model: ("load_robot",),
        grasp_map.hand_map: ("load_hand_map",),
        grasp_map.catalog: ("load_catalog",),
    }
    names = {name: getattr(module, name) for module, listed in modules.items() for name in listed}
    return {
        **names,
        "enter": enter,
        "stale_save": stale_save,
        "np": np,
        "pose_from_wxyz": pose_from_wxyz,
        "TAX": grasp_map.taxonomy.default_taxonomy(),
    }


def _run_py(expression: str, tmp: Path, f: dict) -> tuple[int, str]:
    code = _substitute(expression, tmp, f, repr)
    try:
        eval(code, _namespace())  # the documented call, as written in the table
    except LfoError as err:
        return err.exit_code, str(err)
    return 0, "(no error)"


@pytest.mark.parametrize("row", ROWS, ids=[r["id"] for r in ROWS])
def test_bad_input_gets_the_documented_error(row, files, monkeypatch):
    tmp, f = files
    monkeypatch.chdir(tmp)
    tested = row["bad value tested"]
    if tested.startswith("py: "):
        code, message = _run_py(tested[4:], tmp, f)
    else:
        code, message = _run_cli(tested, tmp, f)
        assert "Traceback" not in message and "internal error" not in message, message
        if code in (2, 3):  # errors are one line (IK and planning failures print their report)
            lines = [ln for ln in message.splitlines() if ln.startswith("lfo") and "error" in ln]
            assert len(lines) == 1, message
    excerpt = _substitute(row["error (excerpt)"], tmp, f, str)
    assert excerpt in message, f"{row['id']}: {message!r}"
    assert code == int(row["exit"]), f"{row['id']}: exit {code}: {message!r}"
    if "DB.yaml" in tested:  # a refused edit leaves the database as it was
        from lfo.affordance import AffordanceDB

        assert len(AffordanceDB.load(f["DB.yaml"])) == 21


def test_out_of_place_files_are_cleaned(files):
    tmp, _ = files
    assert not list(tmp.rglob("*.tmp")), "a refused write left a temporary file"
