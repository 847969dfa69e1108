"""The command line through the installed ``lfo`` entry point."""

import json

import pytest

from conftest import run_lfo


def _json(result):
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


def test_help_lists_the_commands():
    r = run_lfo("--help")
    assert r.returncode == 0
    for command in (
        "demo",
        "parse",
        "fuse",
        "affordance",
        "taxonomy",
        "synth",
        "train",
        "recognize",
        "experiment",
        "robots",
        "ik",
        "teach",
        "export",
        "check-map",
        "render",
    ):
        assert command in r.stdout


def test_parse_json_contract():
    d = _json(run_lfo("parse", "Could you grab the coffee mug with your left hand?", "--json"))
    assert (d["verb"], d["task"], d["object_key"], d["laterality"]) == ("grab", "grasp", "mug", "left")
    assert set(d) >= {"verb", "task", "object", "attributes", "destination", "laterality", "object_match"}
    assert d["object_match"]["method"] == "synonym"


def test_parse_human_table():
    r = run_lfo("parse", "Put the banana on the plate")
    assert r.returncode == 0 and "destination" in r.stdout and "plate" in r.stdout


def test_show_json_contract():
    d = _json(run_lfo("affordance", "show", "the red apples", "--json"))
    assert {"query", "key", "method", "score", "kind", "distribution"} <= set(d)
    assert d["key"] == "apple" and d["distribution"] == {"power_sphere": 0.54, "sphere_4_finger": 0.46}
    u = _json(run_lfo("affordance", "show", "apple", "--kind", "uniform", "--json"))
    assert u["distribution"] == {"power_sphere": 0.5, "sphere_4_finger": 0.5}


def test_show_no_match_exits_3_with_one_line():
    r = run_lfo("affordance", "show", "winee")
    assert r.returncode == 3 and r.stdout == ""
    assert len(r.stderr.strip().splitlines()) == 1 and "wine_glass" in r.stderr and "Traceback" not in r.stderr


def test_fuse_json_contract(tmp_path):
    cnn = tmp_path / "cnn.json"
    cnn.write_text(json.dumps({"PrecisionSphere": 0.5, "PowerSphere": 0.3, "Tripod": 0.2}))
    d = _json(run_lfo("fuse", "--cnn", str(cnn), "--object", "apple", "--json"))
    assert d["grasp_type"] == "power_sphere" and d["method"] == "cnn+varied" and d["flags"] == []
    assert sum(d["posterior"].values()) == pytest.approx(1.0) and d["match"]["key"] == "apple"
    prior = tmp_path / "prior.json"
    prior.write_text(
        json.dumps(
            {"grasp_prior": {"power_sphere": 0.9, "sphere_4_finger": 0.1, "precision_sphere": 0.5, "tripod": 0.5}}
        )
    )
    d = _json(run_lfo("fuse", "--cnn", str(cnn), "--object", "apple", "--prior", str(prior), "--json"))
    assert d["grasp_type"] == "power_sphere" and d["posterior"]["power_sphere"] > 0


def test_fuse_flags_cnn_outside_support_and_unknown_objects(tmp_path):
    cnn = tmp_path / "cnn.json"
    cnn.write_text(json.dumps({"tripod": 1.0}))
    d = _json(run_lfo("fuse", "--cnn", str(cnn), "--object", "apple", "--json"))
    assert d["flags"] == ["cnn_outside_support"] and d["grasp_type"] == "power_sphere"
    r = run_lfo("fuse", "--cnn", str(cnn), "--object", "teapot", "--json")
    d = _json(r)
    assert d["flags"] == ["no_affordance_match"] and d["method"] == "cnn" and d["grasp_type"] == "tripod"
    assert "CNN only" in r.stderr


@pytest.mark.parametrize(
    "content, message, code",
    [
        ("{bad json", "not valid JSON", 2),
        ('{"lateral": 1.0}', "unknown grasp type 'lateral'", 2),
        ('{"tripod": "high"}', "expected a number", 2),
        ('{"tripod": -1.0, "medium_wrap": 2.0}', "negative", 2),
        ('{"tripod": NaN}', "not finite", 2),
        (None, "does not exist", 3),
    ],
)
def test_fuse_bad_cnn_files(tmp_path, content, message, code):
    cnn = tmp_path / "cnn.json"
    if content is not None:
        cnn.write_text(content)
    r = run_lfo("fuse", "--cnn", str(cnn), "--object", "apple")
    assert r.returncode == code and message in r.stderr and "Traceback" not in r.stderr


def test_edit_cycle_with_backups(tmp_path):
    db = str(tmp_path / "db.yaml")
    assert run_lfo("affordance", "init", db).returncode == 0
    r = run_lfo("affordance", "add", "Thermos Flask", "--uniform", "LargeDiameter,medium_wrap", "--db", db)
    assert r.returncode == 0, r.stderr
    assert _json(run_lfo("affordance", "show", "thermos flasks", "--db", db, "--json"))["key"] == "thermos_flask"
    r = run_lfo("affordance", "set", "thermos flask", "large_diameter=0.7", "medium_wrap=0.3", "--db", db)
    assert r.returncode == 0, r.stderr
    assert run_lfo("affordance", "synonym", "thermos_flask", "vacuum flask", "--db", db).returncode == 0
    d = _json(run_lfo("affordance", "show", "vacuum flask", "--json", env={"LFO_AFFORDANCE_DB": db}))
    assert d["distribution"] == {"large_diameter": 0.7, "medium_wrap": 0.3} and d["method"] == "synonym"
    assert run_lfo("affordance", "remove", "thermos flask", "--db", db).returncode == 0
    assert run_lfo("affordance", "show", "thermos flask", "--db", db).returncode == 3
    assert (tmp_path / "db.yaml.bak").exists()


def test_failed_edits_leave_the_file_untouched(tmp_path):
    db = tmp_path / "db.yaml"
    run_lfo("affordance", "init", str(db))
    before = db.read_text()
    cases = [
        (("set", "mug", "tripod=0.5"), "sums to 0.5", 2),
        (("set", "mug", "lateral=1.0"), "unknown grasp type", 2),
        (("add", "coffee cup", "--uniform", "tripod"), "already exists as 'mug'", 2),
        (("remove", "teapot"), "no object named 'teapot'", 3),
        (("remove", "mugg"), "did you mean mug", 3),
        (("synonym", "mug", "bowl"), "already names 'metal_bowl'", 2),
        (("set", "mug", "tripod=abc"), "not a number", 2),
    ]
    for args, message, code in cases:
        r = run_lfo("affordance", *args, "--db", str(db))
        assert r.returncode == code and message in r.stderr, (args, r.stderr)
        assert "Traceback" not in r.stderr
    assert db.read_text() == before


def test_edit_without_a_database_explains_how():
    r = run_lfo("affordance", "remove", "mug")
    assert r.returncode == 2 and "lfo affordance init" in r.stderr


def test_set_renormalize_is_explicit(tmp_path):
    db = str(tmp_path / "db.yaml")
    run_lfo("affordance", "init", db)
    r = run_lfo("affordance", "set", "mug", "tripod=2", "medium_wrap=2", "--renormalize", "--db", db)
    assert r.returncode == 0
    d = _json(run_lfo("affordance", "show", "mug", "--db", db, "--json"))
    assert d["distribution"] == {"medium_wrap": 0.5, "tripod": 0.5}


def test_import_and_export_csv(tmp_path):
    csv_in = tmp_path / "in.csv"
    csv_in.write_text(",Skillet,Peach\nAdductedThumb,1.0,0.0\nPowerSphere,0.0,0.69\nSphere_4-finger,0.0,0.31\n")
    db = str(tmp_path / "new.yaml")
    r = run_lfo("affordance", "import-csv", str(csv_in), "--db", db)
    assert r.returncode == 0, r.stderr
    assert "cooking_skillet" in r.stdout
    r = run_lfo("affordance", "export-csv", "--db", db, "-o", "-")
    assert r.stdout == csv_in.read_text()
    r = run_lfo("affordance", "import-csv", str(csv_in), "--db", db)
    assert r.returncode == 2 and "already entry" in r.stderr


def test_build_from_a_dataset(tmp_path):
    for name in (
        "train/PowerSphere/apple_0.png",
        "train/PowerSphere/apple_1.png",
        "train/Sphere_4-finger/apple_2.png",
        "train/Tripod/fork_0.png",
    ):
        p = tmp_path / "data" / name
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_bytes(b"x")
    out, prior = tmp_path / "built.yaml", tmp_path / "prior.json"
    r = run_lfo("affordance", "build", str(tmp_path / "data"), "-o", str(out), "--prior-out", str(prior))
    assert r.returncode == 0, r.stderr
    d = _json(run_lfo("affordance", "show", "apples", "--db", str(out), "--json"))
    assert d["distribution"] == pytest.approx({"power_sphere": 2 / 3, "sphere_4_finger": 1 / 3})
    p = json.loads(prior.read_text())
    assert p["n_images"] == 4 and p["grasp_prior"]["power_sphere"] == 0.5


def test_taxonomy_command_and_user_types(tmp_path):
    d = _json(run_lfo("taxonomy", "--json"))
    assert len(d) == 13 and d[0]["id"] == "large_diameter"
    extra = tmp_path / "extra.yaml"
    extra.write_text(
        "grasp_types:\n  - {id: lateral, name: Lateral, feix: 16, class: intermediate, opposition: side,"
        " thumb: adducted, virtual_fingers: {vf1: thumb, vf2: [2]}, lfo_class: Precision}\n"
    )
    d = _json(run_lfo("--taxonomy", str(extra), "taxonomy", "--json"))
    assert d[-1]["id"] == "lateral" and d[-1]["label"] == "Lateral"


def test_usage_errors_exit_2():
    r = run_lfo("affordance", "show")
    assert r.returncode == 2
    r = run_lfo("nonsense")
    assert r.returncode == 2
    r = run_lfo("parse", "")
    assert r.returncode == 2 and "instruction is empty" in r.stderr


def test_listing_the_commands_imports_no_heavy_module():
    """``lfo --help`` builds every sub-command's options without numpy, Pinocchio, pydantic or torch."""
    import subprocess
    import sys

    code = "import sys, lfo.cli; lfo.cli.build_parser(); print(sorted(m for m in ('numpy', 'pinocchio', 'pydantic', 'torch') if m in sys.modules))"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "[]"


def test_a_bad_image_is_reported_before_any_model_loads(tmp_path):
    """The image is checked first: with a missing model as well, the image's error is the one given."""
    bad = tmp_path / "notes.txt"
    bad.write_text("not an image")
    for command in (
        ("recognize", "--image", str(bad), "--object", "apple"),
        ("teach", "--image", str(bad), "--instruction", "Pick up the apple"),
    ):
        r = run_lfo(*command, "--model", str(tmp_path / "missing.pt"))
        assert r.returncode == 2 and "not an image PIL can read" in r.stderr and "missing.pt" not in r.stderr, r.stderr
