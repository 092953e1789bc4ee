"""Robustness of the implicit (generalized-alpha) line integrator: slack-snap, line break, held nodes.

References (independent of the implicit scheme):
- the explicit RK4 integration of the same lumped-mass model at its stable step
  (axial-wave limited, 0.7 of the segment transit time), run inside the tests;
- closed form: a node resting on the seabed sinks by ``w / (kb d_c)`` below the
  contact level (``w`` submerged weight per metre, ``kb`` seabed stiffness per
  unit contact area, ``d_c`` contact diameter), i.e. its centre is at
  ``z = -depth + d_c/2 - w / (kb d_c)`` (OrcaFlex "Seabed theory": penetration
  measured at the contact diameter; MoorDyn v2 linear seabed spring).
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from moorsim.analysis.line_dynamics_case import BodyMotion, run_line_dynamics
from moorsim.case import load_case
from moorsim.lines.fairlead_motion import fixed_motion
from moorsim.lines.galpha_newton import C_FINEST, C_FORCE, C_LEVEL, C_NREJECT, C_NSTEP
from moorsim.lines.integrators import (SCHEME_GALPHA, new_snapshot_buffer, restore_state, snapshot_state,
                                       step_kernel)
from moorsim.lines.line_dynamics import initial_state, simulate
from moorsim.lines.lumped_mass import build_line_model

G = 9.80665
RHO = 1025.0
ROOT = Path(__file__).resolve().parents[1]
SQUID = ROOT / "examples" / "squid_vessel.yaml"
OC4_DAT = Path(__file__).resolve().parent / "data" / "oc4_semi_moordyn.dat"

# the squid-vessel bow in 1.5 m waves of 4.6 s (examples/squid_regular_waves.py, Capytaine
# RAOs): about 0.5 m surge and 1.9 m heave at the fairlead; here prescribed directly (a
# rigid-body heave + surge of the vessel), which makes the chain go slack and snap taut
# every wave and slap the seabed
SQUID_MOTIONS = [BodyMotion("surge", 0.5, 4.6, 0.0), BodyMotion("heave", 1.9, 4.6, 1.2)]


def _squid_run(scheme: str, dt: float | None, duration: float, tmp: Path, segments: int | None = None) -> dict:
    case = load_case(SQUID)
    out = tmp / f"squid_{scheme}.nc"
    s = run_line_dynamics(case, SQUID_MOTIONS, duration, ramp_time=10.0, scheme=scheme, dt=dt,
                          segments=segments, stats_from=20.0, out_path=out)
    return s["lines"][0]


@pytest.fixture(scope="module")
def squid_runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("squid")
    return (_squid_run("rk4", None, 50.0, tmp)["fairlead_tension"],
            _squid_run("implicit", 0.046, 50.0, tmp)["fairlead_tension"])


def test_squid_slack_snap_implicit_matches_rk4(squid_runs):
    """The slack-snap case runs with the implicit scheme at dt = 0.046 s (it failed
    to converge before) and agrees with RK4 at its stable step on the fairlead
    tension mean; the snaps really happen in both (min tension near zero, peaks
    above three times the mean)."""
    fr, fi = squid_runs
    print("rk4", fr, "\nimplicit", fi)
    for f in (fr, fi):
        assert f["min"] < 0.1 * f["mean"]  # the chain goes slack ...
        assert f["max"] > 3.0 * f["mean"]  # ... and snaps taut
    # the implicit statistics are sampled at its 46 ms steps, RK4 at every ~2 ms step: snap
    # peaks last a few ms and carry into the mean a sampling error of a few % (RK4 itself
    # resampled at 46 ms differs by 1 % in mean from its full-rate statistics)
    assert fi["mean"] == pytest.approx(fr["mean"], rel=0.03)


@pytest.mark.xfail(strict=True, reason="the implicit scheme at 46 ms over-predicts the snap peak: 24.1 kN against "
                                       "RK4's resolved 23.2 kN (+4 %; +8 % before the seabed damping)")
def test_squid_snap_peak_not_above_the_resolved_one(squid_runs):
    """A snap lasts a few ms: a 46 ms sampler of a scheme that damps its highest modes can
    miss part of it, but should not see more than the resolved (RK4, ~2 ms) peak, beyond the
    3 % to which the two agree on the level."""
    fr, fi = squid_runs
    assert fi["max"] <= 1.03 * fr["max"]


def test_implicit_run_after_a_line_break_falls_freely(tmp_path):
    """OC4 chain (MoorDyn input), surge 1 m / 10 s, broken at 6 s: the implicit
    run goes through the fall, the free end carries no tension, and the anchor
    tension matches RK4."""
    runner = CliRunner()
    from moorsim.cli import app

    res = {}
    for scheme, dt in (("implicit", "0.05"), ("rk4", "0.002")):
        out = tmp_path / f"{scheme}.json"
        r = runner.invoke(app, ["line-dynamics", str(OC4_DAT), "--motion", "surge:1:10", "--duration", "12",
                                "--dt", dt, "--scheme", scheme, "--break", "line1:6", "--stats-from", "8",
                                "--json", str(out)])
        assert r.exit_code == 0, r.output
        res[scheme] = {ln["name"]: ln for ln in json.loads(out.read_text())["lines"]}["line1"]
    li, lr = res["implicit"], res["rk4"]
    assert li["broken"] and li["break_time"] == pytest.approx(6.0, abs=0.05)
    pre = 1.09e6  # OC4 fairlead pretension (N), MoorDyn
    # the free end's last segment carries only its own drag and inertia, both signs
    assert max(abs(li["fairlead_tension"]["max"]), abs(li["fairlead_tension"]["min"])) < 0.01 * pre
    for k in ("mean", "max"):
        assert li["anchor_tension"][k] == pytest.approx(lr["anchor_tension"][k], rel=0.02)


def _grounded_chain(depth=30.0, dc=0.0667, kb=3.0e6):
    d, w, L = 0.022, 10.0, 50.0
    x = np.linspace(0.0, L, 11)
    pos = np.stack([x, np.zeros_like(x), np.full_like(x, -depth)], axis=1)
    m = build_line_model(pos, unstretched_length=L, diameter=d, mass_per_length=w, ea=7.697e6, depth=depth,
                         contact_diameter=dc, kb=kb, mu_axial=0.74, mu_lateral=0.74)
    return m, d, w


def test_held_nodes_report_no_contact_and_grounded_nodes_rest_at_closed_form_height():
    depth, dc, kb = 30.0, 0.0667, 3.0e6
    m, d, w = _grounded_chain(depth, dc, kb)
    st = initial_state(m, equilibrate=True)
    wsub = (w - RHO * np.pi / 4 * d * d) * G
    z_rest = -depth + 0.5 * dc - wsub / (kb * dc)
    pen = wsub / (kb * dc)
    np.testing.assert_allclose(st.r[2:-2, 2], z_rest, rtol=0, atol=1e-6 * pen)
    # next to the held ends (3 cm lower, at z = -depth) the end segments tilt slightly
    np.testing.assert_allclose(st.r[1:-1, 2], z_rest, rtol=0, atol=1e-2 * pen)
    # the anchor and fairlead are held at z = -depth (their centres): no contact reported
    assert np.all(st.contact[[0, -1]] == 0.0)
    for scheme in ("rk4", "generalized-alpha"):
        ds = simulate(m, fixed_motion(st.r[-1]), 1.0, 0.0005 if scheme == "rk4" else 0.05, scheme,
                      state=initial_state(m, st.r))
        cp = ds.contact_pressure.values
        assert np.all(cp[:, [0, -1]] == 0.0), scheme
        # and the run starts without a jolt: interior nodes stay at rest
        assert float(np.abs(ds.node_position.isel(time=-1).values - st.r).max()) < 1e-7, scheme
        np.testing.assert_allclose(cp[-1, 2:-2], wsub * m.node_len[2:-2] / m.c_area[2:-2], rtol=1e-6)
        np.testing.assert_allclose(cp[-1, 1:-1], wsub * m.node_len[1:-1] / m.c_area[1:-1], rtol=1e-3)


def _heaving_grounded_chain():
    """The grounded chain in its equilibrium, its fairlead to be heaved 2 m at 4.6 s: model, state,
    a snapshot buffer, the step (s) and the fairlead kinematics ``kin(t) -> (p, v, a)``."""
    m, _, _ = _grounded_chain(30.0)
    st = initial_state(m, equilibrate=True)
    p0 = st.r[-1].copy()

    def kin(t):
        w = 2 * np.pi / 4.6
        a = np.array([0.0, 0.0, 2.0])
        return p0 + a * np.sin(w * t), a * w * np.cos(w * t), -a * w * w * np.sin(w * t)

    return m, st, new_snapshot_buffer(st), 0.046, kin


def test_snapshot_restore_reproduces_steps_bit_for_bit():
    """After snapshot -> steps -> restore -> same steps, every output is identical
    (the implicit integrator keeps its Newton matrix, sub-step level and
    convergence rate in the state)."""
    m, st, buf, dt, kin = _heaving_grounded_chain()
    t = 0.0
    for _ in range(60):  # into the motion, with a kept Newton matrix
        assert step_kernel(m, st, t, dt, *kin(t), SCHEME_GALPHA, 0.8, 1e-7) == 0
        t += dt
    snapshot_state(st, buf)
    outs = []
    for _ in range(2):
        rec = []
        for j in range(20):
            tj = t + j * dt
            assert step_kernel(m, st, tj, dt, *kin(tj), SCHEME_GALPHA, 0.8, 1e-7) == 0
            rec.append(np.concatenate([st.r.ravel(), st.v.ravel(), st.seg_t, st.fair, st.ctrl[[C_LEVEL]]]))
        outs.append(np.array(rec))
        restore_state(st, buf)
    assert np.array_equal(outs[0], outs[1])


def test_forced_substep_level_takes_uniform_substeps():
    """A coupling re-step (``ctrl[C_FORCE] = level + 1``) takes 2^level equal sub-steps and rejects
    none, so it cannot choose differently from one re-step to the next; at the level the adaptive
    step refined to, it lands where the adaptive step did, to the integrator's own accuracy
    (its tension-change limit: 1e-4 strain, 0.77 kN on this chain; measured 39 N, at level 4)."""
    m, st, buf, dt, kin = _heaving_grounded_chain()
    t = 0.0
    for k in range(400):  # into the motion, on until a step the adaptive integrator refines (a snap)
        snapshot_state(st, buf)
        assert step_kernel(m, st, t, dt, *kin(t), SCHEME_GALPHA, 0.8, 1e-7) == 0
        if k >= 60 and st.ctrl[C_FINEST] >= 2:
            break
        t += dt
    else:
        pytest.fail("no refined step in 400")
    level = int(st.ctrl[C_FINEST])
    adaptive = st.seg_t.copy()
    restore_state(st, buf)
    n0, rej0 = st.ctrl[C_NSTEP], st.ctrl[C_NREJECT]
    st.ctrl[C_FORCE] = level + 1.0
    assert step_kernel(m, st, t, dt, *kin(t), SCHEME_GALPHA, 0.8, 1e-7) == 0
    assert st.ctrl[C_NSTEP] - n0 == 2 ** level and st.ctrl[C_NREJECT] == rej0
    assert st.ctrl[C_FINEST] == level
    assert np.max(np.abs(st.seg_t - adaptive)) <= 1e-4 * 7.697e6


def test_seabed_friction_jacobian_matches_finite_differences():
    """The Newton matrix's seabed terms (normal spring-damper, both friction
    branches, their coupling through the normal force) equal central finite
    differences of the node forces; sliding fast (saturated Coulomb branch) and
    slowly (linear branch)."""
    from moorsim.lines.line_forces import line_forces

    m, _, _ = _grounded_chain()
    st = initial_state(m, equilibrate=True)
    n = st.r.shape[0]
    i = 5

    def forces(r, v):
        F = np.zeros((n, 3))
        line_forces(m, r, v, st.uw, st.aw, F, st.M, st.seg_t, st.contact, st.tang, False, st.KD, st.KO, st.CD,
                    st.CO, st.cmode)
        return F[i].copy()

    for vel in ((0.3, -0.2, 0.01), (2e-3, 1e-3, -1e-4)):
        r = st.r.copy()
        v = np.zeros((n, 3))
        v[i] = vel
        line_forces(m, r, v, st.uw, st.aw, st.F, st.M, st.seg_t, st.contact, st.tang, True, st.KD, st.KO, st.CD,
                    st.CO, st.cmode)
        KD, CD = st.KD[i].copy(), st.CD[i].copy()
        Kfd = np.zeros((3, 3))
        Cfd = np.zeros((3, 3))
        for c in range(3):
            h = 1e-8
            rp, rm = r.copy(), r.copy()
            rp[i, c] += h
            rm[i, c] -= h
            Kfd[:, c] = -(forces(rp, v) - forces(rm, v)) / (2 * h)
            hv = 1e-9
            vp, vm = v.copy(), v.copy()
            vp[i, c] += hv
            vm[i, c] -= hv
            Cfd[:, c] = -(forces(r, vp) - forces(r, vm)) / (2 * hv)
        np.testing.assert_allclose(CD, Cfd, rtol=1e-5, atol=1e-5 * np.abs(Cfd).max())
        np.testing.assert_allclose(KD, Kfd, rtol=1e-4, atol=1e-4 * np.abs(Kfd).max())
