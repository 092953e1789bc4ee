"""One generalized-alpha step of a lumped-mass line: predictor and modified Newton.

The scheme and its coefficients are described in
:mod:`moorsim.lines.integrators`; this module holds the nonlinear solve of one
step, written for speed (it is most of the cost of an implicit run).

Predictor: constant acceleration (``a_{n+1} = a_n``, ``r, v`` from the Newmark
formulas).  A linear extrapolation ``2 a_n - a_{n-1}`` was tried and rejected:
the generalized-alpha acceleration of the stiff axial and seabed-contact modes
alternates in sign from step to step (spectral radius ``-rho_inf``), and
extrapolating it doubles that noise (measured on the OC4 chain at dt = 0.1 s:
2.5x more Newton iterations).

Modified Newton.  The Newton matrix ``J = (1 - am) M + (1 - af)(gamma dt C +
beta dt^2 K)`` is factorised (block LU, :mod:`moorsim.lines.block_tridiagonal`)
and *kept* in the state (``nD``, ``nO``; valid for the step size, ``rho_inf``
and set of free nodes recorded in ``ctrl``), across iterations and across
steps.  It is rebuilt when the observed contraction of the corrections
``theta_k = |dx_k| / |dx_(k-1)|`` exceeds :data:`THETA_REFRESH`: the
strategy of RADAU5 (Hairer & Wanner, "Solving Ordinary Differential Equations
II", 2nd ed., section IV.8).  A stale ``J`` only slows the convergence; every
residual is evaluated exactly, so the converged solution is that of the
generalized-alpha equations.

Stopping test (same reference, eq. 8.10-8.12): with ``eta_k = theta_k / (1 -
theta_k)``, the remaining position error after correction ``k`` is about
``eta_k |dx_k|``; the iteration stops when ``eta_k |dx_k| < xtol`` or, as
before, ``|dx_k| < xtol``, with ``|dx| = max |beta dt^2 da|`` (m) over the free
nodes.  For the first correction of a step ``eta`` is that of the previous
step, but never below :data:`ETA_FLOOR` (so a first correction is accepted only
if ``|dx_1| < xtol / ETA_FLOOR``).

Robustness: after :data:`FREEZE_CONTACT_AFTER` iterations with a fresh ``J``
the seabed contact status of each free node is frozen (no flip-flop between
touching and not), after twice that many the corrections are under-relaxed by
1/2 (breaks slack/taut 2-cycles).

Adaptive sub-steps (slack-snap, line break).  The step is advanced in
sub-steps ``h = dt / 2^level`` (``level <= MAX_LEVEL``).  A sub-step is
redone: with the full Newton method (fresh ``J`` every iteration, ``|dx| <
xtol``) if the modified Newton iterations fail; at half the size if the full
method fails too, *or* if it converged but changed the elastic tension of
some segment by more than it may: :data:`DTENSION_FRACTION` of the larger of
that segment's tension at the sub-step start and the line's tension scale
(its largest segment tension when first stepped, ``ctrl[C_TREF]``), and never
more than the tension of a strain change :data:`DSTRAIN_MAX`.  The level
drops by one after a sub-step that changed the tensions by less than a quarter
of that, and the next step starts one level above the last (``ctrl[C_LEVEL]``).
The tension-relative part makes the rule follow the line: a strain limit alone
allows ``DSTRAIN_MAX * EA`` whatever the line carries, 0.77 kN on the squid
chain against its 24 kN snaps but 1.35 kN on the FPV wire of case C (EA 13.5 MN)
against its 2 kN pretension; that wire's taut-slack cycles then went unresolved
at dt = 0.05 s (forced fairlead surge and heave 0.3 m at 3.66 s: maximum tension
6.7 kN against 5.29 kN at dt = 0.0125 s, the line going slack where the
converged run keeps 110 N).
Why: when a slack chain snaps taut the tension rises within the transit time
of the axial wave through a segment (2.8 ms for the squid chain: 2.4 m at
877 m/s), i.e. far inside a 0.05 s step.  Stepping over that front with the
generalized-alpha method is not only inaccurate but *unstable*: the method
is unconditionally stable for linear systems only (Chung & Hulbert 1993), and
a tension-only spring switching between 0 and EA/l inside the step feeds
energy in.  Measured on the squid chain (97.5 m, EA 7.697e6 N, 30 m depth,
bow heave ~1.9 m at 4.6 s) before this rule: at dt = 0.046 s and at 0.023 s
with rho_inf = 0.8 the converged solution reached node speeds of 500 m/s and
tensions of 10 MN within 15 s (RK4: 3.5 m/s, 24 kN) and then Newton failed;
with the rule the same runs follow RK4 (mean fairlead tension within 1-2 %).
On a taut line moving with the waves (OC4 benchmark) the strain change per
step stays far below the limit, so nothing changes there.  Statistics: the
tension extremes at the inner sub-step ends are kept in ``ctrl[C_XMIN_F:]``
for :func:`moorsim.lines.line_dynamics.simulate` (a snap peak lasts a few ms).

Performance notes.  :func:`galpha_step` is the *whole* step (sub-step retry
and end-of-step outputs included) in one function that reads every state
array once: numba reference-counts the array arguments and attribute reads of
any function that calls a non-inlined function, about 4 ns per array, and
with the 62 arrays of a model and a state that cost was ~25 % of a step when
the step was spread over four such functions (measured with ``perf``).  The
functions it calls (:func:`moorsim.lines.line_forces.line_forces`, the block
solver, :mod:`moorsim.lines.step_checks`) call nothing and are free of it.

``ctrl`` slots: ``C_JVALID`` (1 if ``nD, nO`` hold a factorisation),
``C_JH`` / ``C_JRHO`` / ``C_JFREE`` (its step, ``rho_inf`` and free-node
signature), ``C_ETA`` (``eta`` of the last step, 0 = unknown), counters
``C_NFACT`` (factorisations), ``C_NFORCE`` (force evaluations in Newton
iterations), ``C_NSTEP`` (steps), ``C_NFREEZE`` (steps that froze contact),
``C_EASY`` (1 if the last step was easy, see above), ``C_LEVEL`` (sub-step
level of the last sub-step), ``C_NREJECT`` (sub-steps rejected by the tension
limit), ``C_XMIN_F .. C_XMAX_S`` (tension extremes at inner sub-step ends),
``C_TREF`` (the line's tension scale, N), ``C_FORCE`` / ``C_FINEST`` (a forced
uniform sub-step level; the finest level of the last step).
``C_NSTEP`` counts accepted sub-steps.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from moorsim.lines.block_tridiagonal import factor_block_tridiagonal, solve_factored
from moorsim.lines.line_forces import line_forces, table_tension
from moorsim.lines.step_checks import (C_JVALID, I_ITERS, I_MAXIT, I_NODE, I_STATUS, I_TIME, ST_NEWTON,
                                       ST_NONFINITE, ST_OK, ST_SINGULAR, check_state, end_of_step)

_, C_JH, C_JRHO, C_JFREE, C_ETA, C_NFACT, C_NFORCE, C_NSTEP, C_NFREEZE, C_EASY, C_LEVEL, C_NREJECT = range(12)
#: extremes over the inner sub-step ends of the last step (+-inf if it was not
#: sub-stepped): min/max of the fairlead (top segment), anchor (bottom segment)
#: and largest segment tension (N)
C_XMIN_F, C_XMAX_F, C_XMIN_A, C_XMAX_A, C_XMIN_S, C_XMAX_S = range(12, 18)
#: the line's tension scale (N): its largest segment tension when first stepped (0 = not yet set)
C_TREF = 18
#: ``level + 1`` to take every sub-step of the next step at that level, without the tension
#: test or regrowth (a coupling re-step, :func:`moorsim.analysis.time_domain.mooring_kernels.force_substeps`);
#: 0: adaptive. ``C_FINEST``: the finest sub-step level of the last step.
C_FORCE, C_FINEST = 19, 20
N_CTRL = 21

#: fresh-Jacobian Newton iterations after which each node's seabed contact status is frozen
FREEZE_CONTACT_AFTER = 4
#: contraction |dx_k| / |dx_(k-1)| above which the Newton matrix is rebuilt
THETA_REFRESH = 0.2
#: smallest convergence-rate estimate trusted for the first correction of a step
ETA_FLOOR = 0.1
#: a step that converged in at most this many iterations (no contact frozen) lets
#: the next step start from the kept Newton matrix; otherwise it starts fresh
EASY_ITERS = 3
#: largest sub-division of a step: sub-steps down to dt / 2^MAX_LEVEL
MAX_LEVEL = 7
#: largest change of a segment's tensile strain accepted in one sub-step (-): for the
#: squid chain, 7.7e6 N * 1e-4 = 0.77 kN per sub-step against 24 kN snap peaks (2e-4 halves
#: the sub-steps, but at dt = 0.023 s its mean tension was 1.1 % above RK4, 0.1 % with 1e-4)
DSTRAIN_MAX = 1e-4
#: largest change of a segment's elastic tension accepted in one sub-step, as a fraction of
#: the larger of its tension at the sub-step start and the line's tension scale ``ctrl[C_TREF]``.
#: DSTRAIN_MAX alone is a tension of DSTRAIN_MAX * EA whatever the line carries: for the FPV
#: wire of case C (EA 13.5 MN at 2 kN) 1e-4 is 1.35 kN, 70 % of its pretension, and its
#: taut-slack cycles went unresolved at dt = 0.05 s (maximum tension 27 % above the
#: dt = 0.0125 s run, the line going slack where the converged one does not).
#: With 0.1: 197 N there, 0.3 kN on the squid chain at rest (its old limit 0.77 kN).
DTENSION_FRACTION = 0.1


@njit(cache=True, error_model="numpy")
def _tension_jump(l0, ea, tab_start, tab_strain, tab_tension, ra, rb, tref) -> float:
    """Largest change of a segment's elastic tension between node positions ``ra`` and ``rb``,
    relative to what one sub-step may take (1 = at the limit): the smaller of
    ``DSTRAIN_MAX * EA`` (a table segment: its secant slope) and
    ``DTENSION_FRACTION * max(T_a, tref)``."""
    # The tensions are written out here, the table called only inside its branch: a helper
    # taking the five arrays, even inlined, reference-counted them twice per segment, which made
    # this loop 12x slower (7 us against 0.6 us for 60 segments, measured in a numba loop) and
    # about a tenth of an FPSO line step.
    jmax = 0.0
    for s in range(l0.shape[0]):
        la = np.sqrt((ra[s + 1, 0] - ra[s, 0]) ** 2 + (ra[s + 1, 1] - ra[s, 1]) ** 2 + (ra[s + 1, 2] - ra[s, 2]) ** 2)
        lb = np.sqrt((rb[s + 1, 0] - rb[s, 0]) ** 2 + (rb[s + 1, 1] - rb[s, 1]) ** 2 + (rb[s + 1, 2] - rb[s, 2]) ** 2)
        table = tab_start[s + 1] != tab_start[s]
        sa = la / l0[s] - 1.0
        sb = lb / l0[s] - 1.0
        ta = 0.0
        tb = 0.0
        if sa > 0.0:
            ta = table_tension(tab_strain, tab_tension, tab_start[s], tab_start[s + 1], sa)[0] if table else ea[s] * sa
        if sb > 0.0:
            tb = table_tension(tab_strain, tab_tension, tab_start[s], tab_start[s + 1], sb)[0] if table else ea[s] * sb
        dt_el = abs(tb - ta)
        if dt_el == 0.0:
            continue
        allowed = DTENSION_FRACTION * max(ta, tref)
        k = ea[s]
        if table:
            k = dt_el * l0[s] / max(abs(lb - la), 1e-300)
        cap = DSTRAIN_MAX * k
        if cap < allowed:
            allowed = cap
        d = dt_el / allowed if allowed > 0.0 else np.inf
        if not (d <= jmax):
            jmax = d
    return jmax


@njit(cache=True, error_model="numpy")
def set_prescribed(st, rr, vv, fp, fv, fa, tau):
    """Prescribed nodes at time ``t + tau``: the fairlead (if attached) on its
    constant-acceleration path, any other prescribed node at rest."""
    _prescribe(st.free, rr, vv, fp, fv, fa, tau)


@njit(cache=True, error_model="numpy")
def _prescribe(free, rr, vv, fp, fv, fa, tau):
    n = rr.shape[0]
    for i in range(n):
        if free[i] == 0:
            if i == n - 1:
                for k in range(3):
                    rr[i, k] = fp[k] + fv[k] * tau + 0.5 * fa[k] * tau * tau
                    vv[i, k] = fv[k] + fa[k] * tau
            else:
                for k in range(3):
                    vv[i, k] = 0.0


@njit(cache=True, error_model="numpy")
def _assemble(free, M, CD, KD, CO, KO, JD, nO, cm, cf, gdt, bdt2) -> None:
    """Newton matrix ``cm M + cf (gdt C + bdt2 K)`` of the free nodes (identity
    rows for prescribed ones): diagonal blocks into ``JD``, upper into ``nO``."""
    n = M.shape[0]
    for i in range(n):
        if free[i] == 1:
            for p in range(3):
                for c in range(3):
                    JD[i, p, c] = cm * M[i, p, c] + cf * (gdt * CD[i, p, c] + bdt2 * KD[i, p, c])
        else:
            for p in range(3):
                for c in range(3):
                    JD[i, p, c] = 1.0 if p == c else 0.0
    for s in range(n - 1):
        couple = free[s] == 1 and free[s + 1] == 1
        for p in range(3):
            for c in range(3):
                nO[s, p, c] = cf * (gdt * CO[s, p, c] + bdt2 * KO[s, p, c]) if couple else 0.0


@njit(cache=True, error_model="numpy")
def _residual(free, F, M, a1, a0, cm, am, rhs) -> None:
    """``rhs = F - M (cm a1 + am a0)`` on the free nodes, 0 elsewhere."""
    for i in range(F.shape[0]):
        if free[i] == 1:
            b0 = cm * a1[i, 0] + am * a0[i, 0]
            b1 = cm * a1[i, 1] + am * a0[i, 1]
            b2 = cm * a1[i, 2] + am * a0[i, 2]
            for p in range(3):
                rhs[i, p] = F[i, p] - (M[i, p, 0] * b0 + M[i, p, 1] * b1 + M[i, p, 2] * b2)
        else:
            rhs[i, 0] = 0.0
            rhs[i, 1] = 0.0
            rhs[i, 2] = 0.0


@njit(cache=True, error_model="numpy")
def _free_signature(free) -> float:
    sig = 0.0
    for i in range(free.shape[0]):
        if free[i] == 1:
            sig += i + 1.0
    return sig


@njit(cache=True, error_model="numpy")
def _tension_extremes(l0, ea, ba, tab_start, tab_strain, tab_tension, r, v, ctrl) -> None:
    """Fold the segment tensions (elastic + internal damping, N; as
    :func:`moorsim.lines.line_forces.line_forces`) at ``r, v`` into the
    sub-step extremes ``ctrl[C_XMIN_F:C_XMAX_S + 1]``."""
    ns = l0.shape[0]
    tmax = 0.0
    for s in range(ns):
        q0 = r[s + 1, 0] - r[s, 0]
        q1 = r[s + 1, 1] - r[s, 1]
        q2 = r[s + 1, 2] - r[s, 2]
        L = max(np.sqrt(q0 * q0 + q1 * q1 + q2 * q2), 1e-12)
        strain = L / l0[s] - 1.0
        T = 0.0
        if strain > 0.0:
            a = tab_start[s]
            b = tab_start[s + 1]
            if b == a:
                T = ea[s] * strain
            else:
                T = table_tension(tab_strain, tab_tension, a, b, strain)[0]
        # damping on slack segments too, as line_forces
        ldot = (q0 * (v[s + 1, 0] - v[s, 0]) + q1 * (v[s + 1, 1] - v[s, 1]) + q2 * (v[s + 1, 2] - v[s, 2])) / L
        T += ba[s] * ldot / l0[s]
        tmax = max(tmax, T)
        if s == ns - 1:
            ctrl[C_XMIN_F] = min(ctrl[C_XMIN_F], T)
            ctrl[C_XMAX_F] = max(ctrl[C_XMAX_F], T)
        if s == 0:
            ctrl[C_XMIN_A] = min(ctrl[C_XMIN_A], T)
            ctrl[C_XMAX_A] = max(ctrl[C_XMAX_A], T)
    ctrl[C_XMIN_S] = min(ctrl[C_XMIN_S], tmax)
    ctrl[C_XMAX_S] = max(ctrl[C_XMAX_S], tmax)


@njit(cache=True, error_model="numpy")
def galpha_step(model, st, t, dt, fp, fv, fa, rho_inf, xtol) -> int:
    """One generalized-alpha step ``t -> t + dt`` (s), outputs included.

    Same contract as :func:`moorsim.lines.integrators.step_kernel` for
    ``SCHEME_GALPHA``: ``fp, fv, fa`` are the fairlead kinematics at ``t``,
    ``xtol`` (m) the Newton tolerance; returns the status (0 ok), with
    status, node and time in ``st.info`` on failure.
    """
    n = st.r.shape[0]
    am = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0)
    af = rho_inf / (rho_inf + 1.0)
    gam = 0.5 - am + af
    bet = 0.25 * (1.0 - am + af) ** 2
    cm = 1.0 - am
    cf = 1.0 - af
    # every state array read once (see the module notes)
    r1, v1, a1, r0, v0, a0, ra, va = st.r, st.v, st.a, st.r0, st.v0, st.a0, st.rs, st.vs
    uw, aw, F, M, seg_t, contact, tang = st.uw, st.aw, st.F, st.M, st.seg_t, st.contact, st.tang
    KD, KO, CD, CO, JD, nD, nO, rhs, dx, wb = st.KD, st.KO, st.CD, st.CO, st.JD, st.nD, st.nO, st.rhs, st.dx, st.wb
    free, cmode, info, ctrl, save, fair, anchor = st.free, st.cmode, st.info, st.ctrl, st.save, st.fair, st.anchor
    p = st.sub[0]  # fairlead position and velocity at the start of a (sub-)step
    q = st.sub[1]
    par = model.par
    info[I_STATUS] = 0.0
    if free[n - 1] == 0:
        for k in range(3):
            a1[n - 1, k] = fa[k]
    maxit = int(info[I_MAXIT])
    status = ST_NEWTON
    if ctrl[C_TREF] <= 0.0:
        # the line's tension scale: its largest segment tension at the start (the caller's
        # initial state), at least that of one segment of its own submerged weight
        tr = 0.0
        for s in range(seg_t.shape[0]):
            tr = max(tr, seg_t[s], abs(model.weight_z[s]))
        ctrl[C_TREF] = tr
    # Adaptive sub-steps h = dt / 2^level (see the module notes): a sub-step is
    # redone with the full Newton method if the modified one fails, then at
    # half the step if that fails too or if it changed a segment's elastic
    # strain by more than DSTRAIN_MAX (a snap: resolve its tension front).
    # A forced level (a coupling re-step): uniform sub-steps, no tension test, no regrowth, so
    # the step is a smooth function of the fairlead path (the adaptive choice flip-flopped between
    # re-steps of one body step and stalled its coupling iteration)
    forced = int(ctrl[C_FORCE]) - 1
    if forced >= 0:
        level = forced
    else:
        level = int(ctrl[C_LEVEL]) - 1 if ctrl[C_LEVEL] > 1.0 else 0
    finest = level
    done = 0  # sub-steps of size dt / 2^MAX_LEVEL done (integer time keeping)
    for c in range(C_XMIN_F, C_XMAX_S + 1, 2):
        ctrl[c] = np.inf
        ctrl[c + 1] = -np.inf
    full = False
    unit = 2 ** MAX_LEVEL
    while done < unit:
        # sizes are powers of two of the unit and every sub-step starts on a
        # multiple of its size, so it never crosses the end of the step
        size = unit >> level
        finest = max(finest, level)
        if done + size > unit:
            size = unit - done
        h = dt * size / unit
        gdt = gam * h
        bdt2 = bet * h * h
        tau = dt * done / unit
        for k in range(3):
            p[k] = fp[k] + fv[k] * tau + 0.5 * fa[k] * tau * tau
            q[k] = fv[k] + fa[k] * tau
        # ---- start of the (sub-)step and constant-acceleration predictor
        for i in range(n):
            for k in range(3):
                r0[i, k] = r1[i, k]
                v0[i, k] = v1[i, k]
                a0[i, k] = a1[i, k]
                save[0, i, k] = r1[i, k]
                save[1, i, k] = v1[i, k]
                save[2, i, k] = a1[i, k]
        _prescribe(free, r0, v0, p, q, fa, 0.0)
        for i in range(n):
            if free[i] == 1:
                for k in range(3):
                    r1[i, k] = r0[i, k] + h * v0[i, k] + 0.5 * h * h * a0[i, k]
                    v1[i, k] = v0[i, k] + h * a0[i, k]
            else:
                fix = 1.0 if i == n - 1 else 0.0  # fairlead: its acceleration; others at rest
                for k in range(3):
                    a0[i, k] = fix * fa[k]
                    a1[i, k] = fix * fa[k]
        _prescribe(free, r1, v1, p, q, fa, h)
        # ---- modified Newton iterations
        sig = _free_signature(free)
        jvalid = (ctrl[C_JVALID] == 1.0 and ctrl[C_JH] == h and ctrl[C_JRHO] == rho_inf
                  and ctrl[C_JFREE] == sig and ctrl[C_EASY] == 1.0)
        for i in range(n):
            cmode[i] = -1 if free[i] == 1 else 0
        nfull = 0
        frozen = False
        prev = np.inf
        status = ST_NEWTON
        imax = 0
        for it in range(maxit):
            if nfull >= FREEZE_CONTACT_AFTER and not frozen:
                # stop contact flip-flop: keep each node's contact status from now on
                for i in range(n):
                    if free[i] == 1:
                        cmode[i] = 1 if contact[i, 2] > 0.0 else 0
                frozen = True
                ctrl[C_NFREEZE] += 1.0
            for i in range(n):
                for k in range(3):
                    ra[i, k] = cf * r1[i, k] + af * r0[i, k]
                    va[i, k] = cf * v1[i, k] + af * v0[i, k]
            fresh = full or not jvalid
            line_forces(model, ra, va, uw, aw, F, M, seg_t, contact, tang, fresh, KD, KO, CD, CO, cmode)
            ctrl[C_NFORCE] += 1.0
            _residual(free, F, M, a1, a0, cm, am, rhs)
            if fresh:
                _assemble(free, M, CD, KD, CO, KO, JD, nO, cm, cf, gdt, bdt2)
                bad = factor_block_tridiagonal(JD, nO, nD)
                ctrl[C_NFACT] += 1.0
                if bad >= 0:
                    ctrl[C_JVALID] = 0.0
                    info[I_NODE] = bad
                    status = ST_SINGULAR
                    break
                ctrl[C_JVALID] = 1.0
                ctrl[C_JH] = h
                ctrl[C_JRHO] = rho_inf
                ctrl[C_JFREE] = sig
                jvalid = True
                nfull += 1
            solve_factored(nO, nD, rhs, dx, wb)
            # under-relax late iterations: breaks 2-cycles between slack and taut
            relax = 1.0 if nfull < 2 * FREEZE_CONTACT_AFTER else 0.5
            dmax = 0.0
            imax = 0
            for i in range(n):
                if free[i] == 1:
                    for k in range(3):
                        da = relax * dx[i, k]
                        a1[i, k] += da
                        r1[i, k] += bdt2 * da
                        v1[i, k] += gdt * da
                        ddx = abs(bdt2 * da)
                        if not (ddx <= dmax):  # also catches NaN
                            dmax = ddx
                            imax = i
            info[I_ITERS] = it + 1
            if not np.isfinite(dmax):
                ctrl[C_JVALID] = 0.0
                info[I_NODE] = imax
                status = ST_NONFINITE
                break
            # convergence: estimated remaining error eta * dmax (Hairer & Wanner IV.8)
            if it == 0:
                eta = max(ctrl[C_ETA], ETA_FLOOR) if ctrl[C_ETA] > 0.0 else 1.0
            else:
                theta = dmax / prev
                eta = theta / (1.0 - theta) if theta < 0.9 else 1e30
            if dmax < xtol or (eta * dmax < xtol and not full):
                if it > 0:
                    ctrl[C_ETA] = eta if eta < 1.0 else 1.0
                ctrl[C_EASY] = 1.0 if (it < EASY_ITERS and not frozen) else 0.0
                status = ST_OK
                break
            # a correction that does not shrink fast enough: rebuild J next time
            if dmax > THETA_REFRESH * prev:
                jvalid = False
            prev = dmax
        jump = 0.0
        if status == ST_OK and level < MAX_LEVEL and forced < 0:
            jump = _tension_jump(model.l0, model.ea, model.tab_start, model.tab_strain, model.tab_tension, r0, r1,
                                 ctrl[C_TREF])
        for i in range(n):
            cmode[i] = -1 if free[i] == 1 else 0
        if status == ST_OK and jump <= 1.0:
            ctrl[C_NSTEP] += 1.0
            done += size
            full = False
            if done < unit:  # an inner sub-step end: keep its tension extremes for the statistics
                _tension_extremes(model.l0, model.ea, model.ba, model.tab_start, model.tab_strain,
                                  model.tab_tension, r1, v1, ctrl)
            # grow again after an easy sub-step that ends on a boundary of the larger size
            if forced < 0 and level > 0 and jump < 0.25 and (done % (2 * size)) == 0:
                level -= 1
            continue
        # reject: back to the start of the sub-step
        for i in range(n):
            for k in range(3):
                r1[i, k] = save[0, i, k]
                v1[i, k] = save[1, i, k]
                a1[i, k] = save[2, i, k]
        if status == ST_OK:
            ctrl[C_NREJECT] += 1.0
            level += 1
            full = False
            continue
        ctrl[C_JVALID] = 0.0
        ctrl[C_ETA] = 0.0
        ctrl[C_EASY] = 0.0
        if status == ST_NEWTON:
            info[I_NODE] = imax
        if status == ST_NEWTON and not full:
            full = True  # same sub-step with the full Newton method
            continue
        if level < MAX_LEVEL:
            level += 1
            full = False
            continue
        break
    ctrl[C_LEVEL] = level
    ctrl[C_FINEST] = finest
    if status != ST_OK:
        info[I_STATUS] = status
        info[I_TIME] = t + dt
        return status
    # ---- outputs at the end of the step
    t_end = t + dt
    status = check_state(par, r1, v1, seg_t, info, t_end)
    if status != ST_OK:
        return status
    line_forces(model, r1, v1, uw, aw, F, M, seg_t, contact, tang, False, KD, KO, CD, CO, cmode)
    status = check_state(par, r1, v1, seg_t, info, t_end)
    if status != ST_OK:
        return status
    end_of_step(par, r1, F, M, a1, free, seg_t, fair, anchor, info, ctrl, t_end)
    return ST_OK
