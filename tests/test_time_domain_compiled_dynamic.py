"""The compiled coupled loop with lumped-mass dynamic lines against the Python loop (issue 13, goal 4).

Reference: the Python loop of :class:`moorsim.analysis.time_domain.coupling.CoupledSimulation`
with :class:`moorsim.analysis.time_domain.mooring.DynamicMooring` (``MOORSIM_TD_LOOP=python`` or
``compiled=False``), which the physics tests of ``test_time_domain_dynamic.py`` validate. The
compiled loop (:func:`moorsim.analysis.time_domain.compiled_loop.advance_dynamic`) steps the same
line states with the same integrator kernels and the same fairlead kinematics; the two differ by
the order of a few floating-point sums (numpy's matrix products and ``einsum`` against the
kernels' loops: one ulp, e.g. 5.8e-11 N on a 2.8e5 N tension after the first step).

Those ulps grow as any perturbation of the run grows: a start moved by 1e-15 m in the Python loop
itself changes the motions and tensions by as much as the other loop does (measured on the rk4
run below: 7e-3 N after 104 steps against 1.5e-3 N between the loops). The implicit scheme keeps
them at ~1e-11 of the scale over the runs here (bound 1e-9); the explicit schemes, stepped near
their stability limit, let them grow faster (bound 1e-7 over 20 s, and checked against the
run's own sensitivity to a 1e-15 m perturbation of the start).

Case: the box barge of ``benchmarks/bench_batch.py`` (30 x 15 x 5 m, four 360 m chains of 20
elements in 100 m), in JONSWAP seas 30 deg off the bow so that every DOF moves (a DOF that stays
at zero, sway in head seas, would compare round-off with round-off), short runs on a coarse BEM
mesh: they test the loops' agreement, not physics. Hs 1 m, not the benchmark's 2 m: at Hs 2 m
the runs of both loops develop a tension oscillation at the body step's Nyquist period (its
second difference grows from ~100 N at 10 s to 1.6 MN at 60 s, with the lines' snap loads
after), which amplifies every perturbation by ~1e9 in 60 s; the last (slow) test shows that the
compiled loop then differs from the Python loop as much as the Python loop from itself started
1e-15 m away.
"""
from __future__ import annotations

import copy
import json
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from moorsim.analysis.time_domain import Condition, build_floater, build_simulation
from moorsim.analysis.time_domain.outputs import Recorder
from moorsim.case.validation import case_from_dict
from moorsim.errors import InstabilityError
from moorsim.jobs.time_domain import run_time_domain_case

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
from bench_batch import box_case  # noqa: E402

REL = 1e-9
#: smallest scale of a series (m, rad, m/s, N ...)
FLOOR = {"motion": 1e-4, "velocity": 1e-5, "tension": 1.0, "fairlead_force": 1.0, "anchor_force": 1.0,
         "report_motion": 1e-4, "constraint_load": 1.0}


def _data(duration: float, hs: float = 1.0, **td) -> dict:
    data = box_case(duration, "dynamic", 1)
    data["hydro"]["headings_deg"] = [0.0, 45.0]
    t = data["analyses"]["time_domain"]
    t["sea_states"][0]["waves"].update(heading_deg=30.0, hs=hs)
    t.update(td)
    return data


def _errors(a: xr.Dataset, b: xr.Dataset, variables=tuple(FLOOR)) -> dict[str, float]:
    """Largest difference of each variable, per column relative to that column's largest magnitude."""
    out = {}
    for var in variables:
        x, y = a[var].values, b[var].values
        assert x.shape == y.shape, var
        xm, ym = x.reshape(x.shape[0], -1), y.reshape(y.shape[0], -1)
        scale = np.maximum(np.max(np.abs(xm), axis=0), FLOOR[var])
        err = np.max(np.abs(xm - ym), axis=0) / scale
        out[var] = float(err.max())
        print(f"{var}: largest difference {out[var]:.2e} of the scale; per column "
              f"{np.array2string(err, precision=1)} of {np.array2string(scale, precision=2)}")
    return out


# ------------------------------------------------------------------ the main job's path
def _job(data: dict, out: Path, monkeypatch, loop: str) -> dict[str, tuple[dict, xr.Dataset]]:
    monkeypatch.setenv("MOORSIM_TD_LOOP", loop)
    run_time_domain_case(case_from_dict(copy.deepcopy(data)), out / loop)
    runs = {}
    for js in sorted((out / loop).rglob("*_seed*.json")):
        entry = json.loads(js.read_text())
        assert entry["time_loop"] == "compiled" if loop == "compiled" else entry["time_loop"].startswith("python")
        runs[js.stem] = (entry, xr.load_dataset(js.with_suffix(".nc"), engine="h5netcdf"))
    assert runs, f"no runs under {out / loop}"
    return runs


def _compare_job(data: dict, out: Path, monkeypatch, rel: float = REL) -> dict[str, tuple[dict, xr.Dataset]]:
    py = _job(data, out, monkeypatch, "python")
    cc = _job(data, out, monkeypatch, "compiled")
    assert sorted(py) == sorted(cc)
    for name in py:
        (ea, a), (eb, b) = py[name], cc[name]
        print(name)
        for var, err in _errors(a, b).items():
            assert err <= rel, (name, var, err)
        for key in ("steps", "newton_iterations", "unconverged_steps", "line_resteps", "coupling_unresolved_steps"):
            assert ea[key] == eb[key], (name, key, ea[key], eb[key])
        assert ea["broken"] == eb["broken"]  # line -> break time (s), exactly
        assert eb["fairlead_mismatch_m"] == pytest.approx(ea["fairlead_mismatch_m"], rel=1e-6, abs=1e-12)
        assert eb["fairlead_mismatch_time_s"] == ea["fairlead_mismatch_time_s"]  # the same step
    return cc


def test_box_barge_dynamic_lines_compiled_equals_python(tmp_path, monkeypatch):
    """(a) Irregular waves, implicit lines, 90 s, output chunks of 50 samples (the loop returns to
    Python at each full chunk)."""
    _compare_job(_data(90.0, chunk=50), tmp_path, monkeypatch)


def test_box_barge_dynamic_line_break_compiled_equals_python(tmp_path, monkeypatch):
    """(b) A transient: line L1 breaks at 35 s (its fairlead node then free); the break time, the
    zero tension after it and the drift that follows agree. And a damaged condition (L2 absent
    from the start: three simulated lines written to rows 0, 2, 3 of the outputs)."""
    data = _data(70.0, conditions=[{"kind": "transient", "line": "L1", "break_time": 35.0},
                                   {"kind": "damaged", "lines": ["L2"]}])
    runs = _compare_job(data, tmp_path, monkeypatch)
    assert len(runs) == 2
    (entry, ds), = [r for r in runs.values() if r[1].attrs["condition"].startswith("transient")]
    assert entry["broken"] == {"L1": pytest.approx(35.0, abs=0.2)}
    assert float(np.max(np.abs(ds["tension"].sel(line="L1", time=slice(36.0, None))))) == 0.0
    (_, dam), = [r for r in runs.values() if r[1].attrs["condition"].startswith("damaged")]
    assert float(np.max(np.abs(dam["tension"].sel(line="L2")))) == 0.0
    assert float(np.min(dam["tension"].sel(line="L1"))) > 1e5


def test_box_barge_dynamic_held_dofs_compiled_equals_python(tmp_path, monkeypatch):
    """(c) Surge, sway and yaw held (``free_dofs``): the held DOFs stay put in both loops, the
    reaction in them (``constraint_load``, ~1e5 N in surge) agrees."""
    data = _data(60.0, free_dofs=["heave", "roll", "pitch"])
    runs = _compare_job(data, tmp_path, monkeypatch)
    (entry, ds), = runs.values()
    assert np.ptp(ds["motion"].values[:, [0, 1, 5]], axis=0).max() == 0.0
    assert float(np.abs(ds["constraint_load"].values[:, 0]).max()) > 1e3


def test_box_barge_iterated_coupling_compiled_equals_python(tmp_path, monkeypatch):
    """Coupling iterations (lines re-stepped from their snapshot until the fairleads end within
    1e-6 m of where the lines were driven): the same re-steps, the same series."""
    runs = _compare_job(_data(40.0, coupling_iterations=3, coupling_tol=1e-6), tmp_path, monkeypatch)
    (entry, _), = runs.values()
    assert entry["line_resteps"] > 50


# ------------------------------------------------------------------ in process
def _sim(data: dict, cond: Condition | None = None, *, compiled: bool, offset: float = 0.0):
    case = case_from_dict(copy.deepcopy(data))
    from moorsim.analysis.frequency_database import case_database
    from moorsim.analysis.time_domain.sea_environment import sea_state_environment

    db = case_database(case, progress=False)
    cfg = case.analyses.time_domain
    cfg = cfg.for_model(cfg.line_models()[0])
    env = sea_state_environment(case, cfg.sea_states[0], cfg.duration)
    sim, x0, system = build_simulation(case, cfg, build_floater(db, cfg, case.hydro), env, db, cond or Condition(),
                                       1)
    sim.compiled = compiled
    x0 = x0.copy()
    x0[0] += offset
    rec = Recorder(system.line_names, 100000, None)
    rec.elevation = lambda t: np.zeros(t.size)
    return sim, x0, rec, system, cfg.duration


def _run(data: dict, *, compiled: bool, offset: float = 0.0, progress=None):
    sim, x0, rec, system, duration = _sim(data, compiled=compiled, offset=offset)
    sim.run(duration, x0, recorder=rec, progress=progress)
    assert sim.summary.loop == "compiled" if compiled else sim.summary.loop.startswith("python")
    return rec.dataset(system.line_names, {}), sim


@pytest.mark.parametrize("scheme,line_dt", [("rk4", 0.002), ("rk2", 0.001)])
def test_explicit_line_schemes_compiled_equal_python(scheme, line_dt, monkeypatch):
    """rk4 and rk2 lines, sub-stepped (100 and 200 line steps per body step of 0.2 s): equal to
    1e-7 of the scale over 20 s, and within ten times what a 1e-15 m change of the start does to
    the Python loop's own run."""
    from moorsim.analysis.time_domain import compiled_run

    monkeypatch.setattr(compiled_run, "PROGRESS_EVERY", 0.0)  # the timer reports at every call
    data = _data(21.0, line_scheme=scheme, line_dt=line_dt, discard=1.0, ramp=5.0)
    calls = []
    a, sa = _run(data, compiled=False)
    b, sb = _run(data, compiled=True, progress=calls.append)
    assert sa.mooring.substeps(sa.dt) == round(0.2 / line_dt)
    err = _errors(a, b, ("motion", "velocity", "tension", "fairlead_force", "anchor_force"))
    assert max(err.values()) <= 1e-7, err
    assert calls and calls[-1] == pytest.approx(21.0) and calls == sorted(calls)
    if scheme == "rk4":
        c, _ = _run(data, compiled=False, offset=1e-15)
        own = _errors(a, c, ("motion", "tension"))
        for var in own:
            assert err[var] <= 10.0 * own[var] + 1e-13, (var, err[var], own[var])


def test_unstable_line_raises_the_same_error_in_both_loops():
    """rk2 lines at the body step (no sub-steps, far beyond the axial-wave limit) blow up: both
    loops raise the InstabilityError naming the line, the node and the time."""
    data = _data(21.0, line_scheme="rk2", line_dt=0.2, discard=1.0, ramp=5.0)
    messages = []
    for compiled in (False, True):
        sim, x0, rec, _, duration = _sim(data, compiled=compiled)
        with pytest.raises(InstabilityError, match=r"coupled time domain: line 'L\d', node \d+ .*t = ") as err:
            sim.run(duration, x0, recorder=rec)
        messages.append(str(err.value))
        assert sim.summary.loop == "compiled" if compiled else sim.summary.loop.startswith("python")
    print(messages[0])
    assert messages[0] == messages[1]


@pytest.mark.slow
def test_unstable_run_differs_between_loops_as_much_as_from_a_1e15_m_perturbation():
    """Hs 2 m (the benchmark's sea): after ~40 s both loops' runs amplify round-off (see the module
    docstring) and differ by up to the motions' own size at 90 s; the Python loop started 1e-15 m
    away in surge differs from itself as much. Until 30 s they agree to 1e-9."""
    data = _data(90.0, hs=2.0, output_dt=0.2)
    a, _ = _run(data, compiled=False)
    b, _ = _run(data, compiled=True)
    c, _ = _run(data, compiled=False, offset=1e-15)
    early = dict(time=slice(None, 30.0))
    err_early = _errors(a.sel(**early), b.sel(**early), ("motion", "tension"))
    assert max(err_early.values()) <= REL, err_early
    err = _errors(a, b, ("motion", "tension"))
    own = _errors(a, c, ("motion", "tension"))
    assert own["motion"] > 1e-3 and own["tension"] > 1e-2  # the run is that sensitive
    for var in err:
        assert err[var] <= 10.0 * own[var], (var, err[var], own[var])


def test_dynamic_mooring_subclass_takes_the_python_loop():
    """A subclass of DynamicMooring may override a step the compiled loop would skip: Python loop,
    with the reason in the run summary (the run JSON's ``time_loop``)."""
    from moorsim.analysis.time_domain.mooring import DynamicMooring

    class Custom(DynamicMooring):
        pass

    sim, x0, rec, _, _ = _sim(_data(21.0, discard=1.0, ramp=5.0), compiled=True)
    sim.mooring.__class__ = Custom
    sim.run(1.0, x0, recorder=rec)
    assert sim.summary.loop == "python: the mooring is a Custom, a subclass of DynamicMooring"
