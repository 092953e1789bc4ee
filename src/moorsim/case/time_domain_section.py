"""The case's ``analyses.time_domain`` section: a coupled time-domain analysis.

SI inside, degrees only in ``*_deg`` fields and in decay offsets of rotations.
"""
from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from moorsim.case.load_cases_section import LoadCases
from moorsim.case.sea_state import SeaState
from moorsim.conventions import DOF_NAMES, ROTATIONAL_DOFS

Positive = Annotated[float, Field(gt=0.0)]
NonNeg = Annotated[float, Field(ge=0.0)]
LineModelName = Literal["dynamic", "quasi-static", "linear"]


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, validate_default=True)


class Condition(_Model):
    """Mooring condition of a run.

    Attributes
    ----------
    kind : {"intact", "damaged", "transient"}
        ``damaged``: the lines ``lines`` are absent from the start;
        ``transient``: the line ``line`` breaks at ``break_time`` (s) or when
        its fairlead tension first exceeds ``break_tension`` (N), whichever
        comes first; ``break_at: intact_maximum`` sets ``break_time`` to the
        time of the largest tension of that line in the intact run of the same
        seed and line model (an intact condition listed before it), after the
        discarded start-up: the line breaks when it is most loaded, the vessel
        furthest from its anchor.
    sea_states : list of str or None
        Run the condition in these sea states only (e.g. damaged and transient
        conditions in the survival sea); default: in every sea state.
    """

    kind: Literal["intact", "damaged", "transient"] = "intact"
    lines: list[str] = Field(default_factory=list)
    line: str | None = None
    break_time: NonNeg | None = None
    break_tension: Positive | None = None
    break_at: Literal["intact_maximum"] | None = None
    sea_states: list[str] | None = None

    @model_validator(mode="after")
    def _consistent(self) -> "Condition":
        if self.kind == "damaged" and not self.lines:
            raise ValueError("condition 'damaged': give the removed lines in 'lines'")
        if self.kind == "transient":
            if self.line is None:
                raise ValueError("condition 'transient': give the breaking line in 'line'")
            if self.break_time is None and self.break_tension is None and self.break_at is None:
                raise ValueError(f"condition 'transient' of line {self.line!r}: give break_time (s), "
                                 "break_tension (N) or break_at: intact_maximum")
        if self.break_at is not None and self.kind != "transient":
            raise ValueError(f"condition {self.kind!r}: break_at applies to a transient condition only")
        return self

    @property
    def label(self) -> str:
        if self.kind == "intact":
            return "intact"
        if self.kind == "damaged":
            return "damaged-" + "-".join(self.lines)
        return f"transient-{self.line}"


class DecaySpec(_Model):
    """A free-decay test: release from ``offset`` (m, or deg for rotations) in ``dof``, no waves."""

    dof: Literal["surge", "sway", "heave", "roll", "pitch", "yaw"]
    offset: float = Field(description="initial offset: m for surge/sway/heave, deg for roll/pitch/yaw")
    duration: Positive = 600.0

    def offset_si(self) -> float:
        import math

        return math.radians(self.offset) if self.dof in ROTATIONAL_DOFS else float(self.offset)

    @property
    def index(self) -> int:
        return DOF_NAMES.index(self.dof)


class RotorSpec(_Model):
    """Rotor thrust on the hub (floating wind): a thrust curve or a thrust coefficient.

    Attributes
    ----------
    hub : [3]
        Hub position in body coordinates (m).
    axis : [3]
        Thrust direction in body axes (default +x).
    speeds, thrusts : list of float or None
        Thrust curve: relative wind speed at the hub (m/s) -> thrust (N).
    ct : float or None
        Thrust coefficient (-) on ``area`` when no curve is given.
    area : float
        Swept area (m^2).
    density : float
        Air density (kg/m^3).
    """

    hub: Annotated[list[float], Field(min_length=3, max_length=3)]
    axis: Annotated[list[float], Field(min_length=3, max_length=3)] = Field(default_factory=lambda: [1.0, 0.0, 0.0])
    speeds: list[NonNeg] | None = None
    thrusts: list[NonNeg] | None = None
    ct: NonNeg | None = None
    area: NonNeg = 0.0
    density: Positive = 1.225

    @model_validator(mode="after")
    def _one_model(self) -> "RotorSpec":
        curve = self.speeds is not None or self.thrusts is not None
        if curve and (self.speeds is None or self.thrusts is None or len(self.speeds) != len(self.thrusts)
                      or len(self.speeds) < 2):
            raise ValueError("rotor: give 'speeds' and 'thrusts' of one length (>= 2) for a thrust curve")
        if curve and self.ct is not None:
            raise ValueError("rotor: give a thrust curve or 'ct', not both")
        if not curve and (self.ct is None or self.area <= 0.0):
            raise ValueError("rotor: give a thrust curve ('speeds', 'thrusts') or 'ct' with 'area' > 0")
        return self


class HullCrossflowSpec(_Model):
    """Viscous sway-yaw loads of the hull by the cross-flow principle (strip theory).

    See :mod:`moorsim.analysis.time_domain.hull_crossflow` (Faltinsen 1990, ch. 6-7).

    Attributes
    ----------
    length : float
        Hull length the strips cover (m), e.g. Lpp.
    x_aft : float
        Body x of its aft end (m, body coordinates from the reference point).
    draft : float
        Draft (m).
    drag_coefficient : float
        Two-dimensional cross-flow drag coefficient of the sections on the draft (-).
    strips : int
        Number of strips.
    mode : {"yaw_rate", "full"}
        ``yaw_rate``: only the yaw rate's share (the current table gives the steady load);
        ``full``: the whole cross-flow sway force and yaw moment.
    """

    length: Positive
    x_aft: float
    draft: Positive
    drag_coefficient: NonNeg
    strips: Annotated[int, Field(ge=1, le=10000)] = 40
    mode: Literal["yaw_rate", "full"] = "yaw_rate"


class TimeDomainConfig(_Model):
    """Settings of a coupled floater + mooring time-domain simulation.

    Attributes
    ----------
    duration : float
        Simulated time after the start (s), ramp included.
    dt : float
        Body (and line, for the implicit line scheme) time step (s).
    ramp : float
        Duration of the half-cosine ramp of every environmental load (s).
    discard : float
        Start-up transient left out of the statistics (s); at least ``ramp``.
    seeds : list of int
        Wave (and wind) seeds; one run per seed and condition.
    lines : {"dynamic", "quasi-static", "linear"} or list of them
        Lumped-mass dynamic lines, catenary forces at the current pose, or the
        mooring stiffness matrix at the mean position (for checks). A list runs
        every condition and seed with each model (e.g. ``[quasi-static, dynamic]``
        for the static vs dynamic comparison of the FPSO study) and writes a
        side-by-side table.
    line_scheme : {"implicit", "rk4", "rk2"}
        Line integrator (``implicit`` = generalized-alpha; the explicit ones
        sub-step the body step).
    line_dt : float or None
        Line step for the explicit schemes (s); default from the axial wave speed.
    line_segments : int or None
        Elements per line (default: the case's ``n_elements``).
    line_rho_inf : float
        Spectral radius at infinite frequency of the implicit (generalized-alpha)
        line scheme, 0..1: below 1 it damps the highest, badly resolved modes.
        0.3 by default: on the semi of case D (dt 0.05 s) slack leeward chains
        then carry 3-9 kN of step-to-step tension noise, against 31-35 kN at
        0.8 and 2-5 kN in MoorDyn on the same fairlead motion, and their maxima
        come down to MoorDyn's (benchmarks/bench_coupled.py, 120 s).
    line_solves : {"step", "iteration"}
        Quasi-static lines: ``step`` (default) solves the catenaries once a step, at the
        predicted pose, and the step's Newton iteration corrects that load with the mooring
        stiffness, ``F(x1) = F(x_p) - K (x1 - x_p)``; ``x1 - x_p = dt^2 / 4 (a1 - a_p)`` is
        of the order of 1e-5 m at dt 0.1 s, so the loads are those of a solve at each
        iterate to about 1e-5 of their size (the run's JSON gives the largest
        ``line_solve_offset_m``), at a third of the cost. The fairlead tensions recorded are
        those of the solve. ``iteration`` solves at every Newton iterate (about 3 a step).
    coupling_iterations : int
        1: one line step per body step, the body corrected with the mooring
        stiffness (staggered predictor-corrector); > 1: lines re-stepped with
        the corrected fairlead motion up to this many times per step.
    coupling_tol : float
        Fairlead position mismatch (m) below which the iteration stops.
    radiation : {"state-space", "convolution", "none"}
        How the radiation memory is evaluated.
    kernel_duration : float
        Length of the retardation kernel (s).
    state_space_tol : float
        Target relative error of the state-space fit per DOF pair.
    drift : {"newman", "mean", "none"}
        Second-order drift: slowly varying (Newman), mean only, or none.
    wave_drift_damping : bool
        Add the wave-drift damping of Aranha's formula.
    follow_heading : bool
        Wave loads at the current yaw (weathervaning); else at the initial yaw.
    output_dt : float or None
        Output sampling interval (s); default ``max(dt, 0.1 s)`` rounded to a
        multiple of ``dt``.
    chunk : int
        Output samples held in memory before a write.
    conditions : list of Condition
    decay : list of DecaySpec
    linear_damping : list of list of float
        Additional linear damping (6, 6) (N s/m, ... row = force DOF).
    quadratic_damping : list of float
        Diagonal quadratic damping ``-b_i |v_i| v_i`` (N s^2/m^2, N m s^2/rad^2).
    report_lines : list of str or None
        Lines of the fairlead tables and of the comparison (default: all).
    allowable_tension : float or None
        Allowable fairlead tension (N): drawn on the box plots, and each case's
        maximum is checked against it in ``cases.csv``.
    variants : bool or list of str
        Also run the time domain for the case's variants (``true``: all of them;
        a list: those named), each under ``variants/<name>/``.
    start : {"equilibrium", "initial"}
        Where the runs start: the static equilibrium under the mean load (default),
        or the body's initial position held by nothing but its hydrostatics (heave,
        roll and pitch balanced there; surge, sway and yaw free to move from it): a
        vessel released from its pre-tension profile, as the squid study does (its
        vessel on one chain has no static equilibrium without a mean load).
    hull_crossflow : HullCrossflowSpec or None
        Viscous sway-yaw loads of the hull with the yaw rate (the hull's yaw damping);
        ``None``: none.
    heading_band_deg : float
        A run whose heading leaves its mean by more than this (deg) after the discarded
        start is flagged ``yaw_runaway`` (its statistics are not a valid design result).
    report_point : "reference", "cog" or [x, y, z]
        Point (body coordinates, m) about which the fairlead moments Mx, My, Mz are
        taken and whose global position is reported as ``report_motion`` (surge, sway,
        heave of that point; rotations unchanged): ``reference`` (default) is the body
        reference point, ``cog`` the centre of gravity.
    load_cases : LoadCases or None
        A load-case matrix (:mod:`moorsim.case.load_cases_section`): the sea states are
        then its levels, turned to every direction and environment of the matrix and
        run in its conditions, instead of being run as they are.
    free_dofs : list of str or None
        The DOFs (``surge`` .. ``yaw``) that move in the time domain; the others are held at
        their starting value (zero velocity and acceleration; their reaction load is the
        output ``constraint_load``). Default ``None``: the body's ``free_dofs``, as in statics.
        Give it where the time domain frees more than the statics can (a turret vessel that
        weathervanes but has no static yaw stiffness).
    """

    duration: Positive = 3600.0
    dt: Positive = 0.1
    ramp: NonNeg = 50.0
    discard: NonNeg = 200.0
    seeds: list[int] = Field(default_factory=lambda: [1])
    lines: LineModelName | list[LineModelName] = "dynamic"
    line_scheme: Literal["implicit", "rk4", "rk2"] = "implicit"
    line_dt: Positive | None = None
    line_segments: Annotated[int, Field(ge=1)] | None = None
    line_rho_inf: Annotated[float, Field(ge=0.0, le=1.0)] = 0.3
    line_solves: Literal["step", "iteration"] = "step"
    coupling_iterations: Annotated[int, Field(ge=1, le=20)] = 1
    coupling_tol: Positive = 1e-4
    radiation: Literal["state-space", "convolution", "none"] = "state-space"
    kernel_duration: Positive = 60.0
    state_space_tol: Positive = 0.03
    drift: Literal["newman", "mean", "none"] = "newman"
    wave_drift_damping: bool = True
    follow_heading: bool = True
    output_dt: Positive | None = None
    chunk: Annotated[int, Field(ge=1)] = 2000
    conditions: list[Condition] = Field(default_factory=lambda: [Condition()])
    decay: list[DecaySpec] = Field(default_factory=list)
    linear_damping: list[list[float]] | None = None
    quadratic_damping: list[float] | None = None
    #: sea states of the runs (default: the frequency analysis's, else the case's environment)
    sea_states: list[SeaState] = Field(default_factory=list)
    rotor: RotorSpec | None = None
    #: add the body's static ``external_load`` to the time-domain loads (off when the
    #: environment and the rotor model already give it, e.g. a rated thrust used in statics)
    include_body_external_load: bool = True
    report_lines: list[str] | None = None
    allowable_tension: Positive | None = None
    variants: bool | list[str] = False
    start: Literal["equilibrium", "initial"] = "equilibrium"
    hull_crossflow: HullCrossflowSpec | None = None
    heading_band_deg: Annotated[float, Field(gt=0.0, le=180.0)] = 30.0
    report_point: Literal["reference", "cog"] | Annotated[list[float], Field(min_length=3, max_length=3)] = \
        "reference"
    load_cases: LoadCases | None = None
    free_dofs: list[Literal["surge", "sway", "heave", "roll", "pitch", "yaw"]] | None = None

    @model_validator(mode="after")
    def _check(self) -> "TimeDomainConfig":
        if self.free_dofs is not None and len(set(self.free_dofs)) != len(self.free_dofs):
            raise ValueError(f"free_dofs = {self.free_dofs}: a DOF is listed twice")
        if self.dt > self.duration:
            raise ValueError(f"dt = {self.dt} s exceeds duration = {self.duration} s")
        if self.discard >= self.duration:
            raise ValueError(f"discard = {self.discard} s must be shorter than duration = {self.duration} s")
        if self.linear_damping is not None and (len(self.linear_damping) != 6
                                                or any(len(r) != 6 for r in self.linear_damping)):
            raise ValueError("linear_damping must be a 6x6 matrix (rows: force DOF)")
        if self.quadratic_damping is not None and len(self.quadratic_damping) != 6:
            raise ValueError(f"quadratic_damping must have 6 values, got {len(self.quadratic_damping)}")
        if not self.seeds:
            raise ValueError("seeds: give at least one seed")
        names = {s.name for s in self.sea_states}
        for k, c in enumerate(self.conditions):
            bad = [n for n in (c.sea_states or []) if names and n not in names]
            if bad:
                raise ValueError(f"conditions[{k}] {c.label!r}.sea_states = {bad}: not among the sea states "
                                 f"{sorted(names)}")
        models = self.line_models()
        if not models or len(set(models)) != len(models):
            raise ValueError(f"lines: give one line model or a list of distinct ones, got {self.lines!r}")
        return self

    def line_models(self) -> list[str]:
        """The line models to run (one or several)."""
        return [self.lines] if isinstance(self.lines, str) else list(self.lines)

    def for_model(self, model: str) -> "TimeDomainConfig":
        """This configuration with the single line model ``model``."""
        return self if self.lines == model else self.model_copy(update={"lines": model})

    def output_step(self) -> int:
        """Output every this many body steps."""
        odt = self.output_dt if self.output_dt is not None else max(self.dt, 0.1)
        return max(1, int(round(odt / self.dt)))
