"""The coupled time loop compiled: many steps per call, no Python inside a step.

:func:`advance_rigid` (quasi-static or linear mooring) and :func:`advance_dynamic` (lumped-mass
lines) run steps ``n0 .. n1 - 1`` of :class:`.coupling.CoupledSimulation` with the body kernels
of :mod:`.body_kernels` and the mooring kernels of :mod:`.mooring_kernels`, write each output
sample into the recorder's chunk buffers, and return to Python when

- the steps are done (:data:`S_OK`), or the chunk is full (:data:`S_CHUNK`): the caller
  writes it and calls again (this is also when the progress display is updated);
- a catenary solve failed (:data:`S_LINE_FAILED`): the caller redoes that step in Python with
  the checked solver (which finds the line from other starts, or raises the error naming it);
- the body state became non-finite (:data:`S_NONFINITE`) or a line integrator failed
  (:data:`S_LINE_UNSTABLE`): the caller raises the error.

``counters`` (int64): ``[next step, Newton iterations, samples in the chunk, failed DOF or line,
line re-steps, steps whose Newton iteration stopped at its limit, steps whose fairlead mismatch
ended above coupling_tol]``; ``fmis`` (float): ``[largest fairlead mismatch (m), its time (s)]``.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .body_kernels import (B_DT, S_CHUNK, S_LINE_FAILED, S_LINE_UNSTABLE, S_NONFINITE, S_OK, commit_body,
                           finite_state, newton, predict)
from .load_kernels import rotation
from .mooring_kernels import (collect, force_substeps, keep_finest, mismatch, qs_break, record_breaks, relaxed_pose,
                              restore_lines, save_lines, step_lines)

C_STEP, C_NEWTON, C_SAMPLE, C_FAILED, C_RESTEPS, C_UNCONV, C_UNRESOLVED = range(7)


@njit(cache=True)
def record(out, k, t1, x, v, wave, lf, lp, la, lt, rp, fc) -> None:
    """Output sample ``k``: the variables of :data:`.outputs.VARIABLES`, as :meth:`.outputs.Recorder.add`
    (the elevation is filled per chunk by the recorder). ``rp`` (3,) the report point in body
    coordinates, or (0,) for the reference point; ``fc`` (6,) the constraint load."""
    (o_time, o_motion, o_velocity, o_ff, o_fm, o_ten, o_af, o_up, o_eta, o_wave, o_rm, o_fc) = out
    o_time[k] = t1
    for i in range(6):
        o_motion[k, i] = x[i]
        o_velocity[k, i] = v[i]
        o_wave[k, i] = wave[i]
        o_rm[k, i] = x[i]
        o_fc[k, i] = fc[i]
    if rp.size == 3:
        R = np.empty((3, 3))
        rotation(x, R)
        for i in range(3):
            o_rm[k, i] = x[i] + (R[i, 0] * rp[0] + R[i, 1] * rp[1] + R[i, 2] * rp[2])
    px, py, pz = o_rm[k, 0], o_rm[k, 1], o_rm[k, 2]
    o_eta[k] = np.nan
    for j in range(lt.size):
        fx, fy, fz = lf[j, 0], lf[j, 1], lf[j, 2]
        rx, ry, rz = lp[j, 0] - px, lp[j, 1] - py, lp[j, 2] - pz
        o_ff[k, j, 0], o_ff[k, j, 1], o_ff[k, j, 2] = fx, fy, fz
        o_fm[k, j, 0] = ry * fz - rz * fy
        o_fm[k, j, 1] = rz * fx - rx * fz
        o_fm[k, j, 2] = rx * fy - ry * fx
        o_ten[k, j] = lt[j]
        ax, ay, az = la[j, 0], la[j, 1], la[j, 2]
        o_af[k, j, 0], o_af[k, j, 1], o_af[k, j, 2] = ax, ay, az
        o_up[k, j] = math.degrees(math.atan2(az, math.hypot(ax, ay)))


@njit(cache=True)
def advance_rigid(body, rad, env, wk, x, v, a, a_prev, kind, lin, qs_args, brk, n1, out_every, out, lines_out,
                  rp, counters) -> int:
    """Steps ``counters[0] .. n1 - 1`` with a quasi-static (``kind`` 1) or linear (0) mooring.

    ``lin = (F0, K, x0)`` of the linear mooring; ``qs_args`` the arrays of
    :func:`moorsim.system.line_forces_kernel.system_line_forces`; ``brk = (break_line, break_time,
    break_tension, broken_t)`` of a quasi-static transient; ``lines_out = (force, position, anchor,
    tension)`` the per-line outputs recorded.
    """
    F_lin, K_lin, x_lin = lin
    lf, lp, la, lt = lines_out
    break_k, break_time, break_tension, broken_t = brk
    active = qs_args[3]
    chunk = out[0].size
    dt = body.par[B_DT]
    while counters[C_STEP] < n1:
        n = counters[C_STEP]
        predict(body, rad, env, n, x, v, a, a_prev, wk)
        wk.a1[:] = wk.a_p
        status = newton(body, rad, env, n, x, v, a, wk, kind, F_lin, K_lin, x_lin, qs_args, counters)
        if status != S_OK:
            return status
        bad = finite_state(wk)
        if bad >= 0:
            counters[C_FAILED] = bad % 6
            return S_NONFINITE
        commit_body(rad, wk, x, v, a, a_prev)
        t1 = (n + 1) * dt
        if kind == 1:
            qs_break(active, lt, broken_t, break_k, break_time, break_tension, t1)
        counters[C_STEP] = n + 1
        if (n + 1) % out_every == 0:
            record(out, counters[C_SAMPLE], t1, x, v, wk.wave, lf, lp, la, lt, rp, wk.fc)
            counters[C_SAMPLE] += 1
            if counters[C_SAMPLE] == chunk:
                return S_CHUNK
    return S_OK


@njit(cache=True)
def _lines_over_step(models, states, dyn, x0, v0, x1, t, dt, status) -> int:
    """Every line over the step (:func:`.mooring_kernels.step_lines`, one thread: numba's threads
    over the lines, :func:`.mooring_kernels.step_lines_parallel`, were 3 to 90 times slower on the
    shared 2-core machine, see ``benchmarks/bench_line_threads.py``); ``x_driven <- x1``."""
    rb, on_body, index, nsub, code, rho_inf, K, x_driven, F_line, P0, PD0, P1, FA, snaps = dyn
    bad = step_lines(models, states, rb, on_body, x0, v0, x1, t, dt, nsub, code, rho_inf, P0, PD0, P1, FA, status)
    x_driven[:] = x1
    return bad


@njit(cache=True)
def advance_dynamic(body, rad, env, wk, x, v, a, a_prev, models, states, dyn, iters, tol, snapshot, qs_args, n1,
                    out_every, out, lines_out, rp, broken_t, counters, fmis) -> int:
    """Steps ``counters[0] .. n1 - 1`` with lumped-mass lines (:class:`.mooring.DynamicMooring`).

    ``dyn = (fairleads (nl, 3), on_body (nl,), system rows (nl,), sub-steps, scheme code,
    rho_inf, K (6, 6), x_driven (6,), F_line (6,), four (nl, 3) work arrays, snapshots)``;
    ``iters``, ``tol``: coupling iterations and fairlead tolerance (m); each further pass drives the
    lines to the relaxed pose of :func:`.mooring_kernels.relaxed_pose`.
    """
    rb, on_body, index, nsub, code, rho_inf, K, x_driven, F_line, P0, PD0, P1, FA, snaps = dyn
    lf, lp, la, lt = lines_out
    chunk = out[0].size
    dt = body.par[B_DT]
    status = np.zeros(len(models), dtype=np.int64)
    target = np.empty(6)  # the pose the lines are driven to in a coupling pass
    r_prev = np.zeros((rb.shape[0], 3))  # the previous pass's fairlead residual
    finest = np.zeros(rb.shape[0])  # each line's finest sub-step level in the first pass
    while counters[C_STEP] < n1:
        n = counters[C_STEP]
        t = n * dt
        predict(body, rad, env, n, x, v, a, a_prev, wk)
        if snapshot:
            save_lines(states, snaps)
        bad = _lines_over_step(models, states, dyn, x, v, wk.x_p, t, dt, status)
        if bad >= 0:
            counters[C_FAILED] = bad
            return S_LINE_UNSTABLE
        collect(states, index, rb, on_body, wk.x_p, False, lf, lp, la, lt, P0, F_line)
        wk.a1[:] = wk.a_p
        omega = 1.0
        for outer in range(iters):
            newton(body, rad, env, n, x, v, a, wk, 0, F_line, K, x_driven, qs_args, counters)
            if outer == iters - 1:
                break
            mis = mismatch(rb, on_body, x_driven, wk.x1, P0, P1)
            if mis <= tol:
                break
            if snapshot:
                target[:] = x_driven
                omega = relaxed_pose(rb, on_body, target, wk.x1, outer, omega, r_prev, P0, P1)
                if outer == 0:
                    keep_finest(states, finest)
                restore_lines(states, snaps)
                force_substeps(states, finest, True)
                bad = _lines_over_step(models, states, dyn, x, v, target, t, dt, status)
                if bad >= 0:
                    counters[C_FAILED] = bad
                    return S_LINE_UNSTABLE
                collect(states, index, rb, on_body, target, False, lf, lp, la, lt, P0, F_line)
                counters[C_RESTEPS] += 1
        if snapshot:
            force_substeps(states, finest, False)
        bad = finite_state(wk)
        if bad >= 0:
            counters[C_FAILED] = bad % 6
            return S_NONFINITE
        commit_body(rad, wk, x, v, a, a_prev)
        end = mismatch(rb, on_body, x_driven, wk.x1, P0, P1)
        if end > fmis[0]:
            fmis[0] = end
            fmis[1] = (n + 1) * dt
        if end > tol:
            counters[C_UNRESOLVED] += 1
        record_breaks(states, index, broken_t, lt)
        counters[C_STEP] = n + 1
        if (n + 1) % out_every == 0:
            record(out, counters[C_SAMPLE], (n + 1) * dt, x, v, wk.wave, lf, lp, la, lt, rp, wk.fc)
            counters[C_SAMPLE] += 1
            if counters[C_SAMPLE] == chunk:
                return S_CHUNK
    return S_OK
