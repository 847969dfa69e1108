"""A per-user cache for results that are slow to compute and the same every time (IK seed tables).

Files live under ``$LFO_CACHE_DIR``, else ``$XDG_CACHE_HOME/lfo``, else ``~/.cache/lfo``. An
entry's name carries everything its content depends on, so an entry is never stale; a cache
that cannot be read or written is skipped, never an error (the value is then computed).
"""

from __future__ import annotations

import io
import os
import zipfile
from pathlib import Path

import numpy as np

from lfo_base.atomic import write_atomic


def cache_dir() -> Path:
    if os.environ.get("LFO_CACHE_DIR"):
        return Path(os.environ["LFO_CACHE_DIR"])
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "lfo"


def load_arrays(name: str) -> dict[str, np.ndarray] | None:
    """The arrays stored under ``name``, or None when there is no readable entry."""
    try:
        with np.load(cache_dir() / name, allow_pickle=False) as stored:
            return {key: stored[key] for key in stored.files}
    except (OSError, ValueError, EOFError, zipfile.BadZipFile):
        return None


def store_arrays(name: str, **arrays: np.ndarray) -> None:
    """Keep ``arrays`` under ``name`` (written atomically; skipped where the cache is not writable)."""
    buffer = io.BytesIO()
    np.savez(buffer, **arrays)
    try:
        cache_dir().mkdir(parents=True, exist_ok=True)
        write_atomic(cache_dir() / name, buffer.getvalue(), backup=False)
    except OSError:
        pass
