"""Report sections: the case and its inputs (with what was assumed), and the verdict."""
from __future__ import annotations

import math
from typing import Any

from moorsim.conventions import DOF_NAMES
from moorsim.errors import MoorsimError

from .blocks import Missing, Note, Pre, Section, Table, cell, text_cell
from .case_notes import case_file_notes

__all__ = ["case_section", "verdict_section"]


def _vec(v, unit: str = "m") -> str:
    return "(" + ", ".join(f"{float(x):.4g}" for x in v) + f") {unit}"


def _inputs_tables(case) -> list:
    blocks: list = []
    t = Table("Water, seabed", ["item", "value"], id="inputs-water")
    t.add(["water depth", cell(case.water.depth, "m")])
    t.add(["water density", cell(case.water.density, "kg/m³")])
    t.add(["gravity", cell(case.water.gravity, "m/s²")])
    t.add(["seabed friction coefficient", cell(case.seabed.friction)])
    blocks.append(t)
    if case.body is not None:
        b = case.body
        t = Table("Body", ["item", "value"], id="inputs-body")
        t.add(["mass", cell(b.mass, "kg")])
        t.add(["centre of gravity (body axes)", _vec(b.cog)])
        if getattr(b, "radii_of_gyration", None) is not None:
            t.add(["radii of gyration (roll, pitch, yaw)", _vec(b.radii_of_gyration)])
        t.add(["free DOFs", ", ".join(DOF_NAMES[i] for i in range(6) if DOF_NAMES[i] in _free(b))])
        if any(float(x) != 0.0 for x in b.external_load):
            t.add(["external mean load (global axes)", _vec(b.external_load, "N, N m")])
        blocks.append(t)
    if case.hydro is not None:
        h = case.hydro
        t = Table("Hydrodynamic database (hydro)", ["item", "value"], id="inputs-hydro")
        if h.hull is not None:
            hull = h.hull.model_dump(exclude_none=True)
            braces, repeat = hull.pop("braces", None), hull.pop("repeat_braces", False)
            if braces:  # a count, not every end point
                sizes = ", ".join(sorted({f"{b['diameter']:g}" for b in braces}))
                where = f" at each of {hull['n_columns']} columns" if repeat else ""
                hull["braces"] = f"{len(braces)}{where} (diameter {sizes} m)"
            t.add(["hull", ", ".join(f"{k} {v}" for k, v in hull.items())])
        for k in ("database", "wamit"):
            if getattr(h, k) is not None:
                t.add([k, getattr(h, k)])
        w = h.omega_values()
        t.add(["BEM frequencies", f"{len(w)} from {w[0]:.4g} to {w[-1]:.4g} rad/s"])
        t.add(["BEM headings", ", ".join(f"{x:g}" for x in h.headings_deg) + " deg"])
        for k in ("linear_damping", "quadratic_damping"):
            if getattr(h, k) is not None:
                t.add([k.replace("_", " "), str(getattr(h, k))])
        blocks.append(t)
    t = Table("Line types (resolved: catalogue, overrides and defaults)",
              ["type", "diameter", "mass per length", "EA", "MBL", "material"], id="inputs-line-types")
    for name in case.line_types:
        try:
            r = case.resolved_line_type(name)
        except MoorsimError as exc:
            t.add([name, f"not resolved: {exc}", "", "", "", ""])
            continue
        t.add([name, cell(r.diameter, "m"), cell(r.mass_per_length, "kg/m"), cell(r.ea, "N"), cell(r.mbl, "N"),
               r.material or ""])
    blocks.append(t)
    t = Table("Lines (anchor to fairlead)", ["line", "anchor (global)", "fairlead", "segments from the anchor",
                                             "length"], id="inputs-lines")
    for ln in case.lines:
        segs = " + ".join(f"{s.length:g} m {s.type}" for s in ln.segments)
        t.add([ln.name, _vec(ln.anchor), _vec(ln.fairlead) + f" ({ln.fairlead_on})", segs,
               cell(sum(s.length for s in ln.segments), "m")], line=ln.name)
    blocks.append(t)
    blocks.append(_analyses_table(case))
    return blocks


def _free(body) -> list[str]:
    fd = getattr(body, "free_dofs", None)
    if fd is None:
        return list(DOF_NAMES)
    return [d if isinstance(d, str) else DOF_NAMES[int(d)] for d in fd]


def _analyses_table(case) -> Table:
    an = case.analyses
    t = Table("Analyses asked for", ["analysis", "settings"], id="inputs-analyses")
    t.add(["statics", "initial position" + (", equilibrium" if an.equilibrium else "")])
    if an.restoring_curves is not None:
        rc = an.restoring_curves
        t.add(["restoring curves", f"{', '.join(rc.dofs)}; ±{rc.max_offset:g} m, ±{rc.max_rotation_deg:g} deg, "
                                   f"{rc.n_points} points, heading {rc.heading_deg} deg"])
    dam = case.damaged_lines()
    if dam:
        t.add(["damaged conditions", "each of " + ", ".join(dam) + " removed in turn"])
    if an.variants:
        t.add(["variants", "; ".join(f"{v.name}: " + ", ".join(f"{k} = {val}" for k, val in v.set.items())
                                     for v in an.variants)])
    if an.frequency is not None:
        seas = [s.name for s in case.sea_states()] or ["none: RAOs only"]
        t.add(["frequency domain", f"sea states {', '.join(seas)}; storm {an.frequency.duration:g} s"])
    td = an.time_domain
    if td is not None:
        models = td.lines if isinstance(td.lines, list) else [td.lines]
        seas = [s.name for s in td.sea_states] or [s.name for s in case.sea_states()] or ["calm"]
        t.add(["time domain", f"{td.duration:g} s at dt {td.dt:g} s, start-up {td.discard:g} s left out; seeds "
                              f"{', '.join(str(s) for s in td.seeds)}; lines {', '.join(models)}; sea states "
                              f"{', '.join(seas)}" + (f"; decay tests {', '.join(d.dof for d in td.decay)}"
                                                      if td.decay else "")])
    if an.paper_tables:
        t.add(["paper-layout tables", ", ".join(p.name for p in an.paper_tables)])
    return t


def case_section(results) -> Section:
    """The case as it ran, its inputs, and what the case file says was assumed or reconstructed."""
    sec = Section("case", "The case and its inputs")
    try:
        case = results.case
    except MoorsimError as exc:
        sec.blocks.append(Missing(f"The case is not in this folder: {exc}"))
        case = None
    if case is not None:
        if case.description:
            sec.blocks.append(Note(case.description, cls="lead"))
        sec.blocks += _inputs_tables(case)
    sub = Section("assumptions", "What was assumed or reconstructed")
    src = results.case_source
    if src is None:
        sub.blocks.append(Missing("The case file as written (with its comments) was not saved with these results "
                                  "(moorsim run saves it as case_source.yaml): its statement of what is given, "
                                  "assumed and reconstructed cannot be shown. case.yaml holds the values only."))
    elif src[0].suffix.lower() not in (".yaml", ".yml"):
        sub.blocks.append(Missing(f"The case came from {src[0].name} (not YAML): it carries no comments to read."))
    else:
        notes = case_file_notes(src[1])
        if notes["header"]:
            sub.blocks.append(Pre(f"The case file's header ({src[0].name})", notes["header"]))
        if notes["notes"]:
            t = Table("Notes beside the fields", ["kind", "field", "line", "note"], id="case-notes")
            for n in notes["notes"]:
                t.add([text_cell(n.kind, cls=f"tag {n.kind}"), n.path, n.line, n.text], kind=n.kind)
            sub.blocks.append(t)
        if not notes["header"] and not notes["notes"]:
            sub.blocks.append(Missing("The case file states no assumption, reconstruction or calibration in its "
                                      "comments."))
    for sea in _frequency_assumptions(results):
        sub.blocks.append(Note(f"Frequency domain, {sea[0]}: {sea[1]}"))
    sec.subsections.append(sub)
    return sec


def _frequency_assumptions(results) -> list[tuple[str, str]]:
    out = []
    if not results.has_frequency:
        return out
    for s in results.frequency_summary.get("sea_states", []):
        if s.get("assumptions"):
            out.append((s.get("name", ""), s["assumptions"]))
            break  # the same for every sea state
    return out


# ---------------------------------------------------------------------------------------- verdict
VERDICT_COLUMNS = ["condition", "case", "sea state", "analysis", "line", "quantity", "statistic", "seeds", "value",
                   "capacity", "utilisation", "safety factor", "required", "pass", "flags"]


def _check_row(t: Table, r: dict[str, Any], index: int | None = None) -> None:
    unit = r.get("unit") or ""
    sf = r.get("safety_factor")
    req = r.get("required_safety_factor")
    passed = r.get("pass")
    status = {True: ("pass", "pass"), False: ("FAIL", "fail"), None: ("info", "info")}[passed]
    line = " ".join(x for x in (r.get("line") or "", r.get("component") or "") if x)
    attrs = {"quantity": r.get("quantity", ""), "line": r.get("line") or "", "condition": r.get("condition", ""),
             "case": r.get("case", ""), "sea_state": r.get("sea_state", ""), "analysis": r.get("analysis", "")}
    if index is not None:
        attrs["check"] = str(index)
    t.add([r.get("condition", ""), r.get("case", ""), r.get("sea_state", ""), r.get("analysis", ""), line,
           (r.get("quantity") or "").replace("_", " "), r.get("statistic") or "", cell(r.get("n_seeds")),
           cell(r.get("value"), unit), cell(r.get("capacity"), unit), cell(r.get("utilisation"), digits=3),
           cell(sf, digits=3), cell(req, digits=3), text_cell(status[0], cls=f"tag {status[1]}"),
           short_flags(r.get("flags") or [])], **attrs)


def short_flags(flags: list[str]) -> str:
    """The flags' names without their details (``short_run(400 s < 10800 s)`` -> ``short_run``), each once.

    The details are in the table of flags below the governing rows, and in checks.csv.
    """
    return ", ".join(dict.fromkeys(f.split("(", 1)[0].strip() for f in flags))


def _csv_rows(rows: list[dict[str, str]]) -> list[dict[str, Any]]:
    """``checks.csv`` rows typed as in ``checks.json`` (numbers, pass true/false/empty, flags as a list)."""
    out = []
    for r in rows:
        d: dict[str, Any] = dict(r)
        for k in ("value", "capacity", "utilisation", "safety_factor", "required_safety_factor", "n_seeds"):
            v = (r.get(k) or "").strip()
            try:
                d[k] = None if v == "" else (v if v in ("inf", "-inf") else float(v))
            except ValueError:
                d[k] = v
        d["pass"] = {"true": True, "false": False}.get((r.get("pass") or "").strip().lower())
        d["flags"] = [f.strip() for f in (r.get("flags") or "").split(";") if f.strip()]
        out.append(d)
    return out


def verdict_section(results) -> Section:
    """The verdict of ``checks.json`` (the design checks): overall, governing rows, flags, every row.

    Without ``checks.json`` the rows of ``checks.csv`` are shown (no governing rows); without either,
    one line says there are no design checks in this run.
    """
    sec = Section("verdict", "The verdict: design checks")
    doc = results.checks
    if doc is None and results.checks_table is not None:
        rows = _csv_rows(results.checks_table)
        failed = [r for r in rows if r["pass"] is False]
        doc = {"verdict": "FAIL" if failed else "PASS", "n_failed": len(failed),
               "n_checks": sum(r["pass"] is not None for r in rows), "n_reported": sum(r["pass"] is None for r in rows),
               "n_flagged": sum(bool(r["flags"]) for r in rows), "rule": "see checks.csv", "mooring": "?",
               "governing": [], "rows": rows,
               "warnings": ["checks.json is absent: the verdict is read from checks.csv (no governing rows)"]}
    if doc is None:
        sec.blocks.append(Missing("No design checks in this run (checks.json and checks.csv are absent). "
                                  "`moorsim check RESULTS_DIR` computes them from the saved results."))
        return sec
    verdict = doc.get("verdict") or ("PASS" if doc.get("passed") else "FAIL")
    sec.summary = verdict
    sec.blocks.append(Note(
        f"{verdict}: {doc.get('n_failed', 0)} of {doc.get('n_checks', 0)} checks fail; "
        f"{doc.get('n_reported', 0)} values reported without a limit; {doc.get('n_flagged', 0)} rows carry validity "
        f"flags. Rule: {doc.get('rule', '?')}, {doc.get('mooring', '?')} mooring"
        + (f", consequence class {doc['consequence_class']}" if doc.get("consequence_class") else "") + ".",
        cls="verdict " + ("pass" if verdict == "PASS" else "fail")))
    gov = Table("Governing checks (largest utilisation per condition and quantity)", VERDICT_COLUMNS,
                id="verdict-governing")
    for r in doc.get("governing", []):
        _check_row(gov, r)
    sec.blocks.append(gov)
    counts: dict[str, int] = {}
    for r in doc.get("rows", []):
        for f in r.get("flags") or []:
            counts[f] = counts.get(f, 0) + 1
    if counts:
        t = Table("Validity flags (signs that a result is not a valid design result), in full", ["flag", "rows"],
                  id="verdict-flags")
        for f, n in sorted(counts.items()):
            t.add([f, cell(n)])
        sec.blocks.append(t)
    for w in doc.get("warnings", []):
        sec.blocks.append(Note(f"Warning: {w}", cls="warning"))
    rows = Table(f"Every check ({len(doc.get('rows', []))} rows of checks.csv)", VERDICT_COLUMNS, id="verdict-rows",
                 collapsed=len(doc.get("rows", [])) > 20)
    for i, r in enumerate(doc.get("rows", [])):
        _check_row(rows, r, index=i)
    sec.blocks.append(rows)
    return sec


def finite(v) -> float | None:
    try:
        x = float(v)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None
