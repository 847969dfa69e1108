"""Atomic file writes that never lose the user's previous file."""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path

from lfo.errors import InputError


def write_atomic(path: str | os.PathLike, data: str | bytes, *, backup: bool = True) -> Path:
    """Write ``data`` to ``path`` so that readers see either the old or the new file.

    The data goes to a temporary file in the same folder, is flushed to disk, and is then
    renamed over ``path``. With ``backup`` the previous version is kept as ``<path>.bak``.
    Returns the path written.
    """
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    if path.is_dir():
        raise InputError(f"{path}: is a directory, expected a file to write")
    if not folder.is_dir():
        raise InputError(f"{path}: folder {folder} does not exist")
    mode = "wb" if isinstance(data, bytes) else "w"
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=folder)
    except PermissionError:
        raise InputError(f"{path}: no permission to write in {folder}") from None
    try:
        with os.fdopen(fd, mode, **({} if mode == "wb" else {"encoding": "utf-8"})) as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        if path.exists():
            os.chmod(tmp, path.stat().st_mode & 0o777)
            if backup:
                shutil.copy2(path, path.with_name(path.name + ".bak"))
        else:
            os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
