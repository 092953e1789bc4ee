"""The FPV float on its dynamic wires (MISSION.md case C): the coupled line-body step is resolved.

The float is light (1094 kg) and the 9.5 mm wire stiff (EA/l of a 3.9 m element 3.5 MN/m). With one
staggered pass at dt 0.05 s the lines' fairlead nodes end 1.8 mm from the body's, a jump of
6 kN on a wire that carries 1.9 kN: flagged ``coupling_error``. The example iterates the coupling
down to 1e-5 m (``coupling_iterations: 20, coupling_tol: 1e-5``), the passes relaxed with Aitken's
factor; the plain fixed-point passes stalled at 0.2 mm on one machine (0.03 mm on another).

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


def _head_sea_run(tmp_path: Path, **coupling) -> tuple[dict, np.ndarray]:
    import json

    import xarray as xr

    data = load_case(CASE).with_variant("length_154.53").to_dict()
    td = data["analyses"]["time_domain"]
    td.update(duration=150.0, ramp=30.0, discard=75.0, seeds=[1], variants=[], **coupling)
    td["sea_states"] = data["analyses"]["frequency"]["sea_states"][:1]  # heading 0
    data["analyses"] = {"time_domain": td, "variants": []}
    run_time_domain_case(case_from_dict(data), tmp_path, base_dir=CASE.parent)
    js = next(tmp_path.rglob("*_seed*.json"))
    tension = xr.load_dataset(js.with_suffix(".nc"), engine="h5netcdf")["tension"].values
    return json.loads(js.read_text()), tension[tension.shape[0] // 2:]


# mirror-line bound on the mean tensions of a resolved run (measured 1.3e-4)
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
    assert _asymmetry(t, np.std) < 5e-3       # 7.6e-4
    assert _asymmetry(t, np.max) < 1e-2       # 1.0e-3


@pytest.mark.slow
def test_one_staggered_pass_is_flagged_and_not_symmetric(tmp_path):
    """The check above can fail: the same run with one pass (the default) is flagged, and its
    mirror-image lines' mean tensions fail the resolved run's bound (measured 1 to 5 % apart,
    on two machines)."""
    entry, t = _head_sea_run(tmp_path, coupling_iterations=1, coupling_tol=1e-4)
    assert any(f.startswith("coupling_error") for f in entry["flags"])
    assert _asymmetry(t, np.mean) > MEAN_ASYMMETRY
