"""What every ``moorsim`` subcommand shares: consoles, one-line errors, JSON output."""
from __future__ import annotations

import json
import logging
from functools import wraps
from pathlib import Path

import math
import os

import click
import typer
from rich.markup import escape

from .consoles import console, err_console
from .errors import MoorsimError


def short_text(text: str, limit: int) -> str:
    """``text`` cut to ``limit`` characters (a copy of :func:`moorsim.case.bounded_text.short_text`,
    so that the command line does not import the case package before it needs it)."""
    return text if len(text) <= limit else text[: limit - 3] + "..."


class _ConsoleWarnings(logging.Handler):
    """Warnings of moorsim's loggers on stderr, one line each, as ``warning: <message>``."""

    def emit(self, record: logging.LogRecord) -> None:
        try:
            msg = record.getMessage().replace("\n", "; ")
        except Exception:  # a badly formatted record must not stop the command
            msg = str(record.msg)
        err_console.print(f"[yellow]warning:[/] {escape(msg)}", highlight=False, soft_wrap=True)


_WARNINGS = _ConsoleWarnings(level=logging.WARNING)


def show_warnings() -> None:
    """Route the ``moorsim`` loggers' warnings to stderr (once per process)."""
    log = logging.getLogger("moorsim")
    if _WARNINGS not in log.handlers:
        log.addHandler(_WARNINGS)
        if log.level == logging.NOTSET or log.level > logging.WARNING:
            log.setLevel(logging.WARNING)


def one_line_errors(fn):
    """Print errors moorsim raises on purpose on one line (no traceback) and exit with status 1.

    Any other exception is a bug: it too prints one line (exit status 2), and the traceback
    when the environment variable ``MOORSIM_DEBUG`` is set.
    """
    @wraps(fn)
    def wrapper(*args, **kwargs):
        show_warnings()
        # piped or redirected output (a log, CI) has no terminal width: rich would wrap the tables
        # (the verdict's) at 80 columns; 200 keeps a row on one line
        for c in (console, err_console):
            if not c.is_terminal and c.width < 200 and "COLUMNS" not in os.environ:
                c.width = 200
        # while the command runs it prints moorsim's warnings itself, not again through a root
        # handler (importing Capytaine puts a RichHandler on the root logger: each came twice)
        log = logging.getLogger("moorsim")
        propagate, log.propagate = log.propagate, False
        try:
            return fn(*args, **kwargs)
        except MoorsimError as exc:
            # escaped: rich would take "[nan, 0.0]" or "[x, y]" in a message for markup and drop it
            msg = str(exc).replace("\n", "; ")
            err_console.print(f"[bold red]error:[/] {escape(msg)}", highlight=False, soft_wrap=True)
            raise typer.Exit(1)
        except FileNotFoundError as exc:
            err_console.print(f"[bold red]error:[/] {escape(str(exc))}", highlight=False, soft_wrap=True)
            raise typer.Exit(1)
        except (typer.Exit, typer.Abort, click.exceptions.Exit, click.exceptions.ClickException,
                click.exceptions.Abort):
            raise  # the command's own exit status
        except Exception as exc:  # a bug: still one line for the user; the traceback on request
            if os.environ.get("MOORSIM_DEBUG"):
                raise
            text = short_text(" ".join(str(exc).split()), 300)
            err_console.print(f"[bold red]error:[/] internal error {type(exc).__name__}: {escape(text)}; this is a "
                              "bug in moorsim, please report it (MOORSIM_DEBUG=1 shows the traceback)",
                              highlight=False, soft_wrap=True)
            raise typer.Exit(2)
        finally:
            log.propagate = propagate
    return wrapper


def check_number(option: str, value: float | int | None, unit: str = "", *, gt: float | None = None,
                 ge: float | None = None, allow_inf: bool = False) -> None:
    """Reject a NaN, infinite or out-of-range number given to a command-line option.

    Parameters
    ----------
    option : str
        The option as typed, e.g. ``"--span"`` (named in the message).
    value : float, int or None
        ``None`` (an option not given) passes.
    unit : str
        Unit printed after the value (e.g. ``"m"``).
    gt, ge : float, optional
        Strict and non-strict lower bounds.
    allow_inf : bool
        Accept ``+inf`` (e.g. an inextensible line's EA, a break time "never").

    Raises
    ------
    MoorsimError
        ``--span = nan m: expected a finite number > 0``.
    """
    if value is None:
        return
    v = float(value)
    finite = math.isfinite(v) or (allow_inf and v == math.inf)
    ok = finite and (gt is None or v > gt) and (ge is None or v >= ge)
    if not ok:
        bound = f" > {gt:g}" if gt is not None else f" >= {ge:g}" if ge is not None else ""
        kind = "a number (or inf)" if allow_inf else "a finite number"
        raise MoorsimError(f"{option} = {value!r}{' ' + unit if unit else ''}: expected {kind}{bound}")


def write_json(obj: dict, path: Path) -> None:
    """Write ``obj`` as indented JSON, making the folder if needed."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(obj, indent=2))
