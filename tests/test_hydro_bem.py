"""Capytaine runs of moorsim.hydro.bem against closed forms and published values.

References
----------
Hulme, A. (1982) The wave forces acting on a floating hemisphere undergoing forced
periodic oscillations. J. Fluid Mech. 121, 443-463.  Heave (Table 1) as transcribed
in LHEEA/Hulme_Heaving_Sphere, comparison/HulmeResult.dat; surge (Table 2) as
transcribed in a public script citing the paper.  Normalisation:
mu = A / (rho V), lambda = B / (rho V omega), V = 2/3 pi a^3, K a = omega^2 a / g.
"""
from __future__ import annotations

import numpy as np
import pytest

from moorsim.hydro import box_barge, hemisphere, motion_raos, run_bem

RHO, G = 1025.0, 9.81

#: Hulme (1982): K a -> (mu_33, lambda_33, mu_11, lambda_11)
HULME = {0.5: (0.5861, 0.3391, 0.6439, 0.0987), 1.0: (0.4284, 0.2484, 0.5740, 0.3535),
         2.0: (0.3884, 0.1031, 0.2493, None)}
KA = np.array(sorted(HULME))


def _hemisphere_run(panel_size: float):
    mesh = hemisphere(1.0, panel_size=panel_size)
    w = np.sqrt(KA * G / 1.0)
    db = run_bem(mesh, w, [0.0], rho=RHO, g=G, mean_drift=False, infinite_frequency=False, progress=False)
    vol = 2.0 / 3.0 * np.pi
    mu33 = db.added_mass.sel(influenced_dof="heave", radiating_dof="heave").values / (RHO * vol)
    la33 = db.radiation_damping.sel(influenced_dof="heave", radiating_dof="heave").values / (RHO * vol * w)
    mu11 = db.added_mass.sel(influenced_dof="surge", radiating_dof="surge").values / (RHO * vol)
    la11 = db.radiation_damping.sel(influenced_dof="surge", radiating_dof="surge").values / (RHO * vol * w)
    return float(np.max(mesh.faces_radiuses)), mu33, la33, mu11, la11


@pytest.fixture(scope="module")
def hemispheres():
    return [_hemisphere_run(0.15), _hemisphere_run(0.10)]


def test_hemisphere_heave_vs_hulme(hemispheres):
    _, mu33, la33, _, _ = hemispheres[0]  # 882 panels + lid
    ref_mu = np.array([HULME[k][0] for k in KA])
    ref_la = np.array([HULME[k][1] for k in KA])
    assert np.max(np.abs(mu33 / ref_mu - 1)) < 0.02
    assert np.max(np.abs(la33 / ref_la - 1)) < 0.02


def test_hemisphere_surge_converges_to_hulme(hemispheres):
    # surge converges more slowly (3 % at 882 panels): check the error falls with the panel
    # size and that the first-order (Richardson) extrapolation to zero panel size is within 2 %.
    (h1, _, _, mu_a, la_a), (h2, _, _, mu_b, la_b) = hemispheres
    for k, ka in enumerate(KA):
        refs = [(HULME[ka][2], mu_a[k], mu_b[k]), (HULME[ka][3], la_a[k], la_b[k])]
        for ref, coarse, fine in refs:
            if ref is None:
                continue
            e1, e2 = coarse / ref - 1, fine / ref - 1
            assert abs(e2) <= abs(e1) + 1e-3
            extrapolated = fine + (fine - coarse) * h2 / (h1 - h2)
            assert abs(extrapolated / ref - 1) < 0.02, (ka, ref, coarse, fine, extrapolated)


@pytest.fixture(scope="module")
def barge():
    L, B, T, zg = 40.0, 10.0, 5.0, -1.0
    mesh = box_barge(L, B, T, panel_size=1.0)
    kb = np.array([4.0, 6.0, 8.0])
    omega = np.concatenate([[0.05], np.sqrt(G * kb / B)])
    db = run_bem(mesh, omega, [0.0, 90.0], rho=RHO, g=G, center_of_gravity=(0.0, 0.0, zg),
                 radii_of_gyration=(0.35 * B, 0.25 * L, 0.26 * L), progress=False)
    return dict(L=L, B=B, T=T, zg=zg, kb=kb, db=db)


def test_box_barge_hydrostatics_closed_form(barge):
    L, B, T, zg, db = barge["L"], barge["B"], barge["T"], barge["zg"], barge["db"]
    c = db.hydrostatic_stiffness
    V = L * B * T
    assert float(c.sel(influenced_dof="heave", radiating_dof="heave")) == pytest.approx(RHO * G * L * B, rel=1e-10)
    # C44 = rho g (I_wp,x + V z_B) - m g z_G, with m = rho V (free floating), z_B = -T/2
    c44 = RHO * G * (L * B**3 / 12 + V * (-T / 2)) - RHO * V * G * zg
    c55 = RHO * G * (B * L**3 / 12 + V * (-T / 2)) - RHO * V * G * zg
    assert float(c.sel(influenced_dof="roll", radiating_dof="roll")) == pytest.approx(c44, rel=1e-10)
    assert float(c.sel(influenced_dof="pitch", radiating_dof="pitch")) == pytest.approx(c55, rel=1e-10)
    assert float(db.mass_matrix.sel(influenced_dof="surge", radiating_dof="surge")) == pytest.approx(RHO * V)


def test_free_floating_heave_rao_tends_to_one(barge):
    # quasi-static limit: in very long waves the barge follows the free surface
    x = motion_raos(barge["db"]).sel(dof="heave").isel(omega=0)
    np.testing.assert_allclose(np.abs(x.values), 1.0, atol=0.01)
    np.testing.assert_allclose(np.angle(x.values), 0.0, atol=0.01)


def test_excitation_uses_exp_plus_i_omega_t(barge):
    # long waves, head seas: heave force ~ rho g Awp in phase with the crest at the origin,
    # surge force ~ inertia * fluid acceleration, which leads the elevation by +90 deg in
    # the exp(+i omega t) convention (it would be -90 deg in Capytaine's exp(-i omega t)).
    f = barge["db"].excitation.isel(omega=0).sel(heading=0.0)
    L, B = barge["L"], barge["B"]
    assert abs(complex(f.sel(influenced_dof="heave"))) == pytest.approx(RHO * G * L * B, rel=0.01)
    assert np.degrees(np.angle(complex(f.sel(influenced_dof="heave")))) == pytest.approx(0.0, abs=1.0)
    assert np.degrees(np.angle(complex(f.sel(influenced_dof="surge")))) == pytest.approx(90.0, abs=2.0)


def test_infinite_frequency_added_mass_is_symmetric_and_positive(barge):
    # A(inf) is symmetric positive definite in theory; constant-panel BEM breaks the
    # symmetry of the coupling terms by a discretisation error (3.5 % here for A15/A51).
    a = barge["db"].added_mass_inf.values
    scale = np.sqrt(np.outer(np.diag(a), np.diag(a)))
    assert np.max(np.abs(a - a.T) / scale) < 0.02
    assert np.all(np.linalg.eigvalsh(0.5 * (a + a.T)) > 0)
    # and A(omega) approaches it: A33 at k B = 8 within 10 % of A33(inf)
    a33 = barge["db"].added_mass.sel(influenced_dof="heave", radiating_dof="heave").values[-1]
    assert a33 == pytest.approx(a[2, 2], rel=0.10)


def test_box_barge_short_wave_drift_tends_to_reflection_limit(barge):
    # Short waves are fully reflected by the flat upwave side: mean surge drift
    # -> 1/2 rho g B per unit amplitude^2 (e.g. Faltinsen 1990, Sea Loads, eq. 5.43).
    # That is a limit for k B -> infinity; at k B = 4 to 8 the corner diffraction keeps the
    # true drift away from it, so this is a band on the physics (+-25 % per frequency, 10 %
    # on the average), not on the mesh: it checks the sign and the heading convention. The
    # drift's accuracy is checked against a closed form below (fixed vertical cylinder).
    db, B = barge["db"], barge["B"]
    fx = db.mean_drift.sel(heading=0.0, influenced_dof="surge").values[1:] / (0.5 * RHO * G * B)
    assert np.all((fx > 0.75) & (fx < 1.25)), fx
    assert np.mean(fx) == pytest.approx(1.0, abs=0.10)
    # head seas: no mean sway force nor yaw moment, by symmetry
    assert np.all(np.abs(db.mean_drift.sel(heading=0.0, influenced_dof="sway").values) < 1e-6 * RHO * G * B)
    # beam seas: drift along +y tends to 1/2 rho g L
    fy = db.mean_drift.sel(heading=np.pi / 2, influenced_dof="sway").values[1:] / (0.5 * RHO * G * barge["L"])
    assert np.all((fy > 0.75) & (fy < 1.25)), fy


def _havelock_cylinder_drift(ka: float) -> float:
    """Mean drift on a fixed vertical cylinder in deep water, per rho g A^2 a (-).

    The cylinder reaches down without end, so the diffraction solution is MacCamy & Fuchs
    (1954) with the deep-water depth factor e^{kz}: far from the cylinder the scattered wave is
    eta_s ~ A sqrt(2 / (pi k r)) e^{i (k r - pi/4)} F(theta), F = sum_n eps_n B_n cos(n theta),
    B_n = -J_n'(ka) / H_n'(ka). The far-field momentum balance (Maruo 1960) for a fixed body in
    deep water (C_g / C = 1/2) gives F_x = rho g A^2 / (2 pi k) int |F|^2 (1 - cos theta) dtheta:
    Havelock's (1940) result. It tends to the 2/3 rho g A^2 a of reflection on a circle
    (Faltinsen 1990 eq. 5.43 integrated over the lit half) as ka grows.
    """
    from scipy.special import h1vp, jvp

    n = np.arange(int(ka) + 25)
    coef = np.where(n == 0, 1.0, 2.0) * (-jvp(n, ka) / h1vp(n, ka))
    theta = np.linspace(0.0, 2.0 * np.pi, 2049)[:-1]
    amp = np.cos(np.outer(theta, n)) @ coef
    return float(np.mean(np.abs(amp) ** 2 * (1.0 - np.cos(theta))) / ka)


def test_havelock_closed_form_tends_to_the_reflection_limit():
    # the reference itself: 2/3 rho g A^2 a for short waves, and less in long waves
    assert _havelock_cylinder_drift(40.0) == pytest.approx(2.0 / 3.0, rel=0.01)
    assert _havelock_cylinder_drift(0.5) < 0.5 * _havelock_cylinder_drift(1.0)


def test_fixed_cylinder_drift_vs_havelock_closed_form():
    # A deep truncated cylinder (draft 8 a: e^{-kT} <= 3e-4) held still by a huge mass, so the
    # drift is that of diffraction alone. Mesh convergence measured on this cylinder
    # (radius 1 m, ka = 1 and 2), panels 0.3 / 0.2 / 0.15 / 0.12 m: drift error against
    # Havelock +5.3 / +3.3 / +2.7 / +2.4 % at ka = 1 and +0.1 / +0.6 / +1.1 / +1.1 % at ka = 2,
    # and first-order surge excitation within 0.6 % of MacCamy-Fuchs at every size. The
    # change from 0.2 to 0.15 m panels is under 0.6 %, so 0.15 m panels are converged to
    # better than 1 % and the band is 3.5 % per frequency (was 25 % on the box barge).
    from moorsim.hydro import vertical_cylinder

    a, draft = 1.0, 8.0
    ka = np.array([1.0, 2.0])
    w = np.sqrt(ka / a * G)
    ref = np.array([_havelock_cylinder_drift(x) for x in ka])
    got = []
    for h in (0.2, 0.15):
        mesh = vertical_cylinder(a, draft, panel_size=h)
        vol = np.pi * a * a * draft
        db = run_bem(mesh, w, [0.0], rho=RHO, g=G, mass=1e8 * RHO * vol, center_of_gravity=(0.0, 0.0, -draft / 2),
                     radii_of_gyration=(1e3, 1e3, 1e3), infinite_frequency=False, progress=False)
        got.append(db.mean_drift.sel(heading=0.0, influenced_dof="surge").values / (RHO * G * a))
        # held still: the sway drift vanishes by symmetry
        assert np.all(np.abs(db.mean_drift.sel(heading=0.0, influenced_dof="sway").values) < 1e-6 * RHO * G * a)
    coarse, fine = got
    assert np.all(np.abs(fine / coarse - 1.0) < 0.01), (coarse, fine)
    assert np.all(np.abs(fine / ref - 1.0) < 0.035), (fine, ref)
