import os
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import settings

from lfo_base.errors import LfoError
from lfo_base.gl import select_backend

LFO = Path(sys.executable).with_name("lfo")

# The normal suite draws the same examples on every run; a fuzz run can pick another profile.
settings.register_profile("suite", derandomize=True, deadline=None)
settings.register_profile("fuzz", derandomize=False, deadline=None, print_blob=True)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "suite"))

try:  # MuJoCo reads MUJOCO_GL when first imported: choose before any test imports it
    select_backend()
except LfoError:
    pass  # the rendering tests then report the missing backend themselves


@pytest.fixture(autouse=True)
def _isolated_env(monkeypatch, tmp_path):
    """No test sees the user's own database or taxonomy, and files go to a temporary folder."""
    monkeypatch.delenv("LFO_AFFORDANCE_DB", raising=False)
    monkeypatch.delenv("LFO_TAXONOMY", raising=False)
    monkeypatch.chdir(tmp_path)


def user_env() -> dict:
    """The environment for an ``lfo`` subprocess: this one without the user's LFO_* settings."""
    return {k: v for k, v in os.environ.items() if not k.startswith("LFO_")}


def run_lfo(*args: str, env: dict | None = None, input: str | None = None) -> subprocess.CompletedProcess:
    """Run the installed ``lfo`` console script, as a user would."""
    full_env = user_env()
    full_env.update(env or {})
    return subprocess.run([str(LFO), *args], capture_output=True, text=True, env=full_env, input=input, timeout=120)


@pytest.fixture(scope="module")
def renderer():
    """A small offscreen MyoHand renderer (64 px), one per test module."""
    from lfo.synth.render import GraspRenderer

    r = GraspRenderer(64)
    yield r
    r.close()


def synth_item(set_name, obj, grasp, index=0, seed=0):
    """Image ``index`` of (``obj``, ``grasp``) in the synthetic set ``set_name`` as planned with ``seed``."""
    from lfo.synth.run import build_plan

    _, _, items = build_plan(set_name, index + 1, seed, None)
    return next(i for i in items if i.object == obj and i.grasp == grasp and i.index == index)
