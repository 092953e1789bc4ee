"""When do the Python and the compiled coupled loops part? (the squid's slack-snap sensitivity)

The squid example's time domain (``examples/squid_vessel.yaml``), its 1.5 m regular sea only,
``duration`` seconds, run in both loops; prints the first time the fairlead tension differs by
more than 1e-9 ... 100 N, the first time the motions differ by 1e-9, and both maxima. The loops
compute the same step (equal to round-off); a run whose chain goes slack and snaps on a
frictional seabed amplifies that round-off exponentially.

Run:  python benchmarks/loop_divergence.py [duration_s=60]
Measured 2026-12-24: 1e-9 N at 0.18 s, 1e-6 N at 19.7 s, 1 N at 33.9 s, 100 N at 34.1 s.
"""
import copy
import os
import sys
import tempfile
from pathlib import Path

import numpy as np
import xarray as xr
import yaml

from moorsim.case.validation import case_from_dict
from moorsim.jobs.time_domain import run_time_domain_case


def main() -> None:
    p = Path(__file__).resolve().parents[1] / "examples" / "squid_vessel.yaml"
    duration = float(sys.argv[1]) if len(sys.argv) > 1 else 60.0
    d = yaml.safe_load(p.read_text())
    td = d["analyses"]["time_domain"]
    td.update(duration=duration, discard=5.0, ramp=30.0)
    td["sea_states"] = td["sea_states"][2:3]
    d["analyses"] = {"time_domain": td}
    d.pop("design", None)
    d.pop("variants", None)
    res = {}
    with tempfile.TemporaryDirectory() as tmp:
        for loop in ("python", "compiled"):
            os.environ["MOORSIM_TD_LOOP"] = loop
            out = Path(tmp) / loop
            run_time_domain_case(case_from_dict(copy.deepcopy(d)), out, base_dir=p.parent)
            f = next(q for q in out.rglob("*_seed*.nc") if "statistics" not in q.name)
            res[loop] = xr.load_dataset(f, engine="h5netcdf")
    a, b = res["python"], res["compiled"]
    t = a.time.values
    dT = np.abs(a.tension.values[:, 0] - b.tension.values[:, 0])
    dx = np.abs(a.motion.values - b.motion.values).max(axis=1)
    for thr in (1e-9, 1e-6, 1e-3, 1.0, 100.0):
        k = np.flatnonzero(dT > thr)
        print(f"tension diff > {thr:g} N first at t = {t[k[0]] if k.size else None}")
    k = np.flatnonzero(dx > 1e-9)
    print("motion diff > 1e-9 first at", t[k[0]] if k.size else None)
    print(f"largest tension: python {a.tension.values.max():.1f} N, compiled {b.tension.values.max():.1f} N")


if __name__ == "__main__":
    main()
