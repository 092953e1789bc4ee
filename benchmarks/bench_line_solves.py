"""Benchmark: quasi-static lines solved once a step (``line_solves: step``) against a solve at
every Newton iterate (``iteration``), on a case's first time-domain run (issue 13, goal 3).

The case (default ``examples/semi_fowt.yaml``) reduced as in :mod:`bench_td_loop`, ``duration``
seconds, run twice in each mode, alternating; prints the run's wall time, microseconds a step,
Newton iterations a step and the largest ``|x1 - x_p|`` (``line_solve_offset_m``).

Run:  python benchmarks/bench_line_solves.py [duration_s=1800] [case.yaml]
"""
import copy
import json
import os
import sys
import tempfile
from pathlib import Path
sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_td_loop import reduced  # noqa: E402
from moorsim.jobs.time_domain import run_time_domain_case
from moorsim.case.validation import case_from_dict


def main() -> None:
    default = Path(__file__).resolve().parents[1] / "examples" / "semi_fowt.yaml"
    case_file = Path(sys.argv[2]) if len(sys.argv) > 2 else default
    dur = float(sys.argv[1]) if len(sys.argv) > 1 else 1800.0
    data = reduced(case_file, dur)
    with tempfile.TemporaryDirectory() as tmp:
        for rep in range(2):
            for mode in ("iteration", "step"):
                d = copy.deepcopy(data)
                d["analyses"]["time_domain"]["line_solves"] = mode
                out = Path(tmp) / f"{mode}{rep}"
                l0 = os.getloadavg()[0]
                run_time_domain_case(case_from_dict(d), out, base_dir=case_file.parent)
                e = json.loads(next(out.rglob("*_seed*.json")).read_text())
                print(f"{mode:9s} rep {rep}: run {e['wall_time_s']:.2f} s, "
                      f"{1e6 * e['wall_time_s'] / e['steps']:.1f} us/step, "
                      f"newton/step {e['newton_iterations'] / e['steps']:.2f}, "
                      f"offset {e['line_solve_offset_m']:.2e} m, load {l0:.2f}->{os.getloadavg()[0]:.2f}", flush=True)


if __name__ == "__main__":
    main()
