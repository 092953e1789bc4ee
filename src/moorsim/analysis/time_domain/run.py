"""Entry point of the coupled time-domain analysis: :func:`run_time_domain`.

One run per (condition, seed), each written to its own netCDF file as soon as
it finishes (an interrupted series keeps the finished runs; ``resume=True``
skips them if they were computed from the same inputs by the same code, see
:mod:`.fingerprint`), plus a JSON file of its statistics.  Free-decay tests of the
configuration run after them.
"""
from __future__ import annotations

import json
import logging
import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np
import xarray as xr

from moorsim.case.schema import Case
from moorsim.conventions import DOF_NAMES, dof_from_si
from moorsim.environment.current import Current
from moorsim.environment.waves import WaveComponents
from moorsim.environment.wind import Wind
from moorsim.errors import CaseError, MoorsimError
from moorsim.system.equilibrium import equilibrium
from moorsim.system.mooring_system import MooringSystem

from .break_time import resolve_break_time
from .comparison import compare_line_models, write_comparison
from .config import Condition, DecaySpec, TimeDomainConfig
from .constraints import check_decays, check_offset, run_free_index
from .coupling import CoupledSimulation, Environment
from .decay import decay_analysis
from .fingerprint import run_fingerprint
from .floater import Floater
from .hull_crossflow import HullCrossflow
from .hydrostatics import LinearHydrostatics
from .loads import FlowCoefficients, RotorThrust, WaveLoads
from .mooring import DynamicMooring, LinearMooring, QuasiStaticMooring, check_line_names
from .outputs import ChunkWriter, Recorder, fairlead_table, statistics, write_fairlead_table

LOG = logging.getLogger(__name__)

ProgressHook = Callable[[str, float, float], None]


@dataclass
class TimeDomainEnvironment:
    """The environment of a time-domain analysis, per seed.

    Attributes
    ----------
    waves : callable or WaveComponents or None
        ``seed -> WaveComponents`` (e.g. ``lambda s: irregular_waves(spec, depth, seed=s)``),
        or one fixed sea state for every seed.
    wind : Wind or None
    wind_coefficients : FlowCoefficients or None
    current : Current or None
    current_coefficients : FlowCoefficients or None
    rotor : RotorThrust or None
    """

    waves: Callable[[int], WaveComponents] | WaveComponents | None = None
    wind: Wind | None = None
    wind_coefficients: FlowCoefficients | None = None
    current: Current | None = None
    current_coefficients: FlowCoefficients | None = None
    rotor: RotorThrust | None = None

    def sea(self, seed: int) -> WaveComponents | None:
        if self.waves is None:
            return None
        return self.waves if isinstance(self.waves, WaveComponents) else self.waves(seed)


def build_floater(db: xr.Dataset, config: TimeDomainConfig, hydro: Any | None = None) -> Floater:
    """The floater of ``db`` with the configuration's radiation model and extra damping.

    ``hydro`` (the case's ``hydro`` section): its ``linear_damping`` and the diagonal of its
    ``quadratic_damping`` describe the hull (viscous damping the potential flow lacks) and
    apply in the time domain as in the frequency domain; ``config.linear_damping`` and
    ``config.quadratic_damping`` add to them.
    """
    bl = np.zeros((6, 6)) if config.linear_damping is None else np.asarray(config.linear_damping, float)
    bq = np.zeros(6) if config.quadratic_damping is None else np.asarray(config.quadratic_damping, float)
    if hydro is not None:
        bl = bl + hydro.linear_damping_matrix()
        q = hydro.quadratic_damping_matrix()
        if np.any(q - np.diag(np.diag(q))):
            raise CaseError("hydro.quadratic_damping: the time domain takes a diagonal quadratic damping "
                            f"(6 values), got off-diagonal terms {q.tolist()}")
        bq = bq + np.diag(q)
    return Floater.from_database(db, radiation=config.radiation, kernel_duration=config.kernel_duration,
                                 state_space_tol=config.state_space_tol, linear_damping=bl, quadratic_damping=bq)


def build_simulation(model: Case | MooringSystem, config: TimeDomainConfig, floater: Floater,
                     environment: TimeDomainEnvironment | None, db: xr.Dataset, condition: Condition, seed: int,
                     *, waves_on: bool = True, offset: np.ndarray | None = None
                     ) -> tuple[CoupledSimulation, np.ndarray, MooringSystem]:
    """Assemble one run: returns the simulation, the starting pose (6,) and the statics model.

    The run starts at the static equilibrium of the condition under the case's
    mean external load, plus ``offset`` (6,) (m, rad) if given (dynamic lines
    are built in their static shape at that starting pose); the environment is
    ramped in.
    """
    case = model if isinstance(model, Case) else None
    system = MooringSystem.from_case(case) if case is not None else model
    body = system.require_body("time-domain analysis")
    exclude: tuple[str, ...] = tuple(condition.lines) if condition.kind == "damaged" else ()
    check_line_names(system, list(exclude) + ([condition.line] if condition.line else []),
                     f"condition {condition.label!r}")
    x_eq = equilibrium(system, exclude=exclude) if config.start == "equilibrium" else system.reference_position()
    free = run_free_index(model, config)  # the DOFs not in it are held at x_eq (.constraints)
    check_offset(offset, free, "time-domain starting offset")
    x_start = x_eq if offset is None else x_eq + np.asarray(offset, dtype=float)
    ext = np.asarray(body.external_load, dtype=float)
    brk = dict(break_line=condition.line, break_time=condition.break_time,
               break_tension=condition.break_tension) if condition.kind == "transient" else {}
    if config.lines == "dynamic":
        if case is None:
            raise CaseError("lines: 'dynamic' needs the case (line properties); a MooringSystem alone allows "
                            "'quasi-static' or 'linear' lines")
        from moorsim.analysis.line_dynamics_case import build_dynamic_line, default_dt

        models = {ln.name: build_dynamic_line(case, system, i, x_start, config.line_segments)
                  for i, ln in enumerate(case.lines) if ln.name not in exclude}
        cur = None
        if environment is not None and environment.current is not None:
            cur = None  # ASSUMED: line drag in still water; the current acts on the hull only (see report)
        line_dt = config.line_dt
        if line_dt is None and config.line_scheme != "implicit" and models:
            # explicit schemes: sub-step at the axial-wave limit of the stiffest element
            line_dt = min(default_dt(m, config.line_scheme, []) for m in models.values())
        mooring = DynamicMooring(system, models, x_start, scheme=config.line_scheme, line_dt=line_dt,
                                 rho_inf=config.line_rho_inf,
                                 tol=config.coupling_tol, current=cur,
                                 snapshot=config.coupling_iterations > 1, **brk)
    elif config.lines == "quasi-static":
        mooring = QuasiStaticMooring(system, x_eq, exclude, **brk)
    else:
        if condition.kind == "transient":
            raise CaseError("lines: 'linear' cannot break a line; use 'quasi-static' or 'dynamic'")
        mooring = LinearMooring(system, x_eq, exclude)

    # the same restoring as the frequency domain: the case's hydrostatics only where the body has
    # them and the hydro section does not ask for the database's (hydro.hydrostatics, default
    # "database"); a bare MooringSystem brings its own
    hydro = case.hydro if case is not None else None
    if body.has_hydrostatics and (hydro is None or hydro.hydrostatics == "case"):
        # MooringSystem.hydrostatic_load: buoyancy - weight in heave, restoring about the initial position
        F_hs = np.zeros(6)
        F_hs[2] = body.buoyancy - body.weight
        hs = LinearHydrostatics(F_hs, body.hydrostatic_stiffness_body, body.initial_position)
    else:
        # the database's linear restoring about the equilibrium, balanced there
        F_bal = -(system.mooring_load(x_eq, exclude) + ext)
        if config.start == "initial":
            # released from its initial position: the hydrostatics balance heave, roll and
            # pitch there, nothing holds surge, sway or yaw
            F_bal[[0, 1, 5]] = 0.0
        hs = LinearHydrostatics(F_bal, floater.hydrostatic_stiffness, x_eq)
    hs_K = hs.stiffness

    env = Environment()
    if environment is not None:
        waves = environment.sea(seed) if waves_on else None
        if waves is not None:
            env.wave_loads = WaveLoads.from_database(db, waves, mean_position=x_eq, drift=config.drift)
            env.elevation = lambda t, w=waves, p=x_eq: w.elevation(t, float(p[0]), float(p[1]))
        if waves_on:
            env.wind, env.wind_coefficients, env.rotor = (environment.wind, environment.wind_coefficients,
                                                          environment.rotor)
            env.current, env.current_coefficients = environment.current, environment.current_coefficients
        env.wind_seed = int(seed)
    env.wave_drift_damping = config.wave_drift_damping
    if config.hull_crossflow is not None:
        hc = config.hull_crossflow
        env.hull_crossflow = HullCrossflow.box(hc.length, hc.x_aft, hc.draft, hc.drag_coefficient, strips=hc.strips,
                                               density=case.water.density if case is not None else 1025.0,
                                               mode=hc.mode)
    sim = CoupledSimulation(floater, mooring, hs, hs_K, ext, env, dt=config.dt, ramp=config.ramp,
                            radiation=config.radiation, follow_heading=config.follow_heading,
                            coupling_iterations=config.coupling_iterations, free_dofs=free,
                            line_solves=config.line_solves)
    sim.x_equilibrium = x_eq
    return sim, x_start, system


def _stats_json(st: xr.Dataset, line_names: list[str], free: list[int] | None = None) -> dict[str, Any]:
    """The run's statistics for its JSON: motions (translations m, rotations deg), fairlead
    tensions (N) and, for the DOFs held (not in ``free``), the constraint load (N, N m)."""
    out: dict[str, Any] = {"discard": st.attrs["discard"], "motion": {}, "lines": {}}
    for var in ("motion", "report_motion"):
        if f"{var}_mean" not in st:
            continue
        out.setdefault(var, {})
        for i, d in enumerate(DOF_NAMES):
            unit = "deg" if i >= 3 else "m"
            out[var][f"{d}_{unit}" if unit == "deg" else d] = {
                s: dof_from_si(d, float(st[f"{var}_{s}"].values[i])) for s in ("mean", "std", "max", "min")}
    for k, name in enumerate(line_names):
        out["lines"][name] = {s: float(st[f"tension_{s}"].values[k]) for s in ("mean", "std", "max", "min")}
    held = [i for i in range(6) if free is not None and i not in free]
    if held and "constraint_load_mean" in st:
        out["constraint_load"] = {DOF_NAMES[i]: {s: float(st[f"constraint_load_{s}"].values[i])
                                                 for s in ("mean", "std", "max", "min")} for i in held}
    return out


def report_point(model: Case | MooringSystem, config: TimeDomainConfig) -> np.ndarray | None:
    """Body coordinates (3,) of ``config.report_point`` (m); ``None`` for the reference point."""
    rp = config.report_point
    if isinstance(rp, str):
        if rp == "reference":
            return None
        body = model.body if isinstance(model, Case) else model.body
        if body is None:
            raise CaseError("analyses.time_domain.report_point = 'cog': the case has no body")
        return np.asarray(body.cog, dtype=float)
    return np.asarray(rp, dtype=float)


def heading_flags(time: np.ndarray, yaw: np.ndarray, t0: float, band_deg: float) -> list[str]:
    """``yaw_runaway`` flag if the heading ``yaw`` (rad) leaves ``mean +- band_deg`` after ``t0`` (s).

    The mean is over ``t >= t0``; the flag names the first time the band is left and the
    largest excursion.  Empty list when the heading stays in the band.
    """
    keep = np.asarray(time) >= t0
    if not np.any(keep):
        return []
    t, psi = np.asarray(time)[keep], np.asarray(yaw)[keep]
    dev = np.degrees(psi - float(np.mean(psi)))
    out = np.flatnonzero(np.abs(dev) > band_deg)
    if out.size == 0:
        return []
    return [f"yaw_runaway: heading left +-{band_deg:g} deg of its mean at t = {t[out[0]]:.0f} s "
            f"(largest excursion {float(np.max(np.abs(dev))):.0f} deg)"]


#: a staggered coupling error above this fraction of a line's mean tension flags the run
COUPLING_FORCE_FRACTION = 0.1


def coupling_flags(mooring: Any, mismatch: float, tension_mean: dict[str, float],
                   iterations: int, broken: dict | None = None, tol: float | None = None,
                   where: str = "") -> list[str]:
    """``coupling_error`` flag of a run with lumped-mass lines whose fairleads lagged the body.

    The lines are stepped with the predicted fairlead motion; the body step then corrects the
    pose, and the lines start the next step from where they were driven, ``mismatch`` (m, the
    run's largest) away from the body's fairlead. The line takes that jump on its fairlead
    element, of axial stiffness ``EA / l``: a force error ``EA / l * mismatch`` (N). Above
    :data:`COUPLING_FORCE_FRACTION` of the line's mean tension the error is of the size of the
    dynamic tension itself, and it feeds energy in: the run goes unstable (a 2-step tension
    oscillation growing into slack-snap; measured on a box barge on four 76 mm chains at dt
    0.2 s, Hs 2 m: mismatch 0.032 m, tension 300 -> 1100 kN; 2.6e-4 m and bounded in Hs 1 m).
    Empty for quasi-static lines; tension-table lines (no single EA) and lines that broke
    (``broken``: name -> time) are not judged. The remedy it names: coupling iterations down
    to the mismatch the line tolerates (``tol``: the run's ``coupling_tol``, m), or another dt.
    ``where``: when the largest mismatch was and how many steps ended above ``tol`` (put in the
    message after the mismatch).
    A smaller dt is not always better: the FPV float of case C (1.1 t on 9.5 mm wires) had
    1.8 mm at dt 0.05 s and 37 mm at dt 0.025 s (``benchmarks/fpv_coupling.py``).
    """
    if getattr(mooring, "kind", "") != "dynamic" or not mismatch > 0.0:
        return []
    worst = None
    for name, m in zip(mooring.sim_names, mooring.models):
        ea, l0 = float(m.ea[-1]), float(m.l0[-1])
        mean = tension_mean.get(name, 0.0)
        if (broken and name in broken) or m.tab_start[-1] > m.tab_start[-2]:
            continue
        if not (ea > 0.0 and l0 > 0.0 and mean > 0.0):
            continue
        ratio = ea / l0 * mismatch / mean
        if ratio > COUPLING_FORCE_FRACTION and (worst is None or ratio > worst[1]):
            # with the mismatch that line tolerates (m)
            worst = (name, ratio, ea / l0 * mismatch, COUPLING_FORCE_FRACTION * mean * l0 / ea)
    if worst is None:
        return []
    name, ratio, force, limit = worst
    if iterations <= 1:
        remedy = f"coupling_iterations > 1 with coupling_tol <= {limit:.2g} m, or another dt"
    elif tol is not None and tol > limit:
        remedy = f"coupling_tol <= {limit:.2g} m (now {tol:g} m), or another dt"
    else:
        remedy = "another dt (the coupling iterations did not reach coupling_tol)"
    return [f"coupling_error: fairleads {mismatch:.3g} m from the body's{where}; on {name} that is {force / 1e3:.4g} kN "
            f"(EA/l of its fairlead element x mismatch), {100 * ratio:.0f} % of its mean tension "
            f"(> {100 * COUPLING_FORCE_FRACTION:.0f} %): the staggered line-body step is not resolved; use {remedy}"]


def run_time_domain(model: Case | MooringSystem, config: TimeDomainConfig, environment: TimeDomainEnvironment | None,
                    database: xr.Dataset, out_dir: str | Path | None = None,
                    progress: ProgressHook | bool | None = None, *, resume: bool = False) -> dict[str, Any]:
    """Coupled time-domain analysis of every (condition, seed) of ``config``, then its decay tests.

    Parameters
    ----------
    model : Case or MooringSystem
        The moored body (a Case is needed for dynamic lines).
    config : TimeDomainConfig
    environment : TimeDomainEnvironment or None
        ``None``: no environment (the body stays at its equilibrium unless a line breaks).
    database : xarray.Dataset
        Hydrodynamic database of the floater (``moorsim.hydro``).
    out_dir : str or Path, optional
        Folder of the result files ``<condition>_seed<seed>.nc`` and ``.json``;
        ``None`` keeps the results in memory (``result["datasets"]``).
    progress : callable or bool, optional
        ``progress(label, t, duration)`` called during each run, or ``True``
        for a rich progress bar.
    resume : bool
        Skip the runs whose files exist already and whose input fingerprint
        (:func:`.fingerprint.run_fingerprint`: case, configuration, seed, environment,
        database and moorsim's own source) matches; the others run again.

    Returns
    -------
    dict
        ``runs``: per run ``condition, lines_model, seed, file, statistics,
        fairleads (rows of the fairlead table), wall_time_s, broken (line -> time s),
        fairlead_mismatch_m, fairlead_mismatch_time_s (when it was largest), coupling_unresolved_steps
        (steps that ended above coupling_tol), newton_iterations``; with several line models,
        ``comparison`` (:func:`.comparison.compare_line_models`, also written as
        ``static_vs_dynamic.csv``); run files are ``<condition>_seed<seed>`` or,
        with several line models, ``<condition>_<model>_seed<seed>``;
        ``decay``: per test ``dof, offset, period_s, damping_ratio``;
        ``radiation``: kernel truncation and state-space fit error;
        ``datasets`` (only without ``out_dir``).
    """
    check_decays(config.decay, run_free_index(model, config))  # before hours of runs, not after
    floater = build_floater(database, config, model.hydro if isinstance(model, Case) else None)
    result: dict[str, Any] = {"runs": [], "decay": [], "radiation": _radiation_info(floater, config)}
    datasets: dict[str, xr.Dataset] = {}
    odir = Path(out_dir) if out_dir is not None else None
    bar, hook = _progress(progress)
    models = config.line_models()
    try:
        for cond in config.conditions:
            for model_name in models:
                run_cfg = config.for_model(model_name)
                for seed in config.seeds:
                    label = (f"{cond.label}_seed{seed}" if len(models) == 1
                             else f"{cond.label}_{model_name}_seed{seed}")
                    run_cond = resolve_break_time(cond, result["runs"], model_name, seed,
                                                  max(config.discard, config.ramp), datasets)
                    entry = _one_run(model, run_cfg, floater, environment, database, run_cond, seed, label, odir,
                                     hook, resume, datasets)
                    result["runs"].append(entry)
        if len(models) > 1:
            result["comparison"] = compare_line_models(result["runs"], config.report_lines)
            if odir is not None:
                write_comparison(result["comparison"], odir / "static_vs_dynamic.csv")
        decay_cfg = config.for_model(models[-1])
        for spec in config.decay:
            try:
                result["decay"].append(run_decay(model, decay_cfg, floater, database, spec, hook=hook, out_dir=odir))
            except MoorsimError as exc:  # a decay record too short: say so, keep the runs
                result["decay"].append({"dof": spec.dof, "offset": spec.offset, "status": "failed",
                                        "error": str(exc)})
    finally:
        if bar is not None:
            bar.stop()
    if odir is None:
        result["datasets"] = datasets
    return result


def _one_run(model: Case | MooringSystem, config: TimeDomainConfig, floater: Floater,
             environment: TimeDomainEnvironment | None, database: xr.Dataset, cond: Condition, seed: int, label: str,
             odir: Path | None, hook: ProgressHook | None, resume: bool, datasets: dict[str, xr.Dataset]
             ) -> dict[str, Any]:
    """One (condition, line model, seed) run: simulate, write its files, return its entry."""
    file = odir / f"{label}.nc" if odir is not None else None
    # only a run written to disk can be resumed: only it needs the fingerprint (it hashes the database)
    fingerprint = run_fingerprint(model, config, environment, database, cond, seed) if file is not None else None
    if resume and file is not None and file.exists() and file.with_suffix(".json").exists():
        try:
            old = json.loads(file.with_suffix(".json").read_text())
        except ValueError:
            old = {}
        if old.get("input_fingerprint") == fingerprint:
            return old
        LOG.warning("time domain %s: the inputs or moorsim changed since %s was written; running it again",
                    label, file.name)
    t0 = time.perf_counter()
    sim, x0, system = build_simulation(model, config, floater, environment, database, cond, seed)
    names = [ln.name for ln in system.lines]
    if config.report_lines:
        check_line_names(system, config.report_lines, "time_domain.report_lines")
    attrs = {"condition": cond.label, "seed": int(seed), "dt": config.dt, "lines_model": config.lines,
             "radiation": config.radiation, "ramp": config.ramp, "moorsim_output": "time_domain",
             "free_dofs": " ".join(DOF_NAMES[i] for i in sim.free)}  # the others held (constraint_load)
    rp = report_point(model, config)
    attrs["report_point"] = "reference" if rp is None else json.dumps([float(v) for v in rp])
    writer = ChunkWriter(file, names, attrs) if file is not None else None
    rec = Recorder(names, config.chunk, writer, report_point=rp)
    rec.elevation = sim.env.elevation if sim.env.elevation is not None else (lambda t: np.zeros(t.size))
    cb = (lambda t, lab=label: hook(lab, t, config.duration)) if hook else None
    sim.run(config.duration, x0, output_every=config.output_step(), recorder=rec, progress=cb)
    summ = sim.summary
    extra = {"broken": json.dumps(summ.broken), "fairlead_mismatch_m": summ.fairlead_mismatch}
    if writer is not None:
        writer.close(extra)
        ds = xr.open_dataset(file, engine="h5netcdf").load()
        ds.close()
    else:
        ds = rec.dataset(names, {**attrs, **extra})
        datasets[label] = ds
    t_stats = max(config.discard, config.ramp)
    st = statistics(ds, t_stats)
    table = fairlead_table(st, config.report_lines)
    flags = heading_flags(ds["time"].values, ds["motion"].values[:, 5], t_stats, config.heading_band_deg)
    means = {str(n): float(v) for n, v in zip(st.line.values, st["tension_mean"].values)}  # over t >= t_stats
    where = (f" at t = {summ.fairlead_mismatch_time:.2f} s ({summ.coupling_unresolved_steps} of {summ.steps} steps "
             f"ended above coupling_tol)") if math.isfinite(summ.fairlead_mismatch_time) else ""
    flags += coupling_flags(sim.mooring, summ.fairlead_mismatch, means, config.coupling_iterations,
                            summ.broken, config.coupling_tol, where)
    for f in flags:
        LOG.warning("time domain %s: %s; its statistics are not a valid design result", label, f)
    entry = {"condition": cond.label, "lines_model": config.lines, "seed": int(seed), "flags": flags,
             "report_point": attrs["report_point"],
             "free_dofs": [DOF_NAMES[i] for i in sim.free],
             "file": str(file) if file else None, "statistics": _stats_json(st, names, list(sim.free)),
             "fairleads": table,
             "wall_time_s": time.perf_counter() - t0, "broken": summ.broken,
             "fairlead_mismatch_m": summ.fairlead_mismatch,
             "fairlead_mismatch_time_s": (summ.fairlead_mismatch_time if math.isfinite(summ.fairlead_mismatch_time)
                                          else None),
             "coupling_unresolved_steps": summ.coupling_unresolved_steps,
             "newton_iterations": summ.newton_iterations,
             "unconverged_steps": summ.unconverged_steps, "time_loop": summ.loop,
             "line_solves": sim.line_solves if getattr(sim.mooring, "kind", "") == "quasi-static" else None,
             "line_solve_offset_m": summ.line_solve_offset,
             "steps": summ.steps, "line_resteps": summ.line_resteps, "equilibrium": x0.tolist(),
             "input_fingerprint": fingerprint}
    if file is not None:
        st.to_netcdf(file.with_name(f"{label}_statistics.nc"), engine="h5netcdf")
        write_fairlead_table(table, file.with_name(f"{label}_fairleads.csv"))
        file.with_suffix(".json").write_text(json.dumps(entry, indent=1))
    return entry


def run_decay(model: Case | MooringSystem, config: TimeDomainConfig, floater: Floater, database: xr.Dataset,
              spec: DecaySpec, hook: ProgressHook | None = None, out_dir: Path | None = None) -> dict[str, Any]:
    """One free decay: release from the equilibrium plus ``spec.offset`` in ``spec.dof``, no environment.

    With ``out_dir`` the record (motions, fairlead tensions) is written to
    ``out_dir/decay_<dof>.nc`` and named in the entry's ``file``.
    """
    off = np.zeros(6)
    off[spec.index] = spec.offset_si()
    sim, x0, system = build_simulation(model, config, floater, None, database, Condition(), 0, waves_on=False,
                                       offset=off)
    x_eq = sim.x_equilibrium
    names = [ln.name for ln in system.lines]
    rec = Recorder(names, config.chunk, None)
    rec.elevation = lambda t: np.zeros(t.size)
    cb = (lambda t: hook(f"decay {spec.dof}", t, spec.duration)) if hook else None
    sim.run(spec.duration, x0, output_every=1, recorder=rec, progress=cb)
    ds = rec.dataset(names, {})
    entry: dict[str, Any] = {"dof": spec.dof, "offset": spec.offset}
    if out_dir is not None:
        out_dir.mkdir(parents=True, exist_ok=True)
        file = out_dir / f"decay_{spec.dof}.nc"
        ds.assign_attrs(decay_dof=spec.dof, decay_offset=float(spec.offset),
                        equilibrium=np.asarray(x_eq, float)).to_netcdf(file, engine="h5netcdf")
        entry["file"] = str(file)
    res = decay_analysis(ds["time"].values, ds["motion"].values[:, spec.index], mean=float(x_eq[spec.index]))
    entry.update({"period_s": res.period, "period_peaks_s": res.period_peaks,
                  "damping_ratio": res.damping_ratio, "damping_ratios": res.damping_ratios.tolist()})
    return entry


def _radiation_info(fl: Floater, config: TimeDomainConfig) -> dict[str, Any]:
    info: dict[str, Any] = {"method": config.radiation}
    if fl.kernel is not None:
        info.update(kernel_duration_s=float(fl.kernel.t[-1]), truncation=fl.kernel.truncation,
                    residual_memory=fl.kernel.residual_memory)
    if fl.state_space is not None:
        info.update(state_space_states=fl.state_space.n_states, state_space_max_error=fl.state_space.max_error)
    return info


def _progress(progress: ProgressHook | bool | None):
    if progress is None or progress is False:
        return None, None
    if callable(progress):
        return None, progress
    from rich.progress import Progress

    bar = Progress(transient=True)
    bar.start()
    tasks: dict[str, Any] = {}

    def hook(label: str, t: float, duration: float) -> None:
        if label not in tasks:
            tasks[label] = bar.add_task(label, total=duration)
        bar.update(tasks[label], completed=t)

    return bar, hook
