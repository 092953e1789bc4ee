"""The Python side of the compiled coupled loop: which runs it covers, its arrays, its driver.

:meth:`.coupling.CoupledSimulation.run` sets up a run (wind series, initial acceleration, first
output sample) and then hands the steps to :func:`run_compiled` if :func:`unsupported` finds
nothing the compiled loop lacks; otherwise it steps in Python and logs why (INFO). Both loops
compute the same step (:mod:`.body_kernels` mirrors the Python step operation for operation; the
differences are the order of a few floating-point sums, 1e-16 relative per step). A run that
amplifies perturbations amplifies these too: with dynamic lines that go slack and snap (the FPV
example after ~10 s, the box barge of ``benchmarks/bench_batch.py`` in Hs 2 m after ~40 s) the
two loops' series part as far as the Python loop's own do when its start is moved by 1e-15 m
(``tests/test_time_domain_compiled_dynamic.py``).

What the compiled loop covers now: quasi-static and linear moorings (all catenaries in one
kernel call, :func:`moorsim.system.line_forces_kernel.system_line_forces`: once a step at the
predicted pose, corrected with the mooring stiffness in the Newton iteration, with
``line_solves: step``; at every Newton iterate with ``iteration``, where the outputs are those of
the last iterate, which differs from the converged pose by the last Newton correction,
``dt^2/4 |da|`` with ``|da| <= 1e-7 (1 + |a|)``), line breaks of quasi-static transients, the linear hydrostatics of
:class:`.hydrostatics.LinearHydrostatics`, state-space (sparse), convolution or no radiation
memory, linear, quadratic and wave-drift damping, first-order and drift waves, wind on
coefficient tables and a rotor (series computed before the loop), current on coefficient
tables, and the hull cross-flow; and lumped-mass dynamic lines
(:class:`.mooring.DynamicMooring`, :func:`.compiled_loop.advance_dynamic`: every scheme of the
Python path, implicit generalized-alpha and sub-stepped rk4 / rk2, coupling iterations with
re-steps from the lines' snapshots, line breaks of transients, held DOFs; the line states are the
mooring's own arrays, advanced in place). User callables for the hydrostatics and subclasses of
the simulation (or of the moorings) take the Python loop.

A catenary that the warm-started kernel cannot solve sends that one step to the Python loop,
whose checked solver finds the line from other starts or raises the error naming it. A dynamic
line whose integrator fails stops the run with the Python loop's error (line, node, time), read
from that line's state.
"""
from __future__ import annotations

import logging
import os
import time
from typing import Callable

import numba
import numpy as np

from moorsim.conventions import DOF_NAMES
from moorsim.errors import InstabilityError
from moorsim.lines.catenary import DEFAULT_TOL
from moorsim.lines.integrators import SCHEMES
from moorsim.lines.line_dynamics import _raise_status
from moorsim.lines.lumped_mass import P_VMAX

from .body_kernels import (B_DT, S_CHUNK, S_LINE_FAILED, S_LINE_UNSTABLE, S_NONFINITE, S_OK, BodyArrays,
                           EnvArrays, RadiationArrays, new_work)
from .compiled_loop import (C_FAILED, C_NEWTON, C_RESTEPS, C_SAMPLE, C_STEP, C_UNCONV, C_UNRESOLVED, advance_dynamic,
                            advance_rigid)
from .floater import RadiationMemory
from .hull_crossflow import HullCrossflow
from .hydrostatics import LinearHydrostatics
from .loads import FlowCoefficients, RotorThrust, WaveLoads
from .mooring import DynamicMooring, LinearMooring, QuasiStaticMooring
from .mooring_kernels import typed_list
from .newton_settings import MAX_NEWTON, NEWTON_TOL

LOG = logging.getLogger(__name__)

#: seconds between progress updates; and the wall time one compiled call aims at
PROGRESS_EVERY = 0.5


class ProgressTimer:
    """Calls ``progress(t)`` at most every :data:`PROGRESS_EVERY` seconds of wall time."""

    def __init__(self, progress: Callable[[float], None] | None) -> None:
        self.progress = progress
        self.next = time.perf_counter() + PROGRESS_EVERY

    def __call__(self, t: float) -> None:
        if self.progress is None:
            return
        now = time.perf_counter()
        if now >= self.next:
            self.progress(t)
            self.next = now + PROGRESS_EVERY


def unsupported(sim, exact_type: bool) -> str | None:
    """Why ``sim`` (a :class:`.coupling.CoupledSimulation`) must step in Python, or ``None``.

    ``exact_type``: whether ``sim`` is a plain CoupledSimulation (the caller knows its own
    class; a subclass may override a step the compiled loop would skip).
    """
    if not sim.compiled:
        return "the compiled loop is switched off (compiled=False)"
    if os.environ.get("MOORSIM_TD_LOOP", "").strip().lower() == "python":
        return "MOORSIM_TD_LOOP=python"
    if not exact_type:
        return f"{type(sim).__name__} is a subclass of CoupledSimulation"
    m = sim.mooring
    if type(m) not in (QuasiStaticMooring, LinearMooring, DynamicMooring):
        if isinstance(m, (QuasiStaticMooring, LinearMooring, DynamicMooring)):
            return f"the mooring is a {type(m).__name__}, a subclass of {type(m).__mro__[1].__name__}"
        return f"{getattr(m, 'kind', type(m).__name__)} lines are not in the compiled loop yet"
    if type(m) is DynamicMooring:
        why = _dynamic_unsupported(m)
        if why is not None:
            return why
    if not isinstance(sim.hs, LinearHydrostatics) or sim.hs_K != sim.hs.stiffness:
        return "the hydrostatics are a user function, not LinearHydrostatics"
    mem = sim.memory
    if type(mem) is not RadiationMemory or mem.method not in ("state-space", "convolution", "none"):
        return "radiation memory of an unknown kind"
    if mem.method == "state-space" and mem.sparse is None:
        return "state-space memory without its sparse form"
    env = sim.env
    checks = ((env.wave_loads, WaveLoads, "wave loads"), (env.wind_coefficients, FlowCoefficients, "wind coefficients"),
              (env.current_coefficients, FlowCoefficients, "current coefficients"), (env.rotor, RotorThrust, "rotor"),
              (env.hull_crossflow, HullCrossflow, "hull cross-flow"))
    for obj, cls, what in checks:
        if obj is not None and type(obj) is not cls:
            return f"{what} of type {type(obj).__name__}"
    return None


def _dynamic_unsupported(m: DynamicMooring) -> str | None:
    """Why the lumped-mass lines of ``m`` must step in Python, or ``None``. Every scheme of the
    Python path (implicit generalized-alpha, rk4, rk2 with sub-steps) is covered; the kernels take
    the lines as numba typed lists, whose items must share one numba type."""
    if not m.models:
        return "a dynamic mooring without simulated lines"
    if m.code not in SCHEMES.values():
        return f"line scheme {m.scheme!r} unknown to the compiled loop"
    tm, ts = numba.typeof(m.models[0]), numba.typeof(m.states[0])
    for name, model, st in zip(m.sim_names, m.models, m.states):
        if numba.typeof(model) != tm or numba.typeof(st) != ts:
            return f"line {name!r} has arrays of other types than the first line's"
    return None


# --------------------------------------------------------------------- arrays
def _f(a) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=float)


def _csr(t) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    return np.ascontiguousarray(t[0], np.int64), np.ascontiguousarray(t[1], np.int64), _f(t[2])


def body_arrays(sim) -> BodyArrays:
    fl = sim.floater
    hs: LinearHydrostatics = sim.hs
    env = sim.env
    flows = 1.0 if (env.wind is not None or env.current is not None) else 0.0

    free = np.ascontiguousarray(sim.free, np.int64)
    # the free DOFs first, then the fixed ones (BodyArrays.free): the kernel solves over free[:n_free]
    order = np.concatenate((free, np.setdiff1d(np.arange(6, dtype=np.int64), free))).astype(np.int64)
    par = np.array([sim.dt, sim.ramp, 1.0 if sim.follow else 0.0, sim._psi0, NEWTON_TOL, MAX_NEWTON,
                    float(free.size), flows, 1.0 if sim.solve_per_step else 0.0])
    D_b = fl.linear_damping + sim.memory.instant + sim._B_wd_b
    return BodyArrays(_f(sim.M_b), _f(fl.linear_damping), _f(fl.quadratic_damping), _f(sim._B_wd_b), _f(D_b),
                      _f(sim.ext), _f(hs.F0), _f(hs.C_b), _f(hs.x0), _f(sim._Kmoor), order, par)


def radiation_arrays(mem) -> RadiationArrays:
    """The arrays of ``mem`` (:class:`.floater.RadiationMemory`); states shared, advanced in place."""
    empty = (np.zeros(1, np.int64), np.zeros(0, np.int64), np.zeros(0))
    method = {"none": 0, "state-space": 1, "convolution": 2}[mem.method]
    if method == 1:
        sp = mem.sparse
        phi, g0, g1, c = _csr(sp.phi), _csr(sp.g0), _csr(sp.g1), _csr(sp.c)
    else:
        phi = g0 = g1 = c = empty
    for arr in (mem.z, mem.v_prev, mem.hist, mem._head):
        assert arr.flags.c_contiguous  # shared with the Python memory: no copies
    return RadiationArrays(np.array([method], np.int64), *phi, *g0, *g1, *c, _f(mem.instant), mem.z, mem.v_prev,
                           np.zeros(mem.z.size), _f(mem.w), mem.hist, mem._head)


def _table(fc: FlowCoefficients | None) -> tuple[np.ndarray, np.ndarray]:
    if fc is None:
        return np.zeros(1), np.zeros((1, 6))
    if fc.heading_deg.size == 1:  # one row used at every heading (FlowCoefficients.at)
        return _f(fc.heading_deg), _f(fc.coefficients)
    return _f(fc._h_closed), _f(fc._c_closed)


def env_arrays(sim) -> EnvArrays:
    env = sim.env
    flags = np.zeros(8, np.int64)
    wl = env.wave_loads
    if wl is not None:
        flags[0], flags[1] = 1, wl.drift_mode
        waves = (_f(wl.omega), _f(wl.amp), _f(wl.phase0), _f(wl.beta), _f(wl.headings), _f(wl.x_re), _f(wl.x_im),
                 _f(wl.drift))
    else:
        z1, z3 = np.zeros(0), np.zeros((0, 1, 6))
        waves = (z1, z1, z1, z1, np.zeros(1), z3, z3, z3)
    flags[2] = env.wind_coefficients is not None
    flags[3] = env.rotor is not None
    flags[4] = env.current_coefficients is not None
    flags[5] = env.wind is not None
    flags[6] = env.current is not None
    flags[7] = env.hull_crossflow is not None
    u_coef = _f(sim._u_coef) if sim._u_coef is not None else np.zeros(1)
    u_hub = _f(sim._u_hub) if sim._u_hub is not None else np.zeros(1)
    h = float(env.wind.heading) if env.wind is not None else 0.0
    wind_dir = np.array([np.cos(h), np.sin(h)])
    wc_h, wc_c = _table(env.wind_coefficients)
    cc_h, cc_c = _table(env.current_coefficients)
    u_cur = (_f(sim._u_cur(env.current_coefficients.height))
             if env.current is not None and env.current_coefficients is not None else np.zeros(3))
    rot = env.rotor
    if rot is not None:
        curve = rot.speeds is not None
        speeds = _f(rot.speeds) if curve else np.zeros(2)
        thrusts = _f(rot.thrusts) if curve else np.zeros(2)
        rotor = (_f(rot.hub), _f(rot.axis), speeds, thrusts,
                 np.array([1.0 if curve else 0.0, 0.0 if curve else float(rot.ct), float(rot.area),
                           float(rot.density)]))
    else:
        rotor = (np.zeros(3), np.array([1.0, 0.0, 0.0]), np.zeros(2), np.zeros(2), np.zeros(4))
    hull = env.hull_crossflow
    if hull is not None:
        u_hull = _f(sim._u_cur(-hull.depth)) if env.current is not None else np.zeros(3)
        hullx = (_f(hull.x), _f(hull.area), np.array([float(hull.density), float(hull._mode)]), u_hull)
    else:
        hullx = (np.zeros(0), np.zeros(0), np.zeros(2), np.zeros(3))
    return EnvArrays(flags, *waves, u_coef, u_hub, wind_dir, wc_h, wc_c, cc_h, cc_c, u_cur, *rotor, *hullx)


def _qs_args(m) -> tuple:
    """The arguments of :func:`moorsim.system.line_forces_kernel.system_line_forces` (shared arrays)."""
    if isinstance(m, QuasiStaticMooring):
        p = m.packed
        active = m._active()
    else:  # unused by a linear mooring: empty lines of the right types
        from types import SimpleNamespace

        e2, e1 = np.zeros((0, 3)), np.zeros(0)
        p = SimpleNamespace(fair=e2, anchor=e2.copy(), on_body=np.zeros(0, np.bool_), seg0=np.zeros(1, np.int64),
                            L=e1, w=e1, c=e1, jnt0=np.zeros(1, np.int64), P=e1, h_anchor=e1, cb=0.0,
                            guess=np.zeros((0, 2)), f_body=e2.copy(), f_anchor=e2.copy(), tension=e1.copy(),
                            p_fair=e2.copy(), status=np.zeros(0, np.int64))
        active = np.zeros(0, np.bool_)
    return (p.fair, p.anchor, p.on_body, active, p.seg0, p.L, p.w, p.c, p.jnt0, p.P, p.h_anchor, float(p.cb),
            float(DEFAULT_TOL), p.guess, p.f_body, p.f_anchor, p.tension, p.p_fair, p.status)


def _recorder_arrays(recorder, nl: int) -> tuple[tuple, np.ndarray]:
    if recorder is None:
        buf = {"time": np.empty(1), "motion": np.empty((1, 6)), "velocity": np.empty((1, 6)),
               "fairlead_force": np.empty((1, nl, 3)), "fairlead_moment": np.empty((1, nl, 3)),
               "tension": np.empty((1, nl)), "anchor_force": np.empty((1, nl, 3)),
               "anchor_uplift_deg": np.empty((1, nl)), "wave_elevation": np.empty(1), "wave_load": np.empty((1, 6)),
               "report_motion": np.empty((1, 6)), "constraint_load": np.empty((1, 6))}
        rp = np.zeros(0)
    else:
        buf = recorder.buf
        rp = np.zeros(0) if recorder.report_point is None else _f(recorder.report_point)
    names = ("time", "motion", "velocity", "fairlead_force", "fairlead_moment", "tension", "anchor_force",
             "anchor_uplift_deg", "wave_elevation", "wave_load", "report_motion", "constraint_load")
    return tuple(buf[k] for k in names), rp


# --------------------------------------------------------------------- driver
def run_compiled(sim, n_steps: int, x: np.ndarray, v: np.ndarray, a: np.ndarray, output_every: int, recorder,
                 progress: Callable[[float], None] | None) -> tuple[np.ndarray, np.ndarray]:
    """Steps ``0 .. n_steps - 1`` of ``sim`` (set up by its ``run``) in the compiled loop.

    Returns the final ``x, v`` (6,) each; updates ``sim.summary``, the mooring's outputs and
    breaks, and the radiation memory, as the Python loop does.
    """
    m = sim.mooring
    qs = isinstance(m, QuasiStaticMooring)
    dynamic = isinstance(m, DynamicMooring)
    kind = 1 if qs else 0
    body, rad, env = body_arrays(sim), radiation_arrays(sim.memory), env_arrays(sim)
    wk = new_work()
    x, v, a = _f(x).copy(), _f(v).copy(), _f(a).copy()
    a_prev = a.copy()
    qs_args = _qs_args(m)
    nl = len(m.names)
    dt = float(body.par[B_DT])
    if qs:
        p = m.packed
        lines_out = (p.f_body, p.p_fair, p.f_anchor, p.tension)
        lin = (np.zeros(6), np.zeros((6, 6)), np.zeros(6))
        k_brk = m.names.index(m.break_line) if m.break_line is not None and m.break_line not in m.exclude else -1
        brk = (k_brk, np.inf if m.break_time is None else float(m.break_time),
               np.inf if m.break_tension is None else float(m.break_tension), np.full(nl, np.nan))
    else:
        o = m.out
        lines_out = (_f(o.fairlead_force), _f(o.fairlead_position), _f(o.anchor_force), _f(o.tension))
        if dynamic:  # the kernels write the mooring's own output arrays
            assert all(a is b for a, b in zip(lines_out, (o.fairlead_force, o.fairlead_position, o.anchor_force,
                                                          o.tension)))
            line_models, line_states, dyn = _dynamic_args(m, dt)
            broken_t = np.full(nl, np.nan)
            for k, name in enumerate(m.sim_names):
                if name in m.broken_at:
                    broken_t[m.index[k]] = m.broken_at[name]
            fmis = np.array([float(m.mismatch), float(m.mismatch_time)])
        else:
            lin = (_f(m.F0), _f(m.K), _f(m.x0))
            brk = (-1, np.inf, np.inf, np.full(nl, np.nan))
    out, rp = _recorder_arrays(recorder, nl)
    every = int(output_every) if recorder is not None else n_steps + 1
    counters = np.zeros(7, np.int64)
    if recorder is not None:
        counters[C_SAMPLE] = recorder.k
    timer = ProgressTimer(progress)
    block = 500  # steps per call, adapted to about PROGRESS_EVERY / 2 s of wall time
    newton0 = int(counters[C_NEWTON])
    while counters[C_STEP] < n_steps:
        n1 = min(n_steps, int(counters[C_STEP]) + block)
        n_start = int(counters[C_STEP])
        t_call = time.perf_counter()
        if dynamic:
            status = advance_dynamic(body, rad, env, wk, x, v, a, a_prev, line_models, line_states, dyn, sim.iters,
                                     float(m.tol), bool(m.snapshot), qs_args, n1, every, out, lines_out,
                                     rp, broken_t, counters, fmis)
        else:
            status = advance_rigid(body, rad, env, wk, x, v, a, a_prev, kind, lin, qs_args, brk, n1, every, out,
                                   lines_out, rp, counters)
        took = time.perf_counter() - t_call
        done = int(counters[C_STEP]) - n_start
        if status == S_OK and done > 0 and took > 0:
            block = int(min(200_000, max(50, done * 0.5 * PROGRESS_EVERY / took)))
        if status == S_CHUNK:
            recorder.k = int(counters[C_SAMPLE])
            recorder.flush()
            counters[C_SAMPLE] = 0
        elif status == S_NONFINITE:
            t1 = (int(counters[C_STEP]) + 1) * dt
            raise InstabilityError(f"coupled time domain: the body's {DOF_NAMES[int(counters[C_FAILED])]} became "
                                   f"non-finite at t = {t1:.6g} s (dt = {dt:.4g} s); reduce dt or check the loads")
        elif status == S_LINE_UNSTABLE and dynamic:
            _sync_dynamic(m, broken_t, counters, fmis)
            k = int(counters[C_FAILED])
            try:  # the error of the Python loop (DynamicMooring._step_lines), from the failed line's state
                _raise_status(m.states[k], m.sim_names[k], dt / m.substeps(dt), m.scheme,
                              float(m.models[k].par[P_VMAX]))
            except InstabilityError as exc:
                raise InstabilityError(f"coupled time domain: {exc}") from None
            raise RuntimeError(f"compiled coupled loop: line {m.sim_names[k]!r} failed without a status")
        elif status == S_LINE_FAILED and not dynamic:
            _python_step(sim, m, qs_args, brk, x, v, a, a_prev, int(counters[C_STEP]), every, recorder, counters)
        elif status != S_OK:
            raise RuntimeError(f"compiled coupled loop: unexpected status {status}")
        timer(float(counters[C_STEP]) * dt)
    if dynamic:
        _sync_dynamic(m, broken_t, counters, fmis)
    sim.constraint_load = wk.fc.copy()
    s = sim.summary
    s.steps += int(counters[C_STEP])
    s.newton_iterations += int(counters[C_NEWTON]) - newton0
    s.unconverged_steps += int(counters[C_UNCONV])
    s.line_solve_offset = max(s.line_solve_offset, float(wk.q_off[0]))
    if recorder is not None:
        recorder.k = int(counters[C_SAMPLE])
    if qs:
        _sync_quasi_static(m, qs_args, brk)
        o, p = m.out, m.packed
        o.fairlead_force[:] = p.f_body
        o.anchor_force[:] = p.f_anchor
        o.tension[:] = p.tension
        o.fairlead_position[:] = p.p_fair
        m._at = None
    return x, v


def _dynamic_args(m: DynamicMooring, dt: float) -> tuple:
    """``models, states, dyn`` of :func:`.compiled_loop.advance_dynamic` for ``m``: the line models,
    states and snapshot buffers as numba typed lists of the Python objects themselves (the lines
    advance in place; :func:`.mooring_kernels.typed_list`), ``m._x_driven`` and ``m._F_line``
    themselves (updated in place)."""
    models, states, snaps = typed_list(m.models), typed_list(m.states), typed_list(m._snap)
    for arr in (m._x_driven, m._F_line):
        assert arr.dtype == np.float64 and arr.flags.c_contiguous and arr.shape == (6,)
    nls = len(m.models)
    on_body = np.ascontiguousarray(m.body_mask[:, 0], np.bool_)
    dyn = (_f(m.rb_all), on_body, np.ascontiguousarray(m.index, np.int64), int(m.substeps(dt)), int(m.code),
           float(m.rho_inf), _f(m.K), m._x_driven, m._F_line, np.zeros((nls, 3)), np.zeros((nls, 3)),
           np.zeros((nls, 3)), np.zeros((nls, 3)), snaps)
    return models, states, dyn


def _sync_dynamic(m: DynamicMooring, broken_t: np.ndarray, counters: np.ndarray, fmis: np.ndarray) -> None:
    """The compiled loop's bookkeeping back into ``m``: re-steps, largest mismatch, line breaks
    (the line states, outputs, driven pose and line force are ``m``'s own arrays)."""
    m.resteps += int(counters[C_RESTEPS])
    m.unresolved += int(counters[C_UNRESOLVED])
    counters[C_RESTEPS] = counters[C_UNRESOLVED] = 0
    m.mismatch, m.mismatch_time = float(fmis[0]), float(fmis[1])
    for k, name in enumerate(m.sim_names):
        j = m.index[k]
        if np.isfinite(broken_t[j]) and name not in m.broken_at:
            m.broken_at[name] = float(broken_t[j])


def _sync_quasi_static(m: QuasiStaticMooring, qs_args: tuple, brk: tuple) -> None:
    """The compiled loop's line states back into ``m``: lines broken (``exclude``, ``broken_at``)."""
    active, broken_t = qs_args[3], brk[3]
    for k, name in enumerate(m.names):
        if not active[k]:
            m.exclude.add(name)
        if np.isfinite(broken_t[k]) and name not in m.broken_at:
            m.broken_at[name] = float(broken_t[k])


def _python_step(sim, m, qs_args, brk, x, v, a, a_prev, n: int, every: int, recorder, counters) -> None:
    """Step ``n`` in Python (a catenary the compiled solve could not do); state arrays updated in place."""
    LOG.debug("coupled time domain: step %d in Python (a catenary the compiled solve did not converge)", n)
    if isinstance(m, QuasiStaticMooring):
        _sync_quasi_static(m, qs_args, brk)
        m._at = None
    x1, v1, a1, _ = sim._step(n, x.copy(), v.copy(), a.copy(), a_prev.copy())
    a_prev[:] = a
    x[:], v[:], a[:] = x1, v1, a1
    counters[C_STEP] = n + 1
    sim.summary.steps -= 1  # counted again with the compiled steps
    if isinstance(m, QuasiStaticMooring):
        p = m.packed
        p.f_body[:], p.f_anchor[:] = m.out.fairlead_force, m.out.anchor_force
        p.tension[:], p.p_fair[:] = m.out.tension, m.out.fairlead_position
        qs_args[3][:] = m._active()
        for k, name in enumerate(m.names):
            if name in m.broken_at:
                brk[3][k] = m.broken_at[name]
    if recorder is not None and (n + 1) % every == 0:
        recorder.k = int(counters[C_SAMPLE])
        recorder.add((n + 1) * sim.dt, x, v, m.out, sim._wave_now, sim.constraint_load)
        counters[C_SAMPLE] = recorder.k
