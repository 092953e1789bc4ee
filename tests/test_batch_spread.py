"""Tasks that need a database are spread over the workers, not queued where it was made.

Dask places a task on a worker that holds its inputs. A batch's runs all take the case's
hydrodynamic database, so they would all queue on the worker that computed it and reach the
others only by work stealing (on 8 semi runs, 2 workers: the last run idled about 2 s). The
executor copies the database to every worker before it submits the tasks that need it. The
test turns work stealing off, so that only that copy can bring the tasks to the second worker:
with it, both workers run the dependents.
"""
from __future__ import annotations

import os
import time

import dask
import pytest

from moorsim.batch.cluster import LOCAL_SCHEDULER_CONFIG, DaskExecutor, TaskSpec


def _database() -> bytes:
    return b"x" * 200_000  # large enough for Dask to prefer the worker that holds it


def _run(i: int, db: bytes) -> int:
    time.sleep(0.3)
    return os.getpid()


class _Quiet:
    def event(self, event: dict) -> None:
        pass

    def done(self, outcome) -> None:
        pass


@pytest.mark.slow
def test_runs_needing_the_database_use_both_workers():
    """With the scheduler configuration of moorsim's local cluster (its active memory manager off:
    on, it dropped the copy within 2-4 s, and under load every run went to one worker)."""
    from distributed import Client, LocalCluster

    with dask.config.set({"distributed.scheduler.work-stealing": False, **LOCAL_SCHEDULER_CONFIG}):
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
                Client(cluster) as client:
            tasks = [TaskSpec("database:a", _database, kind="database")]
            tasks += [TaskSpec(f"run:{i}", _run, (i,), deps={"db": "database:a"}, kind="run") for i in range(8)]
            out = DaskExecutor(client, "test").run(tasks, _Quiet())
    assert all(o.ok for o in out.values()), [o.error for o in out.values() if not o.ok]
    pids = {out[f"run:{i}"].value for i in range(8)}
    assert len(pids) == 2, pids


def _started(name: str, db: bytes) -> tuple[str, float]:
    t = time.time()
    time.sleep(0.2)
    return name, t


def _on_workers(n: int, tasks: list) -> dict:
    """Run ``tasks`` on a local cluster of ``n`` single-threaded workers (threads of this process)."""
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=n, threads_per_worker=1, processes=False, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        out = DaskExecutor(client, "test").run(tasks, _Quiet())
    assert all(o.ok for o in out.values()), [o.error for o in out.values() if not o.ok]
    return out


def _quick(name: str, db: bytes = b"") -> tuple[str, float]:
    return name, time.time()


def test_one_worker_takes_the_costliest_ready_task_each_after_its_needs():
    tasks = [TaskSpec("statics:base", _quick, ("statics",), kind="statics", weight=200.0),
             TaskSpec("frequency:base", _quick, ("frequency",), deps={"db": "statics:base"}, kind="frequency",
                      weight=2000.0),
             TaskSpec("run:qs", _quick, ("run:qs",), kind="run", weight=1e5),
             TaskSpec("run:dyn", _quick, ("run:dyn",), kind="run", weight=2e6),
             TaskSpec("after:dyn", _quick, ("after:dyn",), deps={"db": "run:dyn"}, kind="run", weight=3e6),
             TaskSpec("database:a", _quick, ("database:a",), kind="database", weight=2000.0)]
    out = _on_workers(1, tasks)
    order = [k for k in sorted(out, key=lambda k: out[k].value[1])]
    assert order == ["database:a", "run:dyn", "after:dyn", "run:qs", "statics:base", "frequency:base"]
    # ties keep the plan's order
    same = [TaskSpec(f"run:{i}", _quick, (f"run:{i}",), kind="run", weight=5.0) for i in range(5)]
    out = _on_workers(1, same)
    assert sorted(out, key=lambda k: out[k].value[1]) == [f"run:{i}" for i in range(5)]


def test_the_longest_task_that_needs_the_database_starts_first():
    """One worker: the plan lists the frequency domain (light) before a long run; the run starts first.

    Submitted in plan order, the idle worker took whatever arrived first (the FPSO's frequency
    domain and a quasi-static run while its dynamic runs waited).
    """
    out = _on_workers(1, [TaskSpec("database:a", _database, kind="database", weight=2000.0),
                          TaskSpec("frequency:base", _started, ("frequency",), deps={"db": "database:a"},
                                   kind="frequency", weight=2000.0),
                          TaskSpec("run:qs", _started, ("qs",), deps={"db": "database:a"}, kind="run", weight=1e5),
                          TaskSpec("run:dyn", _started, ("dyn",), deps={"db": "database:a"}, kind="run",
                                   weight=2e6)])
    starts = sorted((out[k].value[1], out[k].value[0]) for k in ("frequency:base", "run:qs", "run:dyn"))
    assert [name for _, name in starts] == ["dyn", "qs", "frequency"]


def _slow_database() -> bytes:
    time.sleep(4.0)  # longer than QUICK_DATABASE_S: a BEM being computed
    return b"x"


def _cached_database() -> bytes:
    time.sleep(0.5)  # shorter than QUICK_DATABASE_S: read from the cache
    return b"x"


def _statics(name: str) -> tuple[str, float]:
    return _started(name, b"")


def test_statics_wait_for_the_runs_unless_a_database_is_being_computed():
    """Two workers. A cached database: the long run starts before the statics (which no task
    needs), though a worker is free while the database loads. A database that takes longer than
    QUICK_DATABASE_S: the statics run on the other worker meanwhile."""
    from moorsim.batch.cluster import QUICK_DATABASE_S

    assert QUICK_DATABASE_S < 4.0
    t0 = time.time()
    out = _on_workers(2, [TaskSpec("statics:base", _statics, ("statics",), kind="statics", weight=200.0),
                          TaskSpec("database:a", _cached_database, kind="database", weight=2000.0),
                          TaskSpec("run:dyn", _started, ("dyn",), deps={"db": "database:a"}, kind="run",
                                   weight=2e6)])
    # the free worker waited for the database (0.5 s) instead of taking the statics at once
    assert out["statics:base"].value[1] - t0 >= 0.5
    t0 = time.time()
    out = _on_workers(2, [TaskSpec("statics:base", _statics, ("statics",), kind="statics", weight=200.0),
                          TaskSpec("database:a", _slow_database, kind="database", weight=2000.0),
                          TaskSpec("run:dyn", _started, ("dyn",), deps={"db": "database:a"}, kind="run",
                                   weight=2e6)])
    assert out["statics:base"].value[1] - t0 < 4.0 <= out["run:dyn"].value[1] - t0


def _sleep_for(name: str, seconds: float, db: bytes) -> tuple[str, float]:
    t = time.time()
    time.sleep(seconds)
    return name, t


def test_two_workers_start_the_tasks_longest_first_as_they_free():
    """Each task starts when a worker frees, the costliest ready one first (list scheduling).

    Submitted all at once, Dask placed the tasks with inputs on a worker as they arrived and
    the FPSO's frequency domain waited behind a 65 s run while the other worker ran the
    statics and the quasi-static runs.
    """
    cost = {"a": 1.6, "b": 0.5, "c": 0.4, "d": 0.3, "e": 0.2}
    tasks = [TaskSpec("database:a", _database, kind="database", weight=2000.0)]
    # plan order is the reverse of the cost order
    tasks += [TaskSpec(f"run:{k}", _sleep_for, (k, cost[k]), deps={"db": "database:a"}, kind="run",
                       weight=1e5 * cost[k]) for k in "edcba"]
    out = _on_workers(2, tasks)
    starts = {k: out[f"run:{k}"].value[1] for k in cost}
    # a and b first, one on each worker; then c, d, e on b's worker as it frees, none waiting for a
    assert max(starts["a"], starts["b"]) < starts["c"] < starts["d"] < starts["e"] < starts["a"] + cost["a"]


@pytest.mark.slow
def test_the_copy_outlives_the_active_memory_manager():
    """The database copied to both workers is still on both 4.5 s later (two ticks of Dask's active
    memory manager, which would drop it), so the runs placed late in a batch find it anywhere."""
    from distributed import Client, LocalCluster

    with dask.config.set(LOCAL_SCHEDULER_CONFIG):
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
                Client(cluster) as client:
            fut = client.submit(_database)
            DaskExecutor(client, "test")._spread([fut])
            assert len(client.who_has([fut])[fut.key]) == 2
            time.sleep(4.5)
            assert len(client.who_has([fut])[fut.key]) == 2
