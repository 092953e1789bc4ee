"""The mooring's half of the compiled coupled step: all dynamic lines in one call, line outputs.

Given the fairlead motion over a step, the lumped-mass lines of a coupled run are independent:
:func:`step_lines` advances every line with the line integrator's own kernel
(:func:`moorsim.lines.integrators.step_kernel`: generalized-alpha or RK sub-steps) without
returning to Python; :func:`step_lines_parallel` does the same with one numba thread per line
(``prange``; not used by the loop, slower on two cores). The fairlead of each line moves with
the constant acceleration that carries it from where its node is at ``t`` to the fairlead of
the predicted pose at ``t + dt``, as in
:meth:`.mooring.DynamicMooring._step_lines` (whose docstring says why the path starts at the
node, not at the body's fairlead).

The lines are passed as numba typed lists of :class:`moorsim.lines.lumped_mass.LineModel` and
:class:`moorsim.lines.integrators.LineState` (their arrays are shared with the Python objects),
built by :func:`typed_list` (whose compiled code is cached on disk: a typed list built in Python
compiles its methods in every new process, ~2 s a type). Tuples would cost nothing at run time
but make every kernel here compile again for each number of lines (~40 s each, cached after).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit, prange
from numba.typed import List

from moorsim.lines.galpha_newton import C_FINEST, C_FORCE
from moorsim.lines.integrators import restore_state, snapshot_state, step_kernel
from moorsim.lines.step_checks import I_BROKEN, I_TBROKE

from .load_kernels import angular_velocity_k, rotation


@njit(cache=True)
def _list_of(item):
    out = List()
    out.append(item)
    return out


@njit(cache=True)
def _append(lst, item) -> None:
    lst.append(item)


def typed_list(items):
    """A numba typed list of ``items`` (one numba type, at least one item), through compiled code
    cached on disk (:func:`_list_of`, :func:`_append`)."""
    items = list(items)
    out = _list_of(items[0])
    for item in items[1:]:
        _append(out, item)
    return out


@njit(cache=True)
def fairleads(rb: np.ndarray, on_body: np.ndarray, x: np.ndarray, v: np.ndarray, with_velocity: bool,
              P: np.ndarray, PD: np.ndarray) -> None:
    """Fairlead positions ``P`` (and velocities ``PD``) (nl, 3) of the lines with the body at
    ``x``, ``v``: body coordinates ``rb`` where ``on_body``, else fixed global points."""
    R = np.empty((3, 3))
    rotation(x, R)
    w = np.empty(3)
    if with_velocity:
        angular_velocity_k(x, v, w)
    for k in range(rb.shape[0]):
        r0 = R[0, 0] * rb[k, 0] + R[0, 1] * rb[k, 1] + R[0, 2] * rb[k, 2]
        r1 = R[1, 0] * rb[k, 0] + R[1, 1] * rb[k, 1] + R[1, 2] * rb[k, 2]
        r2 = R[2, 0] * rb[k, 0] + R[2, 1] * rb[k, 1] + R[2, 2] * rb[k, 2]
        if on_body[k]:
            P[k, 0], P[k, 1], P[k, 2] = x[0] + r0, x[1] + r1, x[2] + r2
            if with_velocity:
                PD[k, 0] = v[0] + (w[1] * r2 - w[2] * r1)
                PD[k, 1] = v[1] + (w[2] * r0 - w[0] * r2)
                PD[k, 2] = v[2] + (w[0] * r1 - w[1] * r0)
        else:
            P[k, 0], P[k, 1], P[k, 2] = rb[k, 0], rb[k, 1], rb[k, 2]
            if with_velocity:
                PD[k, 0] = PD[k, 1] = PD[k, 2] = 0.0


@njit(cache=True)
def _one_line(model, st, t, dt, nsub, p0, pd0, fa, code, rho_inf) -> int:
    """One line over one body step (``nsub`` sub-steps); returns the integrator's status."""
    h = dt / nsub
    fp = np.empty(3)
    fv = np.empty(3)
    for j in range(nsub):
        tau = j * h
        for i in range(3):
            fp[i] = p0[i] + pd0[i] * tau + 0.5 * fa[i] * tau * tau
            fv[i] = pd0[i] + fa[i] * tau
        status = step_kernel(model, st, t + tau, h, fp, fv, fa, code, rho_inf, 1e-7)
        if status != 0:
            return status
    return 0


@njit(cache=True)
def _kinematics(states, rb, on_body, x0, v0, x1, dt, P0, PD0, P1, FA) -> None:
    fairleads(rb, on_body, x0, v0, True, P0, PD0)
    for k in range(len(states)):
        st = states[k]
        if st.info[I_BROKEN] == 0.0:
            n = st.r.shape[0]
            for i in range(3):
                P0[k, i] = st.r[n - 1, i]
    fairleads(rb, on_body, x1, v0, False, P1, PD0[:0])
    for k in range(P0.shape[0]):
        for i in range(3):
            FA[k, i] = 2.0 * (P1[k, i] - P0[k, i] - PD0[k, i] * dt) / (dt * dt)


@njit(cache=True)
def step_lines(models, states, rb, on_body, x0, v0, x1, t, dt, nsub, code, rho_inf, P0, PD0, P1, FA,
               status) -> int:
    """Every line from ``t`` to ``t + dt``, the body going from ``x0, v0`` to ``x1``; one thread.

    Returns the index of the first line whose integrator failed (its code in ``status``), or -1.
    """
    _kinematics(states, rb, on_body, x0, v0, x1, dt, P0, PD0, P1, FA)
    for k in range(len(models)):
        status[k] = _one_line(models[k], states[k], t, dt, nsub, P0[k], PD0[k], FA[k], code, rho_inf)
    for k in range(len(models)):
        if status[k] != 0:
            return k
    return -1


@njit(cache=True, parallel=True)
def step_lines_parallel(models, states, rb, on_body, x0, v0, x1, t, dt, nsub, code, rho_inf, P0, PD0, P1, FA,
                        status) -> int:
    """:func:`step_lines` with the lines shared among numba's threads (``prange``).

    Not used by the compiled loop: on the shared 2-core machine it was 3 to 90 times slower than
    :func:`step_lines` (``benchmarks/bench_line_threads.py``)."""
    _kinematics(states, rb, on_body, x0, v0, x1, dt, P0, PD0, P1, FA)
    for k in prange(len(models)):
        status[k] = _one_line(models[k], states[k], t, dt, nsub, P0[k], PD0[k], FA[k], code, rho_inf)
    for k in range(len(models)):
        if status[k] != 0:
            return k
    return -1


@njit(cache=True)
def collect(states, index, rb, on_body, x, initial, out_f, out_p, out_a, out_t, P, F) -> None:
    """Line outputs (system-line arrays, rows ``index``) and the load ``F`` (6,) on the body at ``x``:
    :meth:`.mooring.DynamicMooring._collect`."""
    fairleads(rb, on_body, x, x, False, P, P[:0])
    for i in range(6):
        F[i] = 0.0
    for k in range(len(states)):
        st = states[k]
        j = index[k]
        n = st.r.shape[0]
        for i in range(3):
            out_f[j, i] = st.F[n - 1, i] if initial else st.fair[i]
            out_p[j, i] = P[k, i]
        if initial:
            d0 = 0.0
            for i in range(3):
                d0 += (st.r[1, i] - st.r[0, i]) ** 2
            d0 = math.sqrt(d0)
            for i in range(3):
                out_a[j, i] = st.seg_t[0] * (st.r[1, i] - st.r[0, i]) / d0 if d0 > 0 else 0.0
        else:
            for i in range(3):
                out_a[j, i] = st.anchor[i]
        fx, fy, fz = out_f[j, 0], out_f[j, 1], out_f[j, 2]
        out_t[j] = math.sqrt(fx * fx + fy * fy + fz * fz)
        if on_body[k]:
            rx, ry, rz = P[k, 0] - x[0], P[k, 1] - x[1], P[k, 2] - x[2]
            F[0] += fx
            F[1] += fy
            F[2] += fz
            F[3] += ry * fz - rz * fy
            F[4] += rz * fx - rx * fz
            F[5] += rx * fy - ry * fx


@njit(cache=True)
def mismatch(rb, on_body, xa, xb, Pa, Pb) -> float:
    """Largest distance (m) between the fairleads with the body at ``xa`` and at ``xb``."""
    if rb.shape[0] == 0:
        return 0.0
    fairleads(rb, on_body, xa, xa, False, Pa, Pa[:0])
    fairleads(rb, on_body, xb, xb, False, Pb, Pb[:0])
    m = 0.0
    for k in range(rb.shape[0]):
        d = 0.0
        for i in range(3):
            d += (Pa[k, i] - Pb[k, i]) ** 2
        m = max(m, d)
    return math.sqrt(m)


# Bounds of the Aitken relaxation factor: below 1 it damps an oscillating iteration, above 1 it
# speeds up a slowly converging one; the bounds keep one poor secant estimate (a line going slack
# or taut within the step) from throwing the next pose far off.
OMEGA_MIN = 0.05
OMEGA_MAX = 4.0


@njit(cache=True)
def relaxed_pose(rb, on_body, d, x1, k, omega, r_prev, Pa, Pb) -> float:
    """The pose ``d`` (6,) the lines are driven to next, moved in place towards the body's ``x1``.

    The coupling iterates the fixed point ``d -> x1`` (lines driven to ``d``, body corrected to
    ``x1``). Its residual is the fairlead mismatch ``r_k = P(x1) - P(d)`` (nl*3, m); the next
    pose is ``d + omega_k (x1 - d)`` with Aitken's dynamic relaxation factor (Kuettler & Wall 2008,
    "Fixed-point fluid-structure interaction solvers with dynamic relaxation", Comput. Mech. 43,
    eq. 44): ``omega_0 = 1`` (plain fixed point: the first pass is unchanged) and
    ``omega_k = -omega_{k-1} r_{k-1}.(r_k - r_{k-1}) / |r_k - r_{k-1}|^2``, bounded to
    [:data:`OMEGA_MIN`, :data:`OMEGA_MAX`]. For a linear map of factor ``lam`` this is the exact
    ``1 / (1 - lam)``: one pass both damps an oscillating (``lam < 0``) and speeds a creeping
    (``lam -> 1``) iteration. ``k``: the pass (0 first), ``omega``: the previous pass's factor;
    ``r_prev`` (nl, 3) holds the residual between passes; ``Pa``, ``Pb`` (nl, 3) are work arrays.
    Returns ``omega_k``.
    """
    fairleads(rb, on_body, d, d, False, Pa, Pa[:0])
    fairleads(rb, on_body, x1, x1, False, Pb, Pb[:0])
    w = 1.0
    if k > 0:
        num = 0.0
        den = 0.0
        for j in range(rb.shape[0]):
            for i in range(3):
                r = Pb[j, i] - Pa[j, i]
                dr = r - r_prev[j, i]
                num += r_prev[j, i] * dr
                den += dr * dr
        if den > 0.0:
            w = min(max(-omega * num / den, OMEGA_MIN), OMEGA_MAX)
        else:
            w = omega
    for j in range(rb.shape[0]):
        for i in range(3):
            r_prev[j, i] = Pb[j, i] - Pa[j, i]
    for i in range(6):
        d[i] += w * (x1[i] - d[i])
    return w


@njit(cache=True)
def keep_finest(states, finest) -> None:
    """After a body step's first pass: each line's finest sub-step level into ``finest`` (nl,)
    (a restore puts the integrator memory back, this with it)."""
    for k in range(len(states)):
        finest[k] = states[k].ctrl[C_FINEST]


@njit(cache=True)
def force_substeps(states, finest, on: bool) -> None:
    """Coupling re-steps take every sub-step at the first pass's finest level (``on``), so that
    the lines' step is a smooth function of the pose they are driven to: left adaptive, the
    implicit integrator's accept/refine choice flip-flopped between re-steps near its threshold
    (FPV wire, E1: one sub-step more or fewer from pass to pass) and the iteration stalled at
    10-40 um. ``on = False``: adaptive again for the next body step."""
    for k in range(len(states)):
        states[k].ctrl[C_FORCE] = finest[k] + 1.0 if on else 0.0


@njit(cache=True)
def save_lines(states, snaps) -> None:
    for k in range(len(states)):
        snapshot_state(states[k], snaps[k])


@njit(cache=True)
def restore_lines(states, snaps) -> None:
    for k in range(len(states)):
        restore_state(states[k], snaps[k])


@njit(cache=True)
def record_breaks(states, index, broken_t, out_t) -> None:
    """Lines that broke in this step: their break time into ``broken_t`` (system rows, NaN while
    intact) and their fairlead tension output set to 0, as :meth:`.mooring.DynamicMooring.commit`."""
    for k in range(len(states)):
        st = states[k]
        j = index[k]
        if st.info[I_BROKEN] != 0.0 and not np.isfinite(broken_t[j]):
            broken_t[j] = st.info[I_TBROKE]
            out_t[j] = 0.0


@njit(cache=True)
def qs_break(active, tension, broken_t, break_k, break_time, break_tension, t1) -> None:
    """Quasi-static break test at the end of a step (:meth:`.mooring.QuasiStaticMooring.commit`)."""
    if break_k >= 0 and active[break_k]:
        if t1 >= break_time - 1e-9 or tension[break_k] > break_tension:
            active[break_k] = False
            broken_t[break_k] = t1
