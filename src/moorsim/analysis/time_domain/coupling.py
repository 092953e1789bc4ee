"""The coupled time loop: floater (Cummins' equation) and mooring advanced together.

Per step ``t -> t + dt`` (Newmark average acceleration for the body):

1. *Predict* the body's end-of-step acceleration (``2 a_n - a_{n-1}``) and hence pose
   ``x_p``; evaluate the wave loads at the predicted yaw (body axes, rotated to
   global); step the dynamic lines once with the fairlead carried from its
   exact state at ``t`` to the predicted position at ``t + dt``
   (:mod:`.mooring`).
2. *Correct*: Newton iterations on ``a_{n+1}`` of the full nonlinear balance

       M_g a + mu(v) + B v + B_q |v| v + B_wd v = F_wave + F_wind + F_current + F_thrust
                                                + F_hydrostatic(x) + F_external + F_mooring(x, v)

   with the iteration matrix ``M_g + dt/2 D + dt^2/4 K`` (``D``: linear and
   instantaneous memory damping, ``K``: hydrostatic + mooring stiffness).
   Dynamic lines contribute ``F_line - K_moor (x - x_p)``: their force at the
   predicted motion, corrected to first order for the final one.
3. With ``coupling_iterations > 1``, if a fairlead ended more than
   ``coupling_tol`` from where its line was driven, the lines are stepped
   again from the start of the step towards the corrected motion and the body
   corrected again (a fixed-point iteration with Aitken's dynamic relaxation,
   :func:`.mooring_kernels.relaxed_pose`, whose converged state has line
   force and body motion consistent within the step).  The largest mismatch
   of a run is reported (``fairlead_mismatch``).

The DOFs not in ``free_dofs`` are held at their starting value: both solves (the initial
acceleration and the Newton correction) take the free rows and columns only
(:mod:`.constraints`), and the fixed rows give the constraint load.

Environmental loads are multiplied by a half-cosine ramp over ``ramp`` s.
A non-finite state raises :class:`moorsim.errors.InstabilityError` naming the
DOF and the time.
"""
from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field
from typing import Callable, Sequence

import numpy as np

from moorsim.conventions import DOF_NAMES
from moorsim.environment.current import Current
from moorsim.environment.wind import Wind
from moorsim.errors import InstabilityError

from .constraints import free_index, reaction, solve_free
from .floater import Floater, angular_velocity
from .hull_crossflow import HullCrossflow
from .loads import FlowCoefficients, RotorThrust, WaveLoads, body_to_global6, ramp_factor
from .mooring import QuasiStaticMooring
from .newton_settings import MAX_NEWTON, NEWTON_TOL
from .outputs import Recorder

LOG = logging.getLogger(__name__)



@dataclass
class Environment:
    """Time-domain environment of one run (one seed): waves, wind, current, rotor.

    Attributes
    ----------
    wave_loads : WaveLoads or None
    wind : Wind or None
        With ``wind_coefficients`` and/or ``rotor``.
    wind_seed : int
    wind_coefficients : FlowCoefficients or None
    current : Current or None
    current_coefficients : FlowCoefficients or None
    rotor : RotorThrust or None
    elevation : callable or None
        ``t (n,) -> eta (n,)`` (m) for the output.
    hull_crossflow : HullCrossflow or None
        Viscous cross-flow sway-yaw loads of the hull with the yaw rate (:mod:`.hull_crossflow`),
        in the ramped current (or still water); not ramped itself, so that the damping acts from
        the start.
    """

    wave_loads: WaveLoads | None = None
    wind: Wind | None = None
    wind_seed: int = 0
    wind_coefficients: FlowCoefficients | None = None
    current: Current | None = None
    current_coefficients: FlowCoefficients | None = None
    rotor: RotorThrust | None = None
    elevation: Callable[[np.ndarray], np.ndarray] | None = None
    wave_drift_damping: bool = True
    hull_crossflow: HullCrossflow | None = None


@dataclass
class RunSummary:
    """What a coupled run reports besides its time series."""

    steps: int = 0
    newton_iterations: int = 0
    line_resteps: int = 0
    #: steps whose body Newton iteration stopped at its iteration limit without meeting the tolerance
    unconverged_steps: int = 0
    fairlead_mismatch: float = 0.0
    #: when the largest fairlead mismatch was (s; NaN if none)
    fairlead_mismatch_time: float = math.nan
    #: steps that ended with a fairlead mismatch above ``coupling_tol``
    coupling_unresolved_steps: int = 0
    #: largest |x1 - x_p| (m, rad) between a step's end pose and the pose its quasi-static lines were
    #: solved at (``line_solves = "step"``; 0 when they are solved at every iterate)
    line_solve_offset: float = 0.0
    #: which loop stepped the run: "compiled", or "python: <why the compiled loop did not>"
    loop: str = ""
    broken: dict[str, float] = field(default_factory=dict)


class CoupledSimulation:
    """Floater + mooring + environment, advanced with a fixed step ``dt`` (s).

    Parameters
    ----------
    floater : Floater
    mooring : QuasiStaticMooring, LinearMooring or DynamicMooring
    hydrostatics : callable
        ``x (6,) -> (6,)`` weight + buoyancy + restoring load (N, N m), global axes.
    hydrostatic_stiffness : callable
        ``x -> (6, 6)`` for the iteration matrix.
    external_load : (6,)
        Constant load (N, N m), global axes (e.g. the case's mean load).
    environment : Environment
    dt, ramp : float
        Step and ramp duration (s).
    radiation : {"state-space", "convolution", "none"}
    follow_heading : bool
        Loads and hydrodynamic matrices at the current yaw.
    coupling_iterations : int
    compiled : bool
        Use the compiled loop (:mod:`.compiled_run`) where it covers the run (default); the
        environment variable ``MOORSIM_TD_LOOP=python`` forces the Python loop everywhere.
    free_dofs : sequence of int or None
        Indices (0..5, surge..yaw) of the DOFs that move; the others keep their starting value
        (:mod:`.constraints`). ``None``: all six.
    line_solves : {"step", "iteration"}
        Quasi-static lines solved once a step at the predicted pose, the Newton iteration
        correcting their load with the mooring stiffness (``step``), or at every iterate
        (``iteration``); see ``analyses.time_domain.line_solves``.
    """

    def __init__(self, floater: Floater, mooring, hydrostatics: Callable[[np.ndarray], np.ndarray],
                 hydrostatic_stiffness: Callable[[np.ndarray], np.ndarray], external_load: np.ndarray,
                 environment: Environment, *, dt: float, ramp: float = 0.0, radiation: str = "state-space",
                 follow_heading: bool = True, coupling_iterations: int = 1, compiled: bool = True,
                 free_dofs: Sequence[int] | None = None, line_solves: str = "step") -> None:
        self.floater = floater
        self.mooring = mooring
        self.hs = hydrostatics
        self.hs_K = hydrostatic_stiffness
        self.ext = np.asarray(external_load, dtype=float).reshape(6)
        self.env = environment
        self.dt = float(dt)
        self.ramp = float(ramp)
        self.memory = floater.memory(radiation, self.dt)
        self.follow = follow_heading
        self.iters = int(coupling_iterations)
        if line_solves not in ("step", "iteration"):
            raise ValueError(f"line_solves = {line_solves!r}: expected 'step' or 'iteration'")
        self.line_solves = line_solves
        #: quasi-static lines solved once a step (their load then corrected with the stiffness)
        self.solve_per_step = line_solves == "step" and isinstance(mooring, QuasiStaticMooring)
        if self.solve_per_step:
            mooring.solve_at_commit = False  # the step's one solve is the record
        self.M_b = floater.mass + floater.added_mass_inf
        self.summary = RunSummary()
        #: run the steps in the compiled loop when it covers the models (False: always the Python loop)
        self.compiled = bool(compiled)
        #: sorted indices of the DOFs that move (the others are held)
        self.free = free_index(free_dofs)
        #: load (6,) the constraint of the fixed DOFs applies to the body at the last step (N, N m)
        self.constraint_load = np.zeros(6)

    # ---------------------------------------------------------------- loads
    def _wind_series(self, n_steps: int) -> tuple[np.ndarray | None, np.ndarray | None]:
        env = self.env
        if env.wind is None:
            return None, None
        t = np.arange(n_steps + 1) * self.dt
        zc = env.wind_coefficients.height if env.wind_coefficients is not None else 10.0
        u_coef = env.wind.speed_series(t, zc, seed=env.wind_seed) if env.wind_coefficients is not None else None
        u_hub = None
        if env.rotor is not None:
            u_hub = env.wind.speed_series(t, max(float(env.rotor.hub[2]), 1.0), seed=env.wind_seed)
        return u_coef, u_hub

    def _flow_loads(self, n: int, x: np.ndarray, v: np.ndarray, psi: float) -> np.ndarray:
        env = self.env
        F = np.zeros(6)
        if env.wind is not None:
            e = np.array([math.cos(env.wind.heading), math.sin(env.wind.heading), 0.0])
            if env.wind_coefficients is not None:
                F += env.wind_coefficients.load(self._u_coef[n] * e, v[:3], psi)
            if env.rotor is not None:
                F += env.rotor.load(float(self._u_hub[n]), env.wind.heading, x, v, angular_velocity(x[3:], v[3:]))
        if env.current is not None and env.current_coefficients is not None:
            z = env.current_coefficients.height
            F += env.current_coefficients.load(self._u_cur(z), v[:3], psi)
        return F

    def _hull_load(self, r: float, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Cross-flow hull load (6,) global axes, in the current ramped by ``r`` (still water without one)."""
        hull = self.env.hull_crossflow
        u = (r * self._u_cur(-hull.depth) if self.env.current is not None and r > 0.0 else np.zeros(3))
        return hull.load(u, x, v)

    def _u_cur(self, z: float) -> np.ndarray:
        return np.asarray(self.env.current.velocity(np.array([min(float(z), 0.0)])), float).reshape(-1, 3)[0]

    # ----------------------------------------------------------------- run
    def run(self, duration: float, x0: np.ndarray, v0: np.ndarray | None = None, *, output_every: int = 1,
            recorder: Recorder | None = None, progress: Callable[[float], None] | None = None) -> np.ndarray:
        """Advance from ``t = 0`` to ``duration`` (s); returns the final state ``[x, v]`` (12,).

        Samples every ``output_every`` steps go to ``recorder`` (if given). The steps run in the
        compiled loop (:mod:`.compiled_run`) when it covers the run's models, else in the Python
        loop below (the log says which, and why); both compute the same step.
        ``progress(t)`` is called from a timer (about twice a second), not every step.
        """
        dt = self.dt
        n_steps = int(round(duration / dt))
        self._u_coef, self._u_hub = self._wind_series(n_steps)
        x = np.asarray(x0, dtype=float).copy()
        v = np.zeros(6) if v0 is None else np.asarray(v0, dtype=float).copy()
        fixed = np.setdiff1d(np.arange(6), self.free)
        v[fixed] = 0.0  # the held DOFs do not move, whatever v0 says
        psi0 = float(x[5])
        env = self.env
        self._psi0 = psi0
        self._B_wd_b = (env.wave_loads.drift_damping(psi0) if env.wave_loads is not None and env.wave_drift_damping
                        else np.zeros((6, 6)))
        fl = self.floater
        T = body_to_global6(psi0)
        self.memory.reset(T.T @ v)
        # initial acceleration from the balance at rest
        M_g = T @ self.M_b @ T.T
        F0 = self.hs(x) + self.ext + self.mooring.load(x, v)
        R0 = F0 - T @ (fl.linear_damping @ (T.T @ v))
        a = solve_free(M_g, R0, self.free)
        self.constraint_load = reaction(R0, M_g, a, self.free)
        self._Kmoor = self.mooring.stiffness()
        self._wave_now = np.zeros(6)
        if recorder is not None:
            self.mooring.commit(0.0, x, v)
            recorder.add(0.0, x, v, self.mooring.out, self._wave_now, self.constraint_load)
        from .compiled_run import ProgressTimer, run_compiled, unsupported

        why = unsupported(self, exact_type=type(self) is CoupledSimulation)
        if why is None:
            LOG.debug("coupled time domain: compiled loop (%d steps)", n_steps)
            self.summary.loop = "compiled"
            x, v = run_compiled(self, n_steps, x, v, a, output_every, recorder, progress)
        else:
            LOG.info("coupled time domain: Python loop (%d steps): %s", n_steps, why)
            self.summary.loop = f"python: {why}"
            timer = ProgressTimer(progress)
            a_prev = a
            for n in range(n_steps):
                x, v, a, a_prev = self._step(n, x, v, a, a_prev)
                t1 = (n + 1) * dt
                if recorder is not None and (n + 1) % output_every == 0:
                    recorder.add(t1, x, v, self.mooring.out, self._wave_now, self.constraint_load)
                if (n + 1) % 64 == 0:
                    timer(t1)
        if progress is not None and n_steps > 0:
            progress(n_steps * dt)  # the end, whatever the timer said
        self.summary.broken = dict(self.mooring.broken_at)
        self.summary.fairlead_mismatch = float(getattr(self.mooring, "mismatch", 0.0))
        self.summary.fairlead_mismatch_time = float(getattr(self.mooring, "mismatch_time", math.nan))
        self.summary.coupling_unresolved_steps = int(getattr(self.mooring, "unresolved", 0))
        self.summary.line_resteps = int(getattr(self.mooring, "resteps", 0))
        if recorder is not None:
            recorder.flush()
        return np.concatenate((x, v))

    def _step(self, n: int, x: np.ndarray, v: np.ndarray, a: np.ndarray, a_prev: np.ndarray
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Step ``n`` (from ``t = n dt``) in Python (the scheme of the module docstring); returns
        ``x, v, a`` at its end and ``a`` at its start (the next step's ``a_prev``)."""
        dt = self.dt
        env = self.env
        fl = self.floater
        B_wd_b, Kmoor, psi0 = self._B_wd_b, self._Kmoor, self._psi0
        t = n * dt
        t1 = (n + 1) * dt
        r = ramp_factor(t1, self.ramp)
        # predictor: linear extrapolation of the acceleration (second order in dt)
        a_p = 2.0 * a - a_prev if n > 0 else a
        x_p = x + dt * v + 0.25 * dt * dt * (a + a_p)
        v_p = v + 0.5 * dt * (a + a_p)
        psi = float(x_p[5]) if self.follow else psi0
        T = body_to_global6(psi)
        M_g = T @ self.M_b @ T.T
        if env.wave_loads is not None:
            f1, f2 = env.wave_loads.body_loads(t1, psi)
            self._wave_now = r * (T @ (f1 + f2))
        wave_now = self._wave_now
        D_b = fl.linear_damping + self.memory.instant + B_wd_b
        K_it = self.hs_K(x_p) + Kmoor
        mem_exp = self.memory.explicit_part()
        self.mooring.predict(t, dt, x, v, x_p, v_p)
        a1 = a_p.copy()
        for outer in range(self.iters):
            for it in range(MAX_NEWTON):
                x1 = x + dt * v + 0.25 * dt * dt * (a + a1)
                v1 = v + 0.5 * dt * (a + a1)
                vb = T.T @ v1
                mu = T @ (mem_exp + self.memory.instant @ vb)
                damp = T @ (fl.linear_damping @ vb + fl.quadratic_damping * np.abs(vb) * vb + B_wd_b @ vb)
                if not self.solve_per_step:
                    F_moor = self.mooring.load(x1, v1)
                elif it == 0 and outer == 0:  # x1 is the predicted pose here
                    x_solved = x1.copy()
                    F_solved = self.mooring.load(x1, v1)
                    F_moor = F_solved
                else:
                    F_moor = F_solved - Kmoor @ (x1 - x_solved)
                F = (wave_now + self.hs(x1) + self.ext + F_moor - mu - damp)
                if r > 0.0 and (env.wind is not None or env.current is not None):
                    F += r * self._flow_loads(n + 1, x1, v1, psi)
                if env.hull_crossflow is not None:
                    F += self._hull_load(r, x1, v1)
                R = F - M_g @ a1
                Dq = T @ (D_b + np.diag(2.0 * fl.quadratic_damping * np.abs(vb))) @ T.T
                S = M_g + 0.5 * dt * Dq + 0.25 * dt * dt * K_it
                da = solve_free(S, R, self.free)
                a1 = a1 + da
                self.summary.newton_iterations += 1
                if np.max(np.abs(da)) <= NEWTON_TOL * (1.0 + np.max(np.abs(a1))) or not np.all(np.isfinite(da)):
                    break
            else:  # the iteration limit, not the tolerance, ended it: counted (the verdict flags it)
                self.summary.unconverged_steps += 1
            x1 = x + dt * v + 0.25 * dt * dt * (a + a1)
            v1 = v + 0.5 * dt * (a + a1)
            self.constraint_load = reaction(R, S, da, self.free)
            if outer == self.iters - 1:
                break
            if self.mooring.resync(t, dt, x, v, x1, v1) <= getattr(self.mooring, "tol", np.inf):
                break
        if not (np.all(np.isfinite(x1)) and np.all(np.isfinite(v1)) and np.all(np.isfinite(a1))):
            bad = int(np.flatnonzero(~np.isfinite(np.concatenate((x1, v1, a1))))[0] % 6)
            raise InstabilityError(f"coupled time domain: the body's {DOF_NAMES[bad]} became non-finite at "
                                   f"t = {t1:.6g} s (dt = {dt:.4g} s); reduce dt or check the loads")
        if self.solve_per_step:
            self.summary.line_solve_offset = max(self.summary.line_solve_offset,
                                                 float(np.max(np.abs(x1 - x_solved))))
        self.memory.commit(T.T @ v1)
        self.mooring.commit(t1, x1, v1)
        self.summary.steps += 1
        return x1, v1, a1, a
