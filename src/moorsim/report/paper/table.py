"""A table in a reference document's layout: cells, CSV and Markdown."""
from __future__ import annotations

import csv
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from moorsim.report.style import header_unit, is_round_off

__all__ = ["Table", "cell_units", "format_cell"]


def cell_units(columns: list[str], row: list[Any]) -> list[str]:
    """The unit of each cell of a row: its column header's, else the row's ``unit`` cell's."""
    row_unit = ""
    k = columns.index("unit") if "unit" in columns else -1
    if 0 <= k < len(row) and isinstance(row[k], str):
        row_unit = row[k].strip()
    return [header_unit(c) or row_unit for c in columns]


def format_cell(value: Any, digits: int = 5, unit: str = "") -> str:
    """A cell as text: numbers to ``digits`` significant figures, missing values as ``-``;
    a length or angle (``unit`` m, deg, ...) of round-off size as ``0``."""
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            return "-"
        return "0" if is_round_off(value, unit) else f"{value:.{digits}g}"
    return str(value)


@dataclass
class Table:
    """Rows of cells under named columns, with where the layout comes from.

    Attributes
    ----------
    name : str
        File stem.
    title, source : str
    columns : list of str
        Column headers (units in the header, e.g. ``"mean quasi-static (kN)"``).
    rows : list of list
        Cells: numbers (in the units of their header), text or ``None``.
    notes : list of str
        Printed under the table.
    """

    name: str
    title: str
    columns: list[str]
    rows: list[list[Any]] = field(default_factory=list)
    source: str = ""
    notes: list[str] = field(default_factory=list)

    def as_records(self) -> list[dict[str, Any]]:
        """Rows as dicts keyed by column (for JSON)."""
        return [dict(zip(self.columns, r)) for r in self.rows]

    def to_csv(self, path: str | Path) -> Path:
        """Write the cells as CSV (numbers in full precision)."""
        path = Path(path)
        with open(path, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(self.columns)
            for r in self.rows:
                w.writerow(["" if c is None else c for c in r])
        return path

    def to_markdown(self) -> str:
        """The table as Markdown: title, source, a pipe table, notes."""
        out = [f"### {self.title or self.name}", ""]
        if self.source:
            out += [f"Layout of: {self.source}", ""]
        out.append("| " + " | ".join(self.columns) + " |")
        out.append("|" + "|".join("---" for _ in self.columns) + "|")
        for r in self.rows:
            out.append("| " + " | ".join(format_cell(c, unit=u) for c, u in zip(r, cell_units(self.columns, r)))
                       + " |")
        if self.notes:
            out.append("")
            out += [f"- {n}" for n in self.notes]
        return "\n".join(out) + "\n"
