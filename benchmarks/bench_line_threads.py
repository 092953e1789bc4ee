"""Benchmark: the dynamic lines of a coupled step on one thread or on numba's threads (issue 13, goal 4).

The four 360 m chains (20 elements, implicit generalized-alpha) of the box barge of
``bench_batch.py`` are driven through a surge oscillation (0.5 m, 0.8 rad/s) with the body step
0.2 s, by :func:`moorsim.analysis.time_domain.mooring_kernels.step_lines` (one thread, what the
compiled coupled loop uses) and :func:`~moorsim.analysis.time_domain.mooring_kernels.step_lines_parallel`
(``prange`` over the lines), alternately, ``steps`` body steps each, ``reps`` times, the motion
continuing from one block to the next. Prints microseconds per body step, numba's threading
layer and thread count, and the load average.

Run:  python benchmarks/bench_line_threads.py [steps=300] [reps=3]

Measured 2026-12-24 (2 cores shared with two other sessions, load average 2.4-3.7, threading
layer omp, 2 threads), ``python benchmarks/bench_line_threads.py 300 3`` and a scratch version
of it: one thread 87-850 us a body step, the threads 420-11400 us, 3 to 90 times slower in every
block (the OpenMP workers wait for cores the other processes hold; four lines of ~25 us each
leave nothing to share). The compiled loop therefore steps the lines on one thread
(:func:`.compiled_loop._lines_over_step`); on a machine with idle cores and many long lines,
measure again.
"""
from __future__ import annotations

import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))


def main() -> None:
    steps = int(sys.argv[1]) if len(sys.argv) > 1 else 300
    reps = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    import numba
    from numba.typed import List

    from bench_batch import box_case
    from moorsim.analysis.frequency_database import case_database
    from moorsim.analysis.time_domain import Condition, build_floater, build_simulation
    from moorsim.analysis.time_domain.mooring_kernels import step_lines, step_lines_parallel
    from moorsim.analysis.time_domain.sea_environment import sea_state_environment
    from moorsim.case.validation import case_from_dict

    case = case_from_dict(box_case(60.0, "dynamic", 1))
    db = case_database(case, progress=False)
    cfg = case.analyses.time_domain
    cfg = cfg.for_model(cfg.line_models()[0])
    env = sea_state_environment(case, cfg.sea_states[0], cfg.duration)
    sim, x0, _ = build_simulation(case, cfg, build_floater(db, cfg, case.hydro), env, db, Condition(), 1)
    m = sim.mooring
    models, states = List(m.models), List(m.states)
    nl = len(m.models)
    rb, on_body = m.rb_all.copy(), m.body_mask[:, 0].copy()
    P0, PD0, P1, FA = (np.zeros((nl, 3)) for _ in range(4))
    status = np.zeros(nl, np.int64)
    dt = 0.2
    n = 0

    def block(f, count: int) -> float:
        nonlocal n
        t0 = time.perf_counter()
        for _ in range(count):
            t = n * dt
            x, v, x1 = x0.copy(), np.zeros(6), x0.copy()
            x[0] += 0.5 * np.sin(0.8 * t)
            v[0] = 0.4 * np.cos(0.8 * t)
            x1[0] += 0.5 * np.sin(0.8 * (t + dt))
            bad = f(models, states, rb, on_body, x, v, x1, t, dt, 1, m.code, m.rho_inf, P0, PD0, P1, FA, status)
            assert bad < 0, f"line {bad} failed"
            n += 1
        return (time.perf_counter() - t0) / count * 1e6

    block(step_lines, 1)
    block(step_lines_parallel, 1)  # compiled (cached) before timing
    print(f"{nl} lines of {m.states[0].r.shape[0] - 1} elements, implicit; threading layer "
          f"{numba.threading_layer()}, {numba.get_num_threads()} threads, {os.cpu_count()} cores")
    for rep in range(reps):
        for name, f in (("one thread", step_lines), ("numba threads", step_lines_parallel)):
            us = block(f, steps)
            print(f"rep {rep}: {name:14s} {us:9.1f} us a body step; load average {os.getloadavg()[0]:.2f}",
                  flush=True)


if __name__ == "__main__":
    main()
