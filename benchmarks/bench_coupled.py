"""Benchmark: a coupled floating-wind-like run (9 dynamic lines) against MoorDyn's lines alone.

Case D of MISSION.md (``examples/semi_fowt.yaml``: semi-submersible, nine three-segment chains in
65 m), a coarse Capytaine database of the semi, JONSWAP Hs 4 m Tp 10 s, an NPD wind of 11 m/s with
a rotor thrust (Ct 0.75, R 63 m, hub 90 m).  moorsim advances the floater (Cummins' equation,
state-space radiation memory, first-order + Newman drift, wind thrust) and the nine lumped-mass
lines together; MoorDyn 2.7.2 then simulates the *same nine lines* (the case written as a MoorDyn
file by :func:`moorsim.system.moordyn_export.moordyn_text`, fairleads as coupled points) driven by
the fairlead motion history of the moorsim run (sampled every 0.1 s), in the same process.

What is timed: moorsim's ``sim.run`` (the whole coupled simulation, after a 2 s warm-up run that
compiles the numba kernels; the BEM database, kernel fit and line statics are excluded) and
MoorDyn's ``Step`` loop (its initial-condition solve is timed separately and excluded).  Prints a
final table: wall times, wall seconds per simulated second, the ratio (goal: the whole coupled
moorsim simulation faster than MoorDyn's lines alone), and per line the mean / max fairlead
tension of both programs after the discard (the first min(200 s, duration / 2)).

Run:  python benchmarks/bench_coupled.py [duration_s=10800] [dt=0.025] [moordyn_dtM=2e-4] [case=semi|box9]
Environment switches (all optional; unset = the behaviour described here): ``BENCH_MOORSIM_ZETA=z`` gives
every moorsim line type ``axial_damping = -z`` (z times critical per segment, MoorDyn's BA/-zeta; the
MoorDyn file is unchanged), ``BENCH_MOORDYN_ZETA`` MoorDyn's zeta (default 1), ``BENCH_SEED`` the
wave/wind seed (default 1), ``BENCH_SAVE=file.npz`` saves the fairlead history and both tension histories.

Measured (2 shared cores): ``python benchmarks/bench_coupled.py 1800 0.025 2e-4 semi`` (lines at
generalized-alpha rho_inf 0.8, before the coupling fix below): moorsim 150.2 s wall (0.083 s per
simulated s), MoorDyn 950.5 s (0.528 s/s), ratio 0.158; mean fairlead tensions within 3 %,
windward maxima within 1.5 %, leeward maxima of moorsim 1.1 to 2.7 times MoorDyn's. Two moorsim
fixes followed: the lines' fairlead nodes no longer jump by the predictor error at each step
(parallel windward lines now agree with each other), and the implicit lines use rho_inf 0.3
(``line_rho_inf``), which damps the spurious high-frequency tension of the slack leeward lines:
on 120 s at dt 0.05 s the step-to-step tension noise is 3-9 kN (MoorDyn 2-5 kN; 31-35 kN before)
and the leeward maxima 158-160 kN (MoorDyn 153-166 kN) but for one isolated snap on L2/L8
(262-272 kN, also at dt 0.01 s). With both fixes, ``python benchmarks/bench_coupled.py 900 0.05 2e-4
semi``: moorsim 21.1 s wall (0.023 s/s), MoorDyn 460.7 s (0.51 s/s), ratio 0.046; mean tensions
within 3 % (windward -1.2 %), windward maxima -4.5 %, but leeward maxima still 1.1 to 3 times
MoorDyn's (L1 1019 vs 336 kN: isolated snaps of the slack leeward chains). The 3-hour run
``... 10800 0.05 2e-4 semi``: moorsim 277 s wall (0.026 s/s); MoorDyn's part was stopped at
t = 3240 s (1841 s wall, 0.57 s/s, i.e. about 6100 s for 3 h): ratio about 0.045.

With the dynamic lines in the compiled coupled loop (2026-12-24, load ~3), ``python
benchmarks/bench_coupled.py 120 0.05 2e-4 semi``: moorsim 3.0 s (Python loop, ``MOORSIM_TD_LOOP=python``,
ratio 0.034) against 0.9 s (compiled, 380 us a step, ratio 0.009; MoorDyn 88-107 s), the same
tension table.

Leeward snaps (900 s at dt 0.05 s, seed 1, statistics over 200-830 s, measured with scratch
scripts on 2026-12-12): they come from the damping model, not from the coupling or the seabed.
Undamped moorsim: leeward maxima 336-715 kN, 22 samples (0.1 s) above 250 kN; MoorDyn (zeta 1) on
the same fairlead history 183-343 kN, 3 samples. moorsim with ``BENCH_MOORSIM_ZETA=1``: 249-425 kN, 4
samples (MoorDyn 183-357 kN on that history); means unchanged (131 vs 127-128 kN). The rest of the
gap was that MoorDyn also applies BA to *slack* segments (``Td = BA ldot / l`` whatever the strain)
while moorsim damped taut segments only: a scratch copy of moorsim's force kernel damping slack
segments too gave 170 kN maxima at zeta 1 and 179-198 kN at zeta 0.1, no sample above 200 kN.
Frictionless seabed (both programs) or MoorDyn given moorsim's friction slope (FricDamp 6.55e4)
left the picture unchanged; undamped moorsim at dt 0.025 s still snaps (305-478 kN). moorsim now
damps slack segments as MoorDyn does (:mod:`moorsim.lines.lumped_mass`): with
``BENCH_MOORSIM_ZETA=1`` its leeward maxima are 169.5-171.2 kN, the mirror lines L1/L9, L2/L8, L3/L7
identical, means and windward maxima unchanged (131 / 770.6 / 1446.9 kN). Undamped (the case's
``axial_damping`` 0, the default) nothing changed: such lines can still snap.

How MoorDyn is set up (post-processing of the written file, here, so that MoorDyn starts from a
static state and runs stably; the measurements above used it. The writer now places the joints at
moorsim's static solution itself, from which MoorDyn's relaxation converges in 15 s, see
tests/test_case.py; the benchmark still overwrites them with MoorPy's):

- Free points (the chain joints) start at their static equilibrium, solved by MoorPy 1.3 from the
  same MoorDyn file, and the coupled points at the fairleads' t = 0 positions.  The writer's guess
  (joints on the straight anchor-fairlead chord at their fraction of the length) puts the 280 m
  bottom chain and the 131 m chain in compression, 33 m above their static place: MoorDyn's
  catenary start profile fails ("initializing as linear") and its default static IC solver
  (``StationaryScheme``, positions moved by 0.5 dt^2 a per pseudo-step, dt capped by the stiff
  1 m top elements) barely moves the nodes and stops on stagnation after 5 s (error 6.7 m/s^2,
  fairlead tension 24 kN against MoorPy's 170 kN, body at the origin).  From the MoorPy joints MoorDyn's dynamic
  relaxation (``ICgenDynamic 1``, ``TmaxIC 120``, ``threshIC 1e-4``) converges in about 50 s of
  pseudo-time; its fairlead tensions then agree with MoorPy's within 1 %.
- Segment damping ``BA/-zeta = -1`` (critical damping of each segment's axial mode, as the
  MoorDyn documentation recommends, "Troubleshooting: model stability and segment damping").
  The case has no axial damping (``BA = 0``): moorsim's implicit generalized-alpha scheme does
  not need it, but MoorDyn's explicit RK2 is unstable for undamped oscillators (amplification
  ``1 + (w dt)^4 / 4`` per step) and blew up within 0.03 s (dtM 5e-4) or produced 0-9 MN tension
  noise (dtM 1e-4).  The damping ratio this gives a stretching mode at 0.6 rad/s is
  zeta * 0.6 / w_seg, at most 0.2 % (14 m bottom-chain elements, w_seg 296 rad/s); zeta 0.5
  instead of 1 changed the mean tensions by < 0.1 % and the maxima by < 5 % (300 s runs).
- dtM 2e-4 s (default): RK2, zeta 1.  Found by runs of increasing length: 4e-4 and 3.5e-4 s
  diverged (NaN) at t = 54.2 s in the top segment of the leeward line L1, at a sudden tension
  drop (139 to 64 kN) while the fairlead descends at 0.6 m/s (300 s runs driven by a
  dt = 0.05 s moorsim history); 3e-4 s ran 300 s through but diverged at t = 753 s of a 5400 s
  run (top segment of leeward L8; dt = 0.025 s history); 2e-4 s is the next step below that
  (the 1 m top elements: axial segment frequency 2 sqrt(EA / w) / l = 4142 rad/s).  A
  divergence is reported (time, dtM) and the table then covers the part MoorDyn completed.
- The fairlead velocity given to MoorDyn is the secant of the 0.1 s samples, so MoorDyn's
  linear extrapolation inside a coupling step (``r = r_ves + rd_ves * t_local``, MoorDyn-C
  ``Point::updateFairlead``) follows a continuous path; with the body's own velocity the
  path would jump by about a dt^2 / 2 (estimated ~1 mm at 0.3 m/s^2) at every coupling step,
  against 1.27 MN per mm of stretch of a 1 m top element (EA 1.27e9 N).
- MoorDyn's fairlead tension is that of the *top segment* of each line (MoorDyn line
  3k + 3 for three segments), not of MoorDyn lines 1..9.

``box9`` is a stand-in with the same structure (a 30 x 15 x 5 m box in 100 m, nine single-segment
76 mm chains in three groups of three), for when the semi's lines cannot be run.
"""
from __future__ import annotations

import math
import os
import re
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import memory_usage  # noqa: E402

from moorsim.analysis.time_domain import (Condition, RotorThrust, TimeDomainConfig, TimeDomainEnvironment,
                                          build_floater, build_simulation)
from moorsim.analysis.time_domain.floater import angular_velocity
from moorsim.analysis.time_domain.outputs import Recorder
from moorsim.case.loader import load_case
from moorsim.system.moordyn_export import moordyn_text
from moorsim.conventions import rotation_matrix
from moorsim.environment import WaveSpectrum, Wind, irregular_waves
from moorsim.hydro import compute_database, semisubmersible

ROOT = Path(__file__).resolve().parent.parent
#: MoorDyn segment damping ratio written as BA/-zeta (see the module docstring); env BENCH_MOORDYN_ZETA
MOORDYN_ZETA = float(os.environ.get("BENCH_MOORDYN_ZETA", "1.0"))
#: env BENCH_MOORSIM_ZETA: give moorsim's line types the same segment damping, axial_damping = -zeta
#: (unset: the case's own axial damping, 0); BENCH_SEED: wave/wind seed (default 1); BENCH_SAVE: a
#: .npz path for the time histories (t, fairlead positions, tensions of both programs)
MOORSIM_ZETA = os.environ.get("BENCH_MOORSIM_ZETA")
SEED = int(os.environ.get("BENCH_SEED", "1"))
SAVE = os.environ.get("BENCH_SAVE")
#: MoorDyn initial-condition options (dynamic relaxation from the MoorPy joint positions)
MOORDYN_IC = {"ICgenDynamic": "1", "TmaxIC": 120.0, "threshIC": 1e-4}


def box9_case():
    from moorsim.case.validation import case_from_dict

    L, B, T, rho = 30.0, 15.0, 5.0, 1025.0
    lines = []
    for g, ang in enumerate((0.0, 120.0, 240.0)):
        for j, da in enumerate((-5.0, 0.0, 5.0)):
            a = math.radians(ang + da)
            f = np.array([10.0 * math.cos(math.radians(ang)), 7.0 * math.sin(math.radians(ang))])
            anc = f + 330.0 * np.array([math.cos(a), math.sin(a)])
            lines.append({"name": f"L{3 * g + j + 1}", "anchor": anc.tolist(), "fairlead": [*f.tolist(), -3.0],
                          "segments": [{"type": "chain", "length": 360.0}]})
    return case_from_dict({
        "name": "box9", "water": {"depth": 100.0, "density": rho}, "seabed": {"friction": 0.0},
        "line_types": {"chain": {"catalog": {"material": "chain_studless", "grade": "R3", "nominal_diameter": 0.076}}},
        "body": {"mass": rho * L * B * T, "cog": [0, 0, -1.0], "radii_of_gyration": [5.0, 9.0, 9.5],
                 "hydrostatics": {"waterplane": {"area": L * B, "ixx": L * B**3 / 12, "iyy": B * L**3 / 12,
                                                 "cob": [0, 0, -T / 2]}}},
        "lines": lines})


def database(case):
    if case.name == "box9":
        from moorsim.hydro import box_barge

        return compute_database(box_barge(30.0, 15.0, 5.0, panel_size=2.5), np.linspace(0.15, 2.4, 28),
                                np.arange(0.0, 360.0, 45.0), water_depth=np.inf, progress=False, mean_drift=True,
                                n_theta=72, center_of_gravity=[0, 0, -1.0], radii_of_gyration=[5.0, 9.0, 9.5])
    mesh = semisubmersible(13.0, 60.0, 18.0, panel_size=3.0, name="semi_fowt_bench")
    b = case.body
    return compute_database(mesh, np.linspace(0.1, 2.0, 20), [0.0], water_depth=np.inf, mass=b.mass,
                            center_of_gravity=b.cog, radii_of_gyration=b.radii_of_gyration or [31.6, 31.6, 32.2],
                            progress=False, mean_drift=True, n_theta=60)


def with_segment_damping(case, zeta: float):
    """The case with every line type's ``axial_damping = -zeta`` (zeta times critical per segment,
    MoorDyn's BA/-zeta, :mod:`moorsim.lines.lumped_mass`)."""
    types = {n: lt.model_copy(update={"axial_damping": -float(zeta)}) for n, lt in case.line_types.items()}
    return case.model_copy(update={"line_types": types})


def moorsim_run(case, db, duration: float, dt: float):
    cfg = TimeDomainConfig(duration=duration, dt=dt, ramp=30.0, discard=min(200.0, duration / 2), lines="dynamic",
                           linear_damping=np.diag([1e5, 1e5, 1e5, 0, 0, 1e7]).tolist())
    env = TimeDomainEnvironment(
        waves=lambda s: irregular_waves(WaveSpectrum("jonswap", {"hs": 4.0, "tp": 10.0}), case.water.depth,
                                        seed=s, n_components=200, omega_min=0.2, omega_max=2.0),
        wind=Wind(speed10=11.0, spectrum="npd", profile="npd"),
        rotor=RotorThrust(hub=[0.0, 0.0, 90.0], ct=0.75,
                          area=math.pi * (63.0 if case.name != "box9" else 30.0) ** 2))
    fl = build_floater(db, cfg)
    sim, x0, system = build_simulation(case, cfg, fl, env, db, Condition(), SEED)
    rec = Recorder(system.line_names, 5000, None)
    rec.elevation = lambda t: np.zeros(t.size)
    every = max(1, int(round(0.1 / dt)))
    rss0 = memory_usage.rss_mib()
    memory_usage.reset_peak()
    tic = time.perf_counter()
    sim.run(duration, x0, output_every=every, recorder=rec)
    wall = time.perf_counter() - tic
    print(f"moorsim {duration:g} s run: peak resident memory {memory_usage.peak_mib():.0f} MiB "
          f"({rss0:.0f} MiB before it; histories every {every * dt:g} s kept in memory by this benchmark's "
          f"recorder)", flush=True)
    return rec.dataset(system.line_names, {}), system, wall, sim.summary


def fairlead_history(ds, system):
    """Times (n,) and positions (n, 3 * n_lines) of the body fairleads from the recorded body motion,
    with the secant velocities (n, 3 * n_lines) of that sampled path (last sample: the body's)."""
    x = ds.motion.values
    v = ds.velocity.values
    n = x.shape[0]
    pos = np.zeros((n, 3 * len(system.lines)))
    vel = np.zeros_like(pos)
    for i in range(n):
        R = rotation_matrix(*x[i, 3:])
        w = angular_velocity(x[i, 3:], v[i, 3:])
        for k, ln in enumerate(system.lines):
            r = R @ ln.fairlead
            pos[i, 3 * k:3 * k + 3] = x[i, :3] + r
            vel[i, 3 * k:3 * k + 3] = v[i, :3] + np.cross(w, r)
    t = ds.time.values
    # MoorDyn moves a coupled point as r + rd * t_local within a step: the secant keeps that path continuous
    vel[:-1] = np.diff(pos, axis=0) / np.diff(t)[:, None]
    return t, pos, vel


_POINT_ROW = re.compile(r"^(\d+)\s+(Fixed|Free|Coupled)\s")


def _set_point_positions(text: str, positions: dict[int, np.ndarray]) -> str:
    out = []
    for ln in text.splitlines():
        m = _POINT_ROW.match(ln)
        if m and int(m.group(1)) in positions:
            cells = ln.split()
            cells[2:5] = [repr(float(c)) for c in positions[int(m.group(1))]]
            ln = "  ".join(cells)
        out.append(ln)
    return "\n".join(out) + "\n"


def _set_segment_damping(text: str, zeta: float) -> str:
    """BA/-zeta column of every line type set to ``-zeta`` (MoorDyn: fraction of critical per segment)."""
    out, section, row = [], "", 0
    for ln in text.splitlines():
        if "---" in ln:
            section, row = ln, 0
        elif "LINE TYPES" in section:
            row += 1
            if row > 2 and ln.strip():  # after the names and units rows
                cells = ln.split()
                cells[4] = repr(-float(zeta))
                ln = "  ".join(cells)
        out.append(ln)
    return "\n".join(out) + "\n"


def moordyn_file(case, pos0: np.ndarray, dtm: float) -> tuple[str, np.ndarray]:
    """The MoorDyn input text (see the module docstring) and MoorPy's static fairlead tensions (N)."""
    import moorpy

    opts = {"dtM": dtm, **MOORDYN_IC, "disableOutput": "1"}
    text = _set_segment_damping(moordyn_text(case, opts), MOORDYN_ZETA)
    coupled = [int(m.group(1)) for m in map(_POINT_ROW.match, text.splitlines()) if m and m.group(2) == "Coupled"]
    text = _set_point_positions(text, {pid: pos0[3 * k:3 * k + 3] for k, pid in enumerate(coupled)})
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "static.dat")
        Path(path).write_text(text)
        ms = moorpy.System(file=path)
        ms.initialize()
        ms.solveEquilibrium(tol=1e-5, maxIter=5000)
    text = _set_point_positions(text, {p.number: p.r for p in ms.pointList if p.type == 0})
    tops = np.cumsum([len(ln.segments) for ln in case.lines]) - 1  # MoorDyn line index of each top segment
    return text, np.array([ms.lineList[i].TB for i in tops])


def moordyn_run(case, t, pos, vel, dtm: float):
    """MoorDyn's nine lines driven by the fairlead history: (Step-loop wall s, IC wall s,
    fairlead tensions (n, n_lines) N (NaN after a divergence), MoorPy static tensions N,
    None or the divergence message)."""
    import moordyn

    text, t_static = moordyn_file(case, pos[0], dtm)
    tops = np.cumsum([len(ln.segments) for ln in case.lines])  # 1-based MoorDyn ids of the top segments
    n = t.size
    ten = np.full((n, len(case.lines)), np.nan)
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, f"{case.name}.dat")
        Path(path).write_text(text)
        system = moordyn.Create(path)
        try:
            tic = time.perf_counter()
            moordyn.Init(system, pos[0], vel[0])
            wall_ic = time.perf_counter() - tic
            lines = [moordyn.GetLine(system, int(i)) for i in tops]
            ten[0] = [moordyn.GetLineFairTen(ln) for ln in lines]
            report = max(1, n // 10)
            failed = None
            tic = time.perf_counter()
            for j in range(n - 1):
                try:
                    moordyn.Step(system, pos[j], vel[j], float(t[j]), float(t[j + 1] - t[j]))
                except RuntimeError as exc:
                    # keep what was done: the table then covers t <= t[j] (a diverged run is reported as such)
                    failed = f"MoorDyn diverged between t = {t[j]:.2f} and {t[j + 1]:.2f} s (dtM = {dtm} s): {exc}"
                    print(failed, flush=True)
                    break
                ten[j + 1] = [moordyn.GetLineFairTen(ln) for ln in lines]
                if (j + 1) % report == 0:
                    print(f"  MoorDyn t = {t[j + 1]:.0f} s, {time.perf_counter() - tic:.0f} s wall", flush=True)
            wall = time.perf_counter() - tic
        finally:
            moordyn.Close(system)
    return wall, wall_ic, ten, t_static, failed


def main(duration: float = 10800.0, dt: float = 0.025, dtm: float = 2e-4, which: str = "semi") -> None:
    case = load_case(ROOT / "examples" / "semi_fowt.yaml") if which == "semi" else box9_case()
    db = database(case)
    case_ms = case if MOORSIM_ZETA is None else with_segment_damping(case, float(MOORSIM_ZETA))
    moorsim_run(case_ms, db, 2.0, dt)  # warm-up: JIT compilation
    ds, system, wall_ms, summ = moorsim_run(case_ms, db, duration, dt)
    print(f"moorsim done: {wall_ms:.1f} s wall", flush=True)
    t, pos, vel = fairlead_history(ds, system)
    wall_md, wall_ic, ten_md, t_static, failed = moordyn_run(case, t, pos, vel, dtm)
    discard = min(200.0, duration / 2)
    done = t[np.flatnonzero(np.isfinite(ten_md[:, 0]))[-1]]  # MoorDyn's last completed sample
    keep = (t >= discard) & (t <= done)
    if failed:
        print(f"WARNING: {failed}; MoorDyn's rate and the tension statistics cover t <= {done:.1f} s only")
    md_sim = done - t[0]  # MoorDyn's simulated time
    ten_ms = ds.tension.values
    names = list(system.line_names)
    if SAVE:
        np.savez(SAVE, t=t, pos=pos, ten_ms=ten_ms, ten_md=ten_md, names=np.array(names))

    print()
    print(f"=== coupled benchmark, case {case.name}: {duration:.0f} s simulated, statistics over t >= {discard:.0f} s"
          f" (seed {SEED}, moorsim line zeta {MOORSIM_ZETA or 'none (case)'}, MoorDyn zeta {MOORDYN_ZETA})")
    print(f"{'':48s}{'wall (s)':>10s}{'wall / sim s':>14s}")
    print(f"{f'moorsim coupled, body + {len(names)} dynamic lines, dt {dt} s':48s}{wall_ms:10.1f}"
          f"{wall_ms / duration:14.4f}")
    print(f"{f'MoorDyn 2.7.2, {len(names)} lines alone, dtM {dtm} s (RK2)':48s}{wall_md:10.1f}{wall_md / md_sim:14.4f}"
          + ("" if not failed else f"  (diverged: {md_sim:.0f} s simulated)"))
    print(f"ratio moorsim coupled / MoorDyn lines alone (wall per simulated second): "
          f"{(wall_ms / duration) / (wall_md / md_sim):.3f}")
    print(f"(moorsim: {summ.steps} steps, {summ.newton_iterations / max(summ.steps, 1):.2f} body Newton "
          f"iterations/step, fairlead mismatch {summ.fairlead_mismatch:.2e} m; MoorDyn: IC solve {wall_ic:.1f} s "
          f"wall, not timed; coupling every {t[1] - t[0]:.2f} s)")
    print()
    print("fairlead tension (kN): static at t = 0, then mean / max over the statistics window")
    print(f"{'line':6s}{'MoorPy':>9s}{'MD t0':>9s}{'ms t0':>9s} |{'ms mean':>9s}{'MD mean':>9s}{'diff':>7s} |"
          f"{'ms max':>9s}{'MD max':>9s}{'diff':>7s}")
    for k, name in enumerate(names):
        a, b = ten_ms[keep, k] / 1e3, ten_md[keep, k] / 1e3
        print(f"{name:6s}{t_static[k] / 1e3:9.1f}{ten_md[0, k] / 1e3:9.1f}{ten_ms[0, k] / 1e3:9.1f} |"
              f"{a.mean():9.1f}{b.mean():9.1f}{100 * (a.mean() / b.mean() - 1):6.1f}% |"
              f"{a.max():9.1f}{b.max():9.1f}{100 * (a.max() / b.max() - 1):6.1f}%")


if __name__ == "__main__":
    args = [float(a) for a in sys.argv[1:4]]
    main(*args, *(sys.argv[4:5]))
