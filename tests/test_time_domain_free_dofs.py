"""The coupled time domain holds the DOFs the body is not free in (issue 12, part 5).

Independent references: the closed-form natural period of a single-DOF oscillator,
``2 pi sqrt((m + A11) / k)``, whatever the mass couplings to the held DOFs; the single-DOF
response amplitude ``|X3| a / |C33 - w^2 (m + A33) + i w B33|`` of a heave-only body in a
regular wave; the constraint load of a held DOF from its row of the equations of motion,
``F_c = M_c1 a_1`` for a surge-only body (``a_1 = -k x_1 / (m + A11)``); and the Python loop
for the compiled one (both must keep the held DOFs at exactly their starting value).
"""
from __future__ import annotations

import math

import numpy as np
import pytest
import xarray as xr

from moorsim.analysis.time_domain import (CoupledSimulation, DecaySpec, Environment, Floater, TimeDomainConfig,
                                          WaveLoads, decay_analysis, run_time_domain)
from moorsim.analysis.time_domain.constraints import run_free_index
from moorsim.conventions import DOF_NAMES
from moorsim.analysis.time_domain.hydrostatics import LinearHydrostatics
from moorsim.analysis.time_domain.mooring import LinearMooring
from moorsim.analysis.time_domain.outputs import Recorder
from moorsim.case.validation import case_from_dict
from moorsim.environment.waves import regular_wave
from moorsim.errors import CaseError
from moorsim.system.mooring_system import MooringSystem

from test_time_domain import box_case_dict

M0 = 2.0e6  # kg
ZG = -3.0  # m: the CoG below the reference point couples surge and pitch (M15 = m zG)


def _mass() -> tuple[np.ndarray, np.ndarray]:
    """Rigid-body mass (CoG at (0, 0, ZG)) and a constant added mass, both with surge-pitch coupling."""
    M = np.diag([M0, M0, M0, M0 * 25.0, M0 * 80.0, M0 * 80.0])
    M[0, 4] = M[4, 0] = M0 * ZG
    M[1, 3] = M[3, 1] = -M0 * ZG
    M[3, 3] += M0 * ZG**2
    M[4, 4] += M0 * ZG**2
    A = np.diag([0.3 * M0, 0.9 * M0, 1.1 * M0, 0.2 * M0 * 25.0, 1.2 * M0 * 80.0, 0.5 * M0 * 80.0])
    A[0, 4] = A[4, 0] = 0.4 * M0
    return M, A


def _simulation(free, K, C=None, damping=None, env=None, compiled=True) -> CoupledSimulation:
    M, A = _mass()
    fl = Floater.linear(M, added_mass=A, damping=damping)
    hs = LinearHydrostatics(np.zeros(6), np.zeros((6, 6)) if C is None else C, np.zeros(6))
    return CoupledSimulation(fl, LinearMooring.from_matrices(K), hs, hs.stiffness, np.zeros(6),
                             env or Environment(), dt=0.05, radiation="none", compiled=compiled, free_dofs=free)


def _record(sim: CoupledSimulation, duration: float, x0: np.ndarray) -> xr.Dataset:
    rec = Recorder([], 100000, None)
    rec.elevation = lambda t: np.zeros(t.size)
    sim.run(duration, x0, recorder=rec)
    return rec.dataset([], {})


@pytest.mark.parametrize("compiled", [False, True])
def test_surge_only_decay_has_the_single_dof_period(compiled):
    k = 4.0e5  # N/m
    K = np.diag([k, k, 0.0, 0.0, 1.0e8, 0.0])  # pitch near surge: strongly coupled when free
    x0 = np.zeros(6)
    x0[0] = 2.0
    x0[2] = 0.7  # a held DOF away from zero stays where it starts
    sim = _simulation([0], K, compiled=compiled)
    ds = _record(sim, 200.0, x0)
    assert sim.summary.loop == "compiled" if compiled else sim.summary.loop.startswith("python")
    m11 = M0 + 0.3 * M0
    res = decay_analysis(ds.time.values, ds.motion.values[:, 0], mean=0.0)
    # the average-acceleration Newmark period error is (w dt)^2 / 12 = 2e-5 here
    assert res.period == pytest.approx(2 * math.pi * math.sqrt(m11 / k), rel=2e-4)
    held = ds.motion.values[:, 1:]
    assert np.all(held == x0[1:])  # exactly: zero velocity and acceleration in the held DOFs
    assert np.all(ds.velocity.values[:, 1:] == 0.0)
    # the held pitch carries the coupling: F_c5 = (M51 + A51) a_1, a_1 = -k x_1 / m11 (N m)
    fc = ds.constraint_load.values
    a1 = -k * ds.motion.values[:, 0] / m11
    expect = (M0 * ZG + 0.4 * M0) * a1
    assert np.max(np.abs(fc[:, 4] - expect)) <= 1e-6 * np.max(np.abs(expect))
    assert np.max(np.abs(fc[:, 0])) == 0.0  # zero in the free DOF
    assert np.max(np.abs(fc[:, [1, 2, 3, 5]])) <= 1e-9 * np.max(np.abs(expect))  # no coupling to these
    # with pitch free as well the coupled mode has another period: the constraint is what makes it 1-DOF
    both = _record(_simulation([0, 4], K, compiled=compiled), 200.0, x0)
    res2 = decay_analysis(both.time.values, both.motion.values[:, 0], mean=0.0)
    assert abs(res2.period / res.period - 1.0) > 0.01


def _excitation_db(x3: complex) -> xr.Dataset:
    """Constant excitation (per m of wave amplitude) in every DOF, one heading: a synthetic database."""
    omega = np.array([0.2, 2.0])
    ex = np.array([3.0e5 - 1.0e5j, 2.0e5j, x3, 4.0e6, -7.0e6 + 2.0e6j, 1.0e6])
    data = np.broadcast_to(ex, (2, 1, 6)).copy()
    return xr.Dataset({"excitation": (("omega", "heading", "influenced_dof"), data)},
                      coords={"omega": omega, "heading": [0.0],
                              "influenced_dof": ["surge", "sway", "heave", "roll", "pitch", "yaw"]})


def _heave_run(compiled: bool) -> tuple[xr.Dataset, CoupledSimulation]:
    x3 = 4.0e6 + 1.5e6j  # N per m of wave amplitude
    waves = regular_wave(200.0, period=8.0, amplitude=1.5)
    wl = WaveLoads.from_database(_excitation_db(x3), waves, drift="none")
    C = np.zeros((6, 6))
    C[2, 2], C[3, 3], C[4, 4] = 4.5e6, 2.0e8, 3.0e9
    C[2, 4] = C[4, 2] = -1.0e7  # heave-pitch restoring coupling: dropped with pitch held
    b33 = 8.0e5
    sim = _simulation([2], np.zeros((6, 6)), C=C, damping=np.diag([0, 0, b33, 0, 0, 0]),
                      env=Environment(wave_loads=wl), compiled=compiled)
    sim.ramp = 20.0
    return _record(sim, 160.0, np.zeros(6)), sim


def test_heave_only_body_in_regular_waves_has_the_single_dof_rao():
    ds, sim = _heave_run(compiled=True)
    assert sim.summary.loop == "compiled"
    w = 2 * math.pi / 8.0
    m33 = M0 + 1.1 * M0
    x3 = 4.0e6 + 1.5e6j
    expect = 1.5 * abs(x3) / abs(4.5e6 - w**2 * m33 + 1j * w * 8.0e5)
    t = ds.time.values
    z = ds.motion.values[:, 2]
    keep = t >= 100.0  # the start-up transient has decayed by exp(-zeta wn t) < 1e-4
    basis = np.column_stack([np.cos(w * t[keep]), np.sin(w * t[keep]), np.ones(keep.sum())])
    coef = np.linalg.lstsq(basis, z[keep], rcond=None)[0]
    # Newmark's frequency distortion at w dt = 0.04: well below 1e-3
    assert math.hypot(coef[0], coef[1]) == pytest.approx(expect, rel=1e-3)
    assert np.all(ds.motion.values[:, [0, 1, 3, 4, 5]] == 0.0)
    # the held pitch takes the wave's pitch moment and the restoring coupling: F_c5 = -(F5 + C53 z)
    keep_t = t >= 20.0  # after the ramp
    f5 = ds.wave_load.values[keep_t, 4]
    expect5 = -(f5 - (-1.0e7) * z[keep_t])
    fc5 = ds.constraint_load.values[keep_t, 4]
    assert np.max(np.abs(fc5 - expect5)) <= 1e-6 * np.max(np.abs(expect5))


def test_python_and_compiled_loops_agree_with_held_dofs():
    py, s_py = _heave_run(compiled=False)
    cc, s_cc = _heave_run(compiled=True)
    assert s_py.summary.loop.startswith("python") and s_cc.summary.loop == "compiled"
    for var in ("motion", "velocity", "constraint_load"):
        a, b = py[var].values, cc[var].values
        scale = max(float(np.max(np.abs(a))), 1e-12)
        assert np.max(np.abs(a - b)) <= 1e-9 * scale, var
    assert np.all(py.motion.values[:, [0, 1, 3, 4, 5]] == cc.motion.values[:, [0, 1, 3, 4, 5]])


def _box_case(free=None, td_free=None, decay=None):
    data = box_case_dict()
    if free is not None:
        data["body"]["free_dofs"] = free
    td = {"duration": 60.0, "dt": 0.2, "ramp": 10.0, "discard": 20.0, "lines": "linear"}
    if td_free is not None:
        td["free_dofs"] = td_free
    if decay is not None:
        td["decay"] = decay
    data["analyses"] = {"time_domain": td}
    return case_from_dict(data)


def test_decay_in_a_held_dof_is_a_case_error_naming_it():
    five = ["surge", "sway", "heave", "roll", "pitch"]
    with pytest.raises(CaseError, match=r"analyses\.time_domain\.decay\[1\]\.dof = 'yaw': is held fixed in the "
                                        r"time domain \(free DOFs: surge, sway, heave, roll, pitch\)"):
        _box_case(free=five, decay=[{"dof": "surge", "offset": 2.0}, {"dof": "yaw", "offset": 5.0}])
    # the time domain's own free_dofs wins over the body's
    case = _box_case(free=five, td_free=five + ["yaw"], decay=[{"dof": "yaw", "offset": 5.0}])
    assert run_free_index(case, case.analyses.time_domain).tolist() == [0, 1, 2, 3, 4, 5]
    # a configuration made in Python (not checked with the case) is checked before anything runs
    cfg = TimeDomainConfig(duration=10.0, discard=0.0, decay=[DecaySpec(dof="yaw", offset=5.0)])
    with pytest.raises(CaseError, match=r"decay\[0\]\.dof = 'yaw': yaw is held fixed"):
        run_time_domain(_box_case(free=five), cfg, None, None)  # no database needed: it fails first


def test_free_dofs_of_the_time_domain():
    case = _box_case(free=["yaw", "surge"])
    assert run_free_index(case, case.analyses.time_domain).tolist() == [0, 5]
    case = _box_case(free=["surge"], td_free=["surge", "heave"])
    assert run_free_index(case, case.analyses.time_domain).tolist() == [0, 2]
    # a body without hydrostatics: statics cannot free heave, roll, pitch, but the time domain
    # (database hydrostatics) moves what the case declares
    data = box_case_dict()
    del data["body"]["hydrostatics"]
    data["body"]["free_dofs"] = ["surge", "heave", "pitch"]
    system = MooringSystem.from_case(case_from_dict(data))
    assert system.body.free_dofs == [0]
    assert run_free_index(system, TimeDomainConfig(duration=10.0, discard=0.0)).tolist() == [0, 2, 4]
    with pytest.raises(CaseError, match="listed twice"):
        _box_case(td_free=["surge", "surge"])


def test_case_run_holds_the_dofs_in_both_loops(tmp_path, monkeypatch, caplog):
    """The box barge of the compiled-loop tests, free in surge, sway and yaw only, in head seas:
    the files of both loops agree, and heave, roll and pitch stay at their starting value."""
    from test_time_domain_cases import _case
    from test_time_domain_compiled import _compare

    data = _case("quasi-static")
    data["body"]["free_dofs"] = ["surge", "sway", "yaw"]
    data["analyses"]["time_domain"].update(seeds=[1])
    runs = _compare(data, tmp_path, monkeypatch, caplog)
    for name, ds in runs.items():
        assert ds.attrs["free_dofs"] == "surge sway yaw"
        held = ds.motion.sel(dof=["heave", "roll", "pitch"]).values
        assert np.all(held == held[0]), name
        assert np.all(ds.velocity.sel(dof=["heave", "roll", "pitch"]).values == 0.0)
        fc = ds.constraint_load
        assert fc.attrs["units"] == "N | N m"
        assert np.all(fc.sel(dof=["surge", "sway", "yaw"]).values == 0.0)
        # the held heave carries the heave wave load (first order, of the order of rho g A_wp a)
        assert float(np.max(np.abs(fc.sel(dof="heave").values))) > 1e4
    py = tmp_path / "python"
    for f in py.rglob("*.nc"):
        if "statistics" in f.name or f.parent.name == "paper":
            continue
        cc = xr.load_dataset(tmp_path / "compiled" / f.relative_to(py), engine="h5netcdf")
        pp = xr.load_dataset(f, engine="h5netcdf")
        a, b = pp.constraint_load.values, cc.constraint_load.values
        assert np.max(np.abs(a - b)) <= 1e-7 * np.max(np.abs(a)), f.name


def test_run_summary_and_report_carry_the_held_dofs(tmp_path, monkeypatch, caplog):
    """The run's JSON names its free DOFs and gives the constraint-load statistics of the held
    ones, equal to the netCDF series over the same window; the report tabulates them."""
    import json

    from test_time_domain_cases import _case
    from test_time_domain_compiled import _compare

    from moorsim.report.html.time_domain_section import _constraint_table, _runs_table

    data = _case("quasi-static")
    data["body"]["free_dofs"] = ["surge", "sway", "yaw"]
    data["analyses"]["time_domain"].update(seeds=[1])
    _compare(data, tmp_path, monkeypatch, caplog)
    entries = [p for p in (tmp_path / "compiled").rglob("*_seed*.json")]
    assert entries
    for p in entries:
        e = json.loads(p.read_text())
        assert e["free_dofs"] == ["surge", "sway", "yaw"]
        held = e["statistics"]["constraint_load"]
        assert sorted(held) == ["heave", "pitch", "roll"]
        ds = xr.load_dataset(p.with_suffix(".nc"), engine="h5netcdf")
        keep = ds.time.values >= e["statistics"]["discard"]
        for dof, st in held.items():
            series = ds.constraint_load.sel(dof=dof).values[keep]
            assert st["max"] == pytest.approx(float(series.max()), rel=1e-12, abs=1e-9)
            assert st["min"] == pytest.approx(float(series.min()), rel=1e-12, abs=1e-9)
        sea = {"runs": [e], "discard": e["statistics"]["discard"]}
        table = _constraint_table(sea, "sea")
        assert table is not None and len(table.rows) == 3
        assert "surge, sway, yaw" in str(_runs_table(sea, "sea").rows[0])
        # a run free in all six DOFs has no constraint table
        free = dict(e, free_dofs=list(DOF_NAMES), statistics={k: v for k, v in e["statistics"].items()
                                                               if k != "constraint_load"})
        assert _constraint_table({"runs": [free]}, "sea") is None
