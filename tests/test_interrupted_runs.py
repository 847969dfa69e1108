"""Batch commands killed at any moment (SIGKILL, no chance to clean up) finish on a rerun.

Each test kills a real ``lfo`` process group at several moments, checks that what is left
never looks finished (no manifest, summary or results file) and that every file it did
finish is whole, then reruns and checks the rerun completes and reports what it redid.
"""

import json
import os
import signal
import subprocess
import time

import pytest
from PIL import Image

from lfo.skill.record import load_record

from conftest import LFO, user_env


def _start(*args):
    return subprocess.Popen(
        [str(LFO), *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=user_env(),
        start_new_session=True,
    )


def _kill_when(proc, ready, timeout=180.0):
    """SIGKILL the process group as soon as ``ready()`` is true; False if the run ended first."""
    deadline = time.monotonic() + timeout
    while not ready():
        if proc.poll() is not None:
            return False
        if time.monotonic() > deadline:
            break
        time.sleep(0.02)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    return True


def _finish(*args):
    proc = _start(*args)
    out, err = proc.communicate(timeout=600)
    assert proc.returncode == 0, err
    return out


def _pngs(folder):
    return sorted(p for p in folder.rglob("*.png"))


def _whole_png(path):
    with Image.open(path) as im:
        im.load()  # raises on a truncated file
        return im.size


SYNTH = ("synth", "--set", "ycb", "--per-pair", "2", "--size", "32", "--workers", "1", "--quiet", "--seed", "3")


def test_synth_killed_at_several_moments_resumes_to_the_same_images(tmp_path):
    out = tmp_path / "set"
    kills = 0
    for images_before_kill in (0, 15, 60):
        proc = _start(*SYNTH, "--out", str(out))
        kills += _kill_when(proc, lambda n=images_before_kill: len(_pngs(out)) >= n)
        assert not (out / "manifest.csv").exists()  # a partial set never looks finished
        assert all(_whole_png(p) == (32, 32) for p in _pngs(out))
    assert kills == 3
    done_before = len(_pngs(out))
    (out / "train" / ".left_by_a_kill.png.x1.tmp").write_bytes(b"\x89PNG half")
    left = len(list(out.rglob(".*.tmp")))  # the one above, and any a kill cut mid-write
    report = _finish(*SYNTH, "--out", str(out))
    rows = (out / "manifest.csv").read_text().splitlines()[1:]
    assert len(rows) == 106 == len(_pngs(out))
    assert f"({106 - done_before} rendered, {done_before} already there, {left} unfinished files" in report
    assert not list(out.rglob(".*.tmp"))
    straight = tmp_path / "straight"
    _finish(*SYNTH, "--out", str(straight))
    for path in _pngs(out)[::10]:  # resuming renders exactly what one uninterrupted run renders
        assert path.read_bytes() == (straight / path.relative_to(out)).read_bytes()


@pytest.fixture(scope="module")
def demo_images(tmp_path_factory):
    folder = tmp_path_factory.mktemp("demos")
    _finish(
        "synth", "--set", "ycb", "--per-pair", "1", "--size", "64", "--workers", "1", "--quiet", "--out", str(folder)
    )
    return folder


def test_teach_batch_killed_resumes_and_reports_what_it_redid(tmp_path, demo_images):
    out = tmp_path / "records"
    batch = ("teach", "--batch", str(demo_images), "--limit", "16", "-o", str(out), "--json")
    _finish(*batch[:-1], "--limit", "4", "--json")  # an earlier, finished, smaller batch
    assert json.loads((out / "summary.json").read_text())["total"] == 4
    proc = _start(*batch)
    assert _kill_when(proc, lambda: len(list(out.glob("*.yaml"))) >= 7)
    assert not (out / "summary.json").exists()  # the old summary no longer describes the folder
    assert json.loads((out / "summary.json.bak").read_text())["total"] == 4
    done = list(out.glob("*.yaml"))
    for path in done:
        load_record(path)  # every record on disk is complete
    summary = json.loads(_finish(*batch))
    assert summary["total"] == 16 and summary["done"] + summary["infeasible"] + summary["failed"] == 16
    assert summary["taught_now"] == 16 - len(done) and summary["reused"] == len(done)
    assert sum(1 for item in summary["items"] if item.get("skipped")) == len(done)
    assert len(list(out.glob("*.yaml"))) == summary["done"] + summary["infeasible"]


def test_experiment_killed_during_training_resumes_from_its_finished_stages(tmp_path):
    out = tmp_path / "exp"
    run = ("experiment", "five-methods", "--quick", "--out", str(out), "--workers", "1")
    proc = _start(*run)
    trained_set = out / "data" / "ycb_32px_6_seed0" / "manifest.csv"
    assert _kill_when(proc, trained_set.exists)  # killed while the CNN trains
    assert not (out / "results.json").exists() and not list((out / "data").glob("models/*.pt"))
    _finish(*run, "--quiet")
    results = json.loads((out / "results.json").read_text())
    status = {s["stage"].split()[0] + " " + s["stage"].split()[1].split("_")[0]: s["status"] for s in results["stages"]}
    assert status["set ycb"] == "reused"
    assert [s["status"] for s in results["stages"] if s["stage"].startswith("model")] == ["trained"]
    assert set(results["accuracy"]) == {"cnn", "uniform", "varied", "cnn+uniform", "cnn+varied"}
