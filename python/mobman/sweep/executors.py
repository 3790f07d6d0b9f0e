"""Where the samples run, behind one interface (concurrent.futures.Executor): in this process (serial), a local
process pool (the default, every core), or a Dask distributed cluster -- an existing one (a scheduler's address)
or a LocalCluster started here. imap_unordered runs a function over items on any of them, the same code path."""
from __future__ import annotations

import concurrent.futures as cf
import logging
import multiprocessing
import os
import re
from contextlib import contextmanager

KINDS = ("serial", "local", "dask-local", "dask")


class SerialExecutor(cf.Executor):
    """Runs each call at submit, in this process (debugging, tests, the reference of reproducibility)."""

    def submit(self, fn, /, *args, **kwargs):
        future = cf.Future()
        try:
            future.set_result(fn(*args, **kwargs))
        except BaseException as e:  # noqa: BLE001 - handed to the caller through the future
            future.set_exception(e)
        return future


def default_workers() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


def check(kind: str, workers: int | None, scheduler: str | None) -> None:
    """ValueError naming the option, before anything starts."""
    if kind not in KINDS:
        raise ValueError(f"executor: must be one of {list(KINDS)}, got {kind!r}")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 1):
        raise ValueError(f"--workers: must be an integer >= 1, got {workers!r}")
    if kind == "dask" and (not scheduler or not re.match(r"^[a-z]+://[^/]+$", scheduler)):
        raise ValueError(f"--scheduler: must be a Dask scheduler's address (tcp://HOST:PORT), got {scheduler!r}")


@contextmanager
def open_executor(kind: str = "local", workers: int | None = None, scheduler: str | None = None):
    """The executor of `kind` (KINDS; "dask" needs the scheduler's address tcp://HOST:PORT), closed on exit."""
    check(kind, workers, scheduler)
    if kind == "serial":
        yield SerialExecutor()
    elif kind == "local":
        # spawn, not fork: the client has threads (the progress bar's, Dask's), which a fork would copy mid-state.
        with cf.ProcessPoolExecutor(max_workers=workers or default_workers(),
                                    mp_context=multiprocessing.get_context("spawn")) as pool:
            yield pool
    else:
        with _dask_client(kind, workers, scheduler) as client:
            yield client.get_executor(pure=False)


@contextmanager
def _dask_client(kind: str, workers: int | None, scheduler: str | None):
    from distributed import Client, LocalCluster

    if kind == "dask":
        try:
            client = Client(scheduler, timeout="20s")
        except (OSError, TimeoutError) as e:
            raise ValueError(f"--scheduler: cannot reach {scheduler}: {e}") from None
        with client:
            yield client
        return
    # One single-threaded worker process per core: a sample holds the GIL in Python between its C++ runs.
    with LocalCluster(n_workers=workers or default_workers(), threads_per_worker=1, processes=True,
                      dashboard_address=None, silence_logs=logging.ERROR) as cluster, Client(cluster) as client:
        yield client


def imap_unordered(executor: cf.Executor, fn, items, window: int):
    """(item, result, None) or (item, None, exception) for each item as its call finishes, at most `window` in
    flight (a bounded queue: an interrupt loses only those)."""
    items = iter(items)
    pending: dict = {}

    def fill():
        for item in items:
            pending[executor.submit(fn, item)] = item
            if len(pending) >= window:
                return
    fill()
    try:
        while pending:
            done, _ = cf.wait(pending, return_when=cf.FIRST_COMPLETED)
            for future in done:
                item = pending.pop(future)
                error = future.exception()
                yield (item, None, error) if error is not None else (item, future.result(), None)
            fill()
    finally:
        for future in pending:
            future.cancel()
