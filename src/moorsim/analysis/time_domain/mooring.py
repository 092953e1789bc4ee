"""The mooring as the coupled time loop sees it: dynamic, quasi-static or linear lines.

Every model gives the mooring load (6,) on the body at the end of a step
(force and moment about the reference point, global axes) and per-line
outputs.  The coupling (see :mod:`.coupling`) calls, per body step:

1. :meth:`predict` with the body's *predicted* end-of-step pose: dynamic lines
   are stepped with :func:`moorsim.lines.integrators.step_kernel`, the
   fairlead moving with the constant acceleration that carries it from its
   exact position and velocity at ``t`` to the predicted position at
   ``t + dt``.  (With Newmark's average-acceleration rule that path ends at the
   body's velocity too, for a translating body.)
2. :meth:`load` at the corrected pose, inside the body's Newton iterations:
   dynamic lines answer ``F_line - K (x - x_pred)`` with the catenary
   stiffness ``K`` of the mean position, i.e. the line force corrected to
   first order for the difference between the predicted and the final
   motion; quasi-static lines solve their catenaries at ``x``.
3. :meth:`resync` (when ``coupling_iterations > 1``): if the fairleads moved
   more than ``tol`` from where the lines were driven, the lines are put back
   to the start of the step and stepped again, driven towards the corrected
   motion with Aitken's relaxation (:func:`.mooring_kernels.relaxed_pose`),
   every sub-step at the first pass's finest level
   (:func:`.mooring_kernels.force_substeps`).
4. :meth:`commit`: accept the step (line breaks of quasi-static lines are
   detected here).
"""
from __future__ import annotations

import logging
import math

import numpy as np

from moorsim.conventions import rotation_matrix
from moorsim.errors import CaseError, ConvergenceError, InstabilityError
from moorsim.lines.integrators import (I_BROKEN, I_TBROKE, SCHEMES, new_snapshot_buffer, restore_state,
                                       snapshot_state, step_kernel)
from moorsim.lines.galpha_newton import C_FINEST, C_FORCE
from moorsim.lines.line_dynamics import _raise_status, initial_state
from moorsim.lines.lumped_mass import P_TBREAK, P_TENSBREAK, P_VMAX, LineModel
from moorsim.lines.catenary import DEFAULT_TOL
from moorsim.system.line_forces_kernel import PackedLines
from moorsim.system.mooring_system import MooringSystem

from .floater import angular_velocity
from .mooring_kernels import relaxed_pose

LOG = logging.getLogger(__name__)


def _moment(points: np.ndarray, forces: np.ndarray, ref: np.ndarray) -> np.ndarray:
    return np.cross(points - ref[None, :], forces)


class LineOutputs:
    """Per-line quantities at one instant (arrays over the lines, SI)."""

    def __init__(self, n: int) -> None:
        self.fairlead_force = np.zeros((n, 3))  # force of the line on the body (N, global)
        self.fairlead_position = np.zeros((n, 3))
        self.anchor_force = np.zeros((n, 3))  # force of the line on the anchor (N)
        self.tension = np.zeros(n)  # axial tension at the fairlead (N)


class QuasiStaticMooring:
    """Catenary lines solved at the current pose, all lines in one kernel call
    (:class:`moorsim.system.line_forces_kernel.PackedLines`)."""

    kind = "quasi-static"

    def __init__(self, system: MooringSystem, x_ref: np.ndarray, exclude: tuple[str, ...] = (),
                 break_line: str | None = None, break_time: float | None = None,
                 break_tension: float | None = None) -> None:
        self.system = system
        self.names = [ln.name for ln in system.lines]
        self.exclude = set(exclude)
        self.break_line, self.break_time, self.break_tension = break_line, break_time, break_tension
        self.broken_at: dict[str, float] = {}
        self.K = system.mooring_stiffness(x_ref, tuple(self.exclude))
        self.out = LineOutputs(len(self.names))
        self.packed = PackedLines(system)
        self._at: np.ndarray | None = None  # pose of the last solve
        #: solve again at the step's end pose when the last solve was elsewhere (False when the
        #: coupled step solves once, at its predicted pose, and corrects with the stiffness)
        self.solve_at_commit = True

    def stiffness(self) -> np.ndarray:
        return self.K

    def predict(self, t: float, dt: float, x0, v0, x1p, v1p) -> None:
        return None

    def _active(self) -> np.ndarray:
        return np.array([n not in self.exclude for n in self.names], dtype=np.bool_)

    def load(self, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        p = self.packed
        F = p.solve(x, self._active(), DEFAULT_TOL)
        if np.any(p.status != 0):
            # a line the warm-started kernel could not solve: the checked path (its own starts
            # and fall-backs) solves it, or raises the error that names the line and the pose
            x = np.asarray(x, float)
            F = np.zeros(6)
            for s in self.system.solve_lines(x, tuple(self.exclude), full=False):
                k = self.names.index(s.name)
                p.f_body[k], p.f_anchor[k], p.tension[k] = s.force_on_body, s.anchor_force, s.fairlead_tension
                p.p_fair[k] = s.fairlead_global
                if self.system.lines[k].on_body:
                    F[:3] += s.force_on_body
                    F[3:] += np.cross(s.fairlead_global - x[:3], s.force_on_body)
        self._at = np.array(x, dtype=float)
        return F.copy()

    def resync(self, t, dt, x0, v0, x1, v1) -> float:
        return 0.0

    def commit(self, t1: float, x1: np.ndarray, v1: np.ndarray) -> None:
        if self._at is None or (self.solve_at_commit and not np.array_equal(self._at, x1)):
            self.load(x1, v1)
        o, p = self.out, self.packed
        o.fairlead_force[:] = p.f_body
        o.anchor_force[:] = p.f_anchor
        o.tension[:] = p.tension
        o.fairlead_position[:] = p.p_fair
        b = self.break_line
        if b is not None and b not in self.exclude:
            k = self.names.index(b)
            if ((self.break_time is not None and t1 >= self.break_time - 1e-9)
                    or (self.break_tension is not None and o.tension[k] > self.break_tension)):
                self.exclude.add(b)
                self.broken_at[b] = t1
                self._at = None


class LinearMooring:
    """``F = F0 - K (x - x0)``: the mooring stiffness at the mean position (a check model)."""

    kind = "linear"

    def __init__(self, system: MooringSystem, x_ref: np.ndarray, exclude: tuple[str, ...] = ()) -> None:
        self.system = system
        self.names = [ln.name for ln in system.lines]
        self.x0 = np.asarray(x_ref, float).copy()
        self.F0 = system.mooring_load(self.x0, exclude)
        self.K = system.mooring_stiffness(self.x0, exclude)
        self.out = LineOutputs(len(self.names))
        self.broken_at: dict[str, float] = {}
        qs = QuasiStaticMooring(system, self.x0, exclude)
        qs.commit(0.0, self.x0, np.zeros(6))
        self.out = qs.out  # line outputs frozen at the mean position

    @classmethod
    def from_matrices(cls, K: np.ndarray, F0: np.ndarray | None = None, x0: np.ndarray | None = None) -> "LinearMooring":
        """A linear spring ``F = F0 - K (x - x0)`` without lines (checks, simple models)."""
        self = cls.__new__(cls)
        self.system = None
        self.names = []
        self.x0 = np.zeros(6) if x0 is None else np.asarray(x0, float).copy()
        self.F0 = np.zeros(6) if F0 is None else np.asarray(F0, float).copy()
        self.K = np.asarray(K, float).reshape(6, 6)
        self.out = LineOutputs(0)
        self.broken_at = {}
        return self

    def stiffness(self) -> np.ndarray:
        return self.K

    def predict(self, *args) -> None:
        return None

    def load(self, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        return self.F0 - self.K @ (np.asarray(x, float) - self.x0)

    def resync(self, *args) -> float:
        return 0.0

    def commit(self, *args) -> None:
        return None


def _start_state(model: LineModel, current, name: str):
    """The line in the static equilibrium of its discrete model, or, if that solve fails, in its
    catenary shape (a small start-up transient instead of an abort)."""
    try:
        return initial_state(model, equilibrate=True, current=current, line_name=name)
    except ConvergenceError as exc:
        LOG.warning("line %r starts from its catenary shape: %s", name, exc)
        return initial_state(model, equilibrate=False, current=current, line_name=name)




class DynamicMooring:
    """Lumped-mass lines stepped with the body (see the module docstring for the scheme).

    Parameters
    ----------
    system : MooringSystem
        Statics model (fairleads in body coordinates, stiffness for the correction).
    models : dict
        Line name -> :class:`LineModel` (lines absent here are not simulated).
    x_ref : (6,)
        Pose at which the lines were built and the correction stiffness is taken.
    scheme : {"implicit", "rk4", "rk2"}
    line_dt : float or None
        Sub-step of the explicit schemes (s).
    """

    kind = "dynamic"

    def __init__(self, system: MooringSystem, models: dict[str, LineModel], x_ref: np.ndarray, *,
                 scheme: str = "implicit", line_dt: float | None = None, rho_inf: float = 0.8,
                 tol: float = 1e-4, break_line: str | None = None, break_time: float | None = None,
                 break_tension: float | None = None, current: np.ndarray | None = None,
                 snapshot: bool = True) -> None:
        self.system = system
        self.snapshot = snapshot  # keep the start-of-step state (needed to re-step the lines)
        self.names = [ln.name for ln in system.lines]
        self.index = [self.names.index(n) for n in models]
        self.models = []
        for name, m in models.items():
            if name == break_line:
                par = m.par.copy()
                par[P_TBREAK] = np.inf if break_time is None else float(break_time)
                par[P_TENSBREAK] = np.inf if break_tension is None else float(break_tension)
                m = m._replace(par=par)
            self.models.append(m)
        self.sim_names = list(models)
        self.states = [_start_state(m, current, n) for n, m in zip(self.sim_names, self.models)]
        self.rb_all = np.array([system.lines[k].fairlead for k in self.index], dtype=float).reshape(-1, 3)
        self.body_mask = np.array([[system.lines[k].on_body] for k in self.index], dtype=bool).reshape(-1, 1)
        self.code = SCHEMES["generalized-alpha" if scheme == "implicit" else scheme]
        self.scheme = scheme
        self.line_dt = line_dt
        self.rho_inf = rho_inf
        self.tol = tol
        exclude = tuple(n for n in self.names if n not in models)
        self.K = system.mooring_stiffness(np.asarray(x_ref, float), exclude)
        self.out = LineOutputs(len(self.names))
        self.broken_at: dict[str, float] = {}
        # start-of-step line states, every field a re-step needs (solver memory included)
        self._snap = [new_snapshot_buffer(st) for st in self.states]
        self._x_driven = np.asarray(x_ref, float).copy()
        self._F_line = np.zeros(6)
        self.mismatch = 0.0
        self.mismatch_time = math.nan  # when the largest mismatch was (s)
        self.unresolved = 0  # steps that ended with the mismatch above tol
        self.resteps = 0
        self._on_body = np.ascontiguousarray(self.body_mask[:, 0])
        self._r_prev = np.zeros((self.rb_all.shape[0], 3))
        self._P_work = (np.empty_like(self._r_prev), np.empty_like(self._r_prev))  # relaxed_pose's
        self._pass, self._omega = 0, 1.0
        # the initial line forces (lines in their lumped-mass equilibrium)
        self._F_line = self._collect(np.asarray(x_ref, float), initial=True)

    def stiffness(self) -> np.ndarray:
        return self.K

    def _fairleads(self, x: np.ndarray, v: np.ndarray | None = None):
        """Positions (and velocities) (nl, 3) of all simulated fairleads with the body at ``x``."""
        R = rotation_matrix(x[3], x[4], x[5])
        r = self.rb_all @ R.T
        p = np.where(self.body_mask, x[:3] + r, self.rb_all)
        if v is None:
            return p, None
        w = angular_velocity(x[3:], v[3:])
        wr = np.empty_like(r)
        wr[:, 0] = w[1] * r[:, 2] - w[2] * r[:, 1]
        wr[:, 1] = w[2] * r[:, 0] - w[0] * r[:, 2]
        wr[:, 2] = w[0] * r[:, 1] - w[1] * r[:, 0]
        pd = np.where(self.body_mask, v[:3] + wr, 0.0)
        return p, pd

    def _save(self) -> None:
        for st, snap in zip(self.states, self._snap):
            snapshot_state(st, snap)

    def _restore(self) -> None:
        for st, snap in zip(self.states, self._snap):
            restore_state(st, snap)

    def substeps(self, dt: float) -> int:
        """Line steps per body step ``dt`` (s): 1 for the implicit scheme or without ``line_dt``."""
        if self.code == SCHEMES["generalized-alpha"] or self.line_dt is None or self.line_dt >= dt:
            return 1
        return int(math.ceil(dt / self.line_dt - 1e-9))

    def _step_lines(self, t: float, dt: float, x0, v0, x1) -> None:
        P0, PD0 = self._fairleads(x0, v0)
        # Each step starts where the lines' fairlead nodes are (where the previous step drove
        # them, the predicted pose), not at the corrected body pose: the staggered coupling's
        # predictor error (~1e-4 m) would otherwise make the fairlead node jump at every step,
        # and on a 1 m top element of stiff chain that jump alone is a tension spike of
        # hundreds of kN. The load correction -K (x - x_driven) of `load` accounts for the lag.
        for k, st in enumerate(self.states):
            if st.info[I_BROKEN] == 0.0:
                P0[k] = st.r[-1]
        P1, _ = self._fairleads(x1)
        FA = np.ascontiguousarray(2.0 * (P1 - P0 - PD0 * dt) / (dt * dt))
        nsub = self.substeps(dt)
        h = dt / nsub
        for k, (m, st) in enumerate(zip(self.models, self.states)):
            p0, pd0, fa = P0[k], PD0[k], FA[k]
            for j in range(nsub):
                tau = j * h
                fp = np.ascontiguousarray(p0 + pd0 * tau + 0.5 * fa * tau * tau)
                fv = np.ascontiguousarray(pd0 + fa * tau)
                status = step_kernel(m, st, t + tau, h, fp, fv, fa, self.code,
                                     self.rho_inf, 1e-7)
                if status != 0:
                    try:
                        _raise_status(st, self.sim_names[k], h, self.scheme, float(m.par[P_VMAX]))
                    except InstabilityError as exc:
                        raise InstabilityError(f"coupled time domain: {exc}") from None
        self._x_driven = np.asarray(x1, float).copy()

    def _collect(self, x: np.ndarray, initial: bool = False) -> np.ndarray:
        o = self.out
        P, _ = self._fairleads(x)
        f = np.array([st.F[-1] if initial else st.fair for st in self.states])  # (nl, 3)
        idx = self.index
        o.fairlead_force[idx] = f
        o.fairlead_position[idx] = P
        o.anchor_force[idx] = np.array([_first_segment_pull(st) if initial else st.anchor for st in self.states])
        # the pull on the fairlead (top segment plus the end node's half segment): the
        # catenary's fairlead tension; seg_t[-1] is the tension mid-way along the top segment
        o.tension[idx] = np.sqrt(np.einsum("ij,ij->i", f, f))
        fb = f[self.body_mask[:, 0]]
        F = np.zeros(6)
        F[:3] = fb.sum(axis=0)
        F[3:] = np.cross(P[self.body_mask[:, 0]] - x[:3], fb).sum(axis=0)
        return F

    def initial_load(self) -> np.ndarray:
        return self._F_line.copy()

    def predict(self, t: float, dt: float, x0, v0, x1p, v1p) -> None:
        if self.snapshot:
            self._save()
        self._pass, self._omega = 0, 1.0  # the coupling passes of this step (relaxed_pose)
        self._t, self._dt, self._x0, self._v0 = t, dt, np.asarray(x0).copy(), np.asarray(v0).copy()
        self._step_lines(t, dt, x0, v0, x1p)
        self._F_line = self._collect(x1p)

    def load(self, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        return self._F_line - self.K @ (np.asarray(x, float) - self._x_driven)

    def resync(self, t, dt, x0, v0, x1, v1) -> float:
        """Re-step the lines if the fairleads moved more than ``tol`` (m); returns the mismatch (m)."""
        mis = self.fairlead_mismatch(x1)
        if mis > self.tol and self.snapshot:
            target = self._x_driven.copy()
            self._omega = relaxed_pose(self.rb_all, self._on_body, target, np.asarray(x1, float), self._pass,
                                       self._omega, self._r_prev, *self._P_work)
            if self._pass == 0:
                self._finest = np.array([st.ctrl[C_FINEST] for st in self.states])
            self._pass += 1
            self._restore()
            for st, level in zip(self.states, self._finest):  # as mooring_kernels.force_substeps
                st.ctrl[C_FORCE] = level + 1.0
            self._step_lines(t, dt, x0, v0, target)
            self._F_line = self._collect(target)
            self.resteps += 1
        return mis

    def fairlead_mismatch(self, x1: np.ndarray) -> float:
        """Largest distance (m) between where the lines were driven and the body's fairleads."""
        a, _ = self._fairleads(self._x_driven)
        b, _ = self._fairleads(x1)
        return float(np.sqrt(np.max(np.sum((a - b) ** 2, axis=1)))) if len(self.states) else 0.0

    def commit(self, t1: float, x1: np.ndarray, v1: np.ndarray) -> None:
        for st in self.states:  # the next step's sub-steps adaptive again
            st.ctrl[C_FORCE] = 0.0
        end = self.fairlead_mismatch(x1)
        if end > self.mismatch:
            self.mismatch, self.mismatch_time = end, float(t1)
        self.unresolved += int(end > self.tol)
        for k, st in enumerate(self.states):
            name = self.sim_names[k]
            if st.info[I_BROKEN] != 0.0 and name not in self.broken_at:
                self.broken_at[name] = float(st.info[I_TBROKE])
                i = self.index[k]
                self.out.tension[i] = 0.0


def _first_segment_pull(st) -> np.ndarray:
    """Force (3,) of a line on its anchor: the first segment's tension along it (as the integrators
    report it at the end of every step, :func:`moorsim.lines.step_checks.end_of_step`)."""
    d = st.r[1] - st.r[0]
    n = float(np.linalg.norm(d))
    return st.seg_t[0] * d / n if n > 0 else np.zeros(3)


def check_line_names(system: MooringSystem, names: list[str], what: str) -> None:
    known = [ln.name for ln in system.lines]
    for n in names:
        if n not in known:
            raise CaseError(f"{what}: line {n!r} is not a line of the case; lines are {known}")
