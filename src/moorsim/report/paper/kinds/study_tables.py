"""Paper-layout tables of parametric studies: tension maxima per case, RAO reduction, touchdown lengths.

Written for the floating-PV study of MISSION.md case C (four line lengths x three
headings; maximum tension per line against an allowable, taken as the largest
outlier of each box plot; the moored/free RAO reduction per DOF; the touchdown
length per line length against the paper's Table 4), in terms any parametric
study can use:

``tension_maxima``
    Rows: case (base or variant) x sea state; columns: the maximum fairlead tension
    of each line, the largest of them and its ratio to the allowable. "Maximum" by
    the box-plot rule (:mod:`moorsim.report.box_statistics`: the largest outlier
    beyond the 1.5 IQR whisker, else the whisker) or the plain sample maximum, over
    the retained samples (``t >= discard``) of each run; with several seeds the mean
    of the per-seed maxima.
``rao_reduction``
    Rows: case x DOF; per heading the peak of the free-floating and of the moored
    RAO over the BEM frequencies and the reduction ``1 - moored/free`` (%).
``touchdown_lengths``
    Rows: case; the line length, the grounded length of the lines at the still-water
    equilibrium (the largest over the lines), the document's value and the difference.
"""
from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from moorsim.conventions import DOF_NAMES, ROTATIONAL_DOFS
from moorsim.errors import ResultsError
from moorsim.report.box_statistics import box_statistics

from ..kind import table_kind
from ..table import Table


class _Options(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)

    cases: list[str] | None = Field(default=None, description="case labels (base, variant names); default all")
    case_labels: dict[str, str] = Field(default_factory=dict, description="display name of a case label")


class TensionMaximaOptions(_Options):
    """Options of ``tension_maxima``."""

    sea_states: list[str] | None = None
    sea_labels: dict[str, str] = Field(default_factory=dict)
    lines: list[str] | None = None
    condition: str = "intact"
    lines_model: str | None = None
    rule: Literal["largest_outlier", "maximum"] = "largest_outlier"
    allowable: float | None = Field(default=None, gt=0.0, description="N; default the case's allowable_tension")
    unit: Literal["N", "kN"] = "kN"


class RaoReductionOptions(_Options):
    """Options of ``rao_reduction``: the sea state of each heading (deg, as text keys) or one for all."""

    sea_state: str | None = None
    sea_state_by_heading: dict[str, str] = Field(default_factory=dict)
    headings_deg: list[float] | None = None
    dofs: list[Literal["surge", "sway", "heave", "roll", "pitch", "yaw"]] = Field(
        default_factory=lambda: list(DOF_NAMES))


class TouchdownOptions(_Options):
    """Options of ``touchdown_lengths``."""

    state: Literal["equilibrium", "initial"] = "equilibrium"


def _labels(results, opts: _Options, available: list[str]) -> list[str]:
    if opts.cases is None:
        return available
    missing = [c for c in opts.cases if c not in available]
    if missing:
        raise ResultsError(f"case(s) {missing} not in the results; they have {available}")
    return list(opts.cases)


def _show(opts: _Options, label: str) -> str:
    return opts.case_labels.get(label, label)


@table_kind("tension_maxima", TensionMaximaOptions)
def tension_maxima(results, spec, opts: TensionMaximaOptions) -> list[Table]:
    """Maximum fairlead tension per line, case and sea state, and its ratio to the allowable."""
    runs = results.runs(condition=opts.condition)
    if opts.lines_model is not None:
        runs = [r for r in runs if r.lines_model == opts.lines_model]
    if not runs:
        raise ResultsError(f"no time-domain runs (condition {opts.condition!r}, line model {opts.lines_model!r}) "
                           f"in {results.path}")
    labels = _labels(results, opts, list(dict.fromkeys(r.case for r in runs)))
    seas = opts.sea_states or list(dict.fromkeys(r.sea_state for r in runs))
    allowable = opts.allowable
    if allowable is None:
        td = results.case.analyses.time_domain
        allowable = td.allowable_tension if td is not None else None
    scale = 1e3 if opts.unit == "kN" else 1.0
    lines: list[str] | None = opts.lines
    rows = []
    ref = spec.reference or {}
    seeds_seen = set()
    for lab in labels:
        for sea in seas:
            sel = [r for r in runs if r.case == lab and r.sea_state == sea]
            if not sel:
                continue
            per_seed: list[dict[str, float]] = []
            for run in sel:
                ds = run.open()
                discard = float(run.entry.get("statistics", {}).get("discard", 0.0))
                keep = ds["time"].values >= discard
                names = [str(v) for v in ds["line"].values]
                if lines is None:
                    lines = names
                vals = {}
                for ln in lines:
                    if ln not in names:
                        raise ResultsError(f"{run.nc_path}: no line {ln!r}; lines are {names}")
                    x = ds["tension"].sel(line=ln).values[keep]
                    b = box_statistics(x)
                    vals[ln] = b.maximum_by_outlier_rule if opts.rule == "largest_outlier" else b.maximum
                per_seed.append(vals)
                seeds_seen.add(len(sel))
            mx = {ln: float(np.mean([v[ln] for v in per_seed])) for ln in lines}
            top = max(mx.values())
            row = [_show(opts, lab), opts.sea_labels.get(sea, sea)] + [mx[ln] / scale for ln in lines]
            row += [top / scale, top / allowable if allowable else None]
            r_ref = ref.get(lab, {}).get(sea) if isinstance(ref.get(lab), dict) else None
            if ref:
                row.append(float(r_ref) if isinstance(r_ref, (int, float)) else None)
            rows.append(row)
    if not rows:
        raise ResultsError(f"no runs of cases {labels} in sea states {seas}")
    cols = ["case", "sea state"] + [f"{ln} max ({opts.unit})" for ln in lines] + [
        f"largest ({opts.unit})", "largest / allowable"] + (["paper: largest / allowable"] if ref else [])
    rule = ("the largest outlier of the box plot (beyond Q3 + 1.5 IQR), else the upper whisker"
            if opts.rule == "largest_outlier" else "the sample maximum")
    notes = [f"Maximum = {rule}, over the recorded samples after the start-up of each run.",
             f"Allowable {allowable / 1e3:.5g} kN." if allowable else "No allowable tension given."]
    if any(n > 1 for n in seeds_seen):
        notes.append("Several seeds: the mean of the per-seed maxima.")
    notes += list(spec.notes)
    return [Table(name=spec.name, title=spec.title or "Maximum fairlead tension per line and case", columns=cols,
                  rows=rows, source=spec.source, notes=notes)]


def _rao_units(dof: str) -> tuple[float, str]:
    return (180.0 / np.pi, "deg/m") if dof in ROTATIONAL_DOFS else (1.0, "m/m")


#: an RAO peak below this fraction of the largest peak at its heading (in the table's units, m/m
#: and deg/m) is not excited there: the sway of a hull symmetric about y = 0 in head seas is
#: 1e-16 m/m free and 1e-11 moored, and 1 - moored / free would read -4e7 %
NOT_EXCITED = 1e-6


@table_kind("rao_reduction", RaoReductionOptions)
def rao_reduction(results, spec, opts: RaoReductionOptions) -> list[Table]:
    """Peak of the free-floating and moored RAOs per DOF and heading, and the reduction by the mooring."""
    available = [lab for lab in results.case_labels() if results.frequency_sea_states(lab)]
    if not available:
        raise ResultsError(f"{results.path}: no frequency-domain results")
    labels = _labels(results, opts, available)
    by_heading: dict[float, str] = {float(k): v for k, v in opts.sea_state_by_heading.items()}
    rows = []
    heads: list[float] = []
    damped = False
    unexcited = False
    w = np.zeros(0)
    for lab in labels:
        seas = results.frequency_sea_states(lab)

        def sea_of(h: float) -> str:
            sea = by_heading.get(float(h), opts.sea_state or seas[0])
            if sea not in seas:
                raise ResultsError(f"case {lab!r}: no frequency-domain result of sea state {sea!r}; it has {seas}")
            return sea

        first = results.frequency(opts.sea_state or seas[0], lab)
        heads = opts.headings_deg or [float(h) for h in np.degrees(first["heading"].values)]
        w = first["omega_bem"].values
        data = {h: results.frequency(sea_of(h), lab) for h in heads}
        damped = damped or any("line_damping_bem" in d and bool(np.any(d["line_damping_bem"].values))
                               for d in data.values())
        peaks: dict[float, dict[str, tuple[float, float]]] = {}
        for h in heads:
            ds = data[h]
            hd = np.degrees(ds["heading"].values)
            dist = np.abs(((hd - h) + 180.0) % 360.0 - 180.0)
            j = int(np.argmin(dist))
            if dist[j] > 1e-6:
                raise ResultsError(f"heading {h} deg is not a BEM heading ({hd.tolist()})")
            peaks[h] = {}
            for dof in opts.dofs:
                f, _ = _rao_units(dof)
                k = DOF_NAMES.index(dof)
                peaks[h][dof] = (float(np.max(ds["rao_free_bem_amplitude"].values[:, j, k])) * f,
                                 float(np.max(ds["rao_moored_bem_amplitude"].values[:, j, k])) * f)
        largest = {h: max(max(p) for p in peaks[h].values()) for h in heads}  # per heading, over the DOFs
        for dof in opts.dofs:
            _, unit = _rao_units(dof)
            row: list = [_show(opts, lab), f"{dof} ({unit})"]
            for h in heads:
                free, moor = peaks[h][dof]
                excited = max(free, moor) > NOT_EXCITED * largest[h]
                unexcited = unexcited or not excited
                row += [free, moor, 100.0 * (1.0 - moor / free) if (free > 0 and excited) else None]
            rows.append(row)
    cols = ["case", "DOF"]
    for h in heads:
        cols += [f"free {h:g} deg", f"moored {h:g} deg", f"reduction {h:g} deg (%)"]
    notes = [f"Peak RAO amplitude over the BEM frequencies {w.min():.3g}-{w.max():.3g} rad/s; reduction = "
             "1 - moored peak / free peak.",
             "Moored: the mooring stiffness at the sea state's mean position"
             + (" and the lines' drag damping (frequency-domain lines)." if damped else "; no line damping.")]
    if unexcited:
        notes.append(f"Reduction '-': the heading does not excite that DOF (its free and moored peaks below "
                     f"{NOT_EXCITED:g} of the heading's largest, round-off of a symmetric hull): no ratio to take.")
    notes += list(spec.notes)
    return [Table(name=spec.name, title=spec.title or "RAO peaks, free and moored, and their reduction", columns=cols,
                  rows=rows, source=spec.source, notes=notes)]


@table_kind("touchdown_lengths", TouchdownOptions)
def touchdown_lengths(results, spec, opts: TouchdownOptions) -> list[Table]:
    """Grounded (touchdown) length of the lines per case at the static equilibrium, with the document's values."""
    labels = _labels(results, opts, results.case_labels())
    ref = spec.reference or {}
    rows = []
    for lab in labels:
        st = results.statics_summary(lab)
        part = st.get(opts.state) or st.get("initial")
        if part is None:
            raise ResultsError(f"case {lab!r}: no {opts.state!r} statics in summary.json")
        lines = part["lines"]
        grounded = {ln["name"]: float(ln["grounded_length"]) for ln in lines}
        case = results.case if lab == "base" else results.case.with_variant(lab)
        length = float(case.lines[0].length) if len(case.lines) else float("nan")
        top = max(grounded.values())
        paper = ref.get(lab)
        paper = float(paper) if isinstance(paper, (int, float)) else None
        rows.append([_show(opts, lab), length, top, min(grounded.values()), paper,
                     None if paper is None else top - paper,
                     max(float(ln["fairlead_tension"]) for ln in lines) / 1e3])
    cols = ["case", "line length (m)", "touchdown length, largest (m)", "smallest (m)", "paper (m)",
            "difference (m)", "fairlead tension (kN)"]
    notes = [f"Grounded length of each line at the {opts.state} static position (summary.json), largest and "
             "smallest over the lines."] + list(spec.notes)
    return [Table(name=spec.name, title=spec.title or "Touchdown length per case", columns=cols, rows=rows,
                  source=spec.source, notes=notes)]
