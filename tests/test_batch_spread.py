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

from moorsim.batch.cluster import DaskExecutor, TaskSpec, _needing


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


def test_needing_follows_dependencies_through_other_tasks():
    tasks = [TaskSpec("database:a", _database, kind="database"), TaskSpec("statics:base", _database),
             TaskSpec("run:1", _run, (1,), deps={"db": "database:a"}),
             TaskSpec("after:1", _run, (2,), deps={"db": "run:1"}),
             TaskSpec("other", _run, (3,), deps={"db": "statics:base"})]
    assert _needing(tasks, {"database:a"}) == {"run:1", "after:1"}


@pytest.mark.slow
def test_runs_needing_the_database_use_both_workers():
    from distributed import Client, LocalCluster

    with dask.config.set({"distributed.scheduler.work-stealing": False}):
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
                Client(cluster) as client:
            tasks = [TaskSpec("database:a", _database, kind="database")]
            tasks += [TaskSpec(f"run:{i}", _run, (i,), deps={"db": "database:a"}, kind="run") for i in range(8)]
            out = DaskExecutor(client, "test").run(tasks, _Quiet())
    assert all(o.ok for o in out.values()), [o.error for o in out.values() if not o.ok]
    pids = {out[f"run:{i}"].value for i in range(8)}
    assert len(pids) == 2, pids
