"""Where the tasks run: in process, one after another, or on a Dask cluster.

:func:`open_executor` picks it from ``moorsim run``'s options:

- ``--workers 1`` (or a batch with a single task): :class:`SerialExecutor`, in process,
  no Dask;
- default, ``--workers N``: a ``distributed.LocalCluster`` of N single-threaded worker
  processes (default one per core), numba/OpenMP/BLAS on one thread each
  (:data:`~moorsim.batch.outcome.SINGLE_THREAD_ENV`) so they do not oversubscribe;
- ``--scheduler ADDRESS``: a running cluster (``dask scheduler`` + ``dask worker``, or
  Slurm/PBS through dask-jobqueue). Its workers need moorsim installed and the
  results folder on a file system they share with the driver.

Both executors take the same :class:`TaskSpec` list (in an order where every task comes
after the tasks it needs) and return one :class:`~moorsim.batch.outcome.Outcome` per task.
On Dask, a worker that dies (killed, out of memory) loses nothing: the scheduler runs its
tasks again on the others; a task that kills three workers is recorded as failed.
"""
from __future__ import annotations

import logging
import os
import uuid
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any, Callable, Iterator, Protocol

from moorsim.errors import MoorsimError

from .outcome import SINGLE_THREAD_ENV, TOPIC, Outcome, call, set_local_sink

__all__ = ["DaskExecutor", "Executor", "SerialExecutor", "TaskSpec", "default_workers", "open_executor"]

LOG = logging.getLogger("moorsim.batch")


@dataclass
class TaskSpec:
    """One task of a batch.

    Attributes
    ----------
    key : str
        Unique in the batch (``kind:...``).
    fn : callable
        A module-level function (shipped to a worker by reference).
    args : tuple
    kwargs : dict
    deps : dict of str to str
        Keyword argument -> key of the task whose value it receives.
    label : str
        What the progress display and the log call it.
    kind : str
        ``statics``, ``database``, ``frequency``, ``run``, ``decay``.
    weight : float
        Expected cost, relative (the ETA and the scheduling order use it).
    """

    key: str
    fn: Callable[..., Any]
    args: tuple = ()
    kwargs: dict = field(default_factory=dict)
    deps: dict[str, str] = field(default_factory=dict)
    label: str = ""
    kind: str = ""
    weight: float = 1.0


class Monitor(Protocol):  # what the executors report to (moorsim.batch.monitor.Monitor)
    def event(self, event: dict) -> None: ...
    def done(self, outcome: Outcome) -> None: ...


class Executor(Protocol):
    workers: int
    description: str

    def run(self, tasks: list[TaskSpec], monitor: Monitor) -> dict[str, Outcome]: ...


def default_workers() -> int:
    """One worker per core this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


class SerialExecutor:
    """Every task in process, in the given order (``--workers 1``)."""

    workers = 1
    description = "in process, serially"

    def run(self, tasks: list[TaskSpec], monitor: Monitor) -> dict[str, Outcome]:
        out: dict[str, Outcome] = {}
        set_local_sink(monitor.event)
        try:
            for t in tasks:
                kwargs = dict(t.kwargs)
                kwargs.update({name: out[dep] for name, dep in t.deps.items()})
                res = call(t.key, t.fn, t.args, kwargs)
                out[t.key] = res
                monitor.done(res)
        finally:
            set_local_sink(None)
        return out


class DaskExecutor:
    """Every task on a Dask cluster (``distributed.Client``)."""

    def __init__(self, client: Any, description: str) -> None:
        self.client = client
        self.description = description

    @property
    def workers(self) -> int:
        return max(1, len(self.client.scheduler_info(n_workers=-1).get("workers", {})))

    def run(self, tasks: list[TaskSpec], monitor: Monitor) -> dict[str, Outcome]:
        from distributed import as_completed

        batch = uuid.uuid4().hex[:10]  # keys unique on a cluster shared by several users and batches
        futures: dict[str, Any] = {}
        by_future: dict[str, str] = {}
        self.client.subscribe_topic(TOPIC, lambda ev: monitor.event(ev[1] if isinstance(ev, tuple) else ev))

        def submit(t: TaskSpec) -> None:
            kwargs = dict(t.kwargs)
            kwargs.update({name: futures[dep] for name, dep in t.deps.items()})
            # databases first (everything waits on them), then the longest tasks first
            priority = 10**9 if t.kind == "database" else int(min(t.weight, 10**8))
            fut = self.client.submit(call, t.key, t.fn, t.args, kwargs, key=f"moorsim-{batch}-{t.key}",
                                     pure=False, priority=priority)
            futures[t.key] = fut
            by_future[fut.key] = t.key

        try:
            # The tasks that need a database are submitted once it is on every worker: Dask
            # places a task where its inputs are, so with the database on the one worker that
            # made it every run would queue there and reach the others only by work stealing
            # (8 semi runs on 2 workers: the last one idled about 2 s for it).
            later = _needing(tasks, {t.key for t in tasks if t.kind == "database"})
            for t in tasks:
                if t.key not in later:
                    submit(t)
            if later:
                self._spread([futures[t.key] for t in tasks if t.kind == "database"])
                for t in tasks:
                    if t.key in later:
                        submit(t)
            out: dict[str, Outcome] = {}
            for fut, res in as_completed(list(futures.values()), with_results=True, raise_errors=False):
                key = by_future[fut.key]
                if not isinstance(res, Outcome):  # the cluster lost it (KilledWorker, cancelled)
                    res = Outcome(key, False, None, error=f"{type(res).__name__}: {res} (the worker running it "
                                                           "died each time it was tried)")
                out[key] = res
                monitor.done(res)
            return out
        finally:
            try:
                self.client.unsubscribe_topic(TOPIC)
            except Exception:  # the client may be closing
                pass

    def _spread(self, shared: list) -> None:
        """Wait for ``shared`` and copy it to every worker (a failed copy only costs balance)."""
        from distributed import wait

        wait(shared)
        try:
            self.client.replicate(shared)
        except Exception as exc:  # a worker gone meanwhile: its tasks are placed elsewhere anyway
            LOG.debug("database not copied to every worker: %s", exc)


def _needing(tasks: list[TaskSpec], keys: set[str]) -> set[str]:
    """The tasks that need one of ``keys``, directly or through another task (tasks in order)."""
    out: set[str] = set()
    for t in tasks:
        if any(dep in keys or dep in out for dep in t.deps.values()):
            out.add(t.key)
    return out


@contextmanager
def open_executor(workers: int | None = None, scheduler: str | None = None, n_tasks: int | None = None
                  ) -> Iterator[Executor]:
    """The executor of ``moorsim run`` (see the module docstring).

    Parameters
    ----------
    workers : int, optional
        Worker processes of a local cluster (default: one per core); 1 runs in process.
    scheduler : str, optional
        Address of a running Dask scheduler (``tcp://host:8786``); ``workers`` is then ignored.
    n_tasks : int, optional
        Tasks that can run at once: no more local workers are started than that, and one
        task runs in process.
    """
    if workers is not None and workers < 1:
        raise MoorsimError(f"--workers {workers}: expected 1 or more worker processes")
    if scheduler:
        try:
            from distributed import Client

            client = Client(scheduler, timeout="30s")
        except OSError as exc:
            raise MoorsimError(f"--scheduler {scheduler}: cannot reach a Dask scheduler there ({exc})") from None
        try:
            yield DaskExecutor(client, f"Dask scheduler {scheduler}")
        finally:
            client.close()
        return
    n = default_workers() if workers is None else int(workers)
    if n_tasks is not None:
        n = min(n, max(1, n_tasks))
    if n <= 1:
        yield SerialExecutor()
        return
    from distributed import Client, LocalCluster

    env = dict(SINGLE_THREAD_ENV)
    for var in ("PYTHONPATH", "MOORSIM_CACHE_DIR"):  # the workers import the same moorsim, share the cache
        if var in os.environ:
            env[var] = os.environ[var]
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, env=env, dashboard_address=None,
                           silence_logs=logging.ERROR)
    client = Client(cluster)
    try:
        yield DaskExecutor(client, f"local Dask cluster, {n} worker processes x 1 thread")
    finally:
        client.close()
        cluster.close()
