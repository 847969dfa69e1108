"""Choosing MuJoCo's offscreen OpenGL backend: EGL, else OSMesa, else a clear error.

MuJoCo reads ``MUJOCO_GL`` once, when it is first imported, so the choice is made in a
short-lived child process (it costs about half a second) before this process imports
mujoco. A value the user set in ``MUJOCO_GL`` is checked, never overridden.
"""

from __future__ import annotations

import os
import subprocess
import sys

from lfo_base.errors import LfoError

_PROBE = "import mujoco; c = mujoco.GLContext(16, 16); c.make_current(); c.free()"
_chosen: str | None = None


class GLUnavailableError(LfoError):
    """No offscreen OpenGL context can be created (exit code 5)."""

    exit_code = 5


def _probe(backend: str) -> str | None:
    """None if MuJoCo can create a ``backend`` context here, else the reason it cannot."""
    env = {**os.environ, "MUJOCO_GL": backend, "PYOPENGL_PLATFORM": backend}
    try:
        done = subprocess.run([sys.executable, "-c", _PROBE], env=env, capture_output=True, text=True, timeout=120)
    except subprocess.TimeoutExpired:
        return "timed out creating a context"
    if done.returncode == 0:
        return None
    lines = [line.strip() for line in done.stderr.strip().splitlines() if line.strip()]
    return lines[-1] if lines else f"exit code {done.returncode}"


def select_backend() -> str:
    """Set ``MUJOCO_GL`` to a working offscreen backend and return its name.

    Tries the user's ``MUJOCO_GL`` if set, else ``egl`` then ``osmesa``. Raises
    :class:`GLUnavailableError` with a one-line reason when none works.
    """
    global _chosen
    if _chosen is not None:
        return _chosen
    requested = os.environ.get("MUJOCO_GL", "").strip().lower()
    if "mujoco" in sys.modules:
        if requested in ("egl", "osmesa"):
            _chosen = requested
            return requested
        raise GLUnavailableError(
            "mujoco was imported before an offscreen GL backend was chosen; set MUJOCO_GL=egl (or osmesa)"
        )
    candidates = [requested] if requested else ["egl", "osmesa"]
    reasons = []
    for backend in candidates:
        why = _probe(backend)
        if why is None:
            os.environ["MUJOCO_GL"] = backend
            os.environ["PYOPENGL_PLATFORM"] = backend
            _chosen = backend
            return backend
        reasons.append(f"{backend}: {why}")
    hint = (
        "install Mesa's EGL (Debian: libegl1 libegl-mesa0 libgl1-mesa-dri) or OSMesa (libosmesa6)"
        if not requested
        else "unset MUJOCO_GL to let lfo try egl and osmesa"
    )
    raise GLUnavailableError(f"no offscreen OpenGL for rendering ({'; '.join(reasons)}); {hint}")

