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

import heapq
import logging
import os
import threading
import time
import uuid
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any, Callable, Iterator, Protocol

from moorsim.errors import MoorsimError

from .outcome import SINGLE_THREAD_ENV, TOPIC, Outcome, call, set_local_sink

__all__ = ["DaskExecutor", "Executor", "SerialExecutor", "TaskSpec", "default_workers", "open_executor", "wait_closed"]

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
        ``statics``, ``database``, ``frequency``, ``run``, ``decay``, ``figures``.
    weight : float
        Expected cost, relative (the ETA and the scheduling order use it).
    raw_deps : bool
        Give the task its dependencies' outcomes as they are, failed ones included, instead of
        their values (:func:`~moorsim.batch.outcome.call`).
    """

    key: str
    fn: Callable[..., Any]
    args: tuple = ()
    kwargs: dict = field(default_factory=dict)
    deps: dict[str, str] = field(default_factory=dict)
    label: str = ""
    kind: str = ""
    weight: float = 1.0
    raw_deps: bool = False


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
                res = call(t.key, t.fn, t.args, kwargs, t.raw_deps)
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

    def slots(self) -> int:
        """Tasks the cluster can run at once: its worker threads (at least 1)."""
        workers = self.client.scheduler_info(n_workers=-1).get("workers", {})
        return max(1, sum(int(w.get("nthreads", 1)) for w in workers.values()))

    def run(self, tasks: list[TaskSpec], monitor: Monitor) -> dict[str, Outcome]:
        """Run ``tasks``, longest first, one per free worker thread.

        Dask decides the worker of a task with inputs when the task arrives, by estimates of
        the workers' queues that know nothing of moorsim's task costs (every task is the same
        function), and gives a task without inputs to whichever worker frees first. Submitted
        all at once, the FPSO's 14 s frequency domain queued behind a 65 s run while the other
        worker took the 3 s statics. So the executor keeps no more tasks on the cluster than it
        has threads and, each time one finishes, submits the costliest task whose inputs are
        done (highest :func:`_priority`, ties in plan order): longest-processing-time-first
        list scheduling, whose makespan for independent tasks is within 4/3 of the best
        (Graham 1969). A worker that joins or dies changes the count.
        """
        from distributed import wait

        batch = uuid.uuid4().hex[:10]  # keys unique on a cluster shared by several users and batches
        futures: dict[str, Any] = {}
        by_future: dict[str, str] = {}
        out: dict[str, Outcome] = {}
        self.client.subscribe_topic(TOPIC, lambda ev: monitor.event(ev[1] if isinstance(ev, tuple) else ev))
        # ready tasks (inputs done) by cost, ties in plan order
        rank = {t.key: (-_priority(t), i) for i, t in enumerate(tasks)}
        spec = {t.key: t for t in tasks}
        waiting = {t.key: len(set(t.deps.values())) for t in tasks}
        users: dict[str, list[str]] = {}
        for t in tasks:
            for d in set(t.deps.values()):
                users.setdefault(d, []).append(t.key)
        ready = [(rank[k], k) for k, n in waiting.items() if n == 0]
        heapq.heapify(ready)
        pending = set(spec)
        running: set = set()
        shared = [t.key for t in tasks if t.kind == "database"]
        start = time.monotonic()

        def submit(t: TaskSpec) -> None:
            kwargs = dict(t.kwargs)
            kwargs.update({name: futures[dep] for name, dep in t.deps.items()})
            fut = self.client.submit(call, t.key, t.fn, t.args, kwargs, t.raw_deps,
                                     key=f"moorsim-{batch}-{t.key}", pure=False, priority=_priority(t))
            futures[t.key] = fut
            by_future[fut.key] = t.key
            pending.discard(t.key)
            running.add(fut)

        def hold_back() -> float:
            """Seconds the tasks that need no database wait for one being read (0: none).

            Taken now, a free worker would run the statics while the database loads from the
            cache (0.4 s), and the longest runs would start after them (the FPSO: a 56 s run
            3.7 s late, on the critical path); a database being computed (a BEM, minutes)
            lets them use the wait.
            """
            if all(k in out for k in shared):  # none, or all read
                return 0.0
            return max(0.0, QUICK_DATABASE_S - (time.monotonic() - start))

        def fill() -> None:
            free = self.slots() - len(running)
            wait_db = hold_back() > 0.0
            while free > 0 and ready:
                if wait_db and spec[ready[0][1]].kind != "database":  # databases come first
                    break
                submit(spec[heapq.heappop(ready)[1]])
                free -= 1

        def finished_task(key: str) -> None:
            for u in users.get(key, ()):
                waiting[u] -= 1
                if waiting[u] == 0:
                    heapq.heappush(ready, (rank[u], u))

        try:
            while pending or running:
                fill()
                if not running:  # nothing can start (a cycle, which Plan refuses): record what is left
                    for key in list(pending):
                        out[key] = Outcome(key, False, None, error="never became ready to run")
                        monitor.done(out[key])
                    break
                timeout = hold_back() or None
                try:
                    finished = wait(list(running), timeout=timeout, return_when="FIRST_COMPLETED").done
                except TimeoutError:  # the database took longer: the other tasks go ahead
                    continue
                for fut in finished:
                    running.discard(fut)
                    key = by_future[fut.key]
                    try:
                        res = fut.result() if fut.status == "finished" else fut.exception()
                    except (KeyboardInterrupt, SystemExit):
                        raise
                    except BaseException as exc:  # cancelled (a BaseException): exception() raises it
                        res = exc
                    if not isinstance(res, Outcome):  # the cluster lost it (KilledWorker, cancelled)
                        res = Outcome(key, False, None, error=f"{type(res).__name__}: {res} (the worker running "
                                                               "it died each time it was tried)")
                    out[key] = res
                    monitor.done(res)
                    finished_task(key)
                    if key in shared and res.ok:
                        # on every worker before the tasks that need it are placed: Dask puts a task
                        # where its inputs are, so every run would queue on the worker that made it
                        # (8 semi runs on 2 workers: the last one idled about 2 s for work stealing)
                        self._spread([fut])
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


#: a database that is ready within this many seconds (s) was read from the cache, not computed
QUICK_DATABASE_S = 3.0

#: Dask configuration of the local cluster's scheduler. Its active memory manager is off: by
#: default it drops, every 2 s, each replica that no waiting task needs (``ReduceReplicas``),
#: and so undid :meth:`DaskExecutor._spread` 2-4 s after the copy (measured: 2 holders right
#: after ``replicate``, 1 four seconds later). A run submitted after that could go only to the
#: worker that made the database, and with work stealing off every run of a batch did
#: (``tests/test_batch_spread.py``, seen under load in CI). A batch holds few and small shared
#: results (databases of a few MB), so keeping every copy costs nothing.
LOCAL_SCHEDULER_CONFIG = {"distributed.scheduler.active-memory-manager.start": False}


def _priority(t: TaskSpec) -> int:
    """Dask priority (higher first): databases (everything waits on them), then the costliest tasks."""
    return 10**9 if t.kind == "database" else int(min(t.weight, 10**8))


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
    import dask

    with dask.config.set(LOCAL_SCHEDULER_CONFIG):  # read when the scheduler starts, in this process
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, env=env, dashboard_address=None,
                               silence_logs=logging.ERROR)
    client = Client(cluster)
    try:
        yield DaskExecutor(client, f"local Dask cluster, {n} worker processes x 1 thread")
    finally:
        # The workers are done: they shut down (about 1.5 s for two) while the driver
        # post-processes. :func:`wait_closed` waits for it.
        closer = threading.Thread(target=_close_cluster, args=(client, cluster), name="moorsim-cluster-close")
        with _CLOSING_LOCK:
            _CLOSING.append(closer)
        closer.start()


_CLOSING: list[threading.Thread] = []
_CLOSING_LOCK = threading.Lock()


def _close_cluster(client: Any, cluster: Any) -> None:
    try:
        client.close()
    finally:
        cluster.close()


def wait_closed(timeout: float | None = 60.0) -> None:
    """Wait until every local cluster opened by :func:`open_executor` has shut down."""
    with _CLOSING_LOCK:
        pending = list(_CLOSING)
    for th in pending:
        th.join(timeout)
    with _CLOSING_LOCK:
        _CLOSING[:] = [th for th in _CLOSING if th.is_alive()]
