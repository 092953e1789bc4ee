"""The main job: run every analysis a case asks for and write one results folder.

Layout of the folder::

    summary.json            everything in numbers (per variant), readable by scripts
    statics.nc, profiles.nc, restoring.nc   (base case)
    profiles.png, restoring.png
    variants/<name>/...     the same for each variant
    variants.png            restoring curves of all variants overlaid
    frequency/...           frequency-domain results, when the case asks for them
    time_domain/<sea>/...   coupled time-domain runs (one netCDF + JSON per condition and seed)
    hydro/mesh_convergence.csv, .md   GCI of the BEM mesh (when ``hydro.mesh_convergence`` is given)
    case.yaml               the case as it ran (what post-processing reads back)
    case_source.<ext>       the case file as written, comments included (its statement of what was assumed)
    paper/                  tables in the layout of reference documents (analyses.paper_tables)
    fatigue/                the scatter sea states of design.fatigue (moorsim.jobs.fatigue)
    checks.csv, checks.json the verdict: design checks from the saved results (moorsim.verdict)
    report.html             the HTML report of all of the above (moorsim.report.html), written last

:mod:`moorsim.results` reads the folder back.

Every independent piece runs as a task (:mod:`moorsim.batch`: in process or on a
Dask cluster); a task that fails is recorded with its error, the others still run
and are written (nothing computed is lost). ``moorsim.log`` logs every task, warning
and failure. ``summary["failures"]``
lists every part that failed, one line each (:func:`failures`); ``moorsim run`` exits
non-zero when it is not empty.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any, Callable

import xarray as xr

from moorsim.analysis.json_io import dump_json
from moorsim.case.schema import Case
from moorsim.errors import MoorsimError
from moorsim.report.figures import plot_variant_curves


def run_case(case: Case, out_dir: str | Path, progress: Callable[[str], None] | None = None,
             base_dir: str | Path | None = None, *, workers: int | None = 1, scheduler: str | None = None,
             monitor: Any = None, source: str | Path | None = None, report: bool = True) -> dict:
    """Run the case and its variants; write the results folder; return the summary.

    ``base_dir`` is the folder that relative paths in the case (mesh files,
    hydrodynamic databases) are taken from: the case file's folder.

    Every independent piece is a task (:mod:`moorsim.jobs.plan`): the statics of the
    base case and of each variant, each hydrodynamic database, the frequency domain of
    each case, each time-domain run and decay test. ``workers`` worker processes run
    them on a local Dask cluster (``None``: one per core; ``1``: in process, one after
    another); ``scheduler`` is the address of a running Dask cluster to use instead.
    ``monitor`` (:class:`moorsim.batch.monitor.Monitor`) shows the progress; by default
    nothing is shown and everything is logged to ``OUT/moorsim.log``. Post-processing
    (tables, figures over several runs, paper tables) runs once, after the tasks, from
    the results folder. A failed task is recorded in ``summary.json`` and the others
    complete; if the statics of the base case failed, :class:`~moorsim.errors.MoorsimError`
    is raised after everything else is written.

    ``source`` is the case file: it is copied as written (comments included) to
    ``case_source.<ext>``, where the report reads what the case says was assumed or
    reconstructed. ``report``: write ``report.html`` last (after the verdict); a report
    that fails is recorded in ``summary["report"]`` (status ``failed``) and is not one of
    the ``failures``: every result is already on disk, and ``moorsim report`` can try again.
    """
    from moorsim.batch.cluster import wait_closed
    from moorsim.batch.monitor import Monitor
    from moorsim.batch.outcome import capture_logs
    from moorsim.case.yaml_io import write_yaml
    from moorsim.report.paper import check_paper_tables

    check_paper_tables(case)  # a bad table request fails before hours of physics, not after
    out = Path(out_dir).resolve()  # workers elsewhere need absolute paths
    out.mkdir(parents=True, exist_ok=True)
    write_yaml(case, out / "case.yaml")
    _copy_source(source, out)
    say = progress or (lambda msg: None)
    mon = monitor if monitor is not None else Monitor(out / "moorsim.log", quiet=True)
    own_monitor = monitor is None
    try:
        with capture_logs(_DriverSink(mon)):
            try:
                summary = _run_batch(case, out, say, base_dir, workers, scheduler, mon)
            finally:
                wait_closed()  # a local cluster shuts down while the results are post-processed
    finally:
        if own_monitor:
            mon.close()
    if report:  # last: it reads everything above, and a failure of its own loses nothing
        say(f"{case.name}: HTML report")
        summary["report"] = _write_report(out)
        dump_json(summary, out / "summary.json")
    base = summary.get("base", {})
    if base.get("status") == "failed":
        raise MoorsimError(f"{case.name}: statics of the base case failed: {base.get('error')}")
    return summary


class _DriverSink(list):
    """Log records of the driver (outside tasks) go straight to the monitor."""

    def __init__(self, monitor: Any) -> None:
        super().__init__()
        self.monitor = monitor

    def append(self, rec: dict) -> None:  # type: ignore[override]
        self.monitor.record(rec, "driver")


def _run_batch(case: Case, out: Path, say: Callable[[str], None], base_dir: str | Path | None,
               workers: int | None, scheduler: str | None, mon: Any) -> dict:
    """Plan every task, run them, then assemble the summary and post-process."""
    from moorsim.batch.cluster import TaskSpec, open_executor
    from moorsim.jobs.plan import Plan, weight
    from moorsim.jobs.tasks import statics_task

    plan = Plan(base_dir=None if base_dir is None else str(Path(base_dir).resolve()))
    summary: dict = {"case": case.name, "description": case.description}
    plan.add(TaskSpec("statics:base", statics_task, (case, str(out), ""), label=f"{case.name}: statics",
                      kind="statics", weight=weight("statics")))
    variants: list[tuple[Any, Case | None, str]] = []  # (variant, its case, error)
    for var in case.analyses.variants:
        try:
            vcase = case.with_variant(var.name)
        except Exception as exc:  # record and go on: one variant never sinks the others
            variants.append((var, None, str(exc)))
            continue
        variants.append((var, vcase, ""))
        plan.add(TaskSpec(f"statics:{var.name}", statics_task, (vcase, str(out / "variants" / var.name), var.name),
                          label=f"{case.name}: variant {var.name}, statics", kind="statics", weight=weight("statics")))
    freq_plan = None
    if case.analyses.frequency is not None:
        try:
            freq_plan = _plan_frequency(case, variants, out / "frequency", plan)
        except Exception as exc:  # the frequency domain cannot start: say why, run the rest
            summary["frequency"] = {"status": "failed", "error": str(exc)}
    td_plan = None
    if case.analyses.time_domain is not None:
        from moorsim.jobs.time_domain import plan_time_domain

        try:
            td_plan = plan_time_domain(case, out / "time_domain", plan)
        except Exception as exc:
            summary["time_domain"] = {"status": "failed", "error": str(exc)}
    say(f"{case.name}: {len(plan)} tasks")
    with open_executor(workers, scheduler, plan.parallel_width()) as ex:
        mon.start(plan.tasks, f"on {ex.description}")
        outcomes = ex.run(plan.tasks, mon)
    mon.phase(f"{case.name}: post-processing")
    say(f"{case.name}: post-processing")
    base = outcomes["statics:base"]
    curves: dict[str, xr.Dataset] = {}
    if base.ok:
        summary["base"], rest = base.value
        if rest is not None:
            curves["base"] = rest
    else:
        summary["base"] = {"case": case.name, "label": case.name, "status": "failed", "error": base.error}
    entries = []
    for var, vcase, error in variants:
        entry: dict = {"name": var.name, "set": var.set}
        o = outcomes.get(f"statics:{var.name}")
        if o is not None and o.ok:
            vsum, vrest = o.value
            entry.update(vsum)
            entry["status"] = "ok"
            if vrest is not None:
                curves[var.name] = vrest
        else:
            entry["status"] = "failed"
            entry["error"] = error or (o.error if o is not None else "did not run")
        entries.append(entry)
    summary["variants"] = entries
    if freq_plan is not None:
        _part(summary, "frequency", lambda: _assemble_frequency(case, freq_plan, outcomes, out / "frequency"))
    if td_plan is not None:
        from moorsim.jobs.time_domain import assemble_time_domain

        _part(summary, "time_domain", lambda: assemble_time_domain(td_plan, outcomes))
    if len(curves) > 1:
        summary["variants_figure"] = str(plot_variant_curves(curves, out / "variants.png",
                                                              title=f"{case.name}: restoring curves by variant"))
    summary["tasks"] = _task_counts(plan, outcomes)
    # parts not yet split into tasks: they run here, in process, after the batch
    if case.hydro is not None and case.hydro.mesh_convergence is not None:
        _run_part(summary, "mesh_convergence", f"{case.name}: BEM mesh convergence (GCI)", say, out,
                  lambda: _mesh_convergence(case, out / "hydro", base_dir))
    if case.design is not None and case.design.fatigue is not None:
        from moorsim.jobs.fatigue import run_fatigue_sea_states

        _run_part(summary, "fatigue", f"{case.name}: fatigue sea states", say, out,
                  lambda: run_fatigue_sea_states(case, out / "fatigue", base_dir=base_dir, progress=say))
    summary["family_figures"] = _family_figures(case, out, curves)
    dump_json(summary, out / "summary.json")
    if case.analyses.paper_tables:
        _run_part(summary, "paper_tables", f"{case.name}: paper-layout tables", say, out,
                  lambda: _paper_tables(case, out))
    _run_part(summary, "verdict", f"{case.name}: verdict (design checks)", say, out, lambda: _verdict(out))
    summary["failures"] = failures(summary)
    dump_json(summary, out / "summary.json")
    return summary


def _copy_source(source: str | Path | None, out: Path) -> None:
    """The case file as written next to ``case.yaml`` (old copies of another format removed)."""
    for old in out.glob("case_source.*"):
        old.unlink()
    if source is None:
        return
    src = Path(source)
    if src.is_file():
        (out / f"case_source{src.suffix.lower() or '.txt'}").write_bytes(src.read_bytes())


def _write_report(out: Path) -> dict:
    """``report.html`` of the folder just written; a failure is returned, never raised (results are on disk)."""
    try:
        from moorsim.report.html import write_report

        return {"status": "ok", "file": str(write_report(out))}
    except Exception as exc:  # the report is the last step: it never loses the run
        return {"status": "failed", "error": f"{type(exc).__name__}: {exc}"}


def failures(summary: dict) -> list[str]:
    """Every part of a :func:`run_case` summary that failed, as ``"<what>: <error>"`` lines.

    Parts: statics variants; the frequency analysis, its sea states and its variants;
    the time-domain analysis, its sea states (a failed run fails its sea state), their
    decay tests, its variants and its summary tables; the BEM mesh convergence; the fatigue
    analysis and its sea states; the paper-layout tables.
    """
    out: list[str] = []

    def failed(entry: object) -> bool:
        return isinstance(entry, dict) and entry.get("status") == "failed"

    def first_line(entry: dict) -> str:
        return str(entry.get("error", "")).splitlines()[0] if entry.get("error") else "failed"

    def seas(part: object, what: str) -> None:
        for sea in part.get("sea_states", []) if isinstance(part, dict) else []:
            if failed(sea):
                out.append(f"{what} sea state {sea.get('name')!r}: {first_line(sea)}")
            for test in sea.get("decay", []) if isinstance(sea, dict) else []:
                if failed(test):
                    out.append(f"{what} sea state {sea.get('name')!r} decay test {test.get('dof')}: "
                               f"{first_line(test)}")

    def part(entry: object, what: str) -> bool:
        """Record ``entry`` as ``what`` if it failed; whether it is a part to look inside."""
        if failed(entry):
            out.append(f"{what}: {first_line(entry)}")  # type: ignore[arg-type]
            return False
        return isinstance(entry, dict)

    for v in summary.get("variants", []):
        part(v, f"variant {v.get('name')!r}")
    freq = summary.get("frequency")
    if part(freq, "frequency domain"):
        seas(freq.get("base"), "frequency domain")
        for v in freq.get("variants", []):
            if part(v, f"frequency domain variant {v.get('label')!r}"):
                seas(v, f"frequency domain variant {v.get('label')!r}")
    td = summary.get("time_domain")
    if part(td, "time domain"):
        seas(td, "time domain")
        for v in td.get("variants", []):
            # a variant whose sea states ran is judged by them
            if (isinstance(v, dict) and "sea_states" in v) or part(v, f"time domain variant {v.get('name')!r}"):
                seas(v, f"time domain variant {v.get('name')!r}")
        if td.get("summary_error"):
            out.append(f"time domain summary tables: {str(td['summary_error']).splitlines()[0]}")
    part(summary.get("mesh_convergence"), "BEM mesh convergence")
    fat = summary.get("fatigue")
    if part(fat, "fatigue"):
        seas(fat.get("time_domain"), "fatigue")
    paper = summary.get("paper_tables")
    if part(paper, "paper tables"):
        for t in paper.get("tables", []):
            part(t, f"paper table {t.get('name')!r}")
    part(summary.get("verdict"), "verdict")
    return out


def _verdict(out: Path) -> dict:
    """The design checks of the results just written (``checks.csv``, ``checks.json``; :mod:`moorsim.verdict`)."""
    from moorsim.verdict import compute_verdict, write_verdict

    v = compute_verdict(out)
    files = write_verdict(v, out)
    doc = v.document()
    return {"status": "ok", "verdict": doc["verdict"], "n_checks": doc["n_checks"], "n_failed": doc["n_failed"],
            "warnings": doc["warnings"], "files": [str(f) for f in files]}


def _mesh_convergence(case: Case, folder: Path, base_dir: str | Path | None) -> dict:
    """The GCI table of the case's BEM mesh (``hydro.mesh_convergence``), as CSV and Markdown."""
    from moorsim.analysis.mesh_convergence import mesh_convergence
    from moorsim.hydro.mesh_convergence import write_gci_table

    mc = case.hydro.mesh_convergence
    rows = mesh_convergence(case, mc.panel_sizes, mc.omega, heading_deg=mc.heading_deg, base_dir=base_dir)
    paths = write_gci_table(rows, folder)
    worst = max((r.get("gci_fine_pct", float("nan")) for r in rows), default=float("nan"))
    return {"status": "ok", "tables": [str(p) for p in paths], "rows": len(rows), "largest_gci_fine_pct": worst}


def _task_counts(plan: Any, outcomes: dict) -> dict:
    """How many tasks of each kind ran and failed (``summary.json`` ``tasks``)."""
    counts: dict = {"total": len(plan.tasks), "failed": 0, "by_kind": {}}
    for t in plan.tasks:
        o = outcomes.get(t.key)
        k = counts["by_kind"].setdefault(t.kind, {"total": 0, "failed": 0})
        k["total"] += 1
        if o is None or not o.ok:
            k["failed"] += 1
            counts["failed"] += 1
    return counts


def _plan_frequency(case: Case, variants: list, out: Path, plan: Any) -> dict:
    """Frequency-domain tasks of the base case and each variant (after their databases)."""
    from moorsim.batch.cluster import TaskSpec
    from moorsim.jobs.plan import weight
    from moorsim.jobs.tasks import frequency_task
    from moorsim.analysis.json_io import safe_name

    keys = {}
    for label, vcase, folder in [(None, case, out)] + [(v.name, vc, out / "variants" / safe_name(v.name))
                                                      for v, vc, _ in variants if vc is not None]:
        tag = case.name if label is None else f"{case.name} / {label}"
        db = plan.database(vcase, tag)
        key = f"frequency:{label or ''}"
        plan.add(TaskSpec(key, frequency_task, (vcase, str(folder), label or "", plan.base_dir),
                          {"figures": label is None}, deps={"db": db}, label=f"{tag}: frequency domain",
                          kind="frequency",
                          weight=weight("frequency", len(vcase.analyses.frequency.sea_states) if vcase.analyses.frequency
                                        else 1, figures=label is None)))
        keys[label] = key
    return {"keys": keys, "variants": [(v, vc, err) for v, vc, err in variants]}


def _assemble_frequency(case: Case, fplan: dict, outcomes: dict, out: Path) -> dict:
    """``summary['frequency']`` as :func:`~moorsim.jobs.frequency.run_frequency_variants` gives it."""
    from moorsim.jobs.frequency import frequency_variant_figures, write_frequency_variants

    base = outcomes[fplan["keys"][None]]
    if not base.ok:
        return {"status": "failed", "error": base.error}
    result: dict = {"base": base.value, "variants": []}
    for var, vcase, error in fplan["variants"]:
        o = outcomes.get(fplan["keys"].get(var.name, ""))
        if o is not None and o.ok:
            entry = dict(o.value)
            entry["status"] = "ok"
        else:
            entry = {"label": var.name, "status": "failed", "error": error or (o.error if o else "did not run")}
        result["variants"].append(entry)
    result["figures"] = frequency_variant_figures(case, out)
    return write_frequency_variants(result, out)


def _part(summary: dict, key: str, build: Callable[[], dict]) -> None:
    """Post-processing of one analysis into ``summary[key]``; a failure is recorded."""
    try:
        summary[key] = build()
    except Exception as exc:  # the tasks' files are on disk; say what failed
        summary[key] = {"status": "failed", "error": str(exc)}


def _paper_tables(case: Case, out: Path) -> dict:
    """The ``analyses.paper_tables`` of the case, from the results just written."""
    from moorsim.report.paper import write_paper_tables
    from moorsim.results import ResultsFolder

    index = write_paper_tables(ResultsFolder(out), case.analyses.paper_tables, out / "paper")
    return {"folder": str(out / "paper"),
            "tables": [{k: t[k] for k in ("name", "status", "files", "error") if k in t} for t in index["tables"]]}


def _run_part(summary: dict, key: str, what: str, say: Callable[[str], None], out: Path,
              run: Callable[[], dict]) -> None:
    """Run one analysis into ``summary[key]``; a failure is recorded, what is written stays."""
    say(what)
    try:
        summary[key] = run()
    except Exception as exc:  # keep the results already on disk; say what failed
        summary[key] = {"status": "failed", "error": str(exc)}
    dump_json(summary, out / "summary.json")


def _family_figures(case: Case, out: Path, curves: dict[str, xr.Dataset]) -> list[str]:
    """Restoring curves and static line shapes per family of variants (base case included)."""
    from moorsim.report.variant_families import plot_family_profiles, variant_families

    figs: list[str] = []
    try:
        for fam, names in variant_families(case.analyses.variants).items():
            fam_curves = {k: curves[k] for k in ["base", *names] if k in curves}
            if len(fam_curves) > 1:
                figs.append(str(plot_variant_curves(fam_curves, out / f"variants_{fam}.png",
                                                    title=f"{case.name}: restoring curves by {fam}")))
            profiles = {}
            for k in ["base", *names]:
                f = out / "profiles.nc" if k == "base" else out / "variants" / k / "profiles.nc"
                if f.is_file():
                    with xr.open_dataset(f) as ds:
                        profiles[k] = ds.load()
            if len(profiles) > 1:
                figs.append(str(plot_family_profiles(profiles, out / f"profiles_{fam}.png",
                                                     title=f"{case.name}: static line shapes by {fam}")))
    except Exception as exc:  # figures only: the results are on disk
        figs.append(f"failed: {exc}")
    return figs
