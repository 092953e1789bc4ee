"""The case's coupled time-domain analysis inside ``moorsim run``.

For each sea state of ``analyses.time_domain`` (default: those of the frequency
analysis, else the case's environment) the waves are synthesised per seed, the
wind and current loads come from the body's coefficient tables, and
:func:`moorsim.analysis.time_domain.run.run_time_domain` runs every condition and
seed, writing each finished run at once (an interrupted run keeps them).

Each run and each decay test is an independent task (:mod:`moorsim.jobs.tasks`): this
module plans them (:func:`plan_time_domain`), and gathers what they wrote once
they are done (:func:`assemble_time_domain`).
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

from moorsim.analysis.json_io import safe_name
from moorsim.analysis.time_domain.case_tables import case_tension_samples, write_case_tables
from moorsim.case.schema import Case
from moorsim.case.sea_state import SeaState
from moorsim.errors import CaseError


def run_time_domain_case(case: Case, out_dir: str | Path, base_dir: str | Path | None = None,
                         progress: Callable[[str], None] | None = None, *, executor: Any = None,
                         monitor: Any = None) -> dict:
    """Run ``analyses.time_domain`` for every sea state (and the variants it names).

    Results go under ``out_dir/<sea state>/`` (variants: ``out_dir/variants/<name>/<sea state>/``);
    ``cases.csv``, ``cases_motion.csv`` and ``tension_boxes_cases.png`` in ``out_dir`` put every
    case (variant x sea state x condition x line model) side by side. With a load-case matrix
    (``time_domain.load_cases``) each of its sea states is a load case, and
    ``load_cases.nc`` / ``load_cases.csv`` gather them (:mod:`moorsim.batch.gather`).

    Every run is a task (:mod:`moorsim.batch`): ``executor`` runs them (default: in
    process, one after another); ``monitor`` (:class:`moorsim.batch.monitor.Monitor`)
    shows their progress.
    """
    from moorsim.batch.cluster import SerialExecutor
    from moorsim.batch.monitor import Monitor
    from moorsim.jobs.plan import Plan

    out = Path(out_dir).resolve()
    plan = Plan(base_dir=None if base_dir is None else str(Path(base_dir).resolve()))
    td = plan_time_domain(case, out, plan)
    mon = monitor or Monitor(quiet=True)
    mon.start(plan.tasks, "time domain")
    outcomes = (executor or SerialExecutor()).run(plan.tasks, mon)
    if monitor is None:
        mon.close()
    if progress is not None:
        progress(f"{case.name}: time-domain tables")
    return assemble_time_domain(td, outcomes)


@dataclass
class SeaPlan:
    """The runs of one case in one sea state (or load case), in the order they are reported."""

    name: str
    folder: Path
    runs: list[tuple[str, str]] = field(default_factory=list)  # (task key, run label)
    decay: list[tuple[str, Any]] = field(default_factory=list)  # (task key, DecaySpec)
    matrix: Any = None  # moorsim.batch.matrix.MatrixCase of a load case
    figures: str = ""  # the task drawing its figures ("" if none)


@dataclass
class CasePlan:
    """The time domain of the base case or of one variant."""

    label: str | None  # None: the base case
    case: Case | None
    folder: Path
    seas: list[SeaPlan] = field(default_factory=list)
    error: str = ""


@dataclass
class TimeDomainPlan:
    """Every time-domain task of a case, and where their results go."""

    case: Case
    out: Path
    cases: list[CasePlan] = field(default_factory=list)


def plan_time_domain(case: Case, out: Path, plan: Any) -> TimeDomainPlan:
    """Add the runs and decay tests of the base case and its time-domain variants to ``plan``."""
    cfg = case.analyses.time_domain
    if cfg is None:
        raise CaseError("analyses.time_domain: not given")
    out.mkdir(parents=True, exist_ok=True)
    names = _variant_names(case, cfg.variants)
    td = TimeDomainPlan(case=case, out=out)
    td.cases.append(_plan_one_case(case, out, plan, None))  # a bad base case fails the whole part
    for name in names:
        folder = out / "variants" / safe_name(name)
        try:
            td.cases.append(_plan_one_case(case.with_variant(name), folder, plan, name))
        except Exception as exc:  # record and go on: one variant never sinks the others
            td.cases.append(CasePlan(label=name, case=None, folder=folder, error=str(exc)))
    return td


def _plan_one_case(case: Case, out: Path, plan: Any, label: str | None) -> CasePlan:
    from moorsim.batch.cluster import TaskSpec
    from moorsim.jobs.plan import weight
    from moorsim.jobs.tasks import (DecayTask, RunTask, decay_task, floater_key, sea_figures_task,
                                    time_domain_run_task)

    cfg = case.analyses.time_domain
    if cfg is None:
        raise CaseError("analyses.time_domain: not given")
    if case.body is None or case.hydro is None:
        raise CaseError("analyses.time_domain: needs a body and a 'hydro' section (the floater's database)")
    tag = case.name if label is None else f"{case.name} / {label}"
    db = plan.database(case, tag)
    if not cfg.include_body_external_load:
        from moorsim.case.validation import case_from_dict

        data = case.to_dict()
        data["body"]["external_load"] = [0.0] * 6
        case = case_from_dict(data, source=f"{case.name} (time domain)")
    seas = list(cfg.sea_states) or case.sea_states() or [SeaState(name="calm")]
    if cfg.load_cases is not None:
        from moorsim.batch.matrix import expand_load_cases

        matrix = expand_load_cases(case, seas)
        jobs = [(mc.sea, [c for _, c in mc.conditions], mc) for mc in matrix]
    else:
        # a condition may name the sea states it runs in (e.g. damaged and transient in the survival sea only)
        jobs = [(sea, [c for c in cfg.conditions if c.sea_states is None or sea.name in c.sea_states], None)
                for sea in seas]
    cp = CasePlan(label=label, case=case, folder=out)
    models = cfg.line_models()
    n_lines = len(case.lines)
    for i, (sea, conditions, mc) in enumerate(jobs):
        sea_case = case
        if mc is not None and mc.body_yaw_deg is not None:  # weathervaning: the body faces the environment
            from moorsim.batch.matrix import with_body_yaw

            sea_case = with_body_yaw(case, mc.body_yaw_deg)
        sp = SeaPlan(name=sea.name, folder=out / safe_name(sea.name), matrix=mc)
        sp.folder.mkdir(parents=True, exist_ok=True)
        seen: set[str] = set()
        intact_keys: dict[tuple[str, int], str] = {}  # (line model, seed) -> the intact run's task
        for cond in conditions:
            for model in models:
                for seed in cfg.seeds:
                    run = (f"{cond.label}_seed{seed}" if len(models) == 1 else f"{cond.label}_{model}_seed{seed}")
                    if run in seen:  # two matrix conditions resolved to the same lines
                        continue
                    seen.add(run)
                    key = f"run:{label or ''}/{sea.name}/{run}"
                    run_case, run_cfg = _run_inputs(sea_case, cfg, model, cond, seed)
                    task = RunTask(key=key, case=run_case, config=run_cfg, sea=sea, condition=cond, seed=int(seed),
                                   label=run, folder=str(sp.folder), floater_key=floater_key(db, run_cfg, case.hydro))
                    cost = weight("run", cfg.duration / cfg.dt, model == "dynamic", n_lines)
                    deps = {"db": db}
                    if cond.kind == "intact":
                        intact_keys.setdefault((model, int(seed)), key)
                    elif cond.kind == "transient" and cond.break_at is not None \
                            and (model, int(seed)) in intact_keys:
                        # break_at intact_maximum: the break time comes from the intact run of this seed
                        deps["intact"] = intact_keys[(model, int(seed))]
                    plan.add(TaskSpec(key, time_domain_run_task, (task,), deps=deps,
                                      label=f"{tag} / {sea.name} / {run}", kind="run", weight=cost))
                    sp.runs.append((key, run))
        if i == 0:  # free decay runs without environment: once per case, reported with the first sea state
            for j, spec in enumerate(cfg.decay):
                key = f"decay:{label or ''}/{j}-{spec.dof}"
                decay_case, decay_cfg = _run_inputs(case, cfg, models[-1], None, None)
                task = DecayTask(key=key, case=decay_case, config=decay_cfg, spec=spec,
                                 floater_key=floater_key(db, decay_cfg, case.hydro))
                cost = weight("decay", spec.duration / cfg.dt, models[-1] == "dynamic", n_lines)
                plan.add(TaskSpec(key, decay_task, (task,), deps={"db": db}, label=f"{tag} / decay {spec.dof}",
                                  kind="decay", weight=cost))
                sp.decay.append((key, spec))
        if sp.runs or sp.decay:
            # its figures as a task: drawn on a worker once these runs are done, beside the others
            deps = {f"run_{k:05d}": key for k, (key, _) in enumerate(sp.runs)}
            deps.update({f"decay_{k:05d}": key for k, (key, _) in enumerate(sp.decay)})
            sp.figures = f"figures:{label or ''}/{sea.name}"
            plan.add(TaskSpec(sp.figures, sea_figures_task,
                              (case.name, str(sp.folder), cfg.discard, sea.name, cfg.allowable_tension), deps=deps,
                              label=f"{tag} / {sea.name}: figures", kind="figures", weight=weight("figures"),
                              raw_deps=True))
        cp.seas.append(sp)
    return cp


def _run_inputs(case: Case, cfg: Any, model: str, cond: Any, seed: int | None) -> tuple[Case, Any]:
    """The case and configuration of one run, holding only what the run depends on.

    The run's fingerprint hashes both: with the other seeds, conditions, sea states,
    load cases, variants and analyses left out, adding any of them to a case keeps the
    runs already done (a rerun reuses them).
    """
    from moorsim.case.analyses import Analyses

    upd: dict = {"lines": model, "decay": [], "sea_states": [], "load_cases": None, "variants": False,
                 "allowable_tension": None}
    if cond is not None:
        upd.update(conditions=[cond], seeds=[int(seed)])
    run_cfg = cfg.model_copy(update=upd)
    return case.model_copy(update={"analyses": Analyses(time_domain=run_cfg)}), run_cfg


def assemble_time_domain(td: TimeDomainPlan, outcomes: dict) -> dict:
    """The summary of the time domain (``time_domain.json``) from the finished tasks, and its tables.

    Post-processing only: the runs are on disk; this gathers their entries per sea state
    (comparison of line models, figures), then every case side by side, and the load-case
    dataset when the case has a matrix.
    """
    case, out = td.case, td.out
    cfg = case.analyses.time_domain
    summary: dict = {"sea_states": [], "variants": []}
    for cp in td.cases:
        if cp.label is None:
            summary["sea_states"] = [_sea_entry(cp.case, sp, outcomes, cfg.report_lines) for sp in cp.seas]
            continue
        entry: dict = {"name": cp.label}
        if cp.error:
            entry.update(status="failed", error=cp.error)
        else:
            entry["sea_states"] = [_sea_entry(cp.case, sp, outcomes, cfg.report_lines) for sp in cp.seas]
            entry["status"] = "ok" if all(s["status"] == "ok" for s in entry["sea_states"]) else "failed"
        summary["variants"].append(entry)
    _dump(summary, out / "time_domain.json")
    cases = [(case.name, _ok_runs(summary["sea_states"]))] + [(v["name"], _ok_runs(v.get("sea_states", [])))
                                                             for v in summary["variants"]]
    try:
        summary.update(write_case_tables(cases, out, cfg.report_lines, cfg.allowable_tension))
        fig = _case_boxes_figure(cases, out / "tension_boxes_cases.png", cfg.discard, cfg.allowable_tension,
                              title=f"{case.name}: fairlead tension per case", lines=cfg.report_lines)
        summary["figures"] = [str(fig)] if fig is not None else []
    except Exception as exc:  # the runs are on disk; only the summary of them failed
        summary["summary_error"] = str(exc)
    if cfg.load_cases is not None:
        summary["load_cases"] = {"index": [sp.matrix.index_entry() for cp in td.cases if cp.label is None
                                           for sp in cp.seas if sp.matrix is not None],
                                 "table": cfg.load_cases.table is not None}
        _dump(summary, out / "time_domain.json")
        try:
            from moorsim.batch.gather import write_load_cases

            summary["load_cases"].update(write_load_cases(out, case))
        except Exception as exc:  # the runs are on disk; only their gathering failed
            summary["load_cases"]["error"] = f"{type(exc).__name__}: {exc}"
    _clean_partials(td)
    _dump(summary, out / "time_domain.json")
    return summary


def _ok_runs(seas: list[dict]) -> list[dict]:
    """Sea-state entries for the tables: the finished runs of each, even where another run failed."""
    return [dict(s, status="ok") if s.get("runs") else s for s in seas]


def _sea_entry(case: Case, sp: SeaPlan, outcomes: dict, report_lines: list[str] | None) -> dict:
    """One sea state's entry: its runs (in order), decay tests, line-model comparison and figures."""
    from moorsim.analysis.time_domain.comparison import compare_line_models, write_comparison

    cfg = case.analyses.time_domain
    entry: dict = {"name": sp.name}
    runs, failed = [], []
    for key, run in sp.runs:
        o = outcomes.get(key)
        if o is not None and o.ok:
            runs.append(o.value)
        else:
            failed.append({"run": run, "error": o.error if o is not None else "did not run"})
    decay = []
    for key, spec in sp.decay:
        o = outcomes.get(key)
        if o is not None and o.ok:
            decay.append(o.value)
        else:
            decay.append({"dof": spec.dof, "offset": spec.offset, "status": "failed",
                          "error": o.error if o is not None else "did not run"})
    entry["runs"] = runs
    entry["decay"] = decay
    rad = next((r["radiation"] for r in runs if r.get("radiation")), None)
    if rad is not None:
        entry["radiation"] = rad
    if len(cfg.line_models()) > 1 and runs:
        entry["comparison"] = compare_line_models(runs, report_lines)
        write_comparison(entry["comparison"], sp.folder / "static_vs_dynamic.csv")
    if sp.matrix is not None:
        entry["load_case"] = sp.matrix.index_entry()
    if failed:
        entry["status"] = "failed"
        entry["error"] = (f"{len(failed)} of {len(sp.runs)} runs failed: "
                          + "; ".join(f"{f['run']}: {f['error']}" for f in failed[:3])
                          + ("; ..." if len(failed) > 3 else ""))
        entry["failed_runs"] = failed
    else:
        entry["status"] = "ok"
    fo = outcomes.get(sp.figures) if sp.figures else None
    if fo is not None and fo.ok:  # drawn on a worker as soon as the runs were done
        entry.update(fo.value)
        return entry
    from moorsim.jobs.sea_figures import sea_figures_entry

    entry.update(sea_figures_entry(case.name, runs, decay, sp.folder, cfg.discard, sp.name, cfg.allowable_tension))
    return entry


def _clean_partials(td: TimeDomainPlan) -> None:
    """Remove what killed workers left of unfinished runs (the runs were done again elsewhere)."""
    import shutil

    from moorsim.jobs.tasks import PARTIAL

    for cp in td.cases:
        for sp in cp.seas:
            shutil.rmtree(sp.folder / PARTIAL, ignore_errors=True)


def _variant_names(case: Case, selection: bool | list[str]) -> list[str]:
    """Names of the variants the time domain runs, checked against the case's."""
    known = [v.name for v in case.analyses.variants]
    if selection is False:
        return []
    if selection is True:
        return known
    unknown = [n for n in selection if n not in known]
    if unknown:
        raise CaseError(f"analyses.time_domain.variants: unknown variant(s) {unknown}; the case has {known}")
    return list(selection)


def _dump(summary: dict, path: Path) -> None:
    path.write_text(json.dumps(summary, indent=1, default=str))


def _case_boxes_figure(cases: list[tuple[str, list[dict]]], path: Path, discard: float,
                       allowable: float | None = None, title: str = "", lines: list[str] | None = None
                       ) -> Path | None:
    """Box plots of each line's tension per case (the samples of
    :func:`moorsim.analysis.time_domain.case_tables.case_tension_samples`); None if no data."""
    from moorsim.report.time_domain_figures import plot_case_tension_boxes

    samples = case_tension_samples(cases, discard, lines)
    if not samples:
        return None
    return plot_case_tension_boxes(samples, path, title=title, allowable=allowable)
