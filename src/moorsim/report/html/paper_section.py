"""Report section: the paper-layout comparison tables (``paper/tables.json``)."""
from __future__ import annotations

from ..paper.table import cell_units
from .blocks import Missing, Note, Section, Table, cell, text_cell

__all__ = ["paper_section"]


def paper_section(results) -> Section:
    """Every table of ``paper/tables.json``: its source, cells (in the units of their headers) and notes."""
    sec = Section("paper", "Comparison with the reference study (paper-layout tables)")
    doc = results.paper_tables
    if doc is None:
        sec.blocks.append(Missing("No paper-layout tables in this folder (the case lists no analyses.paper_tables)."))
        return sec
    for entry in doc.get("tables", []):
        name = entry.get("name", "?")
        if entry.get("status") != "ok":
            sec.blocks.append(Missing(f"Table {name} ({entry.get('kind', '?')}) failed: {entry.get('error', '')}"))
            continue
        if entry.get("source"):
            sec.blocks.append(Note(f"{name}: layout of {entry['source']}."))
        for tab in entry.get("tables", []):
            cols = list(tab.get("columns", []))
            t = Table(tab.get("title") or tab.get("name", name), cols, id=f"paper-{tab.get('name', name)}",
                      notes=list(tab.get("notes") or []))
            for r in tab.get("rows", []):
                vals = [r.get(c) for c in cols] if isinstance(r, dict) else list(r)
                cells = []
                for c, v, u in zip(cols, vals, cell_units(cols, vals)):
                    if isinstance(v, (int, float)) and not isinstance(v, bool):
                        # already in the unit of the header (kN, ...) or of the row's 'unit' cell: as given
                        # (the unit only tells round-off, 3e-15 deg of yaw, from a result)
                        cells.append(cell(v, unit=u, digits=5, show_unit=False))
                    else:
                        cells.append(text_cell(v))
                t.add(cells)
            sec.blocks.append(t)
    if not doc.get("tables"):
        sec.blocks.append(Missing("paper/tables.json lists no table."))
    return sec
