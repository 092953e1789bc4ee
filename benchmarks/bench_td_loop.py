"""Benchmark: the compiled coupled loop against the Python loop on a case's time-domain runs (issue 13, goal 3).

The case's ``analyses.time_domain`` (default ``examples/semi_fowt.yaml``: nine quasi-static chains,
rotor thrust in API wind, current, state-space radiation memory, dt 0.1 s) reduced to its first
sea state, one seed, no variants and no decay, ``duration`` seconds long, run twice through the
main job's time-domain path (:func:`moorsim.jobs.time_domain.run_time_domain_case`):
with ``MOORSIM_TD_LOOP=python`` (the Python loop) and with the compiled loop. A warm-up run of
each loop first (numba compilation and the BEM database, cached on disk, are not timed).

Prints per loop: the run's wall time as its JSON reports it (``wall_time_s``: equilibrium,
set-up, the steps, output files, statistics), steps, microseconds per step, Newton iterations per
step, and the ratio; then the largest relative difference of the two loops' motions and tensions
(they compute the same step: ~1e-9 or less). The machine's load average is printed with them:
on a shared machine the figures are noisy.

Run:  python benchmarks/bench_td_loop.py [case.yaml=examples/semi_fowt.yaml] [duration_s=1800]

``case`` may also be ``box:dynamic`` or ``box:quasi-static``: the box barge of ``bench_batch.py``
(four 360 m chains of 20 elements, JONSWAP Hs 2 m, dt 0.2 s) with those lines.

Measured 2026-12-16 (2 cores shared, load average 2.1-2.3), ``python benchmarks/bench_td_loop.py
examples/semi_fowt.yaml 900``: Python loop 27.04 s run wall time for 9000 steps (3004 us a step,
set-up and output included), compiled loop 5.26 s (585 us), ratio 5.1; 2.92 Newton iterations a
step in both; motions equal to 8.7e-9 of the scale (sway, roll, yaw: 1e-14 m / rad absolute on a
1e-6 floor; surge, heave, pitch 1e-15 relative), tensions 5.3e-11. A profile of the compiled run
(``python -m cProfile -m moorsim.cli run``, 1800 s, load ~4.5) puts 389 us a step inside the
compiled loop: three catenary solves of the nine lines (one per Newton iteration, ~65 us each
at that load), the 200-component wave sum (~25 us) and the rest.

Dynamic lines (2026-12-24, 2 cores shared, load average 2.5-3.4), compiled loop of
:func:`moorsim.analysis.time_domain.compiled_loop.advance_dynamic` against the Python loop:

- the box of ``bench_batch.py`` in Hs 1 m (a copy of ``box:dynamic`` with ``hs: 1.0``), 1200 s at
  dt 0.2 s: 715-1229 us a step in Python, 150-181 us compiled, ratio 4.5-7.8 (run wall time);
  motions equal to 1e-12 m, tensions to 1.7e-12 of the scale;
- ``box:dynamic 1200`` (Hs 2 m): 4885-5504 us against 3997-4540 us, ratio 1.2: the lines take
  most of a step once they go slack and snap (after ~40 s; the series of the two loops then part,
  as the Python loop's own do for a 1e-15 m change of the start);
- ``examples/fpv_pentamaran.yaml 600`` (four 40-element wires, dt 0.05 s): 6969 us against
  5377 us, ratio 1.3: the implicit wires sub-step their 0.05 s step ~45 times (130-180 force
  evaluations, 70-100 factorisations and ~20 rejected sub-steps per body step and line, from
  their ``ctrl`` counters): the line integrator, not the loop, is the cost there. The series part
  after ~10 s, as above.

The main job end to end, 3 h of the semi (``moorsim run`` of examples/semi_fowt.yaml reduced to
one seed, no variants, decay, damaged case or restoring curves; warm caches): 13 min 12 s wall,
301 s user CPU before (main at 820702c, Python loop, load 5-8, 38 % of a core), 1 min 09 s
wall, 44.8 s user CPU after (load 4.6-5.1, 66 %): 11.5x in wall time, 6.7x in CPU time.
"""
from __future__ import annotations

import copy
import json
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import xarray as xr
import yaml

from moorsim.jobs.time_domain import run_time_domain_case
from moorsim.case.validation import case_from_dict

ROOT = Path(__file__).resolve().parents[1]


def reduced(path: Path, duration: float | None) -> dict:
    """The case at ``path`` (or ``box:LINES``, the box barge of ``bench_batch.py``) reduced to its
    first sea state and seed, intact, no variants or decay (plain data); ``duration`` (s)
    replaces the run's (``None``: the case's own; the box needs one)."""
    if str(path).startswith("box:"):
        sys.path.insert(0, str(Path(__file__).resolve().parent))
        from bench_batch import box_case

        data = box_case(duration, str(path)[4:], 1)
    else:
        data = yaml.safe_load(path.read_text())
    td = data["analyses"]["time_domain"]
    duration = float(td.get("duration", 3600.0) if duration is None else duration)
    td.update(duration=duration, seeds=[td.get("seeds", [1])[0]], variants=False)
    td["discard"] = min(float(td.get("discard", 0.0)), 0.5 * float(duration))  # must be shorter than the run
    td.pop("decay", None)
    # the time domain's own sea states, else the frequency analysis's (Case.sea_states), else the
    # top-level environment (left as it is: one sea state)
    seas = td.get("sea_states") or (data["analyses"].get("frequency") or {}).get("sea_states")
    if seas:
        td["sea_states"] = seas[:1]
    td.pop("conditions", None)
    if isinstance(td.get("lines"), list):
        td["lines"] = td["lines"][0]
    data["analyses"] = {"time_domain": td}
    data.pop("variants", None)
    return data


def run(data: dict, loop: str, out: Path, base_dir: Path) -> tuple[dict, xr.Dataset]:
    os.environ["MOORSIM_TD_LOOP"] = loop
    run_time_domain_case(case_from_dict(copy.deepcopy(data)), out, base_dir=base_dir)
    js = [p for p in out.rglob("*_seed*.json")]
    entry = json.loads(js[0].read_text())
    ds = xr.load_dataset(js[0].with_suffix(".nc"), engine="h5netcdf")
    return entry, ds


def main() -> None:
    case_file = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "examples" / "semi_fowt.yaml"
    duration = float(sys.argv[2]) if len(sys.argv) > 2 else 1800.0
    data = reduced(case_file, duration)
    warm = copy.deepcopy(data)
    warm["analyses"]["time_domain"].update(duration=20.0, ramp=5.0, discard=5.0)
    res = {}
    with tempfile.TemporaryDirectory() as tmp:
        for loop in ("python", "compiled"):
            run(warm, loop, Path(tmp) / f"warm_{loop}", case_file.parent)
        for loop in ("python", "compiled"):
            load0 = os.getloadavg()[0]
            tic = time.perf_counter()
            entry, ds = run(data, loop, Path(tmp) / loop, case_file.parent)
            total = time.perf_counter() - tic
            res[loop] = (entry, ds, total, load0, os.getloadavg()[0])
    print(f"\n{case_file.name}: {duration:g} s, dt {data['analyses']['time_domain']['dt']} s, "
          f"lines {data['analyses']['time_domain']['lines']}")
    print(f"{'loop':10s} {'run wall s':>10s} {'steps':>8s} {'us/step':>8s} {'newton/step':>11s} "
          f"{'case wall s':>11s} {'load avg':>12s}  loop used")
    for loop, (e, _, total, l0, l1) in res.items():
        us = 1e6 * e["wall_time_s"] / e["steps"]
        print(f"{loop:10s} {e['wall_time_s']:10.2f} {e['steps']:8d} {us:8.1f} "
              f"{e['newton_iterations'] / e['steps']:11.2f} {total:11.2f} {l0:5.2f}->{l1:5.2f}  {e['time_loop']}")
    rp, rc = res["python"][0], res["compiled"][0]
    print(f"ratio python / compiled (run wall time): {rp['wall_time_s'] / rc['wall_time_s']:.1f}")
    a, b = res["python"][1], res["compiled"][1]
    for var in ("motion", "tension"):
        x, y = a[var].values, b[var].values
        scale = np.maximum(np.max(np.abs(x), axis=0), 1e-6)
        print(f"largest difference of {var}: {float(np.max(np.max(np.abs(x - y), axis=0) / scale)):.2e} "
              "of the series' largest magnitude")


if __name__ == "__main__":
    main()
