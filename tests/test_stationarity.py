"""The stationarity test of a record (moorsim.design.stationarity) against closed forms.

Reference: a first-order autoregressive record ``x_k = phi x_(k-1) + e_k`` has the autocorrelation
``phi^k``, so its integral time scale (trapezoid rule at spacing dt) is ``dt (1 / (1 - phi) - 1/2)``;
its mean over ``T`` has the standard deviation ``s sqrt(2 tau / T)`` (``T >> tau``).
"""
from __future__ import annotations

import numpy as np
import pytest

from moorsim.design.stationarity import DRIFT_Z, integral_time_scale, mean_drift


def _ar1(n: int, phi: float, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    e = rng.standard_normal(n)
    x = np.empty(n)
    x[0] = e[0] / np.sqrt(1.0 - phi * phi)  # started stationary
    for k in range(1, n):
        x[k] = phi * x[k - 1] + e[k]
    return x


def test_integral_time_scale_of_an_ar1_record():
    phi, dt = 0.98, 0.5
    x = _ar1(400_000, phi, 1)
    assert integral_time_scale(x, dt) == pytest.approx(dt * (1.0 / (1.0 - phi) - 0.5), rel=0.1)


def test_integral_time_scale_of_a_constant_is_zero():
    assert integral_time_scale(np.full(100, 3.0), 0.1) == 0.0


def test_stationary_records_are_not_flagged():
    """200 stationary records of 3 h at 1 s, tau about 100 s (the slow drift of a moored body):
    none drifts at 4 sampling sigma (expected 0.01 of them), and the scatter of d / sigma_d is
    that of a unit normal variable (the sampling model is right, not only conservative)."""
    z = []
    for seed in range(200):
        x = _ar1(10_800, 0.99, seed)
        dr = mean_drift(np.arange(x.size, dtype=float), x)
        assert not dr.drifts, (seed, dr.z)
        z.append(dr.z)
    assert 0.7 < float(np.std(z)) < 1.3
    assert max(abs(v) for v in z) < DRIFT_Z


def test_a_creeping_record_is_flagged_and_a_slight_trend_is_not():
    t = np.arange(10_800, dtype=float)
    noise = _ar1(t.size, 0.99, 7)  # std about 7.1
    s = float(np.std(noise))
    creep = mean_drift(t, noise + 3.0 * s * t / t[-1])  # 3 s over the record: the thirds' means 2 s apart
    assert creep.drifts and creep.d == pytest.approx(2.0 * s, rel=0.25)
    slight = mean_drift(t, noise + 0.5 * s * t / t[-1])  # certain in the statistics, but d < s
    assert not slight.drifts


def test_round_off_in_a_dof_that_does_not_move_is_not_a_drift():
    t = np.arange(3000, dtype=float)
    x = 1e-17 * np.sign(t - 1500.0)  # a 'trend' of 2e-17 m
    assert not mean_drift(t, x).drifts


def test_too_short_a_record_is_an_error_naming_it():
    with pytest.raises(ValueError, match="at least 6 samples"):
        mean_drift(np.arange(3.0), np.zeros(3))


def test_a_non_finite_record_is_not_judged():
    x = np.zeros(400)
    x[200:] = np.nan
    dr = mean_drift(np.arange(400, dtype=float), x)
    assert not dr.drifts and np.isnan(dr.d)
