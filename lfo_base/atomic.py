"""Atomic file writes that never lose the user's previous file."""

from __future__ import annotations

import os
import shutil
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from lfo_base.errors import InputError


def write_atomic(path: str | os.PathLike, data: str | bytes, *, backup: bool = True) -> Path:
    """Write ``data`` to ``path`` so that readers see either the old or the new file.

    The data goes to a temporary file in the same folder, is flushed to disk, and is then
    renamed over ``path``. With ``backup`` the previous version is kept as ``<path>.bak``.
    Returns the path written.
    """
    path = Path(path)
    mode = "wb" if isinstance(data, bytes) else "w"
    fd, tmp = _temporary_beside(path)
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


def check_writable(path: str | os.PathLike) -> Path:
    """Fail now, with a one-line error, if :func:`write_atomic` could not write ``path`` later.

    For commands that compute for minutes before they write (training, batches).
    """
    path = Path(path)
    fd, probe = _temporary_beside(path)
    os.close(fd)
    os.unlink(probe)
    return path


def _temporary_beside(path: Path) -> tuple[int, str]:
    """(descriptor, name) of a new temporary file in ``path``'s folder; one-line errors otherwise."""
    folder = path.parent if str(path.parent) else Path(".")
    if path.is_dir():
        raise InputError(f"{path}: is a directory, expected a file to write")
    if not folder.is_dir():
        raise InputError(f"{path}: folder {folder} does not exist")
    try:
        return tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=folder)
    except PermissionError:
        raise InputError(f"{path}: no permission to write in {folder}") from None


def check_same_arguments(folder, name: str, arguments: dict, compared, *, flag: str, verb: str) -> None:
    """Refuse to resume in ``folder`` when its arguments file ``name`` records other ``compared`` values.

    A resumed run reuses what is on disk, so it must be the run that wrote it; ``flag`` is the
    option that names the folder (``--out``) and ``verb`` what the run did (``rendered``).
    """
    import json

    path = Path(folder) / name
    if not path.exists():
        return
    try:
        previous = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        raise InputError(f"{path}: unreadable; remove it or use another {flag} folder") from None
    changed = [k for k in compared if previous.get(k) != arguments[k]]
    if changed:
        raise InputError(
            f"{folder}: was {verb} with other arguments ({', '.join(changed)} differ); use another {flag} folder"
        )


def remove_unfinished(folder: Path) -> int:
    """Delete the temporary files a killed run left behind (:func:`write_atomic`'s ``.*.tmp``)."""
    stale = list(Path(folder).rglob(".*.tmp"))
    for path in stale:
        path.unlink(missing_ok=True)
    return len(stale)


_held: set[str] = set()


@contextmanager
def file_lock(path: str | os.PathLike, timeout: float = 30.0) -> Iterator[None]:
    """Hold an exclusive lock for editing ``path`` (read, change, write) across processes.

    The lock is an ``flock`` on the sidecar ``.<name>.lock`` next to ``path``; the kernel
    releases it when the holder exits, even when killed, so a stale lock file never blocks.
    Waits at most ``timeout`` seconds, then raises a one-line :class:`InputError`.
    """
    import fcntl

    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    lock_path = folder / f".{path.name}.lock"
    key = os.path.realpath(lock_path)
    if key in _held:  # this process holds it already (an edit that saves inside its lock)
        yield
        return
    try:
        fd = os.open(lock_path, os.O_RDWR | os.O_CREAT, 0o666 & ~_umask())
    except FileNotFoundError:
        raise InputError(f"{path}: folder {folder} does not exist") from None
    except PermissionError:
        raise InputError(f"{path}: no permission to create the lock file {lock_path}") from None
    try:
        deadline = time.monotonic() + timeout
        while True:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except BlockingIOError:
                if time.monotonic() > deadline:
                    raise InputError(
                        f"{path}: another process has been editing it for {timeout:g} s; try again"
                    ) from None
                time.sleep(0.01)
        _held.add(key)
        try:
            yield
        finally:
            _held.discard(key)
    finally:
        os.close(fd)  # closing the descriptor releases the lock


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
