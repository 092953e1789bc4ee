"""What the verdict needs from one saved time-domain run, and the run's validity flags.

Everything is read from the run's files (:class:`moorsim.results.RunRecord`); the window is
the retained part, ``t >= discard`` (the run's own discard, from its statistics). Flags found
in the time series (the run JSON's own ``flags`` are kept too):

- ``heading_band``: the yaw leaves ``mean +- heading_band_deg`` (a weathervaning runaway, not
  a stationary response to the sea state);
- ``beyond_restoring_curve``: the horizontal excursion from the static equilibrium exceeds the
  range of the case's restoring curves (the statics that describe the mooring stop there);
- ``slack_snap``: a line went slack (tension below ``slack_fraction`` x its mean) and then
  snapped back above its mean: counted per line;
- ``unconverged_steps``: body Newton iterations that ended at their limit;
- ``offset_drift``: the mean surge or sway moved between the first and last thirds of the
  window by more than the record's own variability allows (:mod:`moorsim.design.stationarity`):
  the body was still drifting, its statistics are of a transient. Not judged when a line broke
  (the break moves the body to another mean position by design).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from moorsim.design.stationarity import mean_drift
from moorsim.results import RunRecord

__all__ = ["RunExtract", "extract_run", "slack_snap_events", "heading_excursion_deg"]

VARIABLES = ["motion", "tension", "anchor_force", "anchor_uplift_deg"]


@dataclass
class RunExtract:
    """Maxima, means, histories for fatigue and flags of one run (SI; angles in deg)."""

    record: RunRecord
    discard: float
    duration: float
    lines: list[str]
    tension_max: dict[str, float]
    tension_mean: dict[str, float]
    uplift_max_deg: dict[str, float]
    vertical_max: dict[str, float]
    horizontal_max: dict[str, float]
    offset_max: float
    yaw_excursion_deg: float
    broken: dict[str, float]
    flags: list[str] = field(default_factory=list)
    line_flags: dict[str, list[str]] = field(default_factory=dict)
    time: np.ndarray | None = None
    fairlead_tension: dict[str, np.ndarray] | None = None


def slack_snap_events(tension: np.ndarray, slack_fraction: float) -> int:
    """Slack-then-snap events of a tension history: below ``slack_fraction`` x mean, then above the mean."""
    t = np.asarray(tension, dtype=float)
    m = float(np.mean(t))
    if not m > 0.0:
        return 0
    state = np.where(t < slack_fraction * m, -1, np.where(t > m, 1, 0))
    s = state[state != 0]
    if s.size < 2:
        return 0
    return int(np.count_nonzero((s[:-1] == -1) & (s[1:] == 1)))


def heading_excursion_deg(yaw: np.ndarray) -> float:
    """Largest departure (deg) of the yaw (rad) from its mean over the window."""
    y = np.unwrap(np.asarray(yaw, dtype=float))
    return float(np.degrees(np.max(np.abs(y - np.mean(y))))) if y.size else 0.0


def extract_run(rec: RunRecord, *, origin: np.ndarray, equilibrium: np.ndarray | None, restoring_range: float | None,
                heading_band_deg: float, slack_fraction: float, keep_histories: bool = False) -> RunExtract:
    """Read one run and reduce it (module doc).

    Parameters
    ----------
    rec : RunRecord
    origin : numpy.ndarray
        (2,) the body's initial horizontal position (m): offsets are measured from it.
    equilibrium : numpy.ndarray or None
        (2,) the static equilibrium the restoring curves start from (m).
    restoring_range : float or None
        Largest horizontal offset of the restoring curves (m).
    heading_band_deg, slack_fraction : float
        Validity limits (:class:`moorsim.case.design_section.ValidityLimits`).
    keep_histories : bool
        Keep the fairlead tension histories (fatigue).
    """
    entry = rec.entry
    discard = float((entry.get("statistics") or {}).get("discard", 0.0))
    ds = rec.open(VARIABLES)
    t = ds["time"].values
    keep = t >= discard
    if not np.any(keep):
        keep = np.ones_like(t, dtype=bool)
    t = t[keep]
    lines = [str(v) for v in ds["line"].values]
    motion = ds["motion"].values[keep]
    ten = ds["tension"].values[keep]
    fa = ds["anchor_force"].values[keep]
    upl = ds["anchor_uplift_deg"].values[keep]
    horiz = np.hypot(fa[..., 0], fa[..., 1])
    broken = {str(k): float(v) for k, v in (entry.get("broken") or {}).items()}
    flags = [str(f) for f in (entry.get("flags") or [])]
    line_flags: dict[str, list[str]] = {ln: [] for ln in lines}
    off = np.hypot(motion[:, 0] - origin[0], motion[:, 1] - origin[1])
    yaw_exc = heading_excursion_deg(motion[:, 5])
    if yaw_exc > heading_band_deg:
        flags.append(f"heading_band({yaw_exc:.1f} deg > {heading_band_deg:g} deg)")
    if restoring_range is not None and equilibrium is not None:
        exc = float(np.max(np.hypot(motion[:, 0] - equilibrium[0], motion[:, 1] - equilibrium[1])))
        if exc > restoring_range:
            flags.append(f"beyond_restoring_curve({exc:.3g} m > {restoring_range:.3g} m)")
    if not broken and t.size >= 6:
        for i, dof in ((0, "surge"), (1, "sway")):
            dr = mean_drift(t, motion[:, i])
            if dr.drifts:
                flags.append(f"offset_drift({dof} mean moved {dr.d:+.3g} m from the first to the last third of "
                             f"t >= {discard:g} s: {abs(dr.d) / dr.s:.1f} std, {abs(dr.z):.1f} sampling sigma)")
    n_unconv = int(entry.get("unconverged_steps", 0) or 0)
    if n_unconv:
        flags.append(f"unconverged_steps({n_unconv})")
    for k, ln in enumerate(lines):
        if ln in broken:
            continue
        n = slack_snap_events(ten[:, k], slack_fraction)
        if n:
            line_flags[ln].append(f"slack_snap({n})")
    ex = RunExtract(
        record=rec, discard=discard, duration=float(t[-1] - t[0]) if t.size > 1 else 0.0, lines=lines,
        tension_max={ln: float(np.max(ten[:, k])) for k, ln in enumerate(lines)},
        tension_mean={ln: float(np.mean(ten[:, k])) for k, ln in enumerate(lines)},
        uplift_max_deg={ln: float(np.max(upl[:, k])) for k, ln in enumerate(lines)},
        vertical_max={ln: float(np.max(fa[:, k, 2])) for k, ln in enumerate(lines)},
        horizontal_max={ln: float(np.max(horiz[:, k])) for k, ln in enumerate(lines)},
        offset_max=float(np.max(off)), yaw_excursion_deg=yaw_exc, broken=broken, flags=flags, line_flags=line_flags)
    if keep_histories:
        ex.time = t
        ex.fairlead_tension = {ln: ten[:, k].copy() for k, ln in enumerate(lines)}
    if not math.isfinite(ex.offset_max):
        ex.flags.append("non_finite_motion")
    return ex
