"""Paper-layout tables and the results-folder reader, on a results folder written by hand.

The time series are chosen so that every statistic and moment has a closed form
worked out here, independent of moorsim's statistics code.
"""
from __future__ import annotations

import json
import math

import numpy as np
import pytest

from moorsim.analysis.time_domain.outputs import ChunkWriter
from moorsim.case.paper_tables_section import PaperTable
from moorsim.errors import CaseError
from moorsim.report.paper import check_paper_tables, table_kinds, write_paper_tables
from moorsim.report.paper.kinds.time_domain import moments_about, point_motion
from moorsim.results import ResultsFolder

LINES = ["L1", "L2"]


def _run(folder, stem: str, motion: np.ndarray, force: np.ndarray, moment: np.ndarray, tension: np.ndarray,
         t: np.ndarray, *, condition="intact", model="quasi-static", seed=1, discard=0.0, flags=()):
    """Write one run as moorsim's time domain does: netCDF + JSON."""
    n = t.size
    w = ChunkWriter(folder / f"{stem}.nc", LINES, {"condition": condition, "seed": seed})
    w.write({"time": t, "motion": motion, "velocity": np.zeros((n, 6)), "fairlead_force": force,
             "fairlead_moment": moment, "tension": tension, "anchor_force": np.zeros((n, 2, 3)),
             "anchor_uplift_deg": np.zeros((n, 2)), "wave_elevation": np.zeros(n), "wave_load": np.zeros((n, 6))})
    w.close()
    entry = {"condition": condition, "lines_model": model, "seed": seed, "statistics": {"discard": discard},
             "flags": list(flags)}
    (folder / f"{stem}.json").write_text(json.dumps(entry))


@pytest.fixture()
def results(tmp_path):
    """Sea state 'storm A' (folder storm_A): two seeds quasi-static, one dynamic."""
    (tmp_path / "summary.json").write_text(json.dumps({"base": {}, "variants": []}))
    td = tmp_path / "time_domain"
    sea = td / "storm_A"
    sea.mkdir(parents=True)
    (td / "time_domain.json").write_text(json.dumps({"sea_states": [{"name": "storm A", "decay": [
        {"dof": "surge", "period_s": 53.0}]}], "variants": []}))
    t = np.arange(0.0, 100.0, 1.0)
    n = t.size
    for seed, amp in ((1, 1.0), (2, 3.0)):
        motion = np.zeros((n, 6))
        motion[:, 0] = -10.0 + amp * np.sin(2 * np.pi * t / 10.0)  # surge: mean -10, max -10 + amp
        motion[:, 5] = math.radians(90.0)  # yawed 90 deg throughout
        force = np.zeros((n, 2, 3))
        force[:, 0] = [923.9e3, 0.0, -1058.1e3]
        force[:, 1] = [0.0, 782.6e3, -969.3e3]
        tension = np.linalg.norm(force, axis=2)
        moment = np.zeros((n, 2, 3))
        _run(sea, f"intact_quasi-static_seed{seed}", motion, force, moment, tension, t, seed=seed, discard=20.0)
    motion = np.zeros((n, 6))
    _run(sea, "intact_dynamic_seed1", motion, np.ones((n, 2, 3)), np.zeros((n, 2, 3)), np.ones((n, 2)), t,
         model="dynamic", flags=["yaw_runaway: test"])
    return ResultsFolder(tmp_path)


def test_reader_finds_runs_with_their_sea_state_names(results):
    runs = results.runs()
    assert sorted((r.sea_state, r.lines_model, r.seed) for r in runs) == [
        ("storm A", "dynamic", 1), ("storm A", "quasi-static", 1), ("storm A", "quasi-static", 2)]
    assert results.time_domain_sea_states() == ["storm A"]
    assert results.runs(lines_model="dynamic")[0].flags == ["yaw_runaway: test"]
    assert results.decay()[0]["period_s"] == 53.0


def test_point_motion_of_a_yawed_body():
    # yaw 90 deg turns body +x into global +y: the point (10, 0, -5) sits at (0, 10, -5) from the reference
    m = np.zeros((1, 6))
    m[0, 5] = math.pi / 2
    p = point_motion(m, np.array([10.0, 0.0, -5.0]))
    assert p[0, :3] == pytest.approx([0.0, 10.0, -5.0], abs=1e-12)


def test_moment_about_the_cog_by_hand():
    # SEED_DATA A: the turret 84.62 m forward of and 14.84 m below the CoG; line 2 Fx 923.9 kN, Fz -1058.1 kN.
    # About the CoG: My = z Fx - x Fz = (-14.84)(923.9e3) - (84.62)(-1058.1e3) = 7.5823e7 N m.
    F = np.array([[[923.9e3, 0.0, -1058.1e3]]])
    r_f = np.array([0.0, 0.0, -20.42])  # fairlead from the reference point (turret centre at the waterline)
    M_ref = np.cross(r_f, F[0, 0])[None, None, :]
    cog = np.array([-84.62, 0.0, -20.42 + 14.84])  # body coordinates of the CoG
    M = moments_about(M_ref, F, np.zeros((1, 6)), cog)
    assert M[0, 0, 1] == pytest.approx((-14.84) * 923.9e3 - 84.62 * (-1058.1e3), rel=1e-12)


def test_motion_table_averages_seeds_and_prints_the_paper(results, tmp_path):
    spec = PaperTable(name="motions", kind="motion_statistics", source="paper, Table 3",
                      options={"sea_state": "storm A", "dofs": ["surge", "yaw"], "lines_models": ["quasi-static"]},
                      reference={"surge": {"mean": -101.0}})
    index = write_paper_tables(results, [spec], tmp_path / "paper")
    assert index["tables"][0]["status"] == "ok"
    row = {r["DOF"]: r for r in index["tables"][0]["tables"][0]["rows"]}
    # over t >= 20 s the sine has whole periods: mean -10; sampled every 1 s its largest sample is
    # sin(2 pi 2/10) (t = 2 s and 3 s of each period); the seeds' amplitudes 1 and 3 average to 2
    assert row["surge"]["mean quasi-static"] == pytest.approx(-10.0, abs=1e-9)
    assert row["surge"]["max quasi-static"] == pytest.approx(-10.0 + 2.0 * math.sin(2 * np.pi * 0.2), abs=1e-9)
    assert row["surge"]["mean paper"] == -101.0
    assert row["yaw"]["mean quasi-static"] == pytest.approx(90.0)
    assert "| surge | m |" in (tmp_path / "paper" / "tables.md").read_text()


def test_fairlead_table_units_and_flags(results, tmp_path):
    spec = PaperTable(name="lines", kind="fairlead_statistics",
                      options={"sea_state": "storm A", "lines": ["L2"], "components": ["Fy", "T"]},
                      reference={"L2": {"T": {"mean": 1245.8e3}}})
    index = write_paper_tables(results, [spec], tmp_path / "paper")
    tab = index["tables"][0]["tables"][0]
    rows = {r["component"]: r for r in tab["rows"]}
    assert rows["Fy"]["mean quasi-static"] == pytest.approx(782.6)
    assert rows["T"]["mean quasi-static"] == pytest.approx(math.hypot(782.6, 969.3))
    assert rows["T"]["mean paper"] == pytest.approx(1245.8)
    assert rows["T"]["unit"] == "kN"
    assert any("FLAGGED" in n for n in tab["notes"])  # the dynamic run's flag is not passed over


def test_a_table_that_fails_leaves_the_others(results, tmp_path):
    bad = PaperTable(name="bad", kind="motion_statistics", options={"sea_state": "nope"})
    good = PaperTable(name="good", kind="motion_statistics", options={"sea_state": "storm A"})
    index = write_paper_tables(results, [bad, good], tmp_path / "paper")
    assert [t["status"] for t in index["tables"]] == ["failed", "ok"]
    assert "nope" in index["tables"][0]["error"]
    assert (tmp_path / "paper" / "good.csv").is_file()


def test_bad_kind_and_options_named_before_the_run():
    from moorsim.case.validation import case_from_dict

    base = {"name": "t", "water": {"depth": 100.0}, "line_types": {"c": {"diameter": 0.1, "mass_per_length": 50.0,
                                                                          "ea": 1e8}},
            "lines": [{"name": "L1", "anchor": [400.0, 0.0], "fairlead": [0.0, 0.0, 0.0], "fairlead_on": "fixed",
                       "segments": [{"type": "c", "length": 450.0}]}]}
    case = case_from_dict(base | {"analyses": {"paper_tables": [{"name": "x", "kind": "no_such"}]}})
    with pytest.raises(CaseError, match=r"analyses.paper_tables\[0\] 'x'.kind = 'no_such'"):
        check_paper_tables(case)
    case = case_from_dict(base | {"analyses": {"paper_tables": [
        {"name": "x", "kind": "fairlead_statistics", "options": {"sea_state": "s", "force_unit": "lbf"}}]}})
    with pytest.raises(CaseError, match=r"paper_tables\[0\] 'x'.options.force_unit = 'lbf'"):
        check_paper_tables(case)
    assert {"motion_statistics", "fairlead_statistics"} <= set(table_kinds())


def test_round_off_lengths_and_angles_print_as_zero():
    """3e-15 deg of yaw in a collinear sea is round-off, not a result: Markdown and HTML show 0
    (by the header's unit or the row's unit cell); forces and real small angles keep their digits."""
    from moorsim.report.html.paper_section import paper_section
    from moorsim.report.paper import Table

    t = Table("motions", "Motions", ["DOF", "unit", "mean", "max (kN)"],
              [["yaw", "deg", 3e-15, 2e-15], ["surge", "m", -12.5, 1e-12], ["pitch", "deg", 2.4e-6, None]])
    md = t.to_markdown()
    assert "| yaw | deg | 0 | 2e-15 |" in md      # the kN column is not a length: printed as it is
    assert "| surge | m | -12.5 | 1e-12 |" in md
    assert "| pitch | deg | 2.4e-06 | - |" in md

    class Results:
        paper_tables = {"tables": [{"name": "m", "status": "ok", "tables": [
            {"name": "motions", "columns": t.columns, "rows": t.as_records()}]}]}

    html_table = paper_section(Results()).blocks[0]
    texts = [[c.text for c in row] for row in html_table.rows]
    assert texts[0][2] == "0" and texts[0][3] != "0"
    assert texts[2][2] == "2.4e-06"
