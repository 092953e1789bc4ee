"""The verdict's contract: ``moorsim check RESULTS_DIR [--rule R] [--json OUT]`` on a results folder
written by hand, its columns, exit codes 0 / 1 and the JSON; every expected number worked out here.

The folder: the squid vessel of examples/squid_vessel.yaml (one chain, MBL 36 kN in that file)
with a ``design:`` section, its statics, and three seeds of a dynamic intact run whose fairlead
tension is ``T0 + A_s sin(2 pi t / 10 s)`` sampled every 0.25 s over 1000 s (100 whole periods:
the mean is T0 exactly and the sine's peak, at t = 2.5 s, is sampled).
"""
from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from moorsim.analysis.time_domain.outputs import ChunkWriter
from moorsim.case import load_case
from moorsim.case.yaml_io import write_yaml
from moorsim.cli import app
from moorsim.verdict import COLUMNS, compute_verdict

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
MBL = 36000.0
AMPLITUDES = (1000.0, 2000.0, 3000.0)


def _case(tmp: Path, design: dict) -> None:
    case = load_case(EXAMPLES / "squid_vessel.yaml")
    data = case.to_dict()
    data["line_types"]["studless_20"]["mbl"] = MBL
    data["analyses"] = {"statics": True, "equilibrium": True, "time_domain": {"duration": 1000.0}}
    data["design"] = design
    from moorsim.case.validation import case_from_dict

    write_yaml(case_from_dict(data), tmp / "case.yaml")


def _write_run(sea: Path, stem: str, t: np.ndarray, ten: np.ndarray, motion: np.ndarray, seed: int) -> None:
    n = t.size
    w = ChunkWriter(sea / f"{stem}.nc", ["chain"], {"condition": "intact", "seed": seed})
    w.write({"time": t, "motion": motion, "velocity": np.zeros((n, 6)), "fairlead_force": np.zeros((n, 1, 3)),
             "fairlead_moment": np.zeros((n, 1, 3)), "tension": ten[:, None],
             "anchor_force": np.zeros((n, 1, 3)), "anchor_uplift_deg": np.zeros((n, 1)),
             "wave_elevation": np.zeros(n), "wave_load": np.zeros((n, 6))})
    w.close()
    (sea / f"{stem}.json").write_text(json.dumps(
        {"condition": "intact", "lines_model": "dynamic", "seed": seed, "statistics": {"discard": 0.0}}))


def _folder(tmp: Path, t0: float, design: dict, *, slack: bool = False, yaw_runaway: bool = False,
            drift: bool = False) -> Path:
    _case(tmp, design)
    (tmp / "summary.json").write_text(json.dumps({"base": {"equilibrium": {
        "body_position": [0, 0, 0, 0, 0, 0],
        "lines": [{"name": "chain", "fairlead_tension": 3000.0, "max_tension": 3100.0, "mbl_exceeded": False}]}},
        "variants": []}))
    sea = tmp / "time_domain" / "storm_A"
    sea.mkdir(parents=True)
    (tmp / "time_domain" / "time_domain.json").write_text(json.dumps({"sea_states": [{"name": "storm A"}]}))
    t = np.arange(0.0, 1000.0, 0.25)
    n = t.size
    for seed, amp in enumerate(AMPLITUDES, start=1):
        ten = t0 + amp * np.sin(2 * np.pi * t / 10.0)
        if slack and seed == 1:
            ten[400:404] = 0.0  # slack for 1 s at t = 100 s ...
            ten[404:408] = 2.0 * t0  # ... then snapped back above the mean: one event
        motion = np.zeros((n, 6))
        if yaw_runaway and seed == 2:
            motion[:, 5] = np.radians(np.linspace(0.0, 120.0, n))  # yaw drifts 120 deg
        if drift and seed == 3:
            # surge creeping 5 m over the run about a 1 m, 10 s oscillation: the thirds' means
            # 3.3 m apart, 4.7 std of the oscillation (0.71 m), far beyond its sampling error
            motion[:, 0] = 5.0 * t / t[-1] + np.sin(2 * np.pi * t / 10.0)
        _write_run(sea, f"intact_seed{seed}", t, ten, motion, seed)
    return tmp


DESIGN = {"rule": "api_rp_2sk", "mooring": "mobile", "allowable_tension": MBL,
          "validity": {"min_duration": 900.0}}

# Gumbel mode of the seed maxima T0 + (1, 2, 3) kN by the method of moments (Gumbel 1958):
# mean T0 + 2000, sample std 1000, beta = sqrt(6) 1000 / pi, mode = mean - 0.5772157 beta
BETA = math.sqrt(6.0) * 1000.0 / math.pi
MODE_OFFSET = 2000.0 - 0.5772156649 * BETA  # = 1549.95 N


def _rows(path: Path) -> list[dict]:
    with open(path) as fh:
        return list(csv.DictReader(fh))


def test_check_passes_exit_0_columns_and_hand_numbers(tmp_path):
    folder = _folder(tmp_path, 10000.0, DESIGN)
    res = CliRunner().invoke(app, ["check", str(folder), "--json", str(tmp_path / "out.json")])
    assert res.exit_code == 0, res.output
    with open(folder / "checks.csv") as fh:
        header = next(csv.reader(fh))
    required = ["case", "sea_state", "condition", "analysis", "line", "quantity", "value", "capacity",
                "utilisation", "rule", "pass", "flags", "safety_factor", "required_safety_factor", "unit"]
    assert all(c in header for c in required) and tuple(header) == COLUMNS
    rows = _rows(folder / "checks.csv")
    api = [r for r in rows if r["quantity"] == "tension" and r["rule"].startswith("API")]
    assert len(api) == 1
    r = api[0]
    t_max = 10000.0 + MODE_OFFSET  # 11549.95 N
    assert (r["case"], r["sea_state"], r["condition"], r["analysis"], r["line"]) == (
        "base", "storm A", "intact", "dynamic", "chain")
    assert float(r["value"]) == pytest.approx(t_max, rel=1e-9)
    # API RP 2SK, intact, dynamic analysis: SF >= 1.67; achieved SF = 36000 / 11549.95 = 3.1169
    assert float(r["required_safety_factor"]) == 1.67
    assert float(r["safety_factor"]) == pytest.approx(MBL / t_max, rel=1e-9)
    assert float(r["utilisation"]) == pytest.approx(1.67 * t_max / MBL, rel=1e-9)  # 0.5358
    assert r["pass"] == "true" and r["unit"] == "N" and r["statistic"] == "gumbel_mpm(3 seeds)"
    allow = [r for r in rows if r["quantity"] == "tension" and r["rule"].startswith("allowable")][0]
    assert float(allow["utilisation"]) == pytest.approx(t_max / MBL, rel=1e-9)
    offset = [r for r in rows if r["quantity"] == "offset"][0]
    assert offset["line"] == "" and offset["pass"] == "" and float(offset["value"]) == 0.0  # reported, no limit
    uplift = [r for r in rows if r["quantity"] == "anchor_uplift_angle"][0]
    assert uplift["pass"] == "true"  # drag anchor, intact: no uplift allowed, none found
    static = [r for r in rows if r["quantity"] == "static_tension"][0]
    assert (static["analysis"], float(static["value"]), float(static["capacity"])) == ("statics", 3100.0, MBL)
    doc = json.loads((tmp_path / "out.json").read_text())
    assert doc["verdict"] == "PASS" and doc["passed"] is True and doc["n_failed"] == 0
    assert doc["columns"] == list(COLUMNS) and len(doc["rows"]) == len(rows)
    # a mobile mooring needs damaged and transient strength: named, with the single-line note
    assert any("damaged" in w and "single-line" in w for w in doc["warnings"])
    assert any("transient" in w for w in doc["warnings"])
    assert "verdict" in res.output and "PASS" in res.output


def test_check_fails_exit_1(tmp_path):
    folder = _folder(tmp_path, 30000.0, DESIGN)
    res = CliRunner().invoke(app, ["check", str(folder)])
    assert res.exit_code == 1, res.output
    rows = _rows(folder / "checks.csv")
    api = [r for r in rows if r["quantity"] == "tension" and r["rule"].startswith("API")][0]
    # 31549.95 N x 1.67 / 36 kN = 1.4636 > 1
    assert float(api["utilisation"]) == pytest.approx(1.67 * (30000.0 + MODE_OFFSET) / MBL, rel=1e-9)
    assert api["pass"] == "false"
    assert json.loads((folder / "checks.json").read_text())["verdict"] == "FAIL"


def test_rule_override_dnv_by_hand(tmp_path):
    folder = _folder(tmp_path, 10000.0, DESIGN)
    out = tmp_path / "dnv.json"
    res = CliRunner().invoke(app, ["check", str(folder), "--rule", "dnv_os_e301", "--json", str(out)])
    assert res.exit_code == 0, res.output
    doc = json.loads(out.read_text())
    assert doc["rule"] == "dnv_os_e301"
    r = [x for x in doc["rows"] if x["quantity"] == "tension" and x["rule"].startswith("DNV")][0]
    # DNV-OS-E301 ULS CC1, dynamic: T_mean 10000 N > 2/3 T_dyn (1549.95 N): common factor 1.3 (D202)
    assert r["value"] == pytest.approx(1.3 * (10000.0 + MODE_OFFSET), rel=1e-9)
    assert r["capacity"] == pytest.approx(0.95 * MBL)
    assert r["safety_factor"] is None
    assert not (folder / "checks.csv").exists()  # an override goes to --json only


def test_bad_rule_and_missing_folder_exit_2(tmp_path):
    runner = CliRunner()
    assert runner.invoke(app, ["check", str(tmp_path / "nope")]).exit_code == 2
    folder = _folder(tmp_path, 10000.0, DESIGN)
    assert runner.invoke(app, ["check", str(folder), "--rule", "iso"]).exit_code == 2
    res = runner.invoke(app, ["check", str(folder), "--rule", "dnv_st_0119"])
    assert res.exit_code == 2 and "DNV-ST-0119" in res.output


def test_flags_are_never_passed_over(tmp_path):
    folder = _folder(tmp_path, 10000.0, DESIGN | {"validity": {"min_duration": 10800.0}}, slack=True,
                     yaw_runaway=True, drift=True)
    v = compute_verdict(folder)
    api = [r for r in v.rows if r.quantity == "tension" and r.rule.startswith("API")][0]
    flags = "; ".join(api.flags)
    assert "slack_snap(1)" in flags                    # one slack-then-snap event of the chain
    assert "heading_band(" in flags                    # 120 deg drift: +-60 deg about the mean > 30 deg
    assert "short_run(1000 s < 10800 s)" in flags      # 1000 s retained, the statistic wants 3 h
    assert "offset_drift(surge mean moved +3.32 m" in flags  # seed 3 still creeping: 5 m x (1 - 1/3), sampled
    assert "offset_drift(sway" not in flags            # no sway at all
    doc = v.document()
    assert doc["n_flagged"] > 0 and any(f.startswith("heading_band") for f in doc["flags"])


def test_single_seed_is_marked(tmp_path):
    folder = _folder(tmp_path, 10000.0, DESIGN)
    for seed in (2, 3):
        (folder / "time_domain" / "storm_A" / f"intact_seed{seed}.json").unlink()
    v = compute_verdict(folder)
    api = [r for r in v.rows if r.quantity == "tension" and r.rule.startswith("API")][0]
    assert api.statistic == "single_run_max(1 seed)" and api.value == pytest.approx(11000.0)
    assert any(f.startswith("single_run_maximum") for f in api.flags)


def test_fatigue_life_by_hand(tmp_path):
    # one scatter sea state all year (probability 1), its fatigue run a sine of amplitude 1 kN about
    # 10 kN, period 10 s, 1000 s: rainflow (the record repeats) gives 100 cycles of range 2 kN,
    # 0.1 cycle/s. API RP 2SK studless chain, N R^3 = 316, R = 2000 / 36000 (the MBL):
    # N = 316 / R^3 = 1.84291e6 cycles, damage 0.1 / N = 5.42618e-8 /s, per year x 31557600 s
    # = 1.712367 -> life 0.58399 years; DFF 3 (API RP 2SK), design life 20 y: utilisation
    # 3 x 20 x 1.712367 = 102.7 -> fails. DNV-OS-E301 studless, a_D 6e10, m 3, on 2 pi (0.02 m)^2 / 4:
    # S = 2000 / 6.28319e-4 / 1e6 = 3.18310 MPa, N = 6e10 / S^3 = 1.86038e9, life 589.48 years.
    design = DESIGN | {"fatigue": {"design_life_years": 20.0, "source": "test", "scatter": [
        {"name": "fs1", "hs": 2.0, "tp": 8.0, "probability": 1.0}],
        "curves": {"studless_20": {"component": "studless_chain", "nominal_diameter": 0.02}}}}
    folder = _folder(tmp_path, 10000.0, design)
    sea = folder / "fatigue" / "time_domain" / "fs1"
    sea.mkdir(parents=True)
    t = np.arange(0.0, 1000.0, 0.25)
    _write_run(sea, "intact_seed1", t, 10000.0 + 1000.0 * np.sin(2 * np.pi * t / 10.0), np.zeros((t.size, 6)), 1)
    v = compute_verdict(folder)
    (row,) = [r for r in v.rows if r.quantity == "fatigue_life"]
    life_api = 1.0 / (0.1 / (316.0 / (2000.0 / MBL) ** 3) * 31557600.0)
    assert row.value == pytest.approx(life_api, rel=1e-9) and row.value == pytest.approx(0.58399, rel=1e-4)
    assert row.utilisation == pytest.approx(3 * 20 / life_api, rel=1e-9) and row.passed is False
    assert (row.analysis, row.statistic, row.component, row.unit) == ("dynamic", "rainflow", "studless_20", "year")
    dnv = compute_verdict(folder, rule="dnv_os_e301")
    (row,) = [r for r in dnv.rows if r.quantity == "fatigue_life"]
    s_mpa = 2000.0 / (2 * math.pi * 0.02**2 / 4) / 1e6
    assert row.value == pytest.approx(1.0 / (0.1 / (6e10 / s_mpa**3) * 31557600.0), rel=1e-9)
    assert row.value == pytest.approx(589.48, rel=1e-4)
    assert row.capacity == 5 * 20.0 and row.passed  # gamma_F 5 (DNV-OS-E301, steel)
    assert any("fatigue is not required" in w for w in dnv.warnings)  # a mobile mooring: said, not failed


def test_spectral_fatigue_by_hand(tmp_path):
    # a frequency-domain fatigue sea state written by hand: a WF tension spectrum flat between 0.6
    # and 0.66 rad/s, sigma 1 kN; no LF part. Narrow band (Miles 1954): damage per second
    # nu0 (2 sqrt(2) sigma / MBS)^3 Gamma(2.5) / K with nu0 = sqrt(m2/m0) / 2 pi and the API
    # studless curve K = 316 (R = range / MBS).
    import xarray as xr

    design = DESIGN | {"fatigue": {"design_life_years": 20.0, "source": "test", "scatter": [
        {"name": "fs1", "hs": 2.0, "tp": 8.0, "probability": 1.0}],
        "curves": {"studless_20": {"component": "studless_chain"}}}}
    folder = _folder(tmp_path, 10000.0, design)
    fq = folder / "fatigue" / "frequency"
    fq.mkdir(parents=True)
    (fq / "frequency.json").write_text(json.dumps({"sea_states": [{"name": "fs1", "status": "ok"}]}))
    omega = np.linspace(0.5, 0.8, 3001)
    s = np.where((omega >= 0.6) & (omega <= 0.66), 1000.0**2 / 0.06, 0.0)
    mu = np.linspace(0.001, 0.1, 50)
    xr.Dataset({"tension_wf_spectrum": (("omega", "line"), s[:, None]),
                "tension_lf_spectrum": (("mu", "line"), np.zeros((50, 1)))},
               coords={"omega": omega, "mu": mu, "line": ["chain"]}).to_netcdf(fq / "frequency_fs1.nc",
                                                                              engine="h5netcdf")
    v = compute_verdict(folder)
    nb = [r for r in v.rows if r.quantity == "fatigue_life" and r.statistic == "narrow_band"][0]
    m0 = np.trapezoid(s, omega) if hasattr(np, "trapezoid") else np.trapz(s, omega)
    m2 = (np.trapezoid if hasattr(np, "trapezoid") else np.trapz)(omega**2 * s, omega)
    nu0 = math.sqrt(m2 / m0) / (2 * math.pi)
    rate = nu0 * (2 * math.sqrt(2) * math.sqrt(m0) / MBL) ** 3 * math.gamma(2.5) / 316.0
    assert m0 == pytest.approx(1000.0**2, rel=2e-3)
    assert nb.value == pytest.approx(1.0 / (rate * 31557600.0), rel=1e-9)
    assert nb.analysis == "frequency"
    dirlik = [r for r in v.rows if r.quantity == "fatigue_life" and r.statistic == "dirlik"][0]
    assert dirlik.value == pytest.approx(nb.value, rel=0.05)  # a narrow band: Dirlik ~ Rayleigh


def test_a_run_whose_motion_went_non_finite_is_flagged_not_a_crash(tmp_path):
    """A diverged record (NaN surge from t = 50 s) is flagged ``non_finite_motion``; the drift test
    does not judge it (its least-squares trend would be NaN, or fail, depending on numpy)."""
    import numpy as np

    from moorsim.results import RunRecord
    from moorsim.verdict.runs import extract_run

    folder = _folder(tmp_path, 10000.0, DESIGN)
    sea = folder / "time_domain" / "storm_A"
    t = np.arange(0.0, 100.0, 0.25)
    motion = np.zeros((t.size, 6))
    motion[200:, 0] = np.nan
    _write_run(sea, "intact_seed9", t, np.full(t.size, 1000.0), motion, 9)
    rec = RunRecord("base", "storm A", "intact", "dynamic", 9, sea / "intact_seed9.json",
                    json.loads((sea / "intact_seed9.json").read_text()))
    ex = extract_run(rec, origin=np.zeros(2), equilibrium=None, restoring_range=None, heading_band_deg=30.0,
                     slack_fraction=0.1)
    assert "non_finite_motion" in ex.flags
    assert not any(f.startswith("offset_drift") for f in ex.flags)
