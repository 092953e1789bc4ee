"""The ``coupling_error`` flag: a run whose staggered line-body step is not resolved says so.

Lumped-mass lines are stepped with the predicted fairlead motion and the body step then
corrects the pose; the lines start the next step from where they were driven, so a mismatch
``d`` between the two is a jump the fairlead element takes, a force error ``EA / l * d``.
When that is of the size of the line's tension the scheme feeds energy in. The test runs the
box barge on four 76 mm chains (20 elements) in Hs 2 m: at dt 0.2 s with one coupling pass the
tension oscillates at two steps and grows into slack-snap; at dt 0.1 s the same sea stays
bounded. The reference for "went wrong" is that dt 0.1 s run (not a moorsim value pasted in):
the flagged run's largest tension is more than twice its, the unflagged run's is not flagged.
"""
from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np

from moorsim.analysis.time_domain import TimeDomainConfig, TimeDomainEnvironment, run_time_domain
from moorsim.analysis.time_domain.run import COUPLING_FORCE_FRACTION, coupling_flags
from moorsim.case.validation import case_from_dict
from moorsim.environment import WaveSpectrum, irregular_waves

from test_time_domain import DEPTH, box_case_dict, db  # noqa: F401  (db: the box's BEM fixture)


def _fake(ea: float, l0: float, table: bool = False):
    model = SimpleNamespace(ea=np.array([ea, ea]), l0=np.array([50.0, l0]),
                            tab_start=np.array([0, 0, 3 if table else 0]))
    return SimpleNamespace(kind="dynamic", sim_names=["A"], models=[model])


def test_flag_is_the_fairlead_element_force_over_the_mean_tension():
    ea, l0, mean = 5e8, 18.0, 3e5
    d_limit = COUPLING_FORCE_FRACTION * mean * l0 / ea          # 1.08e-3 m
    assert coupling_flags(_fake(ea, l0), 0.9 * d_limit, {"A": mean}, 1) == []
    [flag] = coupling_flags(_fake(ea, l0), 1.1 * d_limit, {"A": mean}, 1)
    assert flag.startswith("coupling_error") and "on A" in flag and "coupling_iterations" in flag
    assert f"{1.1 * d_limit * ea / l0 / 1e3:.4g} kN" in flag
    assert f"coupling_tol <= {d_limit:.2g} m" in flag
    # iterating already: the tolerance if it is above the limit, else another dt
    [flag] = coupling_flags(_fake(ea, l0), 1.1 * d_limit, {"A": mean}, 3, tol=1e-2)
    assert "coupling_iterations" not in flag and f"coupling_tol <= {d_limit:.2g} m (now 0.01 m)" in flag
    [flag] = coupling_flags(_fake(ea, l0), 1.1 * d_limit, {"A": mean}, 3, tol=1e-5)
    assert "coupling_tol <=" not in flag and "another dt" in flag
    # not judged: quasi-static lines, tension-table lines, broken lines
    assert coupling_flags(SimpleNamespace(kind="quasi-static"), 1.0, {"A": mean}, 1) == []
    assert coupling_flags(_fake(ea, l0, table=True), 1.0, {"A": mean}, 1) == []
    assert coupling_flags(_fake(ea, l0), 1.0, {"A": mean}, 1, broken={"A": 12.0}) == []


def _run(db, dt: float) -> dict:
    data = box_case_dict()
    for ln in data["lines"]:
        ln["segments"][0]["n_elements"] = 20
    case = case_from_dict(data)
    cfg = TimeDomainConfig(duration=120.0, dt=dt, ramp=10.0, discard=0.0, lines="dynamic", output_dt=0.2,
                           linear_damping=np.diag([1e5, 1e5, 0, 0, 0, 3e7]).tolist())
    env = TimeDomainEnvironment(waves=lambda s: irregular_waves(
        WaveSpectrum("jonswap", {"hs": 2.0, "tp": 8.0}), DEPTH, seed=s, n_components=100,
        heading=0.0, omega_min=0.3, omega_max=2.2))
    res = run_time_domain(case, cfg, env, db)
    [entry] = res["runs"]
    [ds] = res["datasets"].values()
    return {"flags": entry["flags"], "mismatch": entry["fairlead_mismatch_m"],
            "when": entry["fairlead_mismatch_time_s"], "unresolved": entry["coupling_unresolved_steps"],
            "steps": entry["steps"], "tension_max": float(ds.tension.max())}


def test_an_unresolved_staggered_step_is_flagged_and_a_resolved_one_is_not(db):  # noqa: F811
    coarse, fine = _run(db, 0.2), _run(db, 0.1)
    print("dt 0.2:", coarse, "\ndt 0.1:", fine)
    assert not any(f.startswith("coupling_error") for f in fine["flags"])
    assert math.isfinite(fine["tension_max"])
    assert coarse["tension_max"] > 2.0 * fine["tension_max"]          # it did go wrong ...
    [flag] = [f for f in coarse["flags"] if f.startswith("coupling_error")]  # ... and it says so,
    # with when the worst step was and how many ended above coupling_tol (1e-4 m; one pass here)
    assert 0.0 < coarse["when"] <= 120.0 and 0 < coarse["unresolved"] <= coarse["steps"] == 600
    assert f"at t = {coarse['when']:.2f} s ({coarse['unresolved']} of 600 steps ended above coupling_tol)" in flag
