"""Is a response record stationary? The drift of its mean across the statistics window.

Statistics of a time-domain run (means, maxima, extremes of a Gaussian process) describe the
sea state only if the response is stationary over the window they are taken from. A body that
is still creeping towards its mean position (a slack mooring held by seabed friction, a light
float drifting onto its lines) gives statistics of a transient instead. The test here compares
the means of the first and last thirds of the window against what the record's own random
variability allows:

- ``d = mean(last third) - mean(first third)``;
- the fluctuation about a straight-line fit, of standard deviation ``s`` and integral time
  scale ``tau`` (the integral of its autocorrelation up to the first zero crossing);
- the mean of a stationary record of length ``T_3`` has a standard deviation of about
  ``s sqrt(2 tau / T_3)`` (the variance of a time average, e.g. Bendat & Piersol 2010, *Random
  Data*, 4th ed., section 8.2.1, for ``T_3 >> tau``), so ``d`` has ``sigma_d = s sqrt(4 tau / T_3)``.

The record drifts when ``|d| > DRIFT_Z * sigma_d`` (a 4-sigma event, probability 6e-5 for a
Gaussian stationary record), ``|d| > DRIFT_STD * s`` (a drift of at least one standard
deviation of the fluctuation: a statistically certain but tiny trend is not worth a flag) and
``|d| > DRIFT_MIN`` (round-off in a DOF that does not move, such as the sway of a symmetric body
in head seas, is not a drift).
Measured on the reference studies' records (2026-12-25, surge and sway): the FPSO's 3-hour runs
(intact and damaged) have ``|d| / s`` of 0.02-0.5 and ``|d| / sigma_d`` up to 1.6; the semi's
eight seeds 0.00-0.11 and up to 2.3; the squid vessel's 600 s regular-wave runs up to 1.5 and 6.9,
never both; the FPV float on its slack 304.53 m wires 8.4-9.5 and 8.0-8.6 in every heading,
creeping 8-16 m downstream between the first and last hours of the window.
"""
from __future__ import annotations

import math

import numpy as np

__all__ = ["DRIFT_MIN", "DRIFT_STD", "DRIFT_Z", "Drift", "integral_time_scale", "mean_drift"]

#: drift of the mean, in standard deviations of the sampling error of the difference, that flags
DRIFT_Z = 4.0
#: drift of the mean, in standard deviations of the fluctuation about the trend, that flags
DRIFT_STD = 1.0
#: smallest drift of the mean that flags (in the record's units: m for offsets)
DRIFT_MIN = 1e-3


def integral_time_scale(x: np.ndarray, dt: float) -> float:
    """Integral time scale (s) of the samples ``x`` at spacing ``dt`` (s): the integral of the
    autocorrelation of ``x - mean(x)`` from lag 0 to its first zero crossing (trapezoid rule).
    0 for a constant record."""
    y = np.asarray(x, dtype=float) - float(np.mean(x))
    n = y.size
    if n < 2:
        return 0.0
    spec = np.fft.rfft(y, 2 * n)  # zero-padded: the linear, not circular, autocorrelation
    acf = np.fft.irfft(spec * np.conj(spec), 2 * n)[:n]
    if not acf[0] > 0.0:
        return 0.0
    acf = acf / acf[0]
    neg = np.flatnonzero(acf <= 0.0)
    k = int(neg[0]) if neg.size else n
    return float(dt * (np.sum(acf[:k]) - 0.5 * acf[0]))


class Drift:
    """The drift test of one record (module doc): ``d`` (the record's units), ``s``, ``tau`` (s),
    ``sigma_d``, and ``drifts`` (the flag)."""

    __slots__ = ("d", "s", "tau", "sigma_d", "drifts")

    def __init__(self, d: float, s: float, tau: float, sigma_d: float) -> None:
        self.d, self.s, self.tau, self.sigma_d = d, s, tau, sigma_d
        self.drifts = bool(abs(d) > DRIFT_Z * sigma_d and abs(d) > DRIFT_STD * s and abs(d) > DRIFT_MIN)

    @property
    def z(self) -> float:
        """``d / sigma_d`` (inf when the record has no fluctuation)."""
        return self.d / self.sigma_d if self.sigma_d > 0.0 else (0.0 if self.d == 0.0 else np.inf)


def mean_drift(time: np.ndarray, x: np.ndarray) -> Drift:
    """The drift test (module doc) of ``x`` sampled at ``time`` (s, uniform), over the whole record.

    A record with non-finite samples is not judged (``drifts`` False, the rest NaN).

    Raises
    ------
    ValueError
        Fewer than 6 samples, or ``time`` not increasing.
    """
    t = np.asarray(time, dtype=float)
    y = np.asarray(x, dtype=float)
    if t.size < 6 or t.size != y.size:
        raise ValueError(f"mean_drift: expected at least 6 samples of time and x alike, got {t.size} and {y.size}")
    dt = float(t[1] - t[0])
    if not dt > 0.0:
        raise ValueError(f"mean_drift: time must increase (first step {dt} s)")
    if not np.all(np.isfinite(y)):  # a diverged record is flagged for that (non_finite_motion), not judged here
        return Drift(math.nan, math.nan, math.nan, math.nan)
    n3 = t.size // 3
    d = float(np.mean(y[-n3:]) - np.mean(y[:n3]))
    resid = y - np.polyval(np.polyfit(t, y, 1), t)
    s = float(np.std(resid))
    tau = integral_time_scale(resid, dt)
    t3 = n3 * dt
    sigma_d = s * np.sqrt(4.0 * max(tau, 0.5 * dt) / t3) if s > 0.0 else 0.0
    return Drift(d, s, tau, float(sigma_d))
