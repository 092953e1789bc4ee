"""Aitken's relaxation of the line-body coupling passes (:func:`relaxed_pose`), against its
closed form: for a linear fixed-point map ``d -> c + lam (d - c)`` the second relaxed pass lands
on the fixed point ``c`` exactly (``omega = 1 / (1 - lam)``, Kuettler & Wall 2008), whether
the plain iteration oscillates (lam < 0), creeps (lam -> 1) or diverges (lam < -1); the bounds
hold the factor when the secant says otherwise."""
from __future__ import annotations

import numpy as np
import pytest

from moorsim.analysis.time_domain.mooring_kernels import OMEGA_MAX, OMEGA_MIN, relaxed_pose

RB = np.array([[10.0, 0.0, -2.0], [0.0, 8.0, -2.0], [-50.0, 0.0, -30.0]])  # the last: a fixed point
ON_BODY = np.array([True, True, False])


def _passes(lam: float, c: np.ndarray, d0: np.ndarray, n: int) -> list[np.ndarray]:
    d = d0.copy()
    r_prev, Pa, Pb = (np.zeros((3, 3)) for _ in range(3))
    omega = 1.0
    out = [d.copy()]
    for k in range(n):
        x1 = c + lam * (d - c)
        omega = relaxed_pose(RB, ON_BODY, d, x1, k, omega, r_prev, Pa, Pb)
        out.append(d.copy())
    return out


@pytest.mark.parametrize("lam", [-0.9, -2.5, 0.3, 0.95])
def test_second_pass_lands_on_the_fixed_point_of_a_linear_map(lam):
    c = np.array([1.5, -0.7, 0.2, 0.0, 0.0, 0.0])  # translations: the fairleads move as the pose
    d0 = np.array([1.0, -0.2, 0.1, 0.0, 0.0, 0.0])
    ds = _passes(lam, c, d0, 2)
    assert np.allclose(ds[1], c + lam * (d0 - c), atol=1e-14)  # the first pass is the plain one
    if OMEGA_MIN <= 1.0 / (1.0 - lam) <= OMEGA_MAX:
        assert np.max(np.abs(ds[2] - c)) <= 1e-12
    else:
        assert np.max(np.abs(ds[2] - c)) < np.max(np.abs(ds[1] - c))


def test_bounds_hold_the_factor():
    """lam = 0.99 asks for omega = 100: held at OMEGA_MAX; still closer after each pass."""
    c = np.zeros(6)
    ds = _passes(0.99, c, np.array([1.0, 0.0, 0.0, 0.0, 0.0, 0.0]), 3)
    e = [abs(d[0]) for d in ds]
    assert e[1] == pytest.approx(0.99)
    assert e[2] == pytest.approx(abs(0.99 + OMEGA_MAX * (0.99 * 0.99 - 0.99)))
    assert e[3] < e[2] < e[1]
