"""Benchmark: batch efficiency of ``moorsim run`` on a local Dask cluster (issue 12).

Eight independent coupled runs (a 30 x 15 x 5 m box barge on four 76 mm chains in 100 m of
water, JONSWAP Hs 1 m Tp 8 s, eight seeds; lumped-mass dynamic lines by default) are run by
:func:`moorsim.jobs.run.run_case` with 1 worker (in process, no Dask) and with 2 workers
(a ``LocalCluster`` of two single-threaded processes), each into a fresh results folder. The
hydrodynamic database is computed once before (cached), so both batches load it.

Reported, per worker count: the wall time of the whole ``run_case`` (cluster start, workers'
imports and numba cache loading, statics, the eight runs, post-processing) and of the task phase
(from the log: first task start to last task end), and the batch efficiency

    efficiency(N) = T(1) / (N * T(N))          (1: perfect; goal >= 0.8 per worker)

on both measures. The machine's load average is printed before and after each batch: on a
shared machine the efficiency is only as good as the cores left free by others (with a load of
L on C cores, two workers get roughly min(2, C * 2 / (L + 2)) cores).

Run:  python benchmarks/bench_batch.py [duration_s=600] [lines=dynamic|quasi-static] [runs=8] [--repeat K]
      python benchmarks/bench_batch.py semi [runs=8] [--repeat K]

``--repeat K`` runs the two batches K times, alternated (1, 2, 1, 2, ...), and also prints the
efficiency of the best time of each: a shared machine's other users only ever add time, and
on this one the same three-hour run took 7.2 to 10.5 s within half an hour.

``semi``: the semi FOWT study's own runs instead (``examples/semi_fowt.yaml``: three-hour
quasi-static runs in the rated sea, the first ``runs`` seeds of the base case; no variants,
decay or fatigue). Its tasks cost the same each; the box barge's dynamic runs do not (a seed
whose chains go slack sub-steps them many times more: 0.5 to 15.6 s for the same 600 s), and
since the compiled loop took over dynamic lines a 600 s box run is a few seconds, so the fixed
costs (cluster start, the workers' imports) weigh on the box batch more than on a real study.
"""
from __future__ import annotations

import math
import os
import re
import shutil
import sys
import tempfile
import time
from datetime import datetime
from pathlib import Path

L, B, T, DEPTH, RHO = 30.0, 15.0, 5.0, 100.0, 1025.0


def box_case(duration: float, lines: str, runs: int) -> dict:
    """The benchmark case (plain data)."""
    moor = []
    for k, (sx, sy) in enumerate([(1, 1), (-1, 1), (-1, -1), (1, -1)]):
        fx, fy = sx * L / 2, sy * B / 2
        ax, ay = fx + 330.0 * sx / math.sqrt(2), fy + 330.0 * sy / math.sqrt(2)
        moor.append({"name": f"L{k + 1}", "anchor": [ax, ay], "fairlead": [fx, fy, -3.0],
                     "segments": [{"type": "chain", "length": 360.0, "n_elements": 20}]})
    return {
        "name": "bench_batch", "water": {"depth": DEPTH, "density": RHO},
        "line_types": {"chain": {"catalog": {"material": "chain_studless", "grade": "R3", "nominal_diameter": 0.076}}},
        "body": {"mass": RHO * L * B * T, "cog": [0, 0, -1.0], "radii_of_gyration": [5.0, 9.0, 9.5],
                 "hydrostatics": {"waterplane": {"area": L * B, "ixx": L * B**3 / 12, "iyy": B * L**3 / 12,
                                                 "cob": [0, 0, -T / 2]}}},
        "lines": moor,
        "hydro": {"hull": {"type": "box", "length": L, "breadth": B, "draft": T, "panel_size": 5.0},
                  "omega": {"min": 0.3, "max": 2.0, "n": 10}, "headings_deg": [0.0]},
        "analyses": {"time_domain": {
            "duration": duration, "dt": 0.2, "ramp": 10.0, "discard": 20.0, "seeds": list(range(1, runs + 1)),
            "lines": lines, "output_dt": 0.4, "linear_damping": [[1e5 if i == j and i < 2 else (3e7 if i == j == 5
                                                                   else 0.0) for j in range(6)] for i in range(6)],
            # Hs 1 m: in Hs 2 m these dynamic chains at dt 0.2 s carry a tension oscillation at 2 dt
            # that grows into snap loads after about 40 s (both loops alike): not a valid run to time
            "sea_states": [{"name": "sea", "waves": {"type": "jonswap", "hs": 1.0, "tp": 8.0, "n_components": 100}}]}},
    }


def _task_phase(log: Path) -> float:
    """Seconds from the first task start to the last task end, from ``moorsim.log``."""
    stamps = []
    for line in log.read_text().splitlines():
        if re.search(r"\s(start|done) ", line) and "distributed" not in line:
            stamps.append(datetime.strptime(line[:23], "%Y-%m-%d %H:%M:%S,%f"))
    return (max(stamps) - min(stamps)).total_seconds() if len(stamps) > 1 else float("nan")


def semi_case(runs: int) -> dict:
    """The semi FOWT example reduced to ``runs`` seeds of its rated sea, base case only, no design
    checks (plain data; :func:`bench_td_loop.reduced` with more seeds)."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from bench_td_loop import reduced

    data = reduced(Path(__file__).resolve().parents[1] / "examples" / "semi_fowt.yaml", None)
    data["analyses"]["time_domain"]["seeds"] = list(range(1, runs + 1))
    data.pop("design", None)
    return data


def main() -> None:
    argv = list(sys.argv[1:])
    repeat = 1
    if "--repeat" in argv:  # batches alternated 1, 2, 1, 2, ...; the best of each reported too
        i = argv.index("--repeat")
        repeat = int(argv[i + 1])
        del argv[i:i + 2]
    semi = len(argv) > 0 and argv[0] == "semi"
    if semi:
        runs = int(argv[1]) if len(argv) > 1 else 8
    else:
        duration = float(argv[0]) if len(argv) > 0 else 600.0
        lines = argv[1] if len(argv) > 1 else "dynamic"
        runs = int(argv[2]) if len(argv) > 2 else 8
    from moorsim.analysis.frequency_database import case_database
    from moorsim.jobs.run import run_case
    from moorsim.case.validation import case_from_dict

    case = case_from_dict(semi_case(runs) if semi else box_case(duration, lines, runs))
    case_database(case, progress=False)  # the BEM once, cached: both batches load it
    root = Path(tempfile.mkdtemp(prefix="bench_batch_"))
    what = (f"{runs} three-hour quasi-static semi runs" if semi else
            f"{runs} runs of {duration:g} s, {lines} lines, dt 0.2 s")
    print(f"{what}; {os.cpu_count()} cores; results in {root}")
    times: dict[int, list[tuple[float, float]]] = {1: [], 2: []}
    for k in range(repeat):
        for n in (1, 2):
            out = root / f"w{n}_{k}"
            load0 = os.getloadavg()
            t0 = time.perf_counter()
            summary = run_case(case, out, workers=n)
            wall = time.perf_counter() - t0
            load1 = os.getloadavg()
            assert summary["tasks"]["failed"] == 0, summary["tasks"]
            phase = _task_phase(out / "moorsim.log")
            times[n].append((wall, phase))
            print(f"workers {n}: run_case {wall:8.1f} s, task phase {phase:8.1f} s; load average before "
                  f"{load0[0]:.1f} / {load0[1]:.1f}, after {load1[0]:.1f} / {load1[1]:.1f} (1 / 5 min)", flush=True)
            shutil.rmtree(out, ignore_errors=True)
        (w1, p1), (w2, p2) = times[1][-1], times[2][-1]
        print(f"efficiency per worker, 2 workers: whole run_case {w1 / (2 * w2):.2f}, task phase {p1 / (2 * p2):.2f} "
              "(goal >= 0.8)", flush=True)
    if repeat > 1:
        # other users of a shared machine only ever add time: the best of each is the least disturbed
        w1, p1 = min(w for w, _ in times[1]), min(p for _, p in times[1])
        w2, p2 = min(w for w, _ in times[2]), min(p for _, p in times[2])
        print(f"best of {repeat}: whole run_case {w1:.1f} s -> {w2:.1f} s, efficiency {w1 / (2 * w2):.2f}; "
              f"task phase {p1:.1f} s -> {p2:.1f} s, efficiency {p1 / (2 * p2):.2f} (goal >= 0.8)")
    shutil.rmtree(root, ignore_errors=True)


if __name__ == "__main__":
    main()
