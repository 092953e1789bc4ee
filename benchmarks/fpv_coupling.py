"""The FPV study's coupled run: is the staggered line-body step resolved at the study's dt?

Case C (``examples/fpv_pentamaran.yaml``) in the study's head sea (``heading_0``: JONSWAP Hs
0.77 m, Tp 3.66 s, wind and current) with its dynamic wires, ``duration`` seconds (half of it
discarded, 30 s ramp), compiled loop. Each setting ``VARIANT:DT:ITERATIONS:TOL[:DAMPING]`` (``base``
= B1, the 304.53 m slack lines; ``length_154.53`` = E1, taut at its calibrated anchor, 1.97 kN;
``DAMPING`` the wire's ``axial_damping`` instead of the example's, e.g. ``0`` undamped) is run in
turn. Printed: wall time, the run's largest fairlead mismatch (how far the lines'
fairlead nodes end from the body's), its ``coupling_error`` flag, and the largest fairlead
tension per line. In head seas the layout is symmetric about y = 0, so L1 = L4 and L2 = L3 is
an independent check of a resolved run.

The forced-motion convergence of this wire (``tests/test_fpv_wire_convergence.py``: maximum
tension within 1 % of the step-halved run at dt 0.05 s) does not carry over to the coupled
run: the float is light (1094 kg) and the 9.5 mm wire stiff (EA/l of a 3.9 m element 3.5 MN/m),
so the body's predictor error becomes a tension jump on the wire.

Run:  python benchmarks/fpv_coupling.py [duration_s=600] [VARIANT:DT:ITERATIONS:TOL[:DAMPING] ...]

Measured 2026-12-25 06:20-06:35 UTC (2 cores), segment damping ratio 1 (``axial_damping: -1``, the
example since then) against undamped wires, coupling to 1e-6 m (1e-5 m undamped where said):

- B1, 60 s: damped 4.2 s, every step within 1e-6 m, not flagged, mean tension 76.4, 126.7, 126.7,
  76.4 N (mirror lines equal); undamped (1e-5 m) 8.3 s, 8 steps above, 0.30 mm, flagged,
  62.9, 67.4, 74.6, 71.0 N, std 55-123 N (the segments' axial resonance ringing);
- B1, 300 s, damped: 11.4 s (1.9 ms a step), 12 of 6000 steps above 1e-6 m (worst 0.14 mm,
  flagged), mean 95.0, 143.7, 143.5, 94.8 N;
- E1, 60 s: damped (1e-6 m) against undamped (1e-5 m), mean tension 1884.8 / 1883.7 N, std
  444.0 / 448.3 N, maximum 3455 / 3478 N (line L1): the damping leaves the wave-frequency
  dynamics alone.

Earlier the same day, undamped wires (the example until then), 600 s, the coupling passes relaxed
with Aitken's factor and the lines' re-steps at the first pass's finest sub-step level:

- E1, one pass: mismatch 2.39 mm, 11606 of 12000 steps above 1e-4 m, flagged, 27.7-45.8 s;
  maximum tension L1-L4 3.86, 5.34, 5.53, 3.74 kN (not symmetric);
- E1, 20 passes to 1e-5 m: 0.010 mm, 0 steps above 1e-5 m, not flagged, 20.9 s (1.5 ms a step);
  3.81, 5.41, 5.41, 3.72 kN; second-half mean 1.8728, 2.0582, 2.0585, 1.8727 kN and std
  0.4193, 0.8637, 0.8623, 0.4187 kN (symmetric);
- B1, one pass: 8.79 mm, flagged, 70.5 s; 1.48, 1.05, 1.60, 2.36 kN;
- B1, 20 passes to 1e-5 m: 0.92 mm at 159.3 s, 96 of 12000 steps above 1e-5 m, flagged, 139 s;
  0.94, 0.97, 0.60, 2.02 kN; second-half mean 92, 157, 156, 93 N, std 58, 44, 43, 76 N (not
  symmetric).

Relaxed passes with adaptive re-steps (earlier the same day): E1 0.111 mm at 503.9 s, 5 steps
above 1e-5 m (the line integrator's sub-step choice flip-flopped between re-steps), flagged,
14.4 s; B1 2.08 mm, 63 steps. Plain fixed-point passes (2026-12-24, another machine): E1
0.030 mm, B1 3.92 mm; on this machine the plain passes left E1 at 0.2 mm over 150 s.

And over 120 s of E1 (plain passes, before the relaxation): dt 0.025 s with one pass is worse than dt 0.05 s, mismatch 37 mm (129.5 kN
on L4 by the flag's measure) and a maximum of 28.9 kN on L1 against 3.7 kN (a smaller dt does not
help here); 3 to 20 passes at coupling_tol 1e-4 all stop at 0.29 mm
(flagged), 1e-5 reaches 0.013 mm.
"""
from __future__ import annotations

import json
import logging
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import xarray as xr

from moorsim.case import load_case
from moorsim.case.validation import case_from_dict
from moorsim.jobs.time_domain import run_time_domain_case

ROOT = Path(__file__).resolve().parents[1]
CASE = ROOT / "examples" / "fpv_pentamaran.yaml"


def one_run(variant: str, duration: float, dt: float, iterations: int, tol: float,
            axial_damping: float | None = None) -> dict:
    """The head-sea run of ``variant`` with ``dt`` (s), ``coupling_iterations`` and ``coupling_tol``
    (m), and the wire's ``axial_damping`` if given; its JSON entry, wall time and fairlead tensions."""
    case = load_case(CASE)
    data = (case if variant == "base" else case.with_variant(variant)).to_dict()
    if axial_damping is not None:
        data["line_types"]["wire_9p5"]["axial_damping"] = axial_damping
    td = data["analyses"]["time_domain"]
    td.update(duration=duration, seeds=[1], variants=[], discard=duration / 2, ramp=min(30.0, duration / 4),
              dt=dt, coupling_iterations=iterations, coupling_tol=tol)
    td["sea_states"] = data["analyses"]["frequency"]["sea_states"][:1]
    data["analyses"] = {"time_domain": td, "variants": []}
    with tempfile.TemporaryDirectory() as tmp:
        tic = time.perf_counter()
        run_time_domain_case(case_from_dict(data), Path(tmp), base_dir=CASE.parent)
        wall = time.perf_counter() - tic
        js = next(Path(tmp).rglob("*_seed*.json"))
        entry = json.loads(js.read_text())
        tension = xr.load_dataset(js.with_suffix(".nc"), engine="h5netcdf")["tension"].values
    return {"entry": entry, "wall": wall, "tension": tension}


def main() -> None:
    duration = float(sys.argv[1]) if len(sys.argv) > 1 else 600.0
    settings = sys.argv[2:] or ["length_154.53:0.05:1:1e-4", "length_154.53:0.05:20:1e-6",
                                "base:0.05:1:1e-4", "base:0.05:20:1e-6", "base:0.05:20:1e-5:0"]
    logging.getLogger("moorsim").setLevel(logging.ERROR)
    for s in settings:
        variant, dt, iterations, tol, *damping = s.split(":")
        r = one_run(variant, duration, float(dt), int(iterations), float(tol),
                    float(damping[0]) if damping else None)
        e, t = r["entry"], r["tension"]
        damp = f", axial_damping {damping[0]}" if damping else ""
        print(f"{variant}, dt {dt} s, coupling_iterations {iterations}, coupling_tol {tol} m{damp}: {r['wall']:.1f} s wall, "
              f"{1e6 * e['wall_time_s'] / e['steps']:.0f} us a step; fairlead mismatch "
              f"{1e3 * e['fairlead_mismatch_m']:.3f} mm at t = {e['fairlead_mismatch_time_s'] or 0:.2f} s, "
              f"{e['coupling_unresolved_steps']} of {e['steps']} steps above coupling_tol")
        print("  max fairlead tension per line (kN), whole run:", np.round(np.nanmax(t, axis=0) / 1e3, 2).tolist())
        half = t[t.shape[0] // 2:]
        print("  the same over the second half:", np.round(np.nanmax(half, axis=0) / 1e3, 2).tolist())
        print("  mean and std over the second half (kN):", np.round(np.nanmean(half, axis=0) / 1e3, 4).tolist(),
              np.round(np.nanstd(half, axis=0) / 1e3, 4).tolist())
        print("  flags:", e.get("flags") or "none")


if __name__ == "__main__":
    main()
