"""Report section: the coupled time domain (runs, statistics, static vs dynamic, box plots, decay tests)."""
from __future__ import annotations

from moorsim.analysis.json_io import safe_name
from moorsim.conventions import ROTATIONAL_DOFS
from moorsim.errors import MoorsimError

from .blocks import Missing, Note, Section, Table, cell, text_cell
from .figures import FigureSource

__all__ = ["time_domain_section"]

_STATS = ("mean", "std", "max", "min")


def _flags(flags) -> object:
    return text_cell("; ".join(flags), cls="tag fail") if flags else text_cell("none")


def _runs_table(sea: dict, name: str) -> Table:
    t = Table(f"{name}: runs", ["condition", "lines", "seed", "free DOFs", "flags", "lines broken", "wall time"],
              id=f"td-{safe_name(name)}-runs",
              notes=["a flagged run (yaw runaway, a line beyond its MBL, ...) is not a valid design result: it is "
                     "listed, and its statistics are shown marked, never averaged in silently"])
    for r in sea.get("runs", []):
        broken = ", ".join(f"{k} at {v:.4g} s" for k, v in (r.get("broken") or {}).items()) or "none"
        free = r.get("free_dofs")
        free_text = "all six" if free is None or len(free) == 6 else (", ".join(free) or "none")
        t.add([r.get("condition", ""), r.get("lines_model", ""), cell(r.get("seed")), free_text,
               _flags(r.get("flags")), broken,
               cell(r.get("wall_time_s"), "s", 3)], condition=r.get("condition", ""), lines=r.get("lines_model", ""),
              seed=r.get("seed", ""))
    return t


def _motion_stats_table(sea: dict, name: str) -> Table:
    """Motion statistics of each run (after the start-up), translations in m, rotations in deg."""
    t = Table(f"{name}: motion statistics of each run (after {_discard(sea):g} s)",
              ["condition", "lines", "seed", "DOF", "mean", "std", "max", "min"], id=f"td-{safe_name(name)}-motion",
              collapsed=len(sea.get("runs", [])) > 4)
    for r in sea.get("runs", []):
        for dof, st in ((r.get("statistics") or {}).get("motion") or {}).items():
            unit = "deg" if dof.endswith("_deg") or dof in ROTATIONAL_DOFS else "m"
            t.add([r.get("condition", ""), r.get("lines_model", ""), cell(r.get("seed")), dof.removesuffix("_deg"),
                   *(cell(st.get(s), unit) for s in _STATS)], dof=dof.removesuffix("_deg"),
                  lines=r.get("lines_model", ""), seed=r.get("seed", ""))
    return t


def _constraint_table(sea: dict, name: str) -> Table | None:
    """The loads that held the DOFs a run was not free in (N, N m), or ``None`` if all moved."""
    runs = [r for r in sea.get("runs", []) if (r.get("statistics") or {}).get("constraint_load")]
    if not runs:
        return None
    t = Table(f"{name}: constraint loads holding the DOFs that were not free (after {_discard(sea):g} s)",
              ["condition", "lines", "seed", "DOF", "mean", "std", "max", "min"], id=f"td-{safe_name(name)}-constraint",
              notes=["the reaction a held DOF needs (constraint_load in the run's netCDF): what a fixed yaw, a "
                     "turret bearing or a guide would carry"], collapsed=len(runs) > 4)
    for r in runs:
        for dof, st in r["statistics"]["constraint_load"].items():
            unit = "N m" if dof in ROTATIONAL_DOFS else "N"
            t.add([r.get("condition", ""), r.get("lines_model", ""), cell(r.get("seed")), dof,
                   *(cell(st.get(s), unit) for s in _STATS)], dof=dof, lines=r.get("lines_model", ""),
                  seed=r.get("seed", ""))
    return t


def _discard(sea: dict) -> float:
    for r in sea.get("runs", []):
        d = (r.get("statistics") or {}).get("discard")
        if d is not None:
            return float(d)
    return 0.0


def _tension_stats_table(sea: dict, name: str) -> Table:
    t = Table(f"{name}: fairlead tension statistics of each run", ["condition", "lines", "seed", "line", "mean", "std",
                                                                    "max", "min"], id=f"td-{safe_name(name)}-tension",
              collapsed=len(sea.get("runs", [])) > 4)
    for r in sea.get("runs", []):
        for ln, st in ((r.get("statistics") or {}).get("lines") or {}).items():
            t.add([r.get("condition", ""), r.get("lines_model", ""), cell(r.get("seed")), ln,
                   *(cell(st.get(s), "N") for s in _STATS)], line=ln, lines=r.get("lines_model", ""),
                  seed=r.get("seed", ""))
    return t


def _comparison_table(sea: dict, name: str) -> Table | None:
    """Static vs dynamic: the same statistics side by side for each line model (``static_vs_dynamic.csv``)."""
    comp = sea.get("comparison")
    if not comp or not comp.get("rows"):
        return None
    models = comp.get("models", [])
    cols = ["condition", "line", "component"]
    for s in _STATS:
        cols += [f"{s} {m}" for m in models]
    cols += [f"max {models[-1]} / max {models[0]}"] if len(models) > 1 else []
    t = Table(f"{name}: static vs dynamic lines (averaged over {comp.get('averaged_over', 'seeds')})", cols,
              id=f"td-{safe_name(name)}-comparison", collapsed=len(comp["rows"]) > 30,
              notes=["a value from a flagged run is marked †; the table is static_vs_dynamic.csv of the sea state"])
    for r in comp["rows"]:
        unit = r.get("unit", "")
        row = [r.get("condition", ""), r.get("line", ""), r.get("component", "")]
        for s in _STATS:
            for m in models:
                e = r.get(m) or {}
                c = cell(e.get(s), unit)
                if e.get("flagged"):
                    c.text += " †"
                row.append(c)
        if len(models) > 1:
            a, b = (r.get(models[0]) or {}).get("max"), (r.get(models[-1]) or {}).get("max")
            ok = a is not None and b is not None and unit in ("N", "N m") and abs(a) > 0
            row.append(cell(b / a if ok else None, digits=3))
        t.add(row, line=r.get("line", ""), component=r.get("component", ""))
    return t


def _decay_table(sea: dict, name: str) -> Table | None:
    tests = sea.get("decay") or []
    if not tests:
        return None
    t = Table(f"{name}: free-decay tests (the moored system released from an offset, in calm water)",
              ["DOF", "offset", "status", "natural period (zero crossings)", "period (peaks)", "damping ratio",
               "damping ratio per cycle"], id=f"td-{safe_name(name)}-decay")
    for d in tests:
        dof = d.get("dof", "")
        unit = "deg" if dof in ROTATIONAL_DOFS else "m"
        if d.get("status") == "failed":
            t.add([dof, cell(d.get("offset"), unit), "failed: " + str(d.get("error", "")), "", "", "", ""], dof=dof)
            continue
        per_cycle = ", ".join(f"{z:.3g}" for z in d.get("damping_ratios") or [])
        t.add([dof, cell(d.get("offset"), unit), "ok", cell(d.get("period_s"), "s"), cell(d.get("period_peaks_s"), "s"),
               cell(d.get("damping_ratio"), digits=3), per_cycle or "–"], dof=dof)
    return t


def _cases_table(summ: dict) -> Table | None:
    cases = summ.get("cases") or []
    if not cases:
        return None
    t = Table("Every case: fairlead tension over the seeds (time_domain/cases.csv)",
              ["case", "sea state", "condition", "lines", "seeds", "line", "mean", "std", "max", "min",
               "largest of all seeds"], id="td-cases", collapsed=len(cases) > 30)
    for c in cases:
        t.add([c.get("case", ""), c.get("sea_state", ""), c.get("condition", ""), c.get("lines_model", ""),
               cell(c.get("seeds")), c.get("line", ""), cell(c.get("tension_mean"), "N"),
               cell(c.get("tension_std"), "N"), cell(c.get("tension_max"), "N"), cell(c.get("tension_min"), "N"),
               cell(c.get("tension_max_all_seeds"), "N")], line=c.get("line", ""), lines=c.get("lines_model", ""))
    return t


def _load_case_unit(column: str) -> str:
    """The SI unit of a column of ``load_cases.csv`` (from its name)."""
    if "deg" in column:
        return "deg"
    if "tension" in column or column == "mbl":
        return "N"
    return ""


def _load_cases_table(rows: list[dict[str, str]]) -> Table:
    """The load-case matrix (``time_domain/load_cases.csv``): its columns as written, numbers in their units."""
    cols = list(rows[0].keys())
    t = Table("Load-case matrix: fairlead tension per direction, environment and condition "
              "(time_domain/load_cases.csv)", [c.replace("_", " ") for c in cols], id="td-load-cases",
              collapsed=len(rows) > 30)
    for r in rows:
        cells = []
        for c in cols:
            v = r.get(c, "")
            try:
                x = float(v)
            except ValueError:
                cells.append(text_cell(v))
                continue
            cells.append(cell(x, _load_case_unit(c), digits=4 if _load_case_unit(c) else 3)
                         if c not in ("seeds", "waves_heading_deg") else cell(int(x) if x.is_integer() else x))
        t.add(cells, line=r.get("line", ""))
    return t


def _sea_subsection(results, figs: FigureSource, sea: dict, root: str, label: str) -> Section:
    name = sea.get("name", "?")
    sub = Section(f"td-{safe_name(label)}-{safe_name(name)}", f"Sea state {name}" + ("" if label == "base"
                                                                                   else f" ({label})"))
    if sea.get("status") == "failed":
        sub.blocks.append(Missing(f"This sea state failed: {sea.get('error', '')}"))
    rad = sea.get("radiation")
    if rad:
        sub.blocks.append(Note(f"Radiation memory: {rad.get('method', '?')}, kernel {rad.get('kernel_duration_s', 0):.3g}"
                               f" s" + (f", {rad['state_space_states']} states, largest fit error "
                                        f"{rad.get('state_space_max_error', 0):.3g}" if rad.get("state_space_states")
                                        else "") + "."))
    if sea.get("runs"):
        sub.blocks += [_runs_table(sea, name), _motion_stats_table(sea, name), _tension_stats_table(sea, name)]
        held = _constraint_table(sea, name)
        if held is not None:
            sub.blocks.append(held)
    comp = _comparison_table(sea, name)
    if comp is not None:
        sub.blocks.append(comp)
    folder = f"{root}/{safe_name(name)}"
    for fname, cap in (("time_series.png", "time series of the first run (wave, motions, fairlead tensions); the "
                                           "grey band is the start-up left out of the statistics"),
                       ("tension_boxes.png", "fairlead tension box plots of every run")):
        f = figs.get(f"{folder}/{fname}", f"{name}: {cap}")
        if f is not None:
            sub.blocks.append(f)
    dec = _decay_table(sea, name)
    if dec is not None:
        sub.blocks.append(dec)
        f = figs.get(f"{folder}/decay.png", f"{name}: decay histories", _draw_decay(sea, results.path / folder),
                     drawn_from="decay_*.nc")
        if f is not None:
            sub.blocks.append(f)
    return sub


def _draw_decay(sea: dict, folder):
    def draw(path):
        from pathlib import Path

        from moorsim.report.decay_figures import plot_decay_records

        # the saved file names are relative to where the run started: find them in the folder instead
        entries = [dict(e, file=str(folder / Path(e["file"]).name)) for e in sea.get("decay") or [] if e.get("file")]
        return plot_decay_records(entries, path, title="decay tests")
    return draw


def time_domain_section(results, figs: FigureSource) -> Section:
    """Per sea state of the base case and of each variant: runs, statistics, comparison, figures, decay."""
    sec = Section("time-domain", "Time domain")
    if not results.has_time_domain:
        sec.blocks.append(Missing("No time-domain results in this folder (the case asks for no "
                                  "analyses.time_domain, or it did not run)."))
        return sec
    try:
        summ = results.time_domain_summary
    except MoorsimError as exc:
        sec.blocks.append(Missing(f"time_domain/time_domain.json cannot be read: {exc}"))
        return sec
    if not summ:
        sec.blocks.append(Missing("time_domain/time_domain.json is absent: the time domain did not finish. "
                                  f"{len(results.runs())} finished runs are on disk."))
        return sec
    n = len(results.runs())
    sec.blocks.append(Note(f"{n} coupled run(s) on disk. Statistics leave out the start-up; units SI (forces scaled "
                           "to kN or MN by size), rotations in deg."))
    t = _cases_table(summ)
    if t is not None:
        sec.blocks.append(t)
    lc = results.load_case_rows()
    if lc:
        sec.blocks.append(_load_cases_table(lc))
    f = figs.get("time_domain/tension_boxes_cases.png", "Fairlead tension box plots of every case")
    if f is not None:
        sec.blocks.append(f)
    for sea in summ.get("sea_states", []):
        sec.subsections.append(_sea_subsection(results, figs, sea, "time_domain", "base"))
    for v in summ.get("variants", []):
        vname = str(v.get("name", "?"))
        if v.get("status") == "failed" and not v.get("sea_states"):
            sec.blocks.append(Missing(f"Variant {vname}: the time domain failed ({v.get('error', '')})."))
            continue
        for sea in v.get("sea_states", []) or []:
            sec.subsections.append(_sea_subsection(results, figs, sea, f"time_domain/variants/{safe_name(vname)}",
                                                   vname))
    if summ.get("summary_error"):
        sec.blocks.append(Missing(f"The summary tables failed: {summ['summary_error']}"))
    return sec
