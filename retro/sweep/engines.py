"""Where the points run: here, one after another, or on dask.distributed.

``serial``: in this process.  ``dask``: a ``dask.distributed`` cluster: by default a
``LocalCluster`` of ``workers`` processes (one thread each, as the interpreter holds the
GIL; forked from this one on Linux, with dask's own periodic work turned down), or the
cluster whose scheduler is at ``scheduler``.  Every point is one task,
``retro.sweep.point.evaluate``, named by its key; the study (the listing's text, the
arm's constants, the typed lines) is sent to the workers once.

Both call ``on_row(row)`` as each point finishes, in the order they finish.
"""

from __future__ import annotations

import contextlib
import gc
import logging
import multiprocessing
import os
import sys
import time

from . import point

# dask's own periodic work, at its defaults, is CPU the points need when there are as
# many workers as cores: in each worker the statistical profiler samples the running
# point's stack every 10 ms, the event loop checks its own health every 20 ms, the system
# monitor samples psutil every 500 ms; in this process the nannies' memory monitors run
# every 100 ms and the scheduler's tick every 20 ms.  Measured (CPU time of all
# processes, 18 TEACH points on 2 workers, load 7-8 from other sessions): 26.6-30.5 s
# with dask's defaults and spawned workers, 21.1 s with these settings, 19.1 s with
# them and forked workers; the same points serially: 19.7 s.  They apply to the
# cluster retro starts; --scheduler's cluster keeps its own.
LOCAL_CONFIG = {
    "distributed.worker.profile.enabled": False,
    "distributed.admin.tick.interval": "1s",
    "distributed.admin.system-monitor.interval": "5s",
    "distributed.worker.memory.monitor-interval": "1s",
}


def start_method() -> str:
    """How the LocalCluster starts its workers: ``fork`` on Linux, else dask's ``spawn``.

    A spawned worker imports Python, dask, numpy and retro afresh before its first point
    (about a second of CPU each, measured); a forked one has them from this process.
    macOS's system libraries are not safe to fork, so elsewhere dask's default stays.
    """
    if sys.platform.startswith("linux") and "fork" in multiprocessing.get_all_start_methods():
        return "fork"
    return "spawn"


@contextlib.contextmanager
def frozen_heap():
    """Python's collector leaves the objects already made alone while inside.

    A point makes many short-lived objects, so the full collections come often (about
    one every few points), and each walks every object alive: the modules retro, numpy
    and, in a worker, dask and tornado brought in.  ``gc.freeze`` takes those out of
    its walks (and a worker forked inside keeps them out, sharing their pages with this
    process).  Serial and dask runs both use it, so they compare fairly.  Measured on 18
    TEACH points (load 8): 8 full collections, 0.48 s of CPU serially and 0.61 s in
    forked workers, 0.38 s and 0.37 s frozen.
    """
    gc.freeze()
    try:
        yield
    finally:
        gc.unfreeze()


class DaskMissing(RuntimeError):
    """dask.distributed is not installed."""


HOW_TO_GET_DASK = ("dask.distributed is not installed: pip install 'retro[cluster]' "
                   "(or pip install 'dask[distributed]') to run on a cluster")


def default_workers() -> int:
    return os.cpu_count() or 1


def failed_row(key: str, values: dict, exc: BaseException) -> dict:
    """The row of a point whose task itself failed (a worker died, a lost connection)."""
    row = {"key": key, **values, **point.empty_measures()}
    row["error"] = f"{type(exc).__name__}: {exc}".replace("\n", " ").strip()
    return row


def run_serial(study, names, tasks, on_row) -> None:
    """``tasks``: (key, values) pairs."""
    with frozen_heap():
        for key, values in tasks:
            on_row(point.evaluate(study, names, values, key))


def run_dask(study, names, tasks, on_row, workers: int | None = None,
             scheduler: str | None = None) -> tuple[str, float]:
    """Run the tasks on dask.distributed.

    Returns a description of the cluster used and the seconds (wall) it took to start
    it, or to connect to it, before the first point was sent.
    """
    t0 = time.monotonic()
    try:
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise DaskMissing(HOW_TO_GET_DASK) from None
    cluster = None
    if scheduler:
        try:
            client = Client(scheduler, timeout="20s")
        except (OSError, TimeoutError, ValueError) as exc:
            from .spec import SweepUsageError
            raise SweepUsageError(f"--scheduler {scheduler}: cannot reach a dask scheduler "
                                  f"there ({exc})") from None
        where = f"the cluster at {scheduler}"
    else:
        import dask
        n = workers or default_workers()
        config = dask.config.set({**LOCAL_CONFIG,
                                  "distributed.worker.multiprocessing-method": start_method()})
        with config, frozen_heap():
            # no dashboard, and its HTTP server on any free port: on the default 8787,
            # taken by another cluster, dask would warn.  Its logs at CRITICAL only: a
            # worker's last heartbeat racing the close was logged as a CommClosedError
            # traceback after a finished sweep (1 run in 5 here); a point's own failure
            # comes back through its future and is recorded in its row
            cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                   dashboard_address=":0", scheduler_kwargs={"dashboard": False},
                                   silence_logs=logging.CRITICAL)
        client = Client(cluster)
        where = f"a LocalCluster of {n} worker process{'es' if n != 1 else ''}"
    start_s = time.monotonic() - t0
    try:
        shared = client.scatter([(study, names)], broadcast=True)[0]
        futures = {}
        for key, values in tasks:
            fut = client.submit(_evaluate, shared, values, key, key=f"retro-sweep-{key}",
                                pure=False, retries=0)
            futures[fut] = (key, values)
        for fut in as_completed(futures):
            key, values = futures[fut]
            try:
                row = fut.result()
            except Exception as exc:          # the task, not the point, failed
                row = failed_row(key, values, exc)
            on_row(row)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    return where, start_s


def _evaluate(shared, values, key):
    study, names = shared
    return point.evaluate(study, names, values, key)
