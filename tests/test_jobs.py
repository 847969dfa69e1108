"""Jobs on local processes and on Ray: the same outputs, resume and summary, whoever runs them."""

import json
import os
import secrets
import socket
import subprocess
import sys
from pathlib import Path

import pytest

from lfo_base.errors import InputError
from lfo_base.jobs import check_engine, map_jobs

from conftest import run_lfo

RAY = Path(sys.executable).with_name("ray")


def _square(x):
    return x * x


_offset = 0


def _set_offset(value):
    global _offset
    _offset = value


def _shifted(x):
    return x + _offset


def test_local_jobs_keep_their_order_and_their_workers_state():
    assert list(map_jobs(_square, range(7))) == [x * x for x in range(7)]
    assert list(map_jobs(_square, range(7), workers=2)) == [x * x for x in range(7)]
    assert list(map_jobs(_shifted, [1, 2, 3], workers=2, init=_set_offset, initargs=(10,))) == [11, 12, 13]


def _thread_variables(_):
    import os

    return {name: os.environ.get(name) for name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")}


def test_local_workers_run_single_threaded_blas_and_the_callers_environment_is_kept(monkeypatch):
    monkeypatch.delenv("OPENBLAS_NUM_THREADS", raising=False)
    monkeypatch.delenv("MKL_NUM_THREADS", raising=False)
    monkeypatch.setenv("OMP_NUM_THREADS", "3")  # the user's own setting wins
    seen = list(map_jobs(_thread_variables, range(2), workers=2))
    assert seen == [{"OMP_NUM_THREADS": "3", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}] * 2
    assert "OPENBLAS_NUM_THREADS" not in os.environ and "MKL_NUM_THREADS" not in os.environ
    assert os.environ["OMP_NUM_THREADS"] == "3"


def test_engines_and_addresses_are_checked_before_any_work():
    with pytest.raises(InputError, match="choose from local, ray"):
        check_engine("dask", None)
    with pytest.raises(InputError, match="--address is for --engine ray"):
        check_engine("local", "127.0.0.1:6379")
    with pytest.raises(InputError, match="expected host:port"):
        check_engine("ray", "nonsense")
    with socket.socket() as s:  # a port nothing listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    with pytest.raises(InputError, match="no Ray cluster answers there"):
        check_engine("ray", f"127.0.0.1:{port}")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def ray_cluster(tmp_path_factory):
    """A one-node Ray cluster, started (and stopped) by the test, as a user starts one: with
    its own authentication token (Ray's token mode, the default), which every lfo process of
    the module finds through RAY_AUTH_TOKEN_PATH, as a node finds the token copied to it."""
    port = _free_port()
    temp = tmp_path_factory.mktemp("ray")
    token = temp / "auth_token"
    token.write_text(secrets.token_hex(32))
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("RAY_AUTH_TOKEN_PATH", str(token))
        patch.setenv("RAY_USAGE_STATS_ENABLED", "0")
        start = [str(RAY), "start", "--head", f"--port={port}", "--num-cpus=2", "--include-dashboard=false"]
        start.append(f"--temp-dir={temp}")
        started = subprocess.run(start, capture_output=True, text=True, timeout=120)
        assert started.returncode == 0, started.stderr
        try:
            yield f"127.0.0.1:{port}"
        finally:
            subprocess.run([str(RAY), "stop", "--force"], capture_output=True, timeout=120)


def _items(folder: Path) -> list[dict]:
    summary = json.loads((folder / "summary.json").read_text())
    return [{k: v for k, v in item.items() if k != "seconds"} for item in summary["items"]]


@pytest.mark.slow
def test_teach_and_synth_on_ray_give_what_local_processes_give(tmp_path, ray_cluster):
    images = tmp_path / "images"
    synth = ("synth", "--set", "ycb", "--per-pair", "1", "--size", "48", "--quiet", "--out")
    done = run_lfo(*synth, str(images), "--workers", "1")
    assert done.returncode == 0, done.stderr
    on_ray = tmp_path / "images_ray"
    done = run_lfo(*synth, str(on_ray), "--workers", "2", "--engine", "ray", "--address", ray_cluster)
    assert done.returncode == 0, done.stderr
    for png in images.rglob("*.png"):
        assert (on_ray / png.relative_to(images)).read_bytes() == png.read_bytes()
    batch = ("teach", "--batch", str(images), "--limit", "6", "--no-physics")
    local, ray_here, ray_there = tmp_path / "local", tmp_path / "ray_here", tmp_path / "ray_there"
    assert run_lfo(*batch, "-o", str(local), "--workers", "2").returncode == 0
    assert run_lfo(*batch, "-o", str(ray_here), "--workers", "2", "--engine", "ray").returncode == 0  # a Ray started here
    done = run_lfo(*batch, "-o", str(ray_there), "--workers", "2", "--engine", "ray", "--address", ray_cluster)
    assert done.returncode == 0, done.stderr
    for folder in (ray_here, ray_there):
        assert _items(folder) == _items(local)
        for record in local.glob("0*.yaml"):
            assert (folder / record.name).read_text() == record.read_text()
    again = run_lfo(*batch, "-o", str(ray_there), "--engine", "ray", "--address", ray_cluster, "--json")
    assert json.loads(again.stdout)["reused"] == 6  # resume works the same
