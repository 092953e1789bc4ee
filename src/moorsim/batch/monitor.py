"""What the driver shows and logs while a batch runs: progress, warnings, failures.

- A rich progress bar of tasks done / total with an ETA and, below it, the simulated
  time of the runs in progress. The tasks only store numbers (the simulated time every
  :data:`~moorsim.jobs.tasks.PROGRESS_INTERVAL_S` seconds); the display is redrawn
  from a timer (:data:`REFRESH_S`), never from the time loop. ``quiet`` shows nothing.
- Each distinct warning (same logger and message template) is shown once, when it
  first appears; the end of the batch lists every distinct warning with its count.
- Everything goes to ``OUT/moorsim.log``: each task's start, end, wall time and worker,
  every warning with the task that raised it, every failure with its traceback.

The ETA weighs the tasks by their expected cost (steps of a run) and counts the
simulated time of the runs in progress.
"""
from __future__ import annotations

import logging
import threading
from pathlib import Path
from typing import Any

from .outcome import Outcome

__all__ = ["Monitor", "REFRESH_S"]

#: seconds between two redraws of the progress display
REFRESH_S = 0.5


class Monitor:
    """Progress display, warning counts and the log file of one batch.

    Parameters
    ----------
    log_path : Path or None
        ``OUT/moorsim.log`` (appended to: a resumed job keeps the log of the first).
    quiet : bool
        No console output at all (the log is still written).
    console : rich.console.Console, optional
        Where to draw (default: standard error).
    """

    def __init__(self, log_path: Path | None = None, quiet: bool = False, console: Any = None) -> None:
        self.quiet = quiet
        self.console = console
        self.log = logging.getLogger(f"moorsim.batch.log.{id(self)}")
        self.log.propagate = False
        self.log.setLevel(logging.INFO)
        self._handler = None
        if log_path is not None:
            log_path.parent.mkdir(parents=True, exist_ok=True)
            self._handler = logging.FileHandler(log_path, encoding="utf-8")
            self._handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)-7s %(message)s"))
            self.log.addHandler(self._handler)
        self.warnings: dict[tuple[str, str], dict] = {}
        self.failures: list[Outcome] = []
        self._lock = threading.Lock()
        self._tasks: dict[str, Any] = {}
        self._running: dict[str, dict] = {}
        self._done = 0
        self._done_weight = 0.0
        self._total = 0
        self._total_weight = 0.0
        self._phase = ""
        self._progress = None
        self._bar = None
        self._stop = threading.Event()
        self._timer: threading.Thread | None = None

    # ------------------------------------------------------------------ lifecycle
    def start(self, tasks: list, description: str = "") -> None:
        """A batch of ``tasks`` (:class:`~moorsim.batch.cluster.TaskSpec`) begins."""
        with self._lock:
            self._tasks.update({t.key: t for t in tasks})
            self._total += len(tasks)
            self._total_weight += sum(t.weight for t in tasks)
        kinds: dict[str, int] = {}
        for t in tasks:
            kinds[t.kind] = kinds.get(t.kind, 0) + 1
        self.info("batch of %d tasks (%s) %s", len(tasks), ", ".join(f"{n} {k}" for k, n in kinds.items()),
                  description)
        if self.quiet or self._progress is not None:
            return
        from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

        from moorsim.consoles import err_console

        self._progress = Progress(TextColumn("{task.description}"), BarColumn(),
                                  TextColumn("{task.fields[done]}/{task.fields[ntasks]} tasks"),
                                  TimeElapsedColumn(), TextColumn("ETA"), TimeRemainingColumn(),
                                  TextColumn("{task.fields[running]}"),
                                  console=self.console or err_console, auto_refresh=False, transient=True)
        self._bar = self._progress.add_task("moorsim", total=max(self._total_weight, 1e-9), done=0,
                                            ntasks=self._total, running="")
        self._progress.start()
        self._timer = threading.Thread(target=self._tick, name="moorsim-progress", daemon=True)
        self._timer.start()

    def phase(self, text: str) -> None:
        """What the driver does now (shown before the bar, logged)."""
        self._phase = text
        self.info("%s", text)

    def close(self) -> None:
        """Stop the display; list the distinct warnings with their counts."""
        self._stop.set()
        if self._timer is not None:
            self._timer.join(timeout=2 * REFRESH_S + 1)
            self._timer = None
        if self._progress is not None:
            self._progress.stop()
            self._progress = None
        if self.warnings:
            self.info("distinct warnings: %d", len(self.warnings))
            for w in self.warnings.values():
                self.info("  %d x %s", w["count"], w["message"])
            if not self.quiet:
                self._print(f"[yellow]{len(self.warnings)} distinct warning(s)[/] (each once, with its count; all in "
                            "moorsim.log):")
                for w in self.warnings.values():
                    self._print(f"  [yellow]{w['count']} x[/] {w['message']}")
        if self._handler is not None:
            self.log.removeHandler(self._handler)
            self._handler.close()
            self._handler = None

    # ------------------------------------------------------------------ what the executors report
    def event(self, ev: dict) -> None:
        """A task event: ``start`` (on a worker) or ``time`` (simulated time of a run)."""
        kind, key = ev.get("kind"), ev.get("key", "")
        if kind == "start":
            with self._lock:
                self._running[key] = {"t": 0.0, "duration": 0.0}
            self.info("start %s on %s", self._label(key), ev.get("process", ""))
        elif kind == "time":
            r = self._running.get(key)
            if r is not None:  # plain stores: the timer reads them
                r["t"], r["duration"] = ev.get("t", 0.0), ev.get("duration", 0.0)

    def done(self, out: Outcome) -> None:
        """A task finished (ok or failed)."""
        with self._lock:
            self._running.pop(out.key, None)
            self._done += 1
            t = self._tasks.get(out.key)
            self._done_weight += t.weight if t is not None else 0.0
        label = self._label(out.key)
        for rec in out.records:
            self.record(rec, label)
        if out.ok:
            self.info("done %s in %.1f s on %s", label, out.wall_time_s, out.worker)
        else:
            self.failures.append(out)
            self.log.error("FAILED %s after %.1f s on %s: %s\n%s", label, out.wall_time_s, out.worker, out.error,
                           out.traceback.rstrip())
            if not self.quiet:
                self._print(f"[red]failed:[/] {label}: {out.error}")

    def record(self, rec: dict, where: str = "") -> None:
        """A log record (or Python warning) of a task or of the driver."""
        level = logging.getLevelName(str(rec.get("level", "INFO")))
        level = level if isinstance(level, int) else logging.INFO
        n = int(rec.get("count", 1))
        suffix = f" ({n} times)" if n > 1 else ""
        self.log.log(level, "%s%s: %s%s", f"[{where}] " if where else "", rec.get("logger", ""),
                     rec.get("message", ""), suffix)
        if level < logging.WARNING or str(rec.get("logger", "")).startswith("distributed"):
            return  # the cluster's own messages (worker restarts, slow closes) go to the log only
        k = (str(rec.get("logger", "")), str(rec.get("template", rec.get("message", ""))))
        with self._lock:
            first = k not in self.warnings
            w = self.warnings.setdefault(k, {"message": rec.get("message", ""), "count": 0})
            w["count"] += n
        if first and not self.quiet:
            self._print(f"[yellow]warning:[/] {rec.get('message', '')} [dim](shown once; counted)[/]")

    def info(self, msg: str, *args: Any) -> None:
        self.log.info(msg, *args)

    # ------------------------------------------------------------------ display
    def _label(self, key: str) -> str:
        t = self._tasks.get(key)
        return t.label if t is not None and t.label else key

    def _print(self, text: str) -> None:
        if self._progress is not None:
            self._progress.console.print(text, highlight=False, soft_wrap=True)
        else:
            from moorsim.consoles import err_console

            (self.console or err_console).print(text, highlight=False, soft_wrap=True)

    def _tick(self) -> None:
        while not self._stop.wait(REFRESH_S):
            self.refresh()

    def refresh(self) -> None:
        """Redraw the display from the stored numbers (called by the timer)."""
        if self._progress is None:
            return
        with self._lock:
            running = list(self._running.items())
            done, total = self._done, self._total
            completed = self._done_weight
        partial, texts = 0.0, []
        for key, r in running:
            t = self._tasks.get(key)
            if r["duration"] > 0 and t is not None:
                frac = min(1.0, r["t"] / r["duration"])
                partial += frac * t.weight
                texts.append(f"{self._label(key)} {r['t']:.0f}/{r['duration']:.0f} s")
        shown = ", ".join(texts[:2]) + (f" +{len(texts) - 2}" if len(texts) > 2 else "")
        self._progress.update(self._bar, completed=completed + partial, done=done, ntasks=total,
                              description=self._phase or "moorsim", running=shown)
        self._progress.refresh()
