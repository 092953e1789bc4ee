"""The FPV float on its dynamic wires (MISSION.md case C): the coupled line-body step is resolved.

The float is light (1094 kg) and the 9.5 mm wire stiff (EA/l of a 3.9 m element 3.5 MN/m). With one
staggered pass at dt 0.05 s the lines' fairlead nodes end 1.8 mm from the body's, a jump of
6 kN on a wire that carries 1.9 kN: flagged ``coupling_error``. The example iterates the coupling
down to 1e-5 m (``coupling_iterations: 20, coupling_tol: 1e-5``), the passes relaxed with Aitken's
factor and the lines' re-steps at a fixed sub-step level; the plain fixed-point passes stalled at
0.2 mm on one machine (0.03 mm on another).

Reference, independent of moorsim's numbers: in head seas (waves, wind and current along +x)
the layout is symmetric about y = 0, so line L1 must carry what L4 carries and L2 what L3 does.
Variant E1 (154.53 m, taut at its calibrated anchor), 150 s, statistics over the second half.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from moorsim.case import load_case
from moorsim.case.validation import case_from_dict
from moorsim.jobs.time_domain import run_time_domain_case

CASE = Path(__file__).resolve().parents[1] / "examples" / "fpv_pentamaran.yaml"


def _head_sea_run(tmp_path: Path, duration: float = 150.0, **coupling) -> tuple[dict, np.ndarray]:
    import json

    import xarray as xr

    data = load_case(CASE).with_variant("length_154.53").to_dict()
    td = data["analyses"]["time_domain"]
    td.update(duration=duration, ramp=30.0, discard=duration / 2, seeds=[1], variants=[], **coupling)
    td["sea_states"] = data["analyses"]["frequency"]["sea_states"][:1]  # heading 0
    data["analyses"] = {"time_domain": td, "variants": []}
    run_time_domain_case(case_from_dict(data), tmp_path, base_dir=CASE.parent)
    js = next(tmp_path.rglob("*_seed*.json"))
    tension = xr.load_dataset(js.with_suffix(".nc"), engine="h5netcdf")["tension"].values
    return json.loads(js.read_text()), tension[tension.shape[0] // 2:]


# mirror-line bound on the mean tensions of a resolved run (measured 2e-5 over 150 s)
MEAN_ASYMMETRY = 1e-3


def _asymmetry(t: np.ndarray, stat) -> float:
    s = stat(t, axis=0)
    return float(max(abs(s[0] / s[3] - 1.0), abs(s[1] / s[2] - 1.0)))


def test_example_coupling_is_resolved_and_symmetric(tmp_path):
    case = load_case(CASE)
    td = case.analyses.time_domain
    entry, t = _head_sea_run(tmp_path, coupling_iterations=td.coupling_iterations, coupling_tol=td.coupling_tol)
    assert entry["flags"] == [], entry["flags"]
    assert entry["fairlead_mismatch_m"] < 1e-4
    assert _asymmetry(t, np.mean) < MEAN_ASYMMETRY
    assert _asymmetry(t, np.std) < 5e-3       # 1.3e-4
    assert _asymmetry(t, np.max) < 1e-2       # 3e-7


@pytest.mark.slow
def test_example_coupling_is_resolved_at_every_step_over_600_s(tmp_path):
    """Ten minutes of it: no step ends above coupling_tol. With the relaxed passes alone 5 of the
    12000 did (worst 0.11 mm at 503.9 s, flagged): the line integrator refined a sub-step in one
    re-step and not in the next; coupling re-steps now take the first pass's finest level
    throughout. The means and std of mirror lines agree; their maxima, single events, to 3 %
    (measured 2.4 %)."""
    case = load_case(CASE)
    td = case.analyses.time_domain
    entry, t = _head_sea_run(tmp_path, 600.0, coupling_iterations=td.coupling_iterations,
                             coupling_tol=td.coupling_tol)
    assert entry["flags"] == [], entry["flags"]
    assert entry["coupling_unresolved_steps"] == 0 and entry["steps"] == 12000
    assert _asymmetry(t, np.mean) < MEAN_ASYMMETRY    # 5e-5
    assert _asymmetry(t, np.std) < 5e-3               # 1.4e-3
    assert _asymmetry(t, np.max) < 3e-2               # 2.4e-2


@pytest.mark.slow
def test_one_staggered_pass_is_flagged_and_not_symmetric(tmp_path):
    """The check above can fail: the same run with one pass (the default) is flagged, and its
    mirror-image lines' mean tensions fail the resolved run's bound (measured 1 to 5 % apart,
    on two machines)."""
    entry, t = _head_sea_run(tmp_path, coupling_iterations=1, coupling_tol=1e-4)
    assert any(f.startswith("coupling_error") for f in entry["flags"])
    assert _asymmetry(t, np.mean) > MEAN_ASYMMETRY
