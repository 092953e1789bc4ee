"""Quasi-static lines solved once a step (``line_solves: step``) against a solve at every
Newton iterate (``iteration``, the reference).

The step's one solve is at the predicted pose ``x_p``; the Newton iteration corrects its load
with the mooring stiffness, ``F(x1) = F(x_p) - K (x1 - x_p)``, and the tensions recorded are
those of the solve. Both differ from a solve at the end pose ``x1`` by at most the line's
axial stiffness times ``|x1 - x_p| = dt^2/4 |a1 - a_p|``, which the run reports
(``line_solve_offset_m``). On the semi (nine chains, EA/L about 1.5e6 N/m, tensions about
5e5 N, dt 0.1 s) an offset of 1e-5 m bounds the tension difference by 3e-5 of the tension;
the test asserts the runs agree to 1e-4 of each series' scale with the offset below 1e-4 m
(measured: 9e-8 on the motions, 1e-6 on the tensions).
"""
from __future__ import annotations

import json

import numpy as np

from test_time_domain_compiled import FLOOR, _example, _runs


def test_one_solve_a_step_matches_a_solve_at_every_iterate(tmp_path, monkeypatch):
    base = _example("semi_fowt.yaml", 120.0, {"omega": {"min": 0.1, "max": 2.0, "n": 8}}, output_dt=0.1)
    runs, entries = {}, {}
    for mode in ("iteration", "step"):
        data = dict(base, analyses={"time_domain": dict(base["analyses"]["time_domain"], line_solves=mode)})
        runs[mode] = _runs(data, tmp_path / mode, monkeypatch, "compiled")
        entries[mode] = [json.loads(p.read_text()) for p in (tmp_path / mode).rglob("*_seed*.json")]
    assert all(e["line_solves"] == "iteration" and e["line_solve_offset_m"] == 0.0 for e in entries["iteration"])
    for e in entries["step"]:
        assert e["time_loop"] == "compiled"
        print("line_solve_offset_m", e["line_solve_offset_m"])
        assert 0.0 < e["line_solve_offset_m"] < 1e-4, e["line_solve_offset_m"]
    for name, ref in runs["iteration"].items():
        got = runs["step"][name]
        for var in ("motion", "tension", "fairlead_force"):
            x, y = ref[var].values, got[var].values
            xm, ym = x.reshape(x.shape[0], -1), y.reshape(y.shape[0], -1)
            scale = np.maximum(np.max(np.abs(xm), axis=0), FLOOR[var])
            err = float(np.max(np.max(np.abs(xm - ym), axis=0) / scale))
            print(f"{name} {var}: step vs iteration {err:.2e} of the scale")
            assert err <= 1e-4, (name, var, err)
