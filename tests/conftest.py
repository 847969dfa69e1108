import os
import subprocess
import sys
from pathlib import Path

import pytest

LFO = Path(sys.executable).with_name("lfo")


@pytest.fixture(autouse=True)
def _isolated_env(monkeypatch, tmp_path):
    """No test sees the user's own database or taxonomy, and files go to a temporary folder."""
    monkeypatch.delenv("LFO_AFFORDANCE_DB", raising=False)
    monkeypatch.delenv("LFO_TAXONOMY", raising=False)
    monkeypatch.chdir(tmp_path)


def run_lfo(*args: str, env: dict | None = None, input: str | None = None) -> subprocess.CompletedProcess:
    """Run the installed ``lfo`` console script, as a user would."""
    full_env = {k: v for k, v in os.environ.items() if not k.startswith("LFO_")}
    full_env.update(env or {})
    return subprocess.run([str(LFO), *args], capture_output=True, text=True, env=full_env, input=input, timeout=120)
