"""Importing MuJoCo: its warnings go to Python's ``logging``, never to ``MUJOCO_LOG.TXT``.

Without a warning handler MuJoCo appends every warning to ``MUJOCO_LOG.TXT`` in the
current working folder, so a user's folder (or the repository) fills with log files.
Every module of lfo-grasp gets mujoco from :func:`import_mujoco`. Rendering code calls
:func:`lfo_base.gl.select_backend` first, since MuJoCo reads ``MUJOCO_GL`` on import.
"""

from __future__ import annotations

import logging
import warnings
from collections.abc import Iterator
from contextlib import contextmanager

_LOG = logging.getLogger("lfo.mujoco")
_installed = False


def _to_logging(message: str) -> None:
    _LOG.warning("MuJoCo: %s", message.strip())


def import_mujoco():
    """The ``mujoco`` module, with the warning handler installed (once per process)."""
    global _installed
    import mujoco

    if not _installed:
        mujoco.set_mju_user_warning(_to_logging)
        _installed = True
    return mujoco


@contextmanager
def mujoco_warnings_ignored() -> Iterator[None]:
    """Drop MuJoCo's warnings (C and Python) inside the block: for ones known to be harmless,
    such as myo-sim attaching its specs without a prefix."""
    mujoco = import_mujoco()
    mujoco.set_mju_user_warning(lambda text: None)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            yield
    finally:
        mujoco.set_mju_user_warning(_to_logging)
