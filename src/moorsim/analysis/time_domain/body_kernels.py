"""The body's half of the compiled coupled step: radiation memory, loads, Newton iterations.

The same arithmetic as the Python step of :class:`.coupling.CoupledSimulation` (its module
docstring states the scheme), operation for operation where it matters, on flat arrays:

- :class:`BodyArrays` -- inertia, damping, restoring, constant load, free DOFs, step settings;
- :class:`RadiationArrays` -- the radiation memory of :class:`.floater.RadiationMemory` (the
  state space in compressed rows, :class:`moorsim.hydro.radiation_state_space.SparseDiscreteStateSpace`,
  or the convolution ring buffer), advanced in place;
- :class:`EnvArrays` -- wave transfer functions at the components, the wind speed series of the
  whole run (one value per step), flow coefficient tables, current, rotor;
- :class:`Work` -- per-step temporaries, allocated once per run.

The mooring load inside the iterations is either linearised, ``F_lin - K_lin (x - x_lin)``
(dynamic lines: their force at the predicted pose; linear mooring), or the catenaries solved at
each iterate (:func:`moorsim.system.line_forces_kernel.system_line_forces`).
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from moorsim.hydro.retardation import convolution_kernel
from moorsim.system.line_forces_kernel import system_line_forces

from .hull_crossflow import crossflow_kernel
from .load_kernels import (congruence, flow_load, hydrostatic_load, hydrostatic_stiffness, ramp, rotate_z6,
                           rotate_z6_t, rotor_load, t6)
from .loads import wave_load_kernel

#: indices of BodyArrays.par
B_DT, B_RAMP, B_FOLLOW, B_PSI0, B_TOL, B_MAXIT, B_NFREE, B_FLOWS, B_QSSTEP = range(9)
#: indices of EnvArrays.flags
E_WAVES, E_DRIFT, E_WINDCOEF, E_ROTOR, E_CURCOEF, E_WIND, E_CURRENT, E_HULL = range(8)
#: step status codes of the compiled loops
S_OK, S_CHUNK, S_LINE_FAILED, S_NONFINITE, S_LINE_UNSTABLE = 0, 1, 2, 3, 4


class BodyArrays(NamedTuple):
    """The body of one run (global axes unless said; SI)."""

    M_b: np.ndarray  #: (6, 6) mass + infinite-frequency added mass, body axes
    B_lin: np.ndarray  #: (6, 6) linear damping, body axes
    B_q: np.ndarray  #: (6,) quadratic damping
    B_wd: np.ndarray  #: (6, 6) wave-drift damping, body axes
    D_b: np.ndarray  #: (6, 6) B_lin + instantaneous memory + B_wd, body axes
    ext: np.ndarray  #: (6,) constant external load
    hs_F0: np.ndarray  #: (6,) hydrostatic load at hs_x0
    hs_C: np.ndarray  #: (6, 6) hydrostatic restoring, body axes
    hs_x0: np.ndarray  #: (6,) reference pose of the restoring
    K_moor: np.ndarray  #: (6, 6) mooring stiffness of the iteration matrix
    free: np.ndarray  #: (6,) int64 indices of the free DOFs first, n_free of them
    par: np.ndarray  #: [dt, ramp, follow, psi0, newton_tol, max_newton, n_free, flows]


class RadiationArrays(NamedTuple):
    """Radiation memory state and matrices (method 0 none, 1 state space, 2 convolution)."""

    method: np.ndarray  #: (1,) int64
    phi_p: np.ndarray
    phi_i: np.ndarray
    phi_d: np.ndarray
    g0_p: np.ndarray
    g0_i: np.ndarray
    g0_d: np.ndarray
    g1_p: np.ndarray
    g1_i: np.ndarray
    g1_d: np.ndarray
    c_p: np.ndarray
    c_i: np.ndarray
    c_d: np.ndarray
    instant: np.ndarray  #: (6, 6)
    z: np.ndarray  #: (nz,) states
    v_prev: np.ndarray  #: (6,) body-axis velocity at the start of the step
    w: np.ndarray  #: (nz,) Phi z + G0 v_prev of the current step
    conv_w: np.ndarray  #: (nm, 6, 6) convolution weights
    hist: np.ndarray  #: (nm, 6) past velocities
    head: np.ndarray  #: (1,) int64 next slot of hist


class EnvArrays(NamedTuple):
    """Environment of one run, everything evaluated before the loop that can be."""

    flags: np.ndarray  #: int64 [waves, drift_mode, wind coefficients, rotor, current coefficients, wind, current,
    #: hull cross-flow]
    omega: np.ndarray
    amp: np.ndarray
    phase0: np.ndarray
    beta: np.ndarray
    headings: np.ndarray
    x_re: np.ndarray
    x_im: np.ndarray
    drift: np.ndarray
    u_coef: np.ndarray  #: (n + 1,) wind speed at the coefficients' height at each step end (m/s)
    u_hub: np.ndarray  #: (n + 1,) hub wind speed (m/s)
    wind_dir: np.ndarray  #: (2,) cos, sin of the wind heading
    wc_h: np.ndarray
    wc_c: np.ndarray
    cc_h: np.ndarray
    cc_c: np.ndarray
    u_cur: np.ndarray  #: (3,) current velocity at the coefficients' depth (m/s)
    rotor_hub: np.ndarray
    rotor_axis: np.ndarray
    rotor_speeds: np.ndarray
    rotor_thrusts: np.ndarray
    rotor_par: np.ndarray  #: [curve, ct, area, density]
    hull_x: np.ndarray  #: (ns,) strip centres of the hull cross-flow (m)
    hull_area: np.ndarray  #: (ns,) C_D T dx of each strip (m^2)
    hull_par: np.ndarray  #: [density, mode] of the hull cross-flow
    u_hull: np.ndarray  #: (3,) current at the cross-flow depth before the ramp (m/s; zeros in still water)


class Work(NamedTuple):
    """Per-step temporaries of the body step."""

    a_p: np.ndarray
    x_p: np.ndarray
    v_p: np.ndarray
    a1: np.ndarray
    x1: np.ndarray
    v1: np.ndarray
    vb: np.ndarray
    mem_exp: np.ndarray
    wave: np.ndarray  #: (6,) wave load of the step (global), ramped
    F: np.ndarray
    f6: np.ndarray
    g6: np.ndarray
    h6: np.ndarray
    R: np.ndarray
    da: np.ndarray
    T: np.ndarray  #: (6, 6)
    M_g: np.ndarray
    K_it: np.ndarray
    S: np.ndarray
    Dq: np.ndarray
    K6: np.ndarray
    W6: np.ndarray
    psi: np.ndarray  #: (1,) yaw of the step's loads and matrices
    fc: np.ndarray  #: (6,) constraint load of the fixed DOFs (:mod:`.constraints`), 0 in the free ones
    x_q: np.ndarray  #: (6,) pose of the step's quasi-static line solve (``line_solves = "step"``)
    F_q: np.ndarray  #: (6,) mooring load of that solve
    q_off: np.ndarray  #: (1,) largest |x1 - x_q| of the run so far (m, rad)


def new_work() -> Work:
    v = lambda: np.zeros(6)  # noqa: E731
    m = lambda: np.zeros((6, 6))  # noqa: E731
    return Work(v(), v(), v(), v(), v(), v(), v(), v(), v(), v(), v(), v(), v(), v(), v(), m(), m(), m(), m(), m(),
                m(), m(), np.zeros(1), v(), v(), v(), np.zeros(1))


# ----------------------------------------------------------------- radiation memory
@njit(cache=True)
def _csr_mv_add(indptr, indices, data, x, out, accumulate) -> None:
    """``out (+)= A x`` for ``A`` in compressed rows."""
    for i in range(indptr.size - 1):
        acc = 0.0
        for k in range(indptr[i], indptr[i + 1]):
            acc += data[k] * x[indices[k]]
        out[i] = out[i] + acc if accumulate else acc


@njit(cache=True)
def memory_explicit(rad: RadiationArrays, out: np.ndarray) -> None:
    """End-of-step memory force (6,) without its ``instant @ v1`` term (body axes); keeps
    ``Phi z + G0 v_prev`` in ``rad.w`` for :func:`memory_commit`."""
    m = rad.method[0]
    if m == 1:
        _csr_mv_add(rad.phi_p, rad.phi_i, rad.phi_d, rad.z, rad.w, False)
        _csr_mv_add(rad.g0_p, rad.g0_i, rad.g0_d, rad.v_prev, rad.w, True)
        _csr_mv_add(rad.c_p, rad.c_i, rad.c_d, rad.w, out, False)
    elif m == 2:
        convolution_kernel(rad.conv_w, rad.hist, rad.head[0], np.zeros(6), out)
    else:
        for i in range(6):
            out[i] = 0.0


@njit(cache=True)
def memory_commit(rad: RadiationArrays, vb1: np.ndarray) -> None:
    """Accept the step: ``vb1`` (6,) the body-axis velocity at its end."""
    m = rad.method[0]
    if m == 1:
        rad.z[:] = rad.w
        _csr_mv_add(rad.g1_p, rad.g1_i, rad.g1_d, vb1, rad.z, True)
    elif m == 2:
        nm = rad.hist.shape[0]
        h = rad.head[0]
        for j in range(6):
            rad.hist[h, j] = vb1[j]
        rad.head[0] = (h + 1) % nm
    for j in range(6):
        rad.v_prev[j] = vb1[j]


# ------------------------------------------------------------------------ loads
@njit(cache=True)
def flow_loads(env: EnvArrays, n: int, x: np.ndarray, v: np.ndarray, psi: float, out: np.ndarray,
               tmp: np.ndarray) -> None:
    """Wind, rotor and current loads (6,) at step end ``n`` (global axes), before the ramp."""
    for i in range(6):
        out[i] = 0.0
    fl = env.flags
    if fl[E_WIND] != 0:
        ch, sh = env.wind_dir[0], env.wind_dir[1]
        if fl[E_WINDCOEF] != 0:
            u = env.u_coef[n]
            flow_load(env.wc_h, env.wc_c, u * ch, u * sh, v[0], v[1], psi, tmp)
            for i in range(6):
                out[i] += tmp[i]
        if fl[E_ROTOR] != 0:
            rotor_load(env.rotor_hub, env.rotor_axis, env.rotor_speeds, env.rotor_thrusts, env.rotor_par,
                       env.u_hub[n], ch, sh, x, v, tmp)
            for i in range(6):
                out[i] += tmp[i]
    if fl[E_CURRENT] != 0 and fl[E_CURCOEF] != 0:
        flow_load(env.cc_h, env.cc_c, env.u_cur[0], env.u_cur[1], v[0], v[1], psi, tmp)
        for i in range(6):
            out[i] += tmp[i]


@njit(cache=True)
def hull_load(env: EnvArrays, r: float, x: np.ndarray, v: np.ndarray, out: np.ndarray) -> None:
    """Hull cross-flow load (6,) global axes in the current ramped by ``r``:
    :meth:`.coupling.CoupledSimulation._hull_load` and :meth:`.hull_crossflow.HullCrossflow.load`."""
    psi = x[5]
    c, s = math.cos(psi), math.sin(psi)
    ux = r * env.u_hull[0] if r > 0.0 else 0.0
    uy = r * env.u_hull[1] if r > 0.0 else 0.0
    rel0, rel1 = ux - v[0], uy - v[1]
    v_r = -s * rel0 + c * rel1
    fy, mz = crossflow_kernel(v_r, v[5], env.hull_x, env.hull_area, env.hull_par[0], int(env.hull_par[1]))
    for i in range(6):
        out[i] = 0.0
    out[0] = -s * fy
    out[1] = c * fy
    out[5] = mz


# -------------------------------------------------------------------- the step
@njit(cache=True)
def predict(body: BodyArrays, rad: RadiationArrays, env: EnvArrays, n: int, x, v, a, a_prev, wk: Work) -> None:
    """Predictor of step ``n`` (from ``t = n dt``): ``a_p, x_p, v_p``, the step's yaw, rotation,
    global mass matrix, wave load, iteration stiffness and explicit memory force."""
    dt = body.par[B_DT]
    t1 = (n + 1) * dt
    r = ramp(t1, body.par[B_RAMP])
    for i in range(6):
        wk.a_p[i] = 2.0 * a[i] - a_prev[i] if n > 0 else a[i]
    h = 0.25 * dt * dt
    g = 0.5 * dt
    for i in range(6):
        wk.x_p[i] = x[i] + dt * v[i] + h * (a[i] + wk.a_p[i])
        wk.v_p[i] = v[i] + g * (a[i] + wk.a_p[i])
    psi = wk.x_p[5] if body.par[B_FOLLOW] != 0.0 else body.par[B_PSI0]
    wk.psi[0] = psi
    t6(psi, wk.T)
    congruence(wk.T, body.M_b, wk.M_g, wk.W6)
    if env.flags[E_WAVES] != 0:
        wave_load_kernel(t1, psi, env.omega, env.amp, env.phase0, env.beta, env.headings, env.x_re, env.x_im,
                         env.drift, env.flags[E_DRIFT], wk.f6, wk.g6)
        for i in range(6):
            wk.h6[i] = wk.f6[i] + wk.g6[i]
        rotate_z6(math.cos(psi), math.sin(psi), wk.h6, wk.f6)
        for i in range(6):
            wk.wave[i] = r * wk.f6[i]
    hydrostatic_stiffness(body.hs_C, wk.x_p[5], wk.K_it, wk.W6)
    for i in range(6):
        for j in range(6):
            wk.K_it[i, j] += body.K_moor[i, j]
    memory_explicit(rad, wk.mem_exp)


@njit(cache=True)
def _solve_free(S: np.ndarray, R: np.ndarray, free: np.ndarray, nf: int, out: np.ndarray) -> None:
    """``out = S^-1 R`` over the free DOFs ``free[:nf]`` (the others 0): LAPACK's LU, as numpy.

    A non-finite ``S`` or ``R`` gives NaN (numpy's result; numba's solve would raise), which the
    caller's finiteness check reports as the instability it is."""
    for p in range(nf):  # the free rows and columns only: the fixed ones do not enter the solve
        i = free[p]
        ok = np.isfinite(R[i])
        for q in range(nf):
            ok = ok and np.isfinite(S[i, free[q]])
        if not ok:
            for k in range(6):
                out[k] = np.nan
            return
    if nf == 6:
        out[:] = np.linalg.solve(S, R)
        return
    if nf == 0:  # every DOF held
        for k in range(6):
            out[k] = 0.0
        return
    Sr = np.empty((nf, nf))
    Rr = np.empty(nf)
    for i in range(nf):
        Rr[i] = R[free[i]]
        for j in range(nf):
            Sr[i, j] = S[free[i], free[j]]
    sol = np.linalg.solve(Sr, Rr)
    for i in range(6):
        out[i] = 0.0
    for i in range(nf):
        out[free[i]] = sol[i]


@njit(cache=True)
def newton(body: BodyArrays, rad: RadiationArrays, env: EnvArrays, n: int, x, v, a, wk: Work, kind: int,
           F_lin, K_lin, x_lin, qs_args, counters) -> int:
    """Newton iterations on the end-of-step acceleration ``wk.a1`` (from its current value).

    ``kind`` 1 solves the catenaries ``qs_args`` at each iterate; otherwise the mooring load is
    ``F_lin - K_lin (x1 - x_lin)``. Leaves ``a1, x1, v1`` of the converged iterate; returns
    :data:`S_LINE_FAILED` when a catenary solve failed (the step is then redone by the caller's
    checked path), else :data:`S_OK`. ``counters[1]`` counts the iterations.
    """
    dt = body.par[B_DT]
    t1 = (n + 1) * dt
    r = ramp(t1, body.par[B_RAMP])
    flows = body.par[B_FLOWS] != 0.0 and r > 0.0
    psi = wk.psi[0]
    tol = body.par[B_TOL]
    nf = int(body.par[B_NFREE])
    per_step = body.par[B_QSSTEP] != 0.0
    h = 0.25 * dt * dt
    g = 0.5 * dt
    T = wk.T
    cps, sps = math.cos(psi), math.sin(psi)
    a1, x1, v1, vb = wk.a1, wk.x1, wk.v1, wk.vb
    F, f6, g6, h6 = wk.F, wk.f6, wk.g6, wk.h6
    converged = False
    for it in range(int(body.par[B_MAXIT])):
        for i in range(6):
            x1[i] = x[i] + dt * v[i] + h * (a[i] + a1[i])
            v1[i] = v[i] + g * (a[i] + a1[i])
        rotate_z6_t(cps, sps, v1, vb)
        # memory force mu = T (mem_exp + instant vb)
        for i in range(6):
            acc = 0.0
            for j in range(6):
                acc += rad.instant[i, j] * vb[j]
            h6[i] = wk.mem_exp[i] + acc
        rotate_z6(cps, sps, h6, g6)  # g6 = mu
        # damping T (B_lin vb + B_q |vb| vb + B_wd vb)
        for i in range(6):
            acc = 0.0
            acc2 = 0.0
            for j in range(6):
                acc += body.B_lin[i, j] * vb[j]
                acc2 += body.B_wd[i, j] * vb[j]
            h6[i] = acc + body.B_q[i] * abs(vb[i]) * vb[i] + acc2
        rotate_z6(cps, sps, h6, f6)  # f6 = damping
        hydrostatic_load(body.hs_F0, body.hs_C, body.hs_x0, x1, h6, wk.K6, wk.W6)  # h6 = hydrostatics
        for i in range(6):
            F[i] = wk.wave[i] + h6[i] + body.ext[i]
        if kind == 1 and (it == 0 or not per_step):
            (fair, anchor, on_body, active, seg0, L, w, c, jnt0, P, h_anchor, cb, ctol, guess, f_body, f_anchor,
             tension, p_fair, status) = qs_args
            Fm = system_line_forces(x1, fair, anchor, on_body, active, seg0, L, w, c, jnt0, P, h_anchor, cb, ctol,
                                    guess, f_body, f_anchor, tension, p_fair, status)
            for k in range(status.size):
                if status[k] != 0:
                    return S_LINE_FAILED
            for i in range(6):
                F[i] += Fm[i]
                wk.F_q[i] = Fm[i]
                wk.x_q[i] = x1[i]
        elif kind == 1:  # one solve a step, at the predicted pose: its load corrected with the stiffness
            for i in range(6):
                acc = 0.0
                for j in range(6):
                    acc += body.K_moor[i, j] * (x1[j] - wk.x_q[j])
                F[i] += wk.F_q[i] - acc
        else:
            for i in range(6):
                acc = 0.0
                for j in range(6):
                    acc += K_lin[i, j] * (x1[j] - x_lin[j])
                F[i] += F_lin[i] - acc
        for i in range(6):
            F[i] = F[i] - g6[i] - f6[i]
        if flows:
            flow_loads(env, n + 1, x1, v1, psi, h6, g6)
            for i in range(6):
                F[i] += r * h6[i]
        if env.flags[E_HULL] != 0:
            hull_load(env, r, x1, v1, h6)
            for i in range(6):
                F[i] += h6[i]
        for i in range(6):
            acc = 0.0
            for j in range(6):
                acc += wk.M_g[i, j] * a1[j]
            wk.R[i] = F[i] - acc
        # iteration matrix M_g + dt/2 T (D_b + diag(2 B_q |vb|)) T^T + dt^2/4 K_it
        for i in range(6):
            for j in range(6):
                wk.K6[i, j] = body.D_b[i, j]
            wk.K6[i, i] += 2.0 * body.B_q[i] * abs(vb[i])
        congruence(T, wk.K6, wk.Dq, wk.W6)
        for i in range(6):
            for j in range(6):
                wk.S[i, j] = wk.M_g[i, j] + g * wk.Dq[i, j] + h * wk.K_it[i, j]
        _solve_free(wk.S, wk.R, body.free, nf, wk.da)
        dmax = 0.0
        amax = 0.0
        finite = True
        for i in range(6):
            a1[i] += wk.da[i]
            dmax = max(dmax, abs(wk.da[i]))
            amax = max(amax, abs(a1[i]))
            finite = finite and np.isfinite(wk.da[i])
        counters[1] += 1
        if dmax <= tol * (1.0 + amax) or not finite:
            converged = True
            break
    if not converged:  # the iteration limit, not the tolerance, ended it (as the Python loop's for-else)
        counters[5] += 1
    # constraint load of the fixed DOFs free[nf:]: -(R - S da) in their rows (.constraints.reaction)
    for i in range(6):
        wk.fc[i] = 0.0
    for q in range(nf, 6):
        i = body.free[q]
        acc = 0.0
        for j in range(6):
            acc += wk.S[i, j] * wk.da[j]
        wk.fc[i] = -(wk.R[i] - acc)
    for i in range(6):
        x1[i] = x[i] + dt * v[i] + h * (a[i] + a1[i])
        v1[i] = v[i] + g * (a[i] + a1[i])
    if kind == 1 and per_step:
        for i in range(6):
            wk.q_off[0] = max(wk.q_off[0], abs(x1[i] - wk.x_q[i]))
    return S_OK


@njit(cache=True)
def finite_state(wk: Work) -> int:
    """-1 if ``x1, v1, a1`` are finite, else the index (0..17) of the first non-finite value."""
    for i in range(6):
        if not np.isfinite(wk.x1[i]):
            return i
    for i in range(6):
        if not np.isfinite(wk.v1[i]):
            return 6 + i
    for i in range(6):
        if not np.isfinite(wk.a1[i]):
            return 12 + i
    return -1


@njit(cache=True)
def commit_body(rad: RadiationArrays, wk: Work, x, v, a, a_prev) -> None:
    """Accept the step: radiation memory advanced with the end-of-step body-axis velocity,
    ``a_prev <- a``, ``x, v, a <- x1, v1, a1``."""
    psi = wk.psi[0]
    rotate_z6_t(math.cos(psi), math.sin(psi), wk.v1, wk.vb)
    memory_commit(rad, wk.vb)
    for i in range(6):
        a_prev[i] = a[i]
        x[i] = wk.x1[i]
        v[i] = wk.v1[i]
        a[i] = wk.a1[i]
