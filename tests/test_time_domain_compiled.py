"""The compiled coupled loop against the Python loop: the same time series (issue 13, goal 3).

Reference: the Python loop of :class:`moorsim.analysis.time_domain.coupling.CoupledSimulation`
(``MOORSIM_TD_LOOP=python``), which the physics tests of the time domain validate. The compiled
loop computes the same step; the two may differ by the order of a few floating-point sums
(~1e-16 relative per step); with ``line_solves: iteration`` also by where the outputs of a
quasi-static step are read: the Python loop solves the catenaries once more at the converged
pose, the compiled loop keeps the solve of the last Newton iterate, which is ``dt^2/4 |da|`` away
with ``|da| <= 1e-7 (1 + |a|)`` (the Newton tolerance): 1e-9 m at dt 0.2 s, a tension change of
~1e-4 N on 1e6 N (with the default ``step`` both record the step's one solve). Bound: 1e-8 of each
series' largest magnitude (the issue's requirement), positions, rotations, velocities and
tensions, every sample of the main job's output files.

Cases: the semi FOWT (``examples/semi_fowt.yaml``: nine chains, wind on a rotor, current,
state-space memory), the turret FPSO (``examples/fpso_turret.yaml``: wind and current tables,
hull cross-flow, report point at the CoG, damaged and transient conditions with a line break at
the intact maximum) and the box barge (state-space and convolution memory, quasi-static and
linear lines), each short and on a coarse BEM mesh: they test the loops' agreement, not physics.
"""
from __future__ import annotations

import copy
import json
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

from moorsim.jobs.time_domain import run_time_domain_case
from moorsim.case.validation import case_from_dict

from test_time_domain_cases import _case

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
REL = 1e-8
#: smallest scale of a series (m, rad, N ...): a series that stays at zero (sway in head seas)
#: is compared to this, not to its own round-off
FLOOR = {"motion": 1e-6, "velocity": 1e-7, "tension": 1.0, "report_motion": 1e-6, "fairlead_force": 1.0}


def _example(name: str, duration: float, hydro: dict, **td) -> dict:
    data = yaml.safe_load((EXAMPLES / name).read_text())
    data["hydro"].update(hydro)
    a = data["analyses"]
    t = a["time_domain"]
    t.update(duration=duration, ramp=20.0, discard=40.0, seeds=[1], variants=False, **td)
    t.pop("decay", None)
    t["sea_states"] = t["sea_states"][:1]
    data["analyses"] = {"time_domain": t}
    for key in ("variants", "design"):
        data.pop(key, None)
    return data


def _runs(data: dict, out: Path, monkeypatch, loop: str) -> dict[str, xr.Dataset]:
    monkeypatch.setenv("MOORSIM_TD_LOOP", loop)
    case = case_from_dict(copy.deepcopy(data))
    run_time_domain_case(case, out / loop)
    files = sorted(p for p in (out / loop).rglob("*.nc") if "statistics" not in p.name and p.parent.name != "paper")
    assert files, f"no run files under {out / loop}"
    for p in files:  # each run's JSON says which loop stepped it
        if p.with_suffix(".json").exists():
            entry = json.loads(p.with_suffix(".json").read_text())
            assert entry["time_loop"] == "compiled" if loop == "compiled" else entry["time_loop"].startswith("python")
    return {str(p.relative_to(out / loop)): xr.load_dataset(p, engine="h5netcdf") for p in files}


def _compare(data: dict, out: Path, monkeypatch, caplog) -> dict[str, xr.Dataset]:
    py = _runs(data, out, monkeypatch, "python")
    cc = _runs(data, out, monkeypatch, "compiled")
    assert sorted(py) == sorted(cc)
    for name in py:
        a, b = py[name], cc[name]
        assert a.sizes == b.sizes, name
        for var in FLOOR:
            x, y = a[var].values, b[var].values
            axes = tuple(range(1, x.ndim))
            xm = x.reshape(x.shape[0], -1)
            ym = y.reshape(y.shape[0], -1)
            scale = np.maximum(np.max(np.abs(xm), axis=0), FLOOR[var])
            err = np.max(np.abs(xm - ym), axis=0) / scale
            print(f"{name} {var}: largest difference {float(err.max()):.2e} of the scale; per column "
                  f"{np.array2string(err, precision=1)} of {np.array2string(scale, precision=2)}")
            assert np.all(err <= REL), (name, var, axes, float(err.max()))
    return cc


@pytest.mark.parametrize("radiation,lines", [("state-space", "quasi-static"), ("convolution", "linear")])
def test_box_barge_compiled_equals_python(radiation, lines, tmp_path, monkeypatch, caplog):
    data = _case(lines)
    data["analyses"]["time_domain"].update(radiation=radiation, seeds=[1])
    _compare(data, tmp_path, monkeypatch, caplog)


def test_box_barge_break_compiled_equals_python(tmp_path, monkeypatch, caplog):
    data = _case("quasi-static")
    data["analyses"]["time_domain"].update(seeds=[1], conditions=[
        {"kind": "intact"}, {"kind": "transient", "line": "L1", "break_time": 35.0}])
    runs = _compare(data, tmp_path, monkeypatch, caplog)
    broken = [ds for ds in runs.values() if ds.attrs.get("condition", "").startswith("transient")]
    assert broken
    ten = broken[0]["tension"].sel(line="L1")
    assert float(ten.sel(time=slice(36.0, None)).max()) == 0.0  # the line did break


def test_semi_fowt_compiled_equals_python(tmp_path, monkeypatch, caplog):
    data = _example("semi_fowt.yaml", 120.0, {"omega": {"min": 0.1, "max": 2.0, "n": 8}},
                    output_dt=0.1)
    data["hydro"]["hull"]["panel_size"] = 8.0
    _compare(data, tmp_path, monkeypatch, caplog)


def test_fpso_compiled_equals_python(tmp_path, monkeypatch, caplog):
    data = _example("fpso_turret.yaml", 120.0, {"omega": {"min": 0.1, "max": 1.3, "n": 8},
                                                "headings_deg": [165.0, 180.0, 195.0]},
                    lines="quasi-static", output_dt=0.2)
    data["hydro"]["hull"]["panel_size"] = 20.0
    _compare(data, tmp_path, monkeypatch, caplog)


def test_step_handed_back_to_python_gives_the_same_run(tmp_path, monkeypatch, caplog):
    """A catenary the compiled solve cannot do sends its step to the Python loop (the checked
    solver): here the compiled loop is told so at steps 100 and 176 (the latter the step of the
    line break at 35.2 s); the run must still equal the Python loop's."""
    from moorsim.analysis.time_domain import compiled_run
    from moorsim.analysis.time_domain.body_kernels import S_LINE_FAILED, S_OK

    real = compiled_run.advance_rigid
    pending = [100, 176]

    def failing(*args):
        counters, n1 = args[-1], args[12]
        if pending and counters[0] <= pending[0] < n1:
            status = real(*args[:12], pending[0], *args[13:])
            if status != S_OK:  # a full output chunk first
                return status
            pending.pop(0)
            return S_LINE_FAILED
        return real(*args)

    monkeypatch.setattr(compiled_run, "advance_rigid", failing)
    data = _case("quasi-static")
    data["analyses"]["time_domain"].update(seeds=[1], conditions=[{"kind": "transient", "line": "L1",
                                                                   "break_time": 35.2}])
    _compare(data, tmp_path, monkeypatch, caplog)
    assert not pending


def test_non_finite_state_raises_the_same_error_in_both_loops():
    """A body pushed by an unbounded load (negative stiffness, exponential growth to overflow)
    stops with the InstabilityError naming the DOF and the time, in either loop."""
    from moorsim.analysis.time_domain import CoupledSimulation, Environment, Floater
    from moorsim.analysis.time_domain.hydrostatics import LinearHydrostatics
    from moorsim.analysis.time_domain.mooring import LinearMooring
    from moorsim.errors import InstabilityError

    messages = []
    for compiled in (False, True):
        K = np.zeros((6, 6))
        K[2, 2] = -1.0e9  # heave: a spring that pushes away, growth rate sqrt(1e9 / 1e6) = 31.6 /s
        hs = LinearHydrostatics(np.zeros(6), np.zeros((6, 6)), np.zeros(6))
        sim = CoupledSimulation(Floater.linear(np.eye(6) * 1.0e6), LinearMooring.from_matrices(K), hs, hs.stiffness,
                                np.zeros(6), Environment(), dt=0.05, radiation="none", compiled=compiled)
        x0 = np.zeros(6)
        x0[2] = 1.0
        with pytest.raises(InstabilityError, match="became non-finite at t = ") as err:
            sim.run(100.0, x0)
        messages.append(str(err.value))
        assert sim.summary.loop == ("compiled" if compiled else "python: the compiled loop is switched off "
                                    "(compiled=False)")
    assert messages[0] == messages[1]
