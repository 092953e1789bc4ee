"""The task graph of one ``moorsim run``: a list of tasks, each after the ones it needs.

``moorsim run CASE`` plans every independent piece before running any
(:func:`moorsim.jobs.run.run_case`):

============  ======================================================  ==========
kind          one task per                                            needs
============  ======================================================  ==========
statics       case (the base case, each variant)                      --
database      distinct hydrodynamic database (variants that leave     --
              the hull and the mass alone share the base case's)
frequency     case with a frequency analysis (all its sea states)     database
run           case x sea state (or load case) x condition x line      database
              model x seed of the time domain
decay         case x free-decay test                                  database
============  ======================================================  ==========

Post-processing (tables, comparisons, figures over several runs, the gathered
load-case dataset, paper tables) runs once, after all of them, from the results folder.
"""
from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from moorsim.batch.cluster import TaskSpec
from moorsim.case.schema import Case
from moorsim.jobs.tasks import database_task

__all__ = ["Plan", "database_key"]


def database_key(case: Case, base_dir: str | Path | None) -> str:
    """What the hydrodynamic database of ``case`` depends on, hashed: hull, body mass properties, water.

    The body's mean external load and its initial horizontal pose do not change the
    database (the time domain may drop the one, a weathervaning load case turns the
    other), so they are left out: the base case, the load cases and the variants that
    change lines only share one database.
    """
    data = case.to_dict()
    body = dict(data.get("body") or {})
    body.pop("external_load", None)
    # the mesh is in body axes with its waterline at the origin: of the initial pose only the heave matters
    body["initial_position"] = {"heave": (body.get("initial_position") or {}).get("heave", 0.0)}
    src = {"hydro": data.get("hydro"), "body": body, "water": data.get("water"),
           "base_dir": None if base_dir is None else str(Path(base_dir).resolve())}
    return hashlib.sha256(json.dumps(src, sort_keys=True, default=str).encode()).hexdigest()[:16]


@dataclass
class Plan:
    """Tasks of a batch in dependency order, databases shared by key.

    Attributes
    ----------
    tasks : list of TaskSpec
    base_dir : str or None
        Folder of the case file (relative paths of the hydro section start there).
    """

    base_dir: str | None = None
    tasks: list[TaskSpec] = field(default_factory=list)
    _keys: set[str] = field(default_factory=set)

    def add(self, spec: TaskSpec) -> str:
        """Add a task (its dependencies must be in the plan already); returns its key."""
        if spec.key in self._keys:
            raise ValueError(f"task {spec.key!r} planned twice")
        missing = [d for d in spec.deps.values() if d not in self._keys]
        if missing:
            raise ValueError(f"task {spec.key!r} needs {missing}, not planned before it")
        self._keys.add(spec.key)
        self.tasks.append(spec)
        return spec.key

    def database(self, case: Case, label: str) -> str:
        """The key of the database task of ``case`` (planned on first request)."""
        key = f"database:{database_key(case, self.base_dir)}"
        if key not in self._keys:
            self.add(TaskSpec(key, database_task, (case, self.base_dir), label=f"{label}: hydrodynamic database",
                              kind="database", weight=weight("database")))
        return key

    def __len__(self) -> int:
        return len(self.tasks)

    def parallel_width(self) -> int:
        """How many tasks could usefully run at once (statics alone do not pay for a cluster)."""
        heavy = sum(1 for t in self.tasks if t.kind in ("run", "decay", "frequency"))
        return heavy if heavy > 1 else 1


#: expected cost of the frequency domain per sea state, and of its figures, in :func:`weight`'s units: a
#: quasi-static run costs about 2e4 units a second (the FPSO's, 54 000 steps x 12 lines: 1.2e5 for 6 s);
#: the FPSO's frequency domain took 7.5 s in process for its two sea states, 5 s of it figures
FREQUENCY_SEA_STATE, FREQUENCY_FIGURES = 2.5e4, 1.0e5


def weight(kind: str, steps: float = 0.0, dynamic: bool = False, n_lines: int = 1, figures: bool = False) -> float:
    """Expected relative cost of a task (for the ETA and the order): about one unit per body step.

    For ``frequency``, ``steps`` is its number of sea states (default 1) and ``figures`` whether
    it draws them. The order is longest first, so the units only need to rank tasks of
    different kinds roughly right.
    """
    if kind in ("run", "decay"):
        return max(1.0, steps) * (1.0 + (3.0 * n_lines if dynamic else 0.1 * n_lines))
    if kind == "frequency":
        return FREQUENCY_SEA_STATE * max(1.0, steps) + (FREQUENCY_FIGURES if figures else 0.0)
    # figures of a sea state: about 2 s (a time series and a box plot), below every run
    return {"statics": 200.0, "database": 2000.0, "figures": 4.0e4}.get(kind, 100.0)


def outcome_value(outcomes: dict[str, Any], key: str) -> Any:
    """The value of task ``key`` (None if it failed or did not run)."""
    out = outcomes.get(key)
    return out.value if out is not None and out.ok else None
