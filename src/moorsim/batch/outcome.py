"""What a task sends back: its value or its error, the warnings it raised, where and how long it ran.

:func:`call` wraps every task, on a Dask worker or in process. It never raises for an
error of the task itself: the error is recorded in the :class:`Outcome` (so one failed
run never stops the batch) and the others go on. Tasks given another task's outcome
as an argument receive its value, or fail at once, naming the task they needed.

Warnings are collected per task instead of printed: the log records of ``moorsim``
and ``capytaine`` and Python warnings raised while the task runs go into the outcome,
and the driver shows each distinct one once, with its count
(:mod:`moorsim.batch.monitor`). Worker processes run single-threaded numba and BLAS
(:data:`SINGLE_THREAD_ENV`): one worker per core, no oversubscription.
"""
from __future__ import annotations

import logging
import os
import socket
import threading
import time
import traceback
import warnings
from dataclasses import dataclass, field
from typing import Any, Callable

__all__ = ["CAPTURED_LOGGERS", "Outcome", "SINGLE_THREAD_ENV", "call", "capture_logs", "emit", "set_local_sink"]

#: environment of a worker process: one thread for numba, OpenMP and the BLAS libraries
SINGLE_THREAD_ENV = {"NUMBA_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1",
                     "OPENBLAS_NUM_THREADS": "1", "VECLIB_MAXIMUM_THREADS": "1", "NUMEXPR_NUM_THREADS": "1"}

#: loggers whose records a task collects (and keeps off the console)
CAPTURED_LOGGERS = ("moorsim", "capytaine")

#: loggers the driver also sends to ``moorsim.log`` only (a local cluster's nannies and scheduler
#: live in the driver: worker restarts are logged there)
DRIVER_LOGGERS = ("distributed",)

#: dask event topic of task events (start, simulated time)
TOPIC = "moorsim-batch"


@dataclass
class Outcome:
    """The result of one task.

    Attributes
    ----------
    key : str
    ok : bool
    value : Any
        The task's return value (``None`` when it failed).
    error : str
        One-line error message (empty when ok).
    traceback : str
        The full traceback, for ``moorsim.log``.
    records : list of dict
        Log records and Python warnings raised while it ran: ``level``, ``logger``,
        ``template`` (the message before its arguments: what makes two warnings the same),
        ``message`` (the first one), ``count`` (how many times the task raised it).
    wall_time_s : float
    worker : str
        ``host:pid`` of the process that ran it.
    """

    key: str
    ok: bool
    value: Any = None
    error: str = ""
    traceback: str = ""
    records: list[dict] = field(default_factory=list)
    wall_time_s: float = 0.0
    worker: str = ""


# ------------------------------------------------------------------ log capture
_STATE = threading.local()
_DRIVER_SINK: list | None = None  # records of threads that run no task (a local cluster's event loop)


def _sink() -> list | None:
    sink = getattr(_STATE, "sink", None)
    return sink if sink is not None else _DRIVER_SINK


class _Collector(logging.Handler):
    """Hands each record to the sink of the running task (or of the driver)."""

    def emit(self, record: logging.LogRecord) -> None:
        sink = _sink()
        if sink is None:
            return
        try:
            sink.append({"level": record.levelname, "logger": record.name, "template": str(record.msg),
                         "message": record.getMessage()})
        except Exception:  # a bad format string must not kill the task
            sink.append({"level": record.levelname, "logger": record.name, "template": str(record.msg),
                         "message": str(record.msg)})


_COLLECTOR = _Collector(level=logging.INFO)
_installed: dict[str, tuple[bool, int]] = {}
_install_lock = threading.Lock()


def _install(names: tuple[str, ...] = CAPTURED_LOGGERS) -> None:
    """Route the captured loggers to the collector (not to the console), once per process."""
    with _install_lock:
        for name in names:
            if name in _installed:
                continue
            lg = logging.getLogger(name)
            # the logger's own handlers (e.g. the CLI's console warnings) are set aside while the
            # collector routes its records: each warning is then shown once, by the monitor
            _installed[name] = (lg.propagate, lg.level, list(lg.handlers))
            for h in list(lg.handlers):
                lg.removeHandler(h)
            lg.addHandler(_COLLECTOR)
            lg.propagate = False
            if lg.level == logging.NOTSET or lg.level > logging.INFO:
                lg.setLevel(logging.INFO)


def _uninstall() -> None:
    with _install_lock:
        for name, (propagate, level, handlers) in _installed.items():
            lg = logging.getLogger(name)
            lg.removeHandler(_COLLECTOR)
            for h in handlers:
                if h not in lg.handlers:
                    lg.addHandler(h)
            lg.propagate = propagate
            lg.setLevel(level)
        _installed.clear()


class capture_logs:
    """Context manager of the driver: records outside tasks go to ``sink``; restores logging after."""

    def __init__(self, sink: list) -> None:
        self.sink = sink

    def __enter__(self) -> "capture_logs":
        global _DRIVER_SINK
        self._had = bool(_installed)
        _install(CAPTURED_LOGGERS + DRIVER_LOGGERS)
        self._prev = (getattr(_STATE, "sink", None), _DRIVER_SINK)
        _STATE.sink = self.sink
        _DRIVER_SINK = self.sink
        return self

    def __exit__(self, *exc: Any) -> None:
        global _DRIVER_SINK
        _STATE.sink, _DRIVER_SINK = self._prev
        if not self._had:
            _uninstall()


# ------------------------------------------------------------------ events (start, simulated time)
_LOCAL_SINK: Callable[[dict], None] | None = None


def set_local_sink(fn: Callable[[dict], None] | None) -> None:
    """Where :func:`emit` sends events in process (the serial executor's monitor)."""
    global _LOCAL_SINK
    _LOCAL_SINK = fn


def _worker():
    try:
        from distributed import get_worker

        return get_worker()
    except (ImportError, ValueError):
        return None


def emit(event: dict) -> None:
    """Send a task event to the driver: in process directly, from a Dask worker as a worker event."""
    if _LOCAL_SINK is not None and _worker() is None:
        _LOCAL_SINK(event)
        return
    w = _worker()
    if w is not None:
        try:
            w.log_event(TOPIC, event)
        except Exception:  # progress is a nicety: never fail a task for it
            pass


def here() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


def _single_thread() -> None:
    """Numba on one thread in a worker (its env var is read at import; set it again in case)."""
    try:
        import numba

        if numba.get_num_threads() != 1:
            numba.set_num_threads(1)
    except Exception:  # numba missing or its threading layer not up: nothing to limit
        pass


def call(key: str, fn: Callable[..., Any], args: tuple, kwargs: dict, raw_deps: bool = False) -> Outcome:
    """Run ``fn(*args, **kwargs)`` as task ``key``; outcomes among the arguments are unwrapped.

    Never raises for the task's own error: the outcome says what failed. A task given a
    failed outcome fails at once, naming it; with ``raw_deps`` it receives the outcomes as they
    are instead, failed ones included (a task that draws what its inputs have left).
    """
    t0 = time.perf_counter()
    records: list[dict] = []
    in_worker = _worker() is not None
    if in_worker:
        _single_thread()
    # in process and outside a run's capture_logs (a library call of the time domain): route the
    # loggers for this task only, so that the caller's logging is as it was afterwards
    own_install = not in_worker and not _installed
    _install()
    prev = getattr(_STATE, "sink", None)
    _STATE.sink = records
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            if not raw_deps:
                failed = [a for a in list(args) + list(kwargs.values()) if isinstance(a, Outcome) and not a.ok]
                if failed:
                    raise _DependencyFailed(f"needs {failed[0].key}, which failed: {failed[0].error}")
                args = tuple(a.value if isinstance(a, Outcome) else a for a in args)
                kwargs = {k: (v.value if isinstance(v, Outcome) else v) for k, v in kwargs.items()}
            emit({"kind": "start", "key": key, "process": here()})
            out = Outcome(key, True, fn(*args, **kwargs))
        except Exception as exc:  # recorded, not raised: the batch goes on
            msg = str(exc).replace("\n", "; ") or type(exc).__name__
            if not isinstance(exc, _DependencyFailed) and not _is_moorsim_error(exc):
                msg = f"{type(exc).__name__}: {msg}"
            out = Outcome(key, False, None, error=msg, traceback=traceback.format_exc())
        finally:
            _STATE.sink = prev
            if own_install:
                _uninstall()
    for w in caught:
        records.append({"level": "WARNING", "logger": f"py.warnings.{w.category.__name__}",
                        "template": f"{w.category.__name__}: {w.message}", "message": str(w.message)})
    out.records, out.wall_time_s, out.worker = aggregate(records), time.perf_counter() - t0, here()
    return out


def aggregate(records: list[dict]) -> list[dict]:
    """Records grouped by (level, logger, template): the first message of each and a ``count``."""
    groups: dict[tuple, dict] = {}
    for r in records:
        k = (r["level"], r["logger"], r["template"])
        if k in groups:
            groups[k]["count"] += r.get("count", 1)
        else:
            groups[k] = dict(r, count=r.get("count", 1))
    return list(groups.values())


class _DependencyFailed(Exception):
    pass


def _is_moorsim_error(exc: Exception) -> bool:
    from moorsim.errors import MoorsimError

    return isinstance(exc, MoorsimError)
