"""The FPV float on its dynamic wires (MISSION.md case C): the coupled line-body step is resolved.

The float is light (1094 kg) and the 9.5 mm wire stiff (EA/l of a 3.9 m element 3.5 MN/m). With one
staggered pass at dt 0.05 s the lines' fairlead nodes end 1.8 mm from the body's, a jump of
6 kN on a wire that carries 1.9 kN: flagged ``coupling_error``. The example iterates the coupling
down to 1e-6 m (``coupling_iterations: 20, coupling_tol: 1e-6``), the passes relaxed with Aitken's
factor and the lines' re-steps at a fixed sub-step level; the plain fixed-point passes stalled at
0.2 mm on one machine (0.03 mm on another).

Reference, independent of moorsim's numbers: in head seas (waves, wind and current along +x)
the layout is symmetric about y = 0, so line L1 must carry what L4 carries and L2 what L3 does.
Variant E1 (154.53 m, taut at its calibrated anchor), 150 s, statistics over the second half.

The slack B1 lines (304.53 m, most of it on the seabed) are resolved only with the wires' segment
damping (``axial_damping: -1``, ASSUMED in the example after MoorDyn's documentation): undamped,
the axial resonance of the 7.6 m segments (about 1540 rad/s) rings in the slack wires, the line
integrator sub-steps to dt/128 and the coupling iterations stall. The damping is 0.1 % of critical
at the wave frequencies: E1's tension statistics do not move with it.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from moorsim.case import load_case
from moorsim.case.validation import case_from_dict
from moorsim.jobs.time_domain import run_time_domain_case

CASE = Path(__file__).resolve().parents[1] / "examples" / "fpv_pentamaran.yaml"


def _head_sea_run(tmp_path: Path, duration: float = 150.0, variant: str = "length_154.53",
                  axial_damping: float | None = None, **coupling) -> tuple[dict, np.ndarray]:
    import json

    import xarray as xr

    case = load_case(CASE)
    data = (case if variant == "base" else case.with_variant(variant)).to_dict()
    if axial_damping is not None:
        data["line_types"]["wire_9p5"]["axial_damping"] = axial_damping
    td = data["analyses"]["time_domain"]
    td.update(duration=duration, ramp=min(30.0, duration / 4), discard=duration / 2, seeds=[1], variants=[], **coupling)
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
def test_example_coupling_is_resolved_over_600_s(tmp_path):
    """Ten minutes of it: all but a few steps (at most 1 in 1000) end within the example's
    coupling_tol of 1e-6 m, none beyond 0.1 mm, and the run is not flagged (measured: one step at
    0.03 mm; mirror lines equal to 1e-11 in mean, std and maximum). With the relaxed passes alone 5 of the 12000 steps
    ended above 1e-5 m (worst 0.11 mm at 503.9 s, flagged): the line integrator refined a sub-step
    in one re-step and not in the next; coupling re-steps now take the first pass's finest level
    throughout. The means and std of mirror lines agree; their maxima, single events, to 3 %
    (measured 2.4 %)."""
    case = load_case(CASE)
    td = case.analyses.time_domain
    entry, t = _head_sea_run(tmp_path, 600.0, coupling_iterations=td.coupling_iterations,
                             coupling_tol=td.coupling_tol)
    assert entry["flags"] == [], entry["flags"]
    assert entry["steps"] == 12000 and entry["fairlead_mismatch_m"] < 1e-4
    assert entry["coupling_unresolved_steps"] <= entry["steps"] // 1000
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


def _example_coupling() -> dict:
    td = load_case(CASE).analyses.time_domain
    return {"coupling_iterations": td.coupling_iterations, "coupling_tol": td.coupling_tol}


def test_example_slack_b1_coupling_is_resolved_and_symmetric(tmp_path):
    """B1 in head seas, 60 s (the float starting its drift on the slack wires), the example's
    settings: every step within coupling_tol, not flagged, mirror lines alike (measured: means and
    std equal to 1e-6)."""
    entry, t = _head_sea_run(tmp_path, 60.0, "base", **_example_coupling())
    assert entry["flags"] == [], entry["flags"]
    assert entry["coupling_unresolved_steps"] == 0
    assert _asymmetry(t, np.mean) < MEAN_ASYMMETRY
    assert _asymmetry(t, np.std) < 5e-3


def test_undamped_slack_b1_is_neither_resolved_nor_symmetric(tmp_path):
    """The check above can fail: the same run with undamped wires (axial_damping 0) leaves steps
    above coupling_tol (measured 8 of 1200, 0.3 mm), is flagged, and its mirror lines differ in
    mean tension by several % (measured 5-11 %)."""
    entry, t = _head_sea_run(tmp_path, 60.0, "base", axial_damping=0.0, **_example_coupling())
    assert entry["coupling_unresolved_steps"] > 0
    assert any(f.startswith("coupling_error") for f in entry["flags"])
    assert _asymmetry(t, np.mean) > 10 * MEAN_ASYMMETRY


def test_segment_damping_leaves_the_taut_e1_wire_alone(tmp_path):
    """The assumed segment damping acts at the segments' axial resonance, not at the wave
    frequencies: E1 over 60 s, damped (the example) against undamped, fairlead tension mean within
    0.5 %, std and maximum within 2 % per line (measured 0.1 %, 1 % and 0.7 %). The undamped run
    iterates its coupling to 1e-5 m, where it is resolved (to 1e-6 m it is not: its mirror lines'
    maxima then differ by 1.4 %)."""
    _, damped = _head_sea_run(tmp_path / "damped", 60.0, **_example_coupling())
    _, undamped = _head_sea_run(tmp_path / "undamped", 60.0, axial_damping=0.0, coupling_iterations=20,
                                coupling_tol=1e-5)
    np.testing.assert_allclose(damped.mean(axis=0), undamped.mean(axis=0), rtol=5e-3)
    np.testing.assert_allclose(damped.std(axis=0), undamped.std(axis=0), rtol=2e-2)
    np.testing.assert_allclose(damped.max(axis=0), undamped.max(axis=0), rtol=2e-2)
