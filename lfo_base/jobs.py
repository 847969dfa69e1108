"""Running many independent jobs: in this process, in local worker processes, or on Ray.

:func:`map_jobs` gives ``fn(job)`` for every job, in the jobs' order, whatever runs them.
A worker runs ``init(*initargs)`` once (loading a model, a renderer) and then many jobs, so
what it loads is kept across tasks. Engines:

- ``local`` (the default): one job after another here with one worker, else that many
  spawned processes (``concurrent.futures``), each with single-threaded BLAS and OpenMP
  (see :data:`ONE_THREAD`);
- ``ray``: that many Ray actors, on a Ray instance started here (no ``address``) or on the
  cluster at ``address`` (``ray start --head`` prints it). Every node needs the same Python
  environment, and the jobs' input files where the jobs name them; results come back to
  this process, which writes the outputs.

``fn``, ``init`` and the jobs must be picklable (module-level functions, plain data).
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Iterable, Iterator
from typing import Any

from lfo_base.errors import InputError

ENGINES = ("local", "ray")

# A worker is one core's worth of work. With its default threads, OpenBLAS in every worker
# spins on the other cores between calls: two workers teaching 100 demonstrations on two
# cores ran 1.06 times as fast as one, with one thread each 1.6 times. A variable the user
# has set is kept. (Ray sets OMP_NUM_THREADS, which OpenBLAS also reads, to an actor's CPUs.)
ONE_THREAD = {"OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}


def map_jobs(
    fn: Callable[[Any], Any],
    jobs: Iterable[Any],
    *,
    workers: int = 1,
    engine: str = "local",
    address: str | None = None,
    init: Callable[..., None] | None = None,
    initargs: tuple = (),
) -> Iterator[Any]:
    """``fn(job)`` for each of ``jobs``, in order, on ``workers`` workers of ``engine``."""
    check_engine(engine, address)
    jobs = list(jobs)
    if engine == "ray":
        yield from _on_ray(fn, jobs, workers, address, init, initargs)
    elif workers <= 1:
        if init is not None:
            init(*initargs)
        for job in jobs:
            yield fn(job)
    else:
        yield from _on_processes(fn, jobs, workers, init, initargs)


def _on_processes(fn, jobs: list, workers: int, init, initargs) -> Iterator[Any]:
    import os
    from concurrent.futures import ProcessPoolExecutor
    from multiprocessing import get_context

    unset = [name for name in ONE_THREAD if name not in os.environ]
    os.environ.update({name: ONE_THREAD[name] for name in unset})  # spawned workers start with this environment
    try:
        with ProcessPoolExecutor(workers, mp_context=get_context("spawn"), initializer=init, initargs=initargs) as pool:
            yield from pool.map(fn, jobs)
    finally:
        for name in unset:
            os.environ.pop(name, None)


def check_engine(engine: str, address: str | None) -> None:
    """Refuse an unknown engine, an address without Ray, or an address nothing answers at:
    before any work starts."""
    if engine not in ENGINES:
        raise InputError(f"--engine {engine!r}: choose from {', '.join(ENGINES)}")
    if address is not None:
        if engine != "ray":
            raise InputError("--address is for --engine ray")
        _check_reachable(address)


def _check_reachable(address: str, timeout: float = 5.0) -> None:
    """A host:port address must accept a connection within ``timeout`` s (Ray itself retries
    for minutes before it gives up on a wrong one)."""
    import socket

    if address == "auto":
        return
    host, _, port = address.removeprefix("ray://").rpartition(":")
    if not host or not port.isdigit():
        raise InputError(f"--address {address}: expected host:port (what 'ray start --head' prints)")
    try:
        socket.create_connection((host, int(port)), timeout=timeout).close()
    except OSError as err:
        raise InputError(f"--address {address}: no Ray cluster answers there ({err.strerror or err})") from None


class _Worker:
    """A Ray actor's state: whatever ``init`` loaded, kept for every job it runs."""

    def __init__(self, init, initargs):
        if init is not None:
            init(*initargs)

    def run(self, fn, job):
        return fn(job)


def _on_ray(fn, jobs: list, workers: int, address: str | None, init, initargs) -> Iterator[Any]:
    import os

    os.environ.setdefault("RAY_BACKEND_LOG_LEVEL", "error")  # Ray's core logs retries to stderr at warning level
    import ray
    from ray.util import ActorPool

    started_here = not ray.is_initialized()
    if started_here:
        try:
            if address is None:
                ray.init(num_cpus=workers, include_dashboard=False, logging_level=logging.ERROR, log_to_driver=False)
            else:
                ray.init(address=address, logging_level=logging.ERROR, log_to_driver=False)
        except (ConnectionError, RuntimeError, ValueError) as err:
            if isinstance(err, ray.exceptions.AuthenticationError):  # Ray's token mode (its default)
                raise InputError(
                    f"--address {address}: the cluster does not accept this machine's Ray token: copy the "
                    "head's (ray get-auth-token) to ~/.ray/auth_token or point RAY_AUTH_TOKEN_PATH at it"
                ) from None
            raise InputError(f"--address {address}: no Ray cluster to join ({str(err).splitlines()[0]})") from None
    try:
        actor = ray.remote(num_cpus=1)(_Worker)
        pool = ActorPool([actor.remote(init, initargs) for _ in range(max(1, workers))])
        yield from pool.map(lambda worker, job: worker.run.remote(fn, job), jobs)
    finally:
        if started_here:
            ray.shutdown()
