"""The two rich consoles moorsim prints on: ``console`` (stdout: results, tables) and
``err_console`` (stderr: warnings, progress, errors).

A leaf module, so that any layer (the batch monitor's progress bar, the command line) prints
on the same consoles without importing the command-line layer.
"""
from __future__ import annotations

from rich.console import Console

__all__ = ["console", "err_console"]

console = Console()
err_console = Console(stderr=True)
