"""The paper's experiments at toy size (--quick): each writes its JSON, summary and plot."""

import json

import pytest

from lfo.experiments import paper

from conftest import run_lfo


@pytest.fixture(scope="module")
def shared(tmp_path_factory):
    return tmp_path_factory.mktemp("experiments")


@pytest.mark.parametrize(
    "name, plot",
    [
        ("five-methods", "five-methods.png"),
        ("heterogeneity", "heterogeneity.png"),
        ("dataset-size", "dataset-size.png"),
        ("mimed", "mimed.png"),
    ],
)
def test_quick_experiment_writes_its_files(shared, name, plot):
    out = shared / name
    r = run_lfo(
        "experiment", name, "--out", str(out), "--data", str(shared / "data"), "--quick", "--quiet", "--threads", "2"
    )
    assert r.returncode == 0, r.stderr
    results = json.loads((out / "results.json").read_text())
    assert results["experiment"] == name and results["config"]["quick"] is True
    assert (out / "summary.md").read_text().startswith(f"# {name}")
    assert (out / plot).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    if name in ("five-methods", "mimed"):
        assert set(results["accuracy"]) == {"cnn", "uniform", "varied", "cnn+uniform", "cnn+varied"}
        assert len(results["per_set_accuracy"]["cnn"]) == paper.QUICK["sets"]
    if name == "heterogeneity":
        assert len(results["heterogeneity"]) == paper.QUICK["sets"]
    if name == "dataset-size":
        assert [row["per_type"] for row in results["sizes"]] == list(paper.QUICK["sizes"])


def test_bad_experiment_arguments():
    r = run_lfo("experiment", "five-methods", "--out", "x", "--sets", "0")
    assert r.returncode == 2 and "--sets" in r.stderr
    r = run_lfo("experiment", "dataset-size", "--out", "x", "--sizes", "10,abc")
    assert r.returncode == 2 and "--sizes" in r.stderr
