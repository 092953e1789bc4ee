"""The pieces a report section is made of: tables, figures, text, and what is missing.

A section is plain data (a list of blocks), so the templates stay generic and every
number is formatted in one place. A numeric cell keeps its SI value at full precision
in ``value`` (rendered as the ``data-value`` attribute of its ``<td>``), beside the text
a reader sees (N, kN or MN by its size, four significant digits): a script or a test
reads the page's numbers without parsing the text.
"""
from __future__ import annotations

import base64
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable

from ..style import is_round_off, scaled_unit

__all__ = ["Cell", "Figure", "Missing", "Note", "Pre", "Section", "Table", "cell", "fmt_number", "text_cell"]

#: units shown with an SI prefix (k, M) picked by magnitude: forces, moments and stiffnesses
_SCALED = {"N", "N m", "Pa", "N/m", "N/rad", "N m/m", "N m/rad"}


def fmt_number(v: Any, unit: str = "", digits: int = 4) -> tuple[str, str]:
    """``(text, unit shown)`` of a number: scaled for N / N m / Pa, ``digits`` significant figures.

    A length or angle smaller than 1e-9 (m, deg) prints as ``0``; the cell's ``data-value``
    keeps the exact value.
    """
    if v is None:
        return "–", unit
    if isinstance(v, bool):
        return ("yes" if v else "no"), ""
    if isinstance(v, str):
        if v in ("inf", "-inf"):
            return ("∞" if v == "inf" else "−∞"), unit
        return v, unit
    x = float(v)
    if math.isnan(x):
        return "–", unit
    if math.isinf(x):
        return ("∞" if x > 0 else "−∞"), unit
    if is_round_off(x, unit):
        return "0", unit
    if unit in _SCALED:
        fac, u = scaled_unit([x], unit)
        return f"{x * fac:.{digits}g}", u
    if isinstance(v, int) and not isinstance(v, bool):
        return str(v), unit
    return f"{x:.{digits}g}", unit


@dataclass
class Cell:
    """One table cell: the text shown and, for numbers, the SI value behind it."""

    text: str
    value: str | None = None  # repr of the float (data-value), None for text
    cls: str = ""


def cell(v: Any, unit: str = "", digits: int = 4, *, show_unit: bool = True, cls: str = "") -> Cell:
    """A numeric cell (text cells for strings and None)."""
    text, u = fmt_number(v, unit, digits)
    raw = None
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        raw = repr(float(v))
    elif v in ("inf", "-inf"):
        raw = v
    if show_unit and u and raw is not None and math.isfinite(float(raw)):
        text = f"{text} {u}"
    return Cell(text=text, value=raw, cls=("num " + cls).strip() if raw is not None else cls)


def text_cell(v: Any, cls: str = "") -> Cell:
    return Cell(text="–" if v is None or v == "" else str(v), cls=cls)


@dataclass
class Table:
    """A table block: ``columns`` headers (units in them where one unit holds the column)."""

    title: str
    columns: list[str]
    rows: list[list[Cell]] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    id: str = ""
    row_attrs: list[dict[str, str]] = field(default_factory=list)  # data-* attributes per row
    collapsed: bool = False  # inside <details>: long tables
    kind: str = "table"

    def add(self, cells: Iterable[Any], **attrs: str) -> None:
        self.rows.append([c if isinstance(c, Cell) else text_cell(c) for c in cells])
        self.row_attrs.append({k.replace("_", "-"): str(v) for k, v in attrs.items()})


@dataclass
class Figure:
    """An embedded PNG (base64 data URI)."""

    src: str
    caption: str
    source: str = ""  # the file it came from, or how it was drawn
    kind: str = "figure"

    @classmethod
    def from_png(cls, path: str | Path, caption: str, source: str = "") -> "Figure":
        data = base64.b64encode(Path(path).read_bytes()).decode("ascii")
        return cls(src=f"data:image/png;base64,{data}", caption=caption, source=source or Path(path).name)


@dataclass
class Note:
    """A paragraph (plain text, escaped by the template)."""

    text: str
    cls: str = ""
    kind: str = "note"


@dataclass
class Pre:
    """Preformatted lines, each optionally highlighted (``(text, mark)``)."""

    title: str
    lines: list[tuple[str, str | None]]
    kind: str = "pre"


@dataclass
class Missing:
    """Something the folder does not hold, said in place of it."""

    text: str
    kind: str = "missing"


@dataclass
class Section:
    """A titled part of the report; ``blocks`` in order, sub-sections after them."""

    id: str
    title: str
    blocks: list = field(default_factory=list)
    subsections: list["Section"] = field(default_factory=list)
    summary: str = ""
