"""The independent pieces of ``moorsim run``, as plain functions a Dask worker can run.

Each task takes plain data (the :class:`~moorsim.case.schema.Case`, configurations,
absolute paths) and the outputs of the tasks it needs (the hydrodynamic database),
writes its files into the results folder itself and returns a small summary:

- :func:`statics_task`: statics, equilibrium, restoring curves, damaged lines of one case
  (the base case or a variant);
- :func:`database_task`: the floater's hydrodynamic database (BEM, cached on disk);
- :func:`frequency_task`: the frequency-domain analysis of one case, every sea state;
- :func:`time_domain_run_task`: one coupled run (case x sea state x condition x line
  model x seed); it reuses the files of a run whose input fingerprint matches
  (:mod:`moorsim.analysis.time_domain.fingerprint`) and writes a new run into a
  private folder first, moving the files into place when it is complete, the JSON
  summary last: a worker killed mid-run leaves no file that looks finished, and the
  run done again elsewhere writes the same bytes of data;
- :func:`decay_task`: one free-decay test.
"""
from __future__ import annotations

import json
import logging
import os
import shutil
import time
import uuid
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import xarray as xr

from moorsim.batch.outcome import emit, here
from moorsim.case.schema import Case
from moorsim.case.sea_state import SeaState
from moorsim.case.time_domain_section import Condition, DecaySpec, TimeDomainConfig

__all__ = ["DecayTask", "RunTask", "database_task", "decay_task", "frequency_task", "sea_figures_task",
           "statics_task", "time_domain_run_task"]

LOG = logging.getLogger("moorsim.jobs")

#: seconds of wall time between two simulated-time events of a running task
PROGRESS_INTERVAL_S = 1.0

#: folder (inside a sea state's) where runs are written before they are complete
PARTIAL = ".partial"


# ------------------------------------------------------------------ statics, database, frequency
def statics_task(case: Case, folder: str, label: str) -> tuple[dict, xr.Dataset | None]:
    """Statics of one case into ``folder``: the summary entry and the restoring curves."""
    from moorsim.jobs.statics import run_statics_case

    return run_statics_case(case, Path(folder), label=label)


def database_task(case: Case, base_dir: str | None) -> xr.Dataset:
    """The case's hydrodynamic database (from the BEM cache when computed before), in memory."""
    from moorsim.analysis.frequency_database import case_database

    return case_database(case, base_dir=base_dir, progress=False).load()


def frequency_task(case: Case, folder: str, label: str, base_dir: str | None, db: xr.Dataset,
                   figures: bool) -> dict:
    """The frequency-domain analysis of one case (every sea state) into ``folder``."""
    from moorsim.jobs.frequency import run_frequency_case

    return run_frequency_case(case, folder, label=label, base_dir=base_dir, db=db, figures=figures)


# ------------------------------------------------------------------ time domain
_FLOATERS: dict[str, Any] = {}


def _floater(key: str, db: xr.Dataset, cfg: TimeDomainConfig, hydro: Any):
    """The floater of a database and radiation settings, built once per process (it is not changed by runs)."""
    from moorsim.analysis.time_domain.run import build_floater

    if key not in _FLOATERS:
        if len(_FLOATERS) > 8:
            _FLOATERS.clear()
        _FLOATERS[key] = build_floater(db, cfg, hydro)
    return _FLOATERS[key]


def floater_key(db_key: str, cfg: TimeDomainConfig, hydro: Any) -> str:
    """What the floater depends on besides the database: radiation model and damping."""
    fields = ("radiation", "kernel_duration", "state_space_tol", "linear_damping", "quadratic_damping")
    damping = None if hydro is None else (hydro.linear_damping_matrix().tolist(),
                                          hydro.quadratic_damping_matrix().tolist())
    return json.dumps([db_key, [getattr(cfg, f) for f in fields], damping], default=str)


class _Progress:
    """Simulated time of a running task, sent to the driver at most every :data:`PROGRESS_INTERVAL_S`."""

    def __init__(self, key: str) -> None:
        self.key = key
        self.last = 0.0

    def __call__(self, label: str, t: float, duration: float) -> None:
        now = time.monotonic()
        if now - self.last >= PROGRESS_INTERVAL_S:
            self.last = now
            emit({"kind": "time", "key": self.key, "t": float(t), "duration": float(duration)})


@dataclass
class RunTask:
    """One coupled time-domain run.

    Attributes
    ----------
    key : str
        The task's key (progress events carry it).
    case : Case
        As the time domain runs it (external load removed when the configuration says so).
    config : TimeDomainConfig
        With the run's single line model.
    sea : SeaState
    condition : Condition
    seed : int
    label : str
        File stem: ``<condition>_seed<n>`` or ``<condition>_<model>_seed<n>``.
    folder : str
        The sea state's folder (absolute).
    floater_key : str
        See :func:`floater_key`.
    """

    key: str
    case: Case
    config: TimeDomainConfig
    sea: SeaState
    condition: Condition
    seed: int
    label: str
    folder: str
    floater_key: str

    @property
    def file(self) -> Path:
        return Path(self.folder) / f"{self.label}.nc"


def _reusable(file: Path, fingerprint: str) -> dict | None:
    """The saved entry of a finished run with the same inputs, else None."""
    js = file.with_suffix(".json")
    if not (file.exists() and js.exists()):
        return None
    try:
        old = json.loads(js.read_text())
    except ValueError:
        old = {}
    if old.get("input_fingerprint") == fingerprint:
        return old
    LOG.warning("time domain %s: the inputs or moorsim changed since %s was written; running it again",
                file.stem, file.name)
    return None


def time_domain_run_task(task: RunTask, db: xr.Dataset, intact: dict | None = None) -> dict:
    """Run (or reuse) one coupled run; returns its entry (as in ``<run>.json``).

    The entry is that of :func:`moorsim.analysis.time_domain.run.run_time_domain`'s runs,
    plus ``radiation`` (kernel truncation and state-space fit of the floater it used).
    ``intact``: the entry of the intact run of the same seed and line model, for a
    transient condition that breaks its line at the intact maximum (``break_at``).
    """
    from moorsim.analysis.time_domain.break_time import resolve_break_time
    from moorsim.analysis.time_domain.fingerprint import run_fingerprint
    from moorsim.analysis.time_domain.run import _one_run, _radiation_info
    from moorsim.analysis.time_domain.sea_environment import sea_state_environment

    cfg = task.config
    cond = resolve_break_time(task.condition, [intact] if intact else [], cfg.lines, task.seed,
                              max(cfg.discard, cfg.ramp))
    env = sea_state_environment(task.case, task.sea, cfg.duration)
    final = task.file
    old = _reusable(final, run_fingerprint(task.case, cfg, env, db, cond, task.seed))
    if old is not None:
        return old
    floater = _floater(task.floater_key, db, cfg, task.case.hydro)
    attempt = Path(task.folder) / PARTIAL / f"{task.label}.{here().replace(':', '.')}.{uuid.uuid4().hex[:8]}"
    try:
        entry = _one_run(task.case, cfg, floater, env, db, cond, task.seed, task.label, attempt,
                         _Progress(task.key), False, {})
        entry["radiation"] = _radiation_info(floater, cfg)
        entry["file"] = str(final)
        for suffix in (".nc", "_statistics.nc", "_fairleads.csv"):
            os.replace(attempt / f"{task.label}{suffix}", final.with_name(f"{task.label}{suffix}"))
        tmp = attempt / "entry.json"
        tmp.write_text(json.dumps(entry, indent=1))
        os.replace(tmp, final.with_suffix(".json"))  # last: a run is finished when its JSON is there
    finally:
        shutil.rmtree(attempt, ignore_errors=True)
    return entry


@dataclass
class DecayTask:
    """One free-decay test of a case (no environment)."""

    key: str
    case: Case
    config: TimeDomainConfig
    spec: DecaySpec
    floater_key: str


def decay_task(task: DecayTask, db: xr.Dataset) -> dict:
    """Run one free decay; returns ``dof, offset, period_s, damping_ratio, ...``."""
    from moorsim.analysis.time_domain.run import run_decay

    floater = _floater(task.floater_key, db, task.config, task.case.hydro)
    return run_decay(task.case, task.config, floater, db, task.spec, hook=_Progress(task.key))


# ------------------------------------------------------------------ figures of a sea state
def sea_figures_task(case_name: str, folder: str, discard: float, sea: str, allowable: float | None,
                     **deps: Any) -> dict:
    """The figures of a sea state from its runs' and decays' outcomes (``run_NNNNN``,
    ``decay_NNNNN``, in order; failed ones are left out), as ``{"figures": [...]}``, or with
    ``figures_error`` if drawing failed: the runs are on disk, the task does not fail for it."""
    from moorsim.jobs.sea_figures import sea_figures_entry

    def ok(prefix: str) -> list[dict]:
        return [o.value for k, o in sorted(deps.items()) if k.startswith(prefix) and o.ok]

    return sea_figures_entry(case_name, ok("run_"), ok("decay_"), Path(folder), discard, sea, allowable)
